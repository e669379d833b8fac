// SPDX-License-Identifier: Apache-2.0
// src/platform/cpu.hpp — what the running CPU can execute, and which instruction set the SIMD
// backend runs on it.
//
// The library's baseline (every source but the per-target ones) is compiled for x86-64-v3
// (AVX2 + FMA): callers refuse to run with a message, instead of dying of SIGILL, when
// cpu_supported() is false. The per-target sources (CMakeLists.txt, LANECAST_TARGET_SOURCES) are
// compiled once more for x86-64-v4 (AVX-512, 16 lanes) in namespace lanecast::avx512; the
// dispatch tables (src/render/render_kernels.hpp, src/api/query_kernels.hpp) pick that copy only
// where avx512_supported() holds. The choice is made once per process: the first call of
// active_isa() takes $LANECAST_ISA (auto, avx512, avx2 or scalar) if it names an instruction set
// this CPU runs, else the widest one it runs; select_isa() overrides it.
#pragma once

#include <string_view>

namespace lanecast::platform {

// True if the CPU and the OS support the baseline: AVX2 and FMA (x86-64-v3).
bool cpu_supported() noexcept;
// What cpu_supported() asks for, for the error message.
const char* required_isa() noexcept;
// True if the CPU and the OS support AVX-512 F, BW, DQ and VL (x86-64-v4).
bool avx512_supported() noexcept;

// The instruction sets the SIMD backend can run: the scalar kernels (the oracle), the 8-lane
// AVX2 target and the 16-lane AVX-512 one.
enum class Isa { scalar, avx2, avx512 };
const char* isa_name(Isa isa) noexcept;
// True if this build holds code for `isa` (avx512: unless configured with LANECAST_AVX512=OFF).
bool isa_compiled(Isa isa) noexcept;
// True if this build holds code for `isa` and this CPU runs it.
bool isa_runs(Isa isa) noexcept;
// The widest instruction set this build holds and this CPU runs.
Isa best_isa() noexcept;

// The instruction set the SIMD backend uses in this process.
Isa active_isa() noexcept;
enum class IsaChoice { ok, unknown, unsupported };
// Parses "auto", "avx512", "avx2" or "scalar" ("auto": best_isa()) into `isa`.
IsaChoice parse_isa(std::string_view name, Isa& isa) noexcept;
// Makes `name` the active instruction set (what parse_isa accepts); nothing changes unless ok.
// Safe to call from any thread; a render already running takes the new one from its next tile on
// (every instruction set gives the same bits).
IsaChoice select_isa(std::string_view name) noexcept;

}  // namespace lanecast::platform
