// SPDX-License-Identifier: Apache-2.0
// src/scene/compile.cpp — scene::Description -> CompiledScene.
//
// Hands every object to its shape's binding (src/shapes/), which adds rows to its kinds' SoA
// tables in object order (src/shapes/row_sink.hpp), converts double-precision description
// values to float columns (directions normalised in double first: scaled by their largest
// component so tiny or huge vectors neither underflow nor overflow),
// and derives the EffectSet from what the scene really uses: an effect that cannot change a
// pixel is left out, so the renderer never computes it.
#include "src/scene/compile.hpp"

#include "src/shapes/row_sink.hpp"
#include "src/shapes/shape_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace lanecast::scene {

void aim_headlight(Light& light, const Vec3d& eye, const Vec3d& target) noexcept {
    light.position = to_float(eye);
    light.direction = to_float(unit_vector(target - eye));
}

namespace {

double cos_degrees(double degrees) noexcept { return std::cos(degrees * (std::numbers::pi / 180.0)); }

void fill_materials(const Description& d, CompiledScene& s) {
    s.materials.resize(d.materials.size());
    for (std::size_t i = 0; i < d.materials.size(); ++i) {
        const MaterialDesc& m = d.materials[i];
        MaterialSoA& t = s.materials;
        t.color_r[i] = static_cast<float>(m.color.x);
        t.color_g[i] = static_cast<float>(m.color.y);
        t.color_b[i] = static_cast<float>(m.color.z);
        t.specular_r[i] = static_cast<float>(m.specular_color.x);
        t.specular_g[i] = static_cast<float>(m.specular_color.y);
        t.specular_b[i] = static_cast<float>(m.specular_color.z);
        t.ka[i] = static_cast<float>(m.ka);
        t.kd[i] = static_cast<float>(m.kd);
        t.ks[i] = static_cast<float>(m.ks);
        t.shininess[i] = static_cast<float>(m.shininess);
        t.emission_r[i] = static_cast<float>(m.emission.x);
        t.emission_g[i] = static_cast<float>(m.emission.y);
        t.emission_b[i] = static_cast<float>(m.emission.z);
        t.reflectivity[i] = static_cast<float>(m.reflectivity);
        t.transparency[i] = static_cast<float>(m.kt());
        t.transmit_r[i] = static_cast<float>(m.transparency + m.filter * m.color.x);
        t.transmit_g[i] = static_cast<float>(m.transparency + m.filter * m.color.y);
        t.transmit_b[i] = static_cast<float>(m.transparency + m.filter * m.color.z);
        t.absorb_r[i] = static_cast<float>(m.absorption.x);
        t.absorb_g[i] = static_cast<float>(m.absorption.y);
        t.absorb_b[i] = static_cast<float>(m.absorption.z);
        t.ior[i] = static_cast<float>(m.ior);
        s.material_names.push_back(m.name);
    }
}

// A spot's cone: cos of the half-angle, and of the half-angle less the soft edge.
void fill_cone(const LightDesc& l, Light& out) {
    out.cos_cone = static_cast<float>(cos_degrees(l.cone_angle_degrees));
    out.cos_inner = static_cast<float>(cos_degrees(l.cone_angle_degrees - l.soft_edge_degrees));
    out.falloff = static_cast<float>(l.falloff);
}

// Area lights: half-edge vectors of the rect, or an orthogonal radius-length pair spanning the
// disc (perpendicular to its normal, built in double).
void fill_area(const LightDesc& l, Light& out) {
    out.type = l.type == LightType::rect ? LightType::rect : LightType::disc;
    out.shape = out.type;
    out.position = to_float(l.position);
    out.samples = l.samples;
    out.visible = l.visible;
    out.glow = to_float(l.color);
    out.centre_highlights = l.centre_highlights;
    out.adaptive = l.adaptive;
    if (l.type == LightType::rect) {
        out.edge_u = to_float(l.edge_u * 0.5);
        out.edge_v = to_float(l.edge_v * 0.5);
        out.direction = to_float(unit_vector(l.area_cone ? l.direction : cross(l.edge_u, l.edge_v)));
    } else {
        const Vec3d n = unit_vector(l.direction);
        const Vec3d helper = std::abs(n.x) < 0.9 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0};
        const Vec3d a = unit_vector(cross(n, helper));
        const Vec3d b = unit_vector(cross(n, a));
        out.edge_u = to_float(a * l.radius);
        out.edge_v = to_float(b * l.radius);
        out.direction = to_float(n);
    }
    if (l.area_cone) {
        fill_cone(l, out);
        out.area_cone = true;
    }
    if (l.sampling == AreaSampling::center) {  // the cheap approximation: a point (or spot) at the centre
        out.type = l.area_cone ? LightType::spot : LightType::point;
        out.area_cone = false;
        out.samples = 1;
    }
}

void fill_lights(const Description& d, CompiledScene& s) {
    s.lights.ambient = to_float(d.ambient);
    for (const LightDesc& l : d.lights) {
        Light out;
        out.color = to_float(l.color * l.intensity);
        out.casts_shadows = l.shadows;
        out.attenuation = to_float(l.attenuation);
        out.attenuated = !(l.attenuation.x == 1 && l.attenuation.y == 0 && l.attenuation.z == 0);
        switch (l.type) {
            case LightType::point:
                out.type = LightType::point;
                out.position = to_float(l.position);
                break;
            case LightType::directional:
                out.type = LightType::directional;
                out.direction = to_float(unit_vector(l.direction));
                break;
            case LightType::spot:
                out.type = LightType::spot;
                out.position = to_float(l.position);
                out.direction = to_float(unit_vector(l.direction));
                fill_cone(l, out);
                break;
            case LightType::headlight:  // a spot at the eye, pointing along the view
                out.type = LightType::headlight;
                out.follows_camera = true;
                aim_headlight(out, d.camera.eye, d.camera.target);
                fill_cone(l, out);
                break;
            case LightType::rect:
            case LightType::disc:
                fill_area(l, out);
                break;
        }
        s.lights.lights.push_back(out);
    }
}

// Each object through its shape's binding (src/shapes/binding.hpp), in object order: the reserve
// pass sizes the tables written in place, the compile pass adds every row. A construction error
// the loader could not see (std::invalid_argument from a make_* of src/geometry/) becomes a
// SceneError at the object.
void fill_primitives(const Description& d, CompiledScene& s) {
    RowSink sink(d, s);
    for (std::size_t index = 0; index < d.objects.size(); ++index) {
        const ObjectDesc& o = d.objects[index];
        sink.set_object(index);
        std::visit(
            [&](const auto& shape) {
                using Binding = binding_of<std::decay_t<decltype(shape)>>;
                if constexpr (has_reserve_pass<Binding>) Binding::reserve(o, shape, sink);
            },
            o.shape);
    }
    sink.begin();
    for (std::size_t index = 0; index < d.objects.size(); ++index) {
        const ObjectDesc& o = d.objects[index];
        sink.set_object(index);
        try {
            std::visit([&](const auto& shape) { binding_of<std::decay_t<decltype(shape)>>::compile(o, shape, sink); },
                       o.shape);
        } catch (const std::invalid_argument& e) {
            throw SceneError(d.name, SceneErrorKind::invalid, o.where, e.what());
        }
    }
    sink.finish();
}

void fill_bounds(CompiledScene& s) {
    for_each_kind(s.tables, [&](auto kind, const auto& table) {
        using Kind = decltype(kind);
        if constexpr (Kind::bounded)
            for (std::size_t i = 0; i < table.count; ++i) s.bounds.extend(Kind::bounds(table, i));
    });
}

std::size_t primitive_count(const CompiledScene& s) {
    std::size_t n = 0;
    for_each_kind(s.tables, [&](auto, const auto& table) { n += table.count; });
    return n;
}

// Only materials some object uses count: an unused material cannot change a pixel.
EffectSet plan_effects(const Description& d, const CompiledScene& s) {
    std::vector<bool> used(d.materials.size(), false);
    for (const ObjectDesc& o : d.objects) mark_used_materials(o, used);
    bool any_ka = false, any_kd = false, any_ks = false, any_emission = false, any_kr = false, any_kt = false;
    bool any_absorption = false;
    for (std::size_t i = 0; i < d.materials.size(); ++i) {
        if (!used[i]) continue;
        const MaterialDesc& m = d.materials[i];
        any_ka = any_ka || m.ka > 0;
        any_kd = any_kd || m.kd > 0;
        any_ks = any_ks || m.ks > 0;
        any_emission = any_emission || m.emission.x > 0 || m.emission.y > 0 || m.emission.z > 0;
        any_kr = any_kr || m.reflectivity > 0;
        any_kt = any_kt || m.kt() > 0;
        any_absorption = any_absorption ||
                         (m.kt() > 0 && (m.absorption.x > 0 || m.absorption.y > 0 || m.absorption.z > 0));
    }
    const bool lit = !d.lights.empty();
    const bool any_shadows = std::any_of(d.lights.begin(), d.lights.end(), [](const LightDesc& l) { return l.shadows; });
    const bool any_cone = std::any_of(d.lights.begin(), d.lights.end(), [](const LightDesc& l) {
        return l.type == LightType::spot || l.type == LightType::headlight || l.area_cone;
    });
    const bool ambient_light = d.ambient.x > 0 || d.ambient.y > 0 || d.ambient.z > 0;

    EffectSet e;
    if (lit && any_kd) e.add(Effect::diffuse);
    if (lit && any_ks) e.add(Effect::specular);
    // Shadows only matter where a light term is computed at all.
    if (any_shadows && primitive_count(s) > 0 && (e.has(Effect::diffuse) || e.has(Effect::specular)))
        e.add(Effect::shadows);
    if (any_cone && (e.has(Effect::diffuse) || e.has(Effect::specular))) e.add(Effect::spot_cones);
    if (ambient_light && any_ka) e.add(Effect::ambient);
    const bool lighting = e.has(Effect::diffuse) || e.has(Effect::specular);
    if (lighting && std::any_of(s.lights.lights.begin(), s.lights.lights.end(), [](const Light& l) { return l.attenuated; }))
        e.add(Effect::attenuation);
    if (lighting && std::any_of(s.lights.lights.begin(), s.lights.lights.end(), [](const Light& l) {
            return l.type == LightType::rect || l.type == LightType::disc;
        }))
        e.add(Effect::area_lights);
    if (any_emission) e.add(Effect::emissive_materials);
    if (std::any_of(s.lights.lights.begin(), s.lights.lights.end(), [](const Light& l) { return l.visible; }))
        e.add(Effect::visible_lights);
    if (any_kr && d.render.max_depth > 0 && primitive_count(s) > 0) e.add(Effect::reflection);
    if (any_kt && d.render.max_depth > 0 && primitive_count(s) > 0) e.add(Effect::refraction);
    if (e.has(Effect::refraction) && e.has(Effect::shadows)) e.add(Effect::transmitted_shadows);
    if (e.has(Effect::refraction) && any_absorption) e.add(Effect::absorption);
    if (d.render.samples_per_pixel > 1) e.add(Effect::supersampling);
    if (d.render.samples_per_pixel > 1 && d.render.adaptive_threshold >= 0) e.add(Effect::adaptive_aa);
    return e;
}

// Effects switched off (render.disable_effects, or compiled out of this build) leave the
// compiled data as if the scene did not use them, so every stage agrees: spots without cones
// are point lights, area lights become their centre point (the cheap approximation), and the
// material coefficients of a switched-off term are zero.
void switch_off(EffectSet off, CompiledScene& s) {
    for (Effect e : kAllEffects)
        if (off.has(e)) s.effects.remove(e);
    for (Light& l : s.lights.lights) {
        if (off.has(Effect::spot_cones) && (l.type == LightType::spot || l.type == LightType::headlight)) {
            l.type = LightType::point;
            l.cos_cone = l.cos_inner = -1.0f;
        }
        if (off.has(Effect::spot_cones)) l.area_cone = false;
        if (off.has(Effect::area_lights) && (l.type == LightType::rect || l.type == LightType::disc)) {
            l.type = LightType::point;
            l.samples = 1;
        }
        if (off.has(Effect::attenuation)) l.attenuated = false;
        if (off.has(Effect::visible_lights)) l.visible = false;
        if (off.has(Effect::shadows)) l.casts_shadows = false;
    }
    MaterialSoA& m = s.materials;
    const auto zero = [](AlignedVector<float>& column) { std::fill(column.begin(), column.end(), 0.0f); };
    if (off.has(Effect::diffuse)) zero(m.kd);
    if (off.has(Effect::specular)) zero(m.ks);
    if (off.has(Effect::ambient)) zero(m.ka);
    if (off.has(Effect::emissive_materials)) zero(m.emission_r), zero(m.emission_g), zero(m.emission_b);
    if (off.has(Effect::reflection)) zero(m.reflectivity);
    if (off.has(Effect::refraction)) {
        s.effects.remove(Effect::transmitted_shadows);
        s.effects.remove(Effect::absorption);
    }
    if (off.has(Effect::shadows)) s.effects.remove(Effect::transmitted_shadows);
    if (off.has(Effect::absorption)) zero(m.absorb_r), zero(m.absorb_g), zero(m.absorb_b);
    if (off.has(Effect::refraction))
        for (auto* c : {&m.transparency, &m.transmit_r, &m.transmit_g, &m.transmit_b, &m.absorb_r, &m.absorb_g, &m.absorb_b})
            zero(*c);
    if (off.has(Effect::supersampling)) s.samples_per_pixel = 1;
    if (off.has(Effect::supersampling) || off.has(Effect::adaptive_aa)) {
        s.adaptive_threshold = -1.0f;
        s.effects.remove(Effect::adaptive_aa);
    }
}

// The invariants compile relies on, for Descriptions built in code rather than by load_scene
// (generators, benchmarks): references must be in range (a mesh's own: MeshBinding::reserve).
// Values are not re-validated.
void check_references(const Description& d) {
    for (const ObjectDesc& o : d.objects) {
        if (o.material < 0 || static_cast<std::size_t>(o.material) >= d.materials.size())
            throw std::out_of_range("scene::compile: object " + o.where.path + " has material index " +
                                    std::to_string(o.material) + " but the scene has " +
                                    std::to_string(d.materials.size()) + " materials");
    }
}

}  // namespace

CompiledScene compile(const Description& d) {
    check_references(d);
    CompiledScene s;
    s.name = d.name;
    s.width = d.image.width;
    s.height = d.image.height;
    s.camera.eye = d.camera.eye;
    s.camera.target = d.camera.target;
    s.camera.up = d.camera.up;
    s.camera.fov_y_degrees = d.camera.fov_y_degrees;
    s.background = to_float(d.background);
    s.shadow_offset = static_cast<float>(d.render.shadow_offset);
    s.accuracy = d.render.accuracy;
    s.max_depth = d.render.max_depth;
    s.min_weight = static_cast<float>(d.render.min_weight);
    s.samples_per_pixel = d.render.samples_per_pixel;
    s.adaptive_threshold = static_cast<float>(d.render.adaptive_threshold);
    fill_materials(d, s);
    fill_lights(d, s);
    fill_primitives(d, s);
    fill_bounds(s);
    s.effects = plan_effects(d, s);
    EffectSet off;
    off.bits = ~kBuildEffectBits;
    for (const std::string& name : d.render.disable_effects)
        if (const auto e = effect_from_name(name)) off.add(*e);
    switch_off(off, s);
    if (std::any_of(d.objects.begin(), d.objects.end(), [](const ObjectDesc& o) { return !o.casts_shadow; })) {
        Description casters = d;
        std::erase_if(casters.objects, [](const ObjectDesc& o) { return !o.casts_shadow; });
        s.shadow_casters = std::make_shared<CompiledScene>(compile(casters));
    }
    return s;
}

}  // namespace lanecast::scene
