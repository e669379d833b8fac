// SPDX-License-Identifier: Apache-2.0
// src/geometry/quartic.hpp — quartic root solvers over the lane type V (float, double, floatv).
//
// Two solvers for a monic quartic x^4 + c3 x^3 + c2 x^2 + c1 x + c0, both branch-free (every lane
// runs the same instruction path with fixed maximum iteration counts; a lane that stops early
// keeps its value while its packet runs on, and a packet stops only when all its lanes have, so
// SIMD lanes equal the scalar instantiation bit for bit; only exactly rounded operations are
// used, so even the cube root is computed here from + - * / and exponent moves rather than with
// std::cbrt):
//
//  * solve_quartic_ferrari: the closed form. Depress (x = y - c3/4), solve Ferrari's resolvent
//    cubic for its largest real root m (Cardano with exact_cbrt when it has one real root;
//    Newton from the upper root bound 2 sqrt(-P/3) when it has three, then 2 Newton polish steps),
//    and split into two quadratics solved by Citardauq. All four roots are returned with their
//    "real" masks. As Yuksel (2022, below) notes, this loses digits near double roots, with
//    coefficient spread and when the depressed cubic term is noise (q ~ 0 on a torus's axis,
//    where spurious real roots appear); callers polish and verify the roots.
//
//  * first_root_isolated: the robust iterative solver. Root isolation by derivatives, as in
//    C. Yuksel, "High-Performance Polynomial Root Finding for Graphics", Proc. ACM CGIT 5(3), 2022
//    (HPG 2022): the roots of f'' (a quadratic, closed form) split [lo, hi] into pieces where f' is
//    monotone; a safeguarded Halley/bisection iteration on f' in each piece finds f's critical
//    points (pieces where no lane's f' changes sign are skipped); those split [lo, hi] into pieces
//    where f is monotone, so each holds at most one root, present exactly when the end values
//    differ in sign (tested with a caller-supplied function with the same sign as f; for the torus
//    a better conditioned distance-like function). The first such piece is refined by safeguarded
//    Halley on f, then polished by Newton on that function. No spurious roots: a root is reported
//    only where the sign really changes; the cost is at most a fixed number of iterations for
//    every lane (Halley rather than Newton: cubic convergence for the same one division per step;
//    the critical-point search of a minimum may stop early, see critical_point).
#pragma once

#include "soa/lanes.hpp"

#include <limits>

namespace lanecast {

template <class V>
inline V lit(double x) noexcept {
    return V(static_cast<simd::scalar_t<V>>(x));
}

// Cube root with only exactly rounded operations: x = m 2^e, e = 3k + j, cbrt = cbrt(m 2^j) 2^k,
// cbrt on [1, 8) by a linear start and 4 Halley steps (cubic convergence: 1e-1 -> 1e-3 -> 1e-9 ->
// full precision). Zero, subnormal (returned as 0) and non-finite inputs pass through.
template <class V>
inline V exact_cbrt(const V& x) noexcept {
    const V ax = simd::abs(x);
    const simd::mask_t<V> normal =
        (ax >= lit<V>(std::numeric_limits<simd::scalar_t<V>>::min())) && simd::is_finite(ax);
    const V safe = simd::select(normal, ax, V(1));
    V m;
    const V e = simd::split_exponent(safe, m);
    const V k = simd::round_even((e - V(1)) / V(3));  // floor(e / 3) for integral e
    const V j = e - V(3) * k;                           // 0, 1 or 2
    const V mj = m * simd::pow2_int(j);                 // [1, 8)
    V y = lit<V>(0.75) + lit<V>(0.16) * mj;
    for (int it = 0; it < 4; ++it) {
        const V y3 = y * y * y;
        y = y * (y3 + V(2) * mj) / (V(2) * y3 + mj);
    }
    const V r = simd::copysign(y * simd::pow2_int(k), x);
    return simd::select(normal, r, simd::select(simd::is_finite(ax), V(0) * x, x));
}

// y^2 + 2 b y + c = 0 (monic, half linear coefficient) by Citardauq. real: both roots exist.
template <class V>
struct RootPair {
    simd::mask_t<V> real;
    V r0, r1;
};
template <class V>
inline RootPair<V> monic_quadratic(const V& b, const V& c) noexcept {
    const V disc = b * b - c;
    const simd::mask_t<V> real = disc >= V(0);
    const V root = simd::sqrt(simd::select(real, disc, V(0)));
    const V q = simd::neg(b + simd::copysign(root, b));
    const V r_c = c / q;
    return {real, q, simd::select(q == V(0), q, r_c)};  // q == 0: b == c == 0, double root 0
}

template <class V>
struct QuarticRoots {
    simd::mask_t<V> real[4];
    V x[4];
};

inline constexpr int kResolventNewtonSteps = 8;

template <class V>
inline QuarticRoots<V> solve_quartic_ferrari(const V& c3, const V& c2, const V& c1, const V& c0) noexcept {
    // Depressed quartic y^4 + p y^2 + q y + r, x = y - bq.
    const V bq = c3 * lit<V>(0.25);
    const V bq2 = bq * bq;
    const V p = c2 - lit<V>(6) * bq2;
    const V q = c1 - V(2) * c2 * bq + lit<V>(8) * bq2 * bq;
    const V r = c0 - c1 * bq + c2 * bq2 - V(3) * bq2 * bq2;
    // Resolvent m^3 + p m^2 + (p^2/4 - r) m - q^2/8 = 0; depressed by m = z - p/3.
    const V a2 = p, a1 = p * p * lit<V>(0.25) - r, a0 = simd::neg(q * q) * lit<V>(0.125);
    const V third = lit<V>(1.0 / 3.0);
    const V P = a1 - a2 * a2 * third;
    const V Q = lit<V>(2.0 / 27.0) * a2 * a2 * a2 - a2 * a1 * third + a0;
    const V disc = Q * Q * lit<V>(0.25) + P * P * P * lit<V>(1.0 / 27.0);
    const simd::mask_t<V> one_real = disc > V(0);
    // One real root: Cardano, stable sign choice.
    const V u = simd::neg(simd::copysign(exact_cbrt(simd::abs(Q) * lit<V>(0.5) + simd::sqrt(simd::select(one_real, disc, V(0)))), Q));
    const V z_cardano = u + simd::select(u == V(0), V(0), simd::neg(P) / (V(3) * u));
    // Three real roots (P < 0): Newton from the bound 2 sqrt(-P/3), monotone from the right.
    V z = V(2) * simd::sqrt(simd::max(simd::neg(P) * third, V(0)));
    for (int it = 0; it < kResolventNewtonSteps; ++it) {
        const V fz = (z * z + P) * z + Q;
        const V dz = V(3) * z * z + P;
        z = simd::select(dz > V(0), z - fz / dz, z);
    }
    V m = simd::select(one_real, z_cardano, z) - a2 * third;
    for (int it = 0; it < 2; ++it) {  // polish on the resolvent itself
        const V fm = ((m + a2) * m + a1) * m + a0;
        const V dm = (V(3) * m + V(2) * a2) * m + a1;
        m = simd::select(dm != V(0), m - fm / dm, m);
    }
    m = simd::max(m, V(0));
    const simd::mask_t<V> ferrari = m > V(0);
    const V s = simd::sqrt(m * V(2));
    const V half_q_over_s = simd::select(ferrari, q / (V(2) * simd::select(ferrari, s, V(1))), V(0));
    // y^2 -+ s y + (p/2 + m +- q/(2s)) = 0
    const RootPair<V> r1 = monic_quadratic(simd::neg(s) * lit<V>(0.5), p * lit<V>(0.5) + m + half_q_over_s);
    const RootPair<V> r2 = monic_quadratic(s * lit<V>(0.5), p * lit<V>(0.5) + m - half_q_over_s);
    // Biquadratic (m == 0, q == 0): y^2 = w with w^2 + p w + r = 0.
    const RootPair<V> w = monic_quadratic(p * lit<V>(0.5), r);
    const simd::mask_t<V> w0 = w.real && (w.r0 >= V(0)), w1 = w.real && (w.r1 >= V(0));
    const V sw0 = simd::sqrt(simd::select(w0, w.r0, V(0))), sw1 = simd::sqrt(simd::select(w1, w.r1, V(0)));
    QuarticRoots<V> out;
    out.real[0] = (ferrari && r1.real) || (simd::mask_not(ferrari) && w0);
    out.real[1] = out.real[0];
    out.real[2] = (ferrari && r2.real) || (simd::mask_not(ferrari) && w1);
    out.real[3] = out.real[2];
    out.x[0] = simd::select(ferrari, r1.r0, sw0) - bq;
    out.x[1] = simd::select(ferrari, r1.r1, simd::neg(sw0)) - bq;
    out.x[2] = simd::select(ferrari, r2.r0, sw1) - bq;
    out.x[3] = simd::select(ferrari, r2.r1, simd::neg(sw1)) - bq;
    return out;
}

// Monic quartic and its derivatives in fma, split Estrin-style around x^2 (value: x^2 (x^2 + c3 x
// + c2) + (c1 x + c0)), so the halves evaluate in parallel: the Halley chains below are latency-
// bound, and this is 3 fma levels deep instead of Horner's 4 (one rounding per fma).
template <class V>
struct Quartic {
    V c3, c2, c1, c0;
    V value(const V& x) const noexcept {
        return simd::fma(x * x, simd::fma(x + c3, x, c2), simd::fma(c1, x, c0));
    }
    V d1(const V& x) const noexcept {
        return simd::fma(x * x, simd::fma(V(4), x, V(3) * c3), simd::fma(V(2) * c2, x, c1));
    }
    V d2(const V& x) const noexcept { return simd::fma(simd::fma(lit<V>(12), x, lit<V>(6) * c3), x, V(2) * c2); }
};

// Maximum iteration counts (a lane stops earlier in critical_point and bracketed_halley).
// Float needs fewer than double: a steep start plus Halley's cubic convergence reach float
// precision in a few steps. The critical points only have to split the roots; the root itself
// gets kRootSteps Halley steps on the polynomial and kPolishSteps Newton steps on the caller's
// function. What sets the counts (test_torus.cpp and the accuracy report): with 3
// critical-point steps a ray entering the tube 2e-6 r deep (the report's grazing set) is missed,
// 4 find it; with 3 root steps the generic-ray test fails (errors above 1e-5 on more than 1 hit
// in 1000), and the T-Q2 far-torus test fails with no polish step. The double instantiation, the
// tests' oracle, runs more.
template <class V>
inline constexpr int kCriticalPointSteps = sizeof(simd::scalar_t<V>) == 8 ? 8 : 4;
template <class V>
inline constexpr int kRootSteps = sizeof(simd::scalar_t<V>) == 8 ? 8 : 4;
inline constexpr int kPolishSteps = 1;

// Safeguarded Halley on fn (returns F, sets F' and F'') over N independent brackets [l, r] where
// the sign of F changes (fl: F's value at l), run in lockstep so their latency chains overlap:
// start at the steepest point of the bracket (or at x_lo, below), take the Halley step
// x - 2 F F' / (2 F'^2 - F F'') when it stays inside the current bracket, bisect otherwise; at
// most Steps steps. One division
// per step, as Newton, but cubic convergence (F'' of a polynomial is two more fma off the chain).
// Lanes outside `active` (no sign change) return an unspecified point of [l, r] (callers mask
// them). F is monotone on the bracket, so |F'| is largest at an end or at an inflection point of F
// (z0, z1: F'' = 0) inside it; those are the candidates (Inflections = false: the caller knows
// that z0 and z1 clamp to l in every lane, so only the ends are compared, with the same result).
// The secant point, the start before, fails where both ends sit near critical points (F flat
// there: a bracket between a maximum and a minimum): it lands in a flat part and the steps creep
// (test_torus.cpp, "generic rays", holds the hits it misses).
// x_lo is the caller's Halley step from the segment start lo. In the lanes of use_lo where it
// lies inside the bracket, it is the start instead, and where the bracket begins at lo that step
// counts as the step before (last_step, below), so the lane may stop after one step in the loop.
// The first root's piece usually begins at lo, and x_lo depends on f at lo only: it is computed
// while the critical point search runs, and the loop starts one step further on. Callers pass
// use_lo per lane (not per packet path), so every lane starts where the scalar kernel starts.
// A lane stops (keeps its point from then on) after a Halley step inside the bracket that moved
// the point by at most kHalleyStop and by at most the square of the step before (so never at the
// first step, unless it did not move at all). Under cubic convergence a step is about the error
// it removes, so the point is then within about C kHalleyStop^3 of the root (C = |F'''/6F' -
// (F''/2F')^2|), far below a float ulp. Under linear convergence (a near-double root, where
// steps shrink by a constant factor q) both tests pass together only if q <= kHalleyStop^(1/2)
// (about 0.03), which leaves an error of at most about q kHalleyStop (3e-5) for the polish that
// follows; slower lanes, the grazing hits, run every step. kHalleyStop is absolute, in the
// solver's variable (for the torus, major radii along the ray from the moved origin: O(1)).
// The loop ends when every active lane has stopped; a lane's point depends only on its own
// iterates, so SIMD lanes still equal the scalar instantiation bit for bit. Most hits stop after
// one step in the loop (docs/performance.md, Kernels).
template <class V>
inline constexpr double kHalleyStop = sizeof(simd::scalar_t<V>) == 8 ? 1e-7 : 1e-3;
// Always inlined, as critical_point: with two call sites GCC keeps both out of line at the
// lockstep type, which is slower for the torus (docs/performance.md, Kernels). The one compiled copy of the torus
// kernels is src/geometry/torus_kernels.cpp (torus.hpp, TorusKernels); every caller, the accuracy
// report included, calls it.
template <int Steps, bool Inflections, int N, class V, class Fn>
[[gnu::always_inline]] inline void bracketed_halley(V (&l)[N], V (&r)[N], const V (&fl)[N], const V& z0, const V& z1,
                                                    V (&x)[N], const simd::mask_t<V> (&active)[N], Fn&& fn,
                                                    const V& lo, const V& x_lo, const simd::mask_t<V>& use_lo) noexcept {
    simd::mask_t<V> left_neg[N], done[N];
    V last_step[N];
    for (int k = 0; k < N; ++k) {
        left_neg[k] = simd::mask_not(fl[k] > V(0));
        done[k] = simd::mask_not(active[k]);
        const simd::mask_t<V> from_lo = use_lo && (x_lo > l[k]) && (x_lo < r[k]);  // NaN: false
        last_step[k] = simd::select(from_lo && (l[k] == lo), simd::abs(x_lo - lo), V(0));
        // The steepest of l, r and (with Inflections) the inflection points clamped into [l, r]
        // (a two-level tree).
        V d1, d2;
        fn(l[k], d1, d2);
        const V slope_l = simd::abs(d1);
        fn(r[k], d1, d2);
        const V slope_r = simd::abs(d1);
        const V end = simd::select(slope_r > slope_l, r[k], l[k]);
        if constexpr (Inflections) {
            const V c0 = simd::min(simd::max(z0, l[k]), r[k]), c1 = simd::min(simd::max(z1, l[k]), r[k]);
            fn(c0, d1, d2);
            const V slope_c0 = simd::abs(d1);
            fn(c1, d1, d2);
            const V slope_c1 = simd::abs(d1);
            const V inner = simd::select(slope_c1 > slope_c0, c1, c0);
            x[k] = simd::select(simd::max(slope_c0, slope_c1) > simd::max(slope_l, slope_r), inner, end);
        } else {
            x[k] = end;
        }
        x[k] = simd::select(from_lo, x_lo, x[k]);
    }
    const V stop = lit<V>(kHalleyStop<V>);
    for (int it = 0; it < Steps; ++it) {
        unsigned running = 0;
        for (int k = 0; k < N; ++k) {
            V d1, d2;
            const V fx = fn(x[k], d1, d2);
            const simd::mask_t<V> same = (fx > V(0)) != left_neg[k];  // F(x) has F(l)'s sign
            l[k] = simd::select(same, x[k], l[k]);
            r[k] = simd::select(same, r[k], x[k]);
            const V two_d1 = d1 + d1;
            const V xn = x[k] - (fx * two_d1) / simd::fma(two_d1, d1, simd::neg(fx * d2));
            const simd::mask_t<V> inside = (xn >= l[k]) && (xn <= r[k]);  // NaN (0 / 0) is false
            const V next = simd::select(inside, xn, (l[k] + r[k]) * lit<V>(0.5));
            const V step = simd::abs(next - x[k]);
            x[k] = simd::select(done[k], x[k], next);
            done[k] = done[k] || (inside && (step <= stop) && (step <= last_step[k] * last_step[k]));
            last_step[k] = step;
            running |= simd::bits(simd::mask_not(done[k]));
        }
        if (running == 0u) break;
    }
}

// A critical point of f in one piece [l, r] where f' changes sign (fl, fr: f' at the ends), by
// the safeguarded Halley iteration of bracketed_halley on f'. Where f' goes from - to + (a
// minimum of f), any point x of the piece with sign_fn(x) < 0 separates the roots as well as the
// minimum itself does (the pieces on either side of x still hold at most one root each, present
// exactly when their end signs differ: on a piece that is decreasing then increasing, ends of
// opposite sign bracket one root and two negative ends none), so the first iterate (secant start
// included) where sign_fn < 0 is taken. The search stops once every lane of `change` has one:
// later iterates would not change those lanes, and the other lanes' results are not used.
// A minimum above zero has no such point; there the search stops as soon as `positive_fn(x, f'(x),
// l, r)` certifies f > 0 on the bracket [l, r] that holds the minimum (f is convex on the piece
// of a minimum, where f'' > 0, so it lies above its tangent at x): then f > 0 on the whole piece,
// and x with sign_fn(x) > 0 splits it into two pieces without a root whose end signs agree, as the
// minimum would. Rays passing beside the tube (most of a packet's misses) stop after one or two
// steps instead of running all of them.
// Returns the point and sign_fn's value there (computed by the search anyway: the caller's sign
// test of the point then costs nothing more on the latency chain).
template <class V>
struct CriticalPoint {
    V x, sign;
};
template <int Steps, class V, class D1Fn, class SignFn, class BoundFn>
[[gnu::always_inline]] inline CriticalPoint<V> critical_point(V l, V r, const V& fl, const V& fr,
                                                              const simd::mask_t<V>& change, D1Fn&& d1_fn,
                                                              SignFn&& sign_fn, BoundFn&& positive_fn) noexcept {
    const simd::mask_t<V> left_neg = simd::mask_not(fl > V(0));
    const simd::mask_t<V> minimum = change && (fr > V(0));
    const V secant = l - fl * (r - l) / (fr - fl);
    V x = simd::select((secant >= l) && (secant <= r), secant, (l + r) * lit<V>(0.5));
    V w = x, gw = x;
    simd::mask_t<V> taken = simd::mask_of<V>(false);
    for (int it = 0;; ++it) {
        V step;
        const V gx = sign_fn(x, step);
        const simd::mask_t<V> negative = minimum && (gx < V(0));
        w = simd::select(taken, w, x);
        gw = simd::select(taken, gw, gx);
        taken = taken || negative;
        if (it == Steps || (simd::bits(change) & ~simd::bits(taken)) == 0u) break;
        V d1, d2;
        const V fx = d1_fn(x, d1, d2);
        const simd::mask_t<V> same = (fx > V(0)) != left_neg;  // f'(x) has f'(l)'s sign
        l = simd::select(same, x, l);
        r = simd::select(same, r, x);
        // [l, r] still holds the minimum; a lane certified f > 0 there (so on its whole piece) is done.
        const simd::mask_t<V> clear = minimum && simd::mask_not(taken) && (gx > V(0)) && positive_fn(x, fx, l, r);
        w = simd::select(clear, x, w);
        gw = simd::select(clear, gx, gw);
        taken = taken || clear;
        if ((simd::bits(change) & ~simd::bits(taken)) == 0u) break;
        const V two_d1 = d1 + d1;
        const V xn = x - (fx * two_d1) / simd::fma(two_d1, d1, simd::neg(fx * d2));
        x = simd::select((xn >= l) && (xn <= r), xn, (l + r) * lit<V>(0.5));
    }
    return {w, gw};
}

// The first N roots in [lo, hi] (N = 1 to 4: a quartic has at most 4) of a function with the sign of the monic quartic
// `f`; `sign_fn(x, step)` returns that function's value and sets step to its Newton step, value /
// derivative (callers fold the two divisions of a quotient derivative into one). found[j]: a j-th
// root exists in [lo, hi]; the roots are ordered.
template <class V, int N>
struct FirstRoots {
    simd::mask_t<V> found[N];
    V x[N];
};
template <int N, class V, class SignFn>
[[gnu::always_inline]] inline FirstRoots<V, N> first_roots_isolated(const Quartic<V>& f, const V& lo, const V& hi, SignFn&& sign_fn) noexcept {
    static_assert(N >= 1 && N <= 4, "one to four roots");
    // Roots of f'' = 12 x^2 + 6 c3 x + 2 c2, i.e. x^2 + (c3/2) x + c2/6: mid -+ h, mid = -c3/4.
    // Textbook form on purpose: they only bound the pieces where f' is monotone, and an error
    // there moves f' by O(error^2) (f' is flat at its extrema), so no division is spent on them.
    const V mid = f.c3 * lit<V>(-0.25);
    const V hd = simd::fma(mid, mid, f.c2 * lit<V>(-1.0 / 6.0));
    const simd::mask_t<V> z_real = hd >= V(0);
    const V h = simd::sqrt(simd::select(z_real, hd, V(0)));
    const V z0 = simd::select(z_real, mid - h, lo);
    const V z1 = simd::select(z_real, mid + h, lo);
    const V b1 = simd::min(simd::max(z0, lo), hi);
    const V b2 = simd::min(simd::max(z1, lo), hi);
    // Critical points of f, one per piece where f' is monotone (or the piece's left end).
    const auto d1_fn = [&](const V& x, V& d, V& dd) {
        d = f.d2(x);
        dd = simd::fma(lit<V>(24), x, lit<V>(6) * f.c3);
        return f.d1(x);
    };
    const V ends[4] = {lo, b1, b2, hi};
    // f > 0 on [l, r] around a minimum (critical_point): the tangent at x, f(x) + f'(x) (y - x),
    // bounds the convex f from below, so its smaller end value is a lower bound. It must clear
    // a margin for rounding: 1e-5 (about 80 float epsilons) of the magnitudes of the terms of f(x) and of
    // f'(x) (r - l), plus 1e-5 absolute for the coefficients' own rounding (they are O(1) for
    // the torus, whose origin is moved next to it). A margin too large only stops fewer lanes.
    const V a3 = simd::abs(f.c3), a2 = simd::abs(f.c2), a1 = simd::abs(f.c1), a0 = simd::abs(f.c0);
    const auto positive_fn = [&](const V& x, const V& d1x, const V& l, const V& r) {
        const V ax = simd::abs(x), x2 = x * x;
        const V mag = simd::fma(x2, simd::fma(ax + a3, ax, a2), simd::fma(a1, ax, a0));
        const V mag1 = simd::fma(x2, simd::fma(V(4), ax, V(3) * a3), simd::fma(V(2) * a2, ax, a1));
        const V low = f.value(x) + simd::min(d1x * (l - x), d1x * (r - x));
        return low > lit<V>(1e-5) * (simd::fma(mag1, r - l, mag) + V(1));
    };
    // One convex piece: in every lane b2 == lo, i.e. z1 <= lo, f'' has no real root, or the
    // segment is empty. Then f'' > 0 on (lo, hi], f' is increasing there, and the pieces [lo, b1]
    // and [b1, b2] are empty. The general path would skip them and compute the same values in
    // every lane; this path only avoids work: it does not wait for the roots of f'' (nothing in
    // it depends on them), evaluates sign_fn and f' at lo and hi only (b1 and b2 equal lo), and
    // starts the refinement from the bracket's ends only (the inflection candidates clamp to l:
    // bracketed_halley<.., false>). It is the common case for packets that reach the solver from
    // a camera; written out rather than as the general loop run over ends {lo, lo, lo, hi}, which
    // is slower (docs/performance.md, Kernels).
    const bool convex = simd::all(b2 <= lo);
    // Halley's step from lo, the refinement's start where it falls inside the first root's piece
    // (bracketed_halley); it waits for nothing but the coefficients.
    const V d1_lo = f.d1(lo);
    V x_lo;
    {
        const V f_lo = f.value(lo), two_d1 = d1_lo + d1_lo;
        x_lo = lo - (f_lo * two_d1) / simd::fma(two_d1, d1_lo, simd::neg(f_lo * f.d2(lo)));
    }
    V g[5], w[3];
    {
        V step;
        g[1] = sign_fn(lo, step);
        g[4] = sign_fn(hi, step);
    }
    g[0] = g[1];
    if (convex) {
        const V d1_hi = f.d1(hi);
        g[2] = g[1];
        g[3] = g[1];
        w[0] = lo, w[1] = lo, w[2] = lo;
        const simd::mask_t<V> change = (d1_lo > V(0)) != (d1_hi > V(0));
        if (simd::any(change)) {
            const CriticalPoint<V> c =
                critical_point<kCriticalPointSteps<V>>(lo, hi, d1_lo, d1_hi, change, d1_fn, sign_fn, positive_fn);
            w[2] = simd::select(change, c.x, lo);
            g[3] = simd::select(change, c.sign, g[3]);
        }
    } else {
        const V d1_ends[4] = {d1_lo, f.d1(b1), f.d1(b2), f.d1(hi)};
        // A piece whose f' has no sign change in any lane is skipped (its point is the piece's left
        // end in every lane, whether refined or not, so skipping changes no lane's bits). The pieces
        // run one after another; they are independent, so out-of-order execution overlaps them.
        // g: sign_fn at lo, the three points and hi, i.e. at ends[k] for a skipped piece k (those
        // values and hi's do not wait for the searches) and from the search otherwise.
        {
            V step;
            g[2] = sign_fn(b1, step);
            g[3] = sign_fn(b2, step);
        }
        for (int k = 0; k < 3; ++k) {
            const simd::mask_t<V> change = (d1_ends[k] > V(0)) != (d1_ends[k + 1] > V(0));
            w[k] = ends[k];
            if (simd::none(change)) continue;
            const CriticalPoint<V> c = critical_point<kCriticalPointSteps<V>>(ends[k], ends[k + 1], d1_ends[k],
                                                                              d1_ends[k + 1], change, d1_fn, sign_fn, positive_fn);
            w[k] = simd::select(change, c.x, ends[k]);
            g[k + 1] = simd::select(change, c.sign, g[k + 1]);
        }
    }
    // Pieces [lo, w0], [w0, w1], [w1, w2], [w2, hi] each hold at most one root; take the first N
    // with a sign change (scan from the last; each change pushes the earlier picks down a slot).
    const V pts[5] = {lo, w[0], w[1], w[2], hi};
    FirstRoots<V, N> out;
    V l[N], r[N], gl[N];
    for (int j = 0; j < N; ++j) {
        out.found[j] = simd::mask_of<V>(false);
        l[j] = lo, r[j] = lo, gl[j] = V(1);
    }
    for (int k = 3; k >= 0; --k) {
        const simd::mask_t<V> change = (g[k] > V(0)) != (g[k + 1] > V(0));
        for (int j = N - 1; j > 0; --j) {
            out.found[j] = (change && out.found[j - 1]) || (simd::mask_not(change) && out.found[j]);
            l[j] = simd::select(change, l[j - 1], l[j]);
            r[j] = simd::select(change, r[j - 1], r[j]);
            gl[j] = simd::select(change, gl[j - 1], gl[j]);
        }
        out.found[0] = out.found[0] || change;
        l[0] = simd::select(change, pts[k], l[0]);
        r[0] = simd::select(change, pts[k + 1], r[0]);
        gl[0] = simd::select(change, g[k], gl[0]);
    }
    // No lane with a root: nothing to refine (out.x is unspecified where found is false).
    if (simd::none(out.found[0])) {
        for (int j = 0; j < N; ++j) out.x[j] = lo;
        return out;
    }
    // Refine: safeguarded Halley on the polynomial itself (no square root), then
    // kPolishSteps plain Newton steps on sign_fn, the better conditioned function, kept only while
    // they stay finite and inside the piece.
    const auto f_fn = [&](const V& x, V& d, V& dd) {
        d = f.d1(x);
        dd = f.d2(x);
        return f.value(x);
    };
    V bl[N], br[N];
    for (int j = 0; j < N; ++j) bl[j] = l[j], br[j] = r[j];
    if (convex)  // z0 and z1 clamp to l in every lane: the two inflection candidates cannot win
        bracketed_halley<kRootSteps<V>, false>(bl, br, gl, z0, z1, out.x, out.found, f_fn, lo, x_lo,
                                               simd::mask_of<V>(true));
    else
        bracketed_halley<kRootSteps<V>, true>(bl, br, gl, z0, z1, out.x, out.found, f_fn, lo, x_lo, b2 <= lo);
    for (int it = 0; it < kPolishSteps; ++it) {
        for (int j = 0; j < N; ++j) {
            V step;
            sign_fn(out.x[j], step);
            const V xn = out.x[j] - step;
            out.x[j] = simd::select(simd::is_finite(xn) && (xn >= l[j]) && (xn <= r[j]), xn, out.x[j]);
        }
    }
    return out;
}

template <class V>
struct FirstRoot {
    simd::mask_t<V> found;
    V x;
};
template <class V, class SignFn>
inline FirstRoot<V> first_root_isolated(const Quartic<V>& f, const V& lo, const V& hi, SignFn&& sign_fn) noexcept {
    const FirstRoots<V, 1> r = first_roots_isolated<1>(f, lo, hi, sign_fn);
    return {r.found[0], r.x[0]};
}

}  // namespace lanecast
