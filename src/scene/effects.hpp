// src/scene/effects.hpp — the set of effects a scene needs, derived by scene::compile.
//
// The renderer is specialised for this set: an effect that no object or light uses is never
// computed, and the statistics list exactly these names. Add effects at the end (names are a
// stable interface of the statistics JSON and `lanecast info`).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lanecast {

enum class Effect : std::uint32_t {
    shadows = 1u << 0,      // at least one light casts shadows (shadow rays are traced)
    spot_cones = 1u << 1,   // at least one spot or headlight (cone test and falloff)
    specular = 1u << 2,     // at least one material with ks > 0 ((R.V)^q is evaluated)
    diffuse = 1u << 3,      // at least one material with kd > 0 and at least one light
    ambient = 1u << 4,      // ambient light and ka > 0 somewhere
};

struct EffectSet {
    std::uint32_t bits = 0;

    constexpr bool has(Effect e) const noexcept { return (bits & static_cast<std::uint32_t>(e)) != 0; }
    constexpr void add(Effect e) noexcept { bits |= static_cast<std::uint32_t>(e); }
    std::vector<std::string> names() const;
};

const char* effect_name(Effect e) noexcept;

}  // namespace lanecast
