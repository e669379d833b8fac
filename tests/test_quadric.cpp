// SPDX-License-Identifier: Apache-2.0
// tests/test_quadric.cpp — general quadric kernel: known answers for every named surface, the
// degenerate cases of docs/testing.md T-Q1 (a -> 0, a == 0, asymptote-parallel rays, double roots),
// clip boxes, construction (transform folding, errors), and the bitwise SIMD == scalar contract.
#include "src/geometry/quadric.hpp"
#include "tests/lane_types.hpp"

#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace lanecast;

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

struct Probe {
    bool hit = false;
    double t = 0;
    Vec3<double> n{0, 0, 0};
};

// The kernel for one ray (broadcast to every lane of V) against one built quadric; lane 0 is read.
template <class V>
Probe probe(const QuadricPrimitive& q, const Vec3<float>& o, const Vec3<float>& d, float t_min = 0.0f,
            float t_max = kInf) {
    using S = simd::scalar_t<V>;
    const auto f = [&](double x) { return V(S(static_cast<float>(x))); };
    const QuadricCoeffs<V> k{f(q.form[0]), f(q.form[1]), f(q.form[2]), f(q.form[3]), f(q.form[4]),
                             f(q.form[5]), f(q.form[6]), f(q.form[7]), f(q.form[8]), f(q.form[9])};
    ClipBox<V> clip{};
    for (std::size_t i = 0; i < 12; ++i) clip.m[i] = f(q.clip[i]);
    const Vec3<V> c{f(q.center.x), f(q.center.y), f(q.center.z)};
    const RayPacket<V> ray{Vec3<V>(V(S(o.x)), V(S(o.y)), V(S(o.z))), Vec3<V>(V(S(d.x)), V(S(d.y)), V(S(d.z))),
                           V(S(t_min)), V(S(t_max))};
    HitPacket<V> h = no_hit(ray);
    if (q.clipped)
        intersect_quadric<true>(ray, c, k, &clip, simd::index_of<V>(0), 3, h);
    else
        intersect_quadric<false>(ray, c, k, static_cast<ClipBox<V>*>(nullptr), simd::index_of<V>(0), 3, h);
    Probe p;
    p.hit = (simd::bits(hit_lanes(h)) & 1u) != 0;
    p.t = double(simd::get(h.t, 0));
    const Vec3<V> n = quadric_normal(k, point_at(ray.org - c, ray.dir, h.t));
    p.n = {double(simd::get(n.x, 0)), double(simd::get(n.y, 0)), double(simd::get(n.z, 0))};
    return p;
}

QuadricPrimitive named(QuadricShape s, Vec3<double> radii, const Affine3& m = Affine3::identity(),
                       QuadricClip clip = {}) {
    return make_quadric(s, radii, {}, m, clip);
}

void check_normal(const Vec3<double>& n, Vec3<double> expect, double tol) {
    expect = expect * (1.0 / std::sqrt(dot(expect, expect)));
    CHECK(std::fabs(n.x - expect.x) <= tol);
    CHECK(std::fabs(n.y - expect.y) <= tol);
    CHECK(std::fabs(n.z - expect.z) <= tol);
}

}  // namespace

TEST_CASE_TEMPLATE("intersect_quadric: known answers for every named surface", V, LANECAST_TEST_LANE_TYPES) {
    const double tol = std::is_same_v<simd::scalar_t<V>, double> ? 1e-6 : 2e-5;
    const double s2 = std::sqrt(2.0);
    struct Case {
        const char* name;
        QuadricPrimitive q;
        Vec3<float> o, d;
        double t;
        Vec3<double> n;
    };
    const Case cases[] = {
        {"ellipsoid", named(QuadricShape::ellipsoid, {2, 1, 0.5}, Affine3::translate({1, 2, 3})), {1, 2, -10}, {0, 0, 1},
         12.5, {0, 0, -1}},
        {"ellipsoid side", named(QuadricShape::ellipsoid, {2, 1, 0.5}, Affine3::translate({1, 2, 3})), {10, 2, 3},
         {-1, 0, 0}, 7.0, {1, 0, 0}},
        {"cylinder", named(QuadricShape::cylinder, {1, 1, 2}), {-5, 7, 0}, {1, 0, 0}, 4.0, {-1, 0, 0}},
        {"cone", named(QuadricShape::cone, {1, 1, 1}), {-5, 2, 0}, {1, 0, 0}, 3.0, {-1, -1, 0}},
        {"paraboloid apex", named(QuadricShape::paraboloid, {1, 1, 1}), {0, -5, 0}, {0, 1, 0}, 5.0, {0, -1, 0}},
        {"paraboloid side", named(QuadricShape::paraboloid, {1, 1, 1}), {-5, 4, 0}, {1, 0, 0}, 3.0, {-4, -1, 0}},
        {"hyperbolic paraboloid", named(QuadricShape::hyperbolic_paraboloid, {1, 1, 1}), {2, 10, 1}, {0, -1, 0}, 7.0,
         {4, -1, -2}},
        {"hyperboloid one sheet", named(QuadricShape::hyperboloid, {1, 1, 1}), {-5, 1, 0}, {1, 0, 0}, 5.0 - s2,
         {-s2, -1, 0}},
        {"hyperboloid two sheets", named(QuadricShape::hyperboloid2, {1, 1, 1}), {0, 0, 0}, {0, 1, 0}, 1.0,
         {0, -1, 0}},
        {"raw sphere", make_quadric(QuadricShape::raw, {}, {1, 1, 1, 0, 0, 0, 0, 0, 0, -4}, Affine3::translate({0, 0, 5})),
         {0, 0, 0}, {0, 0, 1}, 3.0, {0, 0, -1}},
    };
    for (const Case& c : cases) {
        INFO(std::string(c.name));
        const Probe p = probe<V>(c.q, c.o, c.d);
        REQUIRE(p.hit);
        CHECK(std::fabs(p.t - c.t) <= tol * std::max(1.0, c.t));
        check_normal(p.n, c.n, tol);
    }
}

TEST_CASE_TEMPLATE("intersect_quadric: misses and ranges", V, LANECAST_TEST_LANE_TYPES) {
    const QuadricPrimitive cyl = named(QuadricShape::cylinder, {1, 1, 1});
    CHECK_FALSE(probe<V>(cyl, {-5, 0, 3}, {1, 0, 0}).hit);                 // passes beside the cylinder
    CHECK_FALSE(probe<V>(cyl, {-5, 0, 0}, {1, 0, 0}, 0.0f, 3.0f).hit);     // t_max before the surface
    const Probe inside = probe<V>(cyl, {-5, 0, 0}, {1, 0, 0}, 5.0f, kInf);  // starts on the axis: far side
    REQUIRE(inside.hit);
    CHECK(inside.t == doctest::Approx(6.0).epsilon(1e-6));
    const QuadricPrimitive two = named(QuadricShape::hyperboloid2, {1, 1, 1});
    CHECK_FALSE(probe<V>(two, {-5, 0, 0}, {1, 0, 0}).hit);  // between the sheets along x
}

// T-Q1: paraboloid x^2 + y^2 - z = 0, o = (0.3, 0, 10), d = normalize(eps, 0, -1).
TEST_CASE("solve_quadratic_stable: near-parallel rays keep the near root, the textbook formula does not") {
    const QuadricPrimitive q = make_quadric(QuadricShape::raw, {}, {1, 1, 0, 0, 0, 0, 0, 0, -1, 0}, Affine3::identity());
    QuadricCoeffs<float> kf{};
    QuadricCoeffs<double> kd{};
    float* pf = &kf.xx;
    double* pd = &kd.xx;
    for (std::size_t i = 0; i < 10; ++i) pf[i] = float(q.form[i]), pd[i] = double(pf[i]);
    int textbook_failures = 0;
    for (int e = 1; e <= 8; ++e) {
        const double eps = std::pow(10.0, -e);
        const Vec3<double> dd = normalize(Vec3<double>{eps, 0, -1});
        const Vec3<float> d{float(dd.x), float(dd.y), float(dd.z)};
        const Vec3<float> o{0.3f, 0.0f, 10.0f};
        INFO("eps = " << eps);
        const RayQuadratic<float> ef = quadric_ray_quadratic(kf, o, d);
        const RayQuadratic<double> ed =
            quadric_ray_quadratic(kd, Vec3<double>(o.x, o.y, o.z), Vec3<double>(d.x, d.y, d.z));
        const QuadraticRoots<float> rf = solve_quadratic_stable(ef);
        const QuadraticRoots<double> rd = solve_quadratic_stable(ed);
        REQUIRE(rf.near_ok);
        REQUIRE(rd.near_ok);
        // The positive root is the near root here (the far one is negative, behind the origin).
        const double ref = rd.t_near > 0 ? rd.t_near : rd.t_far;
        const double got = rf.t_near > 0 ? rf.t_near : rf.t_far;
        CHECK(std::fabs(got - ref) <= 1e-5 * std::fabs(ref));
        // Textbook (the accuracy knob quadric=textbook): (-b + sqrt(b^2 - a c)) / a, in float.
        const QuadraticRoots<float> tb = solve_quadratic<QuadricMethod::textbook>(ef);
        const float textbook = tb.t_near > 0 ? tb.t_near : tb.t_far;
        if (!(std::fabs(double(textbook) - ref) <= 1e-5 * std::fabs(ref))) ++textbook_failures;
        if (ef.a / (ef.b * ef.b) < 1e-6f) CHECK_FALSE(std::fabs(double(textbook) - ref) <= 1e-3 * std::fabs(ref));
    }
    CHECK(textbook_failures >= 3);
}

TEST_CASE_TEMPLATE("solve_quadratic_stable: a == 0 takes the linear path", V, LANECAST_TEST_LANE_TYPES) {
    // Paraboloid, ray exactly parallel to the axis: a = 0, one root t = -c / (2 b) = 9.91.
    const QuadricPrimitive q = make_quadric(QuadricShape::raw, {}, {1, 1, 0, 0, 0, 0, 0, 0, -1, 0}, Affine3::identity());
    const Probe p = probe<V>(q, {0.3f, 0.0f, 10.0f}, {0, 0, -1});
    REQUIRE(p.hit);
    CHECK(p.t == doctest::Approx(10.0 - 0.09).epsilon(1e-6));
    // Cylinder, rays parallel to the axis: a = b = 0 and no root, inside or outside; no NaN hit.
    const QuadricPrimitive cyl = named(QuadricShape::cylinder, {1, 1, 1});
    CHECK_FALSE(probe<V>(cyl, {0.5f, -3.0f, 0.0f}, {0, 1, 0}).hit);
    CHECK_FALSE(probe<V>(cyl, {3.0f, -3.0f, 0.0f}, {0, 1, 0}).hit);
    // Cone x^2 + z^2 = y^2, ray parallel to the asymptote (1, 1, 0): one root at s = 0.25 along x.
    const QuadricPrimitive cone = named(QuadricShape::cone, {1, 1, 1});
    const float h = float(1.0 / std::sqrt(2.0));
    const Probe pc = probe<V>(cone, {-0.5f, 0.0f, 0.0f}, {h, h, 0.0f});
    REQUIRE(pc.hit);
    CHECK(pc.t * double(h) == doctest::Approx(0.25).epsilon(1e-5));
}

TEST_CASE("solve_quadratic_stable: rays nearly parallel to a cone asymptote agree with the double oracle") {
    const QuadricPrimitive cone = named(QuadricShape::cone, {1, 1, 1});
    for (int e = 1; e <= 7; ++e) {
        const double eta = std::pow(10.0, -e);
        const Vec3<double> dd = normalize(Vec3<double>{1, 1 + eta, 0});
        const Vec3<float> d{float(dd.x), float(dd.y), float(dd.z)};
        INFO("eta = " << eta);
        const Probe pf = probe<float>(cone, {-0.5f, 0.0f, 0.0f}, d);
        const Probe pd = probe<double>(cone, {-0.5f, 0.0f, 0.0f}, d);
        REQUIRE(pd.hit);
        REQUIRE(pf.hit);
        CHECK(std::fabs(pf.t - pd.t) <= 1e-5 * pd.t);
    }
}

TEST_CASE_TEMPLATE("solve_quadratic_stable: a tangent ray gives the double root", V, LANECAST_TEST_LANE_TYPES) {
    using S = simd::scalar_t<V>;
    const RayPacket<V> ray{Vec3<V>(V(S(1)), V(S(0)), V(S(-5))), Vec3<V>(V(S(0)), V(S(0)), V(S(1))), V(S(0)), V(S(kInf))};
    const QuadricCoeffs<V> k{V(S(1)), V(S(0)), V(S(1)), V(S(0)), V(S(0)), V(S(0)), V(S(0)), V(S(0)), V(S(0)), V(S(-1))};
    const QuadraticRoots<V> r = solve_quadratic_stable(quadric_ray_quadratic(k, ray.org, ray.dir));
    CHECK(simd::all(r.near_ok && r.far_ok));
    CHECK(simd::get(r.t_near, 0) == S(5));
    CHECK(simd::get(r.t_far, 0) == S(5));
}

TEST_CASE_TEMPLATE("intersect_quadric: clip boxes keep only the surface inside", V, LANECAST_TEST_LANE_TYPES) {
    // Cylinder clipped to x in [0, 2], |y| <= 1, |z| <= 2: the near side (x = -1) is cut away.
    QuadricClip clip{true, {0, -1, -2}, {2, 1, 2}};
    const QuadricPrimitive cyl = named(QuadricShape::cylinder, {1, 1, 1}, Affine3::identity(), clip);
    const Probe far_side = probe<V>(cyl, {-5, 0, 0}, {1, 0, 0});
    REQUIRE(far_side.hit);
    CHECK(far_side.t == doctest::Approx(6.0).epsilon(1e-6));
    CHECK_FALSE(probe<V>(cyl, {-5, 1.5f, 0}, {1, 0, 0}).hit);  // above the clip box
    // The same clip box rotated with the object by 90 degrees about z: now y >= 0 is kept.
    const QuadricPrimitive rot = named(QuadricShape::cylinder, {1, 1, 1}, Affine3::rotate({0, 0, 1}, 90), clip);
    const Probe down = probe<V>(rot, {0, 5, 0}, {0, -1, 0});
    REQUIRE(down.hit);
    CHECK(down.t == doctest::Approx(4.0).epsilon(1e-5));
    CHECK_FALSE(probe<V>(rot, {0, -5, 0}, {0, 1, 0}, 0.0f, 5.5f).hit);  // y = -1 side is cut away
}

TEST_CASE("make_quadric: transformed surfaces stay on the transformed points (Q' = M^-T Q M^-1)") {
    std::mt19937 rng(20261212);
    INFO("seed 20261212");
    std::uniform_real_distribution<double> u(-1, 1);
    const Affine3 m = then(then(Affine3::scale({2, 0.5, 3}), Affine3::rotate({1, 2, 3}, 37)),
                           Affine3::translate({5, -2, 1}));
    for (QuadricShape s : {QuadricShape::ellipsoid, QuadricShape::cylinder, QuadricShape::cone, QuadricShape::paraboloid,
                           QuadricShape::hyperbolic_paraboloid, QuadricShape::hyperboloid, QuadricShape::hyperboloid2}) {
        const Vec3<double> radii{1.5, 0.7, 1.2};
        const QuadricForm obj = quadric_form(s, radii);
        const QuadricPrimitive w = named(s, radii, m);
        QuadricCoeffs<double> ko{}, kw{};
        std::memcpy(&ko, obj.data(), sizeof ko);
        std::memcpy(&kw, w.form.data(), sizeof kw);
        for (int i = 0; i < 200; ++i) {
            // A point on the object-space surface: project a random point along a random line.
            const Vec3<double> p{u(rng), u(rng), u(rng)}, d = normalize(Vec3<double>{u(rng), u(rng), u(rng)});
            const QuadraticRoots<double> r = solve_quadratic_stable(quadric_ray_quadratic(ko, p, d));
            if (!simd::any(r.near_ok)) continue;
            const Vec3<double> x = point_at(p, d, r.t_near);
            const Vec3<double> local = m.point(x) - w.center;
            const Vec3<double> g = quadric_gradient(kw, local);
            CHECK(std::fabs(quadric_value(kw, local)) <= 1e-9 * (1 + std::sqrt(dot(g, g)) * std::sqrt(dot(local, local))));
        }
    }
}

TEST_CASE("make_quadric: singular or non-finite transforms and bad input are rejected") {
    CHECK_THROWS_AS(named(QuadricShape::ellipsoid, {1, 1, 1}, Affine3::scale({1, 0, 1})), std::invalid_argument);
    CHECK_THROWS_AS(named(QuadricShape::ellipsoid, {1, 1, 1}, Affine3::translate({std::nan(""), 0, 0})),
                    std::invalid_argument);
    CHECK_THROWS_AS(named(QuadricShape::ellipsoid, {1, -1, 1}), std::invalid_argument);
    CHECK_THROWS_AS(make_quadric(QuadricShape::raw, {}, {}, Affine3::identity()), std::invalid_argument);
    CHECK_THROWS_AS(named(QuadricShape::cylinder, {1, 1, 1}, Affine3::identity(), {true, {0, 0, 0}, {0, 1, 1}}),
                    std::invalid_argument);
    CHECK_NOTHROW(named(QuadricShape::ellipsoid, {1, 1, 1}, Affine3::scale({1e-6, 1e-6, 1e-6})));
}

TEST_CASE("EllipsoidKind: ellipsoid bounds are tight and conservative") {
    const QuadricPrimitive e = named(QuadricShape::ellipsoid, {2, 1, 0.5}, Affine3::translate({1, 2, 3}));
    REQUIRE(e.closed);
    REQUIRE_FALSE(e.clipped);
    CHECK(e.bounds.lo.x <= -1.0f);
    CHECK(e.bounds.lo.x >= -1.01f);
    CHECK(e.bounds.hi.z >= 3.5f);
    CHECK(e.bounds.hi.z <= 3.51f);
}

// Bitwise SIMD == scalar float: 100,003 seeded rays (not a multiple of 8) against unclipped and
// clipped quadrics of every shape, closest hit and any hit, through the registered kinds.
TEST_CASE_TEMPLATE("intersect_quadric: SIMD lanes equal the scalar float kernel bit for bit", P, LANECAST_TEST_PACKET_TYPES) {
    const std::uint32_t seed = 4242;
    INFO("seed " << seed);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1, 1);
    const Affine3 m = then(Affine3::scale({1.5, 0.6, 1.1}), Affine3::rotate({0.3, 1, 0.2}, 25));
    QuadricSoA open;
    ClosedQuadricSoA closed;
    ClippedQuadricSoA clipped;
    const QuadricShape shapes[] = {QuadricShape::ellipsoid, QuadricShape::cylinder, QuadricShape::cone,
                                   QuadricShape::paraboloid, QuadricShape::hyperbolic_paraboloid,
                                   QuadricShape::hyperboloid, QuadricShape::hyperboloid2};
    open.resize(6);
    closed.resize(1);
    clipped.resize(7);
    std::size_t oi = 0, ci = 0;
    for (QuadricShape s : shapes) {
        const Affine3 mt = then(m, Affine3::translate({u(rng) * 2, u(rng) * 2, u(rng) * 2}));
        if (s != QuadricShape::ellipsoid) store_quadric(open, oi++, named(s, {0.8, 0.5, 1.1}, mt), 0);
        else store_closed_quadric(closed, 0, named(s, {0.8, 0.5, 1.1}, mt), 0);
        store_clipped_quadric(clipped, ci++, named(s, {0.8, 0.5, 1.1}, mt, {true, {-1, -1, -1}, {1, 1, 1}}), 0);
    }
    const std::size_t n = 100003;
    RaySoA rays;
    rays.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        Vec3<float> o{u(rng) * 6, u(rng) * 6, u(rng) * 6};
        Vec3<float> d{u(rng), u(rng), u(rng)};
        if (i % 17 == 0) d = {0, 1, 0};                        // parallel to the y axes
        if (i % 23 == 0) d = {float(1 / std::sqrt(2.0)), float(1 / std::sqrt(2.0)), 0};
        if (i % 5 == 0) d = d * 1e-3f;                         // unnormalised directions are allowed
        rays.set(i, o, d, (i % 7 == 0) ? 1.0f : 0.0f, (i % 11 == 0) ? 3.0f : kInf);
    }
    std::size_t mismatches = 0, hits = 0;
    for (std::size_t base = 0; base < rays.padded(); base += simd::width_v<P>) {
        const RayPacket<P> rp = load_rays<P>(rays, base);
        HitPacket<P> hv = no_hit(rp);
        simd::mask_t<P> occ_v = simd::mask_of<P>(false);
        for (std::size_t k = 0; k < open.count; ++k) {
            QuadricKind::intersect(open, k, 5, rp, hv);
            occ_v = occ_v || QuadricKind::occluded(open, k, rp);
        }
        for (std::size_t k = 0; k < clipped.count; ++k) {
            ClippedQuadricKind::intersect(clipped, k, 6, rp, hv);
            occ_v = occ_v || ClippedQuadricKind::occluded(clipped, k, rp);
        }
        EllipsoidKind::intersect(closed, 0, 7, rp, hv);
        occ_v = occ_v || EllipsoidKind::occluded(closed, 0, rp);
        const Vec3<P> pv = point_at(rp.org, rp.dir, hv.t);
        const Vec3<P> nv = QuadricKind::normal(open, hv.prim, pv, hv.u, hv.v);
        for (std::size_t l = 0; l < simd::width_v<P> && base + l < n; ++l) {
            const RayPacket<float> rs = load_rays<float>(rays, base + l);
            HitPacket<float> hs = no_hit(rs);
            bool occ_s = false;
            for (std::size_t k = 0; k < open.count; ++k) {
                QuadricKind::intersect(open, k, 5, rs, hs);
                occ_s = occ_s || QuadricKind::occluded(open, k, rs);
            }
            for (std::size_t k = 0; k < clipped.count; ++k) {
                ClippedQuadricKind::intersect(clipped, k, 6, rs, hs);
                occ_s = occ_s || ClippedQuadricKind::occluded(clipped, k, rs);
            }
            EllipsoidKind::intersect(closed, 0, 7, rs, hs);
            occ_s = occ_s || EllipsoidKind::occluded(closed, 0, rs);
            const Vec3<float> ps = point_at(rs.org, rs.dir, hs.t);
            const Vec3<float> ns = QuadricKind::normal(open, hs.prim, ps, hs.u, hs.v);
            const auto bits = [](float x) { return std::bit_cast<std::uint32_t>(x); };
            const bool same_normal = hs.kind != 5 || (bits(simd::get(nv.x, l)) == bits(ns.x) &&
                                                      bits(simd::get(nv.y, l)) == bits(ns.y) &&
                                                      bits(simd::get(nv.z, l)) == bits(ns.z));
            const bool same = bits(simd::get(hv.t, l)) == bits(hs.t) && simd::get(hv.prim, l) == hs.prim &&
                              simd::get(hv.kind, l) == hs.kind && (((simd::bits(occ_v) >> l) & 1u) != 0) == occ_s && same_normal;
            mismatches += same ? 0 : 1;
            hits += hs.kind != kMissKind ? 1 : 0;
        }
    }
    CHECK(mismatches == 0);
    CHECK(hits > n / 10);  // the sample really exercises hits
}

// quadric_first_root skips the far root q / a in packets where no lane needs it; a lane's answer
// must not depend on whether its packet took that path. Lanes 0-6 see the near root first (rays
// from outside); lane 7 starts inside the ellipsoid (packet A: the far root is needed) or outside
// too (packet B: no lane needs it). Every lane equals the scalar kernel bit for bit in both.
TEST_CASE_TEMPLATE("make_quadric: clip rows the surface implies are dropped, and dropping them changes no hit", P, LANECAST_TEST_PACKET_TYPES) {
    const Affine3 m = then(Affine3::rotate({0.4, 1, 0.3}, 35), Affine3::translate({0.2, -0.3, 0.5}));
    const QuadricClip box{true, {-1, -0.5, -1}, {1, 0.8, 1}};
    // The cylinder (radii 0.7 and 0.6 across its y axis) lies inside the box's x and z slabs:
    // one row (y) is left, the other two are stored as zeros.
    const QuadricPrimitive slab = named(QuadricShape::cylinder, {0.7, 1, 0.6}, m, box);
    CHECK(slab.clip_rows == 1);
    for (std::size_t k = 0; k < 4; ++k) CHECK(slab.clip_tested[k] == slab.clip[4 + k]);  // the y row
    for (std::size_t k = 4; k < 12; ++k) CHECK(slab.clip_tested[k] == 0.0);
    CHECK(named(QuadricShape::cone, {0.7, 1, 0.6}, m, box).clip_rows == 3);         // unbounded across its axis
    CHECK(named(QuadricShape::cylinder, {1.2, 1, 0.6}, m, box).clip_rows == 2);     // wider than the x slab
    CHECK(named(QuadricShape::ellipsoid, {0.7, 0.4, 0.6}, m, box).clip_rows == 1);  // inside every slab: a zero row
    // The same surface as a raw form keeps all three rows (no shape to reason from): the
    // reference the one-row kind must match bit for bit, since no surface point is near the
    // dropped slabs (|x| <= 0.7 against 1, |z| <= 0.6 against 1).
    const QuadricPrimitive full = make_quadric(QuadricShape::raw, {1, 1, 1}, quadric_form(QuadricShape::cylinder, {0.7, 1, 0.6}), m, box);
    REQUIRE(full.clip_rows == 3);
    ClippedQuadricSoA one, three;
    QuadricSoA unclipped;  // the y slab must matter on these rays
    one.resize(1);
    three.resize(1);
    unclipped.resize(1);
    store_quadric(unclipped, 0, named(QuadricShape::cylinder, {0.7, 1, 0.6}, m), 0);
    store_clipped_quadric(one, 0, slab, 0);
    store_clipped_quadric(three, 0, full, 0);
    const std::uint32_t seed = 777;
    INFO("seed " << seed);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1, 1);
    RaySoA rays;
    const std::size_t n = 20000;
    rays.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3<float> o{u(rng) * 4, u(rng) * 4, u(rng) * 4};
        const Vec3<float> aim{0.2f + 0.8f * u(rng), -0.3f + 0.8f * u(rng), 0.5f + 0.8f * u(rng)};
        rays.set(i, o, aim - o, 0.0f, kInf);
    }
    const auto bits = [](float x) { return std::bit_cast<std::uint32_t>(x); };
    std::size_t hits = 0, unclipped_hits = 0, mismatches = 0;
    for (std::size_t base = 0; base < rays.padded(); base += simd::width_v<P>) {
        const RayPacket<P> rp = load_rays<P>(rays, base);
        HitPacket<P> hv = no_hit(rp);
        SlabClippedQuadricKind::intersect(one, 0, 11, rp, hv);
        const simd::mask_t<P> occ_v = SlabClippedQuadricKind::occluded(one, 0, rp);
        for (std::size_t l = 0; l < simd::width_v<P> && base + l < n; ++l) {
            const RayPacket<float> rs = load_rays<float>(rays, base + l);
            HitPacket<float> h1 = no_hit(rs), h3 = no_hit(rs);
            SlabClippedQuadricKind::intersect(one, 0, 11, rs, h1);
            ClippedQuadricKind::intersect(three, 0, 11, rs, h3);
            const bool hit1 = hit_lanes(h1), hit3 = hit_lanes(h3);
            const bool hit_v = ((simd::bits(hit_lanes(hv)) >> l) & 1u) != 0;
            hits += hit1 ? 1 : 0;
            HitPacket<float> hu = no_hit(rs);
            QuadricKind::intersect(unclipped, 0, 11, rs, hu);
            unclipped_hits += hit_lanes(hu) ? 1 : 0;
            const bool same = hit1 == hit3 && hit1 == hit_v && (!hit1 || (bits(h1.t) == bits(h3.t) && bits(h1.t) == bits(simd::get(hv.t, l)))) &&
                              SlabClippedQuadricKind::occluded(one, 0, rs) == ClippedQuadricKind::occluded(three, 0, rs) &&
                              SlabClippedQuadricKind::occluded(one, 0, rs) == (((simd::bits(occ_v) >> l) & 1u) != 0);
            mismatches += same ? 0 : 1;
        }
    }
    CHECK(hits > n / 5);
    CHECK(unclipped_hits > hits + n / 20);
    CHECK(mismatches == 0);
}

TEST_CASE("quadric_first_root: a lane's bits do not depend on whether its packet computes the far root") {
    QuadricSoA table;
    table.resize(1);
    store_quadric(table, 0, named(QuadricShape::ellipsoid, {1.0, 0.8, 0.9}, Affine3::translate({0.1, 0.2, 0.3})), 0);
    const auto bits = [](float x) { return std::bit_cast<std::uint32_t>(x); };
    for (const bool clipped : {false, true}) {
        INFO("clipped " << clipped);
        ClippedQuadricSoA ctable;
        ctable.resize(1);
        store_clipped_quadric(ctable, 0,
                              named(QuadricShape::ellipsoid, {1.0, 0.8, 0.9}, Affine3::translate({0.1, 0.2, 0.3}),
                                    {true, {-0.95, -0.95, -0.95}, {0.95, 0.95, 0.95}}),
                              0);
        for (const bool inside_lane : {true, false}) {
            INFO("lane 7 inside: " << inside_lane);
            RaySoA rays;
            rays.resize(8);
            for (int i = 0; i < 7; ++i) rays.set(i, {0.1f * float(i) - 0.3f, 0.05f * float(i), -5}, {0, 0, 1}, 0.0f, kInf);
            rays.set(7, inside_lane ? Vec3<float>{0.1f, 0.2f, 0.3f} : Vec3<float>{0.2f, 0.1f, -5}, {0, 0, 1}, 0.0f, kInf);
            const auto first = [&](const auto& ray) {
                using V = std::decay_t<decltype(ray.t_min)>;
                if (clipped) {
                    const ClipBox<V> box = clip_box_at<V>(ctable, 0);
                    return quadric_first_root<true, V>(ray, QuadricKind::center<V>(ctable, 0),
                                                       quadric_coeffs_at<V>(ctable, 0), &box);
                }
                return quadric_first_root<false, V>(ray, QuadricKind::center<V>(table, 0), quadric_coeffs_at<V>(table, 0),
                                                    static_cast<const ClipBox<V>*>(nullptr));
            };
            const QuadricFirst<simd::floatv> v = first(load_rays<simd::floatv>(rays, 0));
            int hits = 0;
            for (int i = 0; i < 8; ++i) {
                const QuadricFirst<float> s = first(load_rays<float>(rays, std::size_t(i)));
                INFO("lane " << i);
                REQUIRE(((simd::bits(v.found) >> i) & 1u) == (s.found ? 1u : 0u));
                if (s.found) CHECK(bits(simd::get(v.t, std::size_t(i))) == bits(s.t));
                hits += s.found ? 1 : 0;
            }
            CHECK(hits == 8);
        }
    }
}
