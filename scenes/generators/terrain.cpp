// SPDX-License-Identifier: Apache-2.0
// scenes/generators/terrain.cpp — see terrain.hpp.
#include "scenes/generators/terrain.hpp"

#include <algorithm>
#include <cmath>

namespace lanecast::generators {

namespace {

// A lattice value in [0, 1) from integer coordinates (a 32-bit integer hash).
double lattice(std::int32_t x, std::int32_t y, std::uint32_t octave) {
    std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u ^ static_cast<std::uint32_t>(y) * 0xd8163841u ^
                      octave * 0xcb1ab31fu;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return static_cast<double>(h >> 8) / 16777216.0;
}

double value_noise(double x, double y, std::uint32_t octave) {
    const double fx = std::floor(x), fy = std::floor(y);
    const auto ix = static_cast<std::int32_t>(fx), iy = static_cast<std::int32_t>(fy);
    const double tx = x - fx, ty = y - fy;
    const double sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
    const double a = lattice(ix, iy, octave), b = lattice(ix + 1, iy, octave);
    const double c = lattice(ix, iy + 1, octave), d = lattice(ix + 1, iy + 1, octave);
    return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sy;
}

}  // namespace

std::vector<std::uint16_t> terrain_heights(int side) {
    std::vector<double> h(static_cast<std::size_t>(side) * side);
    // 6 octaves at kTerrainSide, one more per doubling beyond it: finer maps get finer detail.
    std::uint32_t octaves = 6;
    for (int s = kTerrainSide - 1; 2 * s <= side - 1; s *= 2) ++octaves;
    for (int r = 0; r < side; ++r)
        for (int c = 0; c < side; ++c) {
            const double x = double(c) / (side - 1), y = double(r) / (side - 1);
            double base = 0, ridges = 0, amp = 0.5, freq = 3;
            for (std::uint32_t o = 0; o < octaves; ++o, amp *= 0.5, freq *= 2) {
                const double n = value_noise(x * freq, y * freq, o);
                base += amp * n;
                ridges += amp * (1 - std::abs(2 * n - 1));  // creases along the noise's mid level
            }
            const double dx = x - 0.5, dy = y - 0.55;
            const double d2 = (dx * dx + dy * dy) / 0.2;
            const double falloff = std::max(0.0, 1 - d2 * std::sqrt(d2));  // d2^1.5: slopes steepen toward the coast
            h[static_cast<std::size_t>(r) * side + c] = std::pow((0.6 * base + 0.4 * ridges) * falloff, 1.8);
        }
    const double top = *std::max_element(h.begin(), h.end());
    std::vector<std::uint16_t> out(h.size());
    for (std::size_t i = 0; i < h.size(); ++i) out[i] = static_cast<std::uint16_t>(std::lround(65535 * h[i] / top));
    return out;
}

std::string terrain_pgm(int side) {
    const std::vector<std::uint16_t> h = terrain_heights(side);
    std::string s = "P5\n" + std::to_string(side) + " " + std::to_string(side) + "\n65535\n";
    for (std::uint16_t v : h) {
        s.push_back(static_cast<char>(v >> 8));
        s.push_back(static_cast<char>(v & 0xff));
    }
    return s;
}

}  // namespace lanecast::generators
