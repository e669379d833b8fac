// SPDX-License-Identifier: Apache-2.0
// src/geometry/heightfield_build.cpp — a height field's grid: 16-bit samples, the min-max
// hierarchy (soa/heightfield.hpp), and its placed table row (heightfield.hpp).
#include "src/geometry/heightfield.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace lanecast {

namespace {

// Nodes per row of level k over n cells: ceil(n / 2^k).
std::int64_t nodes_over(std::int64_t cells, int level) noexcept { return (cells + (std::int64_t{1} << level) - 1) >> level; }

template <class T>
std::shared_ptr<const HeightGrid> grid_of_heights(const std::vector<T>& heights, int width, int depth, double water_level,
                                                  bool smooth) {
    if (width < 2 || depth < 2 || width > kMaxHeightGridSide || depth > kMaxHeightGridSide)
        throw std::invalid_argument("a height field needs 2.." + std::to_string(kMaxHeightGridSide) +
                                    " heights along x and z, got " + std::to_string(width) + " x " + std::to_string(depth));
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(depth);
    if (heights.size() != n) throw std::invalid_argument("a height field needs width x depth heights");
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const T h : heights) {
        const double x = static_cast<double>(h);
        if (!std::isfinite(x)) throw std::invalid_argument("a height field's heights must be finite");
        lo = std::min(lo, x), hi = std::max(hi, x);
    }
    auto g = std::make_shared<HeightGrid>();
    g->width = width, g->depth = depth, g->smooth = smooth;
    // Heights in [0, 1] (every image map) keep the scale q / 65535, exact for 8- and 16-bit maps;
    // others are spread over their own range.
    if (lo >= 0 && hi <= 1) {
        g->y_lo = 0, g->y_scale = 1.0 / 65535.0;
    } else {
        g->y_lo = lo, g->y_scale = hi > lo ? (hi - lo) / 65535.0 : 1.0 / 65535.0;
    }
    g->samples.resize(n + 1, 0);  // + 1: a pair read at the last sample stays inside
    std::uint16_t q_min = 65535, q_max = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const double q = std::nearbyint((static_cast<double>(heights[k]) - g->y_lo) / g->y_scale);
        const auto s = static_cast<std::uint16_t>(std::clamp(q, 0.0, 65535.0));
        g->samples[k] = s;
        q_min = std::min(q_min, s), q_max = std::max(q_max, s);
    }
    g->q_min = q_min, g->q_max = q_max;
    // A cell is a hole when all four samples are below the water level (in sample units; a
    // sample exactly at the level is land, as the mesh path's strict "below").
    if (water_level > -std::numeric_limits<double>::infinity()) {
        const double w = (water_level - g->y_lo) / g->y_scale;
        g->water = static_cast<float>(std::clamp(w, -1.0, 65536.0));
        if (static_cast<double>(g->water) < w) g->water = std::nextafter(g->water, 65537.0f);
    }
    // The hierarchy: level 1 from the samples, each level above from the one below.
    const std::int64_t cells_x = width - 1, cells_z = depth - 1;
    int top = 0;
    while (nodes_over(cells_x, top) > 1 || nodes_over(cells_z, top) > 1) ++top;
    g->top_level = top;
    std::int64_t total = 0;
    for (int k = 1; k <= top; ++k) {
        g->level_begin[static_cast<std::size_t>(k)] = static_cast<std::int32_t>(total);
        g->level_row[static_cast<std::size_t>(k)] = static_cast<std::int32_t>(nodes_over(cells_x, k));
        total += nodes_over(cells_x, k) * nodes_over(cells_z, k);
    }
    g->mip.assign(static_cast<std::size_t>(std::max<std::int64_t>(total, 1)) * 2, 0);
    for (int k = 1; k <= top; ++k) {
        const std::int64_t nx = nodes_over(cells_x, k), nz = nodes_over(cells_z, k);
        std::uint16_t* level = g->mip.data() + 2 * g->level_begin[static_cast<std::size_t>(k)];
        for (std::int64_t j = 0; j < nz; ++j)
            for (std::int64_t i = 0; i < nx; ++i) {
                std::uint16_t mn = 65535, mx = 0;
                if (k == 1) {
                    for (std::int64_t z = 2 * j; z <= std::min(2 * j + 2, cells_z); ++z)
                        for (std::int64_t x = 2 * i; x <= std::min(2 * i + 2, cells_x); ++x) {
                            const std::uint16_t s = g->samples[static_cast<std::size_t>(z * width + x)];
                            mn = std::min(mn, s), mx = std::max(mx, s);
                        }
                } else {
                    const std::int64_t below_x = nodes_over(cells_x, k - 1), below_z = nodes_over(cells_z, k - 1);
                    const std::uint16_t* child = g->mip.data() + 2 * g->level_begin[static_cast<std::size_t>(k - 1)];
                    for (std::int64_t z = 2 * j; z <= std::min(2 * j + 1, below_z - 1); ++z)
                        for (std::int64_t x = 2 * i; x <= std::min(2 * i + 1, below_x - 1); ++x) {
                            mn = std::min(mn, child[2 * (z * below_x + x)]);
                            mx = std::max(mx, child[2 * (z * below_x + x) + 1]);
                        }
                }
                level[2 * (j * nx + i)] = mn;
                level[2 * (j * nx + i) + 1] = mx;
            }
    }
    return g;
}

}  // namespace

std::shared_ptr<const HeightGrid> make_height_grid(const std::vector<float>& heights, int width, int depth,
                                                   double water_level, bool smooth) {
    return grid_of_heights(heights, width, depth, water_level, smooth);
}
std::shared_ptr<const HeightGrid> make_height_grid(const std::vector<double>& heights, int width, int depth,
                                                   double water_level, bool smooth) {
    return grid_of_heights(heights, width, depth, water_level, smooth);
}

HeightFieldSoA::Row height_field_row(const std::shared_ptr<const HeightGrid>& g, const Affine3& object_to_world) {
    if (!object_to_world.invertible()) throw std::invalid_argument("transform is singular or not finite");
    // Lattice (X, Y, Z) -> object (X / (W - 1), y_lo + y_scale Y, Z / (D - 1)) -> world.
    Affine3 lattice = Affine3::scale({1.0 / (g->width - 1), g->y_scale, 1.0 / (g->depth - 1)});
    lattice.m[1][3] = g->y_lo;
    const Affine3 to_world = then(lattice, object_to_world);
    const Affine3 to_lattice = inverse_linear_part(to_world);
    HeightFieldSoA::Row r;
    const Vec3<double> c = to_world.translation();
    r.center = {float(c.x), float(c.y), float(c.z)};
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) r.rows[static_cast<std::size_t>(3 * row + col)] = float(to_lattice.m[row][col]);
    r.bounds = placed_box_bounds(to_world, {0, double(g->q_min) - 1.0, 0},
                                 {double(g->width - 1), double(g->q_max) + 1.0, double(g->depth - 1)});
    r.grid = g;
    return r;
}

double height_grid_bytes(double width, double depth) noexcept {
    const double cells = std::max(width - 1, 1.0) * std::max(depth - 1, 1.0);
    return 2.0 * width * depth + 4.0 * cells / 3.0 + 4.0 * (width + depth) + sizeof(HeightGrid);
}

}  // namespace lanecast
