// SPDX-License-Identifier: Apache-2.0
// src/scene/scene_sections.cpp — the "materials", "camera", "image" and "render" sections of a scene file.
#include "src/scene/scene_sections.hpp"

#include "src/shading/effects.hpp"
#include "src/scene/json_walker.hpp"
#include "src/scene/suggest.hpp"
#include "src/scene/value_checks.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace lanecast::scene {

MaterialDesc parse_material(const Walker& w, const std::string& name, const Node& node) {
    const Fields f(w, node,
                   {"color", "specular_color", "ka", "kd", "ks", "shininess", "emission", "reflectivity",
                    "transparency", "filter", "ior", "absorption"},
                   "a material");
    MaterialDesc m;
    m.name = name;
    m.where = w.source().at(static_cast<std::size_t>(node->getOffsetStart()), node.path);
    m.color = w.color(f.get("color"));
    m.specular_color = f.color_or("specular_color", m.specular_color);
    if (auto n = f.find("ka")) m.ka = w.at_least(*n, 0.0, true, "ka");
    if (auto n = f.find("kd")) m.kd = w.at_least(*n, 0.0, true, "kd");
    if (auto n = f.find("ks")) m.ks = w.at_least(*n, 0.0, true, "ks");
    if (auto n = f.find("shininess")) m.shininess = w.at_least(*n, 0.0, true, "shininess");
    m.emission = f.color_or("emission", m.emission);
    const auto unit_interval = [&](const char* key, double& out) {
        if (auto n = f.find(key)) {
            out = w.number(*n);
            if (!(out >= 0 && out <= 1)) w.fail(*n, std::string(key) + " must be in [0, 1], got " + w.literal(*n));
        }
    };
    unit_interval("reflectivity", m.reflectivity);
    unit_interval("transparency", m.transparency);
    unit_interval("filter", m.filter);
    if (m.kt() > 1) {
        const Node at = f.find("filter") ? *f.find("filter") : f.get("transparency");
        w.fail(at, "transparency + filter = " + Walker::shortest(m.kt()) + " is over 1 (the light a surface passes)");
    }
    if (auto n = f.find("ior")) m.ior = w.at_least(*n, 0.0, false, "ior");
    m.absorption = f.color_or("absorption", m.absorption);
    if (auto n = f.find("emission")) {
        const std::vector<Node> e = w.array(*n);
        for (const Node& c : e)
            if (w.number(c) > kMaxRadiance)
                w.fail(c, "emission " + w.literal(c) + " is over the radiance limit of " + Walker::shortest(kMaxRadiance));
    }
    // Each reflection coefficient times its colour, reported at the coefficient (or the colour
    // when the coefficient is the default).
    const auto reflectance = [&](const char* key, double k, const char* colour_key, const Vec3d& colour) {
        const double most = k * std::max({colour.x, colour.y, colour.z});
        if (!(most > kMaxReflectance)) return;
        const auto at = f.find(key);
        w.fail(at ? *at : f.get(colour_key), std::string(key) + " * " + colour_key + " = " + Walker::shortest(most) +
                                                 " is over the reflectance limit of " + Walker::shortest(kMaxReflectance));
    };
    reflectance("ka", m.ka, "color", m.color);
    reflectance("kd", m.kd, "color", m.color);
    reflectance("ks", m.ks, f.find("specular_color") ? "specular_color" : "color", m.specular_color);
    return m;
}

CameraDesc parse_camera(const Walker& w, const Node& node) {
    const Fields f(w, node, {"eye", "target", "up", "fov"}, "the camera");
    CameraDesc c;
    c.where = w.source().at(static_cast<std::size_t>(node->getOffsetStart()), node.path);
    c.eye = w.vec3(f.get("eye"));
    const Node target = f.get("target");
    c.target = w.vec3(target);
    if (auto n = f.find("up")) c.up = w.direction(*n, "up");
    if (auto n = f.find("fov")) c.fov_y_degrees = w.in_open_range(*n, 0.0, 180.0, false, "fov");
    // The basis of docs/workloads.md: f = normalize(target - eye), r = normalize(cross(up, f)).
    const Vec3d view = c.target - c.eye;
    if (view.x == 0 && view.y == 0 && view.z == 0) w.fail(target, "camera target must differ from eye");
    const Vec3d fw = normalize(view), up = normalize(c.up);
    const Vec3d side = cross(up, fw);
    // sin of the angle between up and the view direction; below 1e-6 the basis is meaningless.
    if (!(length(side) > 1.0e-6))
        w.fail(f.find("up") ? *f.find("up") : f.node(), "camera up is parallel to the view direction (target - eye)");
    return c;
}

ImageDesc parse_image(const Walker& w, const Node& node) {
    const Fields f(w, node, {"width", "height"}, "the image size");
    ImageDesc im;
    if (auto n = f.find("width")) im.width = static_cast<int>(w.integer(*n, 1, kMaxImageSize, "width"));
    if (auto n = f.find("height")) im.height = static_cast<int>(w.integer(*n, 1, kMaxImageSize, "height"));
    return im;
}

RenderDesc parse_render(const Walker& w, const Node& node) {
    const Fields f(w, node,
                   {"shadow_offset", "max_depth", "min_weight", "samples_per_pixel", "adaptive_threshold", "disable_effects",
                    "accuracy"},
                   "render settings");
    RenderDesc r;
    r.where = w.source().at(static_cast<std::size_t>(node->getOffsetStart()), node.path);
    if (auto n = f.find("shadow_offset")) r.shadow_offset = w.at_least(*n, 0.0, true, "shadow_offset");
    if (auto n = f.find("accuracy")) {
        try {
            r.accuracy = parse_accuracy(w.string(*n));
        } catch (const std::invalid_argument& e) {
            w.fail(*n, e.what());
        }
    }
    if (auto n = f.find("max_depth")) r.max_depth = static_cast<int>(w.integer(*n, 0, kMaxRenderDepth, "max_depth"));
    if (auto n = f.find("min_weight")) {
        r.min_weight = w.number(*n);
        if (!(r.min_weight >= 0 && r.min_weight <= 1)) w.fail(*n, "min_weight must be in [0, 1], got " + w.literal(*n));
    }
    if (auto n = f.find("samples_per_pixel"))
        r.samples_per_pixel = static_cast<int>(w.integer(*n, 1, kMaxSamplesPerPixel, "samples_per_pixel"));
    if (auto n = f.find("adaptive_threshold")) r.adaptive_threshold = w.at_least(*n, 0.0, true, "adaptive_threshold");
    if (auto n = f.find("disable_effects")) {
        std::vector<std::string_view> known;
        for (Effect e : kAllEffects) known.push_back(effect_name(e));
        for (const Node& e : w.array(*n)) {
            const std::string name = w.string(e);
            if (!effect_from_name(name)) w.fail(e, "unknown effect '" + shortened(name) + "'" + suggestion(name, known));
            r.disable_effects.push_back(name);
        }
    }
    return r;
}

}  // namespace lanecast::scene
