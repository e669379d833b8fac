// SPDX-License-Identifier: Apache-2.0
// tests/test_validate.cpp — validate() makes the JSON loader's value checks, word for word.
//
// One scene text holds every section, light kind and object kind. Each case changes one value
// in that text (the loader must refuse it) and the same value in the Description loaded from
// the unchanged text (validate() must refuse it): the message and the JSON path must be the
// loader's, the line 0. The loader is the reference, so a check missing from validate(), made
// in another order, or worded differently fails here. What only code can get wrong (mesh
// buffers, material indices, non-finite numbers) has cases of its own; and every scene the
// repository ships, which the loader accepts, must validate.
#include "src/scene/load_scene.hpp"
#include "src/scene/validate.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <variant>
#include <vector>

using namespace lanecast;
using namespace lanecast::scene;

namespace {

const std::string kSourceDir = LANECAST_SOURCE_DIR;

// Every value below is valid and written as format_number prints it; each appears once where a
// case replaces it, so a replacement changes exactly one value.
const char* const kScene = R"({"lanecast": 1,
 "image": {"width": 64, "height": 48},
 "camera": {"eye": [0, 1, -6], "target": [0, 0.5, 0], "up": [0, 1, 0], "fov": 50},
 "background": [0.1, 0.2, 0.3],
 "ambient": [0.05, 0.05, 0.05],
 "materials": {
  "red": {"color": [1, 0.2, 0.2], "specular_color": [0.9, 0.9, 0.9], "ka": 0.15, "kd": 0.8, "ks": 0.3,
          "shininess": 20, "emission": [0, 0, 0.01], "reflectivity": 0.2, "transparency": 0.1, "ior": 1.5},
  "blue": {"color": [0.2, 0.2, 1]}
 },
 "lights": [
  {"type": "point", "position": [2, 3, -4], "color": [1, 1, 1], "intensity": 0.7, "attenuation": [1, 0.1, 0.01]},
  {"type": "directional", "direction": [-1, -1, 1], "intensity": 0.3},
  {"type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "cone_angle": 30, "falloff": 2, "soft_edge": 5, "intensity": 0.4},
  {"type": "headlight", "cone_angle": 60, "soft_edge": 10, "falloff": 1, "intensity": 0.2},
  {"type": "rect", "position": [0, 4, 0], "u": [1, 0, 0], "v": [0, 0, 1], "samples": 4, "intensity": 0.5},
  {"type": "disc", "position": [0, 4, 2], "normal": [0, -1, 0], "radius": 0.75, "samples": 2, "intensity": 0.25}
 ],
 "objects": [
  {"type": "sphere", "material": "red", "center": [0, 1, 0], "radius": 1.25},
  {"type": "plane", "material": "blue", "point": [0, -1, 0], "normal": [0, 1, 0]},
  {"type": "triangle", "material": "red", "vertices": [[-3, 0, 2], [-1, 0, 2], [-2, 2, 2]]},
  {"type": "triangles", "material": "red", "vertices": [[0, 0, 3], [1, 0, 3], [0, 1, 3], [1, 1, 3]],
   "faces": [[0, 1, 2], [1, 3, 2]], "normals": [[0, 0, -1], [0, 0, -1], [0, 0, -1], [0, 0, -1]]},
  {"type": "quadric", "material": "red", "shape": "cylinder", "radii": [0.5, 1, 0.5],
   "clip": {"min": [-1, -2, -1], "max": [1, 2, 1]}},
  {"type": "quadric", "material": "red", "shape": "raw", "coefficients": [1, 1, 1, 0, 0, 0, 0, 0, 0, -4]},
  {"type": "torus", "material": "red", "major": 1.5, "minor": 0.3, "transform": [{"translate": [3, 0, 0]}]},
  {"type": "polygon", "material": "red", "vertices": [[-3, 0, 5], [-1, 0, 5], [-1, 2, 5], [-3, 2, 5]]},
  {"type": "polygon", "material": "red",
   "loops": [[[1, 0, 5], [3, 0, 5], [3, 2, 5], [1, 2, 5]], [[1.5, 0.5, 5], [2.5, 0.5, 5], [2, 1.5, 5]]]},
  {"type": "prism", "material": "red", "profile": [[0, 0], [1, 0], [0.5, 1]], "height": [0, 0.5]},
  {"type": "lathe", "material": "red", "profile": [[0.2, 0], [0.6, 0.5], [0.3, 1]]},
  {"type": "box", "material": "red", "min": [-0.5, -0.5, -0.5], "max": [0.5, 0.75, 0.5]},
  {"type": "blob", "material": "red", "threshold": 0.6,
   "components": [{"center": [0, 0, 0], "radius": 1, "strength": 1}, {"center": [0.5, 0, 0], "radius": 0.8, "strength": -0.5}]},
  {"type": "csg", "material": "blue", "operation": "difference",
   "children": [{"type": "box", "min": [-1, -1, -1], "max": [1, 1, 1]},
                {"type": "sphere", "center": [0, 0, 0], "radius": 1.3, "transform": [{"scale": 1.1}]}]}
 ],
 "render": {"shadow_offset": 0.0001, "max_depth": 4, "samples_per_pixel": 2, "adaptive_threshold": 0.05,
            "disable_effects": ["refraction"]}
})";

// A 3x4 step that is invertible alone, while two of them composed are not (det 1e-12 against
// rows of length ~1.4): the loader's "composed transform is singular" case.
constexpr const char* kShearStep = R"({"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 1, 1, 1e-06, 0]})";
Affine3 shear_step() { return Affine3::from_rows({1, 0, 0, 0, 0, 1, 0, 0, 1, 1, 1e-06, 0}); }
Affine3 shear_twice() { return then(shear_step(), shear_step()); }

struct Case {
    const char* from;  // text of kScene, found exactly once
    std::string to;    // what replaces it
    std::function<void(Description&)> change;  // the same change on the loaded Description
};

template <class T>
T& shape(Description& d, std::size_t object) {
    return std::get<T>(d.objects[object].shape);
}
template <class T>
T& child(Description& d, std::size_t object, std::size_t k) {
    return std::get<T>(std::get<CsgDesc>(d.objects[object].shape).children[k].shape);
}
MaterialDesc& red(Description& d) { return d.materials[0]; }

std::vector<Case> cases() {
    const std::string shear = std::string("[") + kShearStep + ", " + kShearStep + "]";
    return {
        // image
        {R"("width": 64)", R"("width": 0)", [](Description& d) { d.image.width = 0; }},
        {R"("height": 48)", R"("height": 16385)", [](Description& d) { d.image.height = 16385; }},
        // camera
        {R"("eye": [0, 1, -6])", R"("eye": [1e+39, 1, -6])", [](Description& d) { d.camera.eye.x = 1e39; }},
        {R"("target": [0, 0.5, 0])", R"("target": [0, 1, -6])", [](Description& d) { d.camera.target = {0, 1, -6}; }},
        {R"("up": [0, 1, 0])", R"("up": [0, 0, 0])", [](Description& d) { d.camera.up = {0, 0, 0}; }},
        {R"("up": [0, 1, 0])", R"("up": [0, -0.5, 6])", [](Description& d) { d.camera.up = {0, -0.5, 6}; }},
        {R"("fov": 50)", R"("fov": 180)", [](Description& d) { d.camera.fov_y_degrees = 180; }},
        {R"("fov": 50)", R"("fov": 0)", [](Description& d) { d.camera.fov_y_degrees = 0; }},
        // background, ambient
        {"[0.1, 0.2, 0.3]", "[0.1, -0.2, 0.3]", [](Description& d) { d.background.y = -0.2; }},
        {"[0.05, 0.05, 0.05]", "[0.05, 2e+20, 0.05]", [](Description& d) { d.ambient.y = 2e20; }},
        // materials
        {"[1, 0.2, 0.2]", "[1, -0.5, 0.2]", [](Description& d) { red(d).color.y = -0.5; }},
        {"[0.9, 0.9, 0.9]", "[0.9, 0.9, -1]", [](Description& d) { red(d).specular_color.z = -1; }},
        {R"("ka": 0.15)", R"("ka": -1)", [](Description& d) { red(d).ka = -1; }},
        {R"("kd": 0.8)", R"("kd": -0.2)", [](Description& d) { red(d).kd = -0.2; }},
        {R"("ks": 0.3)", R"("ks": -0.3)", [](Description& d) { red(d).ks = -0.3; }},
        {R"("shininess": 20)", R"("shininess": -3)", [](Description& d) { red(d).shininess = -3; }},
        {"[0, 0, 0.01]", "[0, 0, -0.01]", [](Description& d) { red(d).emission.z = -0.01; }},
        {R"("reflectivity": 0.2)", R"("reflectivity": 1.5)", [](Description& d) { red(d).reflectivity = 1.5; }},
        {R"("transparency": 0.1)", R"("transparency": -0.1)", [](Description& d) { red(d).transparency = -0.1; }},
        {R"("ior": 1.5)", R"("ior": 0)", [](Description& d) { red(d).ior = 0; }},
        {"[0, 0, 0.01]", "[0, 3e+38, 0.01]", [](Description& d) { red(d).emission.y = 3e38; }},
        {R"("kd": 0.8)", R"("kd": 1e+07)", [](Description& d) { red(d).kd = 1e7; }},
        {R"("ks": 0.3)", R"("ks": 2e+06)", [](Description& d) { red(d).ks = 2e6; }},
        {R"("blue": {)", R"("": {)", [](Description& d) { d.materials[1].name = ""; }},
        {R"("blue": {"color": [0.2, 0.2, 1]})", R"("blue\nx": {"color": [0.2, 0.2, 1], "ka": -1})", [](Description& d) {
             d.materials[1].name = "blue\nx";
             d.materials[1].ka = -1;
         }},
        // lights
        {R"("color": [1, 1, 1], "intensity": 0.7)", R"("color": [1, 1, -1], "intensity": 0.7)",
         [](Description& d) { d.lights[0].color.z = -1; }},
        {R"("intensity": 0.3)", R"("intensity": -1)", [](Description& d) { d.lights[1].intensity = -1; }},
        {"[1, 0.1, 0.01]", "[1, -0.5, 0.01]", [](Description& d) { d.lights[0].attenuation.y = -0.5; }},
        {"[1, 0.1, 0.01]", "[0, 0, 0]", [](Description& d) { d.lights[0].attenuation = {0, 0, 0}; }},
        {"[-1, -1, 1]", "[0, 0, 0]", [](Description& d) { d.lights[1].direction = {0, 0, 0}; }},
        {R"("direction": [0, -1, 0])", R"("direction": [0, 0, 0])", [](Description& d) { d.lights[2].direction = {0, 0, 0}; }},
        {R"("cone_angle": 30)", R"("cone_angle": 95)", [](Description& d) { d.lights[2].cone_angle_degrees = 95; }},
        {R"("falloff": 2)", R"("falloff": -2)", [](Description& d) { d.lights[2].falloff = -2; }},
        {R"("soft_edge": 5)", R"("soft_edge": 35)", [](Description& d) { d.lights[2].soft_edge_degrees = 35; }},
        {R"("soft_edge": 10)", R"("soft_edge": -1)", [](Description& d) { d.lights[3].soft_edge_degrees = -1; }},
        {R"("samples": 4)", R"("samples": 0)", [](Description& d) { d.lights[4].samples = 0; }},
        {R"("samples": 2)", R"("samples": 5000)", [](Description& d) { d.lights[5].samples = 5000; }},
        {R"("u": [1, 0, 0])", R"("u": [0, 0, 0])", [](Description& d) { d.lights[4].edge_u = {0, 0, 0}; }},
        {R"("v": [0, 0, 1])", R"("v": [2, 0, 0])", [](Description& d) { d.lights[4].edge_v = {2, 0, 0}; }},
        {R"("normal": [0, -1, 0])", R"("normal": [0, 0, 0])", [](Description& d) { d.lights[5].direction = {0, 0, 0}; }},
        {R"("radius": 0.75)", R"("radius": 0)", [](Description& d) { d.lights[5].radius = 0; }},
        {R"("intensity": 0.7)", R"("intensity": 3e+20)", [](Description& d) { d.lights[0].intensity = 3e20; }},
        // The running total: each light under the limit alone, the two together over it.
        {R"("intensity": 0.7, "attenuation": [1, 0.1, 0.01]},
  {"type": "directional", "direction": [-1, -1, 1], "intensity": 0.3})",
         R"("intensity": 6e+19, "attenuation": [1, 0.1, 0.01]},
  {"type": "directional", "direction": [-1, -1, 1], "intensity": 6e+19})",
         [](Description& d) { d.lights[0].intensity = d.lights[1].intensity = 6e19; }},
        {R"("samples": 4, "intensity": 0.5)", R"("samples": 4, "visible": true, "color": [2e+20, 1, 1], "intensity": 0.1)",
         [](Description& d) {
             d.lights[4].visible = true;
             d.lights[4].color = {2e20, 1, 1};
             d.lights[4].intensity = 0.1;
         }},
        // objects: sphere, plane, triangle, mesh
        {R"("radius": 1.25)", R"("radius": -1)", [](Description& d) { shape<SphereDesc>(d, 0).radius = -1; }},
        {R"("center": [0, 1, 0])", R"("center": [0, 1e+39, 0])", [](Description& d) { shape<SphereDesc>(d, 0).center.y = 1e39; }},
        {R"("normal": [0, 1, 0])", R"("normal": [0, 0, 0])", [](Description& d) { shape<PlaneDesc>(d, 1).normal = {0, 0, 0}; }},
        {"[-2, 2, 2]", "[-2, -1e+39, 2]", [](Description& d) { shape<TriangleDesc>(d, 2).vertices[2].y = -1e39; }},
        {"[1, 3, 2]]", "[1, 4, 2]]", [](Description& d) { shape<MeshDesc>(d, 3).faces[1][1] = 4; }},
        {"[[0, 1, 2]", "[[0, -1, 2]", [](Description& d) { shape<MeshDesc>(d, 3).faces[0][1] = -1; }},
        {"[1, 1, 3]]", "[1, 1e+39, 3]]", [](Description& d) { shape<MeshDesc>(d, 3).vertices[3].y = 1e39; }},
        {"[[0, 0, -1], [0, 0, -1], [0, 0, -1], [0, 0, -1]]", "[[0, 0, -1], [0, 0, -1], [0, 0, -1]]",
         [](Description& d) { shape<MeshDesc>(d, 3).normals.pop_back(); }},
        // quadrics, torus, transforms
        {"[0.5, 1, 0.5]", "[0.5, 0, 0.5]", [](Description& d) { shape<QuadricDesc>(d, 4).radii.y = 0; }},
        {R"("max": [1, 2, 1])", R"("max": [1, -2, 1])", [](Description& d) { shape<QuadricDesc>(d, 4).clip_max.y = -2; }},
        {"[1, 1, 1, 0, 0, 0, 0, 0, 0, -4]", "[0, 0, 0, 0, 0, 0, 0, 0, 0, 0]",
         [](Description& d) { shape<QuadricDesc>(d, 5).coefficients = {}; }},
        {R"("minor": 0.3)", R"("minor": 2)", [](Description& d) { shape<TorusDesc>(d, 6).minor = 2; }},
        {R"("major": 1.5)", R"("major": 0)", [](Description& d) { shape<TorusDesc>(d, 6).major = 0; }},
        {R"([{"translate": [3, 0, 0]}])", shear, [](Description& d) { d.objects[6].transform = shear_twice(); }},
        // polygons, prism, lathe
        {"[[-3, 0, 5], [-1, 0, 5], [-1, 2, 5], [-3, 2, 5]]", "[[-3, 0, 5], [-1, 0, 5], [1, 0, 5], [3, 0, 5]]",
         [](Description& d) { shape<PolygonDesc>(d, 7).loops[0] = {{-3, 0, 5}, {-1, 0, 5}, {1, 0, 5}, {3, 0, 5}}; }},
        {"[-3, 2, 5]]", "[-3, 2, 5.1]]", [](Description& d) { shape<PolygonDesc>(d, 7).loops[0][3].z = 5.1; }},
        {", [2, 1.5, 5]]", "]", [](Description& d) { shape<PolygonDesc>(d, 8).loops[1].pop_back(); }},
        {"[[0, 0], [1, 0], [0.5, 1]]", "[[0, 0], [1, 0], [2, 0]]",
         [](Description& d) { shape<PrismDesc>(d, 9).loops[0][2] = {2, 0}; }},
        {"[[0, 0], [1, 0], [0.5, 1]]", "[[0, 0], [1, 0]]", [](Description& d) { shape<PrismDesc>(d, 9).loops[0].pop_back(); }},
        {R"("height": [0, 0.5])", R"("height": [1, 1])", [](Description& d) {
             shape<PrismDesc>(d, 9).y_lo = 1;
             shape<PrismDesc>(d, 9).y_hi = 1;
         }},
        {"[0.3, 1]]", "[-0.5, 1]]", [](Description& d) { shape<LatheDesc>(d, 10).profile[2].first = -0.5; }},
        {"[[0.2, 0], [0.6, 0.5], [0.3, 1]]", "[[0, 0], [0, 1]]",
         [](Description& d) { shape<LatheDesc>(d, 10).profile = {{0, 0}, {0, 1}}; }},
        {"[[0.2, 0], [0.6, 0.5], [0.3, 1]]", "[[0.2, 0]]", [](Description& d) { shape<LatheDesc>(d, 10).profile.resize(1); }},
        // box, blob
        {"[0.5, 0.75, 0.5]", "[0.5, -0.75, 0.5]", [](Description& d) { shape<BoxDesc>(d, 11).max.y = -0.75; }},
        {R"("threshold": 0.6)", R"("threshold": 0)", [](Description& d) { shape<BlobDesc>(d, 12).threshold = 0; }},
        {R"("strength": -0.5)", R"("strength": 0)", [](Description& d) { shape<BlobDesc>(d, 12).components[1].strength = 0; }},
        {R"("strength": 1})", R"("strength": -1})", [](Description& d) { shape<BlobDesc>(d, 12).components[0].strength = -1; }},
        {R"("radius": 0.8)", R"("radius": 0)", [](Description& d) { shape<BlobDesc>(d, 12).components[1].radius = 0; }},
        {R"("components": [{"center": [0, 0, 0], "radius": 1, "strength": 1}, {"center": [0.5, 0, 0], "radius": 0.8, "strength": -0.5}])",
         R"("components": [])", [](Description& d) { shape<BlobDesc>(d, 12).components.clear(); }},
        // csg
        {R"(,
                {"type": "sphere", "center": [0, 0, 0], "radius": 1.3, "transform": [{"scale": 1.1}]}]})",
         "]}", [](Description& d) { std::get<CsgDesc>(d.objects[13].shape).children.pop_back(); }},
        {R"({"type": "sphere", "center": [0, 0, 0], "radius": 1.3, "transform": [{"scale": 1.1}]})",
         R"({"type": "lathe", "profile": [[0.2, 0], [0.6, 0.5]]})",
         [](Description& d) {
             ObjectDesc& o = std::get<CsgDesc>(d.objects[13].shape).children[1];
             o.shape = LatheDesc{{{0.2, 0}, {0.6, 0.5}}};
             o.transform = Affine3::identity();
         }},
        {R"({"type": "sphere", "center": [0, 0, 0], "radius": 1.3, "transform": [{"scale": 1.1}]})",
         R"({"type": "quadric", "shape": "ellipsoid", "radii": 1, "clip": {"min": [-1, -1, -1], "max": [1, 1, 1]}})",
         [](Description& d) {
             ObjectDesc& o = std::get<CsgDesc>(d.objects[13].shape).children[1];
             QuadricDesc q;
             q.clipped = true;
             q.clip_min = {-1, -1, -1};
             q.clip_max = {1, 1, 1};
             o.shape = q;
             o.transform = Affine3::identity();
         }},
        {R"("radius": 1.3)", R"("radius": 0)", [](Description& d) { child<SphereDesc>(d, 13, 1).radius = 0; }},
        {R"("max": [1, 1, 1]})", R"("max": [1, 1, -1]})", [](Description& d) { child<BoxDesc>(d, 13, 0).max.z = -1; }},
        {R"([{"scale": 1.1}])", shear, [](Description& d) {
             std::get<CsgDesc>(d.objects[13].shape).children[1].transform = shear_twice();
         }},
        // render
        {R"("shadow_offset": 0.0001)", R"("shadow_offset": -1e-05)", [](Description& d) { d.render.shadow_offset = -1e-5; }},
        {R"("max_depth": 4)", R"("max_depth": 17)", [](Description& d) { d.render.max_depth = 17; }},
        {R"("samples_per_pixel": 2)", R"("samples_per_pixel": 0)", [](Description& d) { d.render.samples_per_pixel = 0; }},
        {R"(["refraction"])", R"(["refraction", "reflections"])",
         [](Description& d) { d.render.disable_effects.push_back("reflections"); }},
    };
}

// The SceneError `f` throws; fails the test when it throws none.
template <class F>
SceneError error_of(F&& f) {
    try {
        f();
    } catch (const SceneError& e) {
        return e;
    }
    FAIL("no SceneError thrown");
    return SceneError("", SceneErrorKind::invalid, {}, "");
}

// validate(d)'s error, which must be at line 0 of d.name.
SceneError validation_error(const Description& d) {
    const SceneError e = error_of([&] { validate(d); });
    CHECK(e.kind() == SceneErrorKind::invalid);
    CHECK(e.file() == d.name);
    CHECK(e.where().line == 0);
    CHECK(e.where().column == 0);
    return e;
}

}  // namespace

TEST_CASE("validate: each value the loader refuses is refused with the loader's message and path") {
    const Description good = parse_scene(kScene, "case.json");
    CHECK_NOTHROW(validate(good));
    const std::vector<Case> all = cases();
    std::set<std::string> messages;  // distinct checks (a few are repeated at another path)
    for (std::size_t i = 0; i < all.size(); ++i) {
        const Case& c = all[i];
        INFO("case " << i << ": " << c.from << " -> " << c.to);
        const std::string text = kScene;
        const std::size_t at = text.find(c.from);
        REQUIRE(at != std::string::npos);
        REQUIRE(text.find(c.from, at + 1) == std::string::npos);
        std::string bad = text;
        bad.replace(at, std::string(c.from).size(), c.to);
        const SceneError expected = error_of([&] { parse_scene(bad, "case.json"); });
        const std::string expected_message = expected.message();
        const std::string expected_path = expected.where().path;
        INFO("loader: " << expected.what());
        REQUIRE(expected.kind() == SceneErrorKind::invalid);
        CHECK(expected.where().line > 0);
        Description changed = good;
        c.change(changed);
        const SceneError got = validation_error(changed);
        const std::string got_message = got.message();
        const std::string got_path = got.where().path;
        CHECK(got_message == expected_message);
        CHECK(got_path == expected_path);
        messages.insert(expected_message);
    }
    CHECK(messages.size() >= 60);
}

TEST_CASE("validate: what only code can get wrong") {
    const Description good = parse_scene(kScene, "built in code");
    const auto message_at = [&](const std::function<void(Description&)>& change) {
        Description d = good;
        change(d);
        const SceneError e = validation_error(d);
        return e.where().path + ": " + e.message();
    };
    CHECK(message_at([](Description& d) { d.objects[1].material = 2; }) ==
          "objects[1].material: material index 2 is out of range: the scene has 2 materials");
    CHECK(message_at([](Description& d) { d.objects[0].material = -1; }) ==
          "objects[0].material: material index -1 is out of range: the scene has 2 materials");
    CHECK(message_at([](Description& d) { d.materials[1].name = "red"; }) ==
          "materials.red: material name 'red' is used twice (names must be unique)");
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    CHECK(message_at([&](Description& d) { std::get<SphereDesc>(d.objects[0].shape).radius = nan; }) ==
          "objects[0].radius: number is not finite: nan");
    CHECK(message_at([&](Description& d) { d.camera.target.z = -inf; }) == "camera.target[2]: number is not finite: -inf");
    CHECK(message_at([&](Description& d) { d.render.adaptive_threshold = nan; }) ==
          "render.adaptive_threshold: number is not finite: nan");
    CHECK(message_at([&](Description& d) { d.objects[0].transform.m[1][1] = nan; }) ==
          "objects[0].transform: the transform has an entry that is not finite (NaN or Inf)");
    const std::string overflow = "the transform overflows the 32-bit float range (an entry of its matrix or of its "
                                 "inverse is over 3.4e38)";
    CHECK(message_at([](Description& d) { d.objects[0].transform = Affine3::scale({1e39, 1, 1}); }) ==
          "objects[0].transform: " + overflow);
    CHECK(message_at([](Description& d) { d.objects[5].transform = Affine3::scale({1e-39, 1, 1}); }) ==
          "objects[5].transform: " + overflow);
    CHECK(message_at([](Description& d) { d.objects[0].transform = Affine3::scale({0, 1, 1}); }) ==
          "objects[0].transform: the composed transform is singular or too ill-conditioned");
    // A negative adaptive threshold is how code says "off" (a file leaves the key out).
    Description off = good;
    off.render.adaptive_threshold = -1;
    CHECK_NOTHROW(validate(off));
    // Smooth normals of a vertex no face uses are zero: allowed.
    Description zero_normal = good;
    std::get<MeshDesc>(zero_normal.objects[3].shape).normals[2] = {0, 0, 0};
    CHECK_NOTHROW(validate(zero_normal));
}

TEST_CASE("validate: a mesh in caller buffers: counts, strides, indices, finite values") {
    // Four vertices in a stride of 4 floats (the fourth unused), two triangles, normals.
    std::vector<float> vertices = {0, 0, 3, 9, 1, 0, 3, 9, 0, 1, 3, 9, 1, 1, 3, 9};
    std::vector<std::uint32_t> indices = {0, 1, 2, 1, 3, 2};
    std::vector<float> normals = {0, 0, -1, 0, 0, -1, 0, 0, 0, 0, 0, -1};
    const auto buffers = [&] {
        auto b = std::make_shared<MeshBuffers>();
        b->vertices = vertices.data();
        b->vertex_count = 4;
        b->vertex_stride = 16;
        b->indices = indices.data();
        b->triangle_count = 2;
        b->normals = normals.data();
        return b;
    };
    Description d = parse_scene(kScene, "built in code");
    MeshDesc& mesh = std::get<MeshDesc>(d.objects[3].shape);
    mesh = MeshDesc{};
    const auto message = [&](const std::shared_ptr<MeshBuffers>& b) {
        mesh.buffers = b;
        const SceneError e = validation_error(d);
        return e.where().path + ": " + e.message();
    };
    mesh.buffers = buffers();
    CHECK_NOTHROW(validate(d));

    indices[4] = 4;
    CHECK(message(buffers()) == "objects[3].faces[1][1]: face index 4 is out of range: the mesh has 4 vertices");
    indices[4] = 0xFFFFFFFFu;  // would be negative as int32
    CHECK(message(buffers()) == "objects[3].faces[1][1]: face index 4294967295 is out of range: the mesh has 4 vertices");
    indices[4] = 3;
    vertices[9] = std::numeric_limits<float>::infinity();
    CHECK(message(buffers()) == "objects[3].vertices[2][1]: number is not finite: inf");
    vertices[9] = 1;
    normals[4] = std::numeric_limits<float>::quiet_NaN();
    CHECK(message(buffers()) == "objects[3].normals[1][1]: number is not finite: nan");
    normals[4] = 0;

    auto b = buffers();
    b->vertex_count = std::size_t{1} << 31;
    b->vertices = nullptr;  // the count is refused before any vertex is read
    CHECK(message(b) == "objects[3].vertices: a mesh may have at most 2147483647 vertices, got 2147483648");
    b = buffers();
    b->vertices = nullptr;
    CHECK(message(b) == "objects[3].vertices: the vertex buffer is null but holds 4 vertices");
    b = buffers();
    b->indices = nullptr;
    CHECK(message(b) == "objects[3].faces: the index buffer is null but holds 2 triangles");
    b = buffers();
    b->vertex_stride = 6;
    CHECK(message(b) == "objects[3].vertices: the vertex stride must be a multiple of 4 bytes and at least 12, got 6");
    b = buffers();
    b->index_stride = 8;
    CHECK(message(b) == "objects[3].faces: the index stride must be a multiple of 4 bytes and at least 12, got 8");
    b = buffers();
    b->normal_stride = 13;
    CHECK(message(b) == "objects[3].normals: the normal stride must be a multiple of 4 bytes and at least 12, got 13");
    b = buffers();
    b->normals = nullptr;  // flat shading
    mesh.buffers = b;
    CHECK_NOTHROW(validate(d));
}

TEST_CASE("validate: every scene the repository ships, as the loader reads it, validates") {
    std::vector<std::string> files;
    for (const char* dir : {"/scenes", "/tests/data"})
        for (const auto& entry : std::filesystem::recursive_directory_iterator(kSourceDir + dir))
            if (entry.path().extension() == ".json") files.push_back(entry.path().string());
    int validated = 0;
    for (const std::string& file : files) {
        INFO("scene: " << file);
        Description d;
        try {
            d = load_scene(file);
        } catch (const SceneError&) {
            continue;  // not a scene the loader accepts
        }
        CHECK_NOTHROW(validate(d));
        ++validated;
    }
    CHECK(validated >= 20);

}
