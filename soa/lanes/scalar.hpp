// SPDX-License-Identifier: Apache-2.0
// soa/lanes/scalar.hpp — the lane vocabulary for scalar lane types (float, double, int32): the
// scalar fallback and the oracle every packet type is tested against, lane for lane.
//
// lane_traits<V> names a lane type's scalar, mask and index types and its width; the packet
// headers (avx2.hpp, avx512.hpp, pair.hpp) specialise it. Every operation here is the exactly
// rounded std:: one, so a packet lane that performs the same operation gives the same bits.
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace lanecast::simd {

// ---- traits: scalar_t<V>, mask_t<V>, index_t<V>, width_v<V> -------------------------------

template <class V>
struct lane_traits {
    static_assert(std::is_floating_point_v<V> || std::is_integral_v<V>,
                  "scalar lane types are float, double or an integer");
    using scalar = V;
    using mask = bool;
    using index = std::int32_t;
    static constexpr std::size_t width = 1;
};
template <class V>
using scalar_t = typename lane_traits<V>::scalar;
template <class V>
using mask_t = typename lane_traits<V>::mask;
template <class V>
using index_t = typename lane_traits<V>::index;
template <class V>
inline constexpr std::size_t width_v = lane_traits<V>::width;
template <class V>
inline constexpr bool is_simd_v = (width_v<V> > 1);

// ---- masks -----------------------------------------------------------------------------------

inline bool mask_not(bool m) noexcept { return !m; }

template <class S, std::enable_if_t<std::is_arithmetic_v<S>, int> = 0>
constexpr S select(bool m, S a, S b) noexcept {
    return m ? a : b;
}
constexpr bool any(bool m) noexcept { return m; }
constexpr bool all(bool m) noexcept { return m; }
constexpr bool none(bool m) noexcept { return !m; }
// Number of set lanes (statistics only; never steers a kernel).
constexpr int count(bool m) noexcept { return m ? 1 : 0; }
// Lane i of a mask as a bitmask bit (tests, compaction of active lanes).
constexpr unsigned bits(bool m) noexcept { return m ? 1u : 0u; }
// Float mask from an index-lane comparison.
constexpr bool to_float_mask(bool m) noexcept { return m; }

// ---- arithmetic ------------------------------------------------------------------------------

// -x as a sign-bit flip, so -(+0) is -0 in every lane type (kernels write simd::neg(x) for
// every lane value: a packet type whose operator- computes 0 - x would give +0).
inline float neg(float x) noexcept { return -x; }
inline double neg(double x) noexcept { return -x; }

// Fused multiply-add, one rounding.
inline float fma(float a, float b, float c) noexcept { return std::fma(a, b, c); }
inline double fma(double a, double b, double c) noexcept { return std::fma(a, b, c); }
inline float sqrt(float x) noexcept { return std::sqrt(x); }
inline double sqrt(double x) noexcept { return std::sqrt(x); }
inline float abs(float x) noexcept { return std::fabs(x); }
inline double abs(double x) noexcept { return std::fabs(x); }
// |a| with the sign of b (exact: a bit move).
inline float copysign(float a, float b) noexcept { return std::copysign(a, b); }
inline double copysign(double a, double b) noexcept { return std::copysign(a, b); }

// Raw reciprocal estimate in the packet types (the named fast accuracy modes only); scalars
// emulate no hardware table and return the exact quotient, so those modes are tested with
// tolerances, not bitwise.
inline float rcp_estimate(float x) noexcept { return 1.0f / x; }
inline double rcp_estimate(double x) noexcept { return 1.0 / x; }

// ---- bit-level helpers for exactly rounded transcendental code (pow in Phong) ---------------

// x = m * 2^e with m in [1, 2), for finite normal x > 0. Exact (a bit move).
inline float split_exponent(float x, float& mantissa) noexcept {
    const auto bits_x = std::bit_cast<std::int32_t>(x);
    mantissa = std::bit_cast<float>((bits_x & 0x007fffff) | 0x3f800000);
    return static_cast<float>((bits_x >> 23) - 127);
}
inline double split_exponent(double x, double& mantissa) noexcept {
    const auto bits_x = std::bit_cast<std::int64_t>(x);
    mantissa = std::bit_cast<double>((bits_x & 0x000fffffffffffffLL) | 0x3ff0000000000000LL);
    return static_cast<double>((bits_x >> 52) - 1023);
}

// 2^n for integral n in [-126, 127] (float) or [-1022, 1023] (double). Exact.
inline float pow2_int(float n) noexcept {
    return std::bit_cast<float>((static_cast<std::int32_t>(n) + 127) << 23);
}
inline double pow2_int(double n) noexcept {
    return std::bit_cast<double>((static_cast<std::int64_t>(n) + 1023) << 52);
}

// Round to the nearest integer, ties to even (std::nearbyint in the default rounding mode). Exact.
inline float round_even(float x) noexcept { return std::nearbyint(x); }
inline double round_even(double x) noexcept { return std::nearbyint(x); }

// Horizontal minimum / maximum of the lanes: a scalar is its own.
inline float reduce_min(float x) noexcept { return x; }
inline float reduce_max(float x) noexcept { return x; }

inline bool get(bool m, std::size_t) noexcept { return m; }

}  // namespace lanecast::simd
