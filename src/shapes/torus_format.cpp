// SPDX-License-Identifier: Apache-2.0
// src/shapes/torus_format.cpp — TorusBinding's scene-format types: accepted keys and parsers.
//
// Part of the JSON component (lanecast_scene_json); the loader (src/scene/load_scene.cpp) reads
// every registered type through object_types() (src/scene/object_types.hpp). Each parser sees
// its object's keys already checked (Fields) and fails at the offending value.
#include "src/shapes/torus.hpp"

#include "src/geometry/torus.hpp"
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

// {"type": "torus", "major": R, "minor": r}: about the object's y axis, 0 < r < R.
TorusDesc parse_torus(const Fields& f) {
    const Walker& w = f.walker();
    TorusDesc t;
    t.major = w.at_least(f.get("major"), 0.0, false, "major radius");
    const Node minor = f.get("minor");
    t.minor = w.at_least(minor, 0.0, false, "minor radius");
    if (!(t.minor < t.major))
        w.fail(minor, "minor radius must be smaller than the major radius (spindle and horn tori are not supported), got " +
                          w.literal(minor));
    return t;
}

}  // namespace

std::vector<ObjectType<TorusDesc>> TorusBinding::object_types() {
    return {{"torus", {"major", "minor"}, parse_torus}};
}

}  // namespace lanecast::scene
