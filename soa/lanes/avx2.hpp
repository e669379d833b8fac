// SPDX-License-Identifier: Apache-2.0
// soa/lanes/avx2.hpp — the default packet types: 8 x float (simd::floatv) and 4 x double
// (simd::doublev, for the precision experiments) on xsimd::fma3<xsimd::avx2>, and the AVX2
// intrinsics xsimd 8.1 does not provide or provides slowly (movemask, horizontal min/max,
// the reciprocal estimate).
#pragma once

#include "soa/lanes/batch.hpp"

#include <bit>
#include <cstddef>
#include <cstdint>

namespace lanecast::simd {

// Fixed ISA, named explicitly: xsimd::batch<float> follows -march (16 wide under -march=native
// on AVX-512) and plain xsimd::avx2 makes fma() two roundings. Every TU is built with
// -march=x86-64-v3 or above; a TU without AVX2+FMA fails to compile here (xsimd's static_assert).
using arch = xsimd::fma3<xsimd::avx2>;
template <class T>
using batch = xsimd::batch<T, arch>;
using floatv = batch<float>;
using doublev = batch<double>;
using intv = batch<std::int32_t>;
using longv = batch<std::int64_t>;
inline constexpr std::size_t kWidth = floatv::size;
static_assert(kWidth == 8, "lanecast's default build is 8 lanes of float");

inline int count(const xsimd::batch_bool<float, arch>& m) noexcept {
    return std::popcount(static_cast<unsigned>(_mm256_movemask_ps(m)));
}
inline int count(const xsimd::batch_bool<double, arch>& m) noexcept {
    return std::popcount(static_cast<unsigned>(_mm256_movemask_pd(m)));
}
inline unsigned bits(const xsimd::batch_bool<float, arch>& m) noexcept {
    return static_cast<unsigned>(_mm256_movemask_ps(m));
}
inline unsigned bits(const xsimd::batch_bool<double, arch>& m) noexcept {
    return static_cast<unsigned>(_mm256_movemask_pd(m));
}

// Raw reciprocal estimate (~12 bits on AVX: max relative error 1.5 * 2^-12); the named fast
// accuracy modes only. doublev has no estimate instruction and divides.
inline floatv rcp_estimate(const floatv& x) noexcept { return floatv(_mm256_rcp_ps(x)); }
inline doublev rcp_estimate(const doublev& x) noexcept { return doublev(1.0) / x; }

// Horizontal minimum / maximum of the lanes (callers pass finite values or +-inf; a NaN lane
// gives an unspecified lane's value). Three shuffle + min/max steps instead of a store and a
// scalar loop.
inline float reduce_min(const floatv& v) noexcept {
    __m256 m = _mm256_min_ps(v, _mm256_permute2f128_ps(v, v, 1));
    m = _mm256_min_ps(m, _mm256_shuffle_ps(m, m, 0x4e));
    m = _mm256_min_ps(m, _mm256_shuffle_ps(m, m, 0xb1));
    return _mm256_cvtss_f32(m);
}
inline float reduce_max(const floatv& v) noexcept {
    __m256 m = _mm256_max_ps(v, _mm256_permute2f128_ps(v, v, 1));
    m = _mm256_max_ps(m, _mm256_shuffle_ps(m, m, 0x4e));
    m = _mm256_max_ps(m, _mm256_shuffle_ps(m, m, 0xb1));
    return _mm256_cvtss_f32(m);
}

}  // namespace lanecast::simd
