// SPDX-License-Identifier: Apache-2.0
// src/shapes/plane.hpp — the "plane" shape: description, parser, checks, compile step.
//
// An infinite plane (PlaneKind), placed by M p and (M^-1)^T n; as a CSG child, the half-space
// behind it.
// The binding contract: src/shapes/binding.hpp; the parser: plane_format.cpp; checks and compile
// step: plane.cpp.
#pragma once

#include "src/shapes/binding.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace lanecast {
struct PlaneKind;  // src/geometry/plane.hpp
}  // namespace lanecast

namespace lanecast::scene {

struct PlaneDesc {
    Vec3d point{0, 0, 0};
    Vec3d normal{0, 1, 0};           // non-zero, not normalised
};

struct PlaneBinding {
    using Description = PlaneDesc;
    using Primitives = KindList<PlaneKind>;
    static constexpr std::string_view format_name = "plane";
    static std::vector<ObjectType<PlaneDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const PlaneDesc& shape);
    static void compile(const ObjectDesc& o, const PlaneDesc& shape, RowSink& sink);
    static CsgNode csg_node(const PlaneDesc& p, const Affine3& object_to_world);
};

}  // namespace lanecast::scene
