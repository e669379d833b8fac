// SPDX-License-Identifier: Apache-2.0
// src/shapes/csg.hpp — the "csg" shape: description, parser, checks, compile step.
//
// A CSG solid (CsgKind), one row per object. Its children are any shapes whose binding has a
// csg_node() step (binding.hpp), each placed by its own transform then its parents'.
// The binding contract: src/shapes/binding.hpp; the parser: csg_format.cpp; checks and compile
// step: csg.cpp.
#pragma once

#include "src/shapes/binding.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace lanecast {
struct CsgKind;  // src/geometry/csg.hpp
}  // namespace lanecast

namespace lanecast::scene {

struct Description;  // src/scene/description.hpp

// A CSG solid (src/geometry/csg.hpp): the operation over its children, which are spheres,
// quadrics without a clip box, planes (the half-space behind them), boxes, tori, closed cylinders
// and cones or CSG solids, each with its own transform (applied before the parent's) and its own
// material or else its parent's (has_material). union: >= 1 child
// (POV-Ray's merge is the same here); intersection: >= 1; difference: >= 2 (the first minus all
// the others).
enum class CsgOp { union_, intersection, difference };
struct CsgDesc {
    CsgOp op = CsgOp::union_;
    std::vector<ObjectDesc> children;
};

// The types a CSG child may be, in the order messages list them; each has a csg_node() step
// (binding.hpp) but "csg" itself.
inline constexpr std::string_view kCsgChildTypes[] = {"sphere", "quadric", "plane", "box", "torus", "cylinder", "cone", "csg"};

struct CsgBinding {
    using Description = CsgDesc;
    using Primitives = KindList<CsgKind>;
    static constexpr std::string_view format_name = "csg";
    static std::vector<ObjectType<CsgDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const CsgDesc& shape);
    static void compile(const ObjectDesc& o, const CsgDesc& shape, RowSink& sink);
    static void estimate(const CsgDesc& shape, PrimitiveEstimate& e);
};

// The CSG expression of an object (a CSG solid, or a shape with a csg_node() step) placed by
// `parent` (object to world); its own transform applies first. Errors in a child (a singular
// transform, bad radii) are SceneErrors at that child.
// Each leaf carries the material of the nearest of o and its ancestors below the object that
// has one (`inherited`, or -1: the object's own).
CsgNode csg_expression(const Description& d, const ObjectDesc& o, const Affine3& parent, std::int32_t inherited = -1);
// One CsgKind row for the object (a CSG solid or a box) RowSink is compiling.
void add_csg_row(const ObjectDesc& o, RowSink& sink);

}  // namespace lanecast::scene
