// SPDX-License-Identifier: Apache-2.0
// src/shapes/cylinder.hpp — the "cylinder" shape (POV-Ray's cylinder): description, parser,
// checks, compile step.
//
// A capped cylinder from `base` to `cap` of `radius` (CylinderKind, src/geometry/cylinder.hpp),
// a closed solid that is also a CSG child; `open` leaves the caps off (a tube, not a solid).
// The binding contract: src/shapes/binding.hpp; the parser: cylinder_format.cpp; checks and
// compile step: cylinder.cpp.
#pragma once

#include "src/shapes/binding.hpp"
#include "src/geometry/cylinder.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace lanecast::scene {

// base != cap, radius > 0.
struct CylinderDesc {
    Vec3d base{0, 0, 0};
    Vec3d cap{0, 1, 0};
    double radius = 1.0;
    bool open = false;
};

struct CylinderBinding {
    using Description = CylinderDesc;
    using Primitives = KindList<CylinderKind>;
    static constexpr std::string_view format_name = "cylinder";
    static std::vector<ObjectType<CylinderDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const CylinderDesc& shape);
    static void compile(const ObjectDesc& o, const CylinderDesc& shape, RowSink& sink);
    static CsgNode csg_node(const CylinderDesc& shape, const Affine3& object_to_world);
};

}  // namespace lanecast::scene
