// SPDX-License-Identifier: Apache-2.0
// src/geometry/lathe_spline_build.cpp — make_spline_lathe: a lathe of quadratic, cubic or Bézier
// profile segments (src/geometry/lathe.hpp, kernel in lathe_spline.hpp).
//
// Each segment becomes a cubic Bézier in the meridian plane (profile_spline.hpp), its controls
// rounded to float once: the kernel works on exactly these, and a joint's two segments share
// the same end control. The segment's slab and bounding cylinder are the controls' ranges (the
// curve lies in their convex hull).
#include "src/geometry/lathe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace lanecast {

LathePrimitive make_spline_lathe(const std::vector<std::pair<double, double>>& points, ProfileSpline spline,
                                 const Affine3& object_to_world) {
    if (spline == ProfileSpline::linear) return make_lathe(points, object_to_world);
    if (!object_to_world.invertible()) throw std::invalid_argument("transform is singular or not finite");
    const std::size_t n = points.size();
    const std::string which = "a " + std::string(profile_spline_name(spline)) + " lathe";
    double extent = 0;
    for (const auto& [r, y] : points) {
        if (!(std::isfinite(r) && std::isfinite(y))) throw std::invalid_argument("lathe profile points must be finite");
        if (r < 0) throw std::invalid_argument("lathe profile radii must be >= 0");
        extent = std::max({extent, std::fabs(r), std::fabs(y)});
    }
    std::vector<ProfileBezier> beziers;
    switch (spline) {
        case ProfileSpline::linear: break;
        case ProfileSpline::quadratic:
            if (n < 3)
                throw std::invalid_argument(which + " needs at least 3 points (a guide point, then on-curve points), got " +
                                            std::to_string(n));
            for (std::size_t k = 1; k + 1 < n; ++k)
                beziers.push_back(quadratic_profile_segment(points[k - 1], points[k], points[k + 1]));
            break;
        case ProfileSpline::cubic:
            if (n < 4)
                throw std::invalid_argument(which + " needs at least 4 points (a control point, on-curve points, a control "
                                                    "point), got " + std::to_string(n));
            for (std::size_t k = 1; k + 2 < n; ++k)
                beziers.push_back(cubic_profile_segment(points[k - 1], points[k], points[k + 1], points[k + 2]));
            break;
        case ProfileSpline::bezier: {
            if (n < 4 || n % 4 != 0)
                throw std::invalid_argument(which + " needs groups of 4 points (start, two controls, end), got " +
                                            std::to_string(n));
            const double tolerance = 1e-9 * extent;
            for (std::size_t g = 0; g < n; g += 4) {
                ProfileBezier b{{points[g], points[g + 1], points[g + 2], points[g + 3]}};
                if (g > 0 && std::fabs(b.p[0].first - beziers.back().p[3].first) <= tolerance &&
                    std::fabs(b.p[0].second - beziers.back().p[3].second) <= tolerance)
                    b.p[0] = beziers.back().p[3];
                beziers.push_back(b);
            }
            break;
        }
    }
    LathePrimitive l;
    l.profile = points;
    l.center = object_to_world.translation();
    l.to_object = inverse_linear_part(object_to_world);
    l.y_lo = std::numeric_limits<double>::infinity(), l.y_hi = -l.y_lo;
    for (const ProfileBezier& b : beziers) {
        LatheSegment g{};
        g.type = kLatheSpline;
        float r_lo = std::numeric_limits<float>::infinity(), r_hi = 0, y_lo = r_lo, y_hi = -r_lo;
        bool moves = false;
        for (int k = 0; k < 4; ++k) {
            g.ctrl_r[k] = static_cast<float>(b.p[k].first), g.ctrl_y[k] = static_cast<float>(b.p[k].second);
            if (!std::isfinite(g.ctrl_r[k]) || !std::isfinite(g.ctrl_y[k]))
                throw std::invalid_argument(which + "'s control points overflow the float range");
            r_lo = std::min(r_lo, std::fabs(g.ctrl_r[k])), r_hi = std::max(r_hi, std::fabs(g.ctrl_r[k]));
            y_lo = std::min(y_lo, g.ctrl_y[k]), y_hi = std::max(y_hi, g.ctrl_y[k]);
            moves = moves || g.ctrl_r[k] != g.ctrl_r[0] || g.ctrl_y[k] != g.ctrl_y[0];
        }
        if (!moves || r_hi == 0) continue;  // a point, or a piece of the axis: no surface
        // A control below 0 may carry the curve through the axis: the hull's radius range then
        // starts at 0.
        const bool crosses = *std::min_element(g.ctrl_r, g.ctrl_r + 4) < 0;
        g.r_min = crosses ? 0 : r_lo, g.r_max = r_hi;
        g.y_min = y_lo, g.y_max = y_hi;
        l.segments.push_back(g);
        l.r_max = std::max(l.r_max, g.r_max);
        l.y_lo = std::min(l.y_lo, g.y_min), l.y_hi = std::max(l.y_hi, g.y_max);
    }
    if (l.segments.empty()) throw std::invalid_argument(which + " profile needs a segment off the axis with non-zero length");
    l.bounds = placed_box_bounds(object_to_world, {-l.r_max, l.y_lo, -l.r_max}, {l.r_max, l.y_hi, l.r_max});
    return l;
}

}  // namespace lanecast
