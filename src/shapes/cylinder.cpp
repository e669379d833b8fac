// SPDX-License-Identifier: Apache-2.0
// src/shapes/cylinder.cpp — CylinderBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (cylinder_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/cylinder.hpp"

#include "src/geometry/csg.hpp"
#include "src/scene/checker.hpp"
#include "src/shapes/row_sink.hpp"

#include <stdexcept>
#include <string>

namespace lanecast::scene {

void CylinderBinding::check(const Checker& c, const std::string& p, const CylinderDesc& d) {
    c.vec3(key_path(p, "base"), d.base);
    c.vec3(key_path(p, "cap"), d.cap);
    if (d.base.x == d.cap.x && d.base.y == d.cap.y && d.base.z == d.cap.z)
        c.fail(key_path(p, "cap"), "a cylinder's cap must differ from its base");
    c.at_least(key_path(p, "radius"), d.radius, 0.0, false, "radius");
}

void CylinderBinding::compile(const ObjectDesc& o, const CylinderDesc& d, RowSink& sink) {
    sink.add<CylinderKind>(capped_row(make_capped(d.base, d.cap, d.radius, d.radius, d.open, false, o.transform)));
}

CsgNode CylinderBinding::csg_node(const CylinderDesc& d, const Affine3& m) {
    if (d.open) throw std::invalid_argument("an open cylinder encloses no volume: a csg child must be closed");
    return csg_capped(make_capped(d.base, d.cap, d.radius, d.radius, false, false, m));
}

}  // namespace lanecast::scene
