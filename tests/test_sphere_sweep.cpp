// SPDX-License-Identifier: Apache-2.0
// tests/test_sphere_sweep.cpp — sphere sweeps (src/geometry/sphere_sweep.hpp): a two-sphere linear
// sweep against the analytic capsule (distances and normals), straight Catmull-Rom and B-spline
// paths against the linear sweep, curved cubic paths against the union of 6,000 spheres along
// them from outside and from inside (the exit of a ray that starts in the sweep, across joints),
// SIMD equals scalar bit for bit with the hit contract, and construction errors.
#include "src/geometry/registry.hpp"
#include "tests/oracle.hpp"
#include "tests/sphere_sweep_oracle.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

using namespace lanecast;
using namespace lanecast::test;

namespace {

using Spheres = std::vector<std::array<double, 4>>;
constexpr std::int32_t kKind = kind_id<SphereSweepKind>;

SphereSweepSoA table_of_one(const Spheres& s, SweepSpline spline, const Affine3& m = Affine3::identity()) {
    return sphere_sweep_table({make_sphere_sweep(s, spline, m)}, {0});
}

HitPacket<float> trace_one(const SphereSweepSoA& s, Vec3<double> o, Vec3<double> d, double t_min = 0) {
    const RayPacket<float> ray{{float(o.x), float(o.y), float(o.z)}, {float(d.x), float(d.y), float(d.z)}, float(t_min), 1e30f};
    HitPacket<float> h = no_hit(ray);
    SphereSweepKind::intersect(s, 0, kKind, ray, h);
    CHECK(simd::all(simd::mask_eq(hit_lanes(h), SphereSweepKind::occluded(s, 0, ray))));
    return h;
}

Vec3<double> normal_at(const SphereSweepSoA& s, const HitPacket<float>& h, Vec3<double> o, Vec3<double> d) {
    const Vec3<double> p = o + d * double(h.t);
    const Vec3<float> n = SphereSweepKind::normal(s, 0, Vec3<float>{float(p.x), float(p.y), float(p.z)}, h.u, h.v);
    return {n.x, n.y, n.z};
}

// A wavy Catmull-Rom / B-spline path with varying radius.
Spheres wavy_path() {
    Spheres p;
    for (int k = 0; k < 8; ++k) {
        const double a = 0.9 * k;
        p.push_back({1.2 * std::cos(a), 0.35 * k - 1.2, 1.2 * std::sin(a), 0.18 + 0.12 * std::sin(1.7 * k)});
    }
    return p;
}

}  // namespace

TEST_CASE("sphere sweep: two spheres of one radius are a capsule") {
    const SphereSweepSoA s = table_of_one({{-1, 0, 0, 0.5}, {1, 0, 0, 0.5}}, SweepSpline::linear);
    // Into the side: y = 0.5 at x = 0.3.
    HitPacket<float> h = trace_one(s, {0.3, 5, 0}, {0, -1, 0});
    REQUIRE(hit_lanes(h));
    CHECK(h.t == doctest::Approx(4.5).epsilon(1e-6));
    Vec3<double> n = normal_at(s, h, {0.3, 5, 0}, {0, -1, 0});
    CHECK(n.y == doctest::Approx(1).epsilon(1e-5));
    // Into the end cap along the axis: x = -1.5.
    h = trace_one(s, {-5, 0, 0}, {1, 0, 0});
    REQUIRE(hit_lanes(h));
    CHECK(h.t == doctest::Approx(3.5).epsilon(1e-6));
    n = normal_at(s, h, {-5, 0, 0}, {1, 0, 0});
    CHECK(n.x == doctest::Approx(-1).epsilon(1e-5));
    // A tilted ray onto the end sphere: against the analytic sphere.
    {
        const Vec3<double> o{2.5, 1.5, 0.7}, d = normalize(Vec3<double>{-1, -0.9, -0.5});
        h = trace_one(s, o, d);
        REQUIRE(hit_lanes(h));
        const double qd = dot(Vec3<double>{1 - o.x, -o.y, -o.z}, d);
        const double g = dot(Vec3<double>{1 - o.x, -o.y, -o.z}, Vec3<double>{1 - o.x, -o.y, -o.z}) - 0.25;
        CHECK(h.t == doctest::Approx(qd - std::sqrt(qd * qd - g)).epsilon(1e-6));
    }
    // Square to the path off its middle line (the envelope's ends are a double root there).
    h = trace_one(s, {0.3, 5, 0.2}, {0, -1, 0});
    REQUIRE(hit_lanes(h));
    CHECK(h.t == doctest::Approx(5 - std::sqrt(0.25 - 0.04)).epsilon(1e-6));
    // Misses: beside the capsule and past its end.
    CHECK_FALSE(hit_lanes(trace_one(s, {0, 5, 0.51}, {0, -1, 0})));
    CHECK_FALSE(hit_lanes(trace_one(s, {1.51, 5, 0}, {0, -1, 0})));
    // From inside, along the axis: the far cap.
    h = trace_one(s, {0, 0, 0}, {1, 0, 0});
    REQUIRE(hit_lanes(h));
    CHECK(h.t == doctest::Approx(1.5).epsilon(1e-6));
    CHECK(normal_at(s, h, {0, 0, 0}, {1, 0, 0}).x == doctest::Approx(1).epsilon(1e-5));
}

TEST_CASE("sphere sweep: rays square to a skew capsule hit its side at the exact t") {
    // Square to the path the envelope's ends are a double root of its equation (B = c' . d = 0),
    // which rounding may lift off zero: the capsule is skew, so B is a rounding error, not 0.
    const Vec3<double> a{-1, -0.5, 0.3}, b{1.2, 0.7, -0.4};
    const SphereSweepSoA s = table_of_one({{a.x, a.y, a.z, 0.5}, {b.x, b.y, b.z, 0.5}}, SweepSpline::linear);
    const Vec3<double> axis = normalize(b - a);
    Rng rng(3);
    int wrong = 0;
    for (int k = 0; k < 500; ++k) {
        const Vec3<double> d = normalize(cross(axis, normalize(Vec3<double>{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)})));
        const Vec3<double> side = cross(axis, d);  // square to both
        const double off = rng.uniform(-0.45, 0.45);
        const Vec3<double> o = a + (b - a) * double(rng.uniform(0.1, 0.9)) + side * off - d * 5.0;
        const HitPacket<float> h = trace_one(s, o, d);
        wrong += !hit_lanes(h) || std::fabs(h.t - (5 - std::sqrt(0.25 - off * off))) > 2e-5;
    }
    CHECK(wrong == 0);
}

TEST_CASE("sphere sweep: straight spline paths equal the linear sweep") {
    // Evenly spaced collinear spheres of one radius: both cubic bases move the centre uniformly.
    const Spheres p{{-3, 0, 0, 0.4}, {-1, 0, 0, 0.4}, {1, 0, 0, 0.4}, {3, 0, 0, 0.4}};
    const SphereSweepSoA lin = table_of_one({{-1, 0, 0, 0.4}, {1, 0, 0, 0.4}}, SweepSpline::linear);
    const SphereSweepSoA cr = table_of_one(p, SweepSpline::cubic);
    // B-spline of the same four: from (p0 + 4 p1 + p2) / 6 = -1 to 1 as well.
    const SphereSweepSoA bs = table_of_one(p, SweepSpline::b_spline);
    Rng rng(5);
    int hits = 0;
    for (int k = 0; k < 2000; ++k) {
        const Vec3<double> o{rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(2, 4)};
        const Vec3<double> target{rng.uniform(-1.6, 1.6), rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6)};
        const Vec3<double> d = normalize(target - o);
        const HitPacket<float> a = trace_one(lin, o, d), b = trace_one(cr, o, d), c = trace_one(bs, o, d);
        REQUIRE(hit_lanes(a) == hit_lanes(b));
        REQUIRE(hit_lanes(a) == hit_lanes(c));
        if (!hit_lanes(a)) continue;
        ++hits;
        CHECK(std::fabs(a.t - b.t) < 2e-5);
        CHECK(std::fabs(a.t - c.t) < 2e-5);
    }
    CHECK(hits > 1000);
}

TEST_CASE("sphere sweep: curved paths equal the union of their spheres, from outside and inside") {
    for (const SweepSpline spline : {SweepSpline::cubic, SweepSpline::b_spline, SweepSpline::linear}) {
        INFO("spline " << int(spline));
        const SphereSweepSoA s = table_of_one(wavy_path(), spline);
        const std::vector<std::array<double, 4>> balls = dense_spheres(s, 6000 / int(s.seg_bound.size()));
        Rng rng(11 + int(spline));
        int hits = 0, inside = 0, wrong = 0;
        for (int k = 0; k < 1500; ++k) {
            // Outside rays at points near the path; inside rays from a point on it (across joints).
            const bool from_inside = k % 3 == 0;
            const std::array<double, 4> at = sphere_at(s, std::size_t(rng.uniform(0, double(s.seg_bound.size()) - 1e-9)),
                                                       rng.coin() ? 1.0 : rng.uniform(0, 1));
            const Vec3<double> c{at[0], at[1], at[2]};
            Vec3<double> o, d;
            if (from_inside) {
                o = c;
                d = normalize(Vec3<double>{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
            } else {
                const Vec3<double> target = c + Vec3<double>{rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4)};
                o = target + normalize(Vec3<double>{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}) * 6.0;
                d = normalize(target - o);
            }
            // Rays as the kernel sees them (float).
            o = {double(float(o.x)), double(float(o.y)), double(float(o.z))};
            d = {double(float(d.x)), double(float(d.y)), double(float(d.z))};
            const HitPacket<float> h = trace_one(s, o, d);
            const bool got = hit_lanes(h);
            if (!matches_union(balls, o, d, got ? double(h.t) : kSweepMiss, 2e-5, 1e-4)) {
                ++wrong;
                if (wrong <= 5)
                    MESSAGE("ray " << k << std::string(from_inside ? " inside" : "") << ": t " << (got ? h.t : -1) << " expected "
                                   << union_first_boundary(balls, o, d, 0, 0));
            }
            if (got) {
                ++hits, inside += from_inside;
                const Vec3<double> n = normal_at(s, h, o, d);
                CHECK(std::fabs(dot(n, n) - 1) < 1e-5);
            }
        }
        CHECK(wrong == 0);
        CHECK(hits > 900);
        CHECK(inside > 450);
    }
}

TEST_CASE("sphere sweep: SIMD equals scalar float bit for bit, and the hit contract holds") {
    const Affine3 m = then(then(Affine3::scale({1.2, 0.7, 0.9}), Affine3::rotate({1, 2, 0.5}, 40)),
                           Affine3::translate({0.3, -0.2, 1}));
    for (const SweepSpline spline : {SweepSpline::linear, SweepSpline::cubic, SweepSpline::b_spline}) {
        INFO("spline " << int(spline));
        const SphereSweepSoA s = table_of_one(wavy_path(), spline, m);
        const RayTarget target{Vec3<float>{0.3f, -0.2f, 1.0f}, 2.5f, [&](Rng& rng) {
                                   const std::array<double, 4> b =
                                       sphere_at(s, std::size_t(rng.uniform(0, double(s.seg_bound.size()) - 1e-9)),
                                                 rng.coin() ? 0.0 : rng.uniform(0, 1));
                                   const Vec3<double> dir = normalize(Vec3<double>{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
                                   const Vec3<double> w = m.point(Vec3<double>{b[0], b[1], b[2]} + dir * std::fabs(b[3]));
                                   return Vec3<float>{float(w.x), float(w.y), float(w.z)};
                               }};
        const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { SphereSweepKind::intersect(s, 0, kKind, ray, hit); };
        const auto occluded = [&](const auto& ray, std::size_t) { return SphereSweepKind::occluded(s, 0, ray); };
        check_packets_match_scalar(target, {91ull}, kKind, kernel, occluded, 10000);
    }
}

TEST_CASE("make_sphere_sweep: rejects bad sweeps, with the rule broken") {
    const auto fails = [](const Spheres& p, SweepSpline spline, const char* what) {
        try {
            make_sphere_sweep(p, spline, Affine3::identity());
            FAIL("accepted: " << what);
        } catch (const std::invalid_argument& e) {
            CHECK_MESSAGE(std::string(e.what()).find(what) != std::string::npos, e.what());
        }
    };
    fails({{0, 0, 0, 1}}, SweepSpline::linear, "at least 2 spheres");
    fails({{0, 0, 0, 1}, {1, 0, 0, 1}, {2, 0, 0, 1}}, SweepSpline::cubic, "at least 4 spheres");
    fails({{0, 0, 0, 1}, {1, 0, 0, 1}, {2, 0, 0, 1}}, SweepSpline::b_spline, "at least 4 spheres");
    fails({{0, 0, 0, 1}, {1, 0, 0, 0}}, SweepSpline::linear, "radius must be > 0");
    fails({{0, 0, 0, 1}, {1, NAN, 0, 1}}, SweepSpline::linear, "finite");
    CHECK_THROWS_AS(make_sphere_sweep({{0, 0, 0, 1}, {1, 0, 0, 1}}, SweepSpline::linear, Affine3::scale({1, 0, 1})),
                    std::invalid_argument);
    // The bounds hold every sphere.
    const SphereSweepSoA::Row r = make_sphere_sweep({{0, 0, 0, 1}, {3, 0, 0, 2}}, SweepSpline::linear, Affine3::identity());
    CHECK(r.bounds.lo.x <= -1);
    CHECK(r.bounds.hi.x >= 5);
    CHECK(r.bounds.hi.y >= 2);
}
