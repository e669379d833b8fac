// SPDX-License-Identifier: Apache-2.0
// src/platform/target.hpp — LANECAST_TARGET, the namespace of a per-target source's copy: avx2
// in the baseline (x86-64-v3) copy, avx512 in the x86-64-v4 one. CMakeLists.txt compiles each
// of LANECAST_TARGET_SOURCES once per target and defines the macro; a per-target source puts
// every definition that is not a template instantiation (its entry points, its dispatch table)
// in namespace lanecast::LANECAST_TARGET, so the copies never define the same symbol.
#pragma once

#include "soa/lanes.hpp"

#if !defined(LANECAST_TARGET)
#error "a per-target source: CMakeLists.txt compiles it once per target with LANECAST_TARGET defined"
#endif

#define LANECAST_TARGET_IS_avx2 0
#define LANECAST_TARGET_IS_avx512 1
#define LANECAST_TARGET_WIDE_(t) LANECAST_TARGET_IS_##t
#define LANECAST_TARGET_WIDE(t) LANECAST_TARGET_WIDE_(t)
// The avx512 copy, and only it, is compiled for AVX-512 (16-lane packets).
static_assert(LANECAST_TARGET_WIDE(LANECAST_TARGET) == LANECAST_HAS_LANES16,
              "the avx512 copy is compiled with -march=x86-64-v4, the avx2 copy without AVX-512");
