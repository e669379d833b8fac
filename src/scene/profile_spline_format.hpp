// SPDX-License-Identifier: Apache-2.0
// src/scene/profile_spline_format.hpp — the scene format's "spline" key of prisms and lathes:
// "linear" | "quadratic" | "cubic" | "bezier" (src/geometry/profile_spline.hpp).
//
// Part of the JSON component (lanecast_scene_json), included by the parsers only.
#pragma once

#include "src/geometry/profile_spline.hpp"
#include "src/scene/json_walker.hpp"

#include <string>

namespace lanecast::scene {

inline ProfileSpline read_profile_spline(const Walker& w, const Node& n) {
    const std::string name = w.string(n);
    if (name == "linear") return ProfileSpline::linear;
    if (name == "quadratic") return ProfileSpline::quadratic;
    if (name == "cubic") return ProfileSpline::cubic;
    if (name == "bezier") return ProfileSpline::bezier;
    w.fail(n, "unknown spline \"" + name + "\" (known: \"linear\", \"quadratic\", \"cubic\", \"bezier\")");
}

}  // namespace lanecast::scene
