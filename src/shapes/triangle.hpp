// SPDX-License-Identifier: Apache-2.0
// src/shapes/triangle.hpp — the "triangle" shape: description, parser, checks, compile step.
//
// One triangle (TriangleKind), its vertices placed by M v.
// The binding contract: src/shapes/binding.hpp; the parser: triangle_format.cpp; checks and compile
// step: triangle.cpp.
#pragma once

#include "src/shapes/binding.hpp"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace lanecast {
struct TriangleKind;  // src/geometry/triangle.hpp
}  // namespace lanecast

namespace lanecast::scene {

struct TriangleDesc {
    std::array<Vec3d, 3> vertices;
};

struct TriangleBinding {
    using Description = TriangleDesc;
    using Primitives = KindList<TriangleKind>;
    static constexpr std::string_view format_name = "triangle";
    static std::vector<ObjectType<TriangleDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const TriangleDesc& shape);
    static void compile(const ObjectDesc& o, const TriangleDesc& shape, RowSink& sink);
    static void estimate(const TriangleDesc& shape, PrimitiveEstimate& e);
    static void reserve(const ObjectDesc& o, const TriangleDesc& t, RowSink& sink);
};

}  // namespace lanecast::scene
