// SPDX-License-Identifier: Apache-2.0
// tests/isa.hpp — runs a check once under every instruction set of the SIMD backend that this
// build holds and this machine runs (avx2 always; avx512 where the CPU has it), so the
// bit-identity tests cover each target's copy of the per-target sources (src/platform/cpu.hpp).
#pragma once

#include "src/platform/cpu.hpp"

#include <doctest/doctest.h>

namespace lanecast::test {

// fn(isa) with `isa` the process's instruction set; the automatic choice is restored after.
template <class Fn>
void for_each_isa(Fn&& fn) {
    struct Restore {
        ~Restore() { platform::select_isa("auto"); }
    } restore;
    for (platform::Isa isa : {platform::Isa::avx2, platform::Isa::avx512}) {
        if (!platform::isa_runs(isa)) {
            MESSAGE("not run under ", platform::isa_name(isa), ": this CPU or build lacks it");
            continue;
        }
        REQUIRE(platform::select_isa(platform::isa_name(isa)) == platform::IsaChoice::ok);
        REQUIRE(platform::active_isa() == isa);
        INFO("isa ", platform::isa_name(isa));
        fn(isa);
    }
}

}  // namespace lanecast::test
