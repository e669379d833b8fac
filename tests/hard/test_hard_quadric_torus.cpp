// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_quadric_torus.cpp — the quadric and torus knobs' hard cases (docs/testing.md,
// T-Q1, T-Q2 d), run through the knob itself: the quadric solver chosen by QuadricMethod, and the
// torus solver chosen by the scene's AccuracyConfig through the stream tracer (brute force, so
// the per-kind dispatch of src/accel/accuracy_dispatch.hpp is what selects the kernel). The quadric and
// torus helpers' own suites (tests/test_quadric.cpp, tests/test_torus.cpp) cover the kernels in
// depth; these show that the naive variant behind each knob fails and the default does not.
#include "src/geometry/quadric.hpp"
#include "src/geometry/torus.hpp"
#include "src/render/trace.hpp"
#include "src/scene/compiled_scene.hpp"
#include "tests/hard/hard_common.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace lanecast;
using namespace lanecast::hard;
using LD = long double;

TEST_CASE("solve_quadratic: rays nearly parallel to a paraboloid's axis keep their near root (textbook loses it)") {
    // Paraboloid x^2 + y^2 - z = 0, o = (0.3, 0, 10), d = normalize(eps, 0, -1): along the ray
    // a t^2 + 2 b t + c with a = dx^2 + dy^2, b = ox dx + oy dy - dz / 2, c = ox^2 + oy^2 - oz
    // (in float, as the kernel's quadric_ray_quadratic would round them). Oracle: long double on
    // the same a, b, c.
    int textbook_bad = 0, stable_bad = 0, cases = 0;
    for (const double eps : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8}) {
        const double len = std::sqrt(eps * eps + 1.0);
        const float dx = static_cast<float>(eps / len), dz = static_cast<float>(-1.0 / len);
        const float ox = 0.3f, oz = 10.0f;
        const float a = dx * dx, b = ox * dx - 0.5f * dz, c = ox * ox - oz;
        const RayQuadratic<V> e{V(a), V(b), V(c)};
        const QuadraticRoots<V> tb = solve_quadratic<QuadricMethod::textbook>(e);
        const QuadraticRoots<V> st = solve_quadratic<QuadricMethod::stable>(e);
        const LD la = a, lb = b, lc = c;
        const LD q = -(lb + std::copysign(std::sqrt(lb * lb - la * lc), lb));
        // Roots: one far behind the origin (~ -2b / a) and the surface ahead, near -c / (2 b) = c / q:
        // the larger of the two, t_far.
        const LD near = std::fmax(lc / q, q / la);
        const auto bad = [&](const QuadraticRoots<V>& r) {
            const double t = simd::get(r.t_far, 0);
            return !simd::get(r.far_ok, 0) || !(std::fabs(static_cast<double>((t - near) / near)) <= 1e-5);
        };
        INFO("eps ", eps, ": root ahead ", static_cast<double>(near), ", textbook ", simd::get(tb.t_far, 0), ", stable ",
             simd::get(st.t_far, 0));
        ++cases;
        textbook_bad += bad(tb);
        stable_bad += bad(st);
        CHECK_FALSE(bad(st));
    }
    INFO("cases ", cases, ": textbook wrong ", textbook_bad, ", stable wrong ", stable_bad);
    CHECK(textbook_bad >= 3);  // a / b^2 below ~1e-6: the textbook (-b + sqrt)/a cancels to nothing
    CHECK(stable_bad == 0);
}

namespace {

// Rays perpendicular to a thin tube (R = 1, r = rho) through its centre line, aim offsets within
// 0.99 r (T-Q2 d), traced as a stream through a scene holding the one torus, with the scene's
// accuracy config; returns the hit rate.
double thin_tube_hit_rate(double rho, const char* accuracy, int n) {
    CompiledScene scene;
    TorusSoA& tori = std::get<kind_id<TorusKind>>(scene.tables);
    tori.resize(1);
    store_torus(tori, 0, make_torus(1.0, rho, Affine3::identity()), 0);
    tori.count = 1;
    scene.accuracy = parse_accuracy(accuracy);
    test::Rng rng(0x7071);
    RaySoA rays;
    rays.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double phi = 2.0 * M_PI * rng.uniform(), off = 0.99 * rho * (2.0 * rng.uniform() - 1.0);
        const double c = std::cos(phi), s = std::sin(phi);
        if (i % 2 == 0)
            rays.set(i, {float(c * (1 + off)), 2.0f, float(s * (1 + off))}, {0, -1, 0}, 0.0f, test::kInf);
        else
            rays.set(i, {float(3 * c), float(off), float(3 * s)}, {float(-c), 0, float(-s)}, 0.0f, test::kInf);
    }
    HitSoA hits;
    hits.resize(rays.count);
    trace_closest<V>(scene, rays, hits);
    int hit = 0;
    for (int i = 0; i < n; ++i) hit += hits.is_hit(static_cast<std::size_t>(i));
    return double(hit) / n;
}

}  // namespace

TEST_CASE("trace_closest: thin tori (r/R = 1e-2, 1e-3) are hit with the default solver, not with torus=ferrari") {
    for (const double rho : {1e-2, 1e-3}) {
        const double isolate = thin_tube_hit_rate(rho, "default", 20000);
        const double ferrari = thin_tube_hit_rate(rho, "default,torus=ferrari", 20000);
        INFO("r/R = ", rho, ": hit rate default (isolate) ", isolate, ", torus=ferrari ", ferrari);
        CHECK(isolate >= 0.9999);
        CHECK(ferrari < 0.9999);
    }
}
