// SPDX-License-Identifier: Apache-2.0
// src/shapes/sphere_sweep.cpp — SphereSweepBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (sphere_sweep_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/sphere_sweep.hpp"

#include "src/scene/checker.hpp"
#include "src/shapes/row_sink.hpp"

#include <stdexcept>
#include <string>

namespace lanecast::scene {

void SphereSweepBinding::check(const Checker& c, const std::string& p, const SphereSweepDesc& g) {
    const std::string at = key_path(p, "spheres");
    if (g.spline != SweepSpline::linear && g.spline != SweepSpline::cubic && g.spline != SweepSpline::b_spline)
        c.fail(key_path(p, "spline"), "unknown sphere sweep spline " + std::to_string(static_cast<int>(g.spline)));
    for (std::size_t k = 0; k < g.spheres.size(); ++k) {
        const std::string sp = index_path(at, k);
        for (std::size_t j = 0; j < 4; ++j) c.number(index_path(sp, j), g.spheres[k][j]);
        if (!(g.spheres[k][3] > 0))
            c.fail(index_path(sp, 3), "a sphere sweep radius must be > 0, got " + format_number(g.spheres[k][3]));
    }
    try {
        make_sphere_sweep(g.spheres, g.spline, Affine3::identity());
    } catch (const std::invalid_argument& e) {
        c.fail(at, e.what());
    }
}

void SphereSweepBinding::compile(const ObjectDesc& o, const SphereSweepDesc& g, RowSink& sink) {
    sink.add<SphereSweepKind>(make_sphere_sweep(g.spheres, g.spline, o.transform));
}

}  // namespace lanecast::scene
