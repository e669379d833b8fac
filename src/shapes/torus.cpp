// SPDX-License-Identifier: Apache-2.0
// src/shapes/torus.cpp — TorusBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (torus_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/torus.hpp"

#include "src/geometry/torus.hpp"
#include "src/scene/checker.hpp"
#include "src/shapes/row_sink.hpp"
#include "src/geometry/csg.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace lanecast::scene {

void TorusBinding::check(const Checker& c, const std::string& p, const TorusDesc& t) {
    c.at_least(key_path(p, "major"), t.major, 0.0, false, "major radius");
    c.at_least(key_path(p, "minor"), t.minor, 0.0, false, "minor radius");
    if (!(t.minor < t.major))
        c.fail(key_path(p, "minor"),
               "minor radius must be smaller than the major radius (spindle and horn tori are not supported), got " +
                   format_number(t.minor));
}

void TorusBinding::compile(const ObjectDesc& o, const TorusDesc& t, RowSink& sink) {
    sink.add<TorusKind>(make_torus(t.major, t.minor, o.transform));
}

CsgNode TorusBinding::csg_node(const TorusDesc& t, const Affine3& m) { return csg_torus(t.major, t.minor, m); }

}  // namespace lanecast::scene
