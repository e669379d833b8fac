// SPDX-License-Identifier: Apache-2.0
// src/geometry/sphere_sweep.hpp — rays against sphere sweeps (POV-Ray's sphere_sweep), over the lane
// type V, in double precision, and their construction (sphere_sweep_build.cpp).
//
// A sweep is the union of the spheres of centre c(s) and radius r(s) as s runs over each segment
// of its path (soa/sphere_sweep.hpp): straight segments (linear_spline) or cubic ones
// (Catmull-Rom and uniform B-spline), the radius interpolated as the centre is. It is
// intersected directly (J. J. van Wijk, "Ray tracing objects defined by sweeping a sphere",
// Eurographics 1984), by the intervals the ray spends inside it rather than by its surface:
//
//  * The sphere of parameter s meets the ray x = p + u d where dd u^2 - 2 u Q(s) + G(s) = 0,
//    Q = (c - p) . d, G = |c - p|^2 - r^2: on the chord [a(s), b(s)] = (Q -+ sqrt(D)) / dd, where
//    D(s) = Q^2 - dd G >= 0 (degree 2 k for a path of degree k).
//  * Over an s-interval where D >= 0 the chords vary continuously, so their union is one interval,
//    [min a, max b]. Its ends are at s = 0 or 1, or where a' or b' = 0: the envelope condition
//    u = A / B, A = (c - p) . c' - r r', B = c' . d, which put into the sphere's equation is
//    P(s) = dd A^2 - 2 A B Q + B^2 G = 0 (degree 4 k - 2: 10 for cubic paths, POV-Ray's
//    equation). A root s of P gives both a(s) and b(s) (so do P's critical points: where the ray
//    is square to the path, B = 0, the ends are a double root of P); a point where the ray
//    touches a sphere (a root of D) gives a = b. Each is assigned to the s-interval it lies in (counted by the
//    roots of D before it). Every value so collected is a point of the sweep, and the true ends
//    are among them, so each segment's intervals are exact to the roots' accuracy; an end u is
//    stationary in s at a root of P, so an error e in s moves it by O(e^2).
//  * The first boundary after t_min: where t_min lies outside every segment's interval, the least
//    entry beyond it; where it lies inside one (a ray leaving a glass sweep), the end of the union
//    of overlapping intervals that holds it, followed from segment to segment (the exit X of one
//    interval may lie inside another's, whose exit then counts), testing only segments whose
//    bounding sphere holds the point at X. So joints and overlapping segments never show an
//    inner surface, from outside or inside.
//
// Every root of D and P on [0, 1] is found in double (float lanes widened), by polynomial.hpp's
// derivative isolation for cubic paths and in closed form for straight ones (both quadratics),
// about the ray's closest approach to the segment's bounding sphere so the coefficients keep the
// segment's size wherever the ray starts. A segment is skipped before any root is sought where
// D's Bernstein coefficients are all negative (no sphere of it meets the line), and P is solved
// only where D is positive somewhere. Packet-uniform choices (a segment no lane needs is
// skipped; the following pass runs while any lane needs it) change no lane's bits, so SIMD
// equals scalar bit for bit.
//
// Hits record the segment's s in u and the segment's number in the sweep in v; the normal is the
// direction from c(s) to the hit point, outward from the sphere that the hit lies on.
#pragma once

#include "soa/bounds.hpp"
#include "soa/lanes.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "soa/sphere_sweep.hpp"
#include "soa/transform.hpp"
#include "src/geometry/own_frame.hpp"
#include "src/geometry/polynomial.hpp"
#include "src/internal_api.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace lanecast {

// A segment's intervals along the ray, u relative to the point p the caller formed them about:
// component c (the s-interval after c roots of D) is [entry[c], exit[c]] where entry <= exit,
// reached at s = s_entry[c] / s_exit[c].
template <class W, int K>
struct SweepIntervals {
    W entry[K], exit[K], s_entry[K], s_exit[K];
};

// The roots of D and P are refined to 2^-30 of the segment: an interval's end is stationary in s
// at a root of P (an error e in s moves it by O(e^2)), and a root of D only separates chords, its
// own touching point moving by O(e).
inline constexpr double kSweepRootStop = 0x1p-30;

inline constexpr double binomial(int n, int k) noexcept {
    double b = 1;
    for (int j = 1; j <= k; ++j) b = b * (n - k + j) / j;
    return b;
}

// The roots on [0, 1] of c0 + c1 s + c2 s^2 in closed form, laid out as polynomial_roots<2>
// lays them out with every critical point taken: slots 0 and 2 the roots in increasing order
// (where the sign changes), slot 1 the vertex -c1 / (2 c2) where it lies inside. Straight
// segments' D and P are quadratics.
template <class W>
inline PolyRoots<W, 2> quadratic_roots_01(const W (&c)[3], const simd::mask_t<W>& live) noexcept {
    using M = simd::mask_t<W>;
    const W zero(0), one(1);
    const M square = c[2] != zero;
    const W disc = simd::fma(c[1], c[1], W(-4) * c[0] * c[2]);
    const W root = simd::sqrt(simd::max(disc, zero));
    // q = -(c1 + sign(c1) sqrt(disc)) / 2: the roots q / c2 and c0 / q without cancellation.
    const W q = W(-0.5) * (c[1] + simd::select(c[1] < zero, simd::neg(root), root));
    const W r1 = q / simd::select(square, c[2], one), r2 = c[0] / simd::select(q != zero, q, one);
    const W lin = simd::neg(c[0]) / simd::select(c[1] != zero, c[1], one);
    const M two = live && square && (disc > zero) && (q != zero);
    const M one_root = live && simd::mask_not(square) && (c[1] != zero);
    const W a = simd::select(two, simd::min(r1, r2), lin), b = simd::max(r1, r2);
    const W vertex = W(-0.5) * c[1] / simd::select(square, c[2], one);
    PolyRoots<W, 2> out;
    out.x[0] = a, out.found[0] = (two || one_root) && (a >= zero) && (a <= one);
    out.x[1] = vertex, out.found[1] = live && square && (vertex > zero) && (vertex < one);
    out.x[2] = b, out.found[2] = two && (b >= zero) && (b <= one);
    return out;
}

// Segment e's intervals for rays p + u d (p relative to the segment's bounding-sphere centre),
// in double lanes W, for a path of degree Deg (1 or 3), in the lanes of `live`.
template <int Deg, class W>
inline SweepIntervals<W, 2 * Deg + 1> sweep_segment_intervals(const SphereSweepSoA& sw, std::size_t e, const Vec3<W>& p,
                                                              const Vec3<W>& d, const W& dd,
                                                              const simd::mask_t<W>& live_in) noexcept {
    using M = simd::mask_t<W>;
    constexpr int K = 2 * Deg + 1;
    constexpr int DegD = 2 * Deg, DegP = 4 * Deg - 2;
    const W inf(std::numeric_limits<double>::infinity());
    // The segment's own products (scalar double): CC[j] = sum_{a+b=j} c_a . c_b - r_a r_b, and
    // CdC, the same for (c . c' - r r').
    double cx[Deg + 1], cy[Deg + 1], cz[Deg + 1], cr[Deg + 1];
    for (int j = 0; j <= Deg; ++j)
        cx[j] = sw.seg_cx[j][e], cy[j] = sw.seg_cy[j][e], cz[j] = sw.seg_cz[j][e], cr[j] = sw.seg_r[j][e];
    double CC[DegD + 1] = {}, CdC[DegD] = {};
    for (int a = 0; a <= Deg; ++a)
        for (int b = 0; b <= Deg; ++b) {
            const double prod = cx[a] * cx[b] + cy[a] * cy[b] + cz[a] * cz[b] - cr[a] * cr[b];
            CC[a + b] += prod;
            if (b >= 1) CdC[a + b - 1] += b * prod;
        }
    // Per lane: Q, G, D, A, B and P.
    W cd[Deg + 1], pc[Deg + 1];
    for (int j = 0; j <= Deg; ++j) {
        cd[j] = simd::fma(W(cx[j]), d.x, simd::fma(W(cy[j]), d.y, W(cz[j]) * d.z));
        pc[j] = simd::fma(W(cx[j]), p.x, simd::fma(W(cy[j]), p.y, W(cz[j]) * p.z));
    }
    const W pd = simd::fma(p.x, d.x, simd::fma(p.y, d.y, p.z * d.z));
    const W pp = simd::fma(p.x, p.x, simd::fma(p.y, p.y, p.z * p.z));
    W Q[Deg + 1], G[DegD + 1], D[DegD + 1], A[DegD], B[Deg];
    for (int j = 0; j <= Deg; ++j) Q[j] = cd[j];
    Q[0] = Q[0] - pd;
    for (int j = 0; j <= DegD; ++j) G[j] = W(CC[j]);
    for (int j = 0; j <= Deg; ++j) G[j] = simd::fma(W(-2), pc[j], G[j]);
    G[0] = G[0] + pp;
    for (int j = 0; j <= DegD; ++j) D[j] = simd::neg(dd * G[j]);
    for (int a = 0; a <= Deg; ++a)
        for (int b = 0; b <= Deg; ++b) D[a + b] = simd::fma(Q[a], Q[b], D[a + b]);
    SweepIntervals<W, K> out;
    for (int c = 0; c < K; ++c) out.entry[c] = inf, out.exit[c] = simd::neg(inf), out.s_entry[c] = out.s_exit[c] = W(0);
    // D's Bernstein coefficients bound it on [0, 1] (b_i = sum_{j <= i} C(i, j) / C(n, j) D_j):
    // where all are negative no sphere of the segment meets the line, as for most rays through a
    // segment's bounding sphere, and the segment is done without solving anything.
    M meets = simd::mask_of<W>(false);
    for (int i = 0; i <= DegD; ++i) {
        W b(0);
        for (int j = 0; j <= i; ++j) b = simd::fma(W(binomial(i, j) / binomial(DegD, j)), D[j], b);
        meets = meets || (b >= W(0));
    }
    const M live = live_in && meets;
    if (simd::none(live)) return out;
    for (int j = 0; j < DegD; ++j) A[j] = W(CdC[j]);
    for (int j = 0; j < Deg; ++j) A[j] = simd::fma(W(double(-(j + 1))), pc[j + 1], A[j]);
    for (int j = 0; j < Deg; ++j) B[j] = W(double(j + 1)) * cd[j + 1];
    W P[DegP + 1];
    for (int j = 0; j <= DegP; ++j) P[j] = W(0);
    {
        W AA[2 * DegD - 1], AB[DegD + Deg - 1], BB[2 * Deg - 1];
        for (W& x : AA) x = W(0);
        for (W& x : AB) x = W(0);
        for (W& x : BB) x = W(0);
        for (int a = 0; a < DegD; ++a)
            for (int b = 0; b < DegD; ++b) AA[a + b] = simd::fma(A[a], A[b], AA[a + b]);
        for (int a = 0; a < DegD; ++a)
            for (int b = 0; b < Deg; ++b) AB[a + b] = simd::fma(A[a], B[b], AB[a + b]);
        for (int a = 0; a < Deg; ++a)
            for (int b = 0; b < Deg; ++b) BB[a + b] = simd::fma(B[a], B[b], BB[a + b]);
        for (int j = 0; j < 2 * DegD - 1; ++j) P[j] = dd * AA[j];
        for (int a = 0; a < DegD + Deg - 1; ++a)
            for (int b = 0; b <= Deg; ++b) P[a + b] = simd::fma(W(-2) * AB[a], Q[b], P[a + b]);
        for (int a = 0; a < 2 * Deg - 1; ++a)
            for (int b = 0; b <= DegD; ++b) P[a + b] = simd::fma(BB[a], G[b], P[a + b]);
    }
    // Only sign changes split the s-range; touches do not (a double root of D that is a minimum
    // joins its two sides, a maximum at 0 is a single grazing point).
    const auto no_touch = [](const W&, const W&) { return W(0); };
    const W zero(0), one(1);
    const W lo = simd::select(live, zero, one), hi = simd::select(live, one, zero);
    const PolyRoots<W, DegD> d_roots = [&] {
        if constexpr (Deg == 1)
            return quadratic_roots_01(D, live);
        else
            return polynomial_roots<DegD>(D, lo, hi, no_touch, kSweepRootStop);
    }();
    const W inv_dd = W(1) / dd;
    // Component of s: the number of D's roots (sign changes, even slots) before it.
    const auto component = [&](const W& s) {
        W n(0);
        for (int j = 0; j < PolyRoots<W, DegD>::kSlots; j += 2) n = n + simd::select(d_roots.found[j] && (d_roots.x[j] < s), one, zero);
        return n;
    };
    // Adds the chord of the sphere at s to component c where the sphere meets the line (D >= 0),
    // or, at a root of D (`tangent`), the point where it touches it.
    const auto add = [&](const M& ok, const W& s, const W& c, bool tangent) {
        const W q = poly_value<Deg>(Q, s);
        const W disc = simd::fma(q, q, simd::neg(dd * poly_value<DegD>(G, s)));
        const W h = simd::sqrt(simd::max(disc, zero));
        const W a = (q - h) * inv_dd, b = (q + h) * inv_dd;
        const M take = tangent ? ok : ok && (disc >= zero);
        for (int k = 0; k < K; ++k) {
            const M here = take && (c == W(double(k)));
            const M lower = here && (a < out.entry[k]), higher = here && (b > out.exit[k]);
            out.entry[k] = simd::select(lower, a, out.entry[k]), out.s_entry[k] = simd::select(lower, s, out.s_entry[k]);
            out.exit[k] = simd::select(higher, b, out.exit[k]), out.s_exit[k] = simd::select(higher, s, out.s_exit[k]);
        }
    };
    // The segment's ends, where their sphere meets the line.
    add(live, zero, zero, false);
    add(live, one, component(W(2)), false);
    // Where the ray touches a sphere: the side of the root whose component lies where D > 0.
    // (Components alternate: `before_in` says whether the one before the root lies where D > 0.)
    M before_in = D[0] > zero;
    W before(0);
    for (int j = 0; j < PolyRoots<W, DegD>::kSlots; j += 2) {
        const M root = live && d_roots.found[j];
        if (simd::any(root)) add(root, d_roots.x[j], simd::select(before_in, before, before + one), true);
        before = before + simd::select(root, one, zero);
        before_in = simd::mask_eq(before_in, simd::mask_not(root));
    }
    // The envelope: the roots of P, and all its critical points. Where the ray is square to the
    // path (B = 0) P = dd A^2 has a double root at the end of a chord, which a sign change does
    // not show and rounding may lift off zero; a critical point is an s like any other, whose
    // chord (where D >= 0) lies in the sweep, so taking them all costs no accuracy.
    const auto every_critical_point = [](const W&, const W&) { return W(std::numeric_limits<double>::infinity()); };
    // Only lanes whose line meets some sphere of the segment (D > 0 at s = 0, or a sign change).
    M any_chord = live && (D[0] > zero);
    for (int j = 0; j < PolyRoots<W, DegD>::kSlots; j += 2) any_chord = any_chord || (live && d_roots.found[j]);
    if (simd::none(any_chord)) return out;
    const W p_lo = simd::select(any_chord, zero, one), p_hi = simd::select(any_chord, one, zero);
    const PolyRoots<W, DegP> p_roots = [&] {
        if constexpr (Deg == 1)
            return quadratic_roots_01(P, any_chord);
        else
            return polynomial_roots<DegP>(P, p_lo, p_hi, every_critical_point, kSweepRootStop);
    }();
    for (int j = 0; j < PolyRoots<W, DegP>::kSlots; ++j) {
        const M root = any_chord && p_roots.found[j];
        if (simd::none(root)) continue;  // uniform: no lane has a root in this slot
        add(root, p_roots.x[j], component(p_roots.x[j]), false);
    }
    return out;
}

// The first boundary of a sweep after t_min along each ray (found lanes), with its segment's s
// and number, in double lanes W; the rays o + t d are in the sweep's frame. With `any_part`, only
// whether some interval of the sweep meets [t_min, t_limit] (occlusion), in `found`.
template <class W>
struct SweepHit {
    simd::mask_t<W> found;
    W t, s, segment;
};
template <int Deg, class W>
inline SweepHit<W> sweep_hit_in(const SphereSweepSoA& sw, std::size_t i, const Vec3<W>& o, const Vec3<W>& d,
                                const W& t_min, const W& t_limit, const simd::mask_t<W>& live_in, bool any_part) noexcept {
    using M = simd::mask_t<W>;
    constexpr int K = 2 * Deg + 1;
    const W inf(std::numeric_limits<double>::infinity());
    const W dd = simd::fma(d.x, d.x, simd::fma(d.y, d.y, d.z * d.z));
    const M live = live_in && (dd > W(0)) && simd::is_finite(dd) && simd::is_finite(o.x) && simd::is_finite(o.y) &&
                   simd::is_finite(o.z);
    SweepHit<W> h{simd::mask_of<W>(false), inf, W(0), W(0)};
    if (simd::none(live)) return h;
    const W inv_dd = W(1) / simd::select(live, dd, W(1));
    const auto first = static_cast<std::size_t>(sw.segment_begin[i]);
    const std::size_t last = first + static_cast<std::size_t>(sw.segment_count[i]);
    // Visits the segments whose bounding sphere's chord [lo, hi] passes wanted(lo, hi) in some
    // lane, with their intervals (u about t_c).
    const auto segments = [&](auto&& wanted, auto&& consume) {
        for (std::size_t e = first; e < last; ++e) {
            const Vec3<W> m{W(double(sw.seg_mx[e])), W(double(sw.seg_my[e])), W(double(sw.seg_mz[e]))};
            const Vec3<W> om{o.x - m.x, o.y - m.y, o.z - m.z};
            const W t_c = simd::neg(simd::fma(om.x, d.x, simd::fma(om.y, d.y, om.z * d.z))) * inv_dd;
            const Vec3<W> p{simd::fma(t_c, d.x, om.x), simd::fma(t_c, d.y, om.y), simd::fma(t_c, d.z, om.z)};
            const W pp = simd::fma(p.x, p.x, simd::fma(p.y, p.y, p.z * p.z));
            const W bound(double(sw.seg_bound[e]));
            const W room = simd::fma(bound, bound, simd::neg(pp));
            const W half = simd::sqrt(simd::max(room, W(0)) * inv_dd);
            const M want = live && (room >= W(0)) && wanted(t_c - half, t_c + half);
            if (simd::none(want)) continue;  // uniform: no lane's ray meets this segment's bound
            const SweepIntervals<W, K> iv = sweep_segment_intervals<Deg>(sw, e, p, d, dd, want);
            consume(want, iv, t_c, W(double(e - first)));
        }
    };
    if (any_part) {
        M hit = simd::mask_of<W>(false);
        segments([&](const W& lo, const W& hi) { return simd::mask_not(hit) && (lo <= t_limit) && (hi >= t_min); },
                 [&](const M& want, const SweepIntervals<W, K>& iv, const W& t_c, const W&) {
                     for (int c = 0; c < K; ++c) {
                         const W en = t_c + iv.entry[c], ex = t_c + iv.exit[c];
                         hit = hit || (want && (iv.entry[c] <= iv.exit[c]) && (en <= t_limit) && (ex >= t_min));
                     }
                 });
        h.found = hit;
        return h;
    }
    // Pass 1: the least entry at or after t_min, and the intervals that hold t_min.
    W entry = inf, entry_s(0), entry_seg(0);
    W leave = simd::neg(inf), leave_s(0), leave_seg(0);
    M inside = simd::mask_of<W>(false);
    segments([&](const W& lo, const W& hi) { return (lo <= simd::min(t_limit, entry)) && (hi >= t_min); },
             [&](const M& want, const SweepIntervals<W, K>& iv, const W& t_c, const W& seg) {
                 for (int c = 0; c < K; ++c) {
                     const M valid = want && (iv.entry[c] <= iv.exit[c]);
                     const W en = t_c + iv.entry[c], ex = t_c + iv.exit[c];
                     const M nearer = valid && (en >= t_min) && (en < entry);
                     entry = simd::select(nearer, en, entry);
                     entry_s = simd::select(nearer, iv.s_entry[c], entry_s), entry_seg = simd::select(nearer, seg, entry_seg);
                     const M holds = valid && (en < t_min) && (ex > t_min);
                     inside = inside || holds;
                     const M further = holds && (ex > leave);
                     leave = simd::select(further, ex, leave);
                     leave_s = simd::select(further, iv.s_exit[c], leave_s), leave_seg = simd::select(further, seg, leave_seg);
                 }
             });
    // Inside: follow the union of the intervals that hold the exit found so far, `leave` (each
    // pass moves it strictly forward; an exit beyond t_limit ends the search).
    M running = inside && (leave <= t_limit);
    for (int pass = 0; pass < 64 && simd::any(running); ++pass) {
        W next = leave, next_s = leave_s, next_seg = leave_seg;
        segments([&](const W& lo, const W& hi) { return running && (lo <= leave) && (hi >= leave); },
                 [&](const M& want, const SweepIntervals<W, K>& iv, const W& t_c, const W& seg) {
                     for (int c = 0; c < K; ++c) {
                         const W en = t_c + iv.entry[c], ex = t_c + iv.exit[c];
                         const M further = want && (iv.entry[c] <= iv.exit[c]) && (en < leave) && (ex > next);
                         next = simd::select(further, ex, next);
                         next_s = simd::select(further, iv.s_exit[c], next_s), next_seg = simd::select(further, seg, next_seg);
                     }
                 });
        const M moved = running && (next > leave);
        leave = simd::select(moved, next, leave);
        leave_s = simd::select(moved, next_s, leave_s), leave_seg = simd::select(moved, next_seg, leave_seg);
        running = moved && (leave <= t_limit);
    }
    h.t = simd::select(inside, leave, entry);
    h.s = simd::select(inside, leave_s, entry_s);
    h.segment = simd::select(inside, leave_seg, entry_seg);
    h.found = live && simd::is_finite(h.t) && (h.t >= t_min) && (h.t <= t_limit);
    return h;
}

// The same for float lanes: the rays mapped into the sweep's frame, widened to double, the
// result rounded back (and compared again in float: a t just below t_min in double may round up
// to it).
template <class V>
inline HitCandidate<V> sweep_candidate(const RayPacket<V>& ray, const SphereSweepSoA& sw, std::size_t i, const V& t_limit,
                                       bool any_part) noexcept {
    using W = simd::double_part_t<V>;
    constexpr int kParts = simd::kDoubleParts<V>;
    const ObjectFrame<V> fr = object_frame_at<V>(sw, i);
    const Vec3<V> o = apply_rows(fr, ray.org - fr.center);
    const Vec3<V> d = apply_rows(fr, ray.dir);
    W t[kParts], s[kParts], seg[kParts];
    simd::mask_t<W> found[kParts];
    const bool cubic = sw.degree[i] == 3;
    [&]<int... Part>(std::integer_sequence<int, Part...>) {
        const auto part = [&]<int P>(std::integral_constant<int, P>) {
            using simd::widen;
            const Vec3<W> ow{widen<P>(o.x), widen<P>(o.y), widen<P>(o.z)};
            const Vec3<W> dw{widen<P>(d.x), widen<P>(d.y), widen<P>(d.z)};
            const W t_min = widen<P>(ray.t_min), t_max = widen<P>(t_limit);
            const simd::mask_t<W> live = simd::mask_of<W>(true);
            const SweepHit<W> hw = cubic ? sweep_hit_in<3, W>(sw, i, ow, dw, t_min, t_max, live, any_part)
                                         : sweep_hit_in<1, W>(sw, i, ow, dw, t_min, t_max, live, any_part);
            found[P] = hw.found, t[P] = simd::select(hw.found, hw.t, W(0));
            s[P] = hw.s, seg[P] = hw.segment;
        };
        (part(std::integral_constant<int, Part>{}), ...);
    }(std::make_integer_sequence<int, kParts>{});
    HitCandidate<V> c;
    c.t = simd::narrow<V>(t);
    c.found = simd::narrow_mask<V>(found);
    if (!any_part) c.found = c.found && (c.t >= ray.t_min) && (c.t <= t_limit);
    c.u = simd::narrow<V>(s), c.v = simd::narrow<V>(seg);
    return c;
}

// Unit world-space normal at world point p of the sphere at s = u on segment v of each lane's sweep.
template <class V>
inline Vec3<V> sweep_normal(const SphereSweepSoA& sw, const simd::index_t<V>& prim, const Vec3<V>& p, const V& u,
                            const V& v) noexcept {
    using simd::gather;
    const ObjectFrame<V> rows = object_frame_rows_gather<V>(sw, prim);
    const Vec3<V> center{gather<V>(sw.center_x.data(), prim), gather<V>(sw.center_y.data(), prim),
                         gather<V>(sw.center_z.data(), prim)};
    const simd::index_t<V> e = simd::gather_index<V>(sw.segment_begin.data(), prim) + simd::index_from_float<V>(v);
    const Vec3<V> x = apply_rows(rows, p - center);
    // c(s) - m by Horner over the cubic (straight segments store zero s^2, s^3 terms).
    Vec3<V> c{gather<V>(sw.seg_cx[3].data(), e), gather<V>(sw.seg_cy[3].data(), e), gather<V>(sw.seg_cz[3].data(), e)};
    for (int j = 2; j >= 0; --j) {
        c.x = simd::fma(c.x, u, gather<V>(sw.seg_cx[j].data(), e));
        c.y = simd::fma(c.y, u, gather<V>(sw.seg_cy[j].data(), e));
        c.z = simd::fma(c.z, u, gather<V>(sw.seg_cz[j].data(), e));
    }
    const Vec3<V> n{x.x - gather<V>(sw.seg_mx.data(), e) - c.x, x.y - gather<V>(sw.seg_my.data(), e) - c.y,
                    x.z - gather<V>(sw.seg_mz.data(), e) - c.z};
    return normalize(rows.l0 * n.x + rows.l1 * n.y + rows.l2 * n.z);
}

struct SphereSweepKind {
    using Table = SphereSweepSoA;
    static constexpr const char* name = "sphere_sweep";
    static constexpr bool bounded = true;

    template <class V>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        accept_candidate(hit, sweep_candidate(ray, s, i, hit.t, false), i, kind);
    }
    template <class V>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return sweep_candidate(ray, s, i, ray.t_max, true).found;
    }
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>& p, const V& u, const V& v) noexcept {
        return sweep_normal<V>(s, prim, p, u, v);
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept { return stored_bounds(s, i); }
};

// ---- construction (scene compile time; sphere_sweep_build.cpp) --------------------------------

// POV-Ray's three paths: linear_spline (at least 2 spheres, one segment between each two),
// cubic_spline (Catmull-Rom; at least 4, the path runs from the second to the last but one) and
// b_spline (uniform cubic B-spline; at least 4, the path does not pass through the spheres).
enum class SweepSpline { linear, cubic, b_spline };

// The sweep of the spheres (x, y, z, radius), radii > 0, placed by object_to_world. Throws
// std::invalid_argument naming the first rule broken (too few spheres, a radius <= 0, non-finite
// values, a singular transform).
LANECAST_INTERNAL_API SphereSweepSoA::Row make_sphere_sweep(const std::vector<std::array<double, 4>>& spheres,
                                                            SweepSpline spline, const Affine3& object_to_world);

// A table of the given rows (tests, benchmarks).
inline SphereSweepSoA sphere_sweep_table(const std::vector<SphereSweepSoA::Row>& rows,
                                         const std::vector<std::int32_t>& materials) {
    SphereSweepSoA s;
    s.resize(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) s.set(i, rows[i], i < materials.size() ? materials[i] : 0);
    return s;
}

}  // namespace lanecast
