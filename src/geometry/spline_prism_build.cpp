// SPDX-License-Identifier: Apache-2.0
// src/geometry/spline_prism_build.cpp — make_spline_prism: a curved or conic prism's segments,
// outward sides, rectangle and bounds (src/geometry/spline_prism.hpp).
//
// Every profile segment becomes a cubic Bézier (profile_spline.hpp), its end points taken from
// the input as they are, so that a joint's two sides round to the same float. A segment's outward side is found at its midpoint by the even-odd rule in
// double, counted with the kernel's own root finder on the float control points, so the solid
// the construction orients is the one the kernel intersects.
#include "src/geometry/spline_prism.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace lanecast {

namespace {

using Point = ProfilePoint;
using Bezier = ProfileBezier;

// One loop's segments; `close` tells whether two points are the same within the tolerance.
template <class Close>
std::vector<Bezier> loop_segments(std::vector<Point> q, ProfileSpline spline, std::size_t loop, Close&& close) {
    const std::size_t n = q.size();
    const std::string which = "a " + std::string(profile_spline_name(spline)) + " prism loop" + (loop > 0 ? " (loop " + std::to_string(loop) + ")" : "");
    const auto too_few = [&](std::size_t least, const char* what) {
        throw std::invalid_argument(which + " needs at least " + std::to_string(least) + " points (" + what + "), got " +
                                    std::to_string(n));
    };
    const auto must_repeat = [&](std::size_t later, std::size_t earlier) {
        if (!close(q[later], q[earlier]))
            throw std::invalid_argument(which + " is not closed: point " + std::to_string(later) + " must repeat point " +
                                        std::to_string(earlier));
        q[later] = q[earlier];
    };
    std::vector<Bezier> out;
    switch (spline) {
        case ProfileSpline::linear:
            if (n < 3) too_few(3, "its vertices");
            for (std::size_t k = 0; k < n; ++k) {
                out.push_back(linear_profile_segment(q[k], q[(k + 1) % n]));
            }
            break;
        case ProfileSpline::quadratic:
            if (n < 4) too_few(4, "a guide point, then on-curve points whose last repeats the first");
            must_repeat(n - 1, 1);
            for (std::size_t k = 1; k + 1 < n; ++k) out.push_back(quadratic_profile_segment(q[k - 1], q[k], q[k + 1]));
            break;
        case ProfileSpline::cubic:
            if (n < 5) too_few(5, "a control point, on-curve points whose last repeats the first, a control point");
            must_repeat(n - 2, 1);
            for (std::size_t k = 1; k + 2 < n; ++k)
                out.push_back(cubic_profile_segment(q[k - 1], q[k], q[k + 1], q[k + 2]));
            break;
        case ProfileSpline::bezier:
            if (n < 4 || n % 4 != 0)
                throw std::invalid_argument(which + " needs groups of 4 points (start, two controls, end), got " +
                                            std::to_string(n));
            for (std::size_t g = 4; g < n; g += 4) must_repeat(g, g - 1);
            must_repeat(n - 1, 0);
            for (std::size_t g = 0; g < n; g += 4) out.push_back({{q[g], q[g + 1], q[g + 2], q[g + 3]}});
            break;
    }
    return out;
}

float round_down(double x) { return std::nextafter(static_cast<float>(x), -std::numeric_limits<float>::infinity()); }
float round_up(double x) { return std::nextafter(static_cast<float>(x), std::numeric_limits<float>::infinity()); }

// The even-odd rule at (x, z) over the stored (float) segments, with the kernel's root finder.
bool profile_contains(const std::vector<SplinePrismSoA::Segment>& segments, double x, double z) {
    bool odd = false;
    for (const auto& seg : segments) {
        double px[4], pz[4], f[4];
        for (int k = 0; k < 4; ++k) px[k] = seg.x[k], pz[k] = seg.z[k], f[k] = pz[k] - z;
        const UnitCubicRoots<double> roots = unit_cubic_roots<double>(f, true);
        for (int j = 0; j < 3; ++j)
            if (roots.found[j] && bezier_point<double>(px, pz, roots.s[j]).x > x) odd = !odd;
    }
    return odd;
}

}  // namespace

SplinePrismSoA::Row make_spline_prism(const std::vector<std::vector<Point>>& loops, ProfileSpline spline, ProfileSweep sweep,
                                      double y_lo, double y_hi, const Affine3& object_to_world) {
    if (!object_to_world.invertible()) throw std::invalid_argument("transform is singular or not finite");
    if (!(std::isfinite(y_lo) && std::isfinite(y_hi) && y_lo < y_hi))
        throw std::invalid_argument("a prism needs finite heights with y_lo < y_hi");
    if (sweep == ProfileSweep::conic && !(y_lo >= 0))
        throw std::invalid_argument("a conic prism needs 0 <= y_lo (the apex is at y = 0)");
    if (loops.empty()) throw std::invalid_argument("a prism profile needs at least one loop");
    double extent = 0;
    for (const auto& loop : loops)
        for (const auto& [x, z] : loop) {
            if (!(std::isfinite(x) && std::isfinite(z))) throw std::invalid_argument("prism profile points must be finite");
            extent = std::max({extent, std::fabs(x), std::fabs(z)});
        }
    const double tolerance = 1e-9 * extent;
    const auto close = [&](const Point& a, const Point& b) {
        return std::fabs(a.first - b.first) <= tolerance && std::fabs(a.second - b.second) <= tolerance;
    };
    SplinePrismSoA::Row row;
    std::vector<std::size_t> loop_sizes;
    for (std::size_t l = 0; l < loops.size(); ++l) {
        const std::vector<Bezier> segs = loop_segments(loops[l], spline, l, close);
        loop_sizes.push_back(segs.size());
        for (const Bezier& b : segs) {
            SplinePrismSoA::Segment s{};
            for (int k = 0; k < 4; ++k) s.x[k] = static_cast<float>(b.p[k].first), s.z[k] = static_cast<float>(b.p[k].second);
            if (!std::isfinite(s.x[1]) || !std::isfinite(s.x[2]) || !std::isfinite(s.z[1]) || !std::isfinite(s.z[2]))
                throw std::invalid_argument("a prism segment's control points overflow the float range");
            s.side = 1;
            row.segments.push_back(s);
        }
    }
    // The first loop must enclose an area (shoelace over 32 points per segment).
    {
        double area2 = 0;
        Point prev{row.segments[0].x[0], row.segments[0].z[0]};
        for (std::size_t e = 0; e < loop_sizes[0]; ++e) {
            double px[4], pz[4];
            for (int k = 0; k < 4; ++k) px[k] = row.segments[e].x[k], pz[k] = row.segments[e].z[k];
            for (int j = 1; j <= 32; ++j) {
                const CurvePoint<double> c = bezier_point<double>(px, pz, j / 32.0);
                area2 += prev.first * c.z - c.x * prev.second;
                prev = {c.x, c.z};
            }
        }
        if (!(std::fabs(area2) > 1e-12 * extent * extent))
            throw std::invalid_argument("the prism profile's first loop encloses no area");
    }
    // Outward sides: the point just off the midpoint on the (z', -x') side is outside.
    const double probe = 1e-6 * std::max(extent, 1e-30);
    for (auto& seg : row.segments) {
        double px[4], pz[4];
        for (int k = 0; k < 4; ++k) px[k] = seg.x[k], pz[k] = seg.z[k];
        const CurvePoint<double> c = bezier_point<double>(px, pz, 0.5);
        double tx = c.tx, tz = c.tz;
        if (tx == 0 && tz == 0) tx = px[3] - px[0], tz = pz[3] - pz[0];
        const double len = std::hypot(tx, tz);
        if (!(len > 0)) continue;  // a point-like segment: never hit
        if (profile_contains(row.segments, c.x + tz / len * probe, c.z - tx / len * probe)) seg.side = -1;
    }
    // The rectangle: the control points' (the curve lies in their hull), scaled for a conic sweep.
    float lo_x = std::numeric_limits<float>::infinity(), lo_z = lo_x, hi_x = -lo_x, hi_z = -lo_x;
    for (const auto& seg : row.segments)
        for (int k = 0; k < 4; ++k)
            lo_x = std::min(lo_x, seg.x[k]), hi_x = std::max(hi_x, seg.x[k]), lo_z = std::min(lo_z, seg.z[k]),
            hi_z = std::max(hi_z, seg.z[k]);
    double box_lo_x = lo_x, box_hi_x = hi_x, box_lo_z = lo_z, box_hi_z = hi_z;
    if (sweep == ProfileSweep::conic) {
        box_lo_x = std::min(lo_x * y_lo, lo_x * y_hi), box_hi_x = std::max(hi_x * y_lo, hi_x * y_hi);
        box_lo_z = std::min(lo_z * y_lo, lo_z * y_hi), box_hi_z = std::max(hi_z * y_lo, hi_z * y_hi);
        row.rect_lo_x = round_down(box_lo_x), row.rect_hi_x = round_up(box_hi_x);
        row.rect_lo_z = round_down(box_lo_z), row.rect_hi_z = round_up(box_hi_z);
    } else {
        row.rect_lo_x = lo_x, row.rect_hi_x = hi_x, row.rect_lo_z = lo_z, row.rect_hi_z = hi_z;
    }
    row.conic = sweep == ProfileSweep::conic;
    row.y_lo = static_cast<float>(y_lo), row.y_hi = static_cast<float>(y_hi);
    const Vec3<double> center = object_to_world.translation();
    row.center = {static_cast<float>(center.x), static_cast<float>(center.y), static_cast<float>(center.z)};
    const Affine3 l = inverse_linear_part(object_to_world);
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) row.rows[static_cast<std::size_t>(3 * r + k)] = static_cast<float>(l.m[r][k]);
    row.bounds = placed_box_bounds(object_to_world, {box_lo_x, y_lo, box_lo_z}, {box_hi_x, y_hi, box_hi_z});
    return row;
}

}  // namespace lanecast
