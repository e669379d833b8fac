// SPDX-License-Identifier: Apache-2.0
// tests/test_transform.cpp — affine transforms: composition and inversion, rejection of singular
// and non-finite matrices, and the normal rule: a non-uniformly scaled (and rotated) sphere and
// torus have kernel normals perpendicular to the transformed surface ((T^-1)^T n), while the
// naive T n is not.
#include "src/geometry/torus.hpp"
#include "src/geometry/transform.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

using namespace lanecast;

namespace {

double max_abs_diff(const Affine3& a, const Affine3& b) {
    double m = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) m = std::max(m, std::fabs(a.m[r][c] - b.m[r][c]));
    return m;
}

Vec3<double> unit(const Vec3<double>& v) { return v * (1.0 / std::sqrt(dot(v, v))); }

// Two unit tangents of a surface with object-space normal n at x, mapped to world by m.
void world_tangents(const Affine3& m, const Vec3<double>& n, Vec3<double>& t1, Vec3<double>& t2) {
    const Vec3<double> a = std::fabs(n.x) < 0.6 ? Vec3<double>{1, 0, 0} : Vec3<double>{0, 1, 0};
    const Vec3<double> u = unit(cross(n, a)), v = unit(cross(n, u));
    t1 = unit(m.vector(u));
    t2 = unit(m.vector(v));
}

const Affine3 kSquash = then(then(Affine3::scale({1, 3, 0.2}), Affine3::rotate({1, 2, 0.5}, 40)),
                             Affine3::translate({0.5, -1, 2}));

}  // namespace

TEST_CASE("Affine3: composition, inversion and rotation conventions") {
    const Affine3 m = then(then(Affine3::scale({2, 0.5, 3}), Affine3::rotate({1, 1, 0}, 33)), Affine3::translate({1, 2, 3}));
    CHECK(max_abs_diff(then(m, m.inverse()), Affine3::identity()) <= 1e-12);
    CHECK(max_abs_diff(then(m.inverse(), m), Affine3::identity()) <= 1e-12);
    const Vec3<double> p{0.3, -0.7, 1.1};
    const Vec3<double> q = m.point(p), back = m.inverse().point(q);
    CHECK(std::fabs(back.x - p.x) + std::fabs(back.y - p.y) + std::fabs(back.z - p.z) <= 1e-12);
    // then(a, b) applies a first.
    const Vec3<double> st = then(Affine3::scale({2, 2, 2}), Affine3::translate({1, 0, 0})).point({1, 0, 0});
    CHECK(st.x == doctest::Approx(3.0));
    const Vec3<double> z_to_x = Affine3::rotate({0, 1, 0}, 90).vector({0, 0, 1});
    CHECK(z_to_x.x == doctest::Approx(1.0));
    CHECK(std::fabs(z_to_x.z) <= 1e-12);
    const Affine3 xyz = Affine3::rotate_xyz({90, 90, 0});  // x first, then y
    const Vec3<double> y_img = xyz.vector({0, 1, 0});      // y -> z (about x) -> x (about y)
    CHECK(y_img.x == doctest::Approx(1.0));
    const Affine3 raw = Affine3::from_rows({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12});
    CHECK(raw.m[1][3] == 8);
}

TEST_CASE("Affine3: singular and non-finite transforms are rejected") {
    CHECK_FALSE(Affine3::scale({1, 0, 1}).invertible());
    CHECK_FALSE(Affine3::from_rows({1, 2, 3, 0, 2, 4, 6, 0, 0, 0, 1, 0}).invertible());  // rank 2
    CHECK_FALSE(Affine3::translate({std::numeric_limits<double>::quiet_NaN(), 0, 0}).invertible());
    CHECK_FALSE(Affine3::scale({std::numeric_limits<double>::infinity(), 1, 1}).invertible());
    CHECK(Affine3::scale({1e-8, 1e-8, 1e-8}).invertible());  // tiny but well conditioned
    CHECK(Affine3::scale({1e8, 1, 1}).invertible());
    CHECK_THROWS_AS(transform_normal(Affine3::scale({0, 1, 1}), {0, 1, 0}), std::invalid_argument);
    CHECK_THROWS_AS(sphere_as_quadric({0, 0, 0}, 1, Affine3::scale({1, 1, 0})), std::invalid_argument);
}

TEST_CASE("transform_plane: the normal stays perpendicular to the transformed plane") {
    const TransformedPlane p = transform_plane({0, 1, 0}, {1, 1, 0}, kSquash);
    // Two directions in the object plane x + y = 1, transformed.
    const Vec3<double> a = kSquash.vector({1, -1, 0}), b = kSquash.vector({0, 0, 1});
    CHECK(std::fabs(dot(p.normal, unit(a))) <= 1e-12);
    CHECK(std::fabs(dot(p.normal, unit(b))) <= 1e-12);
    CHECK(std::fabs(dot(p.normal, p.normal) - 1) <= 1e-12);
}

// The (T^-1)^T rule, through the float kernels: a sphere squashed to 1 x 3 x 0.2 and rotated.
TEST_CASE("EllipsoidKind::normal: a non-uniformly scaled sphere has normals perpendicular to its surface") {
    ClosedQuadricSoA table;
    table.resize(1);
    store_closed_quadric(table, 0, sphere_as_quadric({0, 0, 0}, 1.0, kSquash), 0);
    const Affine3 inv = kSquash.inverse();
    std::mt19937 rng(31);
    INFO("seed 31");
    std::uniform_real_distribution<float> u(-1, 1);
    int hits = 0, naive_fails = 0;
    double worst = 0;
    for (int i = 0; i < 5000; ++i) {
        const Vec3<float> o{u(rng) * 8, u(rng) * 8, -10};
        const Vec3<float> target{0.5f + u(rng), -1 + 2 * u(rng), 2 + 0.5f * u(rng)};
        const RayPacket<float> ray{o, target - o, 0.0f, 1e30f};
        HitPacket<float> h = no_hit(ray);
        EllipsoidKind::intersect(table, 0, 6, ray, h);
        if (h.kind == kMissKind) continue;
        ++hits;
        const Vec3<float> pf = point_at(ray.org, ray.dir, h.t);
        const Vec3<float> nf = EllipsoidKind::normal(table, 0, pf, h.u, h.v);
        const Vec3<double> n{nf.x, nf.y, nf.z};
        const Vec3<double> x = unit(inv.point({pf.x, pf.y, pf.z}));  // object-space point = its normal
        Vec3<double> t1, t2;
        world_tangents(kSquash, x, t1, t2);
        worst = std::max({worst, std::fabs(dot(n, t1)), std::fabs(dot(n, t2))});
        // The same rule in double, and the naive rule.
        const Vec3<double> rule = transform_normal(kSquash, x);
        CHECK(std::fabs(dot(rule, t1)) <= 1e-9);
        const Vec3<double> naive = unit(kSquash.vector(x));
        if (std::max(std::fabs(dot(naive, t1)), std::fabs(dot(naive, t2))) > 0.05) ++naive_fails;
    }
    CHECK(hits > 1000);
    CHECK(worst <= 2e-3);  // float hit point and coefficients; perpendicular to ~1e-3
    CHECK(naive_fails > hits / 2);
}

TEST_CASE("TorusKind::normal: a non-uniformly scaled torus has normals perpendicular to its surface") {
    const Affine3 m = then(Affine3::scale({1, 2.5, 0.4}), Affine3::rotate({0, 0, 1}, 30));
    TorusSoA table;
    table.resize(1);
    store_torus(table, 0, make_torus(1.0, 0.3, m), 0);
    const Affine3 inv = m.inverse();
    std::mt19937 rng(32);
    INFO("seed 32");
    std::uniform_real_distribution<float> u(-1, 1);
    int hits = 0, naive_fails = 0;
    double worst = 0;
    for (int i = 0; i < 5000; ++i) {
        const Vec3<float> o{u(rng) * 4, u(rng) * 4, -6};
        const Vec3<float> target{u(rng) * 1.3f, u(rng) * 1.3f, u(rng) * 0.5f};
        const RayPacket<float> ray{o, target - o, 0.0f, 1e30f};
        HitPacket<float> h = no_hit(ray);
        TorusKind::intersect(table, 0, 5, ray, h);
        if (h.kind == kMissKind) continue;
        ++hits;
        const Vec3<float> pf = point_at(ray.org, ray.dir, h.t);
        const Vec3<float> nf = TorusKind::normal(table, 0, pf, h.u, h.v);
        const Vec3<double> n{nf.x, nf.y, nf.z};
        const Vec3<double> x = inv.point({pf.x, pf.y, pf.z});
        const double q = std::sqrt(x.x * x.x + x.z * x.z);
        const Vec3<double> grad = unit(Vec3<double>{(q - 1) * x.x / q, x.y, (q - 1) * x.z / q});
        Vec3<double> t1, t2;
        world_tangents(m, grad, t1, t2);
        worst = std::max({worst, std::fabs(dot(n, t1)), std::fabs(dot(n, t2))});
        const Vec3<double> naive = unit(m.vector(grad));
        if (std::max(std::fabs(dot(naive, t1)), std::fabs(dot(naive, t2))) > 0.05) ++naive_fails;
    }
    CHECK(hits > 1000);
    CHECK(worst <= 2e-3);
    CHECK(naive_fails > hits / 4);
}

TEST_CASE("sphere_as_quadric: a transformed sphere is the ellipsoid through the transformed points") {
    const QuadricPrimitive q = sphere_as_quadric({1, 2, 3}, 0.5, kSquash);
    REQUIRE(q.closed);
    QuadricCoeffs<double> k{q.form[0], q.form[1], q.form[2], q.form[3], q.form[4],
                            q.form[5], q.form[6], q.form[7], q.form[8], q.form[9]};
    std::mt19937 rng(33);
    std::normal_distribution<double> g(0, 1);
    for (int i = 0; i < 100; ++i) {
        const Vec3<double> s = unit(Vec3<double>{g(rng), g(rng), g(rng)}) * 0.5 + Vec3<double>{1, 2, 3};
        const Vec3<double> w = kSquash.point(s) - q.center;
        CHECK(std::fabs(quadric_value(k, w)) <= 1e-10);
        CHECK(w.x + q.center.x >= q.bounds.lo.x);
        CHECK(w.y + q.center.y <= q.bounds.hi.y);
    }
    double s = 0;
    CHECK(is_similarity(then(Affine3::rotate({1, 2, 3}, 10), Affine3::scale({2, 2, 2})), s));
    CHECK(s == doctest::Approx(2.0));
    CHECK_FALSE(is_similarity(kSquash, s));
}

// ---- scene format: "quadric", "torus" and "transform" ------------------------------------------

namespace {

std::string scene_with_objects(const std::string& objects) {
    return R"({"lanecast": 1, "camera": {"eye": [0, 0, -5], "target": [0, 0, 0]},
               "materials": {"m": {"color": [1, 1, 1]}}, "lights": [], "objects": )" +
           objects + "}";
}

}  // namespace

TEST_CASE("compile: quadrics, tori and transformed objects land in the right kinds") {
    const scene::Description d = scene::parse_scene(scene_with_objects(R"([
        {"type": "quadric", "shape": "ellipsoid", "radii": [1, 2, 3], "material": "m"},
        {"type": "quadric", "shape": "cylinder", "radii": 1, "material": "m"},
        {"type": "quadric", "shape": "cone", "radii": [1, 1, 1], "material": "m",
         "clip": {"min": [-1, -1, -1], "max": [1, 1, 1]}},
        {"type": "quadric", "shape": "raw", "coefficients": [1, 0, 1, 0, 0, 0, 0, -1, 0, 0], "material": "m"},
        {"type": "quadric", "shape": "cylinder", "radii": 1, "material": "m",
         "clip": {"min": [-2, -1, -1], "max": [2, 1, 1]}},
        {"type": "torus", "major": 2, "minor": 0.5, "material": "m", "transform": [{"rotate": {"axis": [1, 0, 0], "angle": 90}}]},
        {"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m", "transform": [{"scale": 2}, {"translate": [1, 0, 0]}]},
        {"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m", "transform": [{"scale": [1, 2, 1]}]},
        {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "m", "transform": [{"rotate": [0, 0, 90]}]},
        {"type": "triangle", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "material": "m",
         "transform": [{"matrix": [1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0]}]}
    ])"), "shapes.json");
    const CompiledScene s = scene::compile(d);
    CHECK(table_of<QuadricKind>(s.tables).count == 2);         // cylinder, raw paraboloid
    CHECK(table_of<EllipsoidKind>(s.tables).count == 2);   // ellipsoid, the squashed sphere
    CHECK(table_of<ClippedQuadricKind>(s.tables).count == 1);  // cone
    CHECK(table_of<SlabClippedQuadricKind>(s.tables).count == 1);  // the cylinder: only its y slab cuts it
    CHECK(table_of<TorusKind>(s.tables).count == 1);
    const SphereSoA& spheres = table_of<SphereKind>(s.tables);
    REQUIRE(spheres.count == 1);  // a similarity keeps a sphere a sphere
    CHECK(spheres.center_x[0] == doctest::Approx(1.0));
    CHECK(spheres.radius[0] == doctest::Approx(2.0));
    const PlaneSoA& planes = table_of<PlaneKind>(s.tables);
    CHECK(planes.normal_x[0] == doctest::Approx(-1.0));  // +y rotated 90 degrees about z
    CHECK(table_of<TriangleKind>(s.tables).v1_x[0] == doctest::Approx(6.0));
    // The torus, rotated to the x-y plane, is hit along z through its tube at x = 2.
    const TorusSoA& tori = table_of<TorusKind>(s.tables);
    const RayPacket<float> ray{{2, 0, -5}, {0, 0, 1}, 0.0f, 1e30f};
    HitPacket<float> h = no_hit(ray);
    TorusKind::intersect(tori, 0, 5, ray, h);
    CHECK(h.t == doctest::Approx(4.5).epsilon(1e-5));
}

TEST_CASE("load_scene: bad quadrics, tori and transforms fail with positioned messages") {
    struct Bad {
        const char* objects;
        const char* message;
    };
    const Bad cases[] = {
        {R"([{"type": "quadric", "shape": "elipsoid", "radii": 1, "material": "m"}])", "did you mean 'ellipsoid'"},
        {R"([{"type": "quadric", "shape": "ellipsoid", "radii": [1, 0, 1], "material": "m"}])", "each radius must be > 0"},
        {R"([{"type": "quadric", "shape": "raw", "coefficients": [0,0,0,0,0,0,0,0,0,0], "material": "m"}])",
         "must not all be 0"},
        {R"([{"type": "quadric", "shape": "raw", "coefficients": [1, 2], "material": "m"}])", "needs 10 coefficients"},
        {R"([{"type": "quadric", "shape": "cone", "radii": 1, "clip": {"min": [0, 0, 0], "max": [1, 0, 1]}, "material": "m"}])",
         "min < max"},
        {R"([{"type": "torus", "major": 1, "minor": 1, "material": "m"}])", "spindle and horn tori are not supported"},
        {R"([{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m", "transform": [{"scale": [1, 0, 1]}]}])",
         "is singular"},
        {R"([{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m", "transform": [{"shear": 1}]}])",
         "unknown transform step 'shear'"},
        {R"([{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m",
              "transform": [{"matrix": [1, 2, 3, 0, 2, 4, 6, 0, 0, 0, 1, 0]}]}])", "is singular"},
        {R"([{"type": "torus", "major": 1, "minor": 0.5, "material": "m", "transform": [{"translate": [1, 2, 3], "scale": 2}]}])",
         "exactly one key"},
    };
    for (const Bad& b : cases) {
        INFO(std::string(b.objects));
        std::string message;
        try {
            (void)scene::parse_scene(scene_with_objects(b.objects), "bad.json");
        } catch (const scene::SceneError& e) {
            message = e.what();
        }
        CHECK(message.find(b.message) != std::string::npos);
        CHECK(message.find("bad.json:") == 0);
    }
}
