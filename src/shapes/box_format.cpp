// SPDX-License-Identifier: Apache-2.0
// src/shapes/box_format.cpp — BoxBinding's scene-format types: accepted keys and parsers.
//
// Part of the JSON component (lanecast_scene_json); the loader (src/scene/load_scene.cpp) reads
// every registered type through object_types() (src/scene/object_types.hpp). Each parser sees
// its object's keys already checked (Fields) and fails at the offending value.
#include "src/shapes/box.hpp"

#include "src/geometry/csg.hpp"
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

// {"type": "box", "min": [x, y, z], "max": [x, y, z]}: min < max on every axis.
BoxDesc parse_box(const Fields& f) {
    const Walker& w = f.walker();
    BoxDesc b;
    b.min = w.vec3(f.get("min"));
    const Node hi = f.get("max");
    b.max = w.vec3(hi);
    if (!(b.min.x < b.max.x && b.min.y < b.max.y && b.min.z < b.max.z))
        w.fail(hi, "a box needs min < max on every axis");
    return b;
}

}  // namespace

std::vector<ObjectType<BoxDesc>> BoxBinding::object_types() {
    return {{"box", {"min", "max"}, parse_box}};
}

}  // namespace lanecast::scene
