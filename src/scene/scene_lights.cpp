// SPDX-License-Identifier: Apache-2.0
// src/scene/scene_lights.cpp — the "lights" entries of a scene file: the light type table and its parsers.
//
// Each light type is a row of (type name, accepted keys, parser); a light's values are checked
// in the order its parser reads them, and validate.cpp's check_light follows the same order.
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

namespace {

void parse_cone(const Fields& f, LightDesc& l) {
    const Walker& w = f.walker();
    if (auto n = f.find("cone_angle")) l.cone_angle_degrees = w.in_open_range(*n, 0.0, 90.0, true, "cone_angle");
    if (auto n = f.find("falloff")) l.falloff = w.at_least(*n, 0.0, true, "falloff");
    if (auto n = f.find("soft_edge")) {
        l.soft_edge_degrees = w.at_least(*n, 0.0, true, "soft_edge");
        if (l.soft_edge_degrees > l.cone_angle_degrees)
            w.fail(*n, "soft_edge must be <= cone_angle (" + Walker::shortest(l.cone_angle_degrees) + "), got " +
                           w.literal(*n));
    }
}

// "attenuation": [c, l, q], the light falling off as 1 / (c + l d + q d^2).
void parse_attenuation(const Fields& f, LightDesc& l) {
    const Walker& w = f.walker();
    const auto n = f.find("attenuation");
    if (!n) return;
    const Vec3d a = w.vec3(*n);
    for (const Node& c : w.array(*n))
        if (w.number(c) < 0) w.fail(c, "attenuation coefficients must be >= 0, got " + w.literal(c));
    if (a.x == 0 && a.y == 0 && a.z == 0) w.fail(*n, "attenuation [c, l, q] must not be all zero");
    l.attenuation = a;
}

void parse_point(const Fields& f, LightDesc& l) {
    l.position = f.walker().vec3(f.get("position"));
    parse_attenuation(f, l);
}

// The keys every area light (rect, disc) shares: samples, sampling, visible, attenuation.
void parse_area(const Fields& f, LightDesc& l) {
    const Walker& w = f.walker();
    l.position = w.vec3(f.get("position"));
    if (auto n = f.find("samples")) l.samples = static_cast<int>(w.integer(*n, 1, kMaxAreaLightSamples, "samples"));
    if (auto n = f.find("sampling")) {
        const std::string s = w.string(*n);
        if (s == "area")
            l.sampling = AreaSampling::area;
        else if (s == "center")
            l.sampling = AreaSampling::center;
        else
            w.fail(*n, "sampling must be 'area' or 'center', got '" + shortened(s) + "'" +
                           suggestion(s, std::vector<std::string_view>{"area", "center"}));
    }
    if (auto n = f.find("visible")) l.visible = w.boolean(*n);
    if (auto n = f.find("adaptive")) l.adaptive = w.boolean(*n);
    parse_attenuation(f, l);
    l.area_cone = f.find("cone_angle") || f.find("falloff") || f.find("soft_edge");
    parse_cone(f, l);
    if (auto n = f.find("area_highlights")) {
        const std::string s = w.string(*n);
        if (s == "samples")
            l.centre_highlights = false;
        else if (s == "centre")
            l.centre_highlights = true;
        else
            w.fail(*n, "area_highlights must be 'samples' or 'centre', got '" + shortened(s) + "'" +
                           suggestion(s, std::vector<std::string_view>{"samples", "centre"}));
    }
}

// A spot's axis: "direction", or "target" - position; `fallback` when neither is given (null:
// one is required).
void parse_axis(const Fields& f, LightDesc& l, const Vec3d* fallback) {
    const Walker& w = f.walker();
    const auto direction = f.find("direction");
    const auto target = f.find("target");
    if (direction && target) w.fail(*target, "give either 'direction' or 'target', not both");
    if (direction) {
        l.direction = w.direction(*direction, "direction");
    } else if (target) {
        const Vec3d t = w.vec3(*target);
        if (t.x == l.position.x && t.y == l.position.y && t.z == l.position.z)
            w.fail(*target, "target must differ from position");
        l.direction = t - l.position;
    } else if (fallback) {
        l.direction = *fallback;
    } else {
        w.fail(f.node(), "missing required key 'direction' (or 'target')");
    }
}

void parse_rect(const Fields& f, LightDesc& l) {
    const Walker& w = f.walker();
    parse_area(f, l);
    l.edge_u = w.direction(f.get("u"), "u");
    const Node v = f.get("v");
    l.edge_v = w.direction(v, "v");
    const Vec3d n = cross(normalize(l.edge_u), normalize(l.edge_v));
    if (!(length(n) > 1.0e-6)) w.fail(v, "the rect's edges u and v must not be parallel");
    parse_axis(f, l, &n);  // the cone's axis (used only with a cone)
}

void parse_disc(const Fields& f, LightDesc& l) {
    const Walker& w = f.walker();
    parse_area(f, l);
    l.direction = w.direction(f.get("normal"), "normal");
    l.radius = w.at_least(f.get("radius"), 0.0, false, "radius");
}

void parse_directional(const Fields& f, LightDesc& l) {
    l.direction = f.walker().direction(f.get("direction"), "direction");
}

void parse_spot(const Fields& f, LightDesc& l) {
    const Walker& w = f.walker();
    l.position = w.vec3(f.get("position"));
    parse_axis(f, l, nullptr);
    parse_cone(f, l);
    parse_attenuation(f, l);
}

void parse_headlight(const Fields& f, LightDesc& l) {
    parse_cone(f, l);
    parse_attenuation(f, l);
}

struct LightParser {
    std::string_view name;                // the "type" value
    LightType type;
    std::vector<std::string_view> keys;   // every key the light accepts
    void (*parse)(const Fields&, LightDesc&);
};

// A function-local table, built on first use: a namespace-scope one would be built by a static
// initialiser when the library loads, in code compiled for the baseline (AVX2), before any caller
// could check the CPU.
const std::vector<LightParser>& light_types() {
    static const std::vector<LightParser> table = {
    {"point", LightType::point, {"type", "color", "intensity", "shadows", "position", "attenuation"}, parse_point},
    {"directional", LightType::directional, {"type", "color", "intensity", "shadows", "direction"},
     parse_directional},
    {"spot", LightType::spot,
     {"type", "color", "intensity", "shadows", "position", "direction", "target", "cone_angle", "falloff",
      "soft_edge", "attenuation"},
     parse_spot},
    {"headlight", LightType::headlight,
     {"type", "color", "intensity", "shadows", "cone_angle", "falloff", "soft_edge", "attenuation"}, parse_headlight},
    {"rect", LightType::rect,
     {"type", "color", "intensity", "shadows", "position", "u", "v", "samples", "sampling", "visible", "attenuation",
      "cone_angle", "falloff", "soft_edge", "direction", "target", "area_highlights", "adaptive"},
     parse_rect},
    {"disc", LightType::disc,
     {"type", "color", "intensity", "shadows", "position", "normal", "radius", "samples", "sampling", "visible",
      "attenuation", "cone_angle", "falloff", "soft_edge", "area_highlights", "adaptive"},
     parse_disc},
    };
    return table;
}

}  // namespace

LightDesc parse_light(const Walker& w, const Node& node) {
    const LightParser& type = lookup_type(w, node, light_types(), "light");
    const Fields f(w, node, type.keys, "a light");
    LightDesc l;
    l.type = type.type;
    l.where = w.source().at(static_cast<std::size_t>(node->getOffsetStart()), node.path);
    l.color = f.color_or("color", l.color);
    if (auto n = f.find("intensity")) l.intensity = w.at_least(*n, 0.0, true, "intensity");
    if (auto n = f.find("shadows")) l.shadows = w.boolean(*n);
    type.parse(f, l);
    const double brightest = l.intensity * std::max({l.color.x, l.color.y, l.color.z});
    if (brightest > kMaxRadiance)
        w.fail(f.find("intensity").value_or(f.find("color").value_or(node)),
               "color * intensity = " + Walker::shortest(brightest) + " is over the radiance limit of " +
                   Walker::shortest(kMaxRadiance));
    if (l.visible && std::max({l.color.x, l.color.y, l.color.z}) > kMaxRadiance)
        w.fail(f.get("color"), "a visible area light's color is over the radiance limit of " + Walker::shortest(kMaxRadiance));
    return l;
}

}  // namespace lanecast::scene
