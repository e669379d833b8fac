// SPDX-License-Identifier: Apache-2.0
// src/shapes/poly.cpp — PolyBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (poly_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/poly.hpp"

#include "src/geometry/poly.hpp"
#include "src/scene/checker.hpp"
#include "src/shapes/row_sink.hpp"

#include <cmath>
#include <string>

namespace lanecast::scene {

void PolyBinding::check(const Checker& c, const std::string& p, const PolyDesc& d) {
    c.integer(key_path(p, "degree"), d.degree, 2, kMaxPolyDegree, "degree");
    const std::string at = key_path(p, "coefficients");
    const std::size_t want = static_cast<std::size_t>(poly_term_count(d.degree));
    if (d.coefficients.size() != want)
        c.fail(at, "a poly of degree " + std::to_string(d.degree) + " needs " + std::to_string(want) +
                       " coefficients, got " + std::to_string(d.coefficients.size()));
    bool nonzero = false;
    for (std::size_t k = 0; k < d.coefficients.size(); ++k) {
        c.number(index_path(at, k), d.coefficients[k]);
        if (std::fabs(d.coefficients[k]) > 1e30)
            c.fail(index_path(at, k), "a coefficient must lie within +-1e30, got " + format_number(d.coefficients[k]));
        nonzero = nonzero || d.coefficients[k] != 0;
    }
    if (!nonzero) c.fail(at, "a poly needs a non-zero coefficient");
    if (!d.clipped) return;
    const std::string clip = key_path(p, "clip");
    c.vec3(key_path(clip, "min"), d.clip_min);
    c.vec3(key_path(clip, "max"), d.clip_max);
    if (!(d.clip_min.x < d.clip_max.x && d.clip_min.y < d.clip_max.y && d.clip_min.z < d.clip_max.z))
        c.fail(clip, "clip box needs min < max on every axis");
}

void PolyBinding::compile(const ObjectDesc& o, const PolyDesc& d, RowSink& sink) {
    if (d.clipped)
        sink.add<PolyKind>(make_poly(d.degree, d.coefficients, d.clip_min, d.clip_max, o.transform));
    else
        sink.add<UnboundedPolyKind>(make_poly(d.degree, d.coefficients, d.clip_min, d.clip_max, o.transform, false));
}

}  // namespace lanecast::scene
