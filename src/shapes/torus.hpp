// SPDX-License-Identifier: Apache-2.0
// src/shapes/torus.hpp — the "torus" shape: description, parser, checks, compile step.
//
// A torus (TorusKind) in its own unit frame.
// The binding contract: src/shapes/binding.hpp; the parser: torus_format.cpp; checks and compile
// step: torus.cpp.
#pragma once

#include "src/shapes/binding.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace lanecast {
struct TorusKind;  // src/geometry/torus.hpp
}  // namespace lanecast

namespace lanecast::scene {

// A torus about the object's y axis through its origin: 0 < minor < major.
struct TorusDesc {
    double major = 1.0, minor = 0.25;
};

struct TorusBinding {
    using Description = TorusDesc;
    using Primitives = KindList<TorusKind>;
    static constexpr std::string_view format_name = "torus";
    static std::vector<ObjectType<TorusDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const TorusDesc& shape);
    static void compile(const ObjectDesc& o, const TorusDesc& shape, RowSink& sink);
    static CsgNode csg_node(const TorusDesc& t, const Affine3& object_to_world);
};

}  // namespace lanecast::scene
