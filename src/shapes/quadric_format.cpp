// SPDX-License-Identifier: Apache-2.0
// src/shapes/quadric_format.cpp — QuadricBinding's scene-format types: accepted keys and parsers.
//
// Part of the JSON component (lanecast_scene_json); the loader (src/scene/load_scene.cpp) reads
// every registered type through object_types() (src/scene/object_types.hpp). Each parser sees
// its object's keys already checked (Fields) and fails at the offending value.
#include "src/shapes/quadric.hpp"

#include "src/scene/json_walker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace lanecast::scene {

namespace {

// {"type": "quadric", "shape": NAME, "radii": [a, b, c] | r, "clip": {"min": [..], "max": [..]}}
// or {"type": "quadric", "shape": "raw", "coefficients": [10 numbers]} (src/geometry/quadric.hpp).
QuadricDesc parse_quadric(const Fields& f) {
    const Walker& w = f.walker();
    static const std::pair<std::string_view, QuadricShape> kShapes[] = {
        {"ellipsoid", QuadricShape::ellipsoid},
        {"cylinder", QuadricShape::cylinder},
        {"cone", QuadricShape::cone},
        {"paraboloid", QuadricShape::paraboloid},
        {"hyperbolic_paraboloid", QuadricShape::hyperbolic_paraboloid},
        {"hyperboloid", QuadricShape::hyperboloid},
        {"hyperboloid2", QuadricShape::hyperboloid2},
        {"raw", QuadricShape::raw},
    };
    QuadricDesc q;
    const Node shape = f.get("shape");
    const std::string name = w.string(shape);
    const auto it = std::find_if(std::begin(kShapes), std::end(kShapes), [&](const auto& e) { return e.first == name; });
    if (it == std::end(kShapes)) {
        std::vector<std::string_view> names;
        for (const auto& e : kShapes) names.push_back(e.first);
        w.fail(shape, "unknown quadric shape '" + shortened(name) + "'" + suggestion(name, names));
    }
    q.shape = it->second;
    if (q.shape == QuadricShape::raw) {
        if (auto r = f.find("radii")) w.fail(*r, "a raw quadric takes \"coefficients\", not \"radii\"");
        const Node list = f.get("coefficients");
        const std::vector<Node> c = w.array(list);
        if (c.size() != 10) w.fail(list, "a raw quadric needs 10 coefficients [xx, yy, zz, xy, xz, yz, x, y, z, k], got " + std::to_string(c.size()));
        bool all_zero = true;
        for (std::size_t i = 0; i < 10; ++i) all_zero = (q.coefficients[i] = w.number(c[i])) == 0 && all_zero;
        if (all_zero) w.fail(list, "quadric coefficients must not all be 0");
    } else {
        if (auto c = f.find("coefficients")) w.fail(*c, "only shape \"raw\" takes \"coefficients\"; named shapes take \"radii\"");
        const Node r = f.get("radii");
        if (r->isNumeric()) {
            const double v = w.at_least(r, 0.0, false, "radius");
            q.radii = {v, v, v};
        } else {
            q.radii = w.vec3(r);
            for (const Node& e : w.array(r)) w.at_least(e, 0.0, false, "each radius");
        }
    }
    if (auto clip = f.find("clip")) {
        const Fields cf(w, *clip, {"min", "max"}, "a clip box");
        q.clipped = true;
        q.clip_min = w.vec3(cf.get("min"));
        q.clip_max = w.vec3(cf.get("max"));
        if (!(q.clip_min.x < q.clip_max.x && q.clip_min.y < q.clip_max.y && q.clip_min.z < q.clip_max.z))
            w.fail(*clip, "clip box needs min < max on every axis");
    }
    return q;
}

}  // namespace

std::vector<ObjectType<QuadricDesc>> QuadricBinding::object_types() {
    return {{"quadric", {"shape", "radii", "coefficients", "clip"}, parse_quadric, {"shape", "radii", "coefficients"}}};
}

}  // namespace lanecast::scene
