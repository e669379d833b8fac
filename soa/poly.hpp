// SPDX-License-Identifier: Apache-2.0
// soa/poly.hpp — PolySoA: the polynomial surface kind's table (src/geometry/poly.hpp).
//
// A surface f(x) = sum c_ijk x^i y^j z^k = 0 of degree 2 to 8 in its own frame x = L (w - center),
// clipped to an object-space box. Each row's coefficients sit in `coef` from coef_begin, in
// POV-Ray's `poly` order (poly_term_count(degree) of them: x's exponent descending, then y's, then
// z's); `index` holds each row's own index as a float (the normal's per-primitive loop reads it
// per lane). The world bounds are the placed box's, computed in double and widened outward.
// Rows are laid out in index order (set() appends the coefficients).
#pragma once

#include "soa/aligned.hpp"
#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/vec3.hpp"

#include <cstdint>
#include <vector>

namespace lanecast {

inline constexpr int kMaxPolyDegree = 8;

// Terms of a trivariate polynomial of total degree <= n: (n + 1)(n + 2)(n + 3) / 6.
constexpr int poly_term_count(int degree) noexcept { return (degree + 1) * (degree + 2) * (degree + 3) / 6; }

struct PolySoA {
    AlignedVector<float> center_x, center_y, center_z;
    AlignedVector<float> l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z;
    AlignedVector<float> box_lo_x, box_lo_y, box_lo_z, box_hi_x, box_hi_y, box_hi_z;
    AlignedVector<float> bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z;
    AlignedVector<float> index;
    AlignedVector<std::int32_t> degree, coef_begin, material;
    AlignedVector<float> coef;
    std::size_t count = 0;

    // One surface as compile lays it out (src/shapes/row_sink.hpp's default KindRows).
    struct Row {
        Vec3<float> center;
        float rows[9];             // L, row-major: world-to-object linear map
        Vec3<float> box_lo, box_hi;  // object-space clip box, lo < hi
        std::int32_t degree;       // 2 .. kMaxPolyDegree
        std::vector<float> coefficients;  // poly_term_count(degree), POV-Ray's order
        Bounds3f bounds;
    };

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, center_x, center_y, center_z, l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z, box_lo_x, box_lo_y,
                       box_lo_z, box_hi_x, box_hi_y, box_hi_z, bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y,
                       bound_hi_z, index, degree, coef_begin, material);
        coef.clear();
    }
    // Rows in index order: row i's coefficients are appended.
    void set(std::size_t i, const Row& r, std::int32_t mat) {
        center_x[i] = r.center.x, center_y[i] = r.center.y, center_z[i] = r.center.z;
        l0x[i] = r.rows[0], l0y[i] = r.rows[1], l0z[i] = r.rows[2];
        l1x[i] = r.rows[3], l1y[i] = r.rows[4], l1z[i] = r.rows[5];
        l2x[i] = r.rows[6], l2y[i] = r.rows[7], l2z[i] = r.rows[8];
        box_lo_x[i] = r.box_lo.x, box_lo_y[i] = r.box_lo.y, box_lo_z[i] = r.box_lo.z;
        box_hi_x[i] = r.box_hi.x, box_hi_y[i] = r.box_hi.y, box_hi_z[i] = r.box_hi.z;
        set_stored_bounds(*this, i, r.bounds);
        index[i] = static_cast<float>(i);
        degree[i] = r.degree;
        coef_begin[i] = static_cast<std::int32_t>(coef.size());
        coef.insert(coef.end(), r.coefficients.begin(), r.coefficients.end());
        material[i] = mat;
    }
};

}  // namespace lanecast
