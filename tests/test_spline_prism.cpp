// SPDX-License-Identifier: Apache-2.0
// tests/test_spline_prism.cpp — prisms with curved profiles and conic sweeps
// (src/geometry/spline_prism.hpp): straight Bézier edges against an analytic box, a conic square
// against an analytic pyramid frustum (distances and normals), Catmull-Rom and Bézier profiles
// against a finely tessellated straight prism, holes and outward sides, the spline readings
// (quadratic, cubic, Bézier, POV-Ray's point lists), SIMD equals scalar bit for bit with the hit
// contract on adversarial rays for both sweeps, and construction errors.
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

using Loop = std::vector<std::pair<double, double>>;
using Profile = std::vector<Loop>;
constexpr std::int32_t kKind = kind_id<SplinePrismKind>;

// The square [-1, 1]^2 as four straight Bézier segments (controls at the thirds).
Loop bezier_square() {
    const std::pair<double, double> c[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    Loop l;
    for (int k = 0; k < 4; ++k) {
        const auto a = c[k], b = c[(k + 1) % 4];
        for (int j = 0; j < 4; ++j) l.push_back({a.first + (b.first - a.first) * j / 3.0, a.second + (b.second - a.second) * j / 3.0});
    }
    return l;
}
// A circle of radius r about (cx, cz) as four Bézier quarter arcs (counter-clockwise).
Loop bezier_circle(double r, double cx = 0, double cz = 0) {
    const double k = 0.5522847498307936 * r;
    return {{cx + r, cz}, {cx + r, cz + k}, {cx + k, cz + r}, {cx, cz + r}, {cx, cz + r}, {cx - k, cz + r},
            {cx - r, cz + k}, {cx - r, cz},  {cx - r, cz},  {cx - r, cz - k}, {cx - k, cz - r}, {cx, cz - r},
            {cx, cz - r}, {cx + k, cz - r}, {cx + r, cz - k}, {cx + r, cz}};
}
// A five-pointed star's on-curve points, as POV-Ray's cubic_spline lists them: the last point
// before, the points, the first again, the second after (a smooth closed Catmull-Rom loop).
Loop cubic_star() {
    Loop p;
    for (int k = 0; k < 10; ++k) {
        const double r = k % 2 == 0 ? 1.0 : 0.5, a = 1.5707963267948966 + 3.141592653589793 * k / 5;
        p.push_back({r * std::cos(a), r * std::sin(a)});
    }
    Loop l{p.back()};
    l.insert(l.end(), p.begin(), p.end());
    l.push_back(p[0]);
    l.push_back(p[1]);
    return l;
}

SplinePrismSoA table_of_one(const Profile& p, ProfileSpline spline, ProfileSweep sweep, double y_lo, double y_hi,
                            const Affine3& m = Affine3::identity()) {
    return spline_prism_table({make_spline_prism(p, spline, sweep, y_lo, y_hi, m)}, {0});
}

template <class V = float>
HitPacket<V> trace_one(const SplinePrismSoA& s, Vec3<double> o, Vec3<double> d, double t_min = 0) {
    using S = simd::scalar_t<V>;
    const RayPacket<V> ray{{V(S(o.x)), V(S(o.y)), V(S(o.z))}, {V(S(d.x)), V(S(d.y)), V(S(d.z))}, V(S(t_min)), V(S(1e30))};
    HitPacket<V> h = no_hit(ray);
    SplinePrismKind::intersect(s, 0, kKind, ray, h);
    CHECK(simd::all(simd::mask_eq(hit_lanes(h), SplinePrismKind::occluded(s, 0, ray))));
    return h;
}

Vec3<double> normal_at(const SplinePrismSoA& s, const HitPacket<float>& h, Vec3<double> o, Vec3<double> d) {
    const Vec3<double> p = o + d * double(h.t);
    const Vec3<float> n = SplinePrismKind::normal(s, 0, Vec3<float>{float(p.x), float(p.y), float(p.z)}, h.u, h.v);
    return {n.x, n.y, n.z};
}

// The ray (in double, from float values) clipped by the half-spaces n.x <= c: entry, exit and
// the entering plane (Cyrus-Beck).
struct Clip {
    double t0, t1;
    int entry_plane;
    bool inside;
};
Clip clip_convex(const std::vector<std::pair<Vec3<double>, double>>& planes, Vec3<double> o, Vec3<double> d) {
    Clip c{-1e300, 1e300, -1, true};
    for (std::size_t k = 0; k < planes.size(); ++k) {
        const auto& [n, off] = planes[k];
        const double num = off - dot(n, o), den = dot(n, d);
        c.inside = c.inside && num > 0;
        if (den == 0) {
            if (num < 0) c.t0 = 1e300;
            continue;
        }
        const double t = num / den;
        if (den < 0) {
            if (t > c.t0) c.t0 = t, c.entry_plane = int(k);
        } else {
            c.t1 = std::min(c.t1, t);
        }
    }
    return c;
}

}  // namespace

namespace {

// The solid s against the convex polyhedron `planes` on 20,000 random rays from [-4, 4] x y_from
// x [-4, 4] at targets in `box` (rays within 1e-4 of an edge, or grazing, are skipped): hit or
// miss, t, and at entries the entering plane's normal. Returns how many entries were through one
// of the first `side_planes` planes.
using Planes = std::vector<std::pair<Vec3<double>, double>>;
std::size_t check_against_polyhedron(const SplinePrismSoA& s, const Planes& planes, std::uint64_t seed,
                                     std::pair<double, double> y_from, Vec3<double> box_lo, Vec3<double> box_hi,
                                     std::size_t side_planes, double normal_cos) {
    Rng rng(seed);
    std::size_t tested = 0, hits = 0, sides = 0;
    for (int n = 0; n < 20000; ++n) {
        const Vec3<double> o{rng.uniform(-4, 4), rng.uniform(y_from.first, y_from.second), rng.uniform(-4, 4)};
        const Vec3<double> target{rng.uniform(box_lo.x, box_hi.x), rng.uniform(box_lo.y, box_hi.y), rng.uniform(box_lo.z, box_hi.z)};
        const Vec3<double> dv = normalize(target - o);
        const Vec3<double> od{float(o.x), float(o.y), float(o.z)}, dd{float(dv.x), float(dv.y), float(dv.z)};
        const Clip c = clip_convex(planes, od, dd);
        const bool expect = c.t0 <= c.t1 && c.t1 > 0;
        const double t_expect = c.inside ? c.t1 : c.t0;
        const Vec3<double> p = od + dd * t_expect;
        int near_planes = 0;
        for (const auto& [nrm, off] : planes) near_planes += std::fabs(dot(nrm, p) - off) < 1e-4;
        if (expect && near_planes >= 2) continue;
        if (!expect && c.t1 - c.t0 > -1e-4) continue;
        ++tested;
        INFO("ray " << n);
        const HitPacket<float> h = trace_one(s, od, dd);
        REQUIRE(hit_lanes(h) == expect);
        if (!expect) continue;
        ++hits;
        CHECK(std::fabs(h.t - t_expect) <= 1e-5 * (1 + t_expect));
        if (!c.inside) {
            CHECK(dot(normal_at(s, h, od, dd), planes[std::size_t(c.entry_plane)].first) > normal_cos);
            sides += std::size_t(c.entry_plane) < side_planes;
        }
    }
    CHECK(tested > 15000);
    CHECK(hits > 5000);
    return sides;
}

}  // namespace

TEST_CASE("spline prism: straight Bezier edges agree with an analytic box in double") {
    const SplinePrismSoA s = table_of_one({bezier_square()}, ProfileSpline::bezier, ProfileSweep::linear, -1, 1);
    Planes planes;
    for (int a = 0; a < 3; ++a)
        for (double sgn : {1.0, -1.0}) {
            Vec3<double> nrm{0, 0, 0};
            (a == 0 ? nrm.x : a == 1 ? nrm.y : nrm.z) = sgn;
            planes.push_back({nrm, 1.0});
        }
    check_against_polyhedron(s, planes, 71, {-4, 4}, {-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5}, 6, 0.999999);
}

TEST_CASE("spline prism: a conic square agrees with an analytic pyramid frustum") {
    // {0.5 <= y <= 1.5, |x| <= y, |z| <= y}.
    const Loop square{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    const SplinePrismSoA s = table_of_one({square}, ProfileSpline::linear, ProfileSweep::conic, 0.5, 1.5);
    const double r = 1 / std::sqrt(2.0);
    const Planes planes = {{{r, -r, 0}, 0}, {{-r, -r, 0}, 0}, {{0, -r, r}, 0}, {{0, -r, -r}, 0}, {{0, -1, 0}, -0.5}, {{0, 1, 0}, 1.5}};
    const std::size_t walls = check_against_polyhedron(s, planes, 72, {-3, 5}, {-1.6, 0.3, -1.6}, {1.6, 1.7, 1.6}, 4, 0.99999);
    CHECK(walls > 1000);
}

TEST_CASE("spline prism: curved profiles agree with a finely tessellated straight prism") {
    struct Case {
        const char* name;
        Profile loops;
        ProfileSpline spline;
    };
    const Case cases[] = {{"cubic star", {cubic_star()}, ProfileSpline::cubic},
                          {"Bezier ring", {bezier_circle(1.0), bezier_circle(0.45, 0.2, 0.1)}, ProfileSpline::bezier}};
    for (const Case& k : cases) {
        INFO(k.name);
        const SplinePrismSoA s = table_of_one(k.loops, k.spline, ProfileSweep::linear, -0.5, 0.5);
        // The same curves (the stored float control points) cut into 256 chords per segment.
        std::vector<std::vector<std::pair<double, double>>> poly;
        for (std::size_t e = 0; e < s.seg_side.size(); ++e) {
            const double px[4] = {s.seg_x0[e], s.seg_x1[e], s.seg_x2[e], s.seg_x3[e]};
            const double pz[4] = {s.seg_z0[e], s.seg_z1[e], s.seg_z2[e], s.seg_z3[e]};
            if (e == 0 || (s.seg_x0[e] != s.seg_x3[e - 1] || s.seg_z0[e] != s.seg_z3[e - 1])) poly.emplace_back();
            for (int j = 0; j < 256; ++j) {
                const CurvePoint<double> c = bezier_point<double>(px, pz, j / 256.0);
                poly.back().push_back({c.x, c.z});
            }
        }
        // Loops start anew where a segment does not continue the previous one.
        const PrismSoA ref = prism_table({make_prism(poly, -0.5, 0.5, Affine3::identity())}, {0});
        Rng rng(73);
        std::size_t agree = 0, both = 0, close = 0, total = 0;
        for (int n = 0; n < 20000; ++n) {
            const Vec3<double> o{rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)};
            const Vec3<double> target{rng.uniform(-1.2, 1.2), rng.uniform(-0.7, 0.7), rng.uniform(-1.2, 1.2)};
            const Vec3<double> d = normalize(target - o);
            const RayPacket<float> ray{{float(o.x), float(o.y), float(o.z)}, {float(d.x), float(d.y), float(d.z)}, 0.0f, 1e30f};
            HitPacket<float> a = no_hit(ray), b = no_hit(ray);
            SplinePrismKind::intersect(s, 0, kKind, ray, a);
            PrismKind::intersect(ref, 0, kind_id<PrismKind>, ray, b);
            ++total;
            agree += hit_lanes(a) == hit_lanes(b);
            if (hit_lanes(a) && hit_lanes(b)) {
                ++both;
                close += std::fabs(a.t - b.t) <= 1e-3 * (1 + b.t);
            }
        }
        CHECK(agree >= total - total / 500);  // grazing rays may differ
        CHECK(both > 4000);
        CHECK(close >= both - both / 200);
    }
}

TEST_CASE("spline prism: holes, outward sides and the spline readings") {
    const SplinePrismSoA ring = table_of_one({bezier_circle(1.0), bezier_circle(0.45)}, ProfileSpline::bezier,
                                             ProfileSweep::linear, 0, 1);
    CHECK_FALSE(hit_lanes(trace_one(ring, {0, 5, 0}, {0, -1, 0})));  // down the hole
    HitPacket<float> h = trace_one(ring, {0.7, 5, 0}, {0, -1, 0});
    CHECK(h.t == 4.0f);  // the top cap
    CHECK(normal_at(ring, h, {0.7, 5, 0}, {0, -1, 0}).y == 1.0);
    // From inside the hole, its wall: the outward normal points into the hole (-x at x = 0.45).
    h = trace_one(ring, {0, 0.5, 0}, {1, 0, 0});
    CHECK(std::fabs(h.t - 0.45f) < 1e-6);
    CHECK(normal_at(ring, h, {0, 0.5, 0}, {1, 0, 0}).x < -0.9999);
    // From outside, the outer wall faces the ray.
    h = trace_one(ring, {-3, 0.5, 0}, {1, 0, 0});
    CHECK(std::fabs(h.t - 2.0f) < 1e-6);
    CHECK(normal_at(ring, h, {-3, 0.5, 0}, {1, 0, 0}).x < -0.9999);
    // A quadratic loop through the corners of a square (guide point first, the first on-curve
    // point repeated last): one segment per side, from corner to corner, each starting along half
    // the difference of its neighbours (POV-Ray's quadratic_spline).
    const Loop quad{{-1, 1}, {-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
    const SplinePrismSoA q = table_of_one({quad}, ProfileSpline::quadratic, ProfileSweep::linear, 0, 1);
    REQUIRE(q.seg_side.size() == 4);
    CHECK(q.seg_x0[0] == -1.0f);
    CHECK(q.seg_z0[0] == -1.0f);
    CHECK(q.seg_x3[0] == 1.0f);
    CHECK(q.seg_z3[0] == -1.0f);
    CHECK(q.seg_x1[0] == float(-1 + 1.0 / 3));  // b1 = b0 + (p2 - p0) / 6
    CHECK(q.seg_z1[0] == float(-1 - 1.0 / 3));
    CHECK(q.seg_x3[3] == q.seg_x0[0]);
    CHECK(q.seg_z3[3] == q.seg_z0[0]);
    CHECK(hit_lanes(trace_one(q, {0, 5, 0}, {0, -1, 0})));
    // The Catmull-Rom star passes through its tips; a tip's joint, met along its bisector.
    const SplinePrismSoA star = table_of_one({cubic_star()}, ProfileSpline::cubic, ProfileSweep::linear, 0, 1);
    h = trace_one(star, {0, 0.5, 5}, {0, 0, -1});
    CHECK(std::fabs(h.t - 4.0f) < 1e-5);
    CHECK(normal_at(star, h, {0, 0.5, 5}, {0, 0, -1}).z > 0.9999);
    // A conic sweep from the apex: no bottom cap, the walls meet at the origin; the top cap.
    const SplinePrismSoA cone = table_of_one({bezier_circle(1.0)}, ProfileSpline::bezier, ProfileSweep::conic, 0, 2);
    h = trace_one(cone, {0, 5, 0}, {0, -1, 0});
    CHECK(h.t == 3.0f);
    h = trace_one(cone, {1.5, 0.5, 0}, {0, 1, 0});  // beside the cone, up to y = 1.5, where its radius is 1.5
    CHECK(std::fabs(h.t - 1.0f) < 1e-5);
    const Vec3<double> below = normal_at(cone, h, {1.5, 0.5, 0}, {0, 1, 0});
    CHECK(std::fabs(below.x - 0.70710678) < 1e-4);
    CHECK(std::fabs(below.y + 0.70710678) < 1e-4);
    h = trace_one(cone, {-5, 1, 0}, {1, 0, 0});  // the wall at height 1: radius 1
    CHECK(std::fabs(h.t - 4.0f) < 1e-5);
    const Vec3<double> n = normal_at(cone, h, {-5, 1, 0}, {1, 0, 0});  // a 45-degree cone: (-1, -1, 0) / sqrt 2
    CHECK(std::fabs(n.x + 0.70710678) < 1e-4);
    CHECK(std::fabs(n.y + 0.70710678) < 1e-4);
}

TEST_CASE("spline prism: SIMD equals scalar float bit for bit, and the hit contract holds") {
    const Affine3 m = then(then(Affine3::scale({1.2, 0.7, 0.9}), Affine3::rotate({1, 2, 0.5}, 40)),
                           Affine3::translate({0.3, -0.2, 1}));
    const Profile star{cubic_star()};
    const Profile ring{bezier_circle(1.0), bezier_circle(0.45, 0.2, 0.1)};
    for (const ProfileSweep sweep : {ProfileSweep::linear, ProfileSweep::conic}) {
        for (const bool curved_star : {true, false}) {
            INFO("conic " << (sweep == ProfileSweep::conic) << ", star " << curved_star);
            const double y_lo = sweep == ProfileSweep::conic ? 0.0 : -0.5;
            const SplinePrismSoA s = curved_star ? table_of_one(star, ProfileSpline::cubic, sweep, y_lo, 0.8, m)
                                                 : table_of_one(ring, ProfileSpline::bezier, sweep, y_lo, 0.8, m);
            // Points on the joints (tips and notches of the star, the arcs' ends), walls and caps.
            const RayTarget target{Vec3<float>{0.3f, -0.2f, 1.0f}, 3.0f, [&](Rng& rng) {
                                       const std::size_t e = std::size_t(rng.uniform(0, double(s.seg_side.size()) - 1e-9));
                                       const double px[4] = {s.seg_x0[e], s.seg_x1[e], s.seg_x2[e], s.seg_x3[e]};
                                       const double pz[4] = {s.seg_z0[e], s.seg_z1[e], s.seg_z2[e], s.seg_z3[e]};
                                       const CurvePoint<double> c = bezier_point<double>(px, pz, rng.coin() ? 0.0 : rng.uniform(0, 1));
                                       const double y = rng.coin() ? (rng.coin() ? y_lo : 0.8) : rng.uniform(y_lo, 0.8);
                                       const double scale = sweep == ProfileSweep::conic ? y : 1.0;
                                       const Vec3<double> w = m.point({c.x * scale, y, c.z * scale});
                                       return Vec3<float>{float(w.x), float(w.y), float(w.z)};
                                   }};
            const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { SplinePrismKind::intersect(s, 0, kKind, ray, hit); };
            const auto occluded = [&](const auto& ray, std::size_t) { return SplinePrismKind::occluded(s, 0, ray); };
            check_packets_match_scalar(target, {81ull, 82ull}, kKind, kernel, occluded, 10000);
        }
    }
}

TEST_CASE("spline prism: an open prism has walls only — rays through its ends meet the inner walls or nothing") {
    for (const ProfileSweep sweep : {ProfileSweep::linear, ProfileSweep::conic}) {
        INFO("conic " << (sweep == ProfileSweep::conic));
        const double y_lo = sweep == ProfileSweep::conic ? 0.5 : -1;
        SplinePrismSoA::Row closed = make_spline_prism({bezier_square()}, ProfileSpline::bezier, sweep, y_lo, 1, Affine3::identity());
        SplinePrismSoA::Row tube = closed;
        tube.open = true;
        const SplinePrismSoA s = spline_prism_table({closed, tube}, {0, 0});
        const auto trace = [&](std::size_t i, Vec3<float> o, Vec3<float> d) {
            const RayPacket<float> ray{o, d, 0.0f, 1e30f};
            HitPacket<float> h = no_hit(ray);
            SplinePrismKind::intersect(s, i, kKind, ray, h);
            CHECK(hit_lanes(h) == SplinePrismKind::occluded(s, i, ray));
            return h;
        };
        // Down the axis: the top cap, or through the tube (the conic one narrows: no wall on the axis).
        CHECK(trace(0, {0.05f, 5, 0.1f}, {0, -1, 0}).t == doctest::Approx(4.0f).epsilon(1e-6));
        CHECK(trace(1, {0.05f, 5, 0.1f}, {0, -1, 0}).kind == kMissKind);
        // Slanting in through the top, on to the inner wall x = scale (the cap at y = 1 when closed).
        CHECK(trace(0, {0, 3, 0.1f}, {0.4f, -1, 0}).t == doctest::Approx(2.0f).epsilon(1e-6));
        const HitPacket<float> inner = trace(1, {0, 3, 0.1f}, {0.4f, -1, 0});
        CHECK(inner.kind != kMissKind);
        CHECK(inner.t > 2.0f);
        const float x = 0.4f * inner.t, y = 3 - inner.t;
        CHECK(x == doctest::Approx(sweep == ProfileSweep::conic ? y : 1.0f).epsilon(1e-5));
        const RayTarget target{Vec3<float>{0, 0.5f, 0}, 2.0f, [&](Rng& rng) {
                                   const float yy = rng.coin() ? 1.0f : float(y_lo), scale = sweep == ProfileSweep::conic ? yy : 1.0f;
                                   return Vec3<float>{float(rng.uniform(-1, 1)) * scale, yy, float(rng.uniform(-1, 1)) * scale};
                               }};
        const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { SplinePrismKind::intersect(s, 1, kKind, ray, hit); };
        const auto occluded = [&](const auto& ray, std::size_t) { return SplinePrismKind::occluded(s, 1, ray); };
        check_packets_match_scalar(target, {83ull}, kKind, kernel, occluded, 5000);
    }
}

TEST_CASE("make_spline_prism: rejects bad prisms, with the rule broken") {
    const auto fails = [](const Profile& p, ProfileSpline spline, ProfileSweep sweep, double lo, double hi,
                          const char* what) {
        try {
            make_spline_prism(p, spline, sweep, lo, hi, Affine3::identity());
            FAIL("accepted: " << what);
        } catch (const std::invalid_argument& e) {
            CHECK_MESSAGE(std::string(e.what()).find(what) != std::string::npos, e.what());
        }
    };
    const Loop quad{{-1, 1}, {-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
    fails({quad}, ProfileSpline::quadratic, ProfileSweep::linear, 1, 1, "y_lo < y_hi");
    fails({quad}, ProfileSpline::quadratic, ProfileSweep::conic, -1, 1, "0 <= y_lo");
    fails({{{0, 0}, {1, 0}, {1, 1}}}, ProfileSpline::quadratic, ProfileSweep::linear, 0, 1, "at least 4 points");
    fails({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, ProfileSpline::cubic, ProfileSweep::linear, 0, 1, "at least 5 points");
    fails({{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 2}}}, ProfileSpline::cubic, ProfileSweep::linear, 0, 1,
          "point 3 must repeat point 1");
    fails({{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 2}, {1, 2}}}, ProfileSpline::bezier, ProfileSweep::linear, 0, 1,
          "groups of 4");
    Loop open = bezier_circle(1);
    open.back() = {0.9, 0};
    fails({open}, ProfileSpline::bezier, ProfileSweep::linear, 0, 1, "point 15 must repeat point 0");
    fails({{{0, 0}, {1, 0}, {2, 0}}}, ProfileSpline::linear, ProfileSweep::conic, 0, 1, "encloses no area");
    fails({}, ProfileSpline::cubic, ProfileSweep::linear, 0, 1, "at least one loop");
    CHECK_THROWS_AS(make_spline_prism({quad}, ProfileSpline::quadratic, ProfileSweep::linear, 0, 1, Affine3::scale({1, 0, 1})),
                    std::invalid_argument);
    // Ends within 1e-9 of the profile's size are joined.
    Loop nearly = bezier_circle(1);
    nearly.back() = {1 + 1e-12, 0};
    CHECK_NOTHROW(make_spline_prism({nearly}, ProfileSpline::bezier, ProfileSweep::linear, 0, 1, Affine3::identity()));
    // The bounds hold the swept solid: the conic one's top is the profile scaled by y_hi.
    const SplinePrismSoA::Row r =
        make_spline_prism({bezier_circle(1)}, ProfileSpline::bezier, ProfileSweep::conic, 0.5, 2, Affine3::identity());
    CHECK(r.bounds.lo.x <= -2);
    CHECK(r.bounds.hi.z >= 2);
    CHECK(r.bounds.lo.y <= 0.5);
    CHECK(r.bounds.hi.y >= 2);
}
