// SPDX-License-Identifier: Apache-2.0
// src/shapes/sphere_sweep.hpp — the "sphere_sweep" shape (POV-Ray's sphere_sweep): description,
// parser, checks, compile step.
//
// A sphere sweep (src/geometry/sphere_sweep.hpp) is the union of the spheres along a linear,
// Catmull-Rom or B-spline path, the radius varying along it. The binding contract:
// src/shapes/binding.hpp; the parser: sphere_sweep_format.cpp; checks and compile step:
// sphere_sweep.cpp.
#pragma once

#include "src/geometry/sphere_sweep.hpp"
#include "src/shapes/binding.hpp"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace lanecast::scene {

// The spheres [x, y, z, radius] (radius > 0) and the path through them: linear (at least 2),
// cubic (Catmull-Rom, at least 4; runs from the second to the last but one) or b_spline (at
// least 4).
struct SphereSweepDesc {
    std::vector<std::array<double, 4>> spheres;
    SweepSpline spline = SweepSpline::linear;
};

struct SphereSweepBinding {
    using Description = SphereSweepDesc;
    using Primitives = KindList<SphereSweepKind>;
    static constexpr std::string_view format_name = "sphere_sweep";
    static std::vector<ObjectType<SphereSweepDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const SphereSweepDesc& shape);
    static void compile(const ObjectDesc& o, const SphereSweepDesc& shape, RowSink& sink);
};

}  // namespace lanecast::scene
