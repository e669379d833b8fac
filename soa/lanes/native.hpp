// SPDX-License-Identifier: Apache-2.0
// soa/lanes/native.hpp — the packet types of this build: the 8-lane types always (avx2.hpp),
// the 16-lane ones when the TU is compiled for AVX-512 (avx512.hpp), the renderer's packet (the
// widest) and the column padding that fits the widest of them.
#pragma once

#include "soa/lanes/avx2.hpp"

#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512DQ__) && defined(__AVX512VL__)
#include "soa/lanes/avx512.hpp"
#else
#define LANECAST_HAS_LANES16 0
#endif

#include <cstddef>

namespace lanecast::simd {

#if LANECAST_HAS_LANES16
inline constexpr std::size_t kWidestNative = floatv16::size;
// The packet the tile renderer shades and traces: the widest native batch.
using render_floatv = floatv16;
#else
inline constexpr std::size_t kWidestNative = kWidth;
using render_floatv = floatv;
#endif
// Columns are padded for the widest lane type, a Lockstep of the widest native batch (pair.hpp).
inline constexpr std::size_t kPadWidth = 2 * kWidestNative;

}  // namespace lanecast::simd
