// SPDX-License-Identifier: Apache-2.0
// src/geometry/lathe_spline.hpp — a lathe's spline segment (POV-Ray's lathe with quadratic, cubic
// and Bézier splines): ray intersection over the lane type V, in double precision.
//
// A spline segment is a planar cubic Bézier (r(s), y(s)), s in [0, 1], in the meridian plane,
// turned about the y axis (quadratic and Catmull-Rom segments are converted to Bézier at
// construction, lathe_spline_build.cpp). Along a ray, rho^2(u) = dd u^2 + 2 od u + oo (u the ray
// parameter about t_c, the middle of the ray's part inside the segment's slab and bounding
// cylinder) and y(u) = p.y + d.y u; a hit is an s with a u such that r(s)^2 = rho^2(u) and
// y(s) = y(u). Eliminating u (u = g / d.y, g = y(s) - p.y):
//   F(s) = d.y^2 r(s)^2 - dd g(s)^2 - 2 od d.y g(s) - oo d.y^2 = 0,
// of degree 6 in s (POV-Ray's equation, Compute_Lathe / intersect_lathe). Every root of F on
// [0, 1] is found (polynomial.hpp's polynomial_roots; a tangent ray's double root counts), and
// the nearest u >= t_min of them wins. How u follows from a root s decides the accuracy:
//  * steep rays (d.y^2 >= dd): u = g(s) / d.y, well conditioned;
//  * the others: u = g(s) / d.y loses everything as d.y -> 0, where F's roots come in close
//    pairs (a horizontal ray meets the surface twice at the same s, entering and leaving). The
//    ray instead is split into its two halves about its closest approach to the axis, u = u* +-
//    q(s), q = sqrt((r(s)^2 - h^2) / dd) (h the ray's distance from the axis), and each root s of
//    F is refined by Newton's method on each half's equation G+-(s) = y(s) - y* -+ d.y q(s) = 0
//    (y* the ray's height at u*), whose roots are simple where F's pair is close; a refined s
//    counts where |G| is within a rounding bound. Both halves are refined from every root, so a
//    pair that F's solver sees as one (touch) still yields its entry and its exit.
// Float lanes are widened (soa/lanes/widen.hpp): in float a near-double root of a degree-6
// polynomial is good to the square root of 2^-24, 2e-4 of the segment, a visible seam; in double
// to 1e-8. Joints: the neighbouring segments share their end control points (float), and s runs
// over [-2^-36, 1 + 2^-36], so a ray through a joint finds one of them.
//
// The hit's meridian normal (the lathe's u, v): the tangent (r'(s), y'(s)) turned to (y', -r'),
// normalised, as the lathe's straight segments (lathe.hpp).
#pragma once

#include "soa/lanes.hpp"
#include "soa/primitives.hpp"
#include "soa/vec3.hpp"
#include "src/geometry/polynomial.hpp"
#include "src/geometry/quadric.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

namespace lanecast {

// oo - r^2 of a bounding cylinder r, lowered by 2^-19 oo: oo = x^2 + z^2 of a far origin carries a
// rounding error of a few ulp(oo), which moves the cylinder's entry and exit t by more than the
// gap between the cylinder and a surface that touches it (a sor's widest ring, where the curve
// meets its segment's r_max): without the margin a ray crossing the surface there starts its part
// past the crossing and passes through.
template <class V>
inline V bound_cylinder_c(const V& r_bound, const V& oo) noexcept {
    return simd::fma(simd::neg(r_bound), r_bound, oo) - lit<V>(0x1p-19) * oo;
}

// The part [lo, hi] of the ray inside a segment's slab y_min <= y <= y_max (for a horizontal ray
// inside it, the whole line) and its bounding cylinder x^2 + z^2 <= r_bound^2, cut to [t_min,
// t_max]; `live` where it is not empty. dd, od, oo: the ray's d.x^2 + d.z^2, o.x d.x + o.z d.z,
// o.x^2 + o.z^2. Shared by the lathe's curved and straight segments (lathe.hpp): their
// equations are formed about the part's middle, so their coefficients stay the segment's size
// however far the ray starts.
template <class V>
struct LatheSegmentPart {
    simd::mask_t<V> live;
    V lo, hi;
};
template <class V>
inline LatheSegmentPart<V> lathe_segment_part(const V& y_min, const V& y_max, const V& r_bound, const Vec3<V>& o,
                                              const Vec3<V>& d, const V& inv_dy, const V& dd, const V& od, const V& oo,
                                              const V& t_min, const V& t_max, const simd::mask_t<V>& live) noexcept {
    const V inf(std::numeric_limits<simd::scalar_t<V>>::infinity());
    const simd::mask_t<V> level = d.y == V(0);
    const simd::mask_t<V> in_slab = (o.y >= y_min) && (o.y <= y_max);
    const V ta = (y_min - o.y) * inv_dy, tb = (y_max - o.y) * inv_dy;
    V lo = simd::select(level, simd::select(in_slab, simd::neg(inf), inf), simd::min(ta, tb));
    V hi = simd::select(level, simd::select(in_slab, inf, simd::neg(inf)), simd::max(ta, tb));
    const V c_bound = bound_cylinder_c(r_bound, oo);
    const V disc = quadric_difference_of_products(od, od, dd, c_bound);
    const V root = simd::sqrt(simd::max(disc, V(0)));
    const simd::mask_t<V> moving = dd > V(0);
    const V inv_dd = V(1) / simd::select(moving, dd, V(1));
    lo = simd::select(moving, simd::max(lo, (simd::neg(od) - root) * inv_dd), lo);
    hi = simd::select(moving, simd::min(hi, (root - od) * inv_dd), hi);
    lo = simd::max(lo, t_min), hi = simd::min(hi, t_max);
    const simd::mask_t<V> part = live && (disc >= V(0)) && (moving || (c_bound <= V(0))) && (lo <= hi) &&
                                 simd::is_finite(lo) && simd::is_finite(hi);
    return {part, lo, hi};
}

template <class V>
struct SplineSegmentHit {
    simd::mask_t<V> found;
    V t, n_radial, n_axial;
};

// The power form a0 + a1 s + a2 s^2 + a3 s^3 of the Bézier with controls b.
inline void bezier_power_form(const double (&b)[4], double (&a)[4]) noexcept {
    a[0] = b[0];
    a[1] = 3 * (b[1] - b[0]);
    a[2] = 3 * (b[0] - 2 * b[1] + b[2]);
    a[3] = b[3] - b[0] + 3 * (b[1] - b[2]);
}

// Segment e of s against rays (o, d) in the lathe's frame, in double lanes W.
template <class W>
inline SplineSegmentHit<W> spline_segment_hit_in(const LatheSoA& s, std::size_t e, const Vec3<W>& o, const Vec3<W>& d,
                                                 const W& t_min, const W& t_max,
                                                 const simd::mask_t<W>& live) noexcept {
    using M = simd::mask_t<W>;
    const W inf(std::numeric_limits<double>::infinity());
    SplineSegmentHit<W> h{simd::mask_of<W>(false), inf, W(0), W(1)};
    // The part of the ray inside the segment's slab and its bounding cylinder (the controls' hull
    // holds the curve).
    const W dd = simd::fma(d.x, d.x, d.z * d.z);
    const LatheSegmentPart<W> seg = lathe_segment_part<W>(
        W(double(s.seg_y_min[e])), W(double(s.seg_y_max[e])), W(double(s.seg_r_max[e]) * (1 + 0x1p-20)), o, d, W(1) / d.y, dd,
        simd::fma(o.x, d.x, o.z * d.z), simd::fma(o.x, o.x, o.z * o.z), t_min, t_max, live);
    if (simd::none(seg.live)) return h;
    const M part = seg.live;
    const W lo = seg.lo, hi = seg.hi;
    const W t_c = simd::select(part, W(0.5) * (lo + hi), W(0));
    const Vec3<W> p{simd::fma(t_c, d.x, o.x), simd::fma(t_c, d.y, o.y), simd::fma(t_c, d.z, o.z)};
    const W od = simd::fma(p.x, d.x, p.z * d.z), oo = simd::fma(p.x, p.x, p.z * p.z);
    // The segment's power forms (exact enough in double: float controls times small integers).
    double rb[4], yb[4], ra[4], ya[4];
    for (int k = 0; k < 4; ++k) rb[k] = s.seg_ctrl_r[k][e], yb[k] = s.seg_ctrl_y[k][e];
    bezier_power_form(rb, ra);
    bezier_power_form(yb, ya);
    double rr[7] = {}, rr_mag[7] = {};  // r(s)^2 and its terms' magnitudes
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) rr[i + j] += ra[i] * ra[j], rr_mag[i + j] += std::fabs(ra[i] * ra[j]);
    // g(s) = y(s) - p.y and g^2, per lane.
    const W raw[4] = {W(ra[0]), W(ra[1]), W(ra[2]), W(ra[3])};
    const W yaw[4] = {W(ya[0]), W(ya[1]), W(ya[2]), W(ya[3])};
    const W g0 = W(ya[0]) - p.y;
    const W ga[4] = {g0, W(ya[1]), W(ya[2]), W(ya[3])};
    W gg[7], gg_mag[7];
    for (int k = 0; k <= 6; ++k) gg[k] = W(0), gg_mag[k] = W(0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const W term = ga[i] * ga[j];
            gg[i + j] = gg[i + j] + term, gg_mag[i + j] = gg_mag[i + j] + simd::abs(term);
        }
    const W dy2 = d.y * d.y, lin = W(2) * od * d.y;
    W F[7], F_mag[7];
    for (int k = 0; k <= 6; ++k) {
        F[k] = simd::fma(dy2, W(rr[k]), simd::neg(dd * gg[k]));
        F_mag[k] = simd::fma(dy2, W(rr_mag[k]), dd * gg_mag[k]);
        if (k <= 3) F[k] = simd::fma(simd::neg(lin), ga[k], F[k]), F_mag[k] = simd::fma(simd::abs(lin), simd::abs(ga[k]), F_mag[k]);
    }
    F[0] = simd::fma(simd::neg(oo), dy2, F[0]), F_mag[0] = simd::fma(oo, dy2, F_mag[0]);
    const auto touch_error = [&](const W& x, const W&) { return W(256 * 0x1p-53) * poly_value<6>(F_mag, simd::abs(x)); };
    const W s_lo(-0x1p-36), s_hi(1 + 0x1p-36);
    const PolyRoots<W, 6> roots =
        polynomial_roots<6>(F, simd::select(part, s_lo, W(1)), simd::select(part, s_hi, W(0)), touch_error);
    // The halves about the closest approach (flat rays): u*, h^2 = cross^2 / dd, y*.
    const M steep = dy2 >= dd;
    const M flat = part && simd::mask_not(steep);
    const W dd_safe = simd::select(flat, dd, W(1));
    const W u_star = simd::neg(od) / dd_safe;
    const W cross = simd::fma(p.x, d.z, simd::neg(p.z * d.x));
    const W h2 = cross * cross / dd_safe;
    const W y_star = simd::fma(d.y, u_star, p.y);
    const double extent = std::max({std::fabs(double(s.seg_y_min[e])), std::fabs(double(s.seg_y_max[e])),
                                    double(s.seg_r_max[e])});
    const W g_tolerance(0x1p-30 * extent);
    const W dy_safe = simd::select(steep, d.y, W(1));
    W best = inf, best_s = W(0);
    const auto consider = [&](const M& ok, const W& u, const W& sk) {
        const W t = t_c + u;
        const M take = ok && simd::is_finite(t) && (t >= t_min) && (t <= t_max) && (t < best);
        best = simd::select(take, t, best);
        best_s = simd::select(take, sk, best_s);
    };
    for (int j = 0; j < PolyRoots<W, 6>::kSlots; ++j) {
        const M root = part && roots.found[j];
        if (simd::none(root)) continue;  // uniform: no lane has a root in this slot
        const W sk = roots.x[j];
        // Steep: u from the height.
        const M take_steep = root && steep;
        if (simd::any(take_steep)) consider(take_steep, poly_value<3>(ga, sk) / dy_safe, sk);
        const M take_flat = root && flat;
        if (simd::none(take_flat)) continue;
        for (const double side : {-1.0, 1.0}) {
            const W sgn(side);
            // The half's equation G(x) = y(x) - y* - sgn d.y q(x), its slope, q, w = r^2 - h^2, |r|.
            struct HalfValue {
                W G, slope, q, w, r_abs;
            };
            const auto half = [&](const W& x) {
                W r1, y1;
                const W r = poly_value_slope<3>(raw, x, r1);
                const W y = poly_value_slope<3>(yaw, x, y1);
                const W w = simd::fma(r, r, simd::neg(h2));
                const W q = simd::sqrt(simd::max(w, W(0)) / dd_safe);
                const M has_q = q > W(0);
                const W q1 = simd::select(has_q, r * r1 / (dd_safe * simd::select(has_q, q, W(1))), W(0));
                return HalfValue{y - y_star - sgn * d.y * q, y1 - sgn * d.y * q1, q, w, simd::abs(r)};
            };
            W x = sk;
            for (int it = 0; it < 4; ++it) {
                const HalfValue v = half(x);
                const W step = v.G / v.slope;
                x = simd::select(take_flat && simd::is_finite(step), x - step, x);
            }
            const HalfValue v = half(x);
            const M ok = take_flat && (x >= s_lo) && (x <= s_hi) && (v.w >= simd::neg(g_tolerance) * v.r_abs) &&
                         (simd::abs(v.G) <= g_tolerance);
            consider(ok, simd::fma(sgn, v.q, u_star), x);
        }
    }
    h.found = simd::is_finite(best);
    h.t = best;
    // The meridian normal at best_s.
    W r1, y1;
    poly_value_slope<3>(raw, best_s, r1);
    poly_value_slope<3>(yaw, best_s, y1);
    const W len = simd::sqrt(simd::fma(r1, r1, y1 * y1));
    const M has = len > W(0);
    h.n_radial = simd::select(has, y1 / simd::select(has, len, W(1)), W(0));
    h.n_axial = simd::select(has, simd::neg(r1) / simd::select(has, len, W(1)), W(1));
    return h;
}

// The same for float lanes: the rays widened to double, the result rounded back.
template <class V>
inline SplineSegmentHit<V> spline_segment_hit(const LatheSoA& s, std::size_t e, const Vec3<V>& o, const Vec3<V>& d,
                                              const V& t_min, const V& t_max, const simd::mask_t<V>& live) noexcept {
    using W = simd::double_part_t<V>;
    constexpr int kParts = simd::kDoubleParts<V>;
    W t[kParts], nr[kParts], na[kParts];
    simd::mask_t<W> found[kParts];
    const V live_v = simd::select(live, V(1), V(0));
    [&]<int... Part>(std::integer_sequence<int, Part...>) {
        const auto part = [&]<int P>(std::integral_constant<int, P>) {
            using simd::widen;
            const Vec3<W> ow{widen<P>(o.x), widen<P>(o.y), widen<P>(o.z)};
            const Vec3<W> dw{widen<P>(d.x), widen<P>(d.y), widen<P>(d.z)};
            const SplineSegmentHit<W> hw = spline_segment_hit_in<W>(s, e, ow, dw, widen<P>(t_min), widen<P>(t_max),
                                                                    widen<P>(live_v) != W(0));
            found[P] = hw.found, t[P] = simd::select(hw.found, hw.t, W(0));
            nr[P] = hw.n_radial, na[P] = hw.n_axial;
        };
        (part(std::integral_constant<int, Part>{}), ...);
    }(std::make_integer_sequence<int, kParts>{});
    SplineSegmentHit<V> h;
    h.t = simd::narrow<V>(t);
    h.found = simd::narrow_mask<V>(found) && (h.t >= t_min) && (h.t <= t_max);
    h.n_radial = simd::narrow<V>(nr), h.n_axial = simd::narrow<V>(na);
    return h;
}

}  // namespace lanecast
