// SPDX-License-Identifier: Apache-2.0
// soa/bounds.hpp — axis-aligned bounding boxes (scalar; built once per primitive).
#pragma once

#include "soa/vec3.hpp"

#include <algorithm>
#include <limits>

namespace lanecast {

struct Bounds3f {
    Vec3<float> lo{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
                   std::numeric_limits<float>::infinity()};
    Vec3<float> hi{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                   -std::numeric_limits<float>::infinity()};

    bool empty() const noexcept { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
    void extend(const Vec3<float>& p) noexcept {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    void extend(const Bounds3f& b) noexcept {
        if (b.empty()) return;
        extend(b.lo);
        extend(b.hi);
    }
    Vec3<float> centroid() const noexcept {
        return {0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y), 0.5f * (lo.z + hi.z)};
    }
    Vec3<float> extent() const noexcept { return hi - lo; }
    // Half the surface area (the SAH only needs ratios).
    float half_area() const noexcept {
        if (empty()) return 0.0f;
        const Vec3<float> e = extent();
        return e.x * e.y + e.y * e.z + e.z * e.x;
    }
    // Length of the diagonal, computed in double (docs/workloads.md's eps = 1e-4 * |bmax - bmin|).
    double diagonal() const noexcept {
        if (empty()) return 0.0;
        const double dx = double(hi.x) - lo.x, dy = double(hi.y) - lo.y, dz = double(hi.z) - lo.z;
        return std::sqrt(dx * dx + dy * dy + dz * dz);
    }
};

}  // namespace lanecast
