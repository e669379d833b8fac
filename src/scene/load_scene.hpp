// SPDX-License-Identifier: Apache-2.0
// src/scene/load_scene.hpp — read and validate a scene file (format v1, docs/scene-format.md).
//
// JSON with comments, parsed by JsonCpp (chosen over RapidJSON because every Json::Value carries
// its byte offset, so validation errors, not only syntax errors, name line and column; Debian's
// nlohmann-json 3.11 has no per-value positions). Duplicate keys, trailing commas and trailing
// garbage are rejected; every other check is ours. Any problem throws SceneError.
#pragma once

#include "src/scene/budget.hpp"
#include "src/scene/description.hpp"
#include "src/scene/scene_error.hpp"

#include <string>
#include <string_view>

namespace lanecast::scene {

// Read the file at `path` and parse it; `path` is the name used in messages and
// Description::name. Throws SceneError (kind io when the file cannot be read). The file must be
// a regular file of at most kMaxSceneFileBytes (a FIFO, device or /dev/zero is refused before
// it is read). `limits` (src/scene/budget.hpp) bound memory and work: every mesh, height field
// and patch is charged to one running total before it is built, then the compiled scene, BVH
// and framebuffer, then the rays a render would trace; the first that does not fit is refused
// with its position. limits.width / height, when set, replace the scene's image size.
Description load_scene(const std::string& path, const Limits& limits = default_limits());

// Parse scene text; `name` stands for the file in messages and Description::name. The same
// checks and the same budgets as load_scene, but for the file's own size and kind.
Description parse_scene(std::string_view text, const std::string& name, const Limits& limits = default_limits());

}  // namespace lanecast::scene
