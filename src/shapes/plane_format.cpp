// SPDX-License-Identifier: Apache-2.0
// src/shapes/plane_format.cpp — PlaneBinding's scene-format types: accepted keys and parsers.
//
// Part of the JSON component (lanecast_scene_json); the loader (src/scene/load_scene.cpp) reads
// every registered type through object_types() (src/scene/object_types.hpp). Each parser sees
// its object's keys already checked (Fields) and fails at the offending value.
#include "src/shapes/plane.hpp"

#include "src/geometry/plane.hpp"
#include "src/scene/json_walker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace lanecast::scene {

namespace {

PlaneDesc parse_plane(const Fields& f) {
    const Walker& w = f.walker();
    PlaneDesc p;
    p.point = w.vec3(f.get("point"));
    p.normal = w.direction(f.get("normal"), "normal");
    return p;
}

}  // namespace

std::vector<ObjectType<PlaneDesc>> PlaneBinding::object_types() {
    return {{"plane", {"point", "normal"}, parse_plane}};
}

}  // namespace lanecast::scene
