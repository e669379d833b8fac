// SPDX-License-Identifier: Apache-2.0
// src/shapes/cone.cpp — ConeBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (cone_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/cone.hpp"

#include "src/geometry/csg.hpp"
#include "src/scene/checker.hpp"
#include "src/shapes/row_sink.hpp"

#include <stdexcept>
#include <string>

namespace lanecast::scene {

void ConeBinding::check(const Checker& c, const std::string& p, const ConeDesc& d) {
    c.vec3(key_path(p, "base"), d.base);
    c.at_least(key_path(p, "base_radius"), d.base_radius, 0.0, true, "base_radius");
    c.vec3(key_path(p, "cap"), d.cap);
    if (d.base.x == d.cap.x && d.base.y == d.cap.y && d.base.z == d.cap.z)
        c.fail(key_path(p, "cap"), "a cone's cap must differ from its base");
    c.at_least(key_path(p, "cap_radius"), d.cap_radius, 0.0, true, "cap_radius");
    if (!(d.base_radius > 0 || d.cap_radius > 0)) c.fail(key_path(p, "cap_radius"), "a cone needs a radius > 0 at one end");
}

void ConeBinding::compile(const ObjectDesc& o, const ConeDesc& d, RowSink& sink) {
    sink.add<ConeKind>(capped_row(make_capped(d.base, d.cap, d.base_radius, d.cap_radius, d.open, true, o.transform)));
}

CsgNode ConeBinding::csg_node(const ConeDesc& d, const Affine3& m) {
    if (d.open) throw std::invalid_argument("an open cone encloses no volume: a csg child must be closed");
    return csg_capped(make_capped(d.base, d.cap, d.base_radius, d.cap_radius, false, true, m));
}

}  // namespace lanecast::scene
