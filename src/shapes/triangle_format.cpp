// SPDX-License-Identifier: Apache-2.0
// src/shapes/triangle_format.cpp — TriangleBinding's scene-format types: accepted keys and parsers.
//
// Part of the JSON component (lanecast_scene_json); the loader (src/scene/load_scene.cpp) reads
// every registered type through object_types() (src/scene/object_types.hpp). Each parser sees
// its object's keys already checked (Fields) and fails at the offending value.
#include "src/shapes/triangle.hpp"

#include "src/geometry/triangle.hpp"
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

TriangleDesc parse_triangle(const Fields& f) {
    const Walker& w = f.walker();
    const Node list = f.get("vertices");
    const std::vector<Node> v = w.array(list);
    if (v.size() != 3) w.fail(list, "a triangle needs exactly 3 vertices, got " + std::to_string(v.size()));
    return TriangleDesc{{w.vec3(v[0]), w.vec3(v[1]), w.vec3(v[2])}};
}

}  // namespace

std::vector<ObjectType<TriangleDesc>> TriangleBinding::object_types() {
    return {{"triangle", {"vertices"}, parse_triangle}};
}

}  // namespace lanecast::scene
