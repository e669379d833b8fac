// SPDX-License-Identifier: Apache-2.0
// tests/test_glass.cpp — light through transparent objects (src/render/light_through_glass.hpp),
// tinted transmission and Beer-Lambert absorption, per-object no_shadow, adaptive depth
// (render.min_weight), area spotlights and their centre highlights, with known answers.
//
// The shadow cases light one floor point, the image's centre (the origin), by a point light
// straight above it at height 5, with a slab between them at heights 2 .. 2.5 that the camera
// does not look through: the floor's radiance there is N.L Im times what the slab lets through.
#include "src/render/render_image.hpp"
#include "src/scene/acceleration.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "src/shading/lights.hpp"
#include "tests/render_fixture.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

using namespace lanecast;

namespace {

using testing::Rendered;

Rendered render_text(const std::string& text, Backend backend = Backend::simd, int threads = 1) {
    CompiledScene s = scene::compile(scene::parse_scene(text, "glass.json"));
    build_bvh_into(s);
    return testing::render_counted(s, backend, threads);
}

// The floor under a slab of `slab_material` (empty: no slab); `extra` joins the slab object.
std::string slab_scene(const std::string& slab_material, const std::string& extra = "",
                       const std::string& render = "\"max_depth\": 2",
                       const std::string& camera = "\"eye\": [0, 3, -6], \"target\": [0, 0, 0]") {
    std::string objects = "{\"type\": \"plane\", \"point\": [0, 0, 0], \"normal\": [0, 1, 0], \"material\": \"floor\"}";
    if (!slab_material.empty())
        objects += ",\n{\"type\": \"box\", \"min\": [-1, 2, -1], \"max\": [1, 2.5, 1], \"material\": \"slab\"" + extra + "}";
    return "{\"lanecast\": 1, \"image\": {\"width\": 9, \"height\": 9},\n"
           "\"camera\": {" + camera + ", \"fov\": 30},\n\"ambient\": [1, 1, 1],\n"
           "\"materials\": {\"floor\": {\"color\": [1, 1, 1], \"ka\": 0, \"kd\": 1},\n"
           "  \"slab\": " + (slab_material.empty() ? std::string("{\"color\": [1, 1, 1]}") : slab_material) + "},\n"
           "\"lights\": [{\"type\": \"point\", \"position\": [0, 5, 0]}],\n"
           "\"objects\": [" + objects + "],\n"
           "\"render\": {" + render + "}}\n";
}

// The centre pixel's colour.
Vec3<float> centre(const Framebuffer& fb) {
    const std::size_t p = 3 * (static_cast<std::size_t>(fb.height / 2) * static_cast<std::size_t>(fb.width) +
                               static_cast<std::size_t>(fb.width / 2));
    return {fb.rgb[p], fb.rgb[p + 1], fb.rgb[p + 2]};
}

}  // namespace

TEST_CASE("light through glass: each surface a shadow ray crosses multiplies the light by its transmitted colour") {
    const Vec3<float> open = centre(render_text(slab_scene("")).fb);
    REQUIRE(open.x > 0.01f);
    const Rendered opaque = render_text(slab_scene("{\"color\": [1, 1, 1]}"));
    CHECK(centre(opaque.fb).x == 0.0f);
    CHECK(opaque.rays.transmitted_shadow == 0);  // no transparent material: the plan has no walk

    const Rendered clear = render_text(slab_scene("{\"color\": [1, 1, 1], \"transparency\": 1, \"ior\": 1.5}"));
    CHECK(centre(clear.fb).x == open.x);  // two crossings at 1: the light whole, to the bit
    CHECK(clear.rays.transmitted_shadow > 0);

    const Vec3<float> half = centre(render_text(slab_scene("{\"color\": [1, 1, 1], \"transparency\": 0.5}")).fb);
    CHECK(half.x == doctest::Approx(open.x * 0.25f).epsilon(1e-6));

    // filter: the light tinted by the colour at each crossing.
    const Vec3<float> tinted = centre(render_text(slab_scene("{\"color\": [1, 0.5, 0], \"filter\": 1}")).fb);
    CHECK(tinted.x == doctest::Approx(open.x).epsilon(1e-6));
    CHECK(tinted.y == doctest::Approx(open.y * 0.25f).epsilon(1e-6));
    CHECK(tinted.z == 0.0f);

    // Beer-Lambert over the 0.5 the shadow ray runs inside the slab.
    const Vec3<float> absorbed =
        centre(render_text(slab_scene("{\"color\": [1, 1, 1], \"transparency\": 1, \"absorption\": [1, 0, 2]}")).fb);
    CHECK(absorbed.x == doctest::Approx(open.x * std::exp(-0.5f)).epsilon(1e-5));
    CHECK(absorbed.y == doctest::Approx(open.y).epsilon(1e-6));
    CHECK(absorbed.z == doctest::Approx(open.z * std::exp(-1.0f)).epsilon(1e-5));

    // Switched off, glass shadows like stone again.
    const Vec3<float> off = centre(
        render_text(slab_scene("{\"color\": [1, 1, 1], \"transparency\": 1}", "",
                               "\"max_depth\": 2, \"disable_effects\": [\"transmitted_shadows\"]"))
            .fb);
    CHECK(off.x == 0.0f);
}

TEST_CASE("light through glass: min_weight ends the walk; opaque behind glass still blocks") {
    // 0.1 ^ 2 = 0.01 passes the default 1/255; min_weight 0.05 counts it as blocked.
    const std::string faint = "{\"color\": [1, 1, 1], \"transparency\": 0.1}";
    CHECK(centre(render_text(slab_scene(faint)).fb).x > 0.0f);
    CHECK(centre(render_text(slab_scene(faint, "", "\"max_depth\": 2, \"min_weight\": 0.05")).fb).x == 0.0f);
}

TEST_CASE("no_shadow: an object that casts no shadow lets the light through, and is still seen") {
    const Vec3<float> open = centre(render_text(slab_scene("")).fb);
    const Rendered r = render_text(slab_scene("{\"color\": [1, 1, 1]}", ", \"no_shadow\": true"));
    CHECK(centre(r.fb).x == open.x);
    // Still seen: a camera under the slab looking up sees its ambient red, not the black sky.
    const Vec3<float> seen = centre(render_text(slab_scene("{\"color\": [1, 0, 0], \"ka\": 1, \"kd\": 0}", ", \"no_shadow\": true",
                                                           "\"max_depth\": 2", "\"eye\": [0, 1, 0], \"target\": [0, 2, 0.001]"))
                                            .fb);
    CHECK(seen.x == doctest::Approx(1.0f));
    CHECK(seen.y == 0.0f);
}

TEST_CASE("min_weight: faint branches are pruned within the budget; 0 traces every one") {
    scene::Description d = scene::load_scene(std::string(LANECAST_SOURCE_DIR) + "/scenes/pov/glass-deep.json");
    d.image.width = 64;
    d.image.height = 48;
    const auto run = [&](double min_weight) {
        scene::Description e = d;
        e.render.min_weight = min_weight;
        CompiledScene s = scene::compile(e);
        build_bvh_into(s);
        return testing::render_counted(s);
    };
    const Rendered exhaustive = run(0.0), adaptive = run(1.0 / 255);
    CHECK(exhaustive.rays.pruned == 0);
    CHECK(adaptive.rays.pruned > 0);
    CHECK(adaptive.rays.reflection + adaptive.rays.refraction < exhaustive.rays.reflection + exhaustive.rays.refraction);
    float worst = 0;
    for (std::size_t i = 0; i < exhaustive.fb.rgb.size(); ++i)
        worst = std::max(worst, std::abs(exhaustive.fb.rgb[i] - adaptive.fb.rgb[i]));
    MESSAGE("largest difference from the exhaustive image: " << worst);
    CHECK(worst < 1.0f / 255);
}

TEST_CASE("sample_area_light: an area spotlight's samples shine only inside the cone around its axis") {
    Light l;
    l.type = LightType::rect;
    l.position = {0, 5, 0};
    l.edge_u = {0.1f, 0, 0};
    l.edge_v = {0, 0, 0.1f};
    l.samples = 1;
    l.direction = {0, -1, 0};
    l.cos_cone = static_cast<float>(std::cos(20 * std::numbers::pi / 180));
    l.cos_inner = l.cos_cone;
    const auto at = [&](float x) { return sample_area_light(l, Vec3<float>{x, 0, 0}, 0.0f, 0.0f).radiance.x; };
    const float plain = at(2.5f);  // 26.6 degrees off the axis
    CHECK(plain > 0.0f);
    l.area_cone = true;
    CHECK(at(0.0f) == 1.0f);
    CHECK(at(1.5f) > 0.0f);   // 16.7 degrees: inside
    CHECK(at(2.5f) == 0.0f);  // outside
}

TEST_CASE("area_highlights: centre lights the highlight from the light's centre only") {
    const auto scene = [](const char* highlights) {
        return std::string("{\"lanecast\": 1, \"image\": {\"width\": 32, \"height\": 32},\n"
                           "\"camera\": {\"eye\": [0, 0, -4], \"target\": [0, 0, 0], \"fov\": 40},\n"
                           "\"materials\": {\"shiny\": {\"color\": [1, 1, 1], \"ka\": 0, \"kd\": 0, \"ks\": 1, \"shininess\": 400}},\n"
                           "\"lights\": [{\"type\": \"rect\", \"position\": [0, 0, -4], \"u\": [3, 0, 0], \"v\": [0, 3, 0],"
                           " \"samples\": 16, \"shadows\": false, \"area_highlights\": \"") +
               highlights + "\"}],\n"
                            "\"objects\": [{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1, \"material\": \"shiny\"}]}\n";
    };
    // Pixels carrying some highlight: a wide light's samples spread it, the centre keeps one spot.
    const auto lit = [](const Framebuffer& fb) {
        int n = 0;
        for (std::size_t p = 0; p < fb.rgb.size(); p += 3) n += fb.rgb[p] > 1e-3f ? 1 : 0;
        return n;
    };
    const int spread = lit(render_text(scene("samples")).fb), spot = lit(render_text(scene("centre")).fb);
    MESSAGE("highlight pixels: samples " << spread << ", centre " << spot);
    CHECK(spot > 0);
    CHECK(spot < spread);
}
