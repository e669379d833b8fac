// SPDX-License-Identifier: Apache-2.0
// src/geometry/own_frame.hpp — ObjectFrame, the object frame of kinds that keep one (prisms,
// lathes, blobs; torus.hpp's TorusFrame adds the tube radius): x = L (w - center), L the inverse
// of the object transform's linear part. A kernel maps the ray into the frame (t unchanged: the direction is
// mapped, not normalised) and normals come back by L^T ((T^-1)^T rule). Why a frame rather than
// folding the transform into the data: an affinely transformed prism or lathe is no longer one in
// world space (walls shear, circles become ellipses).
#pragma once

#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lanecast {

// The frame every lane of a kernel maps the ray into: x = L (w - center), L's rows l0, l1, l2.
template <class V>
struct ObjectFrame {
    Vec3<V> center;
    Vec3<V> l0, l1, l2;  // rows of the world-to-object linear map
};

// a . b in fma (three roundings instead of five).
template <class V>
inline V dot_fma(const Vec3<V>& a, const Vec3<V>& b) noexcept {
    return simd::fma(a.x, b.x, simd::fma(a.y, b.y, a.z * b.z));
}
// L v, one dot_fma per row, for any frame with rows l0, l1, l2 (ObjectFrame, TorusFrame).
template <class V, template <class> class Frame>
inline Vec3<V> apply_rows(const Frame<V>& f, const Vec3<V>& v) noexcept {
    return {dot_fma(f.l0, v), dot_fma(f.l1, v), dot_fma(f.l2, v)};
}

// The object frame of entry i of a table with center_* and l0*..l2* columns (prisms, lathes,
// blobs), broadcast; and its rows gathered per lane (normals need only L).
template <class V, class Table>
inline ObjectFrame<V> object_frame_at(const Table& s, std::size_t i) noexcept {
    return {{column_broadcast<V>(s.center_x, i), column_broadcast<V>(s.center_y, i), column_broadcast<V>(s.center_z, i)},
            {column_broadcast<V>(s.l0x, i), column_broadcast<V>(s.l0y, i), column_broadcast<V>(s.l0z, i)},
            {column_broadcast<V>(s.l1x, i), column_broadcast<V>(s.l1y, i), column_broadcast<V>(s.l1z, i)},
            {column_broadcast<V>(s.l2x, i), column_broadcast<V>(s.l2y, i), column_broadcast<V>(s.l2z, i)}};
}
template <class V, class Table>
inline ObjectFrame<V> object_frame_rows_gather(const Table& s, const simd::index_t<V>& prim) noexcept {
    using simd::gather;
    return {{V(0), V(0), V(0)},
            {gather<V>(s.l0x.data(), prim), gather<V>(s.l0y.data(), prim), gather<V>(s.l0z.data(), prim)},
            {gather<V>(s.l1x.data(), prim), gather<V>(s.l1y.data(), prim), gather<V>(s.l1z.data(), prim)},
            {gather<V>(s.l2x.data(), prim), gather<V>(s.l2y.data(), prim), gather<V>(s.l2z.data(), prim)}};
}
// A placed frame at compile time: center = the transform's translation, L = its linear part's
// inverse, stored in a table's center_* and l* columns.
template <class Table>
inline void store_object_frame(Table& s, std::size_t i, const Vec3<double>& center, const Affine3& to_object) noexcept {
    const auto& m = to_object.m;
    s.center_x[i] = float(center.x), s.center_y[i] = float(center.y), s.center_z[i] = float(center.z);
    s.l0x[i] = float(m[0][0]), s.l0y[i] = float(m[0][1]), s.l0z[i] = float(m[0][2]);
    s.l1x[i] = float(m[1][0]), s.l1y[i] = float(m[1][1]), s.l1z[i] = float(m[1][2]);
    s.l2x[i] = float(m[2][0]), s.l2y[i] = float(m[2][1]), s.l2z[i] = float(m[2][2]);
}

// The ray x = o + t d (object space) cut to the box [box_lo, box_hi]: [lo, hi] narrowed in place
// by the three slabs. A zero direction component gives +-Inf or NaN, which the min/max chain and
// the caller's final lo <= hi (and finiteness) test turn into an empty segment unless the origin
// lies inside that slab.
template <class V>
inline void clip_to_box(const Vec3<V>& o, const Vec3<V>& d, const Vec3<V>& box_lo, const Vec3<V>& box_hi, V& lo,
                        V& hi) noexcept {
    const auto slab = [&](const V& org, const V& dir, const V& b0, const V& b1) {
        const V inv_d = V(1) / dir;
        const V ta = (b0 - org) * inv_d, tb = (b1 - org) * inv_d;
        const simd::mask_t<V> flat = dir == V(0);
        const simd::mask_t<V> in = (org >= b0) && (org <= b1);
        const V near = simd::select(flat, simd::select(in, lo, hi + V(1)), simd::min(ta, tb));
        const V far = simd::select(flat, simd::select(in, hi, lo - V(1)), simd::max(ta, tb));
        lo = simd::max(lo, near);
        hi = simd::min(hi, far);
    };
    slab(o.x, d.x, box_lo.x, box_hi.x);
    slab(o.y, d.y, box_lo.y, box_hi.y);
    slab(o.z, d.z, box_lo.z, box_hi.z);
}

// The ray x = o + t d (object space) against the slab y_lo <= y <= y_hi: its planes' distances
// t_lo, t_hi (+-Inf or NaN where d.y == 0) and the interval [t0, t1] inside it (where d.y == 0:
// the whole line when o.y is inside, empty otherwise). inv_dy = 1 / d.y for other planes y = c.
template <class V>
struct YSlab {
    V inv_dy, t_lo, t_hi, t0, t1;
};
template <class V>
inline YSlab<V> y_slab(const Vec3<V>& o, const Vec3<V>& d, const V& y_lo, const V& y_hi) noexcept {
    const V inf = V(std::numeric_limits<simd::scalar_t<V>>::infinity());
    YSlab<V> s;
    s.inv_dy = V(1) / d.y;
    s.t_lo = (y_lo - o.y) * s.inv_dy, s.t_hi = (y_hi - o.y) * s.inv_dy;
    const simd::mask_t<V> flat = d.y == V(0);
    const simd::mask_t<V> inside = (o.y >= y_lo) && (o.y <= y_hi);
    s.t0 = simd::select(flat, simd::select(inside, simd::neg(inf), inf), simd::min(s.t_lo, s.t_hi));
    s.t1 = simd::select(flat, simd::select(inside, inf, simd::neg(inf)), simd::max(s.t_lo, s.t_hi));
    return s;
}

// L of object_to_world: the inverse of its linear part (callers check invertible() first).
inline Affine3 inverse_linear_part(const Affine3& object_to_world) noexcept {
    Affine3 linear = object_to_world;
    linear.m[0][3] = linear.m[1][3] = linear.m[2][3] = 0;
    return linear.inverse();
}

// World bounds of the object-space box [lo, hi] placed by object_to_world: its 8 corners, padded
// outward by 1e-6 of the box's size and magnitude (hit points are rounded off the surface) and
// rounded outward to float.
inline Bounds3f placed_box_bounds(const Affine3& object_to_world, const Vec3<double>& lo, const Vec3<double>& hi) noexcept {
    constexpr double inf = std::numeric_limits<double>::infinity();
    Vec3<double> wlo{inf, inf, inf}, whi{-inf, -inf, -inf};
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3<double> q =
            object_to_world.point({(corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z});
        wlo = {std::min(wlo.x, q.x), std::min(wlo.y, q.y), std::min(wlo.z, q.z)};
        whi = {std::max(whi.x, q.x), std::max(whi.y, q.y), std::max(whi.z, q.z)};
    }
    const double pad = 1e-6 * std::max({length(whi - wlo), std::fabs(wlo.x), std::fabs(wlo.y), std::fabs(wlo.z),
                                        std::fabs(whi.x), std::fabs(whi.y), std::fabs(whi.z)});
    const auto down = [](double x) { return std::nextafter(static_cast<float>(x), -std::numeric_limits<float>::infinity()); };
    const auto up = [](double x) { return std::nextafter(static_cast<float>(x), std::numeric_limits<float>::infinity()); };
    Bounds3f b;
    b.extend(Vec3<float>{down(wlo.x - pad), down(wlo.y - pad), down(wlo.z - pad)});
    b.extend(Vec3<float>{up(whi.x + pad), up(whi.y + pad), up(whi.z + pad)});
    return b;
}

}  // namespace lanecast
