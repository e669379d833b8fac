// SPDX-License-Identifier: Apache-2.0
// src/geometry/cylinder.hpp — CylinderKind: POV-Ray's capped `cylinder` between two points (and
// its `open` tube), a closed solid with its own kernel.
//
// The kernel is capped.hpp's with rho = 1: the unit cylinder x^2 + z^2 <= 1, 0 <= y <= 1 of the
// shape's own frame cut by the slab of its caps (Roth 1982; Kay and Kajiya 1986), the wall's
// quadratic always convex (a = d.x^2 + d.z^2 >= 0), so one interval and no cone cases.
#pragma once

#include "soa/capped.hpp"
#include "src/geometry/capped.hpp"

namespace lanecast {

struct CylinderKind : CappedKindBase<CylinderSoA, false> {
    static constexpr const char* name = "cylinder";
};

}  // namespace lanecast
