// SPDX-License-Identifier: Apache-2.0
// src/shapes/polygon_format.cpp — PolygonBinding's scene-format types: accepted keys and parsers.
//
// Part of the JSON component (lanecast_scene_json); the loader (src/scene/load_scene.cpp) reads
// every registered type through object_types() (src/scene/object_types.hpp). Each parser sees
// its object's keys already checked (Fields) and fails at the offending value.
#include "src/shapes/polygon.hpp"

#include "src/geometry/polygon.hpp"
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

// {"type": "polygon", "vertices": [[x, y, z], ...]} (one loop) or {"type": "polygon", "loops":
// [[[x, y, z], ...], ...]}: a planar polygon filled by the even-odd rule (a loop inside another
// is a hole). Checked here, in object space (make_polygon: at least 3 vertices per loop, a first
// loop with area, coplanar vertices), so an error points at the loop or vertex. An invertible
// transform keeps all three up to rounding; should an extreme non-uniform scale push a vertex
// past the coplanarity tolerance, compiling the scene reports it at the object.
PolygonDesc parse_polygon(const Fields& f) {
    const Walker& w = f.walker();
    const auto loops_node = f.find("loops");
    if (loops_node && f.find("vertices")) w.fail(*loops_node, "a polygon takes \"vertices\" (one loop) or \"loops\", not both");
    const Node where = loops_node ? *loops_node : f.get("vertices");
    std::vector<Node> loop_nodes = loops_node ? w.array(where) : std::vector<Node>{where};
    if (loop_nodes.empty()) w.fail(where, "a polygon needs at least one loop");
    PolygonDesc p;
    std::vector<std::vector<Node>> vertex_nodes;
    for (const Node& loop : loop_nodes) {
        vertex_nodes.push_back(w.array(loop));
        p.loops.emplace_back();
        for (const Node& v : vertex_nodes.back()) p.loops.back().push_back(w.vec3(v));
    }
    try {
        make_polygon(p.loops, Affine3::identity());
    } catch (const PolygonError& e) {
        const Node& loop = loop_nodes[e.loop < loop_nodes.size() ? e.loop : 0];
        const std::vector<Node>& vs = vertex_nodes[e.loop < vertex_nodes.size() ? e.loop : 0];
        w.fail(e.vertex < vs.size() ? vs[e.vertex] : loop, e.what());
    }
    return p;
}

}  // namespace

std::vector<ObjectType<PolygonDesc>> PolygonBinding::object_types() {
    return {{"polygon", {"vertices", "loops"}, parse_polygon}};
}

}  // namespace lanecast::scene
