// SPDX-License-Identifier: Apache-2.0
// src/shapes/prism.hpp — the "prism" shape: description, parser, checks, compile step.
//
// A prism in its own frame: straight profiles swept linearly as PrismKind
// (src/geometry/prism.hpp), curved profiles or a conic sweep as SplinePrismKind
// (src/geometry/spline_prism.hpp).
// The binding contract: src/shapes/binding.hpp; the parser: prism_format.cpp; checks and compile
// step: prism.cpp.
#pragma once

#include "src/geometry/spline_prism.hpp"

#include "src/shapes/binding.hpp"

#include <utility>
#include <string>
#include <string_view>
#include <vector>

namespace lanecast {
struct PrismKind;  // src/geometry/prism.hpp
}  // namespace lanecast

namespace lanecast::scene {

// A prism: profile loops of (x, z) pairs in the object's xz plane, each read as `spline` says
// (make_spline_prism, src/geometry/spline_prism.hpp; the first loop with an area), filled by the
// even-odd rule, swept along y over [y_lo, y_hi] (y_lo < y_hi) or, conic, scaled by y toward
// the origin (0 <= y_lo).
struct PrismDesc {
    std::vector<std::vector<std::pair<double, double>>> loops;
    double y_lo = 0, y_hi = 1;
    ProfileSpline spline = ProfileSpline::linear;
    ProfileSweep sweep = ProfileSweep::linear;
    bool open = false;  // walls only (POV-Ray's open): a tube, not a solid
};
// Straight edges swept linearly: PrismKind's rows; any other prism: SplinePrismKind's.
inline bool is_straight(const PrismDesc& p) noexcept {
    return p.spline == ProfileSpline::linear && p.sweep == ProfileSweep::linear;
}

struct PrismBinding {
    using Description = PrismDesc;
    using Primitives = KindList<PrismKind, SplinePrismKind>;
    static constexpr std::string_view format_name = "prism";
    static std::vector<ObjectType<PrismDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const PrismDesc& shape);
    static void compile(const ObjectDesc& o, const PrismDesc& shape, RowSink& sink);
};

}  // namespace lanecast::scene
