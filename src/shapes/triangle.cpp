// SPDX-License-Identifier: Apache-2.0
// src/shapes/triangle.cpp — TriangleBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (triangle_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/triangle.hpp"

#include "src/geometry/triangle.hpp"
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

void TriangleBinding::check(const Checker& c, const std::string& p, const TriangleDesc& t) {
    for (std::size_t k = 0; k < 3; ++k) c.vec3(index_path(key_path(p, "vertices"), k), t.vertices[k]);
}

void TriangleBinding::reserve(const ObjectDesc&, const TriangleDesc&, RowSink& sink) {
    sink.rows<TriangleKind>().expect(1, false);
}

void TriangleBinding::compile(const ObjectDesc& o, const TriangleDesc& t, RowSink& sink) {
    sink.rows<TriangleKind>().add(to_float(placed_point(o, t.vertices[0])), to_float(placed_point(o, t.vertices[1])),
                                  to_float(placed_point(o, t.vertices[2])), sink.material(), sink.owner());
}

void TriangleBinding::estimate(const TriangleDesc&, PrimitiveEstimate& e) { e.triangles += 1; }

}  // namespace lanecast::scene
