// SPDX-License-Identifier: Apache-2.0
// soa/lights.hpp — the scene's lights and ambient light.
//
// Lights are uniform across a packet: shading reads the table one light at a time and broadcasts
// its fields, so the table is one record per light (its fields are read together), not one
// column per field. Colours are linear RGB: Im in I = Ia*ka + sum_m Im*[kd (N.L) + ks (R.V)^q].
#pragma once

#include "soa/vec3.hpp"

#include <cstdint>
#include <vector>

namespace lanecast {

enum class LightType : std::int32_t { point = 0, directional = 1, spot = 2, headlight = 3, rect = 4, disc = 5 };

// The type's name as a scene file spells it. Every enumerator has a case and there is no
// default, so -Wswitch flags a type added without a name.
constexpr const char* light_type_name(LightType type) noexcept {
    switch (type) {
        case LightType::point: return "point";
        case LightType::directional: return "directional";
        case LightType::spot: return "spot";
        case LightType::headlight: return "headlight";
        case LightType::rect: return "rect";
        case LightType::disc: return "disc";
    }
    return "unknown";  // a value outside the enumeration
}

// One light. Directional lights use `direction` (the way the light travels); point-like lights
// use `position`; spots (and headlights, spots at the eye along the view) also use `direction`,
// cos_cone (light is zero outside the cone) and falloff (cos^falloff inside it).
struct Light {
    LightType type = LightType::point;
    Vec3<float> position{0, 0, 0};
    Vec3<float> direction{0, 0, 1};
    Vec3<float> color{1, 1, 1};      // colour times intensity (Im)
    float cos_cone = -1.0f;          // cos(cone half-angle); -1 = no cone
    float falloff = 0.0f;            // spot concentration exponent
    bool casts_shadows = true;
    // Soft edge of a spot: the factor ramps linearly in cos from 0 at cos_cone to 1 at cos_inner
    // (cos_inner >= cos_cone; equal = a hard edge, the default).
    float cos_inner = -1.0f;
    // Distance attenuation 1 / (c + l d + q d^2); `attenuated` is false for (1, 0, 0) and then
    // the factor is never computed.
    Vec3<float> attenuation{1, 0, 0};
    bool attenuated = false;
    // Area lights (rect, disc): the emitter is {position + a edge_u + b edge_v} with (a, b) in
    // [-1, 1]^2 (rect: half-edge vectors) or in the unit disc (disc: edge_u, edge_v orthogonal,
    // of length radius). `samples` points per shading point, each a point light of Im / samples.
    // `visible`: primary and secondary rays see the emitter as a surface of colour `glow` (the
    // light's colour without its intensity; glowing geometry that casts no shadow), also when
    // the area light is simulated as its centre point.
    Vec3<float> edge_u{0, 0, 0}, edge_v{0, 0, 0};
    Vec3<float> glow{0, 0, 0};
    LightType shape = LightType::point;  // rect or disc for a visible emitter, else point
    int samples = 1;
    bool visible = false;
    // A headlight: position and direction are the camera's eye and view direction, set by
    // scene::aim_headlight from whichever camera renders (it stays set when disabling spot
    // cones turns the light into a point light).
    bool follows_camera = false;
    // An area spotlight: each sample point's light is the spot factor of `direction` (the cone's
    // axis: cos_cone, cos_inner, falloff as a spot's) times Im / samples. centre_highlights: the
    // highlight is computed from the centre's direction, not each sample's (POV-Ray's default).
    bool area_cone = false;
    bool centre_highlights = false;
    // Adaptive sampling: the other samples only where the first ones disagree (integrator.hpp).
    bool adaptive = false;
};

struct LightTable {
    std::vector<Light> lights;
    Vec3<float> ambient{0, 0, 0};    // Ia
};

}  // namespace lanecast
