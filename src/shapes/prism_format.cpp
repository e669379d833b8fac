// SPDX-License-Identifier: Apache-2.0
// src/shapes/prism_format.cpp — PrismBinding's scene-format types: accepted keys and parsers.
//
// Part of the JSON component (lanecast_scene_json); the loader (src/scene/load_scene.cpp) reads
// every registered type through object_types() (src/scene/object_types.hpp). Each parser sees
// its object's keys already checked (Fields) and fails at the offending value.
#include "src/shapes/prism.hpp"

#include "src/geometry/prism.hpp"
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

// {"type": "prism", "profile": [[x, z], ...] (one loop) or "loops": [[[x, z], ...], ...],
// "height": [y_lo, y_hi], "spline": "linear" | "quadratic" | "cubic" | "bezier",
// "sweep": "linear" | "conic"}: the profile (in the object's xz plane, even-odd filled, each
// loop read as the spline says: src/geometry/spline_prism.hpp) swept along y from y_lo to y_hi,
// or scaled by y toward the origin (conic), a closed solid (walls and caps); "open": true leaves
// the caps off.
PrismDesc parse_prism(const Fields& f) {
    const Walker& w = f.walker();
    PrismDesc p;
    if (auto n = f.find("spline")) p.spline = read_profile_spline(w, *n);
    if (auto n = f.find("open")) p.open = w.boolean(*n);
    if (auto n = f.find("sweep")) {
        const std::string name = w.string(*n);
        if (name == "linear") p.sweep = ProfileSweep::linear;
        else if (name == "conic") p.sweep = ProfileSweep::conic;
        else w.fail(*n, "unknown sweep \"" + name + "\" (known: \"linear\", \"conic\")");
    }
    const auto loops_node = f.find("loops");
    if (loops_node && f.find("profile")) w.fail(*loops_node, "a prism takes \"profile\" (one loop) or \"loops\", not both");
    const Node where = loops_node ? *loops_node : f.get("profile");
    const std::vector<Node> loop_nodes = loops_node ? w.array(where) : std::vector<Node>{where};
    if (loop_nodes.empty()) w.fail(where, "a prism needs at least one profile loop");
    for (const Node& loop : loop_nodes) {
        const std::vector<Node> vertices = w.array(loop);
        if (is_straight(p) && vertices.size() < 3)
            w.fail(loop, "a prism profile loop needs at least 3 vertices, got " + std::to_string(vertices.size()));
        p.loops.emplace_back();
        for (const Node& v : vertices) {
            const auto [x, z] = two_numbers(w, v, "a profile vertex is [x, z]");
            p.loops.back().push_back({w.number(x), w.number(z)});
        }
    }
    const Node height = f.get("height");
    const auto [lo, hi] = two_numbers(w, height, "height is [y_lo, y_hi]");
    p.y_lo = w.number(lo);
    p.y_hi = w.number(hi);
    if (!(p.y_lo < p.y_hi)) w.fail(height, "height needs y_lo < y_hi, got " + w.literal(height));
    if (p.sweep == ProfileSweep::conic && !(p.y_lo >= 0))
        w.fail(height, "a conic prism needs 0 <= y_lo (the apex is at y = 0), got " + w.literal(height));
    try {
        if (is_straight(p))
            make_prism(p.loops, p.y_lo, p.y_hi, Affine3::identity());
        else
            make_spline_prism(p.loops, p.spline, p.sweep, p.y_lo, p.y_hi, Affine3::identity());
    } catch (const std::invalid_argument& e) {
        w.fail(where, e.what());
    }
    return p;
}

}  // namespace

std::vector<ObjectType<PrismDesc>> PrismBinding::object_types() {
    return {{"prism", {"profile", "loops", "height", "spline", "sweep", "open"}, parse_prism}};
}

}  // namespace lanecast::scene
