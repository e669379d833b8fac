// SPDX-License-Identifier: Apache-2.0
// src/shading/effects.hpp — the set of effects a scene needs, derived by scene::compile.
//
// The renderer is specialised for this set: an effect that no object or light uses is never
// computed, and the statistics list exactly these names. Add effects at the end (names are a
// stable interface of the statistics JSON and `lanecast info`).
//
// Specialisation (src/render/render_tile.cpp): the expensive effects (specular, area_lights and
// the secondary rays of reflection/refraction) select a template instantiation of the tile
// integrator, so the code for an effect the scene lacks is not even in the loop; the cheap ones
// (attenuation, emission, emitters, spot soft edges) are uniform branches per light or per
// stream, taken once and never per lane.
//
// A scene may switch effects off (render.disable_effects, for cost measurements and accuracy
// comparisons); a build configured with -DLANECAST_EFFECTS=local compiles everything but the
// local Phong effects out (kBuildEffects below), and compile() drops the others from the plan.
#pragma once

#include "src/internal_api.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lanecast {

enum class Effect : std::uint32_t {
    shadows = 1u << 0,        // at least one light casts shadows (shadow rays are traced)
    spot_cones = 1u << 1,     // at least one spot or headlight (cone test and falloff)
    specular = 1u << 2,       // at least one material with ks > 0 ((R.V)^q is evaluated)
    diffuse = 1u << 3,        // at least one material with kd > 0 and at least one light
    ambient = 1u << 4,        // ambient light and ka > 0 somewhere
    attenuation = 1u << 5,    // a light with distance attenuation other than (1, 0, 0)
    area_lights = 1u << 6,    // a rect or disc light sampled at N points (soft shadows)
    emissive_materials = 1u << 7,  // a material with emission > 0 (surfaces lit by themselves); "emission"
    visible_lights = 1u << 8,      // a visible light: rays see its glowing shape; "emitters"
    reflection = 1u << 9,     // a material with reflectivity > 0 and render.max_depth > 0
    refraction = 1u << 10,    // a material with transparency > 0 and render.max_depth > 0
    supersampling = 1u << 11, // samples_per_pixel > 1: stratified jittered samples in every pixel
    adaptive_aa = 1u << 12,   // samples only where neighbouring pixels differ (needs samples > 1)
    transmitted_shadows = 1u << 13,  // refraction and shadows: shadow rays pass transparent surfaces,
                                     // multiplied by their transmitted colour
    absorption = 1u << 14,    // refraction and a transparent material with absorption > 0 (Beer-Lambert)
};

inline constexpr Effect kAllEffects[] = {Effect::shadows,        Effect::spot_cones,
                                         Effect::specular,       Effect::diffuse,
                                         Effect::ambient,        Effect::attenuation,
                                         Effect::area_lights,    Effect::emissive_materials,
                                         Effect::visible_lights, Effect::reflection,
                                         Effect::refraction,     Effect::supersampling,
                                         Effect::adaptive_aa,    Effect::transmitted_shadows,
                                         Effect::absorption};

// The local Phong effects: what a -DLANECAST_EFFECTS=local build still has.
inline constexpr std::uint32_t kLocalEffectBits =
    static_cast<std::uint32_t>(Effect::shadows) | static_cast<std::uint32_t>(Effect::spot_cones) |
    static_cast<std::uint32_t>(Effect::specular) | static_cast<std::uint32_t>(Effect::diffuse) |
    static_cast<std::uint32_t>(Effect::ambient);

#if defined(LANECAST_EFFECTS_LOCAL)
inline constexpr std::uint32_t kBuildEffectBits = kLocalEffectBits;
#else
inline constexpr std::uint32_t kBuildEffectBits = ~0u;
#endif

struct EffectSet {
    std::uint32_t bits = 0;

    constexpr bool has(Effect e) const noexcept { return (bits & static_cast<std::uint32_t>(e)) != 0; }
    constexpr void add(Effect e) noexcept { bits |= static_cast<std::uint32_t>(e); }
    constexpr void remove(Effect e) noexcept { bits &= ~static_cast<std::uint32_t>(e); }
    std::vector<std::string> names() const;
};

// Whether this build has the code of effect e (constant: dead branches fold away).
constexpr bool effect_built(Effect e) noexcept { return (kBuildEffectBits & static_cast<std::uint32_t>(e)) != 0; }

LANECAST_INTERNAL_API const char* effect_name(Effect e) noexcept;
// The effect of a name as effect_name() spells it; nullopt for an unknown name.
LANECAST_INTERNAL_API std::optional<Effect> effect_from_name(std::string_view name) noexcept;

}  // namespace lanecast
