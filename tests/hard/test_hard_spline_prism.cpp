// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_spline_prism.cpp — curved prisms at their joints (src/geometry/spline_prism.hpp):
// rays through, along and over the points where two profile segments meet.
//
// A joint is where one segment's cubic ends (s = 1) and the next one's begins (s = 0). A
// per-segment solver that accepts roots on the closed [0, 1] of each counts a line through the
// joint twice, and one that accepts the open (0, 1) counts it never: either way the even-odd
// rule flips there, and a cap point on that line is classified wrongly; and a root found just
// outside [0, 1] by rounding leaks a wall ray through the joint. The kernel reads the side of f at
// both ends from the shared control point (the same float for both segments), so a crossing at a
// joint counts exactly once. The cases:
//  (a) rays from inside the solid aimed exactly at every joint (float coordinates) leave it there:
//      none leaks, t within 1e-5 of the joint's distance (linear and conic sweeps);
//  (b) rays along the tangent at the star's tips, moved inward by 1e-2 .. 1e-4 of the size, cross
//      the wall (two roots straddling the joint); moved outward, they miss;
//  (c) vertical rays onto the top cap at points level with a joint (the cap's line through the
//      joint itself) hit exactly where a polygon oracle (the curves cut into 4,096 chords each,
//      half-open crossing rule) says the point is inside; the closed-interval count, computed here
//      on the same curves, gets some of them wrong (the case's teeth).
// In simd::floatv packets, as the renderer runs them.
#include "src/geometry/registry.hpp"
#include "tests/hard/hard_common.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <utility>
#include <vector>

using namespace lanecast;
using namespace lanecast::hard;

namespace {

constexpr std::int32_t kKind = kind_id<SplinePrismKind>;
using Loop = std::vector<std::pair<double, double>>;

// A five-pointed star as POV-Ray's cubic_spline lists it (smooth, tips at radius 1, notches 0.5).
Loop cubic_star() {
    Loop p;
    for (int k = 0; k < 10; ++k) {
        const double r = k % 2 == 0 ? 1.0 : 0.5, a = 0.3 + 3.141592653589793 * k / 5;
        p.push_back({r * std::cos(a), r * std::sin(a)});
    }
    Loop l{p.back()};
    l.insert(l.end(), p.begin(), p.end());
    l.push_back(p[0]);
    l.push_back(p[1]);
    return l;
}

double trace_t(const SplinePrismSoA& s, const Vec3<float>& o, const Vec3<float>& d) {
    const RayPacket<V> ray{{V(o.x), V(o.y), V(o.z)}, {V(d.x), V(d.y), V(d.z)}, V(0.0f), V(1e30f)};
    HitPacket<V> h = no_hit(ray);
    SplinePrismKind::intersect(s, 0, kKind, ray, h);
    REQUIRE(simd::all(simd::mask_eq(hit_lanes(h), SplinePrismKind::occluded(s, 0, ray))));
    return simd::all(hit_lanes(h)) ? double(simd::get(h.t, 0)) : -1.0;
}

CurvePoint<double> point_of(const SplinePrismSoA& s, std::size_t e, double t) {
    const double px[4] = {s.seg_x0[e], s.seg_x1[e], s.seg_x2[e], s.seg_x3[e]};
    const double pz[4] = {s.seg_z0[e], s.seg_z1[e], s.seg_z2[e], s.seg_z3[e]};
    return bezier_point<double>(px, pz, t);
}

}  // namespace

TEST_CASE("T-SP1: rays through, along and over a curved prism's joints") {
    const SplinePrismSoA linear = spline_prism_table(
        {make_spline_prism({cubic_star()}, ProfileSpline::cubic, ProfileSweep::linear, 0, 1, Affine3::identity())}, {0});
    const SplinePrismSoA conic = spline_prism_table(
        {make_spline_prism({cubic_star()}, ProfileSpline::cubic, ProfileSweep::conic, 0.5, 1.5, Affine3::identity())}, {0});
    const std::size_t joints = linear.seg_side.size();
    REQUIRE(joints == 10);

    // (a) From inside, at each joint exactly.
    int leaks = 0, far = 0, rays = 0;
    for (const bool is_conic : {false, true}) {
        const SplinePrismSoA& s = is_conic ? conic : linear;
        for (std::size_t e = 0; e < joints; ++e)
            for (int k = 0; k < 64; ++k) {
                const float y = is_conic ? 0.55f + 0.9f * float(k) / 64 : 0.05f + 0.9f * float(k) / 64;
                const float scale = is_conic ? y : 1.0f;
                const Vec3<float> joint{s.seg_x0[e] * scale, y, s.seg_z0[e] * scale};
                // Origins about the centre at other heights, so the rays cross the joint obliquely.
                const Vec3<float> o{0.01f * float(k % 7) - 0.03f, is_conic ? 1.0f : 0.5f, 0.01f * float(k % 5) - 0.02f};
                const Vec3<float> d = joint - o;
                const double t = trace_t(s, o, d);
                ++rays;
                leaks += t < 0;
                far += t >= 0 && std::fabs(t - 1.0) > 1e-5;
            }
    }
    MESSAGE("(a) " << rays << " rays, " << leaks << " leaks, " << far << " off the joint");
    CHECK(leaks == 0);
    CHECK(far == 0);

    // (b) Along the tangent at each tip (every other joint), moved in and out.
    int wrong_in = 0, wrong_out = 0;
    for (std::size_t e = 0; e < joints; e += 2) {
        const CurvePoint<double> c = point_of(linear, e, 0.0);
        const double len = std::hypot(c.tx, c.tz);
        const double tx = c.tx / len, tz = c.tz / len;
        const double nx = tz * linear.seg_side[e], nz = -tx * linear.seg_side[e];  // outward
        for (double delta : {1e-2, 1e-3, 1e-4})
            for (double sign : {-1.0, 1.0}) {
                const double px = c.x + sign * delta * nx, pz = c.z + sign * delta * nz;
                const Vec3<float> o{float(px - 3 * tx), 0.5f, float(pz - 3 * tz)};
                const Vec3<float> d{float(tx), 0.0f, float(tz)};
                const bool hit = trace_t(linear, o, d) >= 0;
                (sign < 0 ? wrong_in : wrong_out) += sign < 0 ? !hit : hit;
            }
    }
    MESSAGE("(b) inward misses " << wrong_in << ", outward hits " << wrong_out);
    CHECK(wrong_in == 0);
    CHECK(wrong_out == 0);

    // (c) Onto the top cap, level with each joint.
    std::vector<std::pair<double, double>> polygon;  // 4,096 chords per segment, joints exact
    for (std::size_t e = 0; e < joints; ++e)
        for (int j = 0; j < 4096; ++j) {
            const CurvePoint<double> c = point_of(linear, e, j / 4096.0);
            polygon.push_back({c.x, c.z});
        }
    const auto oracle = [&](double x, double z, double& distance) {
        bool odd = false;
        distance = 1e300;
        for (std::size_t k = 0; k < polygon.size(); ++k) {
            const auto [x0, z0] = polygon[k];
            const auto [x1, z1] = polygon[(k + 1) % polygon.size()];
            if (((z0 > z) != (z1 > z)) && x < x0 + (z - z0) * (x1 - x0) / (z1 - z0)) odd = !odd;
            const double ex = x1 - x0, ez = z1 - z0, l2 = ex * ex + ez * ez;
            const double u = l2 > 0 ? std::clamp(((x - x0) * ex + (z - z0) * ez) / l2, 0.0, 1.0) : 0.0;
            distance = std::min(distance, std::hypot(x - x0 - u * ex, z - z0 - u * ez));
        }
        return odd;
    };
    // The closed-interval count: roots of z(s) = z on [0, 1] of each segment, both ends included
    // (exact at the ends, bisection inside), with x(s) > x.
    const auto naive = [&](double x, double z) {
        int crossings = 0;
        for (std::size_t e = 0; e < joints; ++e) {
            double grid[65];
            for (int j = 0; j <= 64; ++j) grid[j] = point_of(linear, e, j / 64.0).z - z;
            grid[0] = linear.seg_z0[e] - z, grid[64] = linear.seg_z3[e] - z;
            for (int j = 0; j <= 64; ++j) {
                double s;
                if (grid[j] == 0) {
                    if (j > 0 && grid[j - 1] == 0) continue;
                    s = j / 64.0;
                } else if (j < 64 && grid[j + 1] != 0 && (grid[j] > 0) != (grid[j + 1] > 0)) {
                    double lo = j / 64.0, hi = (j + 1) / 64.0;
                    for (int it = 0; it < 60; ++it) {
                        const double mid = 0.5 * (lo + hi);
                        ((point_of(linear, e, mid).z - z > 0) == (grid[j] > 0) ? lo : hi) = mid;
                    }
                    s = 0.5 * (lo + hi);
                } else {
                    continue;
                }
                crossings += point_of(linear, e, s).x > x;
            }
        }
        return (crossings & 1) != 0;
    };
    int cap_wrong = 0, naive_wrong = 0, cap_rays = 0;
    for (std::size_t e = 0; e < joints; ++e)
        for (int k = -40; k <= 40; ++k) {
            if (k == 0) continue;
            const float x = linear.seg_x0[e] + 0.005f * float(k), z = linear.seg_z0[e];
            double distance;
            const bool inside = oracle(x, z, distance);
            if (distance < 1e-4) continue;
            ++cap_rays;
            const double t = trace_t(linear, {x, 3.0f, z}, {0.0f, -1.0f, 0.0f});
            cap_wrong += inside ? !(t == 2.0) : t >= 0;
            naive_wrong += naive(x, z) != inside;
        }
    MESSAGE("(c) " << cap_rays << " cap rays, " << cap_wrong << " wrong; closed-interval count: " << naive_wrong << " wrong");
    CHECK(cap_rays > 600);
    CHECK(cap_wrong == 0);
    CHECK(naive_wrong > 0);
}
