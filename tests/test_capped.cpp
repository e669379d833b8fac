// SPDX-License-Identifier: Apache-2.0
// tests/test_capped.cpp — the capped cylinder and cone (src/geometry/capped.hpp, cylinder.hpp,
// cone.hpp; src/shapes/cylinder.*, cone.*): known answers at float and double (walls, caps, rims,
// rays along the axis and from inside, open tubes, the apex), the world bounds holding the
// shape, float against the double instantiation on random rays, SIMD equals scalar float bit for
// bit (hits, contract, occlusion, normals) under an affine transform, the CSG leaf (the same
// surface as the kind, holes cut by it, SIMD equals scalar), and the scene side: loader and
// validate() checks and messages, compiled rows.
#include "src/geometry/cone.hpp"
#include "src/geometry/csg.hpp"
#include "src/geometry/cylinder.hpp"
#include "src/geometry/registry.hpp"
#include "src/render/surface.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "src/scene/validate.hpp"
#include "tests/lane_types.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <string>
#include <variant>

using namespace lanecast;
using namespace lanecast::test;

namespace {

constexpr std::int32_t kCylinder = kind_id<CylinderKind>;
constexpr std::int32_t kCone = kind_id<ConeKind>;

template <class Table>
Table table_of_one(const CappedPrimitive& p) {
    Table t;
    t.resize(1);
    t.set(0, capped_row(p), 0);
    return t;
}

template <class V>
RayPacket<V> ray_of(Vec3<double> o, Vec3<double> d, double t_min = 0.0, double t_max = 1e30) {
    using S = simd::scalar_t<V>;
    return {{V(S(o.x)), V(S(o.y)), V(S(o.z))}, {V(S(d.x)), V(S(d.y)), V(S(d.z))}, V(S(t_min)), V(S(t_max))};
}

template <class Kind, class V>
HitPacket<V> hit_of(const typename Kind::Table& s, const RayPacket<V>& ray) {
    HitPacket<V> h = no_hit(ray);
    Kind::intersect(s, 0, kind_id<Kind>, ray, h);
    return h;
}
template <class Kind, class V>
double t_of(const typename Kind::Table& s, const RayPacket<V>& ray) {
    const HitPacket<V> h = hit_of<Kind>(s, ray);
    return simd::all(hit_lanes(h)) ? double(simd::get(h.t, 0)) : -1.0;
}
template <class Kind, class V>
Vec3<double> normal_of(const typename Kind::Table& s, const RayPacket<V>& ray) {
    if constexpr (std::is_same_v<simd::scalar_t<V>, double>) {  // normals are computed in float lanes only
        const auto f = [](const V& x) { return float(simd::get(x, 0)); };
        return normal_of<Kind>(s, RayPacket<float>{{f(ray.org.x), f(ray.org.y), f(ray.org.z)},
                                                   {f(ray.dir.x), f(ray.dir.y), f(ray.dir.z)}, f(ray.t_min), f(ray.t_max)});
    } else {
    const HitPacket<V> h = hit_of<Kind>(s, ray);
    const Vec3<V> p = point_at(ray.org, ray.dir, h.t);
    const Vec3<V> n = Kind::normal(s, h.prim, p, h.u, h.v);
    return {double(simd::get(n.x, 0)), double(simd::get(n.y, 0)), double(simd::get(n.z, 0))};
    }
}
bool near(const Vec3<double>& a, const Vec3<double>& b, double tol = 1e-5) {
    return std::abs(a.x - b.x) < tol && std::abs(a.y - b.y) < tol && std::abs(a.z - b.z) < tol;
}

// The cylinder from (0, 0, 0) to (0, 2, 0) of radius 1, closed and open.
CappedPrimitive unit_cylinder(bool open) { return make_capped({0, 0, 0}, {0, 2, 0}, 1, 1, open, false, Affine3::identity()); }

}  // namespace

TEST_CASE_TEMPLATE("cylinder: known answers (walls, caps, inside, open, along the axis)", V, LANECAST_TEST_LANE_TYPES) {
    const CylinderSoA c = table_of_one<CylinderSoA>(unit_cylinder(false));
    const CylinderSoA o = table_of_one<CylinderSoA>(unit_cylinder(true));
    using K = CylinderKind;
    // The wall from outside, with its normal.
    CHECK(t_of<K>(c, ray_of<V>({0, 1, -5}, {0, 0, 1})) == doctest::Approx(4));
    CHECK(near(normal_of<K>(c, ray_of<V>({0, 1, -5}, {0, 0, 1})), {0, 0, -1}));
    // The caps, along the axis and off it, both ways, with a non-unit direction.
    CHECK(t_of<K>(c, ray_of<V>({0, 5, 0}, {0, -1, 0})) == doctest::Approx(3));
    CHECK(near(normal_of<K>(c, ray_of<V>({0, 5, 0}, {0, -1, 0})), {0, 1, 0}));
    CHECK(t_of<K>(c, ray_of<V>({0.5, -3, 0}, {0, 2, 0})) == doctest::Approx(1.5));
    CHECK(near(normal_of<K>(c, ray_of<V>({0.5, -3, 0}, {0, 2, 0})), {0, -1, 0}));
    // From inside: the exit (a refraction ray), through the wall and through a cap.
    CHECK(t_of<K>(c, ray_of<V>({0, 1, 0}, {1, 0, 0})) == doctest::Approx(1));
    CHECK(near(normal_of<K>(c, ray_of<V>({0, 1, 0}, {1, 0, 0})), {1, 0, 0}));
    CHECK(t_of<K>(c, ray_of<V>({0.2, 1, 0}, {0, 1, 0})) == doctest::Approx(1));
    // Misses: beside it, above it, pointing away, segment too short.
    CHECK(t_of<K>(c, ray_of<V>({1.5, 1, -5}, {0, 0, 1})) < 0);
    CHECK(t_of<K>(c, ray_of<V>({0, 2.5, -5}, {0, 0, 1})) < 0);
    CHECK(t_of<K>(c, ray_of<V>({0, 1, -5}, {0, 0, -1})) < 0);
    CHECK(t_of<K>(c, ray_of<V>({0, 1, -5}, {0, 0, 1}, 0, 3.9)) < 0);
    CHECK(simd::all(K::occluded(c, 0, ray_of<V>({0, 1, -5}, {0, 0, 1}, 0, 4.1))));
    CHECK(simd::none(K::occluded(c, 0, ray_of<V>({0, 1, -5}, {0, 0, 1}, 0, 3.9))));
    // Open: no caps; a ray down the axis passes, one through the open top meets the inner wall.
    CHECK(t_of<K>(o, ray_of<V>({0, 5, 0}, {0, -1, 0})) < 0);
    CHECK(t_of<K>(c, ray_of<V>({0, 3, 0}, {0.5, -1, 0})) == doctest::Approx(1));
    CHECK(t_of<K>(o, ray_of<V>({0, 3, 0}, {0.5, -1, 0})) == doctest::Approx(2));
    CHECK(near(normal_of<K>(o, ray_of<V>({0, 3, 0}, {0.5, -1, 0})), {1, 0, 0}));
    CHECK(t_of<K>(o, ray_of<V>({0, 1, -5}, {0, 0, 1})) == doctest::Approx(4));
    CHECK(t_of<K>(o, ray_of<V>({0, 1, -5}, {0, 0, 1}, 4.5)) == doctest::Approx(6));
    // A ray in the wall's own surface (a = b = c = 0 up to rounding) or a zero direction: no NaN.
    const HitPacket<V> zero = hit_of<K>(c, ray_of<V>({0, 1, -5}, {0, 0, 0}));
    CHECK(simd::none(hit_lanes(zero)));
}

TEST_CASE_TEMPLATE("cone: known answers (wall, apex, frustum caps, swapped ends, open)", V, LANECAST_TEST_LANE_TYPES) {
    using K = ConeKind;
    // Apex cone: base (0, 0, 0) radius 1, apex (0, 2, 0).
    const ConeSoA a = table_of_one<ConeSoA>(make_capped({0, 0, 0}, {0, 2, 0}, 1, 0, false, true, Affine3::identity()));
    CHECK(t_of<K>(a, ray_of<V>({0, 1, -5}, {0, 0, 1})) == doctest::Approx(4.5));
    // Normal of x^2 + z^2 = (1 - y / 2)^2 at (0, 1, -0.5): (0, 1/2 rho, z) ~ (0, 0.25, -0.5).
    CHECK(near(normal_of<K>(a, ray_of<V>({0, 1, -5}, {0, 0, 1})), normalize(Vec3<double>{0, 0.25, -0.5})));
    // Steeper than the generators, off the axis: the wall where rho = 0.2 (y = 1.6).
    CHECK(t_of<K>(a, ray_of<V>({0.2, 5, 0}, {0, -1, 0})) == doctest::Approx(3.4));
    // Down the axis: the apex, then (from inside) the base.
    CHECK(t_of<K>(a, ray_of<V>({0, 5, 0}, {0, -1, 0})) == doctest::Approx(3));
    CHECK(t_of<K>(a, ray_of<V>({0, 1, 0}, {0, -1, 0})) == doctest::Approx(1));
    CHECK(near(normal_of<K>(a, ray_of<V>({0, 1, 0}, {0, -1, 0})), {0, -1, 0}));
    // Past the apex (the other nappe of the double cone is not part of the shape).
    CHECK(t_of<K>(a, ray_of<V>({0, 3, -5}, {0, 0, 1})) < 0);
    CHECK(t_of<K>(a, ray_of<V>({0.1, 2.1, -5}, {0, 0, 1})) < 0);
    // Frustum base radius 1 -> cap radius 0.5 over height 1, and the same written cap first.
    for (const bool swapped : {false, true}) {
        CAPTURE(swapped);
        const ConeSoA f = table_of_one<ConeSoA>(swapped ? make_capped({0, 1, 0}, {0, 0, 0}, 0.5, 1, false, true, Affine3::identity())
                                                        : make_capped({0, 0, 0}, {0, 1, 0}, 1, 0.5, false, true, Affine3::identity()));
        CHECK(t_of<K>(f, ray_of<V>({0.25, 5, 0}, {0, -1, 0})) == doctest::Approx(4));
        CHECK(near(normal_of<K>(f, ray_of<V>({0.25, 5, 0}, {0, -1, 0})), {0, 1, 0}));
        CHECK(t_of<K>(f, ray_of<V>({0.75, 5, 0}, {0, -1, 0})) == doctest::Approx(4.5));  // wall at y = 0.5
        CHECK(t_of<K>(f, ray_of<V>({0.75, -5, 0}, {0, 1, 0})) == doctest::Approx(5));    // base cap
        CHECK(t_of<K>(f, ray_of<V>({0.95, 5, 0}, {0, -1, 0})) == doctest::Approx(4.9));
    }
    // Open: the apex cone's wall only; a ray up the axis from below meets the apex from inside.
    const ConeSoA o = table_of_one<ConeSoA>(make_capped({0, 0, 0}, {0, 2, 0}, 1, 0, true, true, Affine3::identity()));
    CHECK(t_of<K>(o, ray_of<V>({0.5, -5, 0}, {0, 1, 0})) == doctest::Approx(6));
    CHECK(t_of<K>(o, ray_of<V>({0, 1, -5}, {0, 0, 1})) == doctest::Approx(4.5));
    CHECK(t_of<K>(o, ray_of<V>({0, 1, -5}, {0, 0, 1}, 5)) == doctest::Approx(5.5));
}

TEST_CASE("make_capped: bounds hold the shape, bad values are refused") {
    const Affine3 m = then(then(Affine3::rotate({1, 2, 0.5}, 40), Affine3::scale({2, 0.5, 1.5})), Affine3::translate({1, -2, 3}));
    for (const bool cone : {false, true}) {
        const CappedPrimitive p = make_capped({0.2, -0.3, 0.1}, {0.5, 1.2, -0.4}, 0.8, cone ? 0.3 : 0.8, false, cone, m);
        // Points of the two rims, placed: inside the bounds.
        Rng rng(5);
        for (int k = 0; k < 2000; ++k) {
            const double a = rng.uniform(0.0, 6.283185307179586), y = rng.coin() ? 0.0 : 1.0;
            const double rho = 1 + p.slope * y;
            // canonical -> world: w = L^-1 x + center.
            const Vec3<double> w = p.to_object.inverse().vector({rho * std::cos(a), y, rho * std::sin(a)}) + p.center;
            CHECK(p.bounds.lo.x <= w.x);
            CHECK(p.bounds.lo.y <= w.y);
            CHECK(p.bounds.lo.z <= w.z);
            CHECK(p.bounds.hi.x >= w.x);
            CHECK(p.bounds.hi.y >= w.y);
            CHECK(p.bounds.hi.z >= w.z);
        }
    }
    CHECK_THROWS_AS(make_capped({0, 0, 0}, {0, 0, 0}, 1, 1, false, false, Affine3::identity()), std::invalid_argument);
    CHECK_THROWS_AS(make_capped({0, 0, 0}, {0, 1, 0}, 0, 0, false, true, Affine3::identity()), std::invalid_argument);
    CHECK_THROWS_AS(make_capped({0, 0, 0}, {0, 1, 0}, -1, 1, false, true, Affine3::identity()), std::invalid_argument);
    CHECK_THROWS_AS(make_capped({0, 0, 0}, {0, 1, 0}, 1, 1, false, false, Affine3::scale({1, 0, 1})), std::invalid_argument);
}

namespace {

// A sheared, non-uniformly scaled cylinder and cone (closed and open) and the ray target around them.
const Affine3 kPlacement = then(then(Affine3::rotate({1, 0.3, 0.2}, 35), Affine3::scale({1.5, 0.7, 1.1})),
                                Affine3::translate({0.3, -0.2, 0.5}));
CappedPrimitive placed(bool cone, bool open) {
    return make_capped({0, -0.8, 0}, {0.1, 0.9, 0.2}, 0.7, cone ? 0.25 : 0.7, open, cone, kPlacement);
}
RayTarget target_of(const CappedPrimitive& p) {
    const Bounds3f b = p.bounds;
    return {(b.lo + b.hi) * 0.5f, 0.5f * length(b.hi - b.lo), [p](Rng& rng) {
                // A point of the wall or a cap, placed.
                const double a = rng.uniform(0.0, 6.283185307179586);
                const int part = int(rng.below(3));
                const double y = part == 0 ? rng.uniform(0.0, 1.0) : part == 1 ? 0.0 : 1.0;
                const double rho = (1 + p.slope * y) * (part == 0 ? 1.0 : std::sqrt(rng.uniform(0.0, 1.0)));
                const Vec3<double> w = p.to_object.inverse().vector({rho * std::cos(a), y, rho * std::sin(a)}) + p.center;
                return Vec3<float>{float(w.x), float(w.y), float(w.z)};
            }};
}

template <class Kind>
void check_simd_matches_scalar(const CappedPrimitive& p, std::uint64_t seed) {
    const typename Kind::Table s = table_of_one<typename Kind::Table>(p);
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { Kind::intersect(s, 0, kind_id<Kind>, ray, hit); };
    const auto occluded = [&](const auto& ray, std::size_t) { return Kind::occluded(s, 0, ray); };
    check_packets_match_scalar(target_of(p), {seed, seed + 1}, kind_id<Kind>, kernel, occluded, 5000);
    check_occlusion_and_normals(target_of(p), seed + 2, kind_id<Kind>, kernel, occluded,
                                [&](const auto& q, const auto& prim, const auto& u, const auto& v) {
                                    return Kind::normal(s, prim, q, u, v);
                                });
}

// Float against the same kernel in double on random rays at the target: hit or miss agrees but
// for rays within rounding of a silhouette or rim, and t agrees to float precision.
template <class Kind>
void check_float_against_double(const CappedPrimitive& p, std::uint64_t seed) {
    const typename Kind::Table s = table_of_one<typename Kind::Table>(p);
    const RaySoA rays = make_rays(40'000, seed, target_of(p), RayMix::random_only);
    std::size_t disagree = 0, hits = 0, far = 0;
    for (std::size_t i = 0; i < rays.count; ++i) {
        const RayPacket<float> rf = load_rays<float>(rays, i);
        HitPacket<float> hf = no_hit(rf);
        Kind::intersect(s, 0, kind_id<Kind>, rf, hf);
        const RayPacket<double> rd = ray_as_double(rays, i);
        HitPacket<double> hd = no_hit(rd);
        Kind::intersect(s, 0, kind_id<Kind>, rd, hd);
        const bool a = hf.kind == kind_id<Kind>, b = hd.kind == kind_id<Kind>;
        disagree += a != b;
        if (a && b) {
            ++hits;
            far += std::abs(double(hf.t) - hd.t) > 1e-4 * (std::abs(hd.t) + 1);
        }
    }
    INFO("disagree " << disagree << ", far " << far << " of " << hits << " hits");
    CHECK(hits > 5000);
    CHECK(disagree <= rays.count / 2000);
    CHECK(far <= hits / 2000);
}

}  // namespace

TEST_CASE("cylinder and cone: SIMD equals scalar float bit for bit (hits, contract, occlusion, normals)") {
    check_simd_matches_scalar<CylinderKind>(placed(false, false), 31);
    check_simd_matches_scalar<CylinderKind>(placed(false, true), 34);
    check_simd_matches_scalar<ConeKind>(placed(true, false), 37);
    check_simd_matches_scalar<ConeKind>(placed(true, true), 40);
    // A cone written with equal radii is a cylinder through the cone kernel.
    check_simd_matches_scalar<ConeKind>(make_capped({0, 0, 0}, {0, 1, 0}, 0.5, 0.5, false, true, kPlacement), 43);
}

TEST_CASE("cylinder and cone: float agrees with the double instantiation") {
    check_float_against_double<CylinderKind>(placed(false, false), 51);
    check_float_against_double<CylinderKind>(placed(false, true), 52);
    check_float_against_double<ConeKind>(placed(true, false), 53);
    check_float_against_double<ConeKind>(placed(true, true), 54);
}

TEST_CASE("cylinder and cone: the normal is perpendicular to the placed surface") {
    // Under a non-uniform scale the naive normal (the object normal moved like a vector) is
    // wrong; L^T n is perpendicular to the wall's placed tangents (the axis direction of the
    // generator and the circle's tangent).
    for (const bool cone : {false, true}) {
        const CappedPrimitive p = placed(cone, false);
        const ConeSoA s = table_of_one<ConeSoA>(p);
        const Affine3 back = p.to_object.inverse();
        Rng rng(9);
        for (int k = 0; k < 200; ++k) {
            const double a = rng.uniform(0.0, 6.283185307179586), y = rng.uniform(0.1, 0.9), rho = 1 + p.slope * y;
            const Vec3<double> x{rho * std::cos(a), y, rho * std::sin(a)};
            const Vec3<double> tangent_circle = back.vector({-std::sin(a), 0, std::cos(a)});
            const Vec3<double> tangent_generator = back.vector({p.slope * std::cos(a), 1, p.slope * std::sin(a)});
            const Vec3<float> n = ConeKind::normal(s, std::int32_t(0), Vec3<float>{}, float(x.x), float(x.z));
            const Vec3<double> nd{n.x, n.y, n.z};
            CHECK(std::abs(dot(nd, normalize(tangent_circle))) < 1e-5);
            CHECK(std::abs(dot(nd, normalize(tangent_generator))) < 1e-5);
            // Outward: away from the axis point at that height.
            const Vec3<double> out = back.vector({std::cos(a), 0, std::sin(a)});
            CHECK(dot(nd, out) > 0);
        }
    }
}

// ---- as CSG leaves ------------------------------------------------------------------------------

namespace {

CsgSoA csg_of(const CsgNode& root) { return csg_table({make_csg(root)}, {0}); }

}  // namespace

TEST_CASE("csg: a capped cylinder or cone leaf is the same surface as the kind, and cuts holes") {
    // One leaf alone: the CSG kernel and the kind agree on hit or miss, t, and the normal's
    // direction, on random rays.
    for (const bool cone : {false, true}) {
        CAPTURE(cone);
        const CappedPrimitive p = placed(cone, false);
        const CsgSoA g = csg_of(csg_capped(p));
        const ConeSoA s = table_of_one<ConeSoA>(p);
        const RaySoA rays = make_rays(20'000, 61, target_of(p), RayMix::random_only);
        std::size_t disagree = 0, far = 0, hits = 0;
        for (std::size_t i = 0; i < rays.count; ++i) {
            const RayPacket<float> r = load_rays<float>(rays, i);
            HitPacket<float> hc = no_hit(r), hk = no_hit(r);
            CsgKind::intersect(g, 0, kind_id<CsgKind>, r, hc);
            ConeKind::intersect(s, 0, kCone, r, hk);
            const bool a = hc.kind == kind_id<CsgKind>, b = hk.kind == kCone;
            disagree += a != b;
            if (!a || !b) continue;
            ++hits;
            const Vec3<float> pc = point_at(r.org, r.dir, hc.t), pk = point_at(r.org, r.dir, hk.t);
            const Vec3<float> nc = CsgKind::normal(g, hc.prim, pc, hc.u, hc.v);
            const Vec3<float> nk = ConeKind::normal(s, hk.prim, pk, hk.u, hk.v);
            far += std::abs(hc.t - hk.t) > 1e-5f * (std::abs(hk.t) + 1) || dot(nc, nk) < 0.999f;
        }
        INFO("disagree " << disagree << ", far " << far << " of " << hits);
        CHECK(hits > 2000);
        CHECK(disagree <= 10);
        CHECK(far <= hits / 1000);
    }
    // A box with a cylinder and a cone taken out of it: rays down the holes pass, rays beside
    // them hit the top; a ray across meets the hole's wall with the normal pointing into it.
    using O = CsgNode::Op;
    CsgNode diff;
    diff.op = O::difference;
    diff.children = {csg_box({-2, -1, -1}, {2, 1, 1}, Affine3::identity()),
                     csg_capped(make_capped({-1, -2, 0}, {-1, 2, 0}, 0.5, 0.5, false, false, Affine3::identity())),
                     csg_capped(make_capped({1, -1.5, 0}, {1, 1.5, 0}, 0.6, 0.2, false, true, Affine3::identity()))};
    const CsgSoA g = csg_of(diff);
    const auto t_at = [&](Vec3<double> o, Vec3<double> d) {
        const RayPacket<float> r = ray_of<float>(o, d);
        HitPacket<float> h = no_hit(r);
        CsgKind::intersect(g, 0, kind_id<CsgKind>, r, h);
        return h.kind == kind_id<CsgKind> ? double(h.t) : -1.0;
    };
    CHECK(t_at({-1, 5, 0}, {0, -1, 0}) < 0);
    CHECK(t_at({1, 5, 0}, {0, -1, 0}) < 0);
    CHECK(t_at({-0.2, 5, 0}, {0, -1, 0}) == doctest::Approx(4));
    // The cone's radius is 0.6 - 0.4 (2.5 / 3) = 0.267 at the top face (y = 1), wider below.
    CHECK(t_at({1.3, 5, 0}, {0, -1, 0}) == doctest::Approx(4));
    CHECK(t_at({1.2, 5, 0}, {0, -1, 0}) < 0);
    // Starting in the cylinder's hole, going +x: the hole's wall at x = -0.5, normal -x (into the hole).
    const RayPacket<float> r = ray_of<float>({-1, 0, 0}, {1, 0, 0});
    HitPacket<float> h = no_hit(r);
    CsgKind::intersect(g, 0, kind_id<CsgKind>, r, h);
    REQUIRE(h.kind == kind_id<CsgKind>);
    CHECK(h.t == doctest::Approx(0.5));
    const Vec3<float> n = CsgKind::normal(g, h.prim, point_at(r.org, r.dir, h.t), h.u, h.v);
    CHECK(n.x == doctest::Approx(-1).epsilon(1e-5));
    // SIMD equals scalar on the whole object.
    const Bounds3f b = CsgKind::bounds(g, 0);
    const RayTarget target{(b.lo + b.hi) * 0.5f, 0.5f * length(b.hi - b.lo), [b](Rng& rng) {
                               return Vec3<float>{float(rng.uniform(b.lo.x, b.hi.x)), float(rng.uniform(b.lo.y, b.hi.y)),
                                                  float(rng.uniform(b.lo.z, b.hi.z))};
                           }};
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { CsgKind::intersect(g, 0, kind_id<CsgKind>, ray, hit); };
    const auto occluded = [&](const auto& ray, std::size_t) { return CsgKind::occluded(g, 0, ray); };
    check_packets_match_scalar(target, {71ull}, kind_id<CsgKind>, kernel, occluded, 5000);
    check_occlusion_and_normals(target, 72, kind_id<CsgKind>, kernel, occluded,
                                [&](const auto& q, const auto& prim, const auto& u, const auto& v) {
                                    return CsgKind::normal(g, prim, q, u, v);
                                });
}

// ---- the scene side -----------------------------------------------------------------------------

namespace {

std::string scene_with(const std::string& objects) {
    return R"({"lanecast": 1, "camera": {"eye": [0, 3, -6], "target": [0, 0, 0]},
 "materials": {"m": {"color": [0.8, 0.8, 0.8]}},
 "lights": [{"type": "point", "position": [2, 5, -3]}],
 "objects": [)" + objects + "]}";
}

std::string load_error(const std::string& objects) {
    try {
        const scene::Description d = scene::parse_scene(scene_with(objects), "capped.json");
        (void)scene::compile(d);
    } catch (const scene::SceneError& e) {
        return e.where().path + ": " + e.what();
    }
    return "(no error)";
}

// The error names the value's path first and says the message (after the file, line and column).
bool refused(const std::string& got, const std::string& path, const std::string& message) {
    INFO("got: " << got);
    return got.rfind(path + ": ", 0) == 0 && got.find(message) != std::string::npos;
}

}  // namespace

TEST_CASE("cylinder and cone: the loader reads them, compile lays out one row each") {
    const scene::Description d = scene::parse_scene(
        scene_with(R"({"type": "cylinder", "material": "m", "base": [0, 0, 0], "cap": [0, 2, 0], "radius": 0.5},
                      {"type": "cylinder", "material": "m", "base": [1, 0, 0], "cap": [1, 0, 2], "radius": 0.25, "open": true},
                      {"type": "cone", "material": "m", "base": [0, 0, 0], "base_radius": 0, "cap": [0, 1, 0], "cap_radius": 1,
                       "transform": [{"translate": [2, 0, 0]}]},
                      {"type": "csg", "operation": "difference", "material": "m", "children": [
                        {"type": "box", "min": [-1, -1, -1], "max": [1, 1, 1]},
                        {"type": "cylinder", "base": [0, -2, 0], "cap": [0, 2, 0], "radius": 0.5},
                        {"type": "cone", "base": [0, -2, 0], "base_radius": 0.5, "cap": [0, 2, 0], "cap_radius": 0.1,
                         "transform": [{"rotate": [90, 0, 0]}]}]})"),
        "capped.json");
    REQUIRE(std::holds_alternative<scene::CylinderDesc>(d.objects[0].shape));
    REQUIRE(std::holds_alternative<scene::ConeDesc>(d.objects[2].shape));
    CHECK(std::get<scene::CylinderDesc>(d.objects[1].shape).open);
    const CompiledScene s = scene::compile(d);
    const CylinderSoA& c = table_of<CylinderKind>(s.tables);
    const ConeSoA& k = table_of<ConeKind>(s.tables);
    REQUIRE(c.count == 2);
    REQUIRE(k.count == 1);
    CHECK(c.open[0] == 0);
    CHECK(c.open[1] == 1);
    CHECK(s.row_owner[kCylinder][1] == 1);
    CHECK(s.row_owner[kCone][0] == 2);
    // The cone's wider end (the cap, radius 1) becomes the frame's base: slope -1 (an apex).
    CHECK(k.slope[0] == doctest::Approx(-1));
    CHECK(k.center_x[0] == doctest::Approx(2));
    CHECK(k.center_y[0] == doctest::Approx(1));
    const CsgSoA& g = table_of<CsgKind>(s.tables);
    REQUIRE(g.count == 1);
    CHECK(g.leaf_count[0] == 3);
    CHECK(g.leaf_solid[1] == kCsgCapped);
    CHECK(g.leaf_solid[2] == kCsgCapped);
}

TEST_CASE("cylinder and cone: refused values, with the loader's and validate()'s messages alike") {
    const char* cyl = R"({"type": "cylinder", "material": "m", "base": [0, 0, 0], )";
    CHECK(refused(load_error(std::string(cyl) + R"("cap": [0, 0, 0], "radius": 1})"), "objects[0].cap", "a cylinder's cap must differ from its base"));
    CHECK(refused(load_error(std::string(cyl) + R"("cap": [0, 1, 0], "radius": 0})"), "objects[0].radius", "radius must be > 0, got 0"));
    CHECK(refused(load_error(std::string(cyl) + R"("cap": [0, 1, 0], "radius": 1, "open": 1})"), "objects[0].open", "expected true or false, got an integer"));
    CHECK(refused(load_error(R"({"type": "cone", "material": "m", "base": [0, 0, 0], "base_radius": 0, "cap": [0, 1, 0], "cap_radius": 0})"), "objects[0].cap_radius", "a cone needs a radius > 0 at one end"));
    CHECK(refused(load_error(R"({"type": "cone", "material": "m", "base": [0, 0, 0], "base_radius": -1, "cap": [0, 1, 0], "cap_radius": 1})"), "objects[0].base_radius", "base_radius must be >= 0, got -1"));
    const std::string open_child = load_error(
        R"({"type": "csg", "operation": "union", "material": "m", "children": [
             {"type": "cylinder", "base": [0, 0, 0], "cap": [0, 1, 0], "radius": 1, "open": true}]})");
    CHECK(refused(open_child, "objects[0].children[0]", "an open cylinder encloses no volume: a csg child must be closed"));
    // validate() on descriptions built in code: the same paths and messages.
    scene::Description d = scene::parse_scene(
        scene_with(R"({"type": "cylinder", "material": "m", "base": [0, 0, 0], "cap": [0, 1, 0], "radius": 1},
                      {"type": "cone", "material": "m", "base": [0, 0, 0], "base_radius": 1, "cap": [0, 1, 0], "cap_radius": 0})"),
        "capped.json");
    const auto message = [&](const std::function<void()>& f) {
        try {
            f();
        } catch (const scene::SceneError& e) {
            return e.where().path + ": " + e.what();
        }
        return std::string("(no error)");
    };
    CHECK(message([&] { scene::validate(d); }) == "(no error)");
    std::get<scene::CylinderDesc>(d.objects[0].shape).cap = {0, 0, 0};
    CHECK(refused(message([&] { scene::validate(d); }), "objects[0].cap", "a cylinder's cap must differ from its base"));
    std::get<scene::CylinderDesc>(d.objects[0].shape).cap = {0, 1, 0};
    std::get<scene::ConeDesc>(d.objects[1].shape).base_radius = 0;
    CHECK(refused(message([&] { scene::validate(d); }), "objects[1].cap_radius", "a cone needs a radius > 0 at one end"));
}

TEST_CASE("csg: each child's surface shows its own material, or its nearest ancestor's") {
    // A box (no material: the object's, red) united with a CSG union (green) holding a sphere
    // (no material: green), minus a cylinder (blue): the hole's wall is blue.
    const scene::Description d = scene::parse_scene(
        R"({"lanecast": 1, "camera": {"eye": [0, 3, -6], "target": [0, 0, 0]},
 "materials": {"red": {"color": [1, 0, 0]}, "green": {"color": [0, 1, 0]}, "blue": {"color": [0, 0, 1]}},
 "lights": [{"type": "point", "position": [2, 5, -3]}],
 "objects": [{"type": "csg", "operation": "difference", "material": "red", "children": [
   {"type": "csg", "operation": "union", "children": [
     {"type": "box", "min": [-1, -1, -1], "max": [1, 1, 1]},
     {"type": "csg", "operation": "union", "material": "green", "children": [
       {"type": "sphere", "center": [1.5, 0, 0], "radius": 0.8}]}]},
   {"type": "cylinder", "base": [0, -2, 0], "cap": [0, 2, 0], "radius": 0.3, "material": "blue"}]}]})",
        "materials.json");
    const CompiledScene s = scene::compile(d);
    REQUIRE(table_of<CsgKind>(s.tables).count == 1);
    const auto material_at = [&](Vec3<double> o, Vec3<double> dir) {
        const RayPacket<float> r = ray_of<float>(o, dir);
        HitPacket<float> h = no_hit(r);
        CsgKind::intersect(table_of<CsgKind>(s.tables), 0, kind_id<CsgKind>, r, h);
        REQUIRE(h.kind == kind_id<CsgKind>);
        return surface_at(s.tables, r, h).material;
    };
    CHECK(material_at({0.7, 5, 0}, {0, -1, 0}) == 0);   // the box's top: red
    CHECK(material_at({0, 0, 0}, {1, 0, 0}) == 2);      // the hole's wall: blue
    CHECK(material_at({5, 0, 0}, {-1, 0, 0}) == 1);     // the sphere: green, from its parent
    CHECK(material_at({0.7, 0, -5}, {0, 0, 1}) == 0);   // the box's front: red
    // Effects planning sees the children's materials (validate() checks their indices).
    scene::Description bad = d;
    auto& outer = std::get<scene::CsgDesc>(bad.objects[0].shape);
    outer.children[1].material = 7;
    bool refused_index = false;
    try {
        scene::validate(bad);
    } catch (const scene::SceneError& e) {
        refused_index = e.where().path == "objects[0].children[1].material" &&
                        std::string(e.what()).find("material index 7 is out of range") != std::string::npos;
    }
    CHECK(refused_index);
}
