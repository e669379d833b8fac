// SPDX-License-Identifier: Apache-2.0
// tests/test_poly.cpp — polynomial surfaces (src/geometry/poly.hpp, src/geometry/polynomial.hpp,
// src/shapes/poly.hpp): the root isolation on univariate polynomials with known roots (simple,
// clustered, double), known answers for a sphere written as a poly (hits, misses, clipping,
// inside starts, t ranges, normals) at every lane type, a torus written as a poly against the
// torus kernel, SIMD equals scalar bit for bit on adversarial rays over surfaces of degree 3 to
// 8 in one table, and the scene side: both input forms, the loader's and validate()'s messages.
#include "src/geometry/poly.hpp"
#include "src/geometry/poly_algebra.hpp"
#include "src/geometry/registry.hpp"
#include "src/geometry/torus.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "src/scene/validate.hpp"
#include "tests/lane_types.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace lanecast;
using namespace lanecast::test;

namespace {

constexpr std::int32_t kKind = kind_id<PolyKind>;

struct Term {
    int i, j, k;
    double c;
};
std::vector<double> coefficients(int degree, const std::vector<Term>& terms) {
    std::vector<double> c(static_cast<std::size_t>(poly_term_count(degree)), 0.0);
    for (const Term& t : terms) c[static_cast<std::size_t>(poly_term_index(degree, t.i, t.j, t.k))] += t.c;
    return c;
}
PolySoA table_of(const std::vector<PolySoA::Row>& rows) {
    PolySoA s;
    s.resize(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) s.set(i, rows[i], static_cast<std::int32_t>(i));
    return s;
}

const std::vector<Term> kSphere{{2, 0, 0, 1}, {0, 2, 0, 1}, {0, 0, 2, 1}, {0, 0, 0, -1}};
PolySoA unit_sphere(const Vec3<double>& lo = {-1.5, -1.5, -1.5}, const Vec3<double>& hi = {1.5, 1.5, 1.5},
                    const Affine3& m = Affine3::identity()) {
    return table_of({make_poly(2, coefficients(2, kSphere), lo, hi, m)});
}

template <class V>
RayPacket<V> ray_of(Vec3<double> o, Vec3<double> d, double t_min = 0.0, double t_max = 1e30) {
    using S = simd::scalar_t<V>;
    return {{V(S(o.x)), V(S(o.y)), V(S(o.z))}, {V(S(d.x)), V(S(d.y)), V(S(d.z))}, V(S(t_min)), V(S(t_max))};
}
struct Probe {
    bool hit;
    double t;
};
template <class V>
Probe probe(const PolySoA& s, std::size_t i, const RayPacket<V>& r) {
    HitPacket<V> h = no_hit(r);
    PolyKind::intersect(s, i, kKind, r, h);
    const bool hit = simd::all(hit_lanes(h));
    CHECK(hit == simd::all(PolyKind::occluded(s, i, r)));
    return {hit, double(simd::get(h.t, 0))};
}

// sum c_k x^k with the given roots (monic, as coefficients of V).
template <class V, int D>
std::array<V, D + 1> from_roots(const std::array<double, D>& roots) {
    std::array<double, D + 1> c{};
    c[0] = 1;
    for (int r = 0; r < D; ++r) {
        for (int k = r + 1; k >= 1; --k) c[k] = c[k - 1] - roots[r] * c[k];
        c[0] = -roots[r] * c[0];
    }
    std::array<V, D + 1> out;
    for (int k = 0; k <= D; ++k) out[k] = V(static_cast<simd::scalar_t<V>>(c[k]));
    return out;
}
template <int D, class V>
PolyRoot<V> first_root(const std::array<V, D + 1>& c, double lo, double hi, bool touch = true) {
    V a[D + 1];
    for (int k = 0; k <= D; ++k) a[k] = c[k];
    using S = simd::scalar_t<V>;
    return polynomial_first_root<D>(a, V(S(lo)), V(S(hi)), [&](const V&, const V&) {
        return touch ? V(S(sizeof(S) == 8 ? 1e-12 : 1e-5)) : V(0);
    });
}

}  // namespace

TEST_CASE_TEMPLATE("polynomial_first_root: known roots of degree 1 to 8", V, float, double, simd::floatv) {
    using S = simd::scalar_t<V>;
    const double tol = sizeof(S) == 8 ? 1e-10 : 2e-5;
    {
        const PolyRoot<V> r = first_root<1>(from_roots<V, 1>({0.3}), -1, 1);
        CHECK(simd::all(r.found));
        CHECK(double(simd::get(r.x, 0)) == doctest::Approx(0.3).epsilon(tol));
    }
    {
        const PolyRoot<V> r = first_root<4>(from_roots<V, 4>({-2.0, 0.25, 0.5, 3.0}), 0, 10);
        CHECK(simd::all(r.found));
        CHECK(std::fabs(double(simd::get(r.x, 0)) - 0.25) < tol);
    }
    {
        // Six roots, the first two 0.01 apart; the interval starts after the first.
        const PolyRoot<V> r = first_root<6>(from_roots<V, 6>({-0.9, -0.3, 0.2, 0.21, 0.7, 0.95}), 0.205, 1);
        CHECK(simd::all(r.found));
        CHECK(std::fabs(double(simd::get(r.x, 0)) - 0.21) < 20 * tol);
    }
    {
        const std::array<double, 8> roots{-0.95, -0.7, -0.4, -0.1, 0.15, 0.45, 0.6, 0.9};
        const PolyRoot<V> r = first_root<8>(from_roots<V, 8>(roots), -0.2, 1);
        CHECK(simd::all(r.found));
        CHECK(std::fabs(double(simd::get(r.x, 0)) + 0.1) < 20 * tol);
        CHECK(simd::none(first_root<8>(from_roots<V, 8>(roots), 0.91, 2).found));
    }
    // A double root at 0.3 ((x - 0.3)^2 (x + 2)(x - 3)): no sign change there, found as a touch of
    // a critical point.
    {
        const auto c = from_roots<V, 4>({0.3, 0.3, -2.0, 3.0});
        const PolyRoot<V> r = first_root<4>(c, 0, 2);
        CHECK(simd::all(r.found));
        CHECK(std::fabs(double(simd::get(r.x, 0)) - 0.3) < 1e-3);
    }
    // Empty and non-finite intervals find nothing.
    CHECK(simd::none(first_root<2>(from_roots<V, 2>({0.1, 0.2}), 1, 0).found));
    CHECK(simd::none(first_root<2>(from_roots<V, 2>({0.1, 0.2}), 0, std::numeric_limits<double>::infinity()).found));
}

TEST_CASE_TEMPLATE("poly: a sphere written as a poly, known answers", V, LANECAST_TEST_LANE_TYPES) {
    const double tol = 1e-5;
    const PolySoA s = unit_sphere();
    Probe p = probe<V>(s, 0, ray_of<V>({0, 0, -5}, {0, 0, 1}));
    CHECK(p.hit);
    CHECK(p.t == doctest::Approx(4.0).epsilon(tol));
    // A non-unit direction: t is the caller's parameter.
    p = probe<V>(s, 0, ray_of<V>({0, 0, -5}, {0, 0, 4}));
    CHECK(p.hit);
    CHECK(p.t == doctest::Approx(1.0).epsilon(tol));
    // From inside: the far side.
    p = probe<V>(s, 0, ray_of<V>({0, 0.6, 0}, {0, 0, 1}));
    CHECK(p.hit);
    CHECK(p.t == doctest::Approx(0.8).epsilon(tol));
    // Misses, t ranges.
    CHECK(!probe<V>(s, 0, ray_of<V>({0, 1.01, -5}, {0, 0, 1})).hit);
    CHECK(!probe<V>(s, 0, ray_of<V>({0, 0, -5}, {0, 0, -1})).hit);
    CHECK(!probe<V>(s, 0, ray_of<V>({0, 0, -5}, {0, 0, 1}, 0, 3.9)).hit);
    p = probe<V>(s, 0, ray_of<V>({0, 0, -5}, {0, 0, 1}, 4.5));
    CHECK(p.hit);
    CHECK(p.t == doctest::Approx(6.0).epsilon(tol));
    // Clipped to z <= -0.5: the near cap from outside; from +z, the far side seen through the cut.
    const PolySoA cap = unit_sphere({-1.5, -1.5, -1.5}, {1.5, 1.5, -0.5});
    p = probe<V>(cap, 0, ray_of<V>({0, 0, -5}, {0, 0, 1}));
    CHECK(p.hit);
    CHECK(p.t == doctest::Approx(4.0).epsilon(tol));
    p = probe<V>(cap, 0, ray_of<V>({0, 0, 5}, {0, 0, -1}));
    CHECK(p.hit);
    CHECK(p.t == doctest::Approx(6.0).epsilon(tol));
    CHECK(!probe<V>(cap, 0, ray_of<V>({0, 0.9, 5}, {0, 0, -1})).hit);  // meets z = +-0.44 only
    // Placed: scaled by 2 and moved; a far origin (1e4 away) keeps its accuracy (the origin move).
    const PolySoA placed = unit_sphere({-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5},
                                       then(Affine3::scale({2, 2, 2}), Affine3::translate({1, 2, 3})));
    p = probe<V>(placed, 0, ray_of<V>({1, 2, -1e4}, {0, 0, 1}));
    CHECK(p.hit);
    CHECK(std::fabs(p.t - (1e4 + 1)) < 2e-3);
    // The normal: p / |p| on the unit sphere, in world space for the placed one.
    const Vec3<V> n = PolyKind::normal(placed, simd::index_of<V>(0), Vec3<V>(V(1), V(4), V(3)), V(0), V(0));
    CHECK(double(simd::get(n.y, 0)) == doctest::Approx(1.0).epsilon(1e-6));
    CHECK(std::fabs(double(simd::get(n.x, 0))) < 1e-6);
}

TEST_CASE_TEMPLATE("poly: an unbounded paraboloid (no clip box), known answers", V, LANECAST_TEST_LANE_TYPES) {
    // x^2 + z^2 - y = 0, placed 2 up.
    PolySoA s;
    s.resize(1);
    s.set(0, make_poly(2, coefficients(2, {{2, 0, 0, 1}, {0, 0, 2, 1}, {0, 1, 0, -1}}), {}, {}, Affine3::translate({0, 2, 0}), false), 0);
    const auto probe_open = [&](const RayPacket<V>& r) {
        HitPacket<V> h = no_hit(r);
        UnboundedPolyKind::intersect(s, 0, kind_id<UnboundedPolyKind>, r, h);
        const bool hit = simd::all(hit_lanes(h));
        CHECK(hit == simd::all(UnboundedPolyKind::occluded(s, 0, r)));
        return Probe{hit, double(simd::get(h.t, 0))};
    };
    Probe p = probe_open(ray_of<V>({3, 50, 0}, {0, -1, 0}));
    CHECK(p.hit);
    CHECK(p.t == doctest::Approx(39.0).epsilon(1e-6));
    p = probe_open(ray_of<V>({-100, 6, 0}, {1, 0, 0}));
    CHECK(p.hit);
    CHECK(p.t == doctest::Approx(98.0).epsilon(1e-6));
    p = probe_open(ray_of<V>({0, 1e5, 0}, {0, -1, 0}));  // along the axis: F is linear in t
    CHECK(p.hit);
    CHECK(p.t == doctest::Approx(1e5 - 2).epsilon(1e-6));
    CHECK(!probe_open(ray_of<V>({3, 50, 0}, {0, 1, 0})).hit);
    CHECK(!probe_open(ray_of<V>({0, 0, 0}, {0, -1, 0})).hit);  // below the vertex, looking down
    CHECK(!probe_open(ray_of<V>({3, 50, 0}, {0, -1, 0}, 0, 30)).hit);
    const Vec3<V> n = UnboundedPolyKind::normal(s, simd::index_of<V>(0), Vec3<V>(V(0), V(2), V(0)), V(0), V(0));
    CHECK(double(simd::get(n.y, 0)) == doctest::Approx(-1.0));
}

TEST_CASE("poly: unbounded surfaces, SIMD equals scalar float bit for bit") {
    PolySoA s;
    s.resize(2);
    s.set(0, make_poly(2, coefficients(2, {{2, 0, 0, 1}, {0, 0, 2, 1}, {0, 1, 0, -1}}), {}, {}, Affine3::translate({0, -1, 0}), false), 0);
    // A cubic saddle (the monkey saddle, z = x^3 - 3 x y^2), turned.
    s.set(1, make_poly(3, coefficients(3, {{3, 0, 0, 1}, {1, 2, 0, -3}, {0, 0, 1, -1}}), {}, {},
                       then(Affine3::rotate({1, 0, 0}, -80), Affine3::translate({0.5, 1, 0})), false), 1);
    const RayTarget target{{0, 0, 0}, 2.0f, [](Rng& rng) {
                               return Vec3<float>{rng.uniform(-2.0f, 2.0f), rng.uniform(-1.5f, 2.0f), rng.uniform(-2.0f, 2.0f)};
                           }};
    constexpr std::int32_t kOpen = kind_id<UnboundedPolyKind>;
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t) {
        for (std::size_t i = 0; i < s.count; ++i) UnboundedPolyKind::intersect(s, i, kOpen, ray, hit);
    };
    const auto occluded = [&](const auto& ray, std::size_t) {
        return UnboundedPolyKind::occluded(s, 0, ray) || UnboundedPolyKind::occluded(s, 1, ray);
    };
    check_packets_match_scalar(target, {91ull}, kOpen, kernel, occluded, 20000);
}

TEST_CASE("poly: a double root is a hit (a surface f = g^2 >= 0 touches zero only)") {
    // (x^2 + y^2 + z^2 - 1)^2 = 0: every crossing of the unit sphere is a double root of F.
    std::vector<Term> squared;
    for (const Term& a : kSphere)
        for (const Term& b : kSphere) squared.push_back({a.i + b.i, a.j + b.j, a.k + b.k, a.c * b.c});
    const PolySoA s = table_of({make_poly(4, coefficients(4, squared), {-2, -2, -2}, {2, 2, 2}, Affine3::identity())});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.9, 0.9);
    int hits = 0;
    double worst = 0;
    for (int k = 0; k < 200; ++k) {
        const double x = u(rng), y = u(rng) * std::sqrt(1 - x * x);
        const Probe p = probe<float>(s, 0, ray_of<float>({x, y, -5}, {0, 0, 1}));
        hits += p.hit;
        if (p.hit) worst = std::max(worst, std::fabs(p.t - (5 - std::sqrt(1 - x * x - y * y))));
    }
    CHECK(hits == 200);
    CHECK(worst < 1e-4);
}

// The bound, as the distance between the two hit points along the surface normal (along the ray a
// grazing hit moves far for a small change of the surface, and the poly's coefficients are the
// torus's rounded to float): against the torus kernel's double oracle, within 2e-6 of the torus's
// size; against the float torus kernel (whose own error reaches a few 1e-5, test_torus.cpp), 999
// hits in 1000 within 1e-5 and every hit within 1e-4.
TEST_CASE("poly: a torus written as a poly renders the torus to a stated bound") {
    // (x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2), R = 1, r = 0.35, about the y axis.
    const double R = 1.0, r = 0.35, k = R * R - r * r;
    const std::vector<Term> torus{{4, 0, 0, 1}, {0, 4, 0, 1}, {0, 0, 4, 1}, {2, 2, 0, 2}, {2, 0, 2, 2}, {0, 2, 2, 2},
                                  {2, 0, 0, 2 * k - 4 * R * R}, {0, 2, 0, 2 * k}, {0, 0, 2, 2 * k - 4 * R * R},
                                  {0, 0, 0, k * k}};
    const Affine3 m = then(Affine3::rotate({1, 0, 0}, -60), Affine3::translate({0.5, 1.1, 0.8}));
    const PolySoA poly = table_of({make_poly(4, coefficients(4, torus), {-1.4, -0.4, -1.4}, {1.4, 0.4, 1.4}, m)});
    TorusSoA tor;
    tor.resize(1);
    store_torus(tor, 0, make_torus(R, r, m), 0);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.6, 1.6);
    int both = 0, one = 0, beyond = 0;
    double worst = 0, worst_oracle = 0;
    for (int ray_index = 0; ray_index < 20000; ++ray_index) {
        const Vec3<double> o{0.5 + 3 * u(rng), 1.1 + 3 * u(rng), 0.8 - 6};
        const Vec3<double> target{0.5 + u(rng), 1.1 + u(rng), 0.8 + u(rng) * 0.3};
        const RayPacket<float> ray = ray_of<float>(o, target - o);
        const Probe a = probe<float>(poly, 0, ray);
        HitPacket<float> h = no_hit(ray);
        TorusKind::intersect(tor, 0, kind_id<TorusKind>, ray, h);
        const bool torus_hit = hit_lanes(h);
        const RayPacket<double> exact{{ray.org.x, ray.org.y, ray.org.z}, {ray.dir.x, ray.dir.y, ray.dir.z}, 0.0, 1e30};
        const TorusHit<double> oracle = torus_first_hit<QuarticSolver::isolate>(exact, tor, 0, exact.t_max);
        const Vec3<float> at = point_at(ray.org, ray.dir, h.t);
        const Vec3<float> n = TorusKind::normal(tor, simd::index_of<float>(0), at, 0.0f, 0.0f);
        const double len = std::fabs(double(dot(n, ray.dir)));
        if (a.hit && torus_hit) {
            ++both;
            const double e = std::fabs(a.t - double(h.t)) * len;
            worst = std::max(worst, e);
            beyond += e > 1e-5 * (R + r);
        } else if (a.hit != torus_hit) {
            ++one;
        }
        if (a.hit && oracle.found) worst_oracle = std::max(worst_oracle, std::fabs(a.t - oracle.t) * len);
    }
    INFO("both " << both << ", one " << one << ", worst " << worst << ", beyond 1e-5: " << beyond
                 << ", worst against the double oracle " << worst_oracle);
    CHECK(both > 5000);
    CHECK(one <= 2);  // grazing rays that either kernel's rounding decides
    CHECK(worst_oracle < 2e-6 * (R + r));
    CHECK(beyond * 1000 <= both);
    CHECK(worst < 1e-4 * (R + r));
}

TEST_CASE("poly: SIMD equals scalar float bit for bit on adversarial rays (degrees 3 to 8 in one table)") {
    // Four surfaces of different degrees placed apart; every ray tests every surface.
    const std::vector<Term> cubic{{3, 0, 0, 1}, {0, 2, 0, 1}, {0, 0, 2, 1}, {1, 0, 0, -0.5}, {0, 0, 0, -0.4}};
    const std::vector<Term> steiner{{2, 2, 0, 1}, {0, 2, 2, 1}, {2, 0, 2, 1}, {1, 1, 1, -1}};
    std::vector<Term> sextic;  // (x^2 + y^2 + z^2)^3 - 1
    for (int a = 0; a <= 3; ++a)
        for (int b = 0; a + b <= 3; ++b) {
            const int c = 3 - a - b;
            const double multinomial = 6.0 / (std::tgamma(a + 1) * std::tgamma(b + 1) * std::tgamma(c + 1));
            sextic.push_back({2 * a, 2 * b, 2 * c, multinomial});
        }
    sextic.push_back({0, 0, 0, -1});
    std::vector<Term> octic;  // T8(x) + T8(y) + T8(z), Chmutov
    for (int axis = 0; axis < 3; ++axis)
        for (const auto& [e, c] : std::vector<std::pair<int, double>>{{8, 128}, {6, -256}, {4, 160}, {2, -32}, {0, 1}})
            octic.push_back({axis == 0 ? e : 0, axis == 1 ? e : 0, axis == 2 ? e : 0, c});
    const PolySoA s = table_of({make_poly(3, coefficients(3, cubic), {-1, -1, -1}, {1, 1, 1}, Affine3::translate({-1.2, 0, 0})),
                                make_poly(4, coefficients(4, steiner), {-0.6, -0.6, -0.6}, {0.6, 0.6, 0.6},
                                          then(Affine3::rotate({0, 1, 1}, 30), Affine3::translate({0.9, 0.3, 0}))),
                                make_poly(6, coefficients(6, sextic), {-1.1, -1.1, -0.2}, {1.1, 1.1, 1.1},
                                          then(Affine3::scale({0.6, 0.4, 0.6}), Affine3::translate({0, -0.9, 0.4}))),
                                make_poly(8, coefficients(8, octic), {-1, -1, -1}, {1, 1, 1},
                                          then(Affine3::scale({0.7, 0.7, 0.7}), Affine3::translate({0.2, 1, -0.3})))});
    const RayTarget target{{0, 0, 0}, 1.8f, [](Rng& rng) {
                               return Vec3<float>{rng.uniform(-2.0f, 2.0f), rng.uniform(-1.5f, 1.8f), rng.uniform(-1.0f, 1.0f)};
                           }};
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t) {
        for (std::size_t i = 0; i < s.count; ++i) PolyKind::intersect(s, i, kKind, ray, hit);
    };
    const auto occluded = [&](const auto& ray, std::size_t) {
        auto m = PolyKind::occluded(s, 0, ray);
        for (std::size_t i = 1; i < s.count; ++i) m = m || PolyKind::occluded(s, i, ray);
        return m;
    };
    check_packets_match_scalar(target, {81ull, 82ull}, kKind, kernel, occluded, 5000);
    check_occlusion_and_normals(target, 83, kKind, kernel, occluded,
                                [&](const auto& p, const auto& prim, const auto& u, const auto& v) {
                                    return PolyKind::normal(s, prim, p, u, v);
                                });
}

TEST_CASE("make_poly: bad input is refused") {
    const Affine3 id = Affine3::identity();
    const std::vector<double> sphere = coefficients(2, kSphere);
    CHECK_NOTHROW(make_poly(2, sphere, {-1, -1, -1}, {1, 1, 1}, id));
    CHECK_THROWS_AS(make_poly(1, {1, 1, 1, 1}, {-1, -1, -1}, {1, 1, 1}, id), std::invalid_argument);
    CHECK_THROWS_AS(make_poly(9, std::vector<double>(220, 1.0), {-1, -1, -1}, {1, 1, 1}, id), std::invalid_argument);
    CHECK_THROWS_AS(make_poly(3, sphere, {-1, -1, -1}, {1, 1, 1}, id), std::invalid_argument);
    CHECK_THROWS_AS(make_poly(2, std::vector<double>(10, 0.0), {-1, -1, -1}, {1, 1, 1}, id), std::invalid_argument);
    CHECK_THROWS_AS(make_poly(2, sphere, {-1, -1, 1}, {1, 1, 1}, id), std::invalid_argument);
    CHECK_THROWS_AS(make_poly(2, sphere, {-1, -1, -1}, {1, 1, 1}, Affine3::scale({1, 0, 1})), std::invalid_argument);
    std::vector<double> nan = sphere;
    nan[3] = std::nan("");
    CHECK_THROWS_AS(make_poly(2, nan, {-1, -1, -1}, {1, 1, 1}, id), std::invalid_argument);
    // POV-Ray's order for degree 2: x^2 xy xz x y^2 yz y z^2 z 1.
    CHECK(poly_term_index(2, 2, 0, 0) == 0);
    CHECK(poly_term_index(2, 1, 0, 1) == 2);
    CHECK(poly_term_index(2, 0, 1, 1) == 5);
    CHECK(poly_term_index(2, 0, 0, 0) == 9);
    CHECK(poly_term_index(4, 0, 4, 0) == 20);  // POV-Ray's quartic: y^4 is its 21st coefficient
    CHECK(poly_term_index(4, 0, 0, 4) == 30);
}

namespace {

std::string poly_scene(const std::string& object) {
    return R"({"lanecast": 1, "image": {"width": 16, "height": 16}, "camera": {"eye": [0, 0, -5], "target": [0, 0, 0]},
      "materials": {"m": {"color": [1, 1, 1]}}, "objects": [)" +
           object + "]}";
}
std::string load_error(const std::string& object) {
    try {
        scene::parse_scene(poly_scene(object), "poly.json");
    } catch (const scene::SceneError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("poly: the scene format (coefficients and terms, messages)") {
    const std::string clip = R"("clip": {"min": [-1.5, -1.5, -1.5], "max": [1.5, 1.5, 1.5]})";
    const scene::Description a = scene::parse_scene(
        poly_scene(R"({"type": "poly", "material": "m", "degree": 2, "coefficients": [1, 0, 0, 0, 1, 0, 0, 1, 0, -1], )" + clip + "}"),
        "a.json");
    const scene::Description b = scene::parse_scene(
        poly_scene(R"({"type": "poly", "material": "m", "terms": [[2, 0, 0, 1], [0, 2, 0, 1], [0, 0, 2, 1], [0, 0, 0, -1]], )" +
                   clip + "}"),
        "b.json");
    const auto& pa = std::get<scene::PolyDesc>(a.objects[0].shape);
    const auto& pb = std::get<scene::PolyDesc>(b.objects[0].shape);
    CHECK(pa.degree == 2);
    CHECK(pb.degree == 2);
    CHECK(pa.coefficients == pb.coefficients);
    const CompiledScene c = scene::compile(b);
    const PolySoA& t = table_of<PolyKind>(c.tables);
    CHECK(t.count == 1);
    CHECK(t.degree[0] == 2);
    CHECK(c.row_owner[kKind].size() == 1);
    const Bounds3f bounds = PolyKind::bounds(t, 0);
    CHECK(bounds.lo.x <= -1.5f);
    CHECK(bounds.hi.z >= 1.5f);

    CHECK(load_error(R"({"type": "poly", "material": "m", "degree": 9, "coefficients": [1], )" + clip + "}").find("degree") !=
          std::string::npos);
    CHECK(load_error(R"({"type": "poly", "material": "m", "degree": 2, "coefficients": [1, 2], )" + clip + "}")
              .find("needs 10 coefficients, got 2") != std::string::npos);
    CHECK(load_error(R"({"type": "poly", "material": "m", "coefficients": [1], )" + clip + "}").find("needs \"degree\"") !=
          std::string::npos);
    CHECK(load_error(R"({"type": "poly", "material": "m", "terms": [[2, 0, 0, 1], [2, 0, 0, 3]], )" + clip + "}")
              .find("given twice") != std::string::npos);
    CHECK(load_error(R"({"type": "poly", "material": "m", "degree": 2, "terms": [[3, 0, 0, 1]], )" + clip + "}")
              .find("exceeds the poly's degree") != std::string::npos);
    CHECK(load_error(R"({"type": "poly", "material": "m", "terms": [[0, 0, 0, 0]], )" + clip + "}").find("non-zero") !=
          std::string::npos);
    // Without "clip" the surface is unbounded: a row of the unbounded kind, outside the BVH.
    const CompiledScene open = scene::compile(scene::parse_scene(
        poly_scene(R"({"type": "poly", "material": "m", "terms": [[2, 0, 0, 1], [0, 0, 2, 1], [0, 1, 0, -1]]})"), "open.json"));
    CHECK(table_of<PolyKind>(open.tables).count == 0);
    CHECK(table_of<UnboundedPolyKind>(open.tables).count == 1);
    CHECK(load_error(R"({"type": "poly", "material": "m", "terms": [[2, 0, 0, 1]], "clip": {"min": [1, 1, 1], "max": [0, 2, 2]}})")
              .find("min < max") != std::string::npos);

    // validate() refuses what the parser refuses, at the same path.
    scene::Description bad = b;
    std::get<scene::PolyDesc>(bad.objects[0].shape).coefficients.pop_back();
    CHECK_THROWS_WITH_AS(scene::validate(bad), doctest::Contains("needs 10 coefficients, got 9"), scene::SceneError);
    bad = b;
    std::get<scene::PolyDesc>(bad.objects[0].shape).clip_max.y = -2;
    CHECK_THROWS_WITH_AS(scene::validate(bad), doctest::Contains("min < max"), scene::SceneError);
}
