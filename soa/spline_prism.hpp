// SPDX-License-Identifier: Apache-2.0
// soa/spline_prism.hpp — SplinePrismSoA: the table of prisms with curved profiles or a conic
// sweep (src/geometry/spline_prism.hpp), one column per field.
//
// A profile is closed loops of cubic Bézier segments in the object's xz plane (quadratic,
// Catmull-Rom and straight segments are stored raised to cubics), filled by the even-odd rule.
// Segment k of a prism holds its four control points (seg_x0..3, seg_z0..3) and the side of its
// outward normal (seg_side: +1 where the outward normal is (z', -x') of the curve's tangent, -1
// where it is the opposite). What must stay true: a loop's consecutive segments share their end
// control points bit for bit (segment k's point 3 is segment k + 1's point 0, and the loop's last
// point 3 is its first point 0), because the kernel's even-odd count is exact only where the ends
// it evaluates on both sides of a joint are the same floats.
//
// The sweep: linear (the profile extruded along y over [y_lo, y_hi]) or conic (conic = 1: the
// profile scaled by y toward the apex at the origin, 0 <= y_lo < y_hi; no bottom cap when
// y_lo = 0). rect_* is the xz rectangle of the whole swept solid. Like a prism, each keeps its
// own frame: x = L (w - center) maps world to object space (L's rows l0, l1, l2). open = 1: no
// caps (POV-Ray's open prism, not a solid).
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

struct SplinePrismSoA {
    AlignedVector<float> center_x, center_y, center_z, l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z;
    AlignedVector<float> y_lo, y_hi, conic;
    AlignedVector<float> rect_lo_x, rect_lo_z, rect_hi_x, rect_hi_z;
    AlignedVector<float> bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z;
    AlignedVector<std::int32_t> segment_begin, segment_count, material, open;
    std::vector<float> seg_x0, seg_x1, seg_x2, seg_x3, seg_z0, seg_z1, seg_z2, seg_z3, seg_side;
    std::size_t count = 0;

    // One prism as compile lays it out (src/shapes/row_sink.hpp's default KindRows).
    struct Segment {
        std::array<float, 4> x, z;  // Bézier control points
        float side;                 // +1 or -1
    };
    struct Row {
        Vec3<float> center;           // world position of the object origin
        std::array<float, 9> rows{};  // L, row-major: world to object
        float y_lo = 0, y_hi = 1;
        bool conic = false;
        bool open = false;
        float rect_lo_x = 0, rect_lo_z = 0, rect_hi_x = 0, rect_hi_z = 0;
        std::vector<Segment> segments;
        Bounds3f bounds;
    };

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, center_x, center_y, center_z, l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z, y_lo, y_hi, conic,
                       rect_lo_x, rect_lo_z, rect_hi_x, rect_hi_z, bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x,
                       bound_hi_y, bound_hi_z, segment_begin, segment_count, material, open);
        for (std::vector<float>* c : {&seg_x0, &seg_x1, &seg_x2, &seg_x3, &seg_z0, &seg_z1, &seg_z2, &seg_z3, &seg_side})
            c->clear();
    }
    // Rows are set in index order (segments are appended).
    void set(std::size_t i, const Row& r, std::int32_t mat) {
        center_x[i] = r.center.x, center_y[i] = r.center.y, center_z[i] = r.center.z;
        AlignedVector<float>* l[9] = {&l0x, &l0y, &l0z, &l1x, &l1y, &l1z, &l2x, &l2y, &l2z};
        for (std::size_t k = 0; k < 9; ++k) (*l[k])[i] = r.rows[k];
        y_lo[i] = r.y_lo, y_hi[i] = r.y_hi, conic[i] = r.conic ? 1.0f : 0.0f;
        rect_lo_x[i] = r.rect_lo_x, rect_lo_z[i] = r.rect_lo_z, rect_hi_x[i] = r.rect_hi_x, rect_hi_z[i] = r.rect_hi_z;
        set_stored_bounds(*this, i, r.bounds);
        segment_begin[i] = static_cast<std::int32_t>(seg_side.size());
        segment_count[i] = static_cast<std::int32_t>(r.segments.size());
        material[i] = mat;
        open[i] = r.open ? 1 : 0;
        for (const Segment& s : r.segments) {
            seg_x0.push_back(s.x[0]), seg_x1.push_back(s.x[1]), seg_x2.push_back(s.x[2]), seg_x3.push_back(s.x[3]);
            seg_z0.push_back(s.z[0]), seg_z1.push_back(s.z[1]), seg_z2.push_back(s.z[2]), seg_z3.push_back(s.z[3]);
            seg_side.push_back(s.side);
        }
    }
};

}  // namespace lanecast
