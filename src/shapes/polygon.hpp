// SPDX-License-Identifier: Apache-2.0
// src/shapes/polygon.hpp — the "polygon" shape: description, parser, checks, compile step.
//
// A planar polygon (PolygonKind), its vertices placed by M v.
// The binding contract: src/shapes/binding.hpp; the parser: polygon_format.cpp; checks and compile
// step: polygon.cpp.
#pragma once

#include "src/shapes/binding.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace lanecast {
struct PolygonKind;  // src/geometry/polygon.hpp
}  // namespace lanecast

namespace lanecast::scene {

// A planar polygon (src/geometry/polygon.hpp): closed loops of coplanar vertices (each at least
// 3), filled by the even-odd rule; the first loop sets the plane and the front.
struct PolygonDesc {
    std::vector<std::vector<Vec3d>> loops;
};

struct PolygonBinding {
    using Description = PolygonDesc;
    using Primitives = KindList<PolygonKind>;
    static constexpr std::string_view format_name = "polygon";
    static std::vector<ObjectType<PolygonDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const PolygonDesc& shape);
    static void compile(const ObjectDesc& o, const PolygonDesc& shape, RowSink& sink);
};

}  // namespace lanecast::scene
