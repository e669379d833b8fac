// SPDX-License-Identifier: Apache-2.0
// soa/capped.hpp — the tables of the capped cylinder and cone kinds (src/geometry/cylinder.hpp,
// src/geometry/cone.hpp), one column per field; the kernel both share is src/geometry/capped.hpp.
//
// Entry i is a frustum in its own frame: x = L (w - center) maps world points w onto the
// canonical solid x^2 + z^2 <= rho(y)^2, 0 <= y <= 1, with rho(y) = 1 + slope y (slope = 0 for a
// cylinder, -1 <= slope <= 0 for a cone: the base end is the wider one, so rho stays in [0, 1]).
// `open` (0 or 1) drops the two end caps: a tube, no longer a solid. The world bounds are stored
// as compile computed them (in double, widened outward), so the BVH never sees a box smaller
// than the shape. Padding entries are zero-filled and never tested (loops run to `count`).
#pragma once

#include "soa/aligned.hpp"
#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/vec3.hpp"

#include <array>
#include <cstdint>

namespace lanecast {

struct CappedSoA {
    AlignedVector<float> center_x, center_y, center_z, l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z, slope;
    AlignedVector<float> bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z;
    AlignedVector<std::int32_t> open, material;
    std::size_t count = 0;

    // One cylinder or cone as compile lays it out (src/shapes/row_sink.hpp's default KindRows).
    struct Row {
        Vec3<float> center;             // the base centre, world space
        std::array<float, 9> rows{};    // L, row-major
        float slope = 0;                // rho(y) = 1 + slope y
        std::int32_t open = 0;          // 1: no caps
        Bounds3f bounds;
    };

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, center_x, center_y, center_z, l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z, slope, bound_lo_x,
                       bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z, open, material);
    }
    void set(std::size_t i, const Row& r, std::int32_t mat) noexcept {
        center_x[i] = r.center.x, center_y[i] = r.center.y, center_z[i] = r.center.z;
        AlignedVector<float>* l[9] = {&l0x, &l0y, &l0z, &l1x, &l1y, &l1z, &l2x, &l2y, &l2z};
        for (std::size_t k = 0; k < 9; ++k) (*l[k])[i] = r.rows[k];
        slope[i] = r.slope;
        open[i] = r.open;
        set_stored_bounds(*this, i, r.bounds);
        material[i] = mat;
    }
};

// Two kinds, two tables of one layout (the scene holds one table per kind type).
struct CylinderSoA : CappedSoA {};
struct ConeSoA : CappedSoA {};

}  // namespace lanecast
