// SPDX-License-Identifier: Apache-2.0
// src/shapes/prism.cpp — PrismBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (prism_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/prism.hpp"

#include "src/geometry/prism.hpp"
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

void PrismBinding::check(const Checker& c, const std::string& p, const PrismDesc& g) {
    const bool one = g.loops.size() == 1;
    const std::string where = key_path(p, one ? "profile" : "loops");
    if (g.loops.empty()) c.fail(where, "a prism needs at least one profile loop");
    for (std::size_t l = 0; l < g.loops.size(); ++l) {
        const std::string lp = one ? where : index_path(where, l);
        if (is_straight(g) && g.loops[l].size() < 3)
            c.fail(lp, "a prism profile loop needs at least 3 vertices, got " + std::to_string(g.loops[l].size()));
        for (std::size_t k = 0; k < g.loops[l].size(); ++k) {
            const std::string vp = index_path(lp, k);
            c.number(index_path(vp, 0), g.loops[l][k].first);
            c.number(index_path(vp, 1), g.loops[l][k].second);
        }
    }
    const std::string hp = key_path(p, "height");
    c.number(index_path(hp, 0), g.y_lo);
    c.number(index_path(hp, 1), g.y_hi);
    if (!(g.y_lo < g.y_hi))
        c.fail(hp, "height needs y_lo < y_hi, got [" + format_number(g.y_lo) + ", " + format_number(g.y_hi) + "]");
    if (g.sweep == ProfileSweep::conic && !(g.y_lo >= 0))
        c.fail(hp, "a conic prism needs 0 <= y_lo (the apex is at y = 0), got [" + format_number(g.y_lo) + ", " +
                       format_number(g.y_hi) + "]");
    if (g.spline != ProfileSpline::linear && g.spline != ProfileSpline::quadratic && g.spline != ProfileSpline::cubic &&
        g.spline != ProfileSpline::bezier)
        c.fail(key_path(p, "spline"), "unknown prism spline " + std::to_string(static_cast<int>(g.spline)));
    if (g.sweep != ProfileSweep::linear && g.sweep != ProfileSweep::conic)
        c.fail(key_path(p, "sweep"), "unknown prism sweep " + std::to_string(static_cast<int>(g.sweep)));
    try {
        if (is_straight(g))
            make_prism(g.loops, g.y_lo, g.y_hi, Affine3::identity());
        else
            make_spline_prism(g.loops, g.spline, g.sweep, g.y_lo, g.y_hi, Affine3::identity());
    } catch (const std::invalid_argument& e) {
        c.fail(where, e.what());
    }
}

void PrismBinding::compile(const ObjectDesc& o, const PrismDesc& p, RowSink& sink) {
    if (is_straight(p)) {
        PrismPrimitive prim = make_prism(p.loops, p.y_lo, p.y_hi, o.transform);
        prim.open = p.open;
        sink.add<PrismKind>(std::move(prim));
    } else {
        SplinePrismSoA::Row row = make_spline_prism(p.loops, p.spline, p.sweep, p.y_lo, p.y_hi, o.transform);
        row.open = p.open;
        sink.add<SplinePrismKind>(std::move(row));
    }
}

}  // namespace lanecast::scene
