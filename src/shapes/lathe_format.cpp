// SPDX-License-Identifier: Apache-2.0
// src/shapes/lathe_format.cpp — LatheBinding's scene-format types: accepted keys and parsers.
//
// Part of the JSON component (lanecast_scene_json); the loader (src/scene/load_scene.cpp) reads
// every registered type through object_types() (src/scene/object_types.hpp). Each parser sees
// its object's keys already checked (Fields) and fails at the offending value.
#include "src/shapes/lathe.hpp"

#include "src/geometry/lathe.hpp"
#include "src/scene/json_walker.hpp"
#include "src/scene/profile_spline_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace lanecast::scene {

namespace {

// {"type": "lathe", "profile": [[r, y], ...], "spline": "linear" | "quadratic" | "cubic" |
// "bezier"}: the (radius, height) points, r >= 0, read as the spline says (make_spline_lathe,
// src/geometry/lathe.hpp; linear, the default: a polyline of at least 2), turned about the
// object's y axis.
LatheDesc parse_lathe(const Fields& f) {
    const Walker& w = f.walker();
    const Node list = f.get("profile");
    const std::vector<Node> points = w.array(list);
    if (points.size() < 2) w.fail(list, "a lathe profile needs at least 2 points, got " + std::to_string(points.size()));
    LatheDesc l;
    if (auto n = f.find("spline")) l.spline = read_profile_spline(w, *n);
    for (const Node& p : points) {
        const auto [r_node, y_node] = two_numbers(w, p, "a lathe profile point is [r, y]");
        const double r = w.number(r_node);
        if (r < 0) w.fail(r_node, "a lathe radius must be >= 0, got " + w.literal(r_node));
        l.profile.push_back({r, w.number(y_node)});
    }
    try {
        make_spline_lathe(l.profile, l.spline, Affine3::identity());
    } catch (const std::invalid_argument& e) {
        w.fail(list, e.what());
    }
    return l;
}

}  // namespace

std::vector<ObjectType<LatheDesc>> LatheBinding::object_types() {
    return {{"lathe", {"profile", "spline"}, parse_lathe}};
}

}  // namespace lanecast::scene
