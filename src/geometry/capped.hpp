// SPDX-License-Identifier: Apache-2.0
// src/geometry/capped.hpp — the kernel of the capped cylinder and cone (POV-Ray's `cylinder` and
// `cone`, with `open`), written once over the lane type V, and their construction.
//
// Each shape keeps its own frame (own_frame.hpp): x = L (w - center) maps it onto the canonical
// frustum x^2 + z^2 <= rho(y)^2, 0 <= y <= 1, rho(y) = 1 + m y (m = 0: the unit cylinder; the
// cone's base is its wider end, so -1 <= m <= 0 and rho stays in [0, 1]); any affine transform
// folds into L, and t is unchanged (the direction is mapped, not normalised). The method is
// Roth's ray classification (S. D. Roth, "Ray casting for modeling solids", CGIP 18, 1982) on two
// convex-or-double-cone pieces, as Kay and Kajiya's slabs (SIGGRAPH 1986) do for boxes:
//  1. The ray's origin is moved along it to the point nearest the axis midpoint (0, 1/2, 0), so
//     the quadratic's coefficients stay small for far origins (t = shift + s).
//  2. The slab 0 <= y <= 1 gives the interval [s0, s1] (own_frame.hpp's y_slab).
//  3. The wall's solid Q(s) = a s^2 + 2 b s + c <= 0 (Q = x^2 + z^2 - rho(y)^2 along the ray)
//     is at most two intervals: [r0, r1] when a > 0 (the cylinder always has a >= 0), the two
//     rays (-inf, r0] and [r1, inf) when a < 0 (the cone's double cone, steeper than its
//     generators), a half-line where a = 0 and b != 0, everything or nothing where a = b = 0.
//     The roots are quadric.hpp's stable ones (c / q and q / a).
//  4. Closed: each wall interval is cut to the slab. The frustum within the slab is convex, so
//     at most one cut interval is non-empty (the second nappe of the double cone lies beyond the
//     apex, outside the slab); its ends are the entry and the exit, and whether an end is a cap
//     is read from which bound won the cut. The solid is watertight by construction: a ray
//     through a rim meets the cap or the wall, never a crack between them, since both come from
//     the same two numbers. Open: the wall's own crossings (the finite ends of its intervals)
//     that lie in the slab.
// The nearest end at or after t_min (and no farther than the current hit) is the hit. Lanes stay
// in lockstep (every step for every lane, selects only); NaN or Inf in the ray fails every
// acceptance test. The hit record's u, v carry the object-space (x, z) of a wall hit, or
// (0, -4) / (0, 4) for the base / top cap (|v| > 2 marks a cap, since |x|, |z| <= 1 on the
// wall); the normal is L^T (x, -m rho, z) on the wall (the gradient of Q, rho = sqrt(x^2 + z^2)
// there) and L^T (0, -+1, 0) on the caps.
#pragma once

#include "soa/bounds.hpp"
#include "soa/capped.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "soa/transform.hpp"
#include "src/geometry/own_frame.hpp"
#include "src/geometry/quadric.hpp"
#include "src/geometry/quartic.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace lanecast {

// ---- kernels ----------------------------------------------------------------------------------

// The ray in the canonical frame with its origin moved (t = shift + s), the slab interval, and
// the solid's entry and exit [lo, hi] in s (valid: lo < hi), with which end is a cap.
template <class V>
struct CappedSpan {
    Vec3<V> o, d;
    V shift;
    V lo, hi;
    simd::mask_t<V> valid, lo_cap, hi_cap, lo_top, hi_top;
    // The wall's crossings (ascending; inf where absent), for open shapes: in the slab or not.
    V w0, w1;
    simd::mask_t<V> w0_in, w1_in;
};

// Cone: rho varies (m = slope); a cylinder (Cone = false) skips the terms and cases of m.
template <bool Cone, class V>
inline CappedSpan<V> capped_span(const ObjectFrame<V>& fr, const V& slope, const RayPacket<V>& ray) noexcept {
    using M = simd::mask_t<V>;
    const V inf = lit<V>(std::numeric_limits<double>::infinity());
    const V ninf = simd::neg(inf);
    CappedSpan<V> sp;
    const Vec3<V> o0 = apply_rows(fr, ray.org - fr.center);
    sp.d = apply_rows(fr, ray.dir);
    // 1. The origin moved to the point nearest the axis midpoint (not where d.d over- or
    // underflows: then the unmoved origin serves).
    const Vec3<V> rel{o0.x, o0.y - lit<V>(0.5), o0.z};
    const V shift0 = simd::neg(dot_fma(rel, sp.d)) / dot_fma(sp.d, sp.d);
    sp.shift = simd::select(simd::is_finite(shift0), shift0, V(0));
    sp.o = {simd::fma(sp.shift, sp.d.x, o0.x), simd::fma(sp.shift, sp.d.y, o0.y), simd::fma(sp.shift, sp.d.z, o0.z)};
    const Vec3<V>& o = sp.o;
    const Vec3<V>& d = sp.d;
    // 2. The slab.
    const YSlab<V> slab = y_slab(o, d, V(0), V(1));
    // 3. The wall's quadratic and its intervals [i0, i1] u [j0, j1].
    RayQuadratic<V> e;
    if constexpr (Cone) {
        const V rho_o = simd::fma(slope, o.y, V(1)), rho_d = slope * d.y;
        e.a = simd::fma(d.x, d.x, simd::fma(d.z, d.z, simd::neg(rho_d * rho_d)));
        e.b = simd::fma(o.x, d.x, simd::fma(o.z, d.z, simd::neg(rho_o * rho_d)));
        e.c = simd::fma(o.x, o.x, simd::fma(o.z, o.z, simd::neg(rho_o * rho_o)));
    } else {
        e.a = simd::fma(d.x, d.x, d.z * d.z);
        e.b = simd::fma(o.x, d.x, o.z * d.z);
        e.c = simd::fma(o.x, o.x, simd::fma(o.z, o.z, V(-1)));
    }
    const RootCandidates<V> r = quadratic_candidates_stable(e);
    const V r0 = simd::min(r.t0, r.t1), r1 = simd::max(r.t0, r.t1);
    const M a_pos = e.a > V(0), a_zero = e.a == V(0);
    const M two = a_pos && r.ok0 && r.ok1;
    const M linear = a_zero && (e.b != V(0)) && r.ok0;  // the root c / q = -c / (2 b)
    const M all_line = a_zero && (e.b == V(0)) && (e.c <= V(0));
    V i0 = simd::select(two, r0, simd::select(all_line || (linear && (e.b > V(0))), ninf, simd::select(linear, r.t0, inf)));
    V i1 = simd::select(two, r1, simd::select(all_line || (linear && (e.b < V(0))), inf, simd::select(linear, r.t0, ninf)));
    V j0 = inf, j1 = ninf;
    if constexpr (Cone) {
        const M a_neg = e.a < V(0);
        const M outside_roots = a_neg && r.ok0 && r.ok1;
        const M everywhere = a_neg && simd::mask_not(r.ok0 && r.ok1);
        i0 = simd::select(outside_roots || everywhere, ninf, i0);
        i1 = simd::select(outside_roots, r0, simd::select(everywhere, inf, i1));
        j0 = simd::select(outside_roots, r1, j0);
        j1 = simd::select(outside_roots, inf, j1);
    }
    // 4. Closed: the wall intervals cut to the slab; the first non-empty one.
    const V k0 = simd::max(i0, slab.t0), k1 = simd::min(i1, slab.t1);
    const V m0 = simd::max(j0, slab.t0), m1 = simd::min(j1, slab.t1);
    const M first = k0 < k1;
    sp.lo = simd::select(first, k0, m0);
    sp.hi = simd::select(first, k1, m1);
    sp.valid = first || (m0 < m1);
    // An end is a cap where the slab bound it; which cap follows the direction along y.
    sp.lo_cap = slab.t0 >= simd::select(first, i0, j0);
    sp.hi_cap = slab.t1 <= simd::select(first, i1, j1);
    sp.lo_top = d.y < V(0);
    sp.hi_top = d.y > V(0);
    // Open: the wall's finite crossings, in the slab (inclusive).
    const auto in_slab = [&](const V& w) { return simd::is_finite(w) && (w >= slab.t0) && (w <= slab.t1); };
    if constexpr (Cone) {
        // Two roots either way (between them inside, or outside them inside), or a linear one.
        sp.w0 = simd::select(two || (e.a < V(0) && r.ok0 && r.ok1), r0, simd::select(linear, r.t0, inf));
        sp.w1 = simd::select(two || (e.a < V(0) && r.ok0 && r.ok1), r1, inf);
    } else {
        sp.w0 = simd::select(two, r0, inf);
        sp.w1 = simd::select(two, r1, inf);
    }
    sp.w0_in = in_slab(sp.w0);
    sp.w1_in = in_slab(sp.w1);
    return sp;
}

// The nearest accepted end of the span: t in [t_min, t_limit], with the hit record's (u, v).
template <bool Cone, class V>
inline HitCandidate<V> capped_candidate(const ObjectFrame<V>& fr, const V& slope, bool open, const RayPacket<V>& ray,
                                        const V& t_limit) noexcept {
    using M = simd::mask_t<V>;
    const CappedSpan<V> sp = capped_span<Cone>(fr, slope, ray);
    const V t_lo_end = sp.shift + sp.lo, t_hi_end = sp.shift + sp.hi;
    M take_lo, take_hi, cap, top;
    V s;
    if (open) {  // uniform: one shape for every lane
        const V t0 = sp.shift + sp.w0, t1 = sp.shift + sp.w1;
        take_lo = sp.w0_in && (t0 >= ray.t_min);
        take_hi = simd::mask_not(take_lo) && sp.w1_in && (t1 >= ray.t_min);
        s = simd::select(take_lo, sp.w0, sp.w1);
        cap = simd::mask_of<V>(false);
        top = cap;
    } else {
        take_lo = sp.valid && simd::is_finite(sp.lo) && (t_lo_end >= ray.t_min);
        take_hi = sp.valid && simd::mask_not(take_lo) && simd::is_finite(sp.hi) && (t_hi_end >= ray.t_min);
        s = simd::select(take_lo, sp.lo, sp.hi);
        cap = (take_lo && sp.lo_cap) || (take_hi && sp.hi_cap);
        top = (take_lo && sp.lo_top) || (take_hi && sp.hi_top);
    }
    const V t = sp.shift + s;
    HitCandidate<V> c;
    c.found = (take_lo || take_hi) && simd::is_finite(t) && (t <= t_limit);
    c.t = simd::select(c.found, t, V(0));
    const V x = simd::fma(s, sp.d.x, sp.o.x), z = simd::fma(s, sp.d.z, sp.o.z);
    c.u = simd::select(cap, V(0), x);
    c.v = simd::select(cap, simd::select(top, V(4), V(-4)), z);
    c.u = simd::select(c.found, c.u, V(0));
    c.v = simd::select(c.found, c.v, V(0));
    return c;
}

// Unit world-space normal from the hit record's (u, v) (see the header comment).
template <bool Cone, class V>
inline Vec3<V> capped_normal(const ObjectFrame<V>& fr, const V& slope, const V& u, const V& v) noexcept {
    const simd::mask_t<V> cap = simd::abs(v) > V(2);
    V ny = simd::select(v > V(0), V(1), V(-1));
    if constexpr (Cone) {
        const V rho = simd::sqrt(simd::fma(u, u, v * v));
        // At the apex (rho = 0) the wall has no normal: the axis serves.
        ny = simd::select(cap, ny, simd::select(rho > V(0), simd::neg(slope * rho), V(1)));
    } else {
        ny = simd::select(cap, ny, V(0));
    }
    const Vec3<V> n{simd::select(cap, V(0), u), ny, simd::select(cap, V(0), v)};
    return normalize(fr.l0 * n.x + fr.l1 * n.y + fr.l2 * n.z);
}

// The kind both shapes instantiate: Table a CappedSoA layout, Cone whether rho varies.
template <class TableT, bool Cone>
struct CappedKindBase {
    using Table = TableT;
    static constexpr bool bounded = true;

    template <class V>
    static V slope_at(const Table& s, std::size_t i) noexcept {
        if constexpr (Cone) return column_broadcast<V>(s.slope, i);
        else return V(0);
    }
    template <class V>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray, HitPacket<V>& hit) noexcept {
        accept_candidate(hit, capped_candidate<Cone>(object_frame_at<V>(s, i), slope_at<V>(s, i), s.open[i] != 0, ray, hit.t), i,
                         kind);
    }
    template <class V>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return capped_candidate<Cone>(object_frame_at<V>(s, i), slope_at<V>(s, i), s.open[i] != 0, ray, ray.t_max).found;
    }
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>&, const V& u, const V& v) noexcept {
        V slope = V(0);
        if constexpr (Cone) slope = simd::gather<V>(s.slope.data(), prim);
        return capped_normal<Cone>(object_frame_rows_gather<V>(s, prim), slope, u, v);
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept { return stored_bounds(s, i); }
};

// ---- construction (double, scene compile time) -------------------------------------------------

// A capped cylinder or cone as compile builds it: the canonical frame (center = the wider end's
// centre, to_object = L), the slope, whether it is open, and its world bounds.
struct CappedPrimitive {
    Vec3<double> center{0, 0, 0};
    Affine3 to_object;  // world-to-canonical linear map (translation unused)
    double slope = 0;
    bool open = false;
    bool cone = false;  // the cone kind (slope may still be 0 for equal radii)
    Bounds3f bounds;
};

// The frustum from `base` (radius base_radius) to `cap` (radius cap_radius), placed by
// object_to_world; a cylinder when cone is false (the radii are then equal). Throws
// std::invalid_argument unless base != cap, the radii are finite, >= 0 and not both 0 (a
// cylinder's > 0), and the transform and the canonical frame are invertible in float range.
inline CappedPrimitive make_capped(Vec3<double> base, Vec3<double> cap, double base_radius, double cap_radius, bool open,
                                   bool cone, const Affine3& object_to_world) {
    if (!object_to_world.invertible()) throw std::invalid_argument("transform is singular or not finite");
    if (!(base_radius >= 0 && cap_radius >= 0 && std::isfinite(base_radius) && std::isfinite(cap_radius)) ||
        !(base_radius > 0 || cap_radius > 0))
        throw std::invalid_argument("the radii must be finite, >= 0 and not both 0");
    if (base_radius < cap_radius) std::swap(base, cap), std::swap(base_radius, cap_radius);
    const Vec3<double> axis = cap - base;
    const double h = length(axis);
    if (!(h > 0) || !std::isfinite(h)) throw std::invalid_argument("the two end points must differ");
    const Vec3<double> a = axis * (1.0 / h);
    // Any unit e1 perpendicular to the axis, e2 = a x e1 (the frame is right-handed; the solid is
    // symmetric about its axis, so which e1 does not matter).
    const Vec3<double> helper = std::fabs(a.x) < 0.6 ? Vec3<double>{1, 0, 0} : Vec3<double>{0, 1, 0};
    const Vec3<double> e1 = normalize(cross(helper, a));
    const Vec3<double> e2 = cross(a, e1);
    // Canonical to object: p = base + e1 (rb x) + a (h y) + e2 (rb z); then object to world.
    Affine3 canonical;
    const Vec3<double> cols[3] = {e1 * base_radius, a * h, e2 * base_radius};
    for (int r = 0; r < 3; ++r) {
        canonical.m[r][0] = r == 0 ? cols[0].x : r == 1 ? cols[0].y : cols[0].z;
        canonical.m[r][1] = r == 0 ? cols[1].x : r == 1 ? cols[1].y : cols[1].z;
        canonical.m[r][2] = r == 0 ? cols[2].x : r == 1 ? cols[2].y : cols[2].z;
    }
    canonical.m[0][3] = base.x, canonical.m[1][3] = base.y, canonical.m[2][3] = base.z;
    const Affine3 to_world = then(canonical, object_to_world);
    if (!to_world.invertible()) throw std::invalid_argument("the shape is too thin for float precision");
    CappedPrimitive p;
    p.center = to_world.translation();
    p.to_object = inverse_linear_part(to_world);
    for (const auto& row : p.to_object.m)
        for (int c = 0; c < 3; ++c)
            if (!(std::fabs(row[static_cast<std::size_t>(c)]) < 1e30))
                throw std::invalid_argument("the shape is too thin for float precision");
    p.slope = cap_radius / base_radius - 1.0;
    p.open = open;
    p.cone = cone;
    // Bounds: each end circle (radius rho in the canonical xz plane) maps to an ellipse whose
    // half-extent along world axis i is rho sqrt(A_i0^2 + A_i2^2), A the linear part of to_world;
    // the frustum is their convex hull.
    constexpr double inf = std::numeric_limits<double>::infinity();
    Vec3<double> lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    const double rhos[2] = {1.0, cap_radius / base_radius};
    for (int end = 0; end < 2; ++end) {
        const Vec3<double> c = to_world.point({0, double(end), 0});
        const auto& m = to_world.m;
        const Vec3<double> ext{rhos[end] * std::hypot(m[0][0], m[0][2]), rhos[end] * std::hypot(m[1][0], m[1][2]),
                               rhos[end] * std::hypot(m[2][0], m[2][2])};
        lo = {std::min(lo.x, c.x - ext.x), std::min(lo.y, c.y - ext.y), std::min(lo.z, c.z - ext.z)};
        hi = {std::max(hi.x, c.x + ext.x), std::max(hi.y, c.y + ext.y), std::max(hi.z, c.z + ext.z)};
    }
    const double pad = 1e-5 * std::max({length(hi - lo), std::fabs(lo.x), std::fabs(lo.y), std::fabs(lo.z), std::fabs(hi.x),
                                        std::fabs(hi.y), std::fabs(hi.z)});
    const auto down = [](double x) { return std::nextafter(static_cast<float>(x), -std::numeric_limits<float>::infinity()); };
    const auto up = [](double x) { return std::nextafter(static_cast<float>(x), std::numeric_limits<float>::infinity()); };
    p.bounds.extend(Vec3<float>{down(lo.x - pad), down(lo.y - pad), down(lo.z - pad)});
    p.bounds.extend(Vec3<float>{up(hi.x + pad), up(hi.y + pad), up(hi.z + pad)});
    return p;
}

// The row a table stores for p.
inline CappedSoA::Row capped_row(const CappedPrimitive& p) noexcept {
    CappedSoA::Row r;
    r.center = {float(p.center.x), float(p.center.y), float(p.center.z)};
    for (std::size_t k = 0; k < 9; ++k) r.rows[k] = float(p.to_object.m[k / 3][k % 3]);
    r.slope = float(p.slope);
    r.open = p.open ? 1 : 0;
    r.bounds = p.bounds;
    return r;
}

}  // namespace lanecast
