// SPDX-License-Identifier: Apache-2.0
// src/shapes/prism.hpp — the "prism" shape: description, parser, checks, compile step.
//
// A prism (PrismKind) in its own frame.
// The binding contract: src/shapes/binding.hpp; the parser: prism_format.cpp; checks and compile
// step: prism.cpp.
#pragma once

#include "src/shapes/binding.hpp"

#include <utility>
#include <string>
#include <string_view>
#include <vector>

namespace lanecast {
struct PrismKind;  // src/geometry/prism.hpp
}  // namespace lanecast

namespace lanecast::scene {

// A prism (src/geometry/prism.hpp): profile loops of (x, z) pairs in the object's xz plane (each
// at least 3; the first with an area), filled by the even-odd rule, swept along y over
// [y_lo, y_hi] (y_lo < y_hi).
struct PrismDesc {
    std::vector<std::vector<std::pair<double, double>>> loops;
    double y_lo = 0, y_hi = 1;
};

struct PrismBinding {
    using Description = PrismDesc;
    using Primitives = KindList<PrismKind>;
    static constexpr std::string_view format_name = "prism";
    static std::vector<ObjectType<PrismDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const PrismDesc& shape);
    static void compile(const ObjectDesc& o, const PrismDesc& shape, RowSink& sink);
};

}  // namespace lanecast::scene
