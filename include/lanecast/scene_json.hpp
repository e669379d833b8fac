// SPDX-License-Identifier: Apache-2.0
// lanecast/scene_json.hpp — the JSON scene format (docs/scene-format.md) into a Scene.
//
// Component lanecast::scene_json (links JsonCpp, and lanecast::io for mesh files and height-map
// images). The returned Scene is not committed yet: the caller may change its settings (image
// size, accuracy) before commit(). Every error throws Error with the file, line, column and
// JSON path of the offending value.
#pragma once

#include "lanecast/export.hpp"
#include "lanecast/scene.hpp"

#include <cstdint>
#include <string>
#include <string_view>

namespace lanecast {

// Bounds on what a scene may cost before it is spent (memory charged as meshes, height fields
// and patches are built, then the compiled tables, the BVH and a framebuffer; rays a render
// would trace). 0 means the default: max_memory half of physical memory (or
// $LANECAST_MAX_MEMORY), max_rays 1e10. width / height, when non-zero, replace the scene's.
struct LoadOptions {
    std::uint64_t max_memory = 0;
    std::uint64_t max_rays = 0;
    int width = 0, height = 0;
};

// Reads the scene file at `path` (a regular file of at most 64 MiB); relative file names in it
// are relative to its directory. Thread-safe (no shared state).
LANECAST_API Scene load_file(const std::string& path, const LoadOptions& options = {});

// Parses scene text; `name` stands for the file in messages and resolves relative file names.
LANECAST_API Scene load_json(std::string_view text, const std::string& name, const LoadOptions& options = {});

}  // namespace lanecast
