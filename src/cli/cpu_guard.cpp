// SPDX-License-Identifier: Apache-2.0
// src/cli/cpu_guard.cpp — the lanecast program refuses a CPU without the baseline instruction
// set (AVX2 + FMA, x86-64-v3) before any of its code that uses it runs.
//
// Every other source of the program is compiled for the baseline (the avx512 copy of the
// per-target sources runs only where the CPU has AVX-512: src/platform/cpu.hpp), and the compiler
// may use its instructions anywhere, static initialisers included: a check in main() comes too
// late (a static table's initialiser dies of SIGILL first). This file alone is compiled for
// x86-64 (CMakeLists.txt), and its constructor runs first among the program's (priority 101,
// before every default-priority initialiser of the executable): on a CPU without the baseline it
// prints one line and exits with status 1. tests/cli/test_cpu_levels.sh runs the program on
// emulated older CPUs.
#include <cstdio>
#include <cstdlib>

namespace {

bool cpu_has_baseline() {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}

__attribute__((constructor(101))) void refuse_unsupported_cpu() {
    if (cpu_has_baseline()) return;
    std::fprintf(stderr, "lanecast: error: this CPU lacks AVX2 and FMA (x86-64-v3), which this build requires\n");
    std::_Exit(1);
}

}  // namespace
