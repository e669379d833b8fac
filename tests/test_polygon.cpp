// SPDX-License-Identifier: Apache-2.0
// tests/test_polygon.cpp — ray/polygon kernels (src/geometry/polygon.hpp): known answers for
// convex, concave, self-intersecting and holed polygons; points level with a vertex (the case a
// closed straddle rule gets wrong, checked to fail with that rule); agreement with an independent
// double-precision point-in-polygon oracle; SIMD == scalar float bit for bit with the hit-record
// contract on adversarial rays; transformed polygons; construction errors; and the polygon scene
// rendered bit-identically by both backends.
#include "src/geometry/registry.hpp"
#include "src/render/render_image.hpp"
#include "src/scene/acceleration.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "tests/oracle.hpp"
#include "tests/render_fixture.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace lanecast;
using namespace lanecast::test;

namespace {

using Loops = std::vector<std::vector<Vec3<double>>>;
constexpr std::int32_t kKind = kind_id<PolygonKind>;

// Loops in the plane z = 0 from (x, y) pairs.
std::vector<Vec3<double>> loop_xy(const std::vector<std::pair<double, double>>& xy) {
    std::vector<Vec3<double>> v;
    for (const auto& [x, y] : xy) v.push_back({x, y, 0});
    return v;
}
PolygonSoA table_of_one(const Loops& loops, const Affine3& m = Affine3::identity()) {
    return polygon_table({make_polygon(loops, m)}, {0});
}

// Does a ray from (x, y, -5) along +z hit polygon 0 of the table? (t, u, v through *out.)
template <class V = float>
bool hits_at(const PolygonSoA& s, double x, double y, HitPacket<V>* out = nullptr) {
    using S = simd::scalar_t<V>;
    const RayPacket<V> ray{{V(S(x)), V(S(y)), V(S(-5))}, {V(0), V(0), V(1)}, V(0), V(S(1e30))};
    HitPacket<V> h = no_hit(ray);
    intersect_polygon(s, 0, kKind, ray, h);
    if (out) *out = h;
    const bool hit = simd::all(hit_lanes(h));
    CHECK(hit == simd::all(occluded_polygon(s, 0, ray)));
    return hit;
}

const Loops kSquare = {loop_xy({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})};
// An L: the square [0, 2]^2 without its upper right quarter.
const Loops kEll = {loop_xy({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}})};
// A pentagram drawn as one self-intersecting loop: the even-odd rule leaves the centre open.
Loops pentagram() {
    std::vector<std::pair<double, double>> p;
    for (int k = 0; k < 5; ++k) {
        const double a = 1.5707963267948966 + k * 4 * 3.141592653589793 / 5;
        p.push_back({std::cos(a), std::sin(a)});
    }
    return {loop_xy(p)};
}
// A frame: outer square, a hole, and an island inside the hole.
const Loops kFrame = {loop_xy({{-3, -3}, {3, -3}, {3, 3}, {-3, 3}}), loop_xy({{-2, -2}, {-2, 2}, {2, 2}, {2, -2}}),
                      loop_xy({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})};
// A diamond: vertices level with interior points in both frame directions.
const Loops kDiamond = {loop_xy({{0, -1}, {1, 0}, {0, 1}, {-1, 0}})};

// Independent oracle: even-odd crossing in double on the polygon's loops projected by dropping
// the normal's dominant axis (POV-Ray's projection, not lanecast's frame), with the half-open
// rule; `closed` counts an edge when min y <= py <= max y instead (the naive rule).
bool oracle_inside(const Loops& loops, const Affine3& m, const Vec3<double>& p, bool closed = false) {
    const PolygonPrimitive g = make_polygon(loops, m);
    const Vec3<double> an{std::fabs(g.normal.x), std::fabs(g.normal.y), std::fabs(g.normal.z)};
    const int drop = (an.x >= an.y && an.x >= an.z) ? 0 : (an.y >= an.z ? 1 : 2);
    const auto proj = [&](const Vec3<double>& q) {
        const double c[3] = {q.x, q.y, q.z};
        return std::pair<double, double>{c[(drop + 1) % 3], c[(drop + 2) % 3]};
    };
    const auto [px, py] = proj(p);
    bool odd = false;
    for (const auto& loop : loops)
        for (std::size_t k = 0; k < loop.size(); ++k) {
            const auto [x0, y0] = proj(m.point(loop[k]));
            const auto [x1, y1] = proj(m.point(loop[(k + 1) % loop.size()]));
            const bool straddles = closed ? (std::min(y0, y1) <= py && py <= std::max(y0, y1) && y0 != y1)
                                          : ((y0 > py) != (y1 > py));
            if (straddles && px < x0 + (py - y0) * (x1 - x0) / (y1 - y0)) odd = !odd;
        }
    return odd;
}

}  // namespace

TEST_CASE_TEMPLATE("intersect_polygon: known answers on a square", V, float, LANECAST_TEST_PACKET_TYPES) {
    const PolygonSoA s = table_of_one(kSquare);
    HitPacket<V> h{V(0), V(0), V(0), simd::index_of<V>(0), simd::index_of<V>(0)};
    CHECK(hits_at<V>(s, 0.3, 0.2, &h));
    CHECK(double(simd::get(h.t, 0)) == 5.0);
    CHECK(simd::get(h.kind, 0) == kKind);
    CHECK(simd::get(h.prim, 0) == 0);
    // u, v: the point's coordinates in the polygon frame (origin at the centroid, unit axes).
    CHECK(std::hypot(double(simd::get(h.u, 0)), double(simd::get(h.v, 0))) == doctest::Approx(std::hypot(0.3, 0.2)));
    CHECK_FALSE(hits_at<V>(s, 1.2, 0.0));
    CHECK_FALSE(hits_at<V>(s, 0.0, -1.01));
    CHECK(hits_at<V>(s, 0.99, -0.99));
    // The normal is +z: the loop winds counter-clockwise seen from +z.
    const Vec3<V> n = PolygonKind::normal(s, simd::index_of<V>(0), Vec3<V>{V(0), V(0), V(0)}, V(0), V(0));
    CHECK(double(simd::get(n.z, 0)) == 1.0);
    // Parallel to the plane, in the plane, behind the origin, beyond t_max: no hit.
    using S = simd::scalar_t<V>;
    const auto miss = [&](Vec3<double> o, Vec3<double> d, double t_max) {
        const RayPacket<V> ray{{V(S(o.x)), V(S(o.y)), V(S(o.z))}, {V(S(d.x)), V(S(d.y)), V(S(d.z))}, V(0), V(S(t_max))};
        HitPacket<V> hh = no_hit(ray);
        intersect_polygon(s, 0, kKind, ray, hh);
        return simd::none(hit_lanes(hh)) && simd::none(occluded_polygon(s, 0, ray));
    };
    CHECK(miss({0, 0, -1}, {1, 0, 0}, 1e30));
    CHECK(miss({0, 0, 0}, {1, 0, 0}, 1e30));
    CHECK(miss({0, 0, 1}, {0, 0, 1}, 1e30));
    CHECK(miss({0, 0, -5}, {0, 0, 1}, 4.9));
    CHECK_FALSE(miss({0, 0, -5}, {0, 0, 1}, 5.0));  // inclusive t_max
}

TEST_CASE("intersect_polygon: concave, self-intersecting and holed polygons (even-odd rule)") {
    const PolygonSoA ell = table_of_one(kEll);
    CHECK(hits_at(ell, 0.5, 0.5));
    CHECK(hits_at(ell, 1.5, 0.5));
    CHECK(hits_at(ell, 0.5, 1.5));
    CHECK_FALSE(hits_at(ell, 1.5, 1.5));  // the notch
    const PolygonSoA star = table_of_one(pentagram());
    CHECK_FALSE(hits_at(star, 0.0, 0.0));  // the centre: crossed twice
    CHECK(hits_at(star, 0.0, 0.75));       // a point of the star
    const PolygonSoA frame = table_of_one(kFrame);
    CHECK(hits_at(frame, 2.5, 0.0));
    CHECK_FALSE(hits_at(frame, 1.5, 0.0));  // in the hole
    CHECK(hits_at(frame, 0.0, 0.0));        // on the island
    CHECK_FALSE(hits_at(frame, 3.5, 0.0));
}

TEST_CASE("intersect_polygon: points level with a vertex are counted once (the closed rule fails)") {
    const PolygonSoA s = table_of_one(kDiamond);
    // Along both axes of the diamond, whatever the polygon frame is: one of them is level with a
    // vertex in the frame's crossing direction.
    int naive_wrong = 0;
    for (double c : {-0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75}) {
        CHECK(hits_at(s, c, 0.0));
        CHECK(hits_at(s, 0.0, c));
        naive_wrong += !oracle_inside(kDiamond, Affine3::identity(), {c, 0, 0}, true);
        naive_wrong += !oracle_inside(kDiamond, Affine3::identity(), {0, c, 0}, true);
    }
    for (double c : {-1.25, 1.25}) {
        CHECK_FALSE(hits_at(s, c, 0.0));
        CHECK_FALSE(hits_at(s, 0.0, c));
    }
    // The test has teeth: the closed straddle rule misclassifies some of these inside points.
    CHECK(naive_wrong > 0);
}

TEST_CASE("intersect_polygon: agrees with a double-precision oracle away from the edges") {
    // Tilted, non-uniformly scaled copies of the test polygons; points sampled on each plane.
    const Affine3 m = then(then(Affine3::scale({1.5, 0.7, 1.0}), Affine3::rotate({1, 2, 3}, 50)),
                           Affine3::translate({4, -2, 7}));
    Rng rng(71);
    std::size_t tested = 0;
    for (const Loops& loops : {kSquare, kEll, pentagram(), kFrame, kDiamond}) {
        const PolygonPrimitive g = make_polygon(loops, m);
        const PolygonSoA s = polygon_table({g}, {0});
        // Edge endpoints in world space, for the distance-to-edge exclusion.
        std::vector<std::pair<Vec3<double>, Vec3<double>>> edges;
        for (const auto& loop : loops)
            for (std::size_t k = 0; k < loop.size(); ++k) edges.push_back({m.point(loop[k]), m.point(loop[(k + 1) % loop.size()])});
        for (int n = 0; n < 4000; ++n) {
            const double a = rng.uniform(-1.3f, 1.3f) * (g.rect_hi_a - g.rect_lo_a) + 0.5 * (g.rect_hi_a + g.rect_lo_a);
            const double b = rng.uniform(-1.3f, 1.3f) * (g.rect_hi_b - g.rect_lo_b) + 0.5 * (g.rect_hi_b + g.rect_lo_b);
            const Vec3<double> p = g.origin + g.u * a + g.v * b;
            double near = 1e30;
            for (const auto& [e0, e1] : edges) {
                const Vec3<double> d = e1 - e0;
                const double f = std::clamp(dot(p - e0, d) / dot(d, d), 0.0, 1.0);
                near = std::min(near, length(p - (e0 + d * f)));
            }
            if (near < 1e-4) continue;
            // A ray towards p from 3 units off the plane, at a slant.
            const Vec3<double> dir = normalize(g.normal * -1.0 + g.u * 0.3 - g.v * 0.2);
            const Vec3<double> o = p - dir * 3.0;
            const RayPacket<float> ray{{float(o.x), float(o.y), float(o.z)}, {float(dir.x), float(dir.y), float(dir.z)}, 0.0f, 1e30f};
            HitPacket<float> h = no_hit(ray);
            intersect_polygon(s, 0, kKind, ray, h);
            INFO("point " << p.x << ", " << p.y << ", " << p.z);
            CHECK(hit_lanes(h) == oracle_inside(loops, m, p));
            ++tested;
        }
    }
    CHECK(tested > 15000);
}

TEST_CASE("intersect_polygon: SIMD equals scalar float bit for bit, and the hit contract holds") {
    const Affine3 m = then(Affine3::rotate({0.3, 1, 0.2}, 35), Affine3::translate({0.5, 0.2, 1}));
    const PolygonPrimitive g = make_polygon(kFrame, m);
    const PolygonSoA s = polygon_table({g}, {0});
    const RayTarget target{Vec3<float>{float(g.origin.x), float(g.origin.y), float(g.origin.z)}, 4.5f, [g](Rng& rng) {
                               const Vec3<double> p = g.origin + g.u * double(rng.uniform(-3.2f, 3.2f)) +
                                                      g.v * double(rng.uniform(-3.2f, 3.2f));
                               return Vec3<float>{float(p.x), float(p.y), float(p.z)};
                           }};
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { intersect_polygon(s, 0, kKind, ray, hit); };
    const auto occluded = [&](const auto& ray, std::size_t) { return occluded_polygon(s, 0, ray); };
    check_packets_match_scalar(target, {21ull, 22ull}, kKind, kernel, occluded, 10000);
}

TEST_CASE("make_polygon: transforms, normals and bounds") {
    // A square in z = 0 under a non-uniform scale and a rotation: the normal is (M^-1)^T n
    // normalised, the plane holds the transformed vertices, and the bounds hold them too.
    const Affine3 m = then(then(Affine3::scale({2, 0.5, 3}), Affine3::rotate({1, 1, 0}, 40)), Affine3::translate({1, 2, 3}));
    const PolygonPrimitive g = make_polygon(kSquare, m);
    const Vec3<double> e1 = m.point({1, -1, 0}) - m.point({-1, -1, 0});
    const Vec3<double> e2 = m.point({-1, 1, 0}) - m.point({-1, -1, 0});
    const Vec3<double> expect = normalize(cross(e1, e2));
    CHECK(dot(g.normal, expect) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(std::fabs(dot(g.u, g.normal)) < 1e-12);
    CHECK(std::fabs(dot(g.v, g.normal)) < 1e-12);
    for (const auto& v : kSquare[0]) {
        const Vec3<double> w = m.point(v);
        CHECK(std::fabs(dot(g.normal, w) - g.offset) < 1e-12);
        CHECK(g.bounds.lo.x <= w.x);
        CHECK(w.z <= g.bounds.hi.z);
    }
    CHECK(g.edges.size() == 4);
    // The loops' orientation does not matter to the fill; the first loop's sets the normal.
    const Loops reversed = {{kSquare[0][3], kSquare[0][2], kSquare[0][1], kSquare[0][0]}};
    CHECK(make_polygon(reversed, Affine3::identity()).normal.z == -1.0);
}

TEST_CASE("make_polygon: rejects bad polygons, naming the loop and the vertex") {
    const auto error = [](const Loops& loops) -> std::pair<std::size_t, std::size_t> {
        try {
            make_polygon(loops, Affine3::identity());
        } catch (const PolygonError& e) {
            return {e.loop, e.vertex};
        }
        return {999, 999};
    };
    CHECK(error({}).first == 0);
    CHECK(error({loop_xy({{0, 0}, {1, 0}})}) == std::pair<std::size_t, std::size_t>{0, PolygonError::kNoVertex});
    CHECK(error({kSquare[0], loop_xy({{0, 0}, {1, 0}})}).first == 1);
    CHECK(error({loop_xy({{0, 0}, {1, 0}, {2, 0}})}).first == 0);  // collinear: no area
    CHECK(error({loop_xy({{0, 0}, {0, 0}, {0, 0}})}).first == 0);  // coincident
    Loops bent = {loop_xy({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 2}, {0, 1}})};
    bent[0][3].z = 0.01;  // one corner off the plane (reported as the vertex farthest off it)
    CHECK(error(bent) == std::pair<std::size_t, std::size_t>{0, 3});
    Loops hole_off = kFrame;
    hole_off[1][3].z = -0.5;  // a hole vertex off the plane
    CHECK(error(hole_off) == std::pair<std::size_t, std::size_t>{1, 3});
    Loops inf = kSquare;
    inf[0][1].x = std::numeric_limits<double>::infinity();
    CHECK(error(inf) == std::pair<std::size_t, std::size_t>{0, 1});
    CHECK_THROWS_AS(make_polygon(kSquare, Affine3::scale({1, 0, 1})), std::invalid_argument);
    // Within the tolerance (1e-6 of the extent) a vertex may be off the plane by rounding.
    Loops nearly = kSquare;
    nearly[0][2].z = 1e-9;
    CHECK_NOTHROW(make_polygon(nearly, Affine3::identity()));
}

TEST_CASE("render_image: the polygon scene is bit-identical with the scalar and the SIMD backend") {
    scene::Description d = scene::load_scene(std::string(LANECAST_SOURCE_DIR) + "/scenes/polygons.json");
    d.image.width = 200;
    d.image.height = 113;
    CompiledScene s = scene::compile(d);
    build_bvh_into(s);
    CHECK(table_of<PolygonKind>(s.tables).count == 5);
    const Framebuffer simd_fb = testing::render_frame(s, Backend::simd, 2);
    const Framebuffer scalar_fb = testing::render_frame(s, Backend::scalar, 1);
    CHECK(testing::same_bits(simd_fb.rgb, scalar_fb.rgb));
    CHECK(testing::same_bits(simd_fb.depth, scalar_fb.depth));
    CHECK(simd_fb.hit == scalar_fb.hit);
    std::size_t polygon_pixels = 0;
    for (float v : simd_fb.rgb) REQUIRE(std::isfinite(v));
    for (std::size_t i = 0; i < simd_fb.hit.size(); ++i) polygon_pixels += simd_fb.hit[i] != 0;
    CHECK(polygon_pixels > 0);
}
