// SPDX-License-Identifier: Apache-2.0
// src/shapes/lathe.hpp — the "lathe" shape: description, parser, checks, compile step.
//
// A lathe (LatheKind) in its own frame.
// The binding contract: src/shapes/binding.hpp; the parser: lathe_format.cpp; checks and compile
// step: lathe.cpp.
#pragma once

#include "src/geometry/profile_spline.hpp"
#include "src/shapes/binding.hpp"

#include <utility>
#include <string>
#include <string_view>
#include <vector>

namespace lanecast {
struct LatheKind;  // src/geometry/lathe.hpp
}  // namespace lanecast

namespace lanecast::scene {

// A lathe (src/geometry/lathe.hpp): a profile of (r, y) points (r >= 0) read as `spline` says
// (make_spline_lathe; linear: a polyline of at least 2) turned about the object's y axis.
struct LatheDesc {
    std::vector<std::pair<double, double>> profile;
    ProfileSpline spline = ProfileSpline::linear;
};

struct LatheBinding {
    using Description = LatheDesc;
    using Primitives = KindList<LatheKind>;
    static constexpr std::string_view format_name = "lathe";
    static std::vector<ObjectType<LatheDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const LatheDesc& shape);
    static void compile(const ObjectDesc& o, const LatheDesc& shape, RowSink& sink);
};

}  // namespace lanecast::scene
