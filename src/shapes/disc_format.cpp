// SPDX-License-Identifier: Apache-2.0
// src/shapes/disc_format.cpp — DiscBinding's scene-format type: accepted keys and parser.
//
// {"type": "disc", "center": [x, y, z], "normal": [x, y, z], "radius": r, "hole_radius": h}:
// r > 0, 0 <= h < r (h optional, 0 by default). Part of the JSON component.
#include "src/shapes/disc.hpp"

#include "src/scene/json_walker.hpp"

#include <string>
#include <vector>

namespace lanecast::scene {

namespace {

DiscDesc parse_disc(const Fields& f) {
    const Walker& w = f.walker();
    DiscDesc d;
    d.center = w.vec3(f.get("center"));
    d.normal = w.direction(f.get("normal"), "normal");
    d.radius = w.at_least(f.get("radius"), 0.0, false, "radius");
    if (auto h = f.find("hole_radius")) {
        d.hole_radius = w.at_least(*h, 0.0, true, "hole_radius");
        if (!(d.hole_radius < d.radius))
            w.fail(*h, "hole_radius must be smaller than radius (" + Walker::shortest(d.radius) + "), got " + w.literal(*h));
    }
    return d;
}

}  // namespace

std::vector<ObjectType<DiscDesc>> DiscBinding::object_types() {
    return {{"disc", {"center", "normal", "radius", "hole_radius"}, parse_disc}};
}

}  // namespace lanecast::scene
