// SPDX-License-Identifier: Apache-2.0
// src/shapes/box.hpp — the "box" shape: description, parser, checks, compile step.
//
// A box, compiled as a CSG solid of its six half-spaces (CsgKind).
// The binding contract: src/shapes/binding.hpp; the parser: box_format.cpp; checks and compile
// step: box.cpp.
#pragma once

#include "src/shapes/binding.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace lanecast {
struct CsgKind;  // src/geometry/csg.hpp
}  // namespace lanecast

namespace lanecast::scene {

// An axis-aligned box min < max (object space); compiled as a CSG solid (src/geometry/csg.hpp).
struct BoxDesc {
    Vec3d min{-1, -1, -1}, max{1, 1, 1};
};

struct BoxBinding {
    using Description = BoxDesc;
    using Primitives = KindList<CsgKind>;
    static constexpr std::string_view format_name = "box";
    static std::vector<ObjectType<BoxDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const BoxDesc& shape);
    static void compile(const ObjectDesc& o, const BoxDesc& shape, RowSink& sink);
    static CsgNode csg_node(const BoxDesc& b, const Affine3& object_to_world);
};

}  // namespace lanecast::scene
