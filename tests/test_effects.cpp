// SPDX-License-Identifier: Apache-2.0
// tests/test_effects.cpp — effects beyond local Phong shading: effect planning, ray-kind counts, area lights, emission,
// attenuation, reflection/refraction (Snell, total internal reflection), anti-aliasing.
//
// Image-level tests render small versions of scenes/effects/*.json and the showcase; the kernel
// tests check refract()/reflect() against closed-form answers in double.
#include "src/render/render_image.hpp"
#include "src/scene/acceleration.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "src/shading/lights.hpp"
#include "src/shading/secondary.hpp"
#include "tests/isa.hpp"
#include "tests/render_fixture.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

using namespace lanecast;

namespace {

scene::Description load_description(const std::string& relative, int width, int height) {
    scene::Description d = scene::load_scene(std::string(LANECAST_SOURCE_DIR) + "/" + relative);
    d.image.width = width;
    d.image.height = height;
    return d;
}

CompiledScene prepared(const scene::Description& d) {
    CompiledScene s = scene::compile(d);
    build_bvh_into(s);
    return s;
}

using testing::Rendered;
Rendered render(const CompiledScene& s, Backend backend = Backend::simd, int threads = 2) {
    return testing::render_counted(s, backend, threads);
}

template <class A, class B>
bool same_bits(const A& a, const B& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

template <class A, class B>
double rmse(const A& a, const B& b) {
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i) sum += (double(a[i]) - double(b[i])) * (double(a[i]) - double(b[i]));
    return std::sqrt(sum / double(a.size()));
}

const char* const kEffectScenes[] = {"scenes/effects/area-light.json",   "scenes/effects/area-light-center.json",
                                     "scenes/effects/reflection.json",   "scenes/effects/refraction.json",
                                     "scenes/effects/emission.json",     "scenes/effects/lamp.json",
                                     "scenes/effects/attenuation.json",  "scenes/effects/antialias.json",
                                     "scenes/effects/antialias-adaptive.json", "scenes/showcase.json",
                                     "scenes/effects/glass-shadow.json",  "scenes/effects/glass-tinted.json",
                                     "scenes/effects/glass-area-spot.json", "scenes/effects/glass-touching.json",
                                     "scenes/pov/glass-deep.json",         "scenes/implicit.json",
                                     "scenes/blobs.json",                  "scenes/blobby.json",
                                     "scenes/patches.json",                "scenes/capped.json",
                                     "scenes/csg.json",                    "scenes/heightfield.json",
                                     "scenes/sweeps.json"};

}  // namespace

TEST_CASE("render_image: no shadow-casting light traces zero shadow rays") {
    scene::Description d = load_description("scenes/showcase.json", 96, 54);
    for (scene::LightDesc& l : d.lights) l.shadows = false;
    const Rendered r = render(prepared(d));
    CHECK(r.rays.shadow == 0);
    CHECK(r.rays.area_shadow == 0);
    // ... while the scene as written does trace them.
    const Rendered with = render(prepared(load_description("scenes/showcase.json", 96, 54)));
    CHECK(with.rays.shadow > 0);
}

TEST_CASE("render_image: no reflective or transparent material traces zero secondary rays") {
    scene::Description d = load_description("scenes/showcase.json", 96, 54);
    for (scene::MaterialDesc& m : d.materials) m.reflectivity = 0;
    Rendered r = render(prepared(d));
    CHECK(r.rays.reflection == 0);
    for (scene::MaterialDesc& m : d.materials) m.transparency = 0;
    r = render(prepared(d));
    CHECK(r.rays.reflection == 0);
    CHECK(r.rays.refraction == 0);
    const Rendered with = render(prepared(load_description("scenes/showcase.json", 96, 54)));
    CHECK(with.rays.reflection > 0);
    CHECK(with.rays.refraction > 0);
}

TEST_CASE("render_image: 1 sample per pixel and no area light cast one primary ray per pixel") {
    scene::Description d = load_description("scenes/showcase.json", 96, 54);
    d.render.samples_per_pixel = 1;
    d.render.adaptive_threshold = -1;
    for (scene::LightDesc& l : d.lights)
        if (l.type == LightType::rect || l.type == LightType::disc) l.sampling = scene::AreaSampling::center;
    const Rendered r = render(prepared(d));
    CHECK(r.rays.primary == 96u * 54u);
    CHECK(r.rays.area_shadow == 0);
}

TEST_CASE("render_image: switching on an effect the scene does not use leaves every bit unchanged") {
    // Only local effects in the scene: only local effects are planned.
    scene::Description d = load_description("scenes/showcase.json", 120, 68);
    d.lights.erase(std::remove_if(d.lights.begin(), d.lights.end(),
                                  [](const scene::LightDesc& l) {
                                      return l.type == LightType::rect || l.type == LightType::disc;
                                  }),
                   d.lights.end());
    for (scene::LightDesc& l : d.lights) l.attenuation = {1, 0, 0};
    for (scene::MaterialDesc& m : d.materials) m.reflectivity = m.transparency = 0, m.emission = {0, 0, 0};
    d.render.samples_per_pixel = 1;
    const CompiledScene base = prepared(d);
    REQUIRE(!base.effects.has(Effect::reflection));
    REQUIRE(!base.effects.has(Effect::area_lights));
    for (Backend backend : {Backend::simd, Backend::scalar}) {
        const Rendered plain = render(base, backend);
        for (Effect e : {Effect::reflection, Effect::refraction, Effect::area_lights, Effect::emissive_materials, Effect::visible_lights,
                         Effect::attenuation}) {
            CompiledScene forced = base;
            forced.effects.add(e);
            const Rendered r = render(forced, backend);
            INFO("effect ", effect_name(e), ", backend ", backend_name(backend));
            CHECK(same_bits(plain.fb.rgb, r.fb.rgb));
            CHECK(r.rays.total() == plain.rays.total());
        }
    }
}

namespace {
// The SIMD image at every ISA, at 1 and 2 threads, equals the scalar one bit for bit, with
// the same ray counts and no NaN or Inf.
void check_bit_identical(const CompiledScene& s) {
    const Rendered scalar1 = render(s, Backend::scalar, 1);
    test::for_each_isa([&](platform::Isa) {
        const Rendered simd2 = render(s, Backend::simd, 2);
        const Rendered simd1 = render(s, Backend::simd, 1);
        CHECK(same_bits(simd2.fb.rgb, scalar1.fb.rgb));
        CHECK(same_bits(simd2.fb.rgb, simd1.fb.rgb));
        CHECK(simd2.rays.total() == scalar1.rays.total());
        for (float v : simd2.fb.rgb) REQUIRE(std::isfinite(v));
    });
}
}  // namespace

TEST_CASE("render_image: every effect scene is bit-identical scalar vs SIMD (every ISA) and at 1 and 2 threads") {
    for (const char* path : kEffectScenes) {
        INFO(path);
        check_bit_identical(prepared(load_description(path, 72, 40)));
    }
}

#if LANECAST_GENERATED_SCENES
TEST_CASE("render_image: the generated large height field is bit-identical scalar vs SIMD (every ISA) and at 1 and 2 threads") {
    // build/scenes/heightfield-large.json, beside its 4096 x 4096 map (CMakeLists.txt builds both).
    scene::Description d = scene::load_scene(std::string(LANECAST_BINARY_DIR) + "/scenes/heightfield-large.json");
    d.image.width = 96, d.image.height = 54;
    check_bit_identical(prepared(d));
}
TEST_CASE("render_image: the generated CSG of 1,000 spheres from a cube is bit-identical scalar vs SIMD and at 1 and 2 threads") {
    // build/scenes/csg-cheese.json (scenes/generators/make_csg_cheese.cpp): 1,001 and 401 leaves.
    scene::Description d = scene::load_scene(std::string(LANECAST_BINARY_DIR) + "/scenes/csg-cheese.json");
    d.image.width = 96, d.image.height = 54;
    check_bit_identical(prepared(d));
}
#endif

TEST_CASE("compile: the plan of each effect scene names its effect") {
    const auto plan = [](const char* path) { return scene::compile(load_description(path, 8, 8)).effects; };
    CHECK(plan("scenes/effects/area-light.json").has(Effect::area_lights));
    CHECK(!plan("scenes/effects/area-light-center.json").has(Effect::area_lights));
    CHECK(plan("scenes/effects/area-light-center.json").has(Effect::visible_lights));
    CHECK(plan("scenes/effects/reflection.json").has(Effect::reflection));
    CHECK(!plan("scenes/effects/reflection.json").has(Effect::refraction));
    CHECK(plan("scenes/effects/refraction.json").has(Effect::refraction));
    CHECK(plan("scenes/effects/emission.json").has(Effect::emissive_materials));
    CHECK(plan("scenes/effects/lamp.json").has(Effect::spot_cones));
    CHECK(plan("scenes/effects/lamp.json").has(Effect::attenuation));
    CHECK(plan("scenes/effects/antialias.json").has(Effect::supersampling));
    CHECK(!plan("scenes/effects/antialias.json").has(Effect::adaptive_aa));
    CHECK(plan("scenes/effects/antialias-adaptive.json").has(Effect::adaptive_aa));
    CHECK(plan("scenes/effects/glass-shadow.json").has(Effect::transmitted_shadows));
    CHECK(!plan("scenes/effects/glass-shadow.json").has(Effect::absorption));
    CHECK(plan("scenes/effects/glass-tinted.json").has(Effect::absorption));
    CHECK(plan("scenes/effects/glass-area-spot.json").has(Effect::spot_cones));
    CHECK(!plan("scenes/effects/refraction.json").has(Effect::absorption));
    // max_depth 0: no bounce, so no reflection effect.
    scene::Description d = load_description("scenes/effects/reflection.json", 8, 8);
    d.render.max_depth = 0;
    CHECK(!scene::compile(d).effects.has(Effect::reflection));
}

TEST_CASE("compile: a disabled effect renders as if the scene did not use it") {
    scene::Description d = load_description("scenes/effects/reflection.json", 64, 40);
    d.render.disable_effects = {"reflection"};
    const Rendered off = render(prepared(d));
    CHECK(off.rays.reflection == 0);
    scene::Description plain = load_description("scenes/effects/reflection.json", 64, 40);
    for (scene::MaterialDesc& m : plain.materials) m.reflectivity = 0;
    CHECK(same_bits(off.fb.rgb, render(prepared(plain)).fb.rgb));
}

TEST_CASE("render_image: area-light soft shadows converge to the many-sample reference") {
    // RMSE against a 256-sample reference falls as the sample count grows (stratified sampling:
    // roughly as 1 / N^0.75 in penumbrae; each 4x step must at least shrink it by a third).
    const auto with_samples = [](int n) {
        scene::Description d = load_description("scenes/effects/area-light.json", 80, 50);
        for (scene::LightDesc& l : d.lights) l.samples = n;
        return render(prepared(d)).fb.rgb;
    };
    const auto reference = with_samples(256);
    double previous = 1e30;
    for (int n : {1, 4, 16, 64}) {
        const double e = rmse(with_samples(n), reference);
        INFO("samples ", n, " rmse ", e);
        CHECK(e < previous * 0.67);
        previous = e;
    }
    // The centre approximation (hard shadows) is farther from the reference than 16 samples.
    scene::Description c = load_description("scenes/effects/area-light.json", 80, 50);
    for (scene::LightDesc& l : c.lights) l.sampling = scene::AreaSampling::center;
    CHECK(rmse(render(prepared(c)).fb.rgb, reference) > rmse(with_samples(16), reference));
}

TEST_CASE("refract: Snell's law on known-answer rays, scalar and SIMD alike") {
    // Air into glass (eta = 1 / 1.5) and glass into air below the critical angle.
    for (double eta : {1.0 / 1.5, 1.0 / 1.33, 1.2}) {
        for (double degrees : {0.0, 10.0, 30.0, 45.0, 50.0}) {
            const double ti = degrees * std::numbers::pi / 180.0;
            if (eta * std::sin(ti) >= 1) continue;
            const Vec3<float> d{static_cast<float>(std::sin(ti)), static_cast<float>(-std::cos(ti)), 0.0f};
            const Vec3<float> n{0.0f, 1.0f, 0.0f};
            const Refraction<float> r = refract(d, n, static_cast<float>(eta));
            INFO("eta ", eta, " angle ", degrees);
            REQUIRE(!r.total);
            const double expected_sin = eta * std::sin(ti);
            CHECK(std::abs(double(r.dir.x) - expected_sin) < 2e-6);                     // sin t = eta sin i
            CHECK(std::abs(double(r.dir.y) + std::sqrt(1 - expected_sin * expected_sin)) < 2e-6);  // continues down
            CHECK(r.dir.z == 0.0f);                                                       // in the plane of incidence
            const Refraction<simd::floatv> rv = refract(Vec3<simd::floatv>(simd::floatv(d.x), simd::floatv(d.y), simd::floatv(d.z)),
                                                        Vec3<simd::floatv>(simd::floatv(0.f), simd::floatv(1.f), simd::floatv(0.f)),
                                                        simd::floatv(static_cast<float>(eta)));
            for (std::size_t lane = 0; lane < simd::kWidth; ++lane) {
                CHECK(simd::get(rv.dir.x, lane) == r.dir.x);
                CHECK(simd::get(rv.dir.y, lane) == r.dir.y);
            }
        }
    }
}

TEST_CASE("refract: a ray through a glass sphere leaves deviated by 2 (theta_i - theta_t)") {
    // A ray parallel to the axis at height h meets a unit sphere at incidence asin(h); after two
    // refractions (in, out) its direction has turned by 2 (theta_i - theta_t) towards the axis.
    const double ior = 1.5;
    for (double h : {0.0, 0.2, 0.5, 0.8}) {
        const double z1 = -std::sqrt(1 - h * h);
        const Vec3<double> p1{0, h, z1};
        const Vec3<float> n1{0.0f, static_cast<float>(p1.y), static_cast<float>(p1.z)};  // outward = facing
        const Refraction<float> in = refract(Vec3<float>{0, 0, 1}, n1, static_cast<float>(1 / ior));
        REQUIRE(!in.total);
        // Second intersection inside the sphere: p1 + s t with |p| = 1, s = -2 p1.t.
        const Vec3<double> t{in.dir.x, in.dir.y, in.dir.z};
        const double s = -2 * dot(p1, t);
        const Vec3<double> p2 = p1 + t * s;
        const Vec3<float> n2{static_cast<float>(-p2.x), static_cast<float>(-p2.y), static_cast<float>(-p2.z)};  // facing in
        const Refraction<float> out = refract(in.dir, n2, static_cast<float>(ior));
        REQUIRE(!out.total);
        const double ti = std::asin(h), tt = std::asin(h / ior);
        const double deviation = std::atan2(-double(out.dir.y), double(out.dir.z));
        INFO("h ", h, " deviation ", deviation);
        CHECK(std::abs(deviation - 2 * (ti - tt)) < 1e-5);
    }
}

TEST_CASE("refract: total internal reflection starts at the critical angle") {
    const double ior = 1.5;  // glass to air: eta = 1.5, critical angle asin(1 / 1.5) = 41.81 degrees
    const double critical = std::asin(1 / ior);
    const Vec3<float> n{0.0f, 1.0f, 0.0f};
    for (double delta : {-1e-3, -1e-4, 1e-4, 1e-3, 0.2}) {
        const double ti = critical + delta;
        const Vec3<float> d{static_cast<float>(std::sin(ti)), static_cast<float>(-std::cos(ti)), 0.0f};
        const Refraction<float> r = refract(d, n, static_cast<float>(ior));
        INFO("delta ", delta);
        CHECK(r.total == (delta > 0));
        if (r.total) {
            const Vec3<float> m = reflect(d, n);
            CHECK(r.dir.x == m.x);
            CHECK(r.dir.y == m.y);
            CHECK(r.dir.y > 0.0f);  // back up, the mirror direction
        }
    }
}

TEST_CASE("sample_light: attenuation is 1 / (c + l d + q d^2) and the soft edge ramps inside the cone") {
    Light l;
    l.type = LightType::point;
    l.position = {0, 4, 0};
    l.attenuation = {0.5f, 0.25f, 0.125f};
    l.attenuated = true;
    const LightSample<float> s = sample_light(l, Vec3<float>{0, 0, 0});
    CHECK(s.radiance.x == doctest::Approx(1.0 / (0.5 + 0.25 * 4 + 0.125 * 16)).epsilon(1e-6));
    Light spot;
    spot.type = LightType::spot;
    spot.position = {0, 1, 0};
    spot.direction = {0, -1, 0};
    spot.cos_cone = static_cast<float>(std::cos(30 * std::numbers::pi / 180));
    spot.cos_inner = static_cast<float>(std::cos(20 * std::numbers::pi / 180));
    const auto at = [&](double degrees) {
        const double a = degrees * std::numbers::pi / 180;
        return sample_light(spot, Vec3<float>{static_cast<float>(std::tan(a)), 0, 0}).radiance.x;
    };
    CHECK(at(10) == 1.0f);
    CHECK(at(25) > 0.0f);
    CHECK(at(25) < 1.0f);
    CHECK(at(29) < at(25));
    CHECK(at(31) == 0.0f);
}

TEST_CASE("render_image: emission lights a surface with no light at all") {
    scene::Description d = load_description("scenes/effects/emission.json", 48, 30);
    d.lights.clear();
    d.ambient = {0, 0, 0};
    const Rendered r = render(prepared(d));
    float brightest = 0;
    for (float v : r.fb.rgb) brightest = std::max(brightest, v);
    CHECK(brightest > 0.5f);  // the glowing ball and bars
    CHECK(r.rays.shadow == 0);
}

TEST_CASE("render_image: stratified samples per pixel cast spp primary rays per pixel; adaptive fewer") {
    scene::Description d = load_description("scenes/effects/antialias.json", 64, 40);
    const Rendered full = render(prepared(d));
    CHECK(full.rays.primary == 64u * 40u * 16u);
    d.render.adaptive_threshold = 0.05;
    const Rendered adaptive = render(prepared(d));
    CHECK(adaptive.rays.primary > 64u * 40u);
    CHECK(adaptive.rays.primary < full.rays.primary / 3);
    // Edges are smoothed: against the 16-sample image, the adaptive one is closer than the
    // one-sample image.
    d.render.samples_per_pixel = 1;
    d.render.adaptive_threshold = -1;
    const Rendered one = render(prepared(d));
    CHECK(rmse(one.fb.rgb, full.fb.rgb) > rmse(adaptive.fb.rgb, full.fb.rgb));
}
