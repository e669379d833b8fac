// SPDX-License-Identifier: Apache-2.0
// tests/sphere_sweep_oracle.hpp — the oracle of the sphere-sweep tests: a sweep as the union of
// finitely many of its spheres, intersected in double without the kernel's polynomials.
#pragma once

#include "soa/sphere_sweep.hpp"
#include "soa/vec3.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace lanecast::test {

inline constexpr double kSweepMiss = std::numeric_limits<double>::infinity();

// The first boundary after t_min of the union of the spheres (c, r + grow) along the ray, in
// double: the first entry at or past t_min, or the exit of the merged interval holding t_min.
inline double union_first_boundary(const std::vector<std::array<double, 4>>& balls, Vec3<double> o, Vec3<double> d, double t_min,
                            double grow) {
    std::vector<std::pair<double, double>> iv;
    const double dd = dot(d, d);
    for (const auto& b : balls) {
        const Vec3<double> q{b[0] - o.x, b[1] - o.y, b[2] - o.z};
        const double r = b[3] + grow;
        const double qd = dot(q, d), g = dot(q, q) - r * r;
        const double disc = qd * qd - dd * g;
        if (disc < 0) continue;
        const double h = std::sqrt(disc);
        iv.push_back({(qd - h) / dd, (qd + h) / dd});
    }
    std::sort(iv.begin(), iv.end());
    double lo = 0, hi = -kSweepMiss;
    const auto judge = [&]() { return lo >= t_min ? lo : hi > t_min ? hi : -1.0; };
    for (const auto& [a, b] : iv) {
        if (a > hi) {
            if (hi > -kSweepMiss && judge() >= 0) return judge();
            lo = a, hi = b;
        } else {
            hi = std::max(hi, b);
        }
    }
    return hi > -kSweepMiss && judge() >= 0 ? judge() : kSweepMiss;
}
// Whether t (a hit, or a miss: +Inf) is the union's first boundary to within `grow` of the
// radii (a ray grazing the union of finitely many spheres may pass between two of them) and tol
// along the ray.
inline bool matches_union(const std::vector<std::array<double, 4>>& balls, Vec3<double> o, Vec3<double> d, double t, double grow,
                   double tol) {
    const double thick = union_first_boundary(balls, o, d, 0, grow), thin = union_first_boundary(balls, o, d, 0, -grow);
    if (!std::isfinite(t)) return !std::isfinite(thin);
    if (!std::isfinite(thick)) return false;
    const double lo = std::min(thick, thin), hi = std::isfinite(thin) ? std::max(thick, thin) : kSweepMiss;
    return t >= lo - tol && t <= hi + tol;
}

// The sphere at s of segment e (the power forms as the build stores them, in double).
inline std::array<double, 4> sphere_at(const SphereSweepSoA& s, std::size_t e, double u) {
    std::array<double, 4> out{s.seg_mx[e], s.seg_my[e], s.seg_mz[e], 0};
    const std::vector<float>* c[4] = {s.seg_cx, s.seg_cy, s.seg_cz, s.seg_r};
    for (int a = 0; a < 4; ++a) {
        double v = 0;
        for (int j = 3; j >= 0; --j) v = v * u + c[a][j][e];
        out[a] += v;
    }
    return out;
}
inline std::vector<std::array<double, 4>> dense_spheres(const SphereSweepSoA& s, int per_segment) {
    std::vector<std::array<double, 4>> out;
    for (std::size_t e = 0; e < s.seg_bound.size(); ++e)
        for (int k = 0; k <= per_segment; ++k) {
            std::array<double, 4> b = sphere_at(s, e, double(k) / per_segment);
            b[3] = std::fabs(b[3]);
            out.push_back(b);
        }
    return out;
}

}  // namespace lanecast::test
