// SPDX-License-Identifier: Apache-2.0
// src/shapes/cylinder_format.cpp — CylinderBinding's scene-format type: accepted keys and parser.
//
// {"type": "cylinder", "base": [x, y, z], "cap": [x, y, z], "radius": r, "open": false}: base !=
// cap, r > 0, open optional (false by default). Part of the JSON component.
#include "src/shapes/cylinder.hpp"

#include "src/scene/json_walker.hpp"

#include <string>
#include <vector>

namespace lanecast::scene {

namespace {

CylinderDesc parse_cylinder(const Fields& f) {
    const Walker& w = f.walker();
    CylinderDesc d;
    d.base = w.vec3(f.get("base"));
    const Node cap = f.get("cap");
    d.cap = w.vec3(cap);
    if (d.base.x == d.cap.x && d.base.y == d.cap.y && d.base.z == d.cap.z) w.fail(cap, "a cylinder's cap must differ from its base");
    d.radius = w.at_least(f.get("radius"), 0.0, false, "radius");
    if (auto n = f.find("open")) d.open = w.boolean(*n);
    return d;
}

}  // namespace

std::vector<ObjectType<CylinderDesc>> CylinderBinding::object_types() {
    return {{"cylinder", {"base", "cap", "radius", "open"}, parse_cylinder}};
}

}  // namespace lanecast::scene
