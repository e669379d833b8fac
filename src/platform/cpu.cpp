// SPDX-License-Identifier: Apache-2.0
// src/platform/cpu.cpp — CPU feature detection with the compiler's cpuid support
// (__builtin_cpu_supports, which also checks that the OS saves the vector registers).
#include "src/platform/cpu.hpp"

#include "soa/lanes.hpp"  // LANECAST_HAS_LANES16: which ISA this build's kernels use

namespace lanecast::platform {

bool cpu_supported() noexcept {
    __builtin_cpu_init();
#if LANECAST_HAS_LANES16
    if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512bw") ||
        !__builtin_cpu_supports("avx512dq") || !__builtin_cpu_supports("avx512vl")) {
        return false;
    }
#endif
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}

const char* required_isa() noexcept {
#if LANECAST_HAS_LANES16
    return "AVX-512 F, BW, DQ and VL (x86-64-v4)";
#else
    return "AVX2 and FMA (x86-64-v3)";
#endif
}

}  // namespace lanecast::platform
