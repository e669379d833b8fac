// SPDX-License-Identifier: Apache-2.0
// src/geometry/sor.hpp — POV-Ray's surface of revolution (`sor`) as a lathe of cubic segments.
//
// A sor is given by n >= 4 points (r_k, y_k), y strictly increasing. The curve runs from point
// 1 to point n - 2; on segment k (from point k to k + 1) the squared radius is the cubic Hermite
// interpolant r^2 = P(y) through r_k^2 and r_(k+1)^2 with slopes dP/dy taken from the
// neighbours, (r_(k+1)^2 - r_(k-1)^2) / (y_(k+1) - y_(k-1)) at y_k (POV-Ray's Compute_Sor; the
// first and last points set only the end slopes). Along a ray x^2 + z^2 - P(y) is a cubic, so
// the ray equation stays cubic (the lathe kernel's kLatheCubic segments, lathe.hpp). Closed
// (not `open`), the ends are capped by discs of radius r_1 at y_1 and r_(n-2) at y_(n-2), as
// POV-Ray caps them. P may dip below 0 between points, where the curve has no radius: no
// surface there.
#pragma once

#include "src/geometry/lathe.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace lanecast {

// The sor of the (r, y) points placed by object_to_world. Throws std::invalid_argument unless
// there are at least 4 points, all finite with r >= 0, y strictly increasing, and the transform
// is invertible.
inline LathePrimitive make_sor(const std::vector<std::pair<double, double>>& points, bool open, const Affine3& object_to_world) {
    if (!object_to_world.invertible()) throw std::invalid_argument("transform is singular or not finite");
    if (points.size() < 4) throw std::invalid_argument("a sor needs at least 4 points, got " + std::to_string(points.size()));
    for (std::size_t k = 0; k < points.size(); ++k) {
        const auto [r, y] = points[k];
        if (!(std::isfinite(r) && std::isfinite(y))) throw std::invalid_argument("sor points must be finite");
        if (r < 0) throw std::invalid_argument("sor radii must be >= 0");
        if (k > 0 && !(static_cast<float>(y) > static_cast<float>(points[k - 1].second)))
            throw std::invalid_argument("sor points need strictly increasing y (point " + std::to_string(k) +
                                        " is not above point " + std::to_string(k - 1) + ")");
    }
    LathePrimitive l;
    l.profile = points;
    l.center = object_to_world.translation();
    l.to_object = inverse_linear_part(object_to_world);
    const auto to_f = [](double x) { return static_cast<double>(static_cast<float>(x)); };
    const auto r2 = [&](std::size_t k) { return points[k].first * points[k].first; };
    const auto y = [&](std::size_t k) { return to_f(points[k].second); };
    double r_max_all = 0;
    for (std::size_t k = 1; k + 2 < points.size(); ++k) {
        LatheSegment g{};
        g.type = kLatheCubic;
        g.y_min = y(k), g.y_max = y(k + 1);
        const double h = g.y_max - g.y_min;
        const double w0 = r2(k), w1 = r2(k + 1);
        const double m0 = (r2(k + 1) - r2(k - 1)) / (y(k + 1) - y(k - 1));
        const double m1 = (r2(k + 2) - r2(k)) / (y(k + 2) - y(k));
        const double slope = (w1 - w0) / h;
        g.c[0] = w0, g.c[1] = m0, g.c[2] = (3 * slope - 2 * m0 - m1) / h, g.c[3] = (m0 + m1 - 2 * slope) / (h * h);
        // The largest P on [0, h]: the ends and the roots of P' = c1 + 2 c2 s + 3 c3 s^2.
        const auto p = [&](double s) { return ((g.c[3] * s + g.c[2]) * s + g.c[1]) * s + g.c[0]; };
        double top = std::max(p(0), p(h));
        const double qa = 3 * g.c[3], qb = 2 * g.c[2], qc = g.c[1];
        if (qa != 0) {
            const double disc = qb * qb - 4 * qa * qc;
            if (disc >= 0)
                for (const double sgn : {-1.0, 1.0}) {
                    const double s = (-qb + sgn * std::sqrt(disc)) / (2 * qa);
                    if (s > 0 && s < h) top = std::max(top, p(s));
                }
        } else if (qb != 0) {
            const double s = -qc / qb;
            if (s > 0 && s < h) top = std::max(top, p(s));
        }
        g.r_max = std::sqrt(std::max(top, 0.0)) * (1 + 1e-6);
        g.r_min = 0;
        l.segments.push_back(g);
        r_max_all = std::max(r_max_all, g.r_max);
    }
    const std::size_t first = 1, last = points.size() - 2;
    if (!open)
        for (const std::size_t k : {first, last})
            if (points[k].first > 0) {
                LatheSegment cap{};
                cap.type = kLatheAnnulus;
                cap.y_min = cap.y_max = y(k);
                cap.r_min = 0, cap.r_max = to_f(points[k].first);
                cap.n_radial = 0, cap.n_axial = k == first ? -1.0 : 1.0;
                l.segments.push_back(cap);
            }
    l.y_lo = y(first), l.y_hi = y(last), l.r_max = r_max_all;
    if (!(r_max_all > 0)) throw std::invalid_argument("a sor needs a point off the axis");
    l.bounds = placed_box_bounds(object_to_world, {-r_max_all, l.y_lo, -r_max_all}, {r_max_all, l.y_hi, r_max_all});
    return l;
}

}  // namespace lanecast
