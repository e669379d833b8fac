// SPDX-License-Identifier: Apache-2.0
// src/scene/validate.cpp — validate(): the loader's value checks on a Description (validate.hpp).
//
// Each section follows its parser in load_scene.cpp check by check, so the first bad value is
// the one the loader would report first: image, camera, background, ambient, materials, the
// ambient radiance limit, lights (and their running radiance total), objects, render. A shape's
// checks are its binding's (src/shapes/<shape>.cpp), next to nothing but its parser's rules. A
// check added to a parser belongs in its check step too, with the same message;
// tests/test_validate.cpp compares the two on one case per check.
#include "src/scene/validate.hpp"

#include "src/scene/checker.hpp"

#include "src/shading/effects.hpp"
#include "src/scene/suggest.hpp"
#include "src/scene/value_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace lanecast::scene {

namespace {

double max3(const Vec3d& v) { return std::max({v.x, v.y, v.z}); }

// ---- top level: image, camera, materials ---------------------------------------------------

void check_image(const Checker& c, const ImageDesc& im) {
    c.integer("image.width", im.width, 1, kMaxImageSize, "width");
    c.integer("image.height", im.height, 1, kMaxImageSize, "height");
}

void check_camera(const Checker& c, const CameraDesc& cam) {
    c.vec3("camera.eye", cam.eye);
    c.vec3("camera.target", cam.target);
    c.direction("camera.up", cam.up, "up");
    c.in_open_range("camera.fov", cam.fov_y_degrees, 0.0, 180.0, false, "fov");
    const Vec3d view = cam.target - cam.eye;
    if (view.x == 0 && view.y == 0 && view.z == 0) c.fail("camera.target", "camera target must differ from eye");
    // The loader's basis test: sin of the angle between up and the view direction > 1e-6.
    const Vec3d side = cross(normalize(cam.up), normalize(view));
    if (!(length(side) > 1.0e-6)) c.fail("camera.up", "camera up is parallel to the view direction (target - eye)");
}

void check_material(const Checker& c, const std::vector<MaterialDesc>& all, std::size_t i) {
    const MaterialDesc& m = all[i];
    const std::string p = key_path("materials", m.name);
    if (m.name.empty()) c.fail(p, "material names must not be empty");
    for (std::size_t j = 0; j < i; ++j)
        if (all[j].name == m.name) c.fail(p, "material name '" + shortened(m.name) + "' is used twice (names must be unique)");
    c.color(key_path(p, "color"), m.color);
    c.color(key_path(p, "specular_color"), m.specular_color);
    c.at_least(key_path(p, "ka"), m.ka, 0.0, true, "ka");
    c.at_least(key_path(p, "kd"), m.kd, 0.0, true, "kd");
    c.at_least(key_path(p, "ks"), m.ks, 0.0, true, "ks");
    c.at_least(key_path(p, "shininess"), m.shininess, 0.0, true, "shininess");
    c.color(key_path(p, "emission"), m.emission);
    const auto unit_interval = [&](const char* key, double v) {
        c.number(key_path(p, key), v);
        if (!(v >= 0 && v <= 1)) c.fail(key_path(p, key), std::string(key) + " must be in [0, 1], got " + format_number(v));
    };
    unit_interval("reflectivity", m.reflectivity);
    unit_interval("transparency", m.transparency);
    unit_interval("filter", m.filter);
    if (m.kt() > 1)
        c.fail(key_path(p, "filter"), "transparency + filter = " + format_number(m.kt()) +
                                          " is over 1 (the light a surface passes)");
    c.at_least(key_path(p, "ior"), m.ior, 0.0, false, "ior");
    c.color(key_path(p, "absorption"), m.absorption);
    const double e[3] = {m.emission.x, m.emission.y, m.emission.z};
    for (std::size_t k = 0; k < 3; ++k)
        if (e[k] > kMaxRadiance)
            c.fail(index_path(key_path(p, "emission"), k),
                   "emission " + format_number(e[k]) + " is over the radiance limit of " + format_number(kMaxRadiance));
    const auto reflectance = [&](const char* key, double k, const char* colour_key, const Vec3d& colour) {
        const double most = k * max3(colour);
        if (most > kMaxReflectance)
            c.fail(key_path(p, key), std::string(key) + " * " + colour_key + " = " + format_number(most) +
                                         " is over the reflectance limit of " + format_number(kMaxReflectance));
    };
    reflectance("ka", m.ka, "color", m.color);
    reflectance("kd", m.kd, "color", m.color);
    reflectance("ks", m.ks, "specular_color", m.specular_color);
}

// ---- lights -----------------------------------------------------------------------------------

void check_cone(const Checker& c, const std::string& p, const LightDesc& l) {
    c.in_open_range(key_path(p, "cone_angle"), l.cone_angle_degrees, 0.0, 90.0, true, "cone_angle");
    c.at_least(key_path(p, "falloff"), l.falloff, 0.0, true, "falloff");
    c.at_least(key_path(p, "soft_edge"), l.soft_edge_degrees, 0.0, true, "soft_edge");
    if (l.soft_edge_degrees > l.cone_angle_degrees)
        c.fail(key_path(p, "soft_edge"), "soft_edge must be <= cone_angle (" + format_number(l.cone_angle_degrees) +
                                             "), got " + format_number(l.soft_edge_degrees));
}

void check_attenuation(const Checker& c, const std::string& p, const LightDesc& l) {
    const std::string at = key_path(p, "attenuation");
    c.vec3(at, l.attenuation);
    const double a[3] = {l.attenuation.x, l.attenuation.y, l.attenuation.z};
    for (std::size_t k = 0; k < 3; ++k)
        if (a[k] < 0) c.fail(index_path(at, k), "attenuation coefficients must be >= 0, got " + format_number(a[k]));
    if (a[0] == 0 && a[1] == 0 && a[2] == 0) c.fail(at, "attenuation [c, l, q] must not be all zero");
}

void check_area(const Checker& c, const std::string& p, const LightDesc& l) {
    c.vec3(key_path(p, "position"), l.position);
    c.integer(key_path(p, "samples"), l.samples, 1, kMaxAreaLightSamples, "samples");
    if (l.sampling != AreaSampling::area && l.sampling != AreaSampling::center)
        c.fail(key_path(p, "sampling"), "sampling must be 'area' or 'center'");
    check_attenuation(c, p, l);
}

void check_light(const Checker& c, const LightDesc& l, std::size_t i) {
    const std::string p = index_path("lights", i);
    c.color(key_path(p, "color"), l.color);
    c.at_least(key_path(p, "intensity"), l.intensity, 0.0, true, "intensity");
    switch (l.type) {
        case LightType::point:
            c.vec3(key_path(p, "position"), l.position);
            check_attenuation(c, p, l);
            break;
        case LightType::directional: c.direction(key_path(p, "direction"), l.direction, "direction"); break;
        case LightType::spot:
            c.vec3(key_path(p, "position"), l.position);
            c.direction(key_path(p, "direction"), l.direction, "direction");
            check_cone(c, p, l);
            check_attenuation(c, p, l);
            break;
        case LightType::headlight:
            check_cone(c, p, l);
            check_attenuation(c, p, l);
            break;
        case LightType::rect: {
            check_area(c, p, l);
            if (l.area_cone) {
                check_cone(c, p, l);
                c.direction(key_path(p, "direction"), l.direction, "direction");
            }
            c.direction(key_path(p, "u"), l.edge_u, "u");
            c.direction(key_path(p, "v"), l.edge_v, "v");
            const Vec3d n = cross(normalize(l.edge_u), normalize(l.edge_v));
            if (!(length(n) > 1.0e-6)) c.fail(key_path(p, "v"), "the rect's edges u and v must not be parallel");
            break;
        }
        case LightType::disc:
            check_area(c, p, l);
            if (l.area_cone) check_cone(c, p, l);
            c.direction(key_path(p, "normal"), l.direction, "normal");
            c.at_least(key_path(p, "radius"), l.radius, 0.0, false, "radius");
            break;
        default: c.fail(key_path(p, "type"), "unknown light type " + std::to_string(static_cast<int>(l.type)));
    }
    const double brightest = l.intensity * max3(l.color);
    if (brightest > kMaxRadiance)
        c.fail(key_path(p, "intensity"), "color * intensity = " + format_number(brightest) +
                                             " is over the radiance limit of " + format_number(kMaxRadiance));
    const bool area = l.type == LightType::rect || l.type == LightType::disc;
    if (area && l.visible && max3(l.color) > kMaxRadiance)
        c.fail(key_path(p, "color"), "a visible area light's color is over the radiance limit of " + format_number(kMaxRadiance));
}

// ---- objects: each shape's checks are its binding's (src/shapes/<shape>.cpp) ----------------

void check_object(const Checker& c, const ObjectDesc& o, std::size_t i) {
    const std::string p = index_path("objects", i);
    const std::size_t materials = c.description().materials.size();
    if (o.material < 0 || static_cast<std::size_t>(o.material) >= materials)
        c.fail(key_path(p, "material"), "material index " + std::to_string(o.material) + " is out of range: the scene has " +
                                            std::to_string(materials) + " materials");
    check_shape(c, p, o.shape);
    check_transform(c, p, o.transform);
}

// ---- render -----------------------------------------------------------------------------------

void check_render(const Checker& c, const RenderDesc& r) {
    c.at_least("render.shadow_offset", r.shadow_offset, 0.0, true, "shadow_offset");
    c.integer("render.max_depth", r.max_depth, 0, kMaxRenderDepth, "max_depth");
    c.number("render.min_weight", r.min_weight);
    if (!(r.min_weight >= 0 && r.min_weight <= 1))
        c.fail("render.min_weight", "min_weight must be in [0, 1], got " + format_number(r.min_weight));
    c.integer("render.samples_per_pixel", r.samples_per_pixel, 1, kMaxSamplesPerPixel, "samples_per_pixel");
    c.number("render.adaptive_threshold", r.adaptive_threshold);  // < 0: off (a file writes none)
    std::vector<std::string_view> known;
    for (Effect e : kAllEffects) known.push_back(effect_name(e));
    for (std::size_t k = 0; k < r.disable_effects.size(); ++k) {
        const std::string& name = r.disable_effects[k];
        if (!effect_from_name(name))
            c.fail(index_path("render.disable_effects", k), "unknown effect '" + shortened(name) + "'" + suggestion(name, known));
    }
}

}  // namespace

const char* shape_format_name(const Shape& s) {
    return std::visit([](const auto& shape) { return binding_of<std::decay_t<decltype(shape)>>::format_name.data(); }, s);
}

void check_shape(const Checker& c, const std::string& p, const Shape& s) {
    std::visit([&](const auto& shape) { binding_of<std::decay_t<decltype(shape)>>::check(c, p, shape); }, s);
}

void validate(const Description& d) {
    const Checker c(d);
    check_image(c, d.image);
    check_camera(c, d.camera);
    c.color("background", d.background);
    c.color("ambient", d.ambient);
    for (std::size_t i = 0; i < d.materials.size(); ++i) check_material(c, d.materials, i);
    const double ambient[3] = {d.ambient.x, d.ambient.y, d.ambient.z};
    for (std::size_t k = 0; k < 3; ++k)
        if (ambient[k] > kMaxRadiance)
            c.fail(index_path("ambient", k), "ambient " + format_number(ambient[k]) + " is over the radiance limit of " +
                                                 format_number(kMaxRadiance));
    Vec3d total = d.ambient;  // the radiance limit holds for the ambient light and all lights together
    for (std::size_t i = 0; i < d.lights.size(); ++i) {
        const LightDesc& l = d.lights[i];
        check_light(c, l, i);
        total = total + l.color * l.intensity;
        const double most = max3(total);
        if (most > kMaxRadiance)
            c.fail(key_path(index_path("lights", i), "intensity"),
                   "the ambient light and the lights up to this one add up to radiance " + format_number(most) +
                       ", over the limit of " + format_number(kMaxRadiance));
    }
    for (std::size_t i = 0; i < d.objects.size(); ++i) check_object(c, d.objects[i], i);
    check_render(c, d.render);
}

}  // namespace lanecast::scene
