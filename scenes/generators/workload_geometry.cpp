// SPDX-License-Identifier: Apache-2.0
// scenes/generators/workload_geometry.cpp — W2 and W3 geometry, exactly as docs/workloads.md.
#include "scenes/generators/workload_geometry.hpp"

#include <cmath>
#include <unordered_map>

namespace lanecast::workloads {

std::vector<Vec3<float>> w2_sphere_centers() {
    std::uint64_t s = 1;
    const auto next = [&] {
        s = 6364136223846793005ull * s + 1442695040888963407ull;  // mod 2^64
        return -50.0 + 100.0 * static_cast<double>(s >> 40) / 16777216.0;
    };
    std::vector<Vec3<float>> c(kW2Spheres);
    for (auto& p : c) {
        const double x = next(), y = next(), z = next();
        p = {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
    }
    return c;
}

namespace {
Vec3<double> normalized(const Vec3<double>& a) {
    return a * (1.0 / std::sqrt(dot(a, a)));
}
}  // namespace

IndexedMesh w3_icosphere(int levels) {
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Vec3<double>> v = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                                   {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                                   {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
    for (auto& p : v) p = normalized(p);
    std::vector<std::array<std::int32_t, 3>> f = {{0, 5, 1},  {0, 1, 7},  {0, 11, 5}, {0, 7, 10}, {0, 10, 11},
                                                  {1, 5, 9},  {1, 8, 7},  {1, 9, 8},  {2, 3, 4},  {2, 6, 3},
                                                  {2, 4, 11}, {2, 10, 6}, {2, 11, 10}, {3, 9, 4}, {3, 6, 8},
                                                  {3, 8, 9},  {4, 9, 5},  {4, 5, 11}, {6, 7, 8},  {6, 10, 7}};
    for (int level = 0; level < levels; ++level) {
        std::unordered_map<std::uint64_t, std::int32_t> made;
        made.reserve(f.size() * 2);
        const auto mid = [&](std::int32_t a, std::int32_t b) {
            const std::uint64_t key = (std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b));
            const auto it = made.find(key);
            if (it != made.end()) return it->second;
            const auto i = static_cast<std::int32_t>(v.size());
            v.push_back(normalized(v[static_cast<std::size_t>(a)] + v[static_cast<std::size_t>(b)]));
            made.emplace(key, i);
            return i;
        };
        std::vector<std::array<std::int32_t, 3>> next;
        next.reserve(f.size() * 4);
        for (const auto& [a, b, c] : f) {
            const std::int32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
            next.push_back({a, ab, ca});
            next.push_back({ab, b, bc});
            next.push_back({ca, bc, c});
            next.push_back({ab, bc, ca});
        }
        f = std::move(next);
    }
    IndexedMesh m;
    m.faces = std::move(f);
    m.vertices.reserve(v.size());
    for (const auto& p : v) {
        const double r = 1.0 + 0.05 * std::sin(8.0 * p.x) * std::sin(8.0 * p.y) * std::sin(8.0 * p.z);
        m.vertices.push_back({static_cast<float>(p.x * r), static_cast<float>(p.y * r), static_cast<float>(p.z * r)});
    }
    return m;
}

}  // namespace lanecast::workloads
