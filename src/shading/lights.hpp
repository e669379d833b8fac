// src/shading/lights.hpp — what one light delivers to a packet of shading points.
//
// sample_light(light, p) gives, per lane, the unit direction from p to the light, the distance to
// it (+Inf for directional lights: a shadow ray's t_max) and the radiance arriving at p before
// the shadow test: Light::color (Im) times the spot factor. The spot factor follows the usual
// Phong/OpenGL spotlight (Warn, "Lighting Controls for Synthetic Images", SIGGRAPH 1983): zero
// outside the cone cos(angle to the axis) < cos_cone, cos^falloff inside it, with the real
// exponent from power.hpp so scalar and SIMD stay bit-identical.
//
// Lane invariants: the light is uniform (one Light broadcast to every lane; the branch on its kind
// is uniform, not per lane); p varies per lane. A shading point exactly at a point light's
// position gets direction (0, 0, 0) and radiance 0 (no NaN). Light::direction is the direction
// the light travels (for directional lights and the spot axis) and must be non-zero; it is
// normalised here once, in float, then broadcast. LightKind::headlight is a spot at the eye along
// the view direction (scene::compile fills it in) and is treated exactly like a spot.
#pragma once

#include "soa/materials.hpp"
#include "src/shading/power.hpp"

#include <limits>

namespace lanecast {

template <class V>
struct LightSample {
    Vec3<V> dir;       // unit vector from the shading point towards the light
    V distance;        // to the light; +Inf for directional lights
    Vec3<V> radiance;  // Light::color times the spot factor (0 outside a spot's cone)
};

template <class V>
inline LightSample<V> sample_light(const Light& light, const Vec3<V>& p) noexcept {
    using S = simd::scalar_t<V>;
    const Vec3<V> color(V(S(light.color.x)), V(S(light.color.y)), V(S(light.color.z)));
    // One named result (NRVO): with a braced return per kind GCC assembled the 7-register struct
    // through the stack in 64-bit pieces, a third of BM_phong_one_light's SIMD time.
    LightSample<V> s;
    if (light.kind == LightKind::directional) {
        const Vec3<float> axis_f = normalize(light.direction);
        s.dir = Vec3<V>(V(S(-axis_f.x)), V(S(-axis_f.y)), V(S(-axis_f.z)));
        s.distance = V(std::numeric_limits<S>::infinity());
        s.radiance = color;
        return s;
    }

    const Vec3<V> pos(V(S(light.position.x)), V(S(light.position.y)), V(S(light.position.z)));
    const Vec3<V> to_light = pos - p;
    s.distance = length(to_light);
    const simd::mask_t<V> apart = s.distance > V(S(0));
    // Lanes at the light itself: inv = 0 gives dir (0,0,0) and, below, radiance 0.
    const V inv = simd::select(apart, V(S(1)) / simd::select(apart, s.distance, V(S(1))), V(S(0)));
    s.dir = to_light * inv;

    V factor = V(S(1));
    if (light.kind != LightKind::point) {
        // Spot and headlight: cos of the angle between the axis and the light-to-point direction.
        const Vec3<float> axis_f = normalize(light.direction);
        const Vec3<V> axis(V(S(axis_f.x)), V(S(axis_f.y)), V(S(axis_f.z)));
        const V cos_axis = -dot(s.dir, axis);
        const simd::mask_t<V> in_cone = cos_axis >= V(S(light.cos_cone));
        const V c = simd::min(simd::max(cos_axis, V(S(0))), V(S(1)));  // power's domain [0, 1]
        factor = simd::select(in_cone, power(c, V(S(light.falloff))), V(S(0)));
    }
    const Vec3<V> zero(V(S(0)), V(S(0)), V(S(0)));
    s.radiance = lanecast::select(apart, color * factor, zero);
    return s;
}

}  // namespace lanecast
