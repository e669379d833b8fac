// SPDX-License-Identifier: Apache-2.0
// src/geometry/cone.hpp — ConeKind: POV-Ray's capped `cone` (a frustum between two points with a
// radius at each, one of them possibly 0; and its `open` form), a closed solid with its own kernel.
//
// The kernel is capped.hpp's with rho(y) = 1 + m y: the double cone x^2 + z^2 <= rho(y)^2 of the
// shape's own frame cut by the slab 0 <= y <= 1 (Roth 1982; Kay and Kajiya 1986). Its quadratic
// may open downwards (a ray steeper than the generators), leaving the two outer intervals; only
// the one on the frustum's side of the apex survives the slab.
#pragma once

#include "soa/capped.hpp"
#include "src/geometry/capped.hpp"

namespace lanecast {

struct ConeKind : CappedKindBase<ConeSoA, true> {
    static constexpr const char* name = "cone";
};

}  // namespace lanecast
