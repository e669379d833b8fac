// SPDX-License-Identifier: Apache-2.0
// tests/test_lathe.cpp — ray/lathe kernels (src/geometry/lathe.hpp): a closed cylinder lathe
// against an analytic cylinder in double (distances and normals, from outside and inside), a
// cone's other nappe never hit, rays along the axis and parallel to a wall, rays near a pole and
// across nearly flat segments, no crack where segments meet, SIMD == scalar float bit for bit with the hit-record contract on adversarial
// rays, normals of a non-uniformly scaled lathe (the (T^-1)^T rule), and construction errors.
#include "src/geometry/registry.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

using namespace lanecast;
using namespace lanecast::test;

namespace {

using Profile = std::vector<std::pair<double, double>>;
constexpr std::int32_t kKind = kind_id<LatheKind>;

// The closed cylinder r <= 1, |y| <= 1: bottom disc, wall, top disc.
const Profile kClosedCylinder = {{0, -1}, {1, -1}, {1, 1}, {0, 1}};

LatheSoA table_of_one(const Profile& p, const Affine3& m = Affine3::identity()) {
    return lathe_table({make_lathe(p, m)}, {0});
}

template <class V = float>
HitPacket<V> trace_one(const LatheSoA& s, Vec3<double> o, Vec3<double> d) {
    using S = simd::scalar_t<V>;
    const RayPacket<V> ray{{V(S(o.x)), V(S(o.y)), V(S(o.z))}, {V(S(d.x)), V(S(d.y)), V(S(d.z))}, V(0), V(S(1e30))};
    HitPacket<V> h = no_hit(ray);
    intersect_lathe(s, 0, kKind, ray, h);
    CHECK(simd::all(simd::mask_eq(hit_lanes(h), occluded_lathe(s, 0, ray))));
    return h;
}

Vec3<float> normal_at(const LatheSoA& s, const Vec3<double>& o, const Vec3<double>& d, const HitPacket<float>& h) {
    const Vec3<float> p{float(o.x + d.x * h.t), float(o.y + d.y * h.t), float(o.z + d.z * h.t)};
    return LatheKind::normal(s, 0, p, h.u, h.v);
}

}  // namespace

TEST_CASE_TEMPLATE("intersect_lathe: known answers on a closed cylinder, a cone and a tube", V, float, LANECAST_TEST_PACKET_TYPES) {
    const LatheSoA cyl = table_of_one(kClosedCylinder);
    CHECK(double(simd::get(trace_one<V>(cyl, {0.3, 0.2, -5}, {0, 0, 1}).t, 0)) == doctest::Approx(5 - std::sqrt(1 - 0.09)));
    CHECK(double(simd::get(trace_one<V>(cyl, {0.3, 5, 0.2}, {0, -1, 0}).t, 0)) == 4.0);   // top disc
    CHECK(double(simd::get(trace_one<V>(cyl, {0, -5, 0}, {0, 1, 0}).t, 0)) == 4.0);        // along the axis
    CHECK(double(simd::get(trace_one<V>(cyl, {0, 0, 0}, {1, 0, 0}).t, 0)) == 1.0);         // from inside
    CHECK(simd::none(hit_lanes(trace_one<V>(cyl, {1.2, 0, -5}, {0, 0, 1}))));
    CHECK(simd::none(hit_lanes(trace_one<V>(cyl, {0, 1.2, -5}, {0, 0, 1}))));
    // Parallel to the wall inside the tube (the quadratic's a = 0): only the top disc.
    CHECK(double(simd::get(trace_one<V>(cyl, {0.99, -5, 0}, {0, 1, 0}).t, 0)) == 4.0);
    // A cone r = y on [0, 1] (apex at the origin, open at the top): the other nappe (y < 0) is
    // not part of it.
    const LatheSoA cone = table_of_one({{0, 0}, {1, 1}});
    CHECK(double(simd::get(trace_one<V>(cone, {-5, 0.5, 0}, {1, 0, 0}).t, 0)) == doctest::Approx(4.5));
    CHECK(simd::none(hit_lanes(trace_one<V>(cone, {-5, -0.5, 0}, {1, 0, 0}))));
    // An open tube (no discs): down the middle misses.
    const LatheSoA tube = table_of_one({{1, -1}, {1, 1}});
    CHECK(simd::none(hit_lanes(trace_one<V>(tube, {0, 5, 0}, {0, -1, 0}))));
}

TEST_CASE("intersect_lathe: the closed cylinder agrees with an analytic cylinder in double") {
    const LatheSoA s = table_of_one(kClosedCylinder);
    Rng rng(51);
    std::size_t hits = 0, tested = 0;
    for (int n = 0; n < 20000; ++n) {
        const Vec3<float> of{rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4)};
        const Vec3<double> target{rng.uniform(-1.5f, 1.5f), rng.uniform(-1.5f, 1.5f), rng.uniform(-1.5f, 1.5f)};
        const Vec3<double> od{of.x, of.y, of.z};
        const Vec3<double> d0 = normalize(target - od);
        const Vec3<float> df{float(d0.x), float(d0.y), float(d0.z)};
        const Vec3<double> dd{df.x, df.y, df.z};
        // Analytic: the slab |y| <= 1 intersected with the infinite cylinder x^2 + z^2 <= 1.
        double t0 = 0, t1 = 1e30;
        const double ty0 = (-1 - od.y) / dd.y, ty1 = (1 - od.y) / dd.y;
        t0 = std::max(t0, std::min(ty0, ty1)), t1 = std::min(t1, std::max(ty0, ty1));
        const double a = dd.x * dd.x + dd.z * dd.z, b = od.x * dd.x + od.z * dd.z, c = od.x * od.x + od.z * od.z - 1;
        const double disc = b * b - a * c;
        // Which surface bounds the span at each end: the slab (a disc) or the wall.
        const double slab0 = t0, slab1 = t1;
        if (disc <= 0) {
            t1 = -1;
        } else {
            // Near-tangent wall chords (< 0.05 long) are skipped: float roots lose digits there.
            if (2 * std::sqrt(disc) / a < 0.05) continue;
            t0 = std::max(t0, (-b - std::sqrt(disc)) / a), t1 = std::min(t1, (-b + std::sqrt(disc)) / a);
        }
        const bool inside = std::fabs(od.y) < 1 && od.x * od.x + od.z * od.z < 1;
        const bool expect = t0 <= t1;
        const double t_expect = inside ? t1 : t0;
        const bool on_disc = t_expect == (inside ? slab1 : slab0);
        if (std::fabs(t1 - t0) < 1e-4) continue;  // grazing
        const Vec3<double> p = od + dd * t_expect;
        if (expect && std::fabs(std::fabs(p.y) - 1) < 1e-4 && std::fabs(std::hypot(p.x, p.z) - 1) < 1e-4) continue;  // a rim
        ++tested;
        const RayPacket<float> ray{of, df, 0.0f, 1e30f};
        HitPacket<float> h = no_hit(ray);
        intersect_lathe(s, 0, kKind, ray, h);
        INFO("ray " << n);
        REQUIRE(hit_lanes(h) == expect);
        if (!expect) continue;
        ++hits;
        CHECK(std::fabs(h.t - t_expect) <= 1e-5 * (1 + t_expect));
        const Vec3<float> nv = normal_at(s, od, dd, h);
        if (on_disc) {
            CHECK(std::fabs(nv.y) == doctest::Approx(1.0));
        } else {
            CHECK(std::fabs(nv.x * p.x + nv.z * p.z) == doctest::Approx(1.0).epsilon(1e-4));
        }
    }
    CHECK(tested > 15000);
    CHECK(hits > 5000);
}

TEST_CASE("intersect_lathe: no crack where two segments meet") {
    // A vase-like profile; rays aimed exactly at each joint ring (many azimuths) must hit.
    const Profile p = {{0.5, 0}, {0.8, 0.6}, {0.6, 1.3}, {0.9, 2}};
    const LatheSoA s = table_of_one(p);
    int missed = 0;
    Rng rng(57);
    for (std::size_t k = 1; k + 1 < p.size(); ++k)
        for (int a = 0; a < 3600; ++a) {
            const double phi = a * 3.141592653589793 / 1800;
            // Aimed at the joint ring, within a few float ulps of it in y.
            const double y = p[k].second + 1e-7 * rng.uniform(-3, 3);
            const Vec3<double> joint{p[k].first * std::cos(phi), y, p[k].first * std::sin(phi)};
            const Vec3<double> o = joint + Vec3<double>{std::cos(phi), 0.1 * rng.uniform(-1, 1), std::sin(phi)} * 4.0;
            missed += !hit_lanes(trace_one(s, o, normalize(joint - o)));
        }
    CHECK(missed == 0);
}

TEST_CASE("intersect_lathe: SIMD equals scalar float bit for bit, and the hit contract holds") {
    const Affine3 m = then(then(Affine3::scale({1.3, 0.8, 0.9}), Affine3::rotate({1, 0.5, 2}, 40)),
                           Affine3::translate({0.5, 0.2, -0.3}));
    const Profile prof = {{0, 0}, {0.6, 0}, {0.8, 0.5}, {0.5, 1.0}, {0.5, 1.4}, {0.9, 1.6}};
    const LatheSoA s = lathe_table({make_lathe(prof, m)}, {0});
    const RayTarget target{Vec3<float>{0.5f, 0.8f, -0.3f}, 2.5f, [m, prof](Rng& rng) {
                               // Points on the profile's segments at random azimuths, placed.
                               const std::size_t k = rng.below(static_cast<std::uint32_t>(prof.size() - 1));
                               const double f = rng.uniform(0, 1), phi = rng.uniform(0, 6.2831853f);
                               const double r = prof[k].first + f * (prof[k + 1].first - prof[k].first);
                               const double y = prof[k].second + f * (prof[k + 1].second - prof[k].second);
                               const Vec3<double> w = m.point({r * std::cos(phi), y, r * std::sin(phi)});
                               return Vec3<float>{float(w.x), float(w.y), float(w.z)};
                           }};
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { intersect_lathe(s, 0, kKind, ray, hit); };
    const auto occluded = [&](const auto& ray, std::size_t) { return occluded_lathe(s, 0, ray); };
    check_packets_match_scalar(target, {61ull, 62ull}, kKind, kernel, occluded, 10000);
}

TEST_CASE("LatheKind::normal: a non-uniformly scaled lathe has normals perpendicular to its surface") {
    // A cylinder wall under scale (2, 1, 0.5) then a rotation: at the hit the world normal is
    // perpendicular to the placed axis direction and to the placed circumferential tangent; the
    // naive rule (the object normal moved by M like a vector) is not, away from the principal
    // azimuths.
    const Affine3 m = then(Affine3::scale({2, 1, 0.5}), Affine3::rotate({1, 1, 0}, 30));
    const LatheSoA s = table_of_one({{1, -1}, {1, 1}}, m);
    int naive_fails = 0;
    for (double phi : {0.3, 1.1, 2.0, 4.0}) {
        const Vec3<double> q{std::cos(phi), 0.2, std::sin(phi)};
        const Vec3<double> p = m.point(q);
        const Vec3<double> out = m.vector({std::cos(phi), 0, std::sin(phi)});
        const Vec3<double> dir = normalize(out * -1.0);
        const Vec3<double> o = p - dir * 10.0;
        const HitPacket<float> h = trace_one(s, o, dir);
        REQUIRE(hit_lanes(h));
        const Vec3<float> n = normal_at(s, o, dir, h);
        const Vec3<double> nd{n.x, n.y, n.z};
        const Vec3<double> axis = normalize(m.vector({0, 1, 0}));
        const Vec3<double> tangent = normalize(m.vector({-std::sin(phi), 0, std::cos(phi)}));
        CHECK(std::fabs(dot(nd, axis)) < 1e-5);
        CHECK(std::fabs(dot(nd, tangent)) < 1e-5);
        naive_fails += std::fabs(dot(normalize(out), tangent)) > 1e-3;
    }
    CHECK(naive_fails > 0);
}

TEST_CASE("make_lathe: rejects bad profiles") {
    CHECK_THROWS_AS(make_lathe({{1, 0}}, Affine3::identity()), std::invalid_argument);
    CHECK_THROWS_AS(make_lathe({{1, 0}, {-1, 1}}, Affine3::identity()), std::invalid_argument);
    CHECK_THROWS_AS(make_lathe({{0, 0}, {0, 1}}, Affine3::identity()), std::invalid_argument);  // on the axis
    CHECK_THROWS_AS(make_lathe({{1, 0}, {1, 0}}, Affine3::identity()), std::invalid_argument);  // zero length
    CHECK_THROWS_AS(make_lathe({{1, 0}, {1, 1}}, Affine3::scale({1, 0, 1})), std::invalid_argument);
    // Degenerate segments are dropped, the rest kept.
    CHECK(make_lathe({{0, 0}, {0, 1}, {1, 1}, {1, 1}, {1, 2}}, Affine3::identity()).segments.size() == 2);
}

TEST_CASE("intersect_lathe: rays near a pole and across nearly flat segments hit (the double cone in double)") {
    // A bottom cone from the axis at y = -1 up to r = 0.5 at y = -1 + dy, then a tube: rays from
    // below hit the bottom. The double cone's two roots are 2 rho / |slope d.y| apart there, which
    // float cannot tell apart for small radii or steep slopes.
    Rng rng(3);
    for (const double dy : {0.5, 0.1, 1e-2, 1e-4, 1e-6}) {
        const LatheSoA s = table_of_one({{0, -1}, {0.5, -1 + dy}, {0.5, 0}});
        int wrong = 0;
        for (int k = 0; k < 2000; ++k) {
            const double r = k < 1000 ? rng.uniform(0.01f, 0.45f) : rng.decades(-5.0f, -1.0f), phi = rng.uniform(0, 6.28f);
            const Vec3<double> o{r * std::cos(phi) + 0.3, -16, r * std::sin(phi)};
            const Vec3<double> target{r * std::cos(phi), -1, r * std::sin(phi)};
            const Vec3<double> d = normalize(target - o);
            const HitPacket<float> h = trace_one(s, o, d);
            wrong += !hit_lanes(h) || (o.y + d.y * double(h.t)) > -1 + dy + 1e-5;
        }
        INFO("dy " << dy);
        CHECK(wrong == 0);
    }
}
