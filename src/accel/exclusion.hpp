// SPDX-License-Identifier: Apache-2.0
// src/accel/exclusion.hpp — a closest-hit query that skips one primitive: what else lies where a
// ray met a surface (the interface probe of src/render/interfaces.hpp). The traversals take an
// exclusion last, NoExclusion by default, which compiles to nothing.
#pragma once

#include "soa/rays.hpp"

#include <cstdint>

namespace lanecast::detail {

// One primitive a closest-hit query skips (ExcludedPrimitive), or none (NoExclusion). Only scalar
// leaf tests (L = float) exclude.
struct NoExclusion {
    static constexpr bool active = false;
};
struct ExcludedPrimitive {
    static constexpr bool active = true;
    std::int32_t kind = kMissKind, prim = 0;
};

// Runs test(hit) and undoes what it did if it accepted the excluded primitive (a primitive
// only ever replaces the hit with itself, so the hit before is the closest of the others).
template <class Ex, class Test>
[[gnu::always_inline]] inline void excluding(const Ex& ex, HitPacket<float>& hit, const Test& test) noexcept {
    if constexpr (Ex::active) {
        const HitPacket<float> before = hit;
        test();
        if (hit.kind == ex.kind && hit.prim == ex.prim) hit = before;
    } else {
        test();
    }
}

}  // namespace lanecast::detail
