// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_nonfinite.cpp — NaN and Inf in ray or primitive data never produce NaN in
// hits (every kernel variant of every knob) or in pixels (a rendered scene whose sphere table was
// poisoned after compilation), and the reciprocal knob's accuracy (docs/testing.md, T-R1).
//
// Teeth: the detector is first run on a naive acceptance test written negatively
// (!(t < t_min) && !(t > t_max)), the usual way NaN slips into a hit record, and must catch it;
// the raw reciprocal estimate must fail T-R1's 2^-21 bound that estimate + Newton meets.
#include "src/geometry/sphere.hpp"
#include "src/geometry/triangle.hpp"
#include "src/render/render_image.hpp"
#include "src/scene/acceleration.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "tests/hard/hard_common.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

using namespace lanecast;
using namespace lanecast::hard;

namespace {

// x, or (one time in 24) NaN, +-Inf or a huge finite value.
float poisoned(test::Rng& rng, float x) {
    switch (rng.below(96)) {
        case 0: return test::kNaN;
        case 1: return test::kInf;
        case 2: return -test::kInf;
        case 3: return 3e38f;
        default: return x;
    }
}

// Rays from a box of half-size 4 aimed at a random point near the origin (so that ordinary lanes
// hit often), then poisoned field by field.
RayPacket<V> poisoned_rays(test::Rng& rng) {
    alignas(32) float f[6][kW];
    for (std::size_t l = 0; l < kW; ++l) {
        const Vec3<float> o = rng.in_box(4.0f), target = rng.in_box(0.5f);
        const float v[6] = {o.x, o.y, o.z, target.x - o.x, target.y - o.y, target.z - o.z};
        for (int k = 0; k < 6; ++k) f[k][l] = poisoned(rng, v[k]);
    }
    return {{V::load_aligned(f[0]), V::load_aligned(f[1]), V::load_aligned(f[2])},
            {V::load_aligned(f[3]), V::load_aligned(f[4]), V::load_aligned(f[5])},
            V(0.0f),
            V(test::kInf)};
}

struct NanCount {
    int hits = 0, nan_hits = 0;
};

template <class P>
NanCount sphere_nan_hits(std::uint64_t seed, int n) {
    test::Rng rng(seed);
    NanCount c;
    for (int k = 0; k < n; ++k) {
        const RayPacket<V> ray = poisoned_rays(rng);
        const Vec3<float> cf = rng.in_box(0.5f);
        const Vec3<V> center(V(poisoned(rng, cf.x)), V(poisoned(rng, cf.y)), V(poisoned(rng, cf.z)));
        const V radius(std::fabs(poisoned(rng, rng.uniform(0.5f, 2.0f))));
        HitPacket<V> hit = no_hit(ray);
        intersect_sphere<V, P>(ray, center, radius, simd::index_of<V>(0), 0, hit);
        const auto h = hit_lanes(hit);
        c.hits += simd::count(h);
        c.nan_hits += simd::count(h && !(hit.t == hit.t));
    }
    return c;
}

template <class P>
NanCount triangle_nan_hits(std::uint64_t seed, int n) {
    test::Rng rng(seed);
    NanCount c;
    for (int k = 0; k < n; ++k) {
        const RayPacket<V> ray = poisoned_rays(rng);
        Vec3<V> v[3];
        for (auto& x : v) {
            const Vec3<float> p = rng.in_box(2.0f);
            x = Vec3<V>(V(poisoned(rng, p.x)), V(poisoned(rng, p.y)), V(poisoned(rng, p.z)));
        }
        HitPacket<V> hit = no_hit(ray);
        intersect_triangle<V, P>(ray, v[0], v[1], v[2], simd::index_of<V>(0), 2, hit);
        const auto h = hit_lanes(hit);
        c.hits += simd::count(h);
        c.nan_hits += simd::count(h && !((hit.t == hit.t) && (hit.u == hit.u) && (hit.v == hit.v)));
    }
    return c;
}

}  // namespace

TEST_CASE("kernels: NaN or Inf in ray or primitive data never produce a NaN hit, in every accuracy variant") {
    const std::uint64_t seed = 0x4a4;
    INFO("seed ", seed);
    // The detector's teeth: the textbook roots accepted with negated compares take NaN t as hits.
    {
        test::Rng rng(seed);
        int naive_nan = 0;
        for (int k = 0; k < 4000; ++k) {
            const RayPacket<V> ray = poisoned_rays(rng);
            const SolidInterval<V> s = sphere_roots<V, Textbook>(ray, Vec3<V>(V(0), V(0), V(0)), V(1));
            const auto naive_accept = !(s.t_enter < ray.t_min) && !(s.t_enter > ray.t_max);
            naive_nan += simd::count(naive_accept && !(s.t_enter == s.t_enter));
        }
        INFO("naive negated-compare acceptance: NaN hits ", naive_nan);
        CHECK(naive_nan > 0);
    }
    const NanCount s_def = sphere_nan_hits<DefaultAccuracy>(seed, 4000);
    const NanCount s_tb = sphere_nan_hits<Textbook>(seed, 4000);
    const NanCount s_st = sphere_nan_hits<StablePlain>(seed, 4000);
    const NanCount s_cp = sphere_nan_hits<Compensated>(seed, 4000);
    const NanCount s_fast = sphere_nan_hits<Fast>(seed, 4000);
    const NanCount s_nr = sphere_nan_hits<Accuracy<SphereMethod::stable_fma, TriangleMethod::watertight, DivisionMethod::newton>>(seed, 4000);
    INFO("sphere hits (NaN): default ", s_def.hits, " (", s_def.nan_hits, "), textbook ", s_tb.hits, " (", s_tb.nan_hits,
         "), fast ", s_fast.hits, " (", s_fast.nan_hits, ")");
    CHECK(s_def.hits > 100);  // the poisoned set still has ordinary hits: the check is not vacuous
    for (const NanCount& c : {s_def, s_tb, s_st, s_cp, s_fast, s_nr}) CHECK(c.nan_hits == 0);
    const NanCount t_def = triangle_nan_hits<DefaultAccuracy>(seed + 1, 4000);
    const NanCount t_mt = triangle_nan_hits<MollerTrumbore>(seed + 1, 4000);
    const NanCount t_fast = triangle_nan_hits<Fast>(seed + 1, 4000);
    INFO("triangle hits (NaN): watertight ", t_def.hits, " (", t_def.nan_hits, "), MT ", t_mt.hits, " (", t_mt.nan_hits,
         "), fast ", t_fast.hits, " (", t_fast.nan_hits, ")");
    CHECK(t_def.hits > 100);
    for (const NanCount& c : {t_def, t_mt, t_fast}) CHECK(c.nan_hits == 0);
}

TEST_CASE("render_image: NaN and Inf in primitive data never reach a pixel, in the default and the fast mode") {
    scene::Description d = scene::load_scene(std::string(LANECAST_SOURCE_DIR) + "/scenes/showcase.json");
    d.image.width = 64;
    d.image.height = 48;
    for (const char* mode : {"default", "fast", "robust"}) {
        CompiledScene s = scene::compile(d);
        s.accuracy = parse_accuracy(mode);
        // Poison the sphere table after compilation (the scene loader refuses such values) and
        // trace without a BVH (brute force: the BVH builder is not what this tests).
        SphereSoA& spheres = std::get<kind_id<SphereKind>>(s.tables);
        REQUIRE(spheres.count >= 3);
        spheres.center_x[0] = test::kNaN;
        spheres.radius[1] = test::kInf;
        spheres.center_z[2] = -test::kInf;
        Framebuffer fb;
        RenderOptions o;
        o.threads = 1;
        render_image(s, o, fb);
        int non_finite = 0;
        for (const float x : fb.rgb) non_finite += !std::isfinite(x);
        for (const float x : fb.depth) non_finite += !std::isfinite(x);
        INFO("mode ", std::string(mode), ": non-finite channel values ", non_finite);
        CHECK(non_finite == 0);
    }
}

TEST_CASE("reciprocal: estimate + Newton meets the 2^-21 bound that the raw estimate fails (T-R1)") {
    const std::uint64_t seed = 0x4c1;
    INFO("seed ", seed);
    test::Rng rng(seed);
    double worst_raw = 0, worst_newton = 0, worst_exact = 0;
    for (int k = 0; k < 20000; ++k) {
        alignas(32) float x[kW];
        for (float& v : x) v = (rng.coin() ? 1.0f : -1.0f) * std::pow(10.0f, rng.uniform(-30.0f, 30.0f));
        const V xv = V::load_aligned(x);
        const V raw = reciprocal<DivisionMethod::estimate>(xv);
        const V newton = reciprocal<DivisionMethod::newton>(xv);
        const V exact = reciprocal<DivisionMethod::exact>(xv);
        for (std::size_t l = 0; l < kW; ++l) {
            const double ref = 1.0 / static_cast<double>(x[l]);
            worst_raw = std::max(worst_raw, std::fabs(simd::get(raw, l) / ref - 1.0));
            worst_newton = std::max(worst_newton, std::fabs(simd::get(newton, l) / ref - 1.0));
            worst_exact = std::max(worst_exact, std::fabs(simd::get(exact, l) / ref - 1.0));
        }
    }
    INFO("max relative error: raw estimate ", worst_raw, ", estimate + Newton ", worst_newton, ", exact ", worst_exact);
    CHECK(worst_raw > 0x1p-21);  // ~1.5 * 2^-12 on AVX: not usable for t or barycentrics
    CHECK(worst_raw <= 1.5 * 0x1p-12);
    CHECK(worst_newton <= 0x1p-21);
    CHECK(worst_exact <= 0x1p-24);
}
