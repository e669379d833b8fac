// src/scene/effects.cpp — names of the effects (the statistics JSON and `lanecast info`).
#include "src/scene/effects.hpp"

namespace lanecast {

namespace {
constexpr Effect kAllEffects[] = {Effect::shadows, Effect::spot_cones, Effect::specular, Effect::diffuse,
                                  Effect::ambient};
}

const char* effect_name(Effect e) noexcept {
    switch (e) {
        case Effect::shadows: return "shadows";
        case Effect::spot_cones: return "spot_cones";
        case Effect::specular: return "specular";
        case Effect::diffuse: return "diffuse";
        case Effect::ambient: return "ambient";
    }
    return "unknown";
}

std::vector<std::string> EffectSet::names() const {
    std::vector<std::string> out;
    for (Effect e : kAllEffects)
        if (has(e)) out.emplace_back(effect_name(e));
    return out;
}

}  // namespace lanecast
