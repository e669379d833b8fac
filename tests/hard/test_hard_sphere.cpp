// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_sphere.cpp — ray/sphere hard cases (docs/testing.md, T-S1, T-S2, T-S3), each
// run with the naive textbook quadratic (which must show the failure) and with the default
// (stable_fma) kernel or, for the near root of a huge sphere, the robust (compensated) one.
// Kernels run 8-wide (simd::floatv), as in the renderer; the oracle is long double on the same
// float inputs.
#include "src/geometry/sphere.hpp"
#include "tests/hard/hard_common.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

using namespace lanecast;
using namespace lanecast::hard;

namespace {

struct Roots {
    std::vector<int> valid;
    std::vector<float> t_enter, t_exit;
};

template <class P>
Roots run_roots(const RayColumns& rays, const Vec3<float>& c, float r) {
    Roots out;
    for (std::size_t i = 0; i < rays.size(); i += kW) {
        const SolidInterval<V> s = sphere_roots<V, P>(rays.packet(i), Vec3<V>(V(c.x), V(c.y), V(c.z)), V(r));
        for (std::size_t l = 0; l < kW; ++l) {
            out.valid.push_back(simd::get(s.valid, l) ? 1 : 0);
            out.t_enter.push_back(simd::get(s.t_enter, l));
            out.t_exit.push_back(simd::get(s.t_exit, l));
        }
    }
    return out;
}

// Rays from the origin through a 64 x 64 jittered grid of aim points (x, y) with |(x, y)| <= 1.5 r
// on the plane z = D, the sphere (radius r = 1) centred on (0, 0, D).
RayColumns far_sphere_rays(float distance, std::uint64_t seed) {
    test::Rng rng(seed);
    RayColumns rays;
    for (int i = 0; i < 64; ++i)
        for (int j = 0; j < 64; ++j) {
            const float x = -1.5f + 3.0f * (static_cast<float>(i) + rng.uniform()) / 64.0f;
            const float y = -1.5f + 3.0f * (static_cast<float>(j) + rng.uniform()) / 64.0f;
            if (x * x + y * y > 2.25f) continue;
            rays.push({0, 0, 0}, {x, y, distance});
        }
    rays.pad();
    return rays;
}

// Rays whose oracle perpendicular distance is outside [r (1 - band), r (1 + band)] and whose
// hit/miss answer differs from the oracle's.
template <class P>
int silhouette_errors(const RayColumns& rays, float distance, double band, int& checked) {
    const Vec3<float> c{0, 0, distance};
    const Roots roots = run_roots<P>(rays, c, 1.0f);
    int wrong = 0;
    checked = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const SphereOracle o = sphere_oracle({rays.ox[i], rays.oy[i], rays.oz[i]}, {rays.dx[i], rays.dy[i], rays.dz[i]}, c, 1.0f);
        if (std::fabs(static_cast<double>(o.rho) - 1.0) <= band) continue;
        ++checked;
        wrong += (roots.valid[i] != 0) != (o.rho < 1);
    }
    return wrong;
}

}  // namespace

TEST_CASE("sphere_roots: a tiny sphere far away keeps its silhouette (textbook b^2 - ac breaks it up)") {
    const std::uint64_t seed = 0x5151;
    INFO("seed ", seed);
    // D / r = 1e3: textbook discriminant error ~ 3u (D/r)^2 ~ 0.18 r^2; stable ~ 6u D/r ~ 4e-4.
    {
        const RayColumns rays = far_sphere_rays(1e3f, seed);
        int checked = 0;
        const int naive = silhouette_errors<Textbook>(rays, 1e3f, 0.01, checked);
        INFO("D = 1e3, rays outside the 1% band: ", checked, ", textbook wrong: ", naive);
        CHECK(naive > 0);  // the naive kernel really fails on this seed's rays
        CHECK(silhouette_errors<DefaultAccuracy>(rays, 1e3f, 0.01, checked) == 0);
        CHECK(silhouette_errors<StablePlain>(rays, 1e3f, 0.01, checked) == 0);
    }
    // D / r = 1e4: the textbook sphere dissolves (error ~ 18 r^2); the default keeps a 2% band.
    {
        const RayColumns rays = far_sphere_rays(1e4f, seed + 1);
        int checked = 0;
        const int naive = silhouette_errors<Textbook>(rays, 1e4f, 0.02, checked);
        INFO("D = 1e4, rays outside the 2% band: ", checked, ", textbook wrong: ", naive);
        CHECK(naive > checked / 10);
        CHECK(silhouette_errors<DefaultAccuracy>(rays, 1e4f, 0.02, checked) == 0);
    }
}

namespace {

// T-S2: a sphere of radius R about the origin, ray origins at height h = k ulp(R) above its
// surface at 8 positions around it, directions tilted from straight down (cos = 1) to cos = 0.05.
struct NearRootStats {
    int rays = 0, non_positive = 0, beyond_abs = 0, beyond_rel = 0;
    double max_rel = 0;
};

template <class P>
NearRootStats near_root_errors(float radius, int k) {
    const float ulp = std::nextafter(radius, test::kInf) - radius;
    const double h = k * static_cast<double>(ulp);
    RayColumns rays;
    std::vector<double> cosines;
    for (int i = 0; i <= 100; ++i) {
        const double ct = 1.0 - 0.95 * i / 100.0, st = std::sqrt(1.0 - ct * ct);
        for (int az = 0; az < 8; ++az) {
            const double th = 0.3 * az, ph = 0.7 * az;
            const double nx = -std::sin(th), nz = -std::cos(th);  // inward normal at the origin
            rays.push({static_cast<float>((radius + h) * std::sin(th)), 0.0f, static_cast<float>((radius + h) * std::cos(th))},
                      {static_cast<float>(ct * nx + st * std::cos(ph) * nz), static_cast<float>(st * std::sin(ph)),
                       static_cast<float>(ct * nz - st * std::cos(ph) * nx)});
            cosines.push_back(ct);
        }
    }
    rays.pad();
    cosines.resize(rays.size(), cosines.back());
    const Roots roots = run_roots<P>(rays, {0, 0, 0}, radius);
    NearRootStats s;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const SphereOracle o =
            sphere_oracle({rays.ox[i], rays.oy[i], rays.oz[i]}, {rays.dx[i], rays.dy[i], rays.dz[i]}, {0, 0, 0}, radius);
        if (!o.hit || !(o.t0 > 0)) continue;  // the rounded origin may sit inside: not this case
        ++s.rays;
        const double t = roots.t_enter[i], ref = static_cast<double>(o.t0);
        if (!roots.valid[i] || !(t > 0)) ++s.non_positive;
        const double err = std::fabs(t - ref);
        if (err > 8.0 * ulp) ++s.beyond_abs;
        const double rel = err / ref;
        s.max_rel = std::max(s.max_rel, rel);
        // Compensated bound: c is exact to ~u; q carries the discriminant's u / cos^2 error.
        if (rel > (16.0 + 2.0 / (cosines[i] * cosines[i])) * kU) ++s.beyond_rel;
    }
    return s;
}

}  // namespace

TEST_CASE("sphere_roots: the near root of a huge sphere seen from just above its surface") {
    for (const float radius : {1e4f, 1e6f}) {
        for (const int k : {4, 64, 1024}) {
            const NearRootStats naive = near_root_errors<Textbook>(radius, k);
            const NearRootStats def = near_root_errors<DefaultAccuracy>(radius, k);
            const NearRootStats robust = near_root_errors<Compensated>(radius, k);
            INFO("R = ", radius, ", h = ", k, " ulp(R); rays ", def.rays, "; max relative error of t: textbook ",
                 naive.max_rel, ", default ", def.max_rel, ", compensated ", robust.max_rel);
            REQUIRE(def.rays > 700);
            // Every variant keeps the near root positive (no self-miss of the surface below).
            CHECK(naive.non_positive == 0);
            CHECK(def.non_positive == 0);
            CHECK(robust.non_positive == 0);
            // The naive c = |f|^2 - R^2 and -b - sqrt(disc) both cancel: the textbook near root is
            // off by ~20% at k = 4 and ~1% at k = 64; Press' c / q in the default roughly thirds it
            // (c itself still cancels, docs/testing.md T-S2); only the compensated c meets the relative
            // bound, at every height and tilt.
            if (k == 4) {
                CHECK(naive.max_rel > 0.15);
                CHECK(def.max_rel < 0.1);
            }
            CHECK(def.max_rel < naive.max_rel);
            CHECK(naive.beyond_rel > naive.rays / 2);
            CHECK(def.beyond_rel > def.rays / 2);
            CHECK(robust.beyond_rel == 0);
            if (radius == 1e4f) CHECK(def.beyond_abs == 0);
            CHECK(robust.beyond_abs == 0);
        }
    }
}

TEST_CASE("sphere_roots: near-tangent rays agree with the oracle outside the stated band, and never yield NaN") {
    // Sphere r = 1 at distance D = 300: textbook discriminant error ~ 3u (D/r)^2 ~ 1.6e-2 r^2, the
    // default's ~ 6u D/r ~ 1.1e-4: the default must agree for every offset delta >= 1e-3 (10x its
    // band), the textbook must not (it misjudges some rays at delta = 1e-3 .. 1e-2).
    const float distance = 300.0f;
    const Vec3<float> c{0, 0, distance};
    const std::uint64_t seed = 0x7a9;
    INFO("seed ", seed);
    test::Rng rng(seed);
    RayColumns rays;
    std::vector<double> deltas;
    for (const double delta : {1e-1, 1e-2, 3e-3, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7}) {
        for (const double side : {-1.0, 1.0}) {
            for (int a = 0; a < 256; ++a) {
                const double phi = 2.0 * M_PI * (a + rng.uniform()) / 256.0;
                const double rho = 1.0 + side * delta;
                rays.push({0, 0, 0}, {static_cast<float>(rho * std::cos(phi)), static_cast<float>(rho * std::sin(phi)), distance});
                deltas.push_back(delta);
            }
        }
    }
    rays.pad();
    deltas.resize(rays.size(), deltas.back());
    const Roots naive = run_roots<Textbook>(rays, c, 1.0f);
    const Roots def = run_roots<DefaultAccuracy>(rays, c, 1.0f);
    int naive_wrong = 0, def_wrong = 0, nan_or_unordered = 0, off_surface = 0;
    const double eps_disc = 6.0 * kU * distance;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const SphereOracle o = sphere_oracle({rays.ox[i], rays.oy[i], rays.oz[i]}, {rays.dx[i], rays.dy[i], rays.dz[i]}, c, 1.0f);
        const double margin = std::fabs(static_cast<double>(o.rho) - 1.0);
        if (deltas[i] >= 1e-3 && margin > 5e-4) {
            naive_wrong += (naive.valid[i] != 0) != (o.rho < 1);
            def_wrong += (def.valid[i] != 0) != (o.rho < 1);
        }
        for (const Roots* r : {&naive, &def}) {
            if (r->valid[i] && !(r->t_enter[i] <= r->t_exit[i])) ++nan_or_unordered;  // NaN compares false
        }
        if (def.valid[i]) {
            // A reported hit lies on the sphere within r sqrt(8 eps_disc) + 32 u D (T-S3).
            const double t = def.t_enter[i];
            const double px = t * rays.dx[i], py = t * rays.dy[i], pz = t * rays.dz[i] - distance;
            const double off = std::fabs(std::sqrt(px * px + py * py + pz * pz) - 1.0);
            off_surface += off > std::sqrt(8.0 * eps_disc) + 32.0 * kU * distance;
        }
    }
    INFO("rays outside the band judged wrong: textbook ", naive_wrong, ", default ", def_wrong);
    CHECK(naive_wrong > 0);
    CHECK(def_wrong == 0);
    CHECK(nan_or_unordered == 0);
    CHECK(off_surface == 0);
}
