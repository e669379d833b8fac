// SPDX-License-Identifier: Apache-2.0
// src/shapes/lathe.cpp — LatheBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (lathe_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/lathe.hpp"

#include "src/geometry/lathe.hpp"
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

void LatheBinding::check(const Checker& c, const std::string& p, const LatheDesc& g) {
    const std::string at = key_path(p, "profile");
    if (g.profile.size() < 2) c.fail(at, "a lathe profile needs at least 2 points, got " + std::to_string(g.profile.size()));
    for (std::size_t k = 0; k < g.profile.size(); ++k) {
        const std::string pp = index_path(at, k);
        const double r = c.number(index_path(pp, 0), g.profile[k].first);
        c.number(index_path(pp, 1), g.profile[k].second);
        if (r < 0) c.fail(index_path(pp, 0), "a lathe radius must be >= 0, got " + format_number(r));
    }
    if (g.spline != ProfileSpline::linear && g.spline != ProfileSpline::quadratic && g.spline != ProfileSpline::cubic &&
        g.spline != ProfileSpline::bezier)
        c.fail(key_path(p, "spline"), "unknown lathe spline " + std::to_string(static_cast<int>(g.spline)));
    try {
        make_spline_lathe(g.profile, g.spline, Affine3::identity());
    } catch (const std::invalid_argument& e) {
        c.fail(at, e.what());
    }
}

void LatheBinding::compile(const ObjectDesc& o, const LatheDesc& l, RowSink& sink) {
    sink.add<LatheKind>(make_spline_lathe(l.profile, l.spline, o.transform));
}

}  // namespace lanecast::scene
