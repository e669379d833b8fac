// SPDX-License-Identifier: Apache-2.0
// src/shapes/sor_format.cpp — SorBinding's scene-format type: accepted keys and parser.
//
// {"type": "sor", "points": [[r, y], ...], "open": bool}: at least 4 (radius, height) points,
// r >= 0, y strictly increasing (POV-Ray's sor { n, <r, y>, ... [open] }). Part of the JSON
// component.
#include "src/shapes/sor.hpp"

#include "src/geometry/sor.hpp"
#include "src/scene/json_walker.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace lanecast::scene {

namespace {

SorDesc parse_sor(const Fields& f) {
    const Walker& w = f.walker();
    const Node list = f.get("points");
    const std::vector<Node> points = w.array(list);
    if (points.size() < 4) w.fail(list, "a sor needs at least 4 points, got " + std::to_string(points.size()));
    SorDesc d;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const auto [r_node, y_node] = two_numbers(w, points[k], "a sor point is [r, y]");
        const double r = w.number(r_node);
        if (r < 0) w.fail(r_node, "a sor radius must be >= 0, got " + w.literal(r_node));
        const double y = w.number(y_node);
        if (k > 0 && !(static_cast<float>(y) > static_cast<float>(d.points.back().second)))
            w.fail(y_node, "sor points need strictly increasing y, got " + w.literal(y_node) + " after " +
                               Walker::shortest(d.points.back().second));
        d.points.push_back({r, y});
    }
    if (auto o = f.find("open")) d.open = w.boolean(*o);
    try {
        make_sor(d.points, d.open, Affine3::identity());
    } catch (const std::invalid_argument& e) {
        w.fail(list, e.what());
    }
    return d;
}

}  // namespace

std::vector<ObjectType<SorDesc>> SorBinding::object_types() {
    return {{"sor", {"points", "open"}, parse_sor}};
}

}  // namespace lanecast::scene
