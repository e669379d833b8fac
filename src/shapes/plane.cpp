// SPDX-License-Identifier: Apache-2.0
// src/shapes/plane.cpp — PlaneBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (plane_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/plane.hpp"

#include "src/geometry/plane.hpp"
#include "src/scene/checker.hpp"
#include "src/shapes/row_sink.hpp"
#include "src/geometry/csg.hpp"
#include "src/geometry/transform.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace lanecast::scene {

void PlaneBinding::check(const Checker& c, const std::string& p, const PlaneDesc& s) {
    c.vec3(key_path(p, "point"), s.point);
    c.direction(key_path(p, "normal"), s.normal, "normal");
}

// {p : n.p = offset} through the placed point, the offset computed in double.
void PlaneBinding::compile(const ObjectDesc& o, const PlaneDesc& p, RowSink& sink) {
    Vec3d point = p.point, normal = p.normal;
    if (o.transformed) {
        const TransformedPlane t = transform_plane(p.point, p.normal, o.transform);
        point = t.point, normal = t.normal;
    }
    const Vec3d n = unit_vector(normal);
    sink.add<PlaneKind>(PlaneRow{to_float(n), static_cast<float>(dot(n, point))});
}

CsgNode PlaneBinding::csg_node(const PlaneDesc& p, const Affine3& m) { return csg_half_space(p.point, p.normal, m); }

}  // namespace lanecast::scene
