// SPDX-License-Identifier: Apache-2.0
// src/geometry/polynomial.hpp — the first real root, or every real root, of a polynomial of
// degree N (1 to 10) on an interval, over the lane type V, by recursive derivative isolation.
//
// The method is C. Yuksel, "High-Performance Polynomial Root Finding for Graphics", Proc. ACM
// CGIT 5(3), 2022, for any degree: the roots of p^(k+1) split [lo, hi] into pieces on which
// p^(k) is monotone, so each piece holds at most one root of p^(k), present exactly when the
// piece's end values differ in sign; found for k = N - 1 (linear: closed form) down to 0, each
// level's roots are the next level's split points. quartic.hpp is the same idea specialised to
// the monic quartic; this header is the general one (poly.hpp's surfaces of degree 2 to 8,
// sphere_sweep.hpp's envelope of degree 10).
//
// What must stay true:
//  * Every lane runs the same instruction path: each level has a fixed number of pieces (a piece
//    without a sign change in a lane contributes its left end as a harmless split point: a
//    monotone piece split anywhere stays monotone), the refinement runs a fixed maximum of steps,
//    and a lane that has converged keeps its value while its packet runs on; a packet leaves a
//    loop only when no lane needs more. So SIMD lanes equal the scalar instantiation bit for bit.
//  * A root is reported only where the sign really changes, or at a critical point of p where
//    |p| is below the rounding error of its evaluation (`touch_error`): a double root (a ray
//    tangent to the surface, a surface f = g^2 >= 0) has no sign change, and a sign-only solver
//    skips it. The caller states that error bound (poly.hpp: from the surface's terms at the
//    point), because it includes the rounding of the polynomial's own coefficients.
//  * The refinement is Newton's method safeguarded by bisection inside the sign-changing bracket,
//    so it always converges (at worst as bisection); it stops when a step inside the bracket is
//    at most kPolyRootStop of the interval's scale (max(|lo|, |hi|, hi - lo)).
#pragma once

#include "soa/lanes.hpp"
#include "src/geometry/quartic.hpp"  // lit<V>

#include <cstdint>
#include <type_traits>
#include <utility>

namespace lanecast {

// Maximum refinement steps per bracket, and the stop criterion (relative to max(|lo|, |hi|,
// hi - lo)); float needs fewer steps than the double oracle.
template <class V>
inline constexpr int kPolyRootSteps = sizeof(simd::scalar_t<V>) == 8 ? 60 : 28;
template <class V>
inline constexpr double kPolyRootStop = sizeof(simd::scalar_t<V>) == 8 ? 0x1p-48 : 0x1p-21;

// p(x) and p'(x) of p = sum c[k] x^k, degree D, by Horner.
template <int D, class V>
[[gnu::always_inline]] inline V poly_value_slope(const V* c, const V& x, V& slope) noexcept {
    V v = c[D];
    V d = V(0);
    for (int k = D - 1; k >= 0; --k) {
        d = simd::fma(d, x, v);
        v = simd::fma(v, x, c[k]);
    }
    slope = d;
    return v;
}
template <int D, class V>
[[gnu::always_inline]] inline V poly_value(const V* c, const V& x) noexcept {
    V v = c[D];
    for (int k = D - 1; k >= 0; --k) v = simd::fma(v, x, c[k]);
    return v;
}

// Refines M brackets [l[j], r[j]] in lockstep (their latency chains overlap), in the lanes of
// active[j] (where the sign of p changes across it: fl = p(l)); x[j] starts at the secant point.
// SideChange: the bracket holds a change of side, p > 0 against p <= 0, whose ends may be exact
// zeros (p(l) = 0 on the <= 0 side while p dips below 0 before it rises): the refinement then
// starts at the midpoint where an end value is 0, and takes a Newton step only strictly inside
// the bracket, so it converges to the change of side, never to a zero at an end (spline_prism.hpp).
template <int D, int M, bool SideChange = false, class V>
[[gnu::always_inline]] inline void refine_roots(const V* c, V (&l)[M], V (&r)[M], const V (&fl)[M], const V (&fr)[M],
                                                const simd::mask_t<V> (&active)[M], const V& stop, V (&x)[M]) noexcept {
    simd::mask_t<V> left_pos[M], done[M];
    unsigned any = 0;
    for (int j = 0; j < M; ++j) {
        left_pos[j] = fl[j] > V(0);
        done[j] = simd::mask_not(active[j]);
        any |= simd::bits(active[j]);
        const V secant = l[j] - fl[j] * (r[j] - l[j]) / (fr[j] - fl[j]);
        simd::mask_t<V> use_secant = (secant >= l[j]) && (secant <= r[j]);
        if constexpr (SideChange) use_secant = use_secant && (fl[j] != V(0)) && (fr[j] != V(0));
        x[j] = simd::select(use_secant, secant, (l[j] + r[j]) * lit<V>(0.5));
    }
    if (any == 0u) return;
    for (int it = 0; it < kPolyRootSteps<V>; ++it) {
        unsigned running = 0;
        for (int j = 0; j < M; ++j) {
            if (simd::none(simd::mask_not(done[j]))) continue;  // uniform: every lane of bracket j is done
            V d1;
            const V fx = poly_value_slope<D>(c, x[j], d1);
            const simd::mask_t<V> same = simd::mask_eq(fx > V(0), left_pos[j]);  // p(x) has p(l)'s sign
            l[j] = simd::select(same, x[j], l[j]);
            r[j] = simd::select(same, r[j], x[j]);
            const V xn = x[j] - fx / d1;
            const simd::mask_t<V> inside = SideChange ? (xn > l[j]) && (xn < r[j])
                                                      : (xn >= l[j]) && (xn <= r[j]);  // NaN (0 / 0) is false
            const V next = simd::select(inside, xn, (l[j] + r[j]) * lit<V>(0.5));
            const V step = simd::abs(next - x[j]);
            x[j] = simd::select(done[j], x[j], next);
            done[j] = done[j] || (step <= stop) || ((r[j] - l[j]) <= stop);
            running |= simd::bits(simd::mask_not(done[j]));
        }
        if (running == 0u) break;
    }
}

template <class V>
struct PolyRoot {
    simd::mask_t<V> found;
    V x;
};

// [lo, hi] checked (valid: lo <= hi, both finite; NaN is not), the ends made safe (0 where not
// valid) and the refinement's stop step (kPolyRootStop of max(|lo|, |hi|, hi - lo)).
template <class V>
struct PolyInterval {
    simd::mask_t<V> valid;
    V lo, hi, stop;
};
template <class V>
inline PolyInterval<V> poly_interval(const V& lo, const V& hi, double relative_stop = kPolyRootStop<V>) noexcept {
    const simd::mask_t<V> valid = (lo <= hi) && simd::is_finite(lo) && simd::is_finite(hi);
    const V span = simd::max(simd::max(simd::abs(lo), simd::abs(hi)), hi - lo);
    return {valid, simd::select(valid, lo, V(0)), simd::select(valid, hi, V(0)),
            lit<V>(relative_stop) * simd::select(valid, span, V(1))};
}

// The split points of level 0 for p = sum_{k <= D} c[k] x^k on [lo_safe, hi_safe]: pts[0] =
// lo_safe, pts[D] = hi_safe, interior pts[1 .. D - 1] p's critical points where genuine (else a
// piece's left end, harmless). Shared by polynomial_first_root and polynomial_roots.
template <int D, class V>
[[gnu::always_inline]] inline void polynomial_critical_points(const V (&c)[D + 1], const V& lo_safe, const V& hi_safe,
                                                              const simd::mask_t<V>& valid, const V& stop, V (&pts)[D + 1],
                                                              simd::mask_t<V> (&genuine)[D + 1]) noexcept {
    using M = simd::mask_t<V>;
    // q[k] = p^(k) / k!, of degree D - k: q[k][j] = binom(j + k, k) c[j + k].
    V q[D][D + 1];
    for (int j = 0; j <= D; ++j) q[0][j] = c[j];
    for (int k = 1; k < D; ++k) {
        std::int32_t b = 1;  // binom(k, k)
        for (int j = 0; j <= D - k; ++j) {
            q[k][j] = V(static_cast<float>(b)) * c[j + k];
            b = b * (j + k + 1) / (j + 1);  // binom(j + 1 + k, k)
        }
    }
    // Split points of the current level: pts[0] = lo, pts[m] = hi, interior pts[1 .. m - 1];
    // genuine[j]: pts[j] is a root of the level above in that lane (not a piece's left end).
    for (int j = 0; j <= D; ++j) pts[j] = lo_safe, genuine[j] = simd::mask_of<V>(false);
    if constexpr (D >= 2) {
        // Level D - 1 (linear q[D-1][0] + q[D-1][1] x): its root, clamped, is the one split point.
        const V root = simd::neg(q[D - 1][0]) / q[D - 1][1];
        const M inside = (root > lo_safe) && (root < hi_safe);  // NaN, +-Inf: false
        pts[1] = simd::select(inside, root, lo_safe);
        genuine[1] = inside;
    }
    pts[D >= 2 ? 2 : 1] = hi_safe;
    // Levels D - 2 .. 1: m = D - k pieces each, whose roots become the m - 1 + 1 interior points
    // of the next level.
    const auto level = [&]<int K>(std::integral_constant<int, K>) {
        constexpr int Pieces = D - K;  // pts[0 .. Pieces]
        V val[Pieces + 1];
        for (int j = 0; j <= Pieces; ++j) val[j] = poly_value<D - K>(q[K], pts[j]);
        V l[Pieces], r[Pieces], fl[Pieces], fr[Pieces], x[Pieces];
        M change[Pieces];
        for (int j = 0; j < Pieces; ++j) {
            l[j] = pts[j], r[j] = pts[j + 1], fl[j] = val[j], fr[j] = val[j + 1];
            change[j] = valid && ((val[j] > V(0)) != (val[j + 1] > V(0))) && (pts[j] < pts[j + 1]);
        }
        refine_roots<D - K, Pieces>(q[K], l, r, fl, fr, change, stop, x);
        // New points: pts'[0] = lo, pts'[j + 1] = root of piece j or its left end, pts'[Pieces + 1] = hi.
        V next[Pieces + 2];
        M next_genuine[Pieces + 2];
        next[0] = lo_safe;
        next_genuine[0] = simd::mask_of<V>(false);
        for (int j = 0; j < Pieces; ++j) {
            next[j + 1] = simd::select(change[j], x[j], pts[j]);
            next_genuine[j + 1] = change[j];
        }
        next[Pieces + 1] = hi_safe;
        next_genuine[Pieces + 1] = simd::mask_of<V>(false);
        for (int j = 0; j <= Pieces + 1; ++j) pts[j] = next[j], genuine[j] = next_genuine[j];
    };
    [&]<int... Ks>(std::integer_sequence<int, Ks...>) {
        (level(std::integral_constant<int, D - 2 - Ks>{}), ...);
    }(std::make_integer_sequence<int, (D >= 2 ? D - 2 : 0)>{});
}

// The first root in [lo, hi] of p = sum_{k <= D} c[k] x^k (found lanes; x unspecified elsewhere).
// touch_error(x, p(x)) is the caller's bound on the rounding error of p(x) at a critical point x
// of p; where |p(x)| is within it, x is a root (a double root, see the header).
// Lanes with lo > hi or non-finite ends find nothing.
template <int D, class V, class TouchError>
inline PolyRoot<V> polynomial_first_root(const V (&c)[D + 1], const V& lo, const V& hi,
                                          TouchError&& touch_error) noexcept {
    static_assert(D >= 1 && D <= 10, "degree 1 to 10");
    using M = simd::mask_t<V>;
    const PolyInterval<V> iv = poly_interval(lo, hi);
    const M valid = iv.valid;
    const V stop = iv.stop, lo_safe = iv.lo, hi_safe = iv.hi;
    V pts[D + 1];
    M genuine[D + 1];
    polynomial_critical_points<D>(c, lo_safe, hi_safe, valid, stop, pts, genuine);
    // Level 0: D pieces pts[0 .. D]; interior points pts[1 .. D - 1] are p's critical points
    // where genuine.
    V val[D + 1];
    for (int j = 0; j <= D; ++j) val[j] = poly_value<D>(c, pts[j]);
    M touch[D + 1];
    for (int j = 0; j <= D; ++j) touch[j] = simd::mask_of<V>(false);
    for (int j = 1; j < D; ++j) {
        if (simd::none(genuine[j])) continue;  // uniform: no lane has a critical point here
        touch[j] = genuine[j] && (simd::abs(val[j]) <= touch_error(pts[j], val[j]));
    }
    // The first event along [lo, hi]: piece 0's root, the touch at pts[1], piece 1's root, ...
    // (scanned from the last, each earlier event overriding).
    M found = simd::mask_of<V>(false), at_touch = simd::mask_of<V>(false);
    V bl[1] = {lo_safe}, br[1] = {lo_safe}, bfl[1] = {V(1)}, bfr[1] = {V(-1)}, tx = lo_safe;
    for (int j = D - 1; j >= 0; --j) {
        if (j + 1 < D) {
            const M t = touch[j + 1];
            found = found || t;
            at_touch = at_touch || t;
            tx = simd::select(t, pts[j + 1], tx);
        }
        const M ch = valid && ((val[j] > V(0)) != (val[j + 1] > V(0))) && (pts[j] < pts[j + 1]);
        found = found || ch;
        at_touch = at_touch && simd::mask_not(ch);
        bl[0] = simd::select(ch, pts[j], bl[0]);
        br[0] = simd::select(ch, pts[j + 1], br[0]);
        bfl[0] = simd::select(ch, val[j], bfl[0]);
        bfr[0] = simd::select(ch, val[j + 1], bfr[0]);
    }
    found = found && valid;
    if (simd::none(found)) return {found, lo};
    const M refine[1] = {found && simd::mask_not(at_touch)};
    V x[1];
    refine_roots<D, 1>(c, bl, br, bfl, bfr, refine, stop, x);
    return {found, simd::select(at_touch, tx, x[0])};
}

// Every root in [lo, hi] of p = sum_{k <= D} c[k] x^k, in increasing order: slot 2 j holds the
// root of level-0 piece j (where p changes sign across it), slot 2 j - 1 the touch at the
// critical point between pieces j - 1 and j (|p| within touch_error, as polynomial_first_root's;
// a root next to it may be reported twice, once in each). Lanes with lo > hi or non-finite ends
// find nothing. relative_stop replaces kPolyRootStop where the caller needs less: a root at
// which what it computes is stationary (sphere_sweep.hpp's envelope) needs only the square root
// of the final accuracy.
template <class V, int D>
struct PolyRoots {
    static constexpr int kSlots = 2 * D - 1;
    simd::mask_t<V> found[kSlots];
    V x[kSlots];
};
template <int D, class V, class TouchError>
inline PolyRoots<V, D> polynomial_roots(const V (&c)[D + 1], const V& lo, const V& hi, TouchError&& touch_error,
                                        double relative_stop = kPolyRootStop<V>) noexcept {
    static_assert(D >= 1 && D <= 10, "degree 1 to 10");
    using M = simd::mask_t<V>;
    const PolyInterval<V> iv = poly_interval(lo, hi, relative_stop);
    const M valid = iv.valid;
    const V stop = iv.stop, lo_safe = iv.lo, hi_safe = iv.hi;
    V pts[D + 1];
    M genuine[D + 1];
    polynomial_critical_points<D>(c, lo_safe, hi_safe, valid, stop, pts, genuine);
    V val[D + 1];
    for (int j = 0; j <= D; ++j) val[j] = poly_value<D>(c, pts[j]);
    PolyRoots<V, D> out;
    V l[D], r[D], fl[D], fr[D], x[D];
    M change[D];
    for (int j = 0; j < D; ++j) {
        l[j] = pts[j], r[j] = pts[j + 1], fl[j] = val[j], fr[j] = val[j + 1];
        change[j] = valid && ((val[j] > V(0)) != (val[j + 1] > V(0))) && (pts[j] < pts[j + 1]);
    }
    refine_roots<D, D>(c, l, r, fl, fr, change, stop, x);
    for (int j = 0; j < D; ++j) out.found[2 * j] = change[j], out.x[2 * j] = x[j];
    for (int j = 1; j < D; ++j) {
        out.found[2 * j - 1] = simd::mask_of<V>(false), out.x[2 * j - 1] = pts[j];
        if (simd::none(genuine[j])) continue;  // uniform: no lane has a critical point here
        out.found[2 * j - 1] = valid && genuine[j] && (simd::abs(val[j]) <= touch_error(pts[j], val[j]));
    }
    return out;
}

}  // namespace lanecast
