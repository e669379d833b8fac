// SPDX-License-Identifier: Apache-2.0
// src/shapes/polygon.cpp — PolygonBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (polygon_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/polygon.hpp"

#include "src/geometry/polygon.hpp"
#include "src/scene/checker.hpp"
#include "src/shapes/row_sink.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace lanecast::scene {

void PolygonBinding::check(const Checker& c, const std::string& p, const PolygonDesc& g) {
    const bool one = g.loops.size() == 1;
    const std::string where = key_path(p, one ? "vertices" : "loops");
    const auto loop_path = [&](std::size_t l) { return one ? where : index_path(where, l); };
    if (g.loops.empty()) c.fail(where, "a polygon needs at least one loop");
    for (std::size_t l = 0; l < g.loops.size(); ++l)
        for (std::size_t k = 0; k < g.loops[l].size(); ++k) c.vec3(index_path(loop_path(l), k), g.loops[l][k]);
    try {
        make_polygon(g.loops, Affine3::identity());
    } catch (const PolygonError& e) {
        const std::size_t l = e.loop < g.loops.size() ? e.loop : 0;
        c.fail(e.vertex < g.loops[l].size() ? index_path(loop_path(l), e.vertex) : loop_path(l), e.what());
    }
}

void PolygonBinding::compile(const ObjectDesc& o, const PolygonDesc& p, RowSink& sink) {
    sink.add<PolygonKind>(make_polygon(p.loops, o.transform));
}

}  // namespace lanecast::scene
