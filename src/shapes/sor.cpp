// SPDX-License-Identifier: Apache-2.0
// src/shapes/sor.cpp — SorBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (sor_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/sor.hpp"

#include "src/geometry/sor.hpp"
#include "src/scene/checker.hpp"
#include "src/shapes/row_sink.hpp"

#include <stdexcept>
#include <string>

namespace lanecast::scene {

void SorBinding::check(const Checker& c, const std::string& p, const SorDesc& g) {
    const std::string at = key_path(p, "points");
    if (g.points.size() < 4) c.fail(at, "a sor needs at least 4 points, got " + std::to_string(g.points.size()));
    for (std::size_t k = 0; k < g.points.size(); ++k) {
        const std::string pp = index_path(at, k);
        const double r = c.number(index_path(pp, 0), g.points[k].first);
        c.number(index_path(pp, 1), g.points[k].second);
        if (r < 0) c.fail(index_path(pp, 0), "a sor radius must be >= 0, got " + format_number(r));
    }
    try {
        make_sor(g.points, g.open, Affine3::identity());
    } catch (const std::invalid_argument& e) {
        c.fail(at, e.what());
    }
}

void SorBinding::compile(const ObjectDesc& o, const SorDesc& g, RowSink& sink) {
    sink.add<LatheKind>(make_sor(g.points, g.open, o.transform));
}

}  // namespace lanecast::scene
