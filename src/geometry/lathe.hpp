// SPDX-License-Identifier: Apache-2.0
// src/geometry/lathe.hpp — ray/lathe intersection over the lane type V, and lathe construction.
//
// A lathe is a surface of revolution: a profile of (r, y) points (r >= 0) turned about the
// object's y axis, POV-Ray's `lathe`. A linear_spline profile's segments are the frusta and
// annuli below; quadratic, cubic and Bézier profiles have curved segments (kLatheSpline,
// lathe_spline.hpp), and POV-Ray's sor cubic ones (kLatheCubic, sor.hpp), all in one kernel.
// Each straight segment sweeps a cone frustum, x^2 + z^2 = r(y)^2 with r(y) = r_at0 + slope y on
// its y range (a cylinder where slope = 0), or, when it is flat (y0 == y1), an annulus r_min <= sqrt(x^2 + z^2) <= r_max in
// the plane y = y0. A profile that starts and ends on the axis (or closes on itself) bounds a
// solid; an open one is a surface (a vase, a lampshade). Own frame as tori and prisms
// (own_frame.hpp): x = L (w - center), t unchanged, normals back by L^T.
//
// Kernel (one lathe broadcast, rays varying; one loop over the segments, the same for every
// lane; the frustum/annulus choice is per segment, uniform across the packet):
//  1. The slab of the profile's y range, cut to [t_min, t_limit], and the bounding cylinder
//     r <= r_max reject first (a packet with no live lane returns).
//  2. Frustum: along the ray, r(y(t)) = c0 + c1 t with c0 = r_at0 + slope o.y, c1 = slope d.y, so
//     a t^2 + 2 b t + c = 0 with a = d.x^2 + d.z^2 - c1^2, b = o.x d.x + o.z d.z - c0 c1,
//     c = o.x^2 + o.z^2 - c0^2, solved in double as the quadric kernel does (quadric.hpp: Kahan's
//     fma discriminant, Citardauq roots: stable as a -> 0, rays along a cylinder or a cone's
//     slant; double because the two nappes' roots meet at the apex); each root counts when its
//     y lies on the segment (where r(y) >= 0, so the other nappe of the double cone is never
//     taken). Neighbouring segments share their joint's float
//     y, so rays at a joint find one of them (test_lathe.cpp, "no crack"). Annulus: the plane's t and the radius test in
//     squares. The nearest accepted root of all segments wins (segment order on exact ties).
// The hit record's u, v carry the segment's unit meridian normal (n_radial, n_axial): the
// profile's tangent (dr, dy) turned to (dy, -dr). Shading rebuilds n_radial (x, 0, z)/rho +
// n_axial (0, 1, 0) at the hit (rho = its distance from the axis).
//
// Construction (double): at least 2 points, all finite with r >= 0; segments of zero length or
// lying on the axis (r0 = r1 = 0) are dropped, and at least one must remain.
#pragma once

#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "soa/transform.hpp"
#include "src/geometry/lathe_spline.hpp"
#include "src/geometry/own_frame.hpp"
#include "src/geometry/polynomial.hpp"
#include "src/geometry/profile_spline.hpp"
#include "src/geometry/quadric.hpp"
#include "src/internal_api.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace lanecast {

// ---- kernels ----------------------------------------------------------------------------------

// A cubic segment (POV-Ray's sor): x^2 + z^2 = P(s), s = y - y_min, on the segment's y range.
// Along the ray F(t) = x(t)^2 + z(t)^2 - P(s(t)) is a cubic; it is formed about the midpoint t_c
// of the ray's part inside the segment's slab and its bounding cylinder (so its coefficients stay
// the size of the segment however far the ray starts) and its first root on that part is found
// by derivative isolation (polynomial.hpp; a tangent ray's double root counts). The part is
// widened by 2^-18 of itself each way, so a root at a joint, where the two segments' cubics
// round differently, is found by one of them (the curve is C1 there, so either root is the
// joint's). The meridian normal is (2 rho, -P'(s)), normalised.
template <class V>
struct CubicSegmentHit {
    simd::mask_t<V> found;
    V t, n_radial, n_axial;
};
template <class V>
inline CubicSegmentHit<V> cubic_segment_hit(const LatheSoA& s, std::size_t e, const Vec3<V>& o, const Vec3<V>& d,
                                            const V& dd, const V& od, const V& oo, const V& inv_dy, const V& t_min,
                                            const V& t_max, const simd::mask_t<V>& live) noexcept {
    const V inf = lit<V>(std::numeric_limits<double>::infinity());
    const V y_min(s.seg_y_min[e]);
    CubicSegmentHit<V> h{simd::mask_of<V>(false), inf, V(0), V(1)};
    // The slab (a horizontal ray inside it: the whole line), then the cylinder r <= r_max.
    const LatheSegmentPart<V> seg = lathe_segment_part<V>(y_min, V(s.seg_y_max[e]), V(s.seg_r_max[e]) * lit<V>(1.000001), o, d,
                                                          inv_dy, dd, od, oo, t_min, t_max, live);
    const simd::mask_t<V> part = seg.live;
    const V lo = seg.lo, hi = seg.hi;
    if (simd::none(part)) return h;
    const V t_c = simd::select(part, V(0.5f) * (lo + hi), V(0));
    const V half = simd::select(part, V(0.5f) * (hi - lo) * lit<V>(1.0 + 0x1p-18), V(0));
    const V px = simd::fma(t_c, d.x, o.x), pz = simd::fma(t_c, d.z, o.z), s0 = simd::fma(t_c, d.y, o.y) - y_min;
    const V c0(s.seg_c0[e]), c1(s.seg_c1[e]), c2(s.seg_c2[e]), c3(s.seg_c3[e]);
    // P(s0 + d.y u) = e0 + e1 u + e2 u^2 + e3 u^3 (Taylor at s0).
    const V e0 = simd::fma(simd::fma(simd::fma(c3, s0, c2), s0, c1), s0, c0);
    const V e1 = d.y * simd::fma(simd::fma(V(3) * c3, s0, V(2) * c2), s0, c1);
    const V e2 = d.y * d.y * simd::fma(V(3) * c3, s0, c2);
    const V e3 = d.y * d.y * d.y * c3;
    const V a0 = simd::fma(px, px, pz * pz), a1 = V(2) * simd::fma(px, d.x, pz * d.z);
    const V coef[4] = {a0 - e0, a1 - e1, dd - e2, simd::neg(e3)};
    const V mag[4] = {a0 + simd::abs(e0), simd::abs(a1) + simd::abs(e1), dd + simd::abs(e2), simd::abs(e3)};
    const auto touch_error = [&](const V& x, const V&) { return lit<V>(64 * 0x1p-24) * poly_value<3>(mag, simd::abs(x)); };
    const PolyRoot<V> r = polynomial_first_root<3>(coef, simd::neg(half), half, touch_error);
    h.found = part && r.found;
    const V u = simd::select(h.found, r.x, V(0));
    h.t = t_c + u;
    h.found = h.found && (h.t >= t_min) && (h.t <= t_max);
    const V x = simd::fma(u, d.x, px), z = simd::fma(u, d.z, pz), sh = simd::fma(u, d.y, s0);
    const V nr = V(2) * simd::sqrt(simd::fma(x, x, z * z));
    const V na = simd::neg(simd::fma(simd::fma(V(3) * c3, sh, V(2) * c2), sh, c1));
    const V len = simd::sqrt(simd::fma(nr, nr, na * na));
    const simd::mask_t<V> has = len > V(0);
    h.n_radial = simd::select(has, nr / simd::select(has, len, V(1)), V(0));
    h.n_axial = simd::select(has, na / simd::select(has, len, V(1)), V(1));
    return h;
}

// A frustum segment's nearest root in [t_min, t_max] (+Inf where none). The double cone's
// quadratic is formed about the middle of the ray's part in the segment's slab and cylinder and
// solved in double (float lanes widened, soa/lanes/widen.hpp): near the apex the two nappes
// meet, and so do their roots, about 2 rho / |c1| apart at the crossing's radius rho; the
// discriminant is (rho / size)^2 of its terms there, below float's rounding for a ray passing
// near a pole (a profile point on the axis) or crossing a nearly flat segment, where it turns
// negative and the ray passes through (tests/test_lathe.cpp, "near a pole").
template <class W>
inline W frustum_segment_t_in(const LatheSoA& s, std::size_t e, const Vec3<W>& o, const Vec3<W>& d, const W& t_min,
                              const W& t_max, const simd::mask_t<W>& live) noexcept {
    const W inf(std::numeric_limits<double>::infinity());
    const W y_min(double(s.seg_y_min[e])), y_max(double(s.seg_y_max[e]));
    const W dd = simd::fma(d.x, d.x, d.z * d.z);
    const LatheSegmentPart<W> seg = lathe_segment_part<W>(
        y_min, y_max, W(double(s.seg_r_max[e]) * (1 + 0x1p-20)), o, d, W(1) / d.y, dd, simd::fma(o.x, d.x, o.z * d.z),
        simd::fma(o.x, o.x, o.z * o.z), t_min, t_max, live);
    if (simd::none(seg.live)) return inf;
    // About the part's middle t_c: p = o + t_c d, u = t - t_c.
    const W t_c = simd::select(seg.live, W(0.5) * (seg.lo + seg.hi), W(0));
    const Vec3<W> p{simd::fma(t_c, d.x, o.x), simd::fma(t_c, d.y, o.y), simd::fma(t_c, d.z, o.z)};
    const W od = simd::fma(p.x, d.x, p.z * d.z), oo = simd::fma(p.x, p.x, p.z * p.z);
    const W slope(double(s.seg_slope[e]));
    const W c0 = simd::fma(slope, p.y, W(double(s.seg_r_at0[e])));
    const W c1 = slope * d.y;
    const RayQuadratic<W> q{simd::fma(simd::neg(c1), c1, dd), simd::fma(simd::neg(c0), c1, od), simd::fma(simd::neg(c0), c0, oo)};
    const RootCandidates<W> r = quadratic_candidates_stable(q);
    const W ya = simd::fma(r.t0, d.y, p.y), yb = simd::fma(r.t1, d.y, p.y);
    const W ta = t_c + r.t0, tb = t_c + r.t1;
    const simd::mask_t<W> ok0 = seg.live && r.ok0 && (ta >= t_min) && (ya >= y_min) && (ya <= y_max);
    const simd::mask_t<W> ok1 = seg.live && r.ok1 && (tb >= t_min) && (yb >= y_min) && (yb <= y_max);
    return simd::min(simd::select(ok0, ta, inf), simd::select(ok1, tb, inf));
}
template <class V>
inline V frustum_segment_t(const LatheSoA& s, std::size_t e, const Vec3<V>& o, const Vec3<V>& d, const V& t_min,
                           const V& t_max, const simd::mask_t<V>& live) noexcept {
    using W = simd::double_part_t<V>;
    constexpr int kParts = simd::kDoubleParts<V>;
    W t[kParts];
    const V live_v = simd::select(live, V(1), V(0));
    [&]<int... Part>(std::integer_sequence<int, Part...>) {
        const auto part = [&]<int P>(std::integral_constant<int, P>) {
            using simd::widen;
            t[P] = frustum_segment_t_in<W>(s, e, {widen<P>(o.x), widen<P>(o.y), widen<P>(o.z)},
                                           {widen<P>(d.x), widen<P>(d.y), widen<P>(d.z)}, widen<P>(t_min),
                                           widen<P>(t_max), widen<P>(live_v) != W(0));
        };
        (part(std::integral_constant<int, Part>{}), ...);
    }(std::make_integer_sequence<int, kParts>{});
    // A root just below t_min in double may round up to it: compare again in float.
    const V tf = simd::narrow<V>(t);
    return simd::select(tf >= t_min, tf, V(std::numeric_limits<float>::infinity()));
}

template <class V>
inline HitCandidate<V> lathe_candidate(const RayPacket<V>& ray, const LatheSoA& s, std::size_t i,
                                       const V& t_limit) noexcept {
    const V inf = lit<V>(std::numeric_limits<double>::infinity());
    const ObjectFrame<V> fr = object_frame_at<V>(s, i);
    const Vec3<V> o = apply_rows(fr, ray.org - fr.center);
    const Vec3<V> d = apply_rows(fr, ray.dir);
    // 1. The slab of the profile's y range, as the prism's.
    const V y_lo = column_broadcast<V>(s.y_lo, i), y_hi = column_broadcast<V>(s.y_hi, i);
    const YSlab<V> slab = y_slab(o, d, y_lo, y_hi);
    const V inv_dy = slab.inv_dy, t0 = slab.t0, t1 = slab.t1;  // inv_dy: +-Inf (annuli: NaN t) where d.y == 0
    HitCandidate<V> c{(simd::max(t0, ray.t_min) <= simd::min(t1, t_limit)) && simd::is_finite(o.x) &&
                            simd::is_finite(o.z) && simd::is_finite(d.x) && simd::is_finite(d.z),
                        inf, V(0), V(0)};
    if (simd::none(c.found)) return c;
    // ... and the bounding cylinder x^2 + z^2 <= r_max^2 (padded by 1e-6 of r_max against
    // rounding): lanes whose line misses it are dead (discriminant od^2 - dd (oo - r^2) < 0; a
    // line parallel to the axis, dd = 0, misses when it runs outside).
    const V dd = simd::fma(d.x, d.x, d.z * d.z);
    const V od = simd::fma(o.x, d.x, o.z * d.z);
    const V oo = simd::fma(o.x, o.x, o.z * o.z);
    {
        const V r_bound = column_broadcast<V>(s.r_max, i) * lit<V>(1.000001);
        const V c_bound = bound_cylinder_c(r_bound, oo);
        c.found = c.found && (quadric_difference_of_products(od, od, dd, c_bound) >= V(0)) &&
                  ((dd > V(0)) || (c_bound <= V(0)));
        if (simd::none(c.found)) return c;
    }
    // 2. The segments (the per-ray parts of the frustum quadratic are dd, od, oo above).
    V best = inf, n_radial = V(0), n_axial = V(0);
    const auto first = static_cast<std::size_t>(s.segment_begin[i]);
    const std::size_t last = first + static_cast<std::size_t>(s.segment_count[i]);
    for (std::size_t e = first; e < last; ++e) {
        const V y_min(s.seg_y_min[e]);
        simd::mask_t<V> take;
        V t, seg_radial(s.seg_n_radial[e]), seg_axial(s.seg_n_axial[e]);
        if (s.seg_type[e] == kLatheAnnulus) {
            // Annulus in the plane y = y_min.
            t = (y_min - o.y) * inv_dy;
            const V x = simd::fma(t, d.x, o.x), z = simd::fma(t, d.z, o.z);
            const V rho2 = simd::fma(x, x, z * z);
            const V r_min(s.seg_r_min[e]), r_max(s.seg_r_max[e]);
            take = simd::is_finite(t) && (t >= ray.t_min) && (t < best) && (rho2 >= r_min * r_min) &&
                   (rho2 <= r_max * r_max);
        } else if (s.seg_type[e] == kLatheFrustum) {
            t = frustum_segment_t(s, e, o, d, ray.t_min, simd::min(best, t_limit), c.found);
            take = (t < best);
        } else if (s.seg_type[e] == kLatheSpline) {
            const SplineSegmentHit<V> h = spline_segment_hit(s, e, o, d, ray.t_min, simd::min(best, t_limit), c.found);
            t = h.t, take = h.found && (t < best);
            seg_radial = h.n_radial, seg_axial = h.n_axial;
        } else {
            const CubicSegmentHit<V> h = cubic_segment_hit(s, e, o, d, dd, od, oo, inv_dy, ray.t_min,
                                                           simd::min(best, t_limit), c.found);
            t = h.t, take = h.found && (t < best);
            seg_radial = h.n_radial, seg_axial = h.n_axial;
        }
        best = simd::select(take, t, best);
        n_radial = simd::select(take, seg_radial, n_radial);
        n_axial = simd::select(take, seg_axial, n_axial);
    }
    c.found = c.found && simd::is_finite(best) && (best <= t_limit);
    c.t = simd::select(c.found, best, V(0));
    c.u = n_radial;
    c.v = n_axial;
    return c;
}

template <class V>
inline void intersect_lathe(const LatheSoA& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                            HitPacket<V>& hit) noexcept {
    accept_candidate(hit, lathe_candidate(ray, s, i, hit.t), i, kind);
}

template <class V>
inline simd::mask_t<V> occluded_lathe(const LatheSoA& s, std::size_t i, const RayPacket<V>& ray) noexcept {
    return lathe_candidate(ray, s, i, ray.t_max).found;
}

// Unit world-space normal at world point p from the hit record's meridian normal (u, v).
template <class V>
inline Vec3<V> lathe_normal(const ObjectFrame<V>& rows, const Vec3<V>& center, const Vec3<V>& p, const V& u,
                            const V& v) noexcept {
    const Vec3<V> x = apply_rows(rows, p - center);
    const V rho = simd::sqrt(simd::fma(x.x, x.x, x.z * x.z));
    const simd::mask_t<V> off_axis = rho > V(0);
    const V k = simd::select(off_axis, u / simd::select(off_axis, rho, V(1)), V(0));
    Vec3<V> n{k * x.x, v, k * x.z};
    // On the axis with no axial part (a degenerate point): +y rather than a zero vector.
    n.y = simd::select(off_axis || (v != V(0)), n.y, V(1));
    return normalize(rows.l0 * n.x + rows.l1 * n.y + rows.l2 * n.z);
}

struct LatheKind {
    using Table = LatheSoA;
    static constexpr const char* name = "lathe";
    static constexpr bool bounded = true;

    template <class V>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        intersect_lathe(s, i, kind, ray, hit);
    }
    template <class V>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return occluded_lathe(s, i, ray);
    }
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>& p, const V& u, const V& v) noexcept {
        const Vec3<V> center{simd::gather<V>(s.center_x.data(), prim), simd::gather<V>(s.center_y.data(), prim),
                             simd::gather<V>(s.center_z.data(), prim)};
        return lathe_normal(object_frame_rows_gather<V>(s, prim), center, p, u, v);
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept { return stored_bounds(s, i); }
};

// ---- construction (double, scene compile time) -------------------------------------------------

struct LatheSegment {
    double y_min, y_max, r_at0, slope, r_min, r_max, n_radial, n_axial;
    std::int32_t type;  // kLatheFrustum, kLatheAnnulus, kLatheCubic, kLatheSpline
    double c[4];        // kLatheCubic: r^2 = c0 + c1 s + c2 s^2 + c3 s^3, s = y - y_min
    float ctrl_r[4], ctrl_y[4];  // kLatheSpline: the Bézier's controls
};

struct LathePrimitive {
    Vec3<double> center{0, 0, 0};
    Affine3 to_object;  // world-to-object linear map (translation unused)
    double y_lo = 0, y_hi = 0, r_max = 0;
    std::vector<LatheSegment> segments;
    std::vector<std::pair<double, double>> profile;  // the (r, y) points as given
    Bounds3f bounds;
};

// The lathe of the (r, y) profile placed by object_to_world. Throws std::invalid_argument unless
// there are at least 2 points, all finite with r >= 0, at least one segment remains once those
// of zero length or on the axis are dropped, and the transform is invertible.
inline LathePrimitive make_lathe(const std::vector<std::pair<double, double>>& profile, const Affine3& object_to_world) {
    if (!object_to_world.invertible()) throw std::invalid_argument("transform is singular or not finite");
    if (profile.size() < 2)
        throw std::invalid_argument("a lathe profile needs at least 2 points, got " + std::to_string(profile.size()));
    for (const auto& [r, y] : profile) {
        if (!(std::isfinite(r) && std::isfinite(y))) throw std::invalid_argument("lathe profile points must be finite");
        if (r < 0) throw std::invalid_argument("lathe profile radii must be >= 0");
    }
    LathePrimitive l;
    l.profile = profile;
    l.center = object_to_world.translation();
    l.to_object = inverse_linear_part(object_to_world);
    const auto to_f = [](double x) { return static_cast<double>(static_cast<float>(x)); };
    double r_max_all = 0;
    l.y_lo = std::numeric_limits<double>::infinity(), l.y_hi = -l.y_lo;
    for (std::size_t k = 0; k + 1 < profile.size(); ++k) {
        const double r0 = to_f(profile[k].first), y0 = to_f(profile[k].second);
        const double r1 = to_f(profile[k + 1].first), y1 = to_f(profile[k + 1].second);
        if ((r0 == r1 && y0 == y1) || (r0 == 0 && r1 == 0)) continue;
        LatheSegment g{};
        g.y_min = std::min(y0, y1), g.y_max = std::max(y0, y1);
        const bool flat = y0 == y1;
        g.type = flat ? kLatheAnnulus : kLatheFrustum;
        g.slope = flat ? 0.0 : (r1 - r0) / (y1 - y0);
        g.r_at0 = flat ? 0.0 : r0 - g.slope * y0;
        g.r_min = std::min(r0, r1), g.r_max = std::max(r0, r1);
        const double dr = r1 - r0, dy = y1 - y0, len = std::hypot(dr, dy);
        g.n_radial = dy / len, g.n_axial = -dr / len;
        l.segments.push_back(g);
        r_max_all = std::max(r_max_all, g.r_max);
        l.y_lo = std::min(l.y_lo, g.y_min), l.y_hi = std::max(l.y_hi, g.y_max);
    }
    if (l.segments.empty())
        throw std::invalid_argument("a lathe profile needs a segment off the axis with non-zero length");
    l.r_max = r_max_all;
    l.bounds = placed_box_bounds(object_to_world, {-r_max_all, l.y_lo, -r_max_all}, {r_max_all, l.y_hi, r_max_all});
    return l;
}

// The lathe of a spline profile of (r, y) points (POV-Ray's lathe splines), placed by
// object_to_world:
//   linear:    the polyline (make_lathe);
//   quadratic: a guide point, then the on-curve points (at least 3 in all); each segment runs
//              between consecutive on-curve points, its start tangent half the difference of
//              its neighbours;
//   cubic:     a control point, the on-curve points, a control point (at least 4): Catmull-Rom;
//   bezier:    groups of four (start, two controls, end); a group's start may repeat the previous
//              end (within 1e-9 of the profile's size, then made equal) or begin a new piece.
// Radii are >= 0 at the given points; where a spline dips below 0 between them the surface turns
// as |r|. Throws std::invalid_argument naming the first rule broken.
LANECAST_INTERNAL_API LathePrimitive make_spline_lathe(const std::vector<std::pair<double, double>>& points,
                                                       ProfileSpline spline, const Affine3& object_to_world);

// A table of the given lathes (tests, benchmarks, the scene compiler).
inline LatheSoA lathe_table(const std::vector<LathePrimitive>& lathes, const std::vector<std::int32_t>& materials) {
    LatheSoA s;
    s.resize(lathes.size());
    std::size_t segments = 0;
    for (const LathePrimitive& l : lathes) segments += l.segments.size();
    s.resize_segments(segments);
    std::size_t next = 0;
    for (std::size_t i = 0; i < lathes.size(); ++i) {
        const LathePrimitive& l = lathes[i];
        store_object_frame(s, i, l.center, l.to_object);
        s.y_lo[i] = float(l.y_lo), s.y_hi[i] = float(l.y_hi), s.r_max[i] = float(l.r_max);
        s.bound_lo_x[i] = l.bounds.lo.x, s.bound_lo_y[i] = l.bounds.lo.y, s.bound_lo_z[i] = l.bounds.lo.z;
        s.bound_hi_x[i] = l.bounds.hi.x, s.bound_hi_y[i] = l.bounds.hi.y, s.bound_hi_z[i] = l.bounds.hi.z;
        s.segment_begin[i] = static_cast<std::int32_t>(next);
        s.segment_count[i] = static_cast<std::int32_t>(l.segments.size());
        s.material[i] = i < materials.size() ? materials[i] : 0;
        for (const LatheSegment& g : l.segments) {
            s.seg_y_min[next] = float(g.y_min), s.seg_y_max[next] = float(g.y_max);
            s.seg_r_at0[next] = float(g.r_at0), s.seg_slope[next] = float(g.slope);
            s.seg_r_min[next] = float(g.r_min), s.seg_r_max[next] = float(g.r_max);
            s.seg_n_radial[next] = float(g.n_radial), s.seg_n_axial[next] = float(g.n_axial);
            s.seg_type[next] = g.type;
            s.seg_c0[next] = float(g.c[0]), s.seg_c1[next] = float(g.c[1]), s.seg_c2[next] = float(g.c[2]);
            s.seg_c3[next] = float(g.c[3]);
            for (int k = 0; k < 4; ++k) s.seg_ctrl_r[k][next] = g.ctrl_r[k], s.seg_ctrl_y[k][next] = g.ctrl_y[k];
            ++next;
        }
    }
    return s;
}

}  // namespace lanecast
