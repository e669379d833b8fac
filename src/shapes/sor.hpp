// SPDX-License-Identifier: Apache-2.0
// src/shapes/sor.hpp — the "sor" shape (POV-Ray's surface of revolution): description, parser,
// checks, compile step.
//
// A sor (src/geometry/sor.hpp) is a lathe of cubic segments (rows of LatheKind, in its own frame).
// The binding contract: src/shapes/binding.hpp; the parser: sor_format.cpp; checks and compile
// step: sor.cpp.
#pragma once

#include "src/shapes/binding.hpp"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lanecast {
struct LatheKind;  // src/geometry/lathe.hpp
}  // namespace lanecast

namespace lanecast::scene {

// (r, y) points, at least 4, r >= 0, y strictly increasing; the curve runs from the second to
// the last but one; `open` drops its end caps.
struct SorDesc {
    std::vector<std::pair<double, double>> points;
    bool open = false;
};

struct SorBinding {
    using Description = SorDesc;
    using Primitives = KindList<LatheKind>;
    static constexpr std::string_view format_name = "sor";
    static std::vector<ObjectType<SorDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const SorDesc& shape);
    static void compile(const ObjectDesc& o, const SorDesc& shape, RowSink& sink);
};

}  // namespace lanecast::scene
