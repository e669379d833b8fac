// SPDX-License-Identifier: Apache-2.0
// src/shapes/disc.cpp — DiscBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (disc_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/disc.hpp"

#include "src/scene/checker.hpp"
#include "src/shapes/row_sink.hpp"
#include "src/geometry/transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace lanecast::scene {

void DiscBinding::check(const Checker& c, const std::string& p, const DiscDesc& d) {
    c.vec3(key_path(p, "center"), d.center);
    c.direction(key_path(p, "normal"), d.normal, "normal");
    c.at_least(key_path(p, "radius"), d.radius, 0.0, false, "radius");
    c.at_least(key_path(p, "hole_radius"), d.hole_radius, 0.0, true, "hole_radius");
    if (!(d.hole_radius < d.radius))
        c.fail(key_path(p, "hole_radius"), "hole_radius must be smaller than radius (" + format_number(d.radius) +
                                               "), got " + format_number(d.hole_radius));
}

namespace {

// float(x) rounded down (up): a bound stored in float never cuts into the disc.
float float_below(double x) {
    const auto f = static_cast<float>(x);
    return double(f) <= x ? f : std::nextafter(f, -std::numeric_limits<float>::infinity());
}
float float_above(double x) {
    const auto f = static_cast<float>(x);
    return double(f) >= x ? f : std::nextafter(f, std::numeric_limits<float>::infinity());
}

}  // namespace

// Placed by the similarity M = s R + t: centre M c, normal R n, radii s r. The box is the disc's
// exact one, |e_i| = r sqrt(1 - n_i^2), widened by a relative margin that covers the kernel's
// float rounding of the hit point (the BVH must not cull a ray the kernel would hit).
void DiscBinding::compile(const ObjectDesc& o, const DiscDesc& d, RowSink& sink) {
    Vec3d center = d.center, normal = d.normal;
    double radius = d.radius, hole = d.hole_radius;
    if (o.transformed) {
        double scale = 1;
        if (!is_similarity(o.transform, scale))
            throw std::invalid_argument("a disc's transform must be a similarity (rotation, uniform scale, translation)");
        center = o.transform.point(d.center);
        normal = o.transform.inverse().transposed_vector(d.normal);
        radius *= scale, hole *= scale;
    }
    const Vec3d n = unit_vector(normal);
    const auto extent = [&](double ni) { return radius * std::sqrt(std::max(0.0, 1.0 - ni * ni)); };
    const Vec3d e{extent(n.x), extent(n.y), extent(n.z)};
    const double margin = 1e-5 * (std::max({std::abs(center.x), std::abs(center.y), std::abs(center.z)}) + radius);
    DiscSoA::Row row;
    row.center = to_float(center);
    row.normal = to_float(n);
    row.radius2 = static_cast<float>(radius * radius);
    row.hole2 = static_cast<float>(hole * hole);
    row.bounds.lo = {float_below(center.x - e.x - margin), float_below(center.y - e.y - margin),
                     float_below(center.z - e.z - margin)};
    row.bounds.hi = {float_above(center.x + e.x + margin), float_above(center.y + e.y + margin),
                     float_above(center.z + e.z + margin)};
    sink.add<DiscKind>(row);
}

}  // namespace lanecast::scene
