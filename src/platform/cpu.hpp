// SPDX-License-Identifier: Apache-2.0
// src/platform/cpu.hpp — whether the running CPU can execute this build's instructions.
//
// Callers refuse to run with a message (instead of dying of SIGILL) when cpu_supported() is
// false; the answer is the same for the whole process.
#pragma once

namespace lanecast::platform {

// True if the CPU and the OS support the ISA this build was compiled for: AVX2 and FMA
// (x86-64-v3), plus AVX-512 F, BW, DQ and VL in an x86-64-v4 build.
bool cpu_supported() noexcept;
// What cpu_supported() asks for, for the error message.
const char* required_isa() noexcept;

}  // namespace lanecast::platform
