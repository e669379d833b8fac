// SPDX-License-Identifier: Apache-2.0
// soa/sphere_sweep.hpp — SphereSweepSoA: the table of sphere sweeps (src/geometry/sphere_sweep.hpp),
// one column per field.
//
// A sweep is the union of the spheres of centre c(s) and radius r(s) along its path, segment by
// segment, s in [0, 1] on each. Segment k of a sweep holds its bounding sphere (seg_mx/my/mz,
// seg_bound: every sphere of the segment lies inside it) and the power forms of its centre
// relative to that sphere's centre, c(s) - m = sum_j seg_c{x,y,z}[j] s^j, and of its radius,
// r(s) = sum_j seg_r[j] s^j, j <= degree (1: straight segments; 3: Catmull-Rom and B-spline
// segments; a row's segments share its degree). Like a lathe, each sweep keeps its own frame:
// x = L (w - center) maps world to object space (L's rows l0, l1, l2), where the path is given.
#pragma once

#include "soa/aligned.hpp"
#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/vec3.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lanecast {

struct SphereSweepSoA {
    AlignedVector<float> center_x, center_y, center_z, l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z;
    AlignedVector<float> bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z;
    AlignedVector<std::int32_t> segment_begin, segment_count, degree, material;
    std::vector<float> seg_mx, seg_my, seg_mz, seg_bound;
    std::vector<float> seg_cx[4], seg_cy[4], seg_cz[4], seg_r[4];  // [j]: the coefficient of s^j
    std::size_t count = 0;

    // One sweep as compile lays it out (src/shapes/row_sink.hpp's default KindRows).
    struct Segment {
        Vec3<float> m;   // bounding sphere's centre (object space)
        float bound;     // its radius
        std::array<float, 4> cx{}, cy{}, cz{}, r{};  // power forms; c relative to m
    };
    struct Row {
        Vec3<float> center;           // world position of the object origin
        std::array<float, 9> rows{};  // L, row-major: world to object
        std::int32_t degree = 1;      // 1 or 3
        std::vector<Segment> segments;
        Bounds3f bounds;
    };

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, center_x, center_y, center_z, l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z, bound_lo_x,
                       bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z, segment_begin, segment_count, degree,
                       material);
        for (std::vector<float>* c : {&seg_mx, &seg_my, &seg_mz, &seg_bound}) c->clear();
        for (int j = 0; j < 4; ++j)
            for (std::vector<float>* c : {&seg_cx[j], &seg_cy[j], &seg_cz[j], &seg_r[j]}) c->clear();
    }
    // Rows are set in index order (segments are appended).
    void set(std::size_t i, const Row& r, std::int32_t mat) {
        center_x[i] = r.center.x, center_y[i] = r.center.y, center_z[i] = r.center.z;
        AlignedVector<float>* l[9] = {&l0x, &l0y, &l0z, &l1x, &l1y, &l1z, &l2x, &l2y, &l2z};
        for (std::size_t k = 0; k < 9; ++k) (*l[k])[i] = r.rows[k];
        set_stored_bounds(*this, i, r.bounds);
        segment_begin[i] = static_cast<std::int32_t>(seg_bound.size());
        segment_count[i] = static_cast<std::int32_t>(r.segments.size());
        degree[i] = r.degree;
        material[i] = mat;
        for (const Segment& s : r.segments) {
            seg_mx.push_back(s.m.x), seg_my.push_back(s.m.y), seg_mz.push_back(s.m.z), seg_bound.push_back(s.bound);
            for (std::size_t j = 0; j < 4; ++j)
                seg_cx[j].push_back(s.cx[j]), seg_cy[j].push_back(s.cy[j]), seg_cz[j].push_back(s.cz[j]),
                    seg_r[j].push_back(s.r[j]);
        }
    }
};

}  // namespace lanecast
