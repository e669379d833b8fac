// SPDX-License-Identifier: Apache-2.0
// src/shapes/sphere.cpp — SphereBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (sphere_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/sphere.hpp"

#include "src/geometry/quadric.hpp"
#include "src/geometry/sphere.hpp"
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

void SphereBinding::check(const Checker& c, const std::string& p, const SphereDesc& s) {
    c.vec3(key_path(p, "center"), s.center);
    c.at_least(key_path(p, "radius"), s.radius, 0.0, false, "radius");
}

// The ellipsoid row: a transform that is not a similarity does not keep a sphere a sphere.
void SphereBinding::compile(const ObjectDesc& o, const SphereDesc& s, RowSink& sink) {
    double scale = 1;
    if (o.transformed && !is_similarity(o.transform, scale)) {
        sink.add<EllipsoidKind>(sphere_as_quadric(s.center, s.radius, o.transform));
        return;
    }
    const Vec3d center = o.transformed ? o.transform.point(s.center) : s.center;
    const double radius = o.transformed ? s.radius * scale : s.radius;
    sink.add<SphereKind>(SphereRow{to_float(center), static_cast<float>(radius)});
}

CsgNode SphereBinding::csg_node(const SphereDesc& s, const Affine3& m) {
    return csg_quadric(QuadricShape::ellipsoid, {s.radius, s.radius, s.radius}, {}, then(Affine3::translate(s.center), m));
}

}  // namespace lanecast::scene
