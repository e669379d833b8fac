// SPDX-License-Identifier: Apache-2.0
// src/cli/cpu_guard.cpp — the lanecast program refuses a CPU without this build's instructions
// before any of its code that uses them runs.
//
// Every other source of the program is compiled for LANECAST_ARCH (AVX2 + FMA, or AVX-512), and
// the compiler may use those instructions anywhere, static initialisers included: a check in
// main() comes too late (a static table's initialiser dies of SIGILL first). This file alone is
// compiled for baseline x86-64 (CMakeLists.txt), and its constructor runs first among the
// program's (priority 101, before every default-priority initialiser of the executable): on a
// CPU without the build's ISA it prints one line and exits with status 1.
// tests/cli/test_cpu_levels.sh runs the program on emulated older CPUs.
#include <cstdio>
#include <cstdlib>

namespace {

#if defined(LANECAST_REQUIRES_AVX512)
constexpr const char* kRequired = "AVX-512 F, BW, DQ and VL (x86-64-v4)";
#else
constexpr const char* kRequired = "AVX2 and FMA (x86-64-v3)";
#endif

bool cpu_has_build_isa() {
    __builtin_cpu_init();
#if defined(LANECAST_REQUIRES_AVX512)
    if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512bw") ||
        !__builtin_cpu_supports("avx512dq") || !__builtin_cpu_supports("avx512vl"))
        return false;
#endif
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}

__attribute__((constructor(101))) void refuse_unsupported_cpu() {
    if (cpu_has_build_isa()) return;
    std::fprintf(stderr, "lanecast: error: this CPU lacks %s, which this build requires\n", kRequired);
    std::_Exit(1);
}

}  // namespace
