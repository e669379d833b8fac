// SPDX-License-Identifier: Apache-2.0
// src/shapes/disc.hpp — the "disc" shape (POV-Ray's disc): description, parser, checks, compile step.
//
// A flat disc of `radius` about `center`, facing `normal`, with an optional hole of
// `hole_radius` (DiscKind, src/geometry/disc.hpp). Its transform must be a similarity (rotation,
// uniform scale, translation), which keeps a disc a disc; compiling reports any other at the
// object. The binding contract: src/shapes/binding.hpp; the parser: disc_format.cpp; checks and
// compile step: disc.cpp.
#pragma once

#include "src/shapes/binding.hpp"
#include "src/geometry/disc.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace lanecast::scene {

// radius > 0, 0 <= hole_radius < radius, normal non-zero (not normalised).
struct DiscDesc {
    Vec3d center{0, 0, 0};
    Vec3d normal{0, 1, 0};
    double radius = 1.0;
    double hole_radius = 0.0;
};

struct DiscBinding {
    using Description = DiscDesc;
    using Primitives = KindList<DiscKind>;
    static constexpr std::string_view format_name = "disc";
    static std::vector<ObjectType<DiscDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const DiscDesc& shape);
    static void compile(const ObjectDesc& o, const DiscDesc& shape, RowSink& sink);
};

}  // namespace lanecast::scene
