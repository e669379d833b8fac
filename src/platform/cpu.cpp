// SPDX-License-Identifier: Apache-2.0
// src/platform/cpu.cpp — CPU feature detection with the compiler's cpuid support
// (__builtin_cpu_supports, which also checks that the OS saves the vector registers), and the
// process-wide choice of instruction set.
#include "src/platform/cpu.hpp"

#include <atomic>
#include <cstdlib>

namespace lanecast::platform {

bool cpu_supported() noexcept {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}

const char* required_isa() noexcept { return "AVX2 and FMA (x86-64-v3)"; }

bool avx512_supported() noexcept {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
           __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") && cpu_supported();
}

const char* isa_name(Isa isa) noexcept {
    switch (isa) {
        case Isa::scalar: return "scalar";
        case Isa::avx2: return "avx2";
        case Isa::avx512: return "avx512";
    }
    return "scalar";
}

bool isa_compiled(Isa isa) noexcept {
#if defined(LANECAST_AVX512_TARGET)
    (void)isa;
    return true;
#else
    return isa != Isa::avx512;
#endif
}

bool isa_runs(Isa isa) noexcept {
    if (!isa_compiled(isa)) return false;
    if (isa == Isa::avx512) return avx512_supported();
    return cpu_supported();
}

Isa best_isa() noexcept { return isa_runs(Isa::avx512) ? Isa::avx512 : Isa::avx2; }

IsaChoice parse_isa(std::string_view name, Isa& isa) noexcept {
    Isa wanted;
    if (name == "auto")
        wanted = best_isa();
    else if (name == "avx512")
        wanted = Isa::avx512;
    else if (name == "avx2")
        wanted = Isa::avx2;
    else if (name == "scalar")
        wanted = Isa::scalar;
    else
        return IsaChoice::unknown;
    if (!isa_runs(wanted)) return IsaChoice::unsupported;
    isa = wanted;
    return IsaChoice::ok;
}

namespace {

// What $LANECAST_ISA asks for where this CPU runs it, else the widest instruction set.
Isa initial_isa() noexcept {
    Isa isa = best_isa();
    if (const char* env = std::getenv("LANECAST_ISA")) parse_isa(env, isa);
    return isa;
}

std::atomic<Isa>& active() noexcept {
    static std::atomic<Isa> isa{initial_isa()};
    return isa;
}

}  // namespace

Isa active_isa() noexcept { return active().load(std::memory_order_relaxed); }

IsaChoice select_isa(std::string_view name) noexcept {
    Isa isa = Isa::scalar;
    const IsaChoice c = parse_isa(name, isa);
    if (c == IsaChoice::ok) active().store(isa, std::memory_order_relaxed);
    return c;
}

}  // namespace lanecast::platform
