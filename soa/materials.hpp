// soa/materials.hpp — the scene's materials and lights as SoA tables.
//
// Shading gathers material fields per lane by material index (materials vary across a packet);
// lights are uniform across a packet, so their table is read one light at a time and broadcast.
// Colours are linear RGB. Phong terms follow I = Ia*ka + sum_m Im*[kd (N.L) + ks (R.V)^q].
#pragma once

#include "soa/aligned.hpp"
#include "soa/vec3.hpp"

#include <cstdint>
#include <vector>

namespace lanecast {

struct MaterialSoA {
    AlignedVector<float> color_r, color_g, color_b;   // diffuse and ambient colour
    AlignedVector<float> specular_r, specular_g, specular_b;  // specular colour (white by default)
    AlignedVector<float> ka, kd, ks, shininess;
    std::size_t count = 0;

    void resize(std::size_t n) {
        count = n;
        for (auto* c : {&color_r, &color_g, &color_b, &specular_r, &specular_g, &specular_b, &ka, &kd,
                        &ks, &shininess})
            c->assign(padded_size(n), 0.0f);
    }
};

enum class LightKind : std::int32_t { point = 0, directional = 1, spot = 2, headlight = 3 };

// One light. Directional lights use `direction` (the way the light travels); point-like lights
// use `position`; spots (and headlights, spots at the eye along the view) also use `direction`,
// cos_cone (light is zero outside the cone) and falloff (cos^falloff inside it).
struct Light {
    LightKind kind = LightKind::point;
    Vec3<float> position{0, 0, 0};
    Vec3<float> direction{0, 0, 1};
    Vec3<float> color{1, 1, 1};      // colour times intensity (Im)
    float cos_cone = -1.0f;          // cos(cone half-angle); -1 = no cone
    float falloff = 0.0f;            // spot concentration exponent
    bool casts_shadows = true;
};

struct LightTable {
    std::vector<Light> lights;
    Vec3<float> ambient{0, 0, 0};    // Ia
};

}  // namespace lanecast
