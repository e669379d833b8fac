// SPDX-License-Identifier: Apache-2.0
// src/geometry/exp.hpp — e^x for x <= 0, written once over the lane type V (float lanes), for the
// exponential field of blobs (src/geometry/blob.hpp).
//
// Why our own exp: xsimd::exp is not std::exp (different algorithm and rounding), and std::exp
// has no SIMD form, so neither keeps the promise that every SIMD lane equals the scalar float
// instantiation bit for bit. This one uses only exactly rounded operations (+ - *, fma, compares,
// selects) and exact bit moves (simd::round_even, simd::pow2_int), as src/shading/power.hpp does.
// Algorithm (Cody and Waite's reduction, W. J. Cody, W. Waite, "Software Manual for the
// Elementary Functions", 1980): n = round_even(x log2 e), r = x - n ln 2 with ln 2 split in two
// (the high part's product with n is exact inside the fma), |r| <= ln 2 / 2 + a rounding; e^r by
// its degree-7 Taylor polynomial in Horner form with fma (truncation < 6e-9 relative), times 2^n
// (exact). Results below the smallest normal float (n < -126) flush to 0, as do -Inf and NaN.
// Accuracy (tests/test_blob.cpp "exp_nonpositive"): relative error <= 4 float ulps (2.4e-7)
// against std::exp in double wherever the result is a normal float; the blob kernel's interval
// bounds allow for that (kBlobRoundingSlack).
#pragma once

#include "soa/lanes.hpp"

#include <type_traits>

namespace lanecast {

inline constexpr float kExpRelativeError = 2.4e-7f;

template <class V>
inline V exp_nonpositive(const V& x) noexcept {
    using S = simd::scalar_t<V>;
    static_assert(std::is_same_v<S, float>, "float lanes: the polynomial and the constants are float-grade");
    constexpr S kLog2e = S(1.442695040888963407359924681001892137L);
    constexpr S kLn2Hi = S(0.693145751953125L);               // 16 significant bits: n * kLn2Hi is exact
    constexpr S kLn2Lo = S(1.428606820309417232121458176568e-6L);  // ln 2 - kLn2Hi
    const V n = simd::round_even(x * V(kLog2e));
    V r = simd::fma(n, V(-kLn2Hi), x);
    r = simd::fma(n, V(-kLn2Lo), r);
    V p = V(S(1.0L / 5040));
    p = simd::fma(p, r, V(S(1.0L / 720)));
    p = simd::fma(p, r, V(S(1.0L / 120)));
    p = simd::fma(p, r, V(S(1.0L / 24)));
    p = simd::fma(p, r, V(S(1.0L / 6)));
    p = simd::fma(p, r, V(S(0.5L)));
    p = simd::fma(p, r, V(S(1)));
    p = simd::fma(p, r, V(S(1)));
    // n in [-126, 0] scales exactly; NaN or out-of-range n is replaced before the bit move.
    const simd::mask_t<V> representable = (n >= V(S(-126))) && (n <= V(S(0)));
    const V n_safe = simd::select(representable, n, V(S(0)));
    return simd::select(representable, p * simd::pow2_int(n_safe), V(S(0)));
}

}  // namespace lanecast
