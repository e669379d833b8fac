// SPDX-License-Identifier: Apache-2.0
// src/shading/power.hpp — x^q for x in [0, 1] and real q >= 0, written once over the lane type V.
//
// Why a real exponent: Phong's specular term is (R.V)^q, and scene authors write non-integer
// shininess (POV-Ray's phong_size and specular roughness are reals; 1/roughness is rarely an
// integer), spot falloffs too. Repeated squaring would restrict q to integers.
// Why our own pow: xsimd::pow is not std::pow (different algorithm and rounding), and std::pow has
// no SIMD form, so neither keeps the promise that every SIMD lane equals the scalar float
// instantiation bit for bit. This pow uses only exactly rounded operations (+ - * /, fma,
// compares, selects) and exact bit moves (simd::split_exponent, simd::pow2_int, simd::round_even).
//
// Algorithm: x^q = 2^(q log2 x), with the exponent carried as an unevaluated sum hi + lo
// ("double-float"), because |q log2 x| reaches ~100 for results near 1e-30 and a one-ulp error in
// a float exponent would already cost 6e-6 of relative error in the result.
//  1. x = m 2^e with m in [sqrt(1/2), sqrt(2)) (subnormal x rescaled by 2^digits first).
//  2. ln m = f - (hfsq - s (hfsq + R(s^2))), f = m - 1 (exact, Sterbenz), hfsq = f^2 / 2,
//     s = f / (2 + f), R the atanh series (the log1p split of fdlibm's e_log.c, Sun 1993): the
//     leading f - hfsq is kept exact as a pair (fma, TwoSum), every rounding sits in the small
//     s (hfsq + R) term.
//  3. log2 x = e + ln m * log2(e) as hi + lo (TwoSum, fma product errors, log2(e) split in two).
//  4. y = q log2 x as hi + lo; n = round_even(hi); r = (hi - n) + lo (hi - n exact), |r| <= 1/2.
//  5. 2^r by its degree-7 Taylor polynomial in Horner form with fma (truncation < 6e-9), times
//     2^n (exact). Results below the smallest normal (n < min_exponent - 1) flush to 0.
// Special values: x^0 = 1 for every x (0^0 = 1, as std::pow), 0^q = 0 for q > 0, 1^q = 1 exactly.
// Domain: 0 <= x <= 1 (callers clamp) and finite q >= 0; outside it the result is unspecified
// (but computed without traps).
// Accuracy (tests/test_phong.cpp "power: relative error vs std::pow"): for float lanes, relative
// error <= 2e-6 against std::pow in double wherever the true result is >= 1e-30 (measured maximum
// about 7e-7 over 4 million samples); for double lanes the same algorithm is good to ~1e-8 (its polynomials are float-grade).
#pragma once

#include "soa/lanes.hpp"

#include <limits>

namespace lanecast {

namespace detail {

// a + b = s + err exactly (Knuth's TwoSum, no precondition on magnitudes).
template <class V>
inline V two_sum(const V& a, const V& b, V& err) noexcept {
    const V s = a + b;
    const V bb = s - a;
    err = (a - (s - bb)) + (b - bb);
    return s;
}

}  // namespace detail

template <class V>
inline V power(const V& x, const V& q) noexcept {
    using S = simd::scalar_t<V>;
    using L = std::numeric_limits<S>;
    constexpr long double kLog2e = 1.442695040888963407359924681001892137L;
    constexpr S kLog2eHi = S(kLog2e);
    constexpr S kLog2eLo = S(kLog2e - static_cast<long double>(kLog2eHi));
    constexpr S kMinExponent = S(L::min_exponent - 1);  // -126 (float), -1022 (double)

    // 1. Rescale subnormals so split_exponent sees a normal number (x = 0 is patched at the end).
    const simd::mask_t<V> tiny = x < V(L::min());
    const V xs = simd::select(tiny, x * V(S(1ull << (L::digits - 1)) * S(2)), x);
    V m;
    V e = simd::split_exponent(xs, m);
    e = simd::select(tiny, e - V(S(L::digits)), e);
    const simd::mask_t<V> big = m > V(S(1.41421356237309504880L));
    m = simd::select(big, m * V(S(0.5)), m);
    e = simd::select(big, e + V(S(1)), e);

    // 2. ln m = (f - hfsq) + s (hfsq + R), f - hfsq carried exactly, roundings only in the tail.
    const V f = m - V(S(1));
    const V s = f / (V(S(2)) + f);
    const V z = s * s;
    V r_poly = V(S(2.0L / 11.0L));
    r_poly = simd::fma(r_poly, z, V(S(2.0L / 9.0L)));
    r_poly = simd::fma(r_poly, z, V(S(2.0L / 7.0L)));
    r_poly = simd::fma(r_poly, z, V(S(2.0L / 5.0L)));
    r_poly = simd::fma(r_poly, z, V(S(2.0L / 3.0L)));
    const V big_r = r_poly * z;
    const V half_f = V(S(0.5)) * f;                       // exact
    const V hfsq = half_f * f;
    const V hfsq_err = simd::fma(half_f, f, simd::neg(hfsq));         // f^2/2 - hfsq, exact
    V a_lo;
    const V a_hi = detail::two_sum(f, simd::neg(hfsq), a_lo);         // f - hfsq, exact as a pair
    const V tail = (s * (hfsq + big_r) - hfsq_err) + a_lo;  // ln m = a_hi + tail

    // 3. ln m = ln_hi + ln_lo (TwoSum), then log2 x = e + ln m log2(e) as lg_hi + lg_lo, each
    //    lo part a few ulp of its hi part.
    V ln_lo;
    const V ln_hi = detail::two_sum(a_hi, tail, ln_lo);
    const V p_hi = ln_hi * V(kLog2eHi);
    const V p_err = simd::fma(ln_hi, V(kLog2eHi), simd::neg(p_hi));
    const V p_lo = simd::fma(ln_lo, V(kLog2eHi), simd::fma(ln_hi, V(kLog2eLo), p_err));
    V sum_err;
    const V lg_hi = detail::two_sum(e, p_hi, sum_err);
    const V lg_lo = sum_err + p_lo;

    // 4. y = q log2 x as y_hi + y_lo; n = nearest integer; r = the remaining fraction.
    const V y_hi = q * lg_hi;
    const V y_lo = simd::fma(q, lg_hi, simd::neg(y_hi)) + q * lg_lo;
    const V n = simd::round_even(y_hi);
    const V r = (y_hi - n) + y_lo;

    // 5. 2^r by Taylor (coefficients ln2^k / k!), then the exact scale 2^n.
    V p = V(S(1.525273380405984028002543901200963816962e-5L));
    p = simd::fma(p, r, V(S(1.540353039338160995443709733274234796153e-4L)));
    p = simd::fma(p, r, V(S(1.333355814642844342341222198799617473078e-3L)));
    p = simd::fma(p, r, V(S(9.618129107628477161979071573658865479929e-3L)));
    p = simd::fma(p, r, V(S(5.550410866482157995314226376862175735935e-2L)));
    p = simd::fma(p, r, V(S(2.402265069591007123335512631633324858653e-1L)));
    p = simd::fma(p, r, V(S(6.931471805599453094172321214581765680755e-1L)));
    p = simd::fma(p, r, V(S(1)));
    // n is an integer <= 0 in the domain; NaN or out-of-range n is clamped before the bit move.
    const simd::mask_t<V> representable = n >= V(kMinExponent);
    const V n_safe = simd::select(representable && (n <= V(S(0))), n, V(S(0)));
    const V scaled = simd::select(representable, p * simd::pow2_int(n_safe), V(S(0)));

    // Special values: x^0 = 1 (also 0^0), 0^q = 0 for q > 0.
    const V zero_base = simd::select(q == V(S(0)), V(S(1)), V(S(0)));
    const V result = simd::select(x == V(S(0)), zero_base, scaled);
    return simd::select(q == V(S(0)), V(S(1)), result);
}

}  // namespace lanecast
