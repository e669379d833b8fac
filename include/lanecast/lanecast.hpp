// SPDX-License-Identifier: Apache-2.0
// lanecast/lanecast.hpp — the whole public API of the core library (lanecast::lanecast).
//
// Build a Scene in code (scene.hpp), commit it, then query ray streams against it (query.hpp)
// or render it into your own pixels (render.hpp). The JSON loader is lanecast/scene_json.hpp
// (lanecast::scene_json) and image and mesh files lanecast/io.hpp (lanecast::io).
// docs/embedding.md walks through a complete program.
#pragma once

#include "lanecast/query.hpp"
#include "lanecast/render.hpp"
#include "lanecast/scene.hpp"
#include "lanecast/types.hpp"
#include "lanecast/version.hpp"
