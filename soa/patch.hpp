// SPDX-License-Identifier: Apache-2.0
// soa/patch.hpp — PatchSoA: the bicubic patch kind's table (src/geometry/patch.hpp).
//
// One row per sub-patch (src/geometry/patch_build.cpp cuts each patch into flat pieces): its 16
// world-space Bezier control points, contiguous (the kernel reads one row for a whole packet, so
// a row's points share cache lines), P[i][j] at points[48 r + 3 (4 j + i) + axis], i along u.
// (u0, v0, du, dv) place the row in its patch: patch u = u0 + du s for the row's own s in
// [0, 1]. `cone_x/y/z` and `cone_sin` are the build's normal cone: every cross product of the
// row's u- and v-hodograph control vectors lies within an angle whose sine is cone_sin of the
// unit axis (cone_sin >= 1: no cone, no certificate from it). `scale` is the row's size (its
// bounds' diagonal), the unit of the kernel's tolerances.
#pragma once

#include "soa/aligned.hpp"
#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/vec3.hpp"

#include <array>
#include <cstdint>

namespace lanecast {

inline constexpr std::size_t kPatchRowFloats = 48;

struct PatchSoA {
    AlignedVector<float> points;
    AlignedVector<float> u0, v0, du, dv;
    AlignedVector<float> cone_x, cone_y, cone_z, cone_sin, scale;
    AlignedVector<float> bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z;
    AlignedVector<std::int32_t> material;
    std::size_t count = 0;

    // One sub-patch as compile lays it out (src/shapes/row_sink.hpp's default KindRows).
    struct Row {
        std::array<Vec3<float>, 16> points;  // world space, points[4 j + i] = P[i][j]
        float u0 = 0, v0 = 0, du = 1, dv = 1;
        Vec3<float> cone_axis{0, 0, 1};
        float cone_sin = 2;
        float scale = 1;
        Bounds3f bounds;
    };

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, u0, v0, du, dv, cone_x, cone_y, cone_z, cone_sin, scale, bound_lo_x, bound_lo_y, bound_lo_z,
                       bound_hi_x, bound_hi_y, bound_hi_z, material);
        points.assign(kPatchRowFloats * padded_size(n), 0.0f);
    }
    void set(std::size_t i, const Row& r, std::int32_t mat) {
        for (std::size_t k = 0; k < 16; ++k) {
            points[kPatchRowFloats * i + 3 * k + 0] = r.points[k].x;
            points[kPatchRowFloats * i + 3 * k + 1] = r.points[k].y;
            points[kPatchRowFloats * i + 3 * k + 2] = r.points[k].z;
        }
        u0[i] = r.u0, v0[i] = r.v0, du[i] = r.du, dv[i] = r.dv;
        cone_x[i] = r.cone_axis.x, cone_y[i] = r.cone_axis.y, cone_z[i] = r.cone_axis.z;
        cone_sin[i] = r.cone_sin;
        scale[i] = r.scale;
        set_stored_bounds(*this, i, r.bounds);
        material[i] = mat;
    }
};

}  // namespace lanecast
