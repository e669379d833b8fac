// SPDX-License-Identifier: Apache-2.0
// src/scene/acceleration.cpp — the build phase: the BVH over the scene's bounded primitives.
//
// build_bvh_into() builds the 8-wide BVH (src/accel/bvh.hpp) over every bounded kind of
// the compiled scene's tables; unbounded kinds (planes) stay outside and the tracers test them by
// brute force. The build runs on the caller's thread and in tbb tasks of the caller's arena.
#include "src/scene/acceleration.hpp"

#include "src/accel/bvh.hpp"
#include "src/scene/compiled_scene.hpp"

namespace lanecast {

void build_bvh_into(CompiledScene& scene) {
    scene.bvh = std::make_shared<const Bvh>(build_bvh(scene.tables));
    if (scene.shadow_casters) build_bvh_into(*scene.shadow_casters);
}

AccelStats accel_stats(const CompiledScene& scene) {
    AccelStats s;
    if (!scene.bvh) return s;
    const BvhStats& b = scene.bvh->stats;
    s.present = true;
    s.build_seconds = b.build_seconds;
    s.nodes = b.nodes;
    s.leaves = b.leaves;
    s.primitives = b.primitives;
    s.memory_bytes = b.memory_bytes;
    return s;
}

}  // namespace lanecast
