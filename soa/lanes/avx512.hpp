// SPDX-License-Identifier: Apache-2.0
// soa/lanes/avx512.hpp — the 16-lane packet type: 16 x float (simd::floatv16) on
// xsimd::avx512bw, in translation units compiled for x86-64-v4 only (the avx512 copy of the
// per-target sources, lanecast_tests_avx512, bench_shapes_avx512: CMakeLists.txt).
//
// Kernels, their tests and bench_shapes_avx512 instantiate floatv16 beside floatv; the tile
// renderer, the stream tracers, `trace` and the queries run 16-lane packets there
// (simd::render_floatv, native.hpp); BVH nodes and a single ray's leaf lanes stay 8 wide
// (docs/design.md, "Known limits"). xsimd 8.1's AVX-512 negation is 0 - x (-(+0) = +0), so kernels negate with
// simd::neg (batch.hpp), never with operator-.
#pragma once

#if !(defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512DQ__) && defined(__AVX512VL__))
#error "soa/lanes/avx512.hpp needs AVX-512 F, BW, DQ and VL (-march=x86-64-v4); include soa/lanes.hpp"
#endif

#include "soa/lanes/batch.hpp"

#include <bit>
#include <cstddef>
#include <cstdint>

#define LANECAST_HAS_LANES16 1

namespace lanecast::simd {

using arch16 = xsimd::avx512bw;
using floatv16 = xsimd::batch<float, arch16>;
using intv16 = xsimd::batch<std::int32_t, arch16>;
static_assert(floatv16::size == 16, "AVX-512 batches are 16 lanes of float");

// AVX-512 masks are bit registers already (k0-k7).
inline unsigned bits(const xsimd::batch_bool<float, arch16>& m) noexcept {
    return static_cast<unsigned>(static_cast<__mmask16>(m));
}
inline int count(const xsimd::batch_bool<float, arch16>& m) noexcept { return std::popcount(bits(m)); }

// xsimd 8.1 has no AVX-512 fma kernel: its generic fallback is a * b + c, two roundings.
inline floatv16 fma(const floatv16& a, const floatv16& b, const floatv16& c) noexcept {
    return floatv16(_mm512_fmadd_ps(a, b, c));
}

inline floatv16 rcp_estimate(const floatv16& x) noexcept { return floatv16(_mm512_rcp14_ps(x)); }  // ~14 bits

inline float reduce_min(const floatv16& v) noexcept { return _mm512_reduce_min_ps(v); }
inline float reduce_max(const floatv16& v) noexcept { return _mm512_reduce_max_ps(v); }

}  // namespace lanecast::simd
