// SPDX-License-Identifier: Apache-2.0
// lanecast/tbb.hpp — commit a scene inside the caller's oneTBB arena.
//
// For embedders that already schedule with oneTBB: the BVH build then runs in `arena` (its
// threads, its limits) instead of on the calling thread alone. The only public header that
// includes a TBB header; the core headers do not.
#pragma once

#include "lanecast/scene.hpp"

#include <oneapi/tbb/task_arena.h>

namespace lanecast {

// Scene::commit() with the BVH built by the threads of `arena`. Same errors as commit().
inline void commit(Scene& scene, oneapi::tbb::task_arena& arena) {
    arena.execute([&] { scene.commit(CommitOptions{CommitOptions::kCallerArena}); });
}

}  // namespace lanecast
