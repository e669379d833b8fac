// SPDX-License-Identifier: Apache-2.0
// soa/heightfield.hpp — a height field's grid (HeightGrid: the 16-bit samples and their min-max
// hierarchy) and the table of the height-field kind (src/geometry/heightfield.hpp).
//
// A grid of width x depth samples, row-major with row 0 at z = 0; sample q (0..65535) stands
// for the object-space height y = y_lo + y_scale q, as POV-Ray keeps a height field's heights
// in 16 bits. Level k >= 1 of the hierarchy (Tevs et al. 2008, "Maximum mipmaps for fast,
// accurate, and scalable dynamic height field rendering") has one node per 2^k x 2^k cells,
// nodes_x(k) = ceil((width - 1) / 2^k) of them per row; node (nx, nz) holds the min and the max
// of every sample of its cells (its edges' samples included, so a node bounds the surface over
// its whole square), as the pair mip[2 n], mip[2 n + 1] with n = level_begin[k] + nz
// level_row[k] + nx. The top level has one node. Level 0 (the cells) is not stored: a cell's
// four samples are read directly. Memory: 2 bytes per sample plus 4 bytes per node, about
// 4/3 byte per cell.
//
// The table keeps each field's grid by shared pointer (the description's grid, never copied)
// and its frame: x = L (w - center) maps world points to lattice coordinates (X, Y, Z), X in
// [0, width - 1] and Z in [0, depth - 1] in cells, Y in sample units, so the kernel walks whole
// cells and compares Y with samples as they are stored.
#pragma once

#include "soa/aligned.hpp"
#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/vec3.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace lanecast {

struct HeightGrid {
    static constexpr int kMaxLevels = 32;
    int width = 0, depth = 0;
    std::vector<std::uint16_t> samples;  // width * depth, then one spare 0 (pair reads at the end)
    std::vector<std::uint16_t> mip;      // (min, max) per node, levels 1..top
    alignas(64) std::array<std::int32_t, kMaxLevels> level_begin{};  // node offset of level k
    alignas(64) std::array<std::int32_t, kMaxLevels> level_row{};    // nodes per row at level k
    int top_level = 0;                   // the level with a single node (0 for one cell)
    double y_lo = 0, y_scale = 1;        // object-space height = y_lo + y_scale * q
    // Cells whose four samples are all below this (in sample units) are holes; -1: none.
    float water = -1;
    bool smooth = false;                 // interpolated vertex normals
    std::uint16_t q_min = 0, q_max = 0;  // over the whole grid

    std::size_t bytes() const noexcept {
        return samples.capacity() * sizeof(std::uint16_t) + mip.capacity() * sizeof(std::uint16_t) + sizeof(*this);
    }
};

struct HeightFieldSoA {
    AlignedVector<float> center_x, center_y, center_z, l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z;
    AlignedVector<float> bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z;
    AlignedVector<std::int32_t> material;
    std::vector<std::shared_ptr<const HeightGrid>> grids;
    std::size_t count = 0;

    // One height field as compile lays it out (src/shapes/row_sink.hpp's default KindRows).
    struct Row {
        Vec3<float> center;           // the lattice origin, world space
        std::array<float, 9> rows{};  // L, row-major: world to lattice
        Bounds3f bounds;
        std::shared_ptr<const HeightGrid> grid;
    };

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, center_x, center_y, center_z, l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z, bound_lo_x,
                       bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z, material);
        grids.assign(n, nullptr);
    }
    void set(std::size_t i, const Row& r, std::int32_t mat) noexcept {
        center_x[i] = r.center.x, center_y[i] = r.center.y, center_z[i] = r.center.z;
        AlignedVector<float>* l[9] = {&l0x, &l0y, &l0z, &l1x, &l1y, &l1z, &l2x, &l2y, &l2z};
        for (std::size_t k = 0; k < 9; ++k) (*l[k])[i] = r.rows[k];
        set_stored_bounds(*this, i, r.bounds);
        material[i] = mat;
        grids[i] = r.grid;
    }
    // The grids' memory (statistics' memory_bytes counts it with the BVH's).
    std::size_t bytes() const noexcept {
        std::size_t b = 0;
        for (const auto& g : grids)
            if (g) b += g->bytes();
        return b;
    }
};

}  // namespace lanecast
