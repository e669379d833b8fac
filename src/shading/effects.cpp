// SPDX-License-Identifier: Apache-2.0
// src/shading/effects.cpp — names of the effects (the statistics JSON, `lanecast info` and the
// scene's render.disable_effects).
#include "src/shading/effects.hpp"

namespace lanecast {

const char* effect_name(Effect e) noexcept {
    switch (e) {
        case Effect::shadows: return "shadows";
        case Effect::spot_cones: return "spot_cones";
        case Effect::specular: return "specular";
        case Effect::diffuse: return "diffuse";
        case Effect::ambient: return "ambient";
        case Effect::attenuation: return "attenuation";
        case Effect::area_lights: return "area_lights";
        case Effect::emissive_materials: return "emission";
        case Effect::visible_lights: return "emitters";
        case Effect::reflection: return "reflection";
        case Effect::refraction: return "refraction";
        case Effect::supersampling: return "supersampling";
        case Effect::adaptive_aa: return "adaptive_aa";
        case Effect::transmitted_shadows: return "transmitted_shadows";
        case Effect::absorption: return "absorption";
    }
    return "unknown";
}

std::optional<Effect> effect_from_name(std::string_view name) noexcept {
    for (Effect e : kAllEffects)
        if (name == effect_name(e)) return e;
    return std::nullopt;
}

std::vector<std::string> EffectSet::names() const {
    std::vector<std::string> out;
    for (Effect e : kAllEffects)
        if (has(e)) out.emplace_back(effect_name(e));
    return out;
}

}  // namespace lanecast
