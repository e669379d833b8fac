// SPDX-License-Identifier: Apache-2.0
// src/shapes/poly_format.cpp — PolyBinding's scene-format types: accepted keys and parsers.
//
// Part of the JSON component (lanecast_scene_json); the loader (src/scene/load_scene.cpp) reads
// every registered type through object_types() (src/scene/object_types.hpp). Each parser sees
// its object's keys already checked (Fields) and fails at the offending value.
#include "src/shapes/poly.hpp"

#include "src/geometry/poly.hpp"
#include "src/geometry/poly_algebra.hpp"  // poly_term_index
#include "src/scene/json_walker.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace lanecast::scene {

namespace {

// {"type": "poly", "degree": n, "coefficients": [...] | "terms": [[i, j, k, c], ...],
//  "clip": {"min": [..], "max": [..]} (optional: without it the surface is unbounded)}: the
// coefficients in POV-Ray's order, or the non-zero
// terms c x^i y^j z^k (each exponent pair at most once; degree defaults to the highest i + j + k).
PolyDesc parse_poly(const Fields& f) {
    const Walker& w = f.walker();
    PolyDesc d;
    const auto coefficients = f.find("coefficients");
    const auto terms = f.find("terms");
    if (coefficients && terms) w.fail(*terms, "give either \"coefficients\" or \"terms\", not both");
    if (!coefficients && !terms) w.fail(f.node(), "a poly needs \"coefficients\" (POV-Ray's order) or \"terms\"");
    const auto degree = f.find("degree");
    if (degree) d.degree = static_cast<int>(w.integer(*degree, 2, kMaxPolyDegree, "degree"));
    if (coefficients) {
        if (!degree) w.fail(*coefficients, "\"coefficients\" needs \"degree\"");
        const std::vector<Node> list = w.array(*coefficients);
        const std::size_t want = static_cast<std::size_t>(poly_term_count(d.degree));
        if (list.size() != want)
            w.fail(*coefficients, "a poly of degree " + std::to_string(d.degree) + " needs " + std::to_string(want) +
                                      " coefficients, got " + std::to_string(list.size()));
        for (const Node& c : list) {
            const double v = w.number(c);
            if (std::fabs(v) > 1e30) w.fail(c, "a coefficient must lie within +-1e30, got " + w.literal(c));
            d.coefficients.push_back(v);
        }
    } else {
        struct Term {
            int i, j, k;
            double c;
            Node at;
        };
        std::vector<Term> list;
        int top = 0;
        for (const Node& t : w.array(*terms)) {
            const std::vector<Node> e = w.array(t);
            if (e.size() != 4) w.fail(t, "a term is [i, j, k, c] (c x^i y^j z^k), got " + std::to_string(e.size()) + " values");
            Term term{static_cast<int>(w.integer(e[0], 0, kMaxPolyDegree, "exponent")),
                      static_cast<int>(w.integer(e[1], 0, kMaxPolyDegree, "exponent")),
                      static_cast<int>(w.integer(e[2], 0, kMaxPolyDegree, "exponent")), w.number(e[3]), t};
            if (std::fabs(term.c) > 1e30) w.fail(e[3], "a coefficient must lie within +-1e30, got " + w.literal(e[3]));
            const int total = term.i + term.j + term.k;
            if (total > kMaxPolyDegree)
                w.fail(t, "a term's degree i + j + k must be at most " + std::to_string(kMaxPolyDegree) + ", got " +
                              std::to_string(total));
            for (const Term& seen : list)
                if (seen.i == term.i && seen.j == term.j && seen.k == term.k)
                    w.fail(t, "the term x^" + std::to_string(term.i) + " y^" + std::to_string(term.j) + " z^" +
                                  std::to_string(term.k) + " is given twice");
            top = std::max(top, total);
            list.push_back(term);
        }
        if (!degree) d.degree = std::max(top, 2);
        d.coefficients.assign(static_cast<std::size_t>(poly_term_count(d.degree)), 0.0);
        for (const Term& t : list) {
            if (t.i + t.j + t.k > d.degree)
                w.fail(t.at, "the term's degree " + std::to_string(t.i + t.j + t.k) + " exceeds the poly's degree " +
                                 std::to_string(d.degree));
            d.coefficients[static_cast<std::size_t>(poly_term_index(d.degree, t.i, t.j, t.k))] = t.c;
        }
    }
    bool nonzero = false;
    for (double c : d.coefficients) nonzero = nonzero || c != 0;
    if (!nonzero) w.fail(coefficients ? *coefficients : *terms, "a poly needs a non-zero coefficient");
    const auto clip = f.find("clip");
    d.clipped = clip.has_value();
    if (!clip) return d;
    const Fields cf(w, *clip, {"min", "max"}, "a clip box");
    d.clip_min = w.vec3(cf.get("min"));
    d.clip_max = w.vec3(cf.get("max"));
    if (!(d.clip_min.x < d.clip_max.x && d.clip_min.y < d.clip_max.y && d.clip_min.z < d.clip_max.z))
        w.fail(*clip, "clip box needs min < max on every axis");
    return d;
}

}  // namespace

std::vector<ObjectType<PolyDesc>> PolyBinding::object_types() {
    return {{"poly", {"degree", "coefficients", "terms", "clip"}, parse_poly}};
}

}  // namespace lanecast::scene
