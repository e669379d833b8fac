// SPDX-License-Identifier: Apache-2.0
// soa/lanes/native.hpp — the packet types of this translation unit's target: the 8-lane types
// always (avx2.hpp), the 16-lane ones when the TU is compiled for AVX-512 (avx512.hpp: the
// per-target sources' avx512 copy, CMakeLists.txt), the renderer's packet (the widest), and the
// column padding, which is the same for every target.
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
// Columns are padded for the widest lane type of any target, a Lockstep of two 16-lane batches
// (pair.hpp). It must not depend on the TU's target: the baseline fills the tables the avx512
// target's kernels read, so every TU must agree on their layout.
inline constexpr std::size_t kPadWidth = 32;
static_assert(kPadWidth % (2 * kWidestNative) == 0, "a column holds whole Locksteps of the widest batch");

}  // namespace lanecast::simd
