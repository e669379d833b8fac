// SPDX-License-Identifier: Apache-2.0
// src/scene/acceleration.hpp — the "build" phase: acceleration structures for a compiled scene.
//
// build_bvh_into() builds what the tracers use (the BVH over bounded primitives, when there are any)
// and is the only step between scene::compile and rendering; its time is the statistics'
// seconds.build. accel_stats() reports the structure's size for the statistics.
#pragma once

#include <cstdint>

namespace lanecast {

struct CompiledScene;

struct AccelStats {
    bool present = false;
    double build_seconds = 0;
    std::uint64_t nodes = 0;
    std::uint64_t leaves = 0;
    std::uint64_t primitives = 0;
    std::uint64_t memory_bytes = 0;
};

void build_bvh_into(CompiledScene& scene);
AccelStats accel_stats(const CompiledScene& scene);

}  // namespace lanecast
