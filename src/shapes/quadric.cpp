// SPDX-License-Identifier: Apache-2.0
// src/shapes/quadric.cpp — QuadricBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (quadric_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/quadric.hpp"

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

void QuadricBinding::check(const Checker& c, const std::string& p, const QuadricDesc& q) {
    if (q.shape == QuadricShape::raw) {
        const std::string at = key_path(p, "coefficients");
        bool all_zero = true;
        for (std::size_t i = 0; i < 10; ++i) all_zero = c.number(index_path(at, i), q.coefficients[i]) == 0 && all_zero;
        if (all_zero) c.fail(at, "quadric coefficients must not all be 0");
    } else if (q.shape >= QuadricShape::ellipsoid && q.shape < QuadricShape::raw) {
        const std::string at = key_path(p, "radii");
        c.vec3(at, q.radii);
        const double r[3] = {q.radii.x, q.radii.y, q.radii.z};
        for (std::size_t k = 0; k < 3; ++k) c.at_least(index_path(at, k), r[k], 0.0, false, "each radius");
    } else {
        c.fail(key_path(p, "shape"), "unknown quadric shape " + std::to_string(static_cast<int>(q.shape)));
    }
    if (q.clipped) {
        const std::string at = key_path(p, "clip");
        c.vec3(key_path(at, "min"), q.clip_min);
        c.vec3(key_path(at, "max"), q.clip_max);
        if (!(q.clip_min.x < q.clip_max.x && q.clip_min.y < q.clip_max.y && q.clip_min.z < q.clip_max.z))
            c.fail(at, "clip box needs min < max on every axis");
    }
}

void QuadricBinding::compile(const ObjectDesc& o, const QuadricDesc& q, RowSink& sink) {
    const QuadricClip clip{q.clipped, q.clip_min, q.clip_max};
    QuadricPrimitive p = make_quadric(q.shape, q.radii, q.coefficients, o.transform, clip);
    if (p.clipped && p.clip_rows == 1) sink.add<SlabClippedQuadricKind>(std::move(p));  // quadric.hpp
    else if (p.clipped) sink.add<ClippedQuadricKind>(std::move(p));
    else if (p.closed) sink.add<EllipsoidKind>(std::move(p));
    else sink.add<QuadricKind>(std::move(p));
}

CsgNode QuadricBinding::csg_node(const QuadricDesc& q, const Affine3& m) {
    return csg_quadric(q.shape, q.radii, q.coefficients, m);
}

}  // namespace lanecast::scene
