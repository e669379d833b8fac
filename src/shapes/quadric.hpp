// SPDX-License-Identifier: Apache-2.0
// src/shapes/quadric.hpp — the "quadric" shape: description, parser, checks, compile step.
//
// A quadric, transformed as a 4x4 form and sorted into the unbounded (QuadricKind), closed
// (ellipsoid, EllipsoidKind) and clipped (ClippedQuadricKind, or SlabClippedQuadricKind when
// one clip row is left) kinds.
// The binding contract: src/shapes/binding.hpp; the parser: quadric_format.cpp; checks and compile
// step: quadric.cpp.
#pragma once

#include "src/shapes/binding.hpp"
#include "src/geometry/quadric.hpp"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace lanecast::scene {

// A quadric surface (src/geometry/quadric.hpp): a named shape with semi-axes `radii` (all > 0),
// or shape raw with the 10 `coefficients` (xx, yy, zz, xy, xz, yz, x, y, z, k; not all 0).
// clipped: only the part inside the object-space box clip_min < clip_max stays.
struct QuadricDesc {
    QuadricShape shape = QuadricShape::ellipsoid;
    Vec3d radii{1, 1, 1};
    std::array<double, 10> coefficients{};
    bool clipped = false;
    Vec3d clip_min{0, 0, 0}, clip_max{0, 0, 0};
};

struct QuadricBinding {
    using Description = QuadricDesc;
    using Primitives = KindList<QuadricKind, ClippedQuadricKind, EllipsoidKind, SlabClippedQuadricKind>;
    static constexpr std::string_view format_name = "quadric";
    static std::vector<ObjectType<QuadricDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const QuadricDesc& shape);
    static void compile(const ObjectDesc& o, const QuadricDesc& shape, RowSink& sink);
    static CsgNode csg_node(const QuadricDesc& q, const Affine3& object_to_world);
};

}  // namespace lanecast::scene
