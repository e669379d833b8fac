// SPDX-License-Identifier: Apache-2.0
// soa/disc.hpp — DiscSoA: the disc kind's table, one column per field (src/geometry/disc.hpp).
//
// A disc {p : n.(p - c) = 0, hole^2 <= |p - c|^2 <= radius^2} with unit normal n. Radii are
// stored squared, as the kernel compares them; the world bounds are stored as compile computed
// them (in double, widened outward), so the BVH never sees a box smaller than the disc.
// Padding entries are zero-filled and never tested (loops run to `count`).
#pragma once

#include "soa/aligned.hpp"
#include "soa/bounds.hpp"
#include "soa/vec3.hpp"

#include <cstdint>

namespace lanecast {

struct DiscSoA {
    AlignedVector<float> center_x, center_y, center_z, normal_x, normal_y, normal_z, radius2, hole2;
    AlignedVector<float> bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z;
    AlignedVector<std::int32_t> material;
    std::size_t count = 0;

    // One disc as compile lays it out (src/shapes/row_sink.hpp's default KindRows).
    struct Row {
        Vec3<float> center, normal;  // normal of unit length
        float radius2, hole2;        // 0 <= hole2 < radius2
        Bounds3f bounds;
    };

    void resize(std::size_t n) {
        count = n;
        for (AlignedVector<float>* c : {&center_x, &center_y, &center_z, &normal_x, &normal_y, &normal_z, &radius2, &hole2,
                                        &bound_lo_x, &bound_lo_y, &bound_lo_z, &bound_hi_x, &bound_hi_y, &bound_hi_z})
            c->assign(padded_size(n), 0.0f);
        material.assign(padded_size(n), 0);
    }
    void set(std::size_t i, const Row& r, std::int32_t mat) noexcept {
        center_x[i] = r.center.x, center_y[i] = r.center.y, center_z[i] = r.center.z;
        normal_x[i] = r.normal.x, normal_y[i] = r.normal.y, normal_z[i] = r.normal.z;
        radius2[i] = r.radius2, hole2[i] = r.hole2;
        bound_lo_x[i] = r.bounds.lo.x, bound_lo_y[i] = r.bounds.lo.y, bound_lo_z[i] = r.bounds.lo.z;
        bound_hi_x[i] = r.bounds.hi.x, bound_hi_y[i] = r.bounds.hi.y, bound_hi_z[i] = r.bounds.hi.z;
        material[i] = mat;
    }
};

}  // namespace lanecast
