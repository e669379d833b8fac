// SPDX-License-Identifier: Apache-2.0
// src/shapes/cone_format.cpp — ConeBinding's scene-format type: accepted keys and parser.
//
// {"type": "cone", "base": [x, y, z], "base_radius": r0, "cap": [x, y, z], "cap_radius": r1,
// "open": false}: base != cap, r0, r1 >= 0 and not both 0, open optional (false by default).
// Part of the JSON component.
#include "src/shapes/cone.hpp"

#include "src/scene/json_walker.hpp"

#include <string>
#include <vector>

namespace lanecast::scene {

namespace {

ConeDesc parse_cone(const Fields& f) {
    const Walker& w = f.walker();
    ConeDesc d;
    d.base = w.vec3(f.get("base"));
    d.base_radius = w.at_least(f.get("base_radius"), 0.0, true, "base_radius");
    const Node cap = f.get("cap");
    d.cap = w.vec3(cap);
    if (d.base.x == d.cap.x && d.base.y == d.cap.y && d.base.z == d.cap.z) w.fail(cap, "a cone's cap must differ from its base");
    const Node cap_radius = f.get("cap_radius");
    d.cap_radius = w.at_least(cap_radius, 0.0, true, "cap_radius");
    if (!(d.base_radius > 0 || d.cap_radius > 0)) w.fail(cap_radius, "a cone needs a radius > 0 at one end");
    if (auto n = f.find("open")) d.open = w.boolean(*n);
    return d;
}

}  // namespace

std::vector<ObjectType<ConeDesc>> ConeBinding::object_types() {
    return {{"cone", {"base", "base_radius", "cap", "cap_radius", "open"}, parse_cone}};
}

}  // namespace lanecast::scene
