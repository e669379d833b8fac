// SPDX-License-Identifier: Apache-2.0
// soa/materials.hpp — the scene's materials as an SoA table (lights: soa/lights.hpp).
//
// Shading gathers material fields per lane by material index (materials vary across a packet).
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
    // Effects beyond local Phong shading (0 = off): emitted colour (a surface seen lit by itself), Whitted
    // reflectivity kr and transparency kt in [0, 1], index of refraction (> 0; 1 = none).
    AlignedVector<float> emission_r, emission_g, emission_b;
    AlignedVector<float> reflectivity, transparency, ior;
    // Transparency kt is the total light a surface passes (POV-Ray's transmit + filter); the
    // transmitted colour transmit_* = transmit + filter * color is what a refracted or shadow ray
    // crossing the surface is multiplied by (each component <= kt). absorb_* >= 0: Beer-Lambert
    // coefficients per unit length inside the solid (0 = clear).
    AlignedVector<float> transmit_r, transmit_g, transmit_b;
    AlignedVector<float> absorb_r, absorb_g, absorb_b;
    std::size_t count = 0;

    void resize(std::size_t n) {
        count = n;
        for (auto* c : {&color_r, &color_g, &color_b, &specular_r, &specular_g, &specular_b, &ka, &kd,
                        &ks, &shininess, &emission_r, &emission_g, &emission_b, &reflectivity, &transparency,
                        &transmit_r, &transmit_g, &transmit_b, &absorb_r, &absorb_g, &absorb_b})
            c->assign(padded_size(n), 0.0f);
        ior.assign(padded_size(n), 1.0f);
    }
};

}  // namespace lanecast
