// SPDX-License-Identifier: Apache-2.0
// src/shapes/sphere_format.cpp — SphereBinding's scene-format types: accepted keys and parsers.
//
// Part of the JSON component (lanecast_scene_json); the loader (src/scene/load_scene.cpp) reads
// every registered type through object_types() (src/scene/object_types.hpp). Each parser sees
// its object's keys already checked (Fields) and fails at the offending value.
#include "src/shapes/sphere.hpp"

#include "src/geometry/quadric.hpp"
#include "src/geometry/sphere.hpp"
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

SphereDesc parse_sphere(const Fields& f) {
    const Walker& w = f.walker();
    SphereDesc s;
    s.center = w.vec3(f.get("center"));
    s.radius = w.at_least(f.get("radius"), 0.0, false, "radius");
    return s;
}

}  // namespace

std::vector<ObjectType<SphereDesc>> SphereBinding::object_types() {
    return {{"sphere", {"center", "radius"}, parse_sphere}};
}

}  // namespace lanecast::scene
