// SPDX-License-Identifier: Apache-2.0
// src/shapes/sphere.hpp — the "sphere" shape: description, parser, checks, compile step.
//
// A sphere under a similarity (rotation, uniform scale, translation) stays a sphere
// (SphereKind); under any other transform it becomes an ellipsoid quadric (EllipsoidKind).
// The binding contract: src/shapes/binding.hpp; the parser: sphere_format.cpp; checks and compile
// step: sphere.cpp.
#pragma once

#include "src/shapes/binding.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace lanecast {
struct SphereKind;  // src/geometry/sphere.hpp
struct EllipsoidKind;  // src/geometry/quadric.hpp
}  // namespace lanecast

namespace lanecast::scene {

struct SphereDesc {
    Vec3d center{0, 0, 0};
    double radius = 1.0;             // > 0
};

struct SphereBinding {
    using Description = SphereDesc;
    using Primitives = KindList<SphereKind, EllipsoidKind>;
    static constexpr std::string_view format_name = "sphere";
    static std::vector<ObjectType<SphereDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const SphereDesc& shape);
    static void compile(const ObjectDesc& o, const SphereDesc& shape, RowSink& sink);
    static CsgNode csg_node(const SphereDesc& s, const Affine3& object_to_world);
};

}  // namespace lanecast::scene
