// SPDX-License-Identifier: Apache-2.0
// src/shapes/poly.hpp — the "poly" shape (POV-Ray's poly, cubic and quartic): description,
// parser, checks, compile step.
//
// A polynomial implicit surface (PolyKind, src/geometry/poly.hpp) of degree 2 to 8 in object
// space, clipped to an object-space box. The binding contract: src/shapes/binding.hpp; the
// parser: poly_format.cpp; checks and compile step: poly.cpp.
#pragma once

#include "src/shapes/binding.hpp"
#include "src/geometry/poly.hpp"  // a kind that is not pinned registers through its binding

#include <string>
#include <string_view>
#include <vector>

namespace lanecast::scene {

// f(x, y, z) = sum c_ijk x^i y^j z^k = 0, inside where f < 0. `coefficients` holds every term
// of total degree <= degree in POV-Ray's order (x's exponent descending, then y's, then z's:
// for degree 2, x^2 xy xz x y^2 yz y z^2 z 1), (degree + 1)(degree + 2)(degree + 3) / 6 of them;
// 2 <= degree <= 8; when clipped, the surface is kept inside clip_min < clip_max (object space),
// otherwise it is unbounded.
struct PolyDesc {
    int degree = 2;
    std::vector<double> coefficients;
    Vec3d clip_min{-1, -1, -1}, clip_max{1, 1, 1};
    bool clipped = true;
};

struct PolyBinding {
    using Description = PolyDesc;
    using Primitives = KindList<PolyKind, UnboundedPolyKind>;
    static constexpr std::string_view format_name = "poly";
    static std::vector<ObjectType<PolyDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const PolyDesc& shape);
    static void compile(const ObjectDesc& o, const PolyDesc& shape, RowSink& sink);
};

}  // namespace lanecast::scene
