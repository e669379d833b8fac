// SPDX-License-Identifier: Apache-2.0
// tests/test_prism.cpp — ray/prism kernels (src/geometry/prism.hpp): a square prism against an
// analytic box in double (distances, faces, normals; from outside and inside), concave and holed
// profiles, outward wall normals of holes, SIMD == scalar float bit for bit with the hit-record
// contract on adversarial rays, normals of a non-uniformly scaled prism (the (T^-1)^T rule, which
// the naive T n rule fails), and construction errors.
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

using Profile = std::vector<std::vector<std::pair<double, double>>>;
constexpr std::int32_t kKind = kind_id<PrismKind>;

const Profile kSquare = {{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
const Profile kEll = {{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
// A square ring: outer 3, hole 1 (half-widths).
const Profile kRing = {{{-3, -3}, {3, -3}, {3, 3}, {-3, 3}}, {{-1, -1}, {-1, 1}, {1, 1}, {1, -1}}};

PrismSoA table_of_one(const Profile& p, double y_lo, double y_hi, const Affine3& m = Affine3::identity()) {
    return prism_table({make_prism(p, y_lo, y_hi, m)}, {0});
}

template <class V = float>
HitPacket<V> trace_one(const PrismSoA& s, Vec3<double> o, Vec3<double> d) {
    using S = simd::scalar_t<V>;
    const RayPacket<V> ray{{V(S(o.x)), V(S(o.y)), V(S(o.z))}, {V(S(d.x)), V(S(d.y)), V(S(d.z))}, V(0), V(S(1e30))};
    HitPacket<V> h = no_hit(ray);
    intersect_prism(s, 0, kKind, ray, h);
    CHECK(simd::all(simd::mask_eq(hit_lanes(h), occluded_prism(s, 0, ray))));
    return h;
}

}  // namespace

TEST_CASE_TEMPLATE("intersect_prism: known answers on the cube [-1, 1]^3", V, float, LANECAST_TEST_PACKET_TYPES) {
    const PrismSoA s = table_of_one(kSquare, -1, 1);
    const auto normal_of = [&](const HitPacket<V>& h) {
        const Vec3<V> n = PrismKind::normal(s, simd::index_of<V>(0), Vec3<V>{V(0), V(0), V(0)}, h.u, h.v);
        return Vec3<double>{double(simd::get(n.x, 0)), double(simd::get(n.y, 0)), double(simd::get(n.z, 0))};
    };
    // A wall, the top cap and the bottom cap, from outside.
    HitPacket<V> h = trace_one<V>(s, {0.2, 0.3, -5}, {0, 0, 1});
    CHECK(double(simd::get(h.t, 0)) == 4.0);
    CHECK(normal_of(h).z == -1.0);
    h = trace_one<V>(s, {0.2, 5, 0.3}, {0, -1, 0});
    CHECK(double(simd::get(h.t, 0)) == 4.0);
    CHECK(normal_of(h).y == 1.0);
    h = trace_one<V>(s, {0.2, -3, 0.3}, {0, 2, 0});
    CHECK(double(simd::get(h.t, 0)) == 1.0);
    CHECK(normal_of(h).y == -1.0);
    // From inside: the exit.
    h = trace_one<V>(s, {0, 0, 0}, {1, 0, 0});
    CHECK(double(simd::get(h.t, 0)) == 1.0);
    CHECK(normal_of(h).x == 1.0);
    // Misses: beside, above, parallel to a cap outside the slab, pointing away.
    CHECK(simd::none(hit_lanes(trace_one<V>(s, {1.5, 0, -5}, {0, 0, 1}))));
    CHECK(simd::none(hit_lanes(trace_one<V>(s, {0, 1.5, -5}, {0, 0, 1}))));
    CHECK(simd::none(hit_lanes(trace_one<V>(s, {0, 2, 0}, {1, 0, 0}))));
    CHECK(simd::none(hit_lanes(trace_one<V>(s, {0, 0, -5}, {0, 0, -1}))));
}

TEST_CASE("intersect_prism: the square prism agrees with an analytic box in double") {
    const PrismSoA s = table_of_one(kSquare, -1, 1);
    Rng rng(31);
    std::size_t hits = 0, tested = 0;
    for (int n = 0; n < 20000; ++n) {
        const Vec3<double> o{rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4)};
        const Vec3<double> target{rng.uniform(-1.5f, 1.5f), rng.uniform(-1.5f, 1.5f), rng.uniform(-1.5f, 1.5f)};
        const Vec3<double> d = normalize(target - o);
        const Vec3<float> of{float(o.x), float(o.y), float(o.z)}, df{float(d.x), float(d.y), float(d.z)};
        const Vec3<double> od{of.x, of.y, of.z}, dd{df.x, df.y, df.z};
        // Slabs in double on the float ray.
        double t0 = 0, t1 = 1e30;
        int face = -1;
        const double oc[3] = {od.x, od.y, od.z}, dc[3] = {dd.x, dd.y, dd.z};
        for (int a = 0; a < 3; ++a) {
            const double ta = (-1 - oc[a]) / dc[a], tb = (1 - oc[a]) / dc[a];
            const double lo = std::min(ta, tb), hi = std::max(ta, tb);
            if (lo > t0) t0 = lo, face = a;
            t1 = std::min(t1, hi);
        }
        const bool inside = std::max({std::fabs(od.x), std::fabs(od.y), std::fabs(od.z)}) < 1;
        const bool expect = t0 <= t1;
        const double t_expect = inside ? t1 : t0;
        const Vec3<double> p = od + dd * t_expect;
        // Skip rays that pass within 1e-4 of an edge of the box (two coordinates at +-1).
        const double m[3] = {std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)};
        int near_faces = 0;
        for (double c : m) near_faces += std::fabs(c - 1) < 1e-4;
        if (expect && near_faces >= 2) continue;
        if (!expect && t1 - t0 > -1e-4) continue;  // grazing misses
        ++tested;
        const RayPacket<float> ray{of, df, 0.0f, 1e30f};
        HitPacket<float> h = no_hit(ray);
        intersect_prism(s, 0, kKind, ray, h);
        INFO("ray " << n);
        REQUIRE(hit_lanes(h) == expect);
        if (!expect) continue;
        ++hits;
        CHECK(std::fabs(h.t - t_expect) <= 1e-5 * (1 + t_expect));
        const Vec3<float> nv = PrismKind::normal(s, 0, Vec3<float>{0, 0, 0}, h.u, h.v);
        if (!inside) {
            const double nc[3] = {nv.x, nv.y, nv.z};
            CHECK(std::fabs(nc[face]) == 1.0);
        }
    }
    CHECK(tested > 15000);
    CHECK(hits > 5000);
}

TEST_CASE("intersect_prism: concave and holed profiles, outward wall normals") {
    const PrismSoA ell = table_of_one(kEll, 0, 1);
    CHECK(hit_lanes(trace_one(ell, {0.5, 5, 0.5}, {0, -1, 0})));
    CHECK(hit_lanes(trace_one(ell, {1.5, 5, 0.5}, {0, -1, 0})));
    CHECK_FALSE(hit_lanes(trace_one(ell, {1.5, 5, 1.5}, {0, -1, 0})));  // the notch
    // Along x through the notch's height band (z = 1.5): only the arm x in [0, 1].
    HitPacket<float> h = trace_one(ell, {-5, 0.5, 1.5}, {1, 0, 0});
    CHECK(h.t == 5.0f);
    h = trace_one(ell, {5, 0.5, 1.5}, {-1, 0, 0});
    CHECK(h.t == 4.0f);  // the notch's inner wall x = 1, facing +x
    CHECK(PrismKind::normal(ell, 0, Vec3<float>{0, 0, 0}, h.u, h.v).x == 1.0f);
    const PrismSoA ring = table_of_one(kRing, 0, 1);
    CHECK_FALSE(hit_lanes(trace_one(ring, {0, 5, 0}, {0, -1, 0})));  // down the hole
    h = trace_one(ring, {2, 5, 0}, {0, -1, 0});
    CHECK(h.t == 4.0f);  // the top cap of the ring
    // From inside the hole, the hole's wall: its outward normal points into the hole.
    h = trace_one(ring, {0, 0.5, 0}, {1, 0, 0});
    CHECK(h.t == 1.0f);
    CHECK(PrismKind::normal(ring, 0, Vec3<float>{0, 0, 0}, h.u, h.v).x == -1.0f);
}

TEST_CASE("intersect_prism: SIMD equals scalar float bit for bit, and the hit contract holds") {
    const Affine3 m = then(then(Affine3::scale({1.2, 0.7, 0.9}), Affine3::rotate({1, 2, 0.5}, 40)),
                           Affine3::translate({0.3, -0.2, 1}));
    const PrismPrimitive p = make_prism(kRing, -0.5, 0.8, m);
    const PrismSoA s = prism_table({p}, {0});
    const RayTarget target{Vec3<float>{0.3f, -0.2f, 1.0f}, 4.0f, [m](Rng& rng) {
                               // Points on the walls and caps of the ring (object space, then placed).
                               const double x = rng.uniform(-3, 3), y = rng.coin() ? -0.5 : 0.8;
                               const Vec3<double> q = rng.coin() ? Vec3<double>{x, y, rng.coin() ? 3.0 : -1.0}
                                                                 : Vec3<double>{rng.coin() ? 3.0 : 1.0, rng.uniform(-0.5f, 0.8f), x};
                               const Vec3<double> w = m.point(q);
                               return Vec3<float>{float(w.x), float(w.y), float(w.z)};
                           }};
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { intersect_prism(s, 0, kKind, ray, hit); };
    const auto occluded = [&](const auto& ray, std::size_t) { return occluded_prism(s, 0, ray); };
    check_packets_match_scalar(target, {41ull, 42ull}, kKind, kernel, occluded, 10000);
}

TEST_CASE("intersect_prism: an open prism has walls only — rays through its ends meet the inner walls or nothing") {
    PrismPrimitive closed = make_prism(kSquare, -1, 1, Affine3::identity());
    PrismPrimitive tube = closed;
    tube.open = true;
    const PrismSoA s = prism_table({closed, tube}, {0, 0});
    const auto trace = [&](std::size_t i, Vec3<float> o, Vec3<float> d) {
        const RayPacket<float> ray{o, d, 0.0f, 1e30f};
        HitPacket<float> h = no_hit(ray);
        intersect_prism(s, i, kKind, ray, h);
        CHECK(hit_lanes(h) == occluded_prism(s, i, ray));
        return h;
    };
    // Straight down the axis: the closed prism's top cap, nothing in the tube.
    CHECK(trace(0, {0.2f, 5, 0.3f}, {0, -1, 0}).t == 4.0f);
    CHECK(trace(1, {0.2f, 5, 0.3f}, {0, -1, 0}).kind == kMissKind);
    // Slanting in through the top: the cap at y = 1 (t = 2), or the wall x = 1 inside (t = 2.5),
    // its normal the wall's outward one.
    CHECK(trace(0, {0, 3, 0}, {0.4f, -1, 0}).t == 2.0f);
    const HitPacket<float> inner = trace(1, {0, 3, 0}, {0.4f, -1, 0});
    CHECK(inner.t == doctest::Approx(2.5f).epsilon(1e-6));
    CHECK(PrismKind::normal(s, 1, Vec3<float>{0, 0, 0}, inner.u, inner.v).x == 1.0f);
    // Walls are unchanged.
    CHECK(trace(1, {0.2f, 0.3f, -5}, {0, 0, 1}).t == 4.0f);
    const RayTarget target{Vec3<float>{0, 0, 0}, 2.0f, [](Rng& rng) {
                               return Vec3<float>{float(rng.uniform(-1, 1)), rng.coin() ? 1.0f : -1.0f, float(rng.uniform(-1, 1))};
                           }};
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { intersect_prism(s, 1, kKind, ray, hit); };
    const auto occluded = [&](const auto& ray, std::size_t) { return occluded_prism(s, 1, ray); };
    check_packets_match_scalar(target, {43ull}, kKind, kernel, occluded, 5000);
}

TEST_CASE("PrismKind::normal: a non-uniformly scaled prism has normals perpendicular to its faces") {
    // The cube rotated, scaled by (3, 1, 0.5) across the rotated axes (a shear of its faces) and
    // rotated again: at a hit on each face the world normal is perpendicular to both of that
    // face's transformed edge directions; the naive rule (T n, the object normal moved like a
    // vector) is not.
    const Affine3 m =
        then(then(Affine3::rotate({0, 0, 1}, 30), Affine3::scale({3, 1, 0.5})), Affine3::rotate({1, 1, 1}, 35));
    const PrismSoA s = table_of_one(kSquare, -1, 1, m);
    const Vec3<double> axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    int naive_fails = 0;
    for (int face = 0; face < 3; ++face) {
        const Vec3<double> n_obj = axes[face];
        const Vec3<double> e1 = m.vector(axes[(face + 1) % 3]), e2 = m.vector(axes[(face + 2) % 3]);
        const Vec3<double> p = m.point(n_obj * 1.0 + axes[(face + 1) % 3] * 0.2 + axes[(face + 2) % 3] * 0.1);
        const Vec3<double> dir = normalize(m.vector(n_obj) * -1.0);
        const HitPacket<float> h = trace_one(s, p - dir * 10.0, dir);
        REQUIRE(hit_lanes(h));
        const Vec3<float> n = PrismKind::normal(s, 0, Vec3<float>{0, 0, 0}, h.u, h.v);
        const Vec3<double> nd{n.x, n.y, n.z};
        CHECK(std::fabs(dot(nd, normalize(e1))) < 1e-6);
        CHECK(std::fabs(dot(nd, normalize(e2))) < 1e-6);
        const Vec3<double> naive = normalize(m.vector(n_obj));
        naive_fails += std::fabs(dot(naive, normalize(e1))) > 1e-3 || std::fabs(dot(naive, normalize(e2))) > 1e-3;
    }
    CHECK(naive_fails > 0);
}

TEST_CASE("make_prism: rejects bad prisms") {
    CHECK_THROWS_AS(make_prism(kSquare, 1, 1, Affine3::identity()), std::invalid_argument);
    CHECK_THROWS_AS(make_prism(kSquare, 1, 0, Affine3::identity()), std::invalid_argument);
    CHECK_THROWS_AS(make_prism({{{0, 0}, {1, 0}}}, 0, 1, Affine3::identity()), std::invalid_argument);
    CHECK_THROWS_AS(make_prism({{{0, 0}, {1, 1}, {2, 2}}}, 0, 1, Affine3::identity()), std::invalid_argument);
    CHECK_THROWS_AS(make_prism({}, 0, 1, Affine3::identity()), std::invalid_argument);
    CHECK_THROWS_AS(make_prism(kSquare, 0, 1, Affine3::scale({1, 0, 1})), std::invalid_argument);
    // The bounds hold the placed corners.
    const Affine3 m = then(Affine3::rotate({0, 1, 0}, 30), Affine3::translate({5, 0, 0}));
    const PrismPrimitive p = make_prism(kSquare, -1, 2, m);
    for (int c = 0; c < 8; ++c) {
        const Vec3<double> w = m.point({(c & 1) ? 1.0 : -1.0, (c & 2) ? 2.0 : -1.0, (c & 4) ? 1.0 : -1.0});
        CHECK(p.bounds.lo.x <= w.x);
        CHECK(w.x <= p.bounds.hi.x);
        CHECK(p.bounds.lo.y <= w.y);
        CHECK(w.y <= p.bounds.hi.y);
    }
}
