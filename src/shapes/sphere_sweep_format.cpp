// SPDX-License-Identifier: Apache-2.0
// src/shapes/sphere_sweep_format.cpp — SphereSweepBinding's scene-format type: accepted keys and
// parser.
//
// {"type": "sphere_sweep", "spheres": [[x, y, z, radius], ...], "spline": "linear" | "cubic" |
// "b_spline"}: POV-Ray's sphere_sweep { linear_spline | cubic_spline | b_spline n, <x, y, z>, r,
// ... }, linear by default. Part of the JSON component.
#include "src/shapes/sphere_sweep.hpp"

#include "src/scene/json_walker.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace lanecast::scene {

namespace {

SweepSpline read_sweep_spline(const Walker& w, const Node& n) {
    const std::string name = w.string(n);
    if (name == "linear") return SweepSpline::linear;
    if (name == "cubic") return SweepSpline::cubic;
    if (name == "b_spline") return SweepSpline::b_spline;
    w.fail(n, "unknown sphere sweep spline \"" + name + "\" (known: \"linear\", \"cubic\", \"b_spline\")");
}

SphereSweepDesc parse_sphere_sweep(const Fields& f) {
    const Walker& w = f.walker();
    SphereSweepDesc d;
    if (auto n = f.find("spline")) d.spline = read_sweep_spline(w, *n);
    const Node list = f.get("spheres");
    for (const Node& s : w.array(list)) {
        const std::vector<Node> e = w.array(s);
        if (e.size() != 4) w.fail(s, "a sphere sweep sphere is [x, y, z, radius], got " + std::to_string(e.size()) + " values");
        std::array<double, 4> v{};
        for (std::size_t j = 0; j < 4; ++j) v[j] = w.number(e[j]);
        if (!(v[3] > 0)) w.fail(e[3], "a sphere sweep radius must be > 0, got " + w.literal(e[3]));
        d.spheres.push_back(v);
    }
    try {
        make_sphere_sweep(d.spheres, d.spline, Affine3::identity());
    } catch (const std::invalid_argument& e) {
        w.fail(list, e.what());
    }
    return d;
}

}  // namespace

std::vector<ObjectType<SphereSweepDesc>> SphereSweepBinding::object_types() {
    return {{"sphere_sweep", {"spheres", "spline"}, parse_sphere_sweep}};
}

}  // namespace lanecast::scene
