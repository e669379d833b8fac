// SPDX-License-Identifier: Apache-2.0
// src/shapes/cone.hpp — the "cone" shape (POV-Ray's cone): description, parser, checks, compile
// step.
//
// A capped cone (a frustum) from `base` (radius base_radius) to `cap` (radius cap_radius), one of
// the radii possibly 0 (ConeKind, src/geometry/cone.hpp), a closed solid that is also a CSG
// child; `open` leaves the caps off. The binding contract: src/shapes/binding.hpp; the parser:
// cone_format.cpp; checks and compile step: cone.cpp.
#pragma once

#include "src/shapes/binding.hpp"
#include "src/geometry/cone.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace lanecast::scene {

// base != cap; radii >= 0, not both 0.
struct ConeDesc {
    Vec3d base{0, 0, 0};
    double base_radius = 1.0;
    Vec3d cap{0, 1, 0};
    double cap_radius = 0.0;
    bool open = false;
};

struct ConeBinding {
    using Description = ConeDesc;
    using Primitives = KindList<ConeKind>;
    static constexpr std::string_view format_name = "cone";
    static std::vector<ObjectType<ConeDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const ConeDesc& shape);
    static void compile(const ObjectDesc& o, const ConeDesc& shape, RowSink& sink);
    static CsgNode csg_node(const ConeDesc& shape, const Affine3& object_to_world);
};

}  // namespace lanecast::scene
