// SPDX-License-Identifier: Apache-2.0
// tests/test_torus.cpp — ray/torus kernel: known answers (both solvers, every lane type), bitwise
// SIMD == scalar, and the hard cases of docs/testing.md T-Q2 against the double oracle (the same
// kernel with the isolating solver instantiated on double, fed the same float inputs): the axis
// ray, grazing the tube, tori far away (with and without the origin move), thin tubes; and the
// bound (ellipsoid, slab, hole) against an oracle that knows nothing of the quartic.
#include "src/geometry/torus.hpp"
#include "tests/lane_types.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

using namespace lanecast;

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

TorusSoA one_torus(double major, double minor, const Affine3& m) {
    TorusSoA s;
    s.resize(1);
    store_torus(s, 0, make_torus(major, minor, m), 0);
    return s;
}

struct Probe {
    bool hit = false;
    double t = 0;
    Vec3<double> n{0, 0, 0};
};

template <class V, QuarticSolver Solver = kDefaultQuarticSolver, bool Move = true>
Probe probe(const TorusSoA& s, const Vec3<float>& o, const Vec3<float>& d, float t_min = 0.0f, float t_max = kInf) {
    using S = simd::scalar_t<V>;
    const RayPacket<V> ray{Vec3<V>(V(S(o.x)), V(S(o.y)), V(S(o.z))), Vec3<V>(V(S(d.x)), V(S(d.y)), V(S(d.z))),
                           V(S(t_min)), V(S(t_max))};
    const TorusFrame<V> fr = torus_frame_at<V>(s, 0);
    const TorusHit<V> h = torus_first_hit<Solver, Move>(ray, s, 0, ray.t_max);
    Probe p;
    p.hit = (simd::bits(h.found) & 1u) != 0;
    p.t = double(simd::get(h.t, 0));
    const Vec3<V> n = torus_normal(fr, point_at(ray.org, ray.dir, h.t));
    p.n = {double(simd::get(n.x, 0)), double(simd::get(n.y, 0)), double(simd::get(n.z, 0))};
    return p;
}

template <class V, QuarticSolver Solver>
void known_answers() {
    const double tol = std::is_same_v<simd::scalar_t<V>, double> ? 1e-9 : 1e-5;
    const TorusSoA s = one_torus(2.0, 0.5, Affine3::translate({1, 2, 3}));
    struct Case {
        const char* name;
        Vec3<float> o, d;
        double t;
        Vec3<double> n;
    };
    const Case cases[] = {
        {"outer equator", {-9, 2, 3}, {1, 0, 0}, 7.5, {-1, 0, 0}},
        {"from the hole", {1, 2, 3}, {1, 0, 0}, 1.5, {-1, 0, 0}},
        {"tube top", {1, 12, 5}, {0, -1, 0}, 9.5, {0, 1, 0}},
        {"unnormalised direction", {-9, 2, 3}, {0.25f, 0, 0}, 30.0, {-1, 0, 0}},
        {"diagonal through the tube centre", {3 - 4, 2 + 4, 3}, {1, -1, 0}, 4.0 - 0.5 / std::sqrt(2.0),
         {-1, 1, 0}},
    };
    for (const Case& c : cases) {
        INFO(std::string(c.name));
        const Probe p = probe<V, Solver>(s, c.o, c.d);
        REQUIRE(p.hit);
        CHECK(std::fabs(p.t - c.t) <= tol * c.t);
        const Vec3<double> e = normalize(c.n);
        CHECK(std::fabs(p.n.x - e.x) <= 10 * tol);
        CHECK(std::fabs(p.n.y - e.y) <= 10 * tol);
        CHECK(std::fabs(p.n.z - e.z) <= 10 * tol);
    }
    CHECK_FALSE(probe<V, Solver>(s, {1, -10, 3}, {0, 1, 0}).hit);   // along the axis
    CHECK_FALSE(probe<V, Solver>(s, {-9, 2.6f, 3}, {1, 0, 0}).hit); // above the tube
    CHECK_FALSE(probe<V, Solver>(s, {-9, 2, 3}, {1, 0, 0}, 0.0f, 7.0f).hit);  // t_max before it
    const Probe inside = probe<V, Solver>(s, {-9, 2, 3}, {1, 0, 0}, 8.0f, kInf);  // starts in the tube
    REQUIRE(inside.hit);
    CHECK(std::fabs(inside.t - 8.5) <= tol * 8.5);
}

}  // namespace

TEST_CASE_TEMPLATE("torus_first_hit: known answers, isolating solver", V, LANECAST_TEST_LANE_TYPES) {
    known_answers<V, QuarticSolver::isolate>();
}
TEST_CASE_TEMPLATE("torus_first_hit: known answers, Ferrari solver", V, LANECAST_TEST_LANE_TYPES) {
    known_answers<V, QuarticSolver::ferrari>();
}

TEST_CASE("exact_cbrt: matches std::cbrt to an ulp and is exact on cubes") {
    std::mt19937 rng(77);
    INFO("seed 77");
    std::uniform_real_distribution<double> e(-30, 30);
    for (int i = 0; i < 10000; ++i) {
        const float x = float((i % 2 ? -1 : 1) * std::pow(10.0, e(rng)));
        const float got = exact_cbrt(x);
        const double ref = std::cbrt(double(x));
        CHECK(std::fabs(double(got) - ref) <= 2.5e-7 * std::fabs(ref));
    }
    CHECK(exact_cbrt(27.0f) == 3.0f);
    CHECK(exact_cbrt(-8.0) == -2.0);
    CHECK(exact_cbrt(0.0f) == 0.0f);
}

TEST_CASE("solve_quartic_ferrari and first_root_isolated: roots of (x-1)(x-2)(x-3)(x-4)") {
    // x^4 - 10 x^3 + 35 x^2 - 50 x + 24.
    const QuarticRoots<double> r = solve_quartic_ferrari(-10.0, 35.0, -50.0, 24.0);
    double found[4];
    for (int k = 0; k < 4; ++k) {
        REQUIRE(r.real[k]);
        found[k] = r.x[k];
    }
    std::sort(found, found + 4);
    for (int k = 0; k < 4; ++k) CHECK(found[k] == doctest::Approx(k + 1).epsilon(1e-9));
    const Quartic<double> f{-10.0, 35.0, -50.0, 24.0};
    const auto sign_fn = [&](double x, double& step) {
        step = f.value(x) / f.d1(x);
        return f.value(x);
    };
    const FirstRoot<double> a = first_root_isolated(f, 0.0, 10.0, sign_fn);
    REQUIRE(a.found);
    CHECK(a.x == doctest::Approx(1.0).epsilon(1e-12));
    const FirstRoot<double> b = first_root_isolated(f, 2.5, 10.0, sign_fn);
    REQUIRE(b.found);
    CHECK(b.x == doctest::Approx(3.0).epsilon(1e-12));
    CHECK_FALSE(first_root_isolated(f, 4.5, 10.0, sign_fn).found);
}

// Bitwise SIMD == scalar float for both solvers: 100,003 seeded rays against transformed tori.
template <QuarticSolver Solver, class P>
void simd_equals_scalar_at() {
    const std::uint32_t seed = 99;
    INFO("seed " << seed);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1, 1);
    TorusSoA tori;
    tori.resize(4);
    store_torus(tori, 0, make_torus(1.0, 0.3, Affine3::identity()), 0);
    store_torus(tori, 1, make_torus(1.5, 0.2, then(Affine3::rotate({1, 0, 0}, 60), Affine3::translate({1, 1, 0}))), 0);
    store_torus(tori, 2, make_torus(0.8, 0.4, then(Affine3::scale({1, 2, 0.5}), Affine3::translate({-1, 0, 1}))), 0);
    store_torus(tori, 3, make_torus(2.0, 0.01, Affine3::rotate({0, 0, 1}, 15)), 0);
    const std::size_t n = 100003;
    RaySoA rays;
    rays.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3<float> o{u(rng) * 4, u(rng) * 4, u(rng) * 4};
        // Aim near the origin so that most rays meet a bounding volume.
        const Vec3<float> target{u(rng) * 1.5f, u(rng) * 0.5f, u(rng) * 1.5f};
        Vec3<float> d = target - o;
        if (i % 13 == 0) d = {0, 1, 0};
        rays.set(i, o, d, (i % 7 == 0) ? 0.5f : 0.0f, (i % 11 == 0) ? 1.0f : kInf);
    }
    const auto bits = [](float x) { return std::bit_cast<std::uint32_t>(x); };
    std::size_t mismatches = 0, hits = 0;
    for (std::size_t base = 0; base < rays.padded(); base += simd::width_v<P>) {
        const RayPacket<P> rp = load_rays<P>(rays, base);
        HitPacket<P> hv = no_hit(rp);
        simd::mask_t<P> occ_v = simd::mask_of<P>(false);
        for (std::size_t k = 0; k < tori.count; ++k) {
            intersect_torus<Solver>(rp, tori, k, 7, hv);
            occ_v = occ_v || occluded_torus<Solver>(rp, tori, k);
        }
        const Vec3<P> nv = TorusKind::normal(tori, hv.prim, point_at(rp.org, rp.dir, hv.t), hv.u, hv.v);
        for (std::size_t l = 0; l < simd::width_v<P> && base + l < n; ++l) {
            const RayPacket<float> rs = load_rays<float>(rays, base + l);
            HitPacket<float> hs = no_hit(rs);
            bool occ_s = false;
            for (std::size_t k = 0; k < tori.count; ++k) {
                intersect_torus<Solver>(rs, tori, k, 7, hs);
                occ_s = occ_s || occluded_torus<Solver>(rs, tori, k);
            }
            const Vec3<float> ns = TorusKind::normal(tori, hs.prim, point_at(rs.org, rs.dir, hs.t), hs.u, hs.v);
            const bool same_normal = hs.kind == kMissKind ||
                                     (bits(simd::get(nv.x, l)) == bits(ns.x) && bits(simd::get(nv.y, l)) == bits(ns.y) &&
                                      bits(simd::get(nv.z, l)) == bits(ns.z));
            const bool same = bits(simd::get(hv.t, l)) == bits(hs.t) && simd::get(hv.prim, l) == hs.prim &&
                              simd::get(hv.kind, l) == hs.kind && (((simd::bits(occ_v) >> l) & 1u) != 0) == occ_s &&
                              same_normal;
            mismatches += same ? 0 : 1;
            hits += hs.kind != kMissKind ? 1 : 0;
        }
    }
    CHECK(mismatches == 0);
    CHECK(hits > n / 10);
}
template <QuarticSolver Solver>
void simd_equals_scalar() {
    test::for_each_packet_type([](auto packet) {
        INFO("lanes = " << simd::width_v<typename decltype(packet)::type>);
        simd_equals_scalar_at<Solver, typename decltype(packet)::type>();
    });
}

TEST_CASE("intersect_torus: SIMD lanes equal the scalar float kernel bit for bit, isolating solver") {
    simd_equals_scalar<QuarticSolver::isolate>();
}
TEST_CASE("intersect_torus: SIMD lanes equal the scalar float kernel bit for bit, Ferrari solver") {
    simd_equals_scalar<QuarticSolver::ferrari>();
}

// ---- T-Q2 hard cases ------------------------------------------------------------------------

// (a) Rays along the axis (and near it, through the hole) miss: no spurious roots.
template <QuarticSolver Solver, bool Move = true>
int axis_spurious_hits() {
    int spurious = 0;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1, 1);
    for (double r : {0.25, 1e-2, 1e-3}) {
        const TorusSoA s = one_torus(1.0, r, Affine3::identity());
        for (int i = 0; i < 2000; ++i) {
            // Through the hole: any line that crosses y = 0 within radius (1 - r) / 2 of the axis
            // and stays within 2 degrees of the axis never meets the tube.
            const float h = 0.5f * float(1 - r) * u(rng);
            const Vec3<float> o{h + 0.03f * u(rng), -3.0f, 0.03f * u(rng)};
            const Vec3<float> d{(h - o.x) / 3.0f, 1.0f, -o.z / 3.0f};
            spurious += probe<float, Solver, Move>(s, i == 0 ? Vec3<float>{0, -3, 0} : o,
                                                   i == 0 ? Vec3<float>{0, 1, 0} : d).hit
                            ? 1
                            : 0;
        }
    }
    return spurious;
}

TEST_CASE("torus_first_hit: rays along the axis miss with no spurious roots (T-Q2 a)") {
    CHECK(axis_spurious_hits<QuarticSolver::isolate>() == 0);
    const int ferrari = axis_spurious_hits<QuarticSolver::ferrari>();
    MESSAGE("Ferrari (with residual check) spurious axis hits: " << ferrari << " of 6000");
    CHECK(ferrari == 0);
}

// (b) Grazing the top of the tube: y = r (1 -+ delta/r), rays along x.
template <QuarticSolver Solver>
int grazing_disagreements(double& worst_backward) {
    int disagree = 0;
    worst_backward = 0;
    for (double r : {0.25, 1e-2, 1e-3}) {
        const TorusSoA s = one_torus(1.0, r, Affine3::identity());
        for (int e = 1; e <= 6; ++e) {
            for (double side : {-1.0, 1.0}) {
                const double rel = std::pow(10.0, -e);
                const float y = float(r * (1 + side * rel));
                for (float z : {0.0f, 0.3f, -0.7f}) {
                    const Vec3<float> o{-3, y, z}, d{1, 0, 0};
                    const Probe got = probe<float, Solver>(s, o, d);
                    const Probe ref = probe<double>(s, o, d);
                    if (rel > 1e-3 && got.hit != ref.hit) ++disagree;
                    if (got.hit) {
                        // Backward error of the root on the torus quartic, in double.
                        const Vec3<double> p{-3 + got.t, double(y), double(z)};
                        const double pp = dot(p, p), xz = p.x * p.x + p.z * p.z;
                        const double a = pp + 1 - r * r;
                        const double value = a * a - 4 * xz;
                        const double scale = (pp + 1 + r * r) * (pp + 1 + r * r) + 4 * xz;
                        worst_backward = std::max(worst_backward, std::fabs(value) / scale);
                    }
                }
            }
        }
    }
    return disagree;
}

TEST_CASE("torus_first_hit: grazing rays agree with the double oracle and roots have small backward error (T-Q2 b)") {
    double backward = 0;
    CHECK(grazing_disagreements<QuarticSolver::isolate>(backward) == 0);
    CHECK(backward <= 1e-4);
    double backward_f = 0;
    const int ferrari = grazing_disagreements<QuarticSolver::ferrari>(backward_f);
    MESSAGE("Ferrari grazing disagreements: " << ferrari << ", worst backward error " << backward_f);
}

// (c) The same tube-top rays translated to distance D from the ray origin.
template <QuarticSolver Solver, bool Move>
int far_failures(double distance, double& worst_dt) {
    int failures = 0;
    worst_dt = 0;
    const double r = 0.25;
    const TorusSoA s = one_torus(1.0, r, Affine3::translate({distance, 0, 0}));
    for (double margin : {1e-3, 1e-2, 0.1, 0.5, 0.9}) {
        for (double side : {-1.0, 1.0}) {
            for (float z : {0.0f, 0.5f, -0.9f}) {
                const float y = float(r * (1 + side * margin));
                const Vec3<float> o{0, y, z}, d{1, 0, 0};
                const Probe got = probe<float, Solver, Move>(s, o, d);
                const Probe ref = probe<double>(s, o, d);
                const double tol = 1e-4 * r + 32 * 6e-8 * (distance + 2);
                if (got.hit != ref.hit || (ref.hit && std::fabs(got.t - ref.t) > tol)) ++failures;
                if (got.hit && ref.hit) worst_dt = std::max(worst_dt, std::fabs(got.t - ref.t));
            }
        }
    }
    return failures;
}

TEST_CASE("torus_first_hit: far tori agree with the oracle with the origin move, not without (T-Q2 c)") {
    for (double dist : {10.0, 1e2, 1e3, 1e4}) {
        INFO("D/R = " << dist);
        double dt = 0;
        CHECK(far_failures<QuarticSolver::isolate, true>(dist, dt) == 0);
        CHECK(far_failures<QuarticSolver::ferrari, true>(dist, dt) == 0);
    }
    double dt = 0;
    // Without the move the quartic's coefficients are ~D^4 and the tube is lost in float.
    CHECK(far_failures<QuarticSolver::ferrari, false>(1e2, dt) > 0);
    CHECK(far_failures<QuarticSolver::ferrari, false>(1e3, dt) > 0);
    int first_fail = 0;
    for (double dist : {3.0, 10.0, 30.0, 100.0, 1e3}) {
        if (far_failures<QuarticSolver::ferrari, false>(dist, dt) > 0) {
            first_fail = int(dist);
            break;
        }
    }
    MESSAGE("Ferrari without the origin move first fails at D/R = " << first_fail);
}

// (d) Thin tubes: rays perpendicular to the tube through its centre line, aim offsets <= 0.99 r.
template <QuarticSolver Solver>
double thin_tube_hit_rate(double r, int n) {
    const TorusSoA s = one_torus(1.0, r, Affine3::identity());
    std::mt19937 rng(1234);
    std::uniform_real_distribution<double> u(0, 1);
    int hits = 0;
    for (int i = 0; i < n; ++i) {
        const double phi = 2 * 3.141592653589793 * u(rng);
        const double off = 0.99 * r * (2 * u(rng) - 1);
        const double c = std::cos(phi), sn = std::sin(phi);
        // From above, offset radially; every second ray comes in horizontally along the tube's normal plane.
        Vec3<float> o, d;
        if (i % 2 == 0) {
            o = {float(c * (1 + off)), 2.0f, float(sn * (1 + off))};
            d = {0, -1, 0};
        } else {
            o = {float(c * 3), float(off), float(sn * 3)};
            d = {float(-c), 0, float(-sn)};
        }
        hits += probe<float, Solver>(s, o, d).hit ? 1 : 0;
    }
    return double(hits) / n;
}

TEST_CASE("torus_first_hit: thin tubes down to r/R = 1e-3 are hit (T-Q2 d)") {
    for (double r : {1e-2, 1e-3}) {
        INFO("r/R = " << r);
        CHECK(thin_tube_hit_rate<QuarticSolver::isolate>(r, 20000) >= 0.9999);
        // The closed form loses the tube (why it is not the default).
        const double ferrari = thin_tube_hit_rate<QuarticSolver::ferrari>(r, 20000);
        MESSAGE("Ferrari thin-tube hit rate at r/R = " << r << ": " << ferrari);
        CHECK(ferrari < 0.9999);
    }
}

// (f) Generic rays, not only the hard ones: origins 2 to 6 radii away in every direction, aimed
// into the bounding box. The float root must match the double oracle's to 1e-3 relative on every
// hit and to 1e-5 on all but near-grazing ones (at most 1 in 1000; the median error is ~2e-8).
// Before the iteration started at the steepest point of the bracket, 0.2 % of these hits were off
// by more than 1e-3, up to 19 %: brackets whose ends both sit near critical points, where the
// secant start is flat and the Halley steps creep.
TEST_CASE("torus_first_hit: generic rays match the double oracle (steepest-point start)") {
    const TorusSoA s = one_torus(1.0, 0.25, Affine3::identity());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    int hits = 0, mismatched = 0, far_off = 0, loose = 0;
    double worst = 0;
    for (int i = 0; i < 40000; ++i) {
        const double a = 2 * 3.141592653589793 * u(rng), e = std::acos(2 * u(rng) - 1), r = 2 + 4 * u(rng);
        const Vec3<double> o{r * std::sin(e) * std::cos(a), r * std::cos(e), r * std::sin(e) * std::sin(a)};
        const Vec3<double> p{-1.3 + 2.6 * u(rng), -0.3 + 0.6 * u(rng), -1.3 + 2.6 * u(rng)};
        const Vec3<double> d = normalize(p - o);
        const Vec3<float> of{float(o.x), float(o.y), float(o.z)}, df{float(d.x), float(d.y), float(d.z)};
        const Probe got = probe<float>(s, of, df);
        const Probe ref = probe<double>(s, of, df);
        if (got.hit != ref.hit) {
            ++mismatched;
            continue;
        }
        if (!ref.hit) continue;
        ++hits;
        const double rel = std::fabs(got.t - ref.t) / ref.t;
        worst = std::max(worst, rel);
        far_off += rel > 1e-3 ? 1 : 0;
        loose += rel > 1e-5 ? 1 : 0;
    }
    INFO(hits << " hits, worst relative t error " << worst);
    CHECK(hits > 20000);
    CHECK(mismatched == 0);
    CHECK(far_off == 0);
    CHECK(loose <= hits / 1000);
}

// (e) The bound (ellipsoid, slab, hole) never rejects a ray the tube reaches, and the solver
// finds no hit where the tube is clearly missed. Oracle independent of the quartic: the distance
// from the ray to the core circle, minimised in double by dense sampling of the ray inside the
// sphere |x| <= 1 + 2 rho and golden-section refinement around every sampled local minimum (in
// the unit frame read back from the float SoA, so it sees the torus the kernel sees). Rays are
// aimed at the surface from all sides, along the outer equator (where the ellipsoid touches the
// torus, so only its slack rho (1 - cos theta)^2 and the pad keep it conservative) and through
// the hole near its rim.
double ray_circle_distance(const Vec3<double>& o, const Vec3<double>& d) {
    const auto dist = [&](double s) {
        const Vec3<double> p = o + d * s;
        const double q = std::sqrt(p.x * p.x + p.z * p.z) - 1;
        return std::sqrt(q * q + p.y * p.y);
    };
    // The ray's parameter range inside the sphere of radius 1 + 2 rho (rho < 1: radius 3 covers it).
    const double a = dot(d, d), b = dot(o, d), c = dot(o, o) - 9;
    const double disc = b * b - a * c;
    if (disc <= 0) return 1e30;
    const double s0 = std::max(0.0, (-b - std::sqrt(disc)) / a), s1 = (-b + std::sqrt(disc)) / a;
    if (s1 <= s0) return 1e30;
    constexpr int kSamples = 20000;
    const double h = (s1 - s0) / kSamples;
    double best = std::min(dist(s0), dist(s1));
    double prev = dist(s0), cur = dist(s0 + h);
    for (int i = 1; i < kSamples; ++i) {
        const double next = dist(s0 + (i + 1) * h);
        if (cur <= prev && cur <= next) {
            double lo = s0 + (i - 1) * h, hi = s0 + (i + 1) * h;
            const double g = 0.5 * (std::sqrt(5.0) - 1);
            for (int it = 0; it < 60; ++it) {
                const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
                if (dist(m1) < dist(m2)) hi = m2; else lo = m1;
            }
            best = std::min(best, dist(0.5 * (lo + hi)));
        }
        prev = cur, cur = next;
    }
    return best;
}

TEST_CASE("torus_first_hit: the bound never rejects a ray the tube reaches (distance-to-circle oracle)") {
    struct Case {
        double major, minor;
        Affine3 m;
    };
    const Case cases[] = {{1.0, 0.25, Affine3::identity()},
                          {2.0, 1.2, then(Affine3::rotate({1, 0, 1}, 35), Affine3::translate({0.5, -1, 2}))},
                          {1.5, 0.15, then(Affine3::scale({1, 2.5, 0.6}), Affine3::rotate({0, 1, 1}, 70))},
                          {1.0, 1e-2, Affine3::rotate({1, 0, 0}, 10)},
                          {1.0, 1e-3, Affine3::identity()}};
    std::mt19937 rng(20261217);
    std::uniform_real_distribution<double> u(0, 1);
    const double two_pi = 2 * 3.141592653589793;
    for (const Case& cs : cases) {
        const TorusPrimitive prim = make_torus(cs.major, cs.minor, cs.m);
        TorusSoA s;
        s.resize(1);
        store_torus(s, 0, prim, 0);
        const double rho = s.rho[0];
        // The float frame the kernel reads, in double: x = L (w - c).
        const Vec3<double> c{s.center_x[0], s.center_y[0], s.center_z[0]};
        const Vec3<double> l0{s.l0x[0], s.l0y[0], s.l0z[0]}, l1{s.l1x[0], s.l1y[0], s.l1z[0]},
            l2{s.l2x[0], s.l2y[0], s.l2z[0]};
        const auto to_unit = [&](const Vec3<double>& v) { return Vec3<double>{dot(l0, v), dot(l1, v), dot(l2, v)}; };
        // Unit-frame rays to world rays: w = c + M_lin (R x).
        Affine3 lin = cs.m;
        lin.m[0][3] = lin.m[1][3] = lin.m[2][3] = 0;
        int missed = 0, spurious = 0, clear_hits = 0, clear_misses = 0;
        for (int i = 0; i < 1500; ++i) {
            Vec3<double> target, from;
            const double phi = two_pi * u(rng), cp = std::cos(phi), sp = std::sin(phi);
            const double delta = 0.4 * (2 * u(rng) - 1);  // aim offset, relative to the tube radius
            if (i % 3 == 0) {
                // At the surface from any side.
                const double th = two_pi * u(rng);
                const double rr = rho * (1 + delta);
                target = {cp * (1 + rr * std::cos(th)), rr * std::sin(th), sp * (1 + rr * std::cos(th))};
                const double a = two_pi * u(rng), e = std::acos(2 * u(rng) - 1);
                from = target + Vec3<double>{std::sin(e) * std::cos(a), std::cos(e), std::sin(e) * std::sin(a)} * 4.0;
            } else if (i % 3 == 1) {
                // Along the outer equator: horizontal, tangent to the circle of radius 1 + rho (1 + delta).
                const double rr = 1 + rho * (1 + delta);
                target = {cp * rr, rho * 0.3 * (2 * u(rng) - 1), sp * rr};
                from = target + Vec3<double>{-sp, 0.02 * (2 * u(rng) - 1), cp} * 4.0;
            } else {
                // Through the hole, steeply, near its rim.
                const double rr = 1 - rho * (1 + delta);
                target = {cp * rr, 0, sp * rr};
                const double tilt = 0.6 * (2 * u(rng) - 1);
                from = target + Vec3<double>{tilt * cp, 1, tilt * sp} * 3.0;
            }
            const Vec3<double> wo = c + lin.vector(from * cs.major), wd = lin.vector((target - from) * cs.major);
            const Vec3<float> o{float(wo.x), float(wo.y), float(wo.z)}, d{float(wd.x), float(wd.y), float(wd.z)};
            const Vec3<double> uo = to_unit(Vec3<double>{o.x, o.y, o.z} - c), ud = to_unit(Vec3<double>{d.x, d.y, d.z});
            const double m = ray_circle_distance(uo, ud);
            const double band = 5e-3 * rho + 1e-6;
            const bool hit = probe<float>(s, o, d).hit;
            if (m < rho - band) {
                ++clear_hits;
                missed += hit ? 0 : 1;
            } else if (m > rho + band) {
                ++clear_misses;
                spurious += hit ? 1 : 0;
            }
        }
        INFO("R " << cs.major << " r " << cs.minor << ": " << clear_hits << " clear hits, " << clear_misses
                  << " clear misses");
        CHECK(clear_hits > 300);
        CHECK(clear_misses > 300);
        CHECK(missed == 0);
        CHECK(spurious == 0);
    }
}

TEST_CASE("make_torus: bad radii and singular transforms are rejected") {
    CHECK_THROWS_AS(make_torus(1.0, 1.0, Affine3::identity()), std::invalid_argument);
    CHECK_THROWS_AS(make_torus(1.0, 0.0, Affine3::identity()), std::invalid_argument);
    CHECK_THROWS_AS(make_torus(1.0, 0.2, Affine3::scale({1, 1, 0})), std::invalid_argument);
    CHECK_THROWS_AS(make_torus(1.0, 0.2, Affine3::translate({0, std::numeric_limits<double>::infinity(), 0})),
                    std::invalid_argument);
    const TorusPrimitive t = make_torus(2.0, 0.5, Affine3::translate({1, 0, 0}));
    CHECK(t.bounds.lo.x <= -1.5f);
    CHECK(t.bounds.hi.y >= 0.5f);
    CHECK(t.bounds.hi.y <= 0.5001f);
}

TEST_CASE_TEMPLATE("torus_first_interval: entry and exit of the first span of the solid", V, LANECAST_TEST_LANE_TYPES) {
    using S = simd::scalar_t<V>;
    const TorusSoA s = one_torus(2.0, 0.5, Affine3::translate({1, 2, 3}));
    const auto span = [&](Vec3<float> o, Vec3<float> d, float t_min, float t_max) {
        const RayPacket<V> ray{Vec3<V>(V(S(o.x)), V(S(o.y)), V(S(o.z))), Vec3<V>(V(S(d.x)), V(S(d.y)), V(S(d.z))),
                               V(S(t_min)), V(S(t_max))};
        return TorusKind::interval(s, 0, ray);
    };
    const double tol = std::is_same_v<S, double> ? 1e-9 : 1e-5;
    const SolidInterval<V> a = span({-9, 2, 3}, {1, 0, 0}, 0, kInf);  // tube at x in [-2.5, -1.5] + 1
    REQUIRE(simd::all(a.valid));
    CHECK(std::fabs(double(simd::get(a.t_enter, 0)) - 7.5) <= tol * 8);
    CHECK(std::fabs(double(simd::get(a.t_exit, 0)) - 8.5) <= tol * 8);
    const SolidInterval<V> b = span({-9, 2, 3}, {1, 0, 0}, 8, kInf);  // starts inside the tube
    REQUIRE(simd::all(b.valid));
    CHECK(double(simd::get(b.t_enter, 0)) == 8.0);
    CHECK(std::fabs(double(simd::get(b.t_exit, 0)) - 8.5) <= tol * 8);
    const SolidInterval<V> c = span({-9, 2, 3}, {1, 0, 0}, 9, kInf);  // in the hole: the far tube
    REQUIRE(simd::all(c.valid));
    CHECK(std::fabs(double(simd::get(c.t_enter, 0)) - 11.5) <= tol * 12);
    CHECK(std::fabs(double(simd::get(c.t_exit, 0)) - 12.5) <= tol * 12);
    const SolidInterval<V> e = span({-9, 2, 3}, {1, 0, 0}, 0, 8.0f);  // ends inside
    REQUIRE(simd::all(e.valid));
    CHECK(double(simd::get(e.t_exit, 0)) == doctest::Approx(8.0));
    CHECK_FALSE(simd::any(span({1, -10, 3}, {0, 1, 0}, 0, kInf).valid));  // the axis
}

// The critical-point search stops once every lane with a minimum in the piece has an iterate
// inside the tube; a lane's answer must not depend on whether its packet stopped early. Lanes 0-6
// cross the tube solidly; lane 7 passes just above it (its search runs every step: packet A) or
// crosses solidly too (packet B). Every lane equals the scalar kernel bit for bit in both.
TEST_CASE("torus_first_hit: a lane's bits do not depend on whether its packet's searches stop early") {
    // Lanes 0-6 hit the tube squarely: their critical-point searches stop at the first iterate and
    // their Halley refinements after two steps. Lane 7 passes just above the tube (its critical-point
    // search runs longer), or grazes just inside it (a near-double root: its Halley refinement runs
    // every step while the other lanes have stopped), or hits squarely too.
    const TorusSoA s = one_torus(1.0, 0.25, Affine3::identity());
    const auto bits = [](float x) { return std::bit_cast<std::uint32_t>(x); };
    for (const float lane7_y : {0.2502f, 0.2498f, 0.1f}) {
        INFO("lane 7 at height " << lane7_y);
        RaySoA rays;
        rays.resize(8);
        for (int i = 0; i < 7; ++i) rays.set(i, {-3, 0.03f * float(i) - 0.09f, 0.02f * float(i)}, {1, 0, 0.01f}, 0.0f, kInf);
        rays.set(7, {-3, lane7_y, 0}, {1, 0, 0}, 0.0f, kInf);
        const TorusHit<simd::floatv> v = torus_first_hit<QuarticSolver::isolate>(
            load_rays<simd::floatv>(rays, 0), s, 0, simd::floatv(kInf));
        int hits = 0;
        for (int i = 0; i < 8; ++i) {
            const TorusHit<float> h =
                torus_first_hit<QuarticSolver::isolate>(load_rays<float>(rays, std::size_t(i)), s, 0, kInf);
            INFO("lane " << i);
            REQUIRE(((simd::bits(v.found) >> i) & 1u) == (h.found ? 1u : 0u));
            if (h.found) CHECK(bits(simd::get(v.t, std::size_t(i))) == bits(h.t));
            hits += h.found ? 1 : 0;
        }
        CHECK(hits == (lane7_y > 0.25f ? 7 : 8));
        if (lane7_y < 0.25f && lane7_y > 0.2f) {  // the grazing hit is still accurate: t = 2 - sqrt(r^2 - y^2)
            const double y = lane7_y;
            CHECK(std::abs(double(simd::get(v.t, 7)) - (2 - std::sqrt(0.0625 - y * y))) < 1e-5);
        }
    }
}
