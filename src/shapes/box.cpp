// SPDX-License-Identifier: Apache-2.0
// src/shapes/box.cpp — BoxBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (box_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/box.hpp"

#include "src/geometry/csg.hpp"
#include "src/scene/checker.hpp"
#include "src/shapes/row_sink.hpp"
#include "src/shapes/csg.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace lanecast::scene {

void BoxBinding::check(const Checker& c, const std::string& p, const BoxDesc& b) {
    c.vec3(key_path(p, "min"), b.min);
    c.vec3(key_path(p, "max"), b.max);
    if (!(b.min.x < b.max.x && b.min.y < b.max.y && b.min.z < b.max.z))
        c.fail(key_path(p, "max"), "a box needs min < max on every axis");
}

void BoxBinding::compile(const ObjectDesc& o, const BoxDesc&, RowSink& sink) { add_csg_row(o, sink); }

CsgNode BoxBinding::csg_node(const BoxDesc& b, const Affine3& m) { return csg_box(b.min, b.max, m); }

}  // namespace lanecast::scene
