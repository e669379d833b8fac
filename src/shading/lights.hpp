// SPDX-License-Identifier: Apache-2.0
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
// normalised here once, in float, then broadcast. LightType::headlight is a spot at the eye along
// the view direction (scene::compile fills it in) and is treated exactly like a spot.
//
// Optional terms, each a uniform branch on the light (never taken for lights without them, so
// those keep their exact bits): a spot's soft edge (smoothstep in cos between cos_cone and
// cos_inner, multiplying the cos^falloff concentration), distance attenuation 1 / (c + l d + q d^2)
// (OpenGL's fixed-function lights), and sample_area_light() for one point of a rect or disc
// emitter, given per-lane offsets (a, b) of the sample in the emitter's frame: each of a light's
// N samples is a point light of Im / N (POV-Ray's area_light), so N -> 1 at the centre is the
// classic point-light approximation. An area spotlight (Light::area_cone) multiplies each
// sample's light by the spot factor of the direction from that sample point.
#pragma once

#include "soa/lights.hpp"
#include "soa/materials.hpp"
#include "src/shading/effects.hpp"
#include "src/shading/power.hpp"

#include <limits>

namespace lanecast {

template <class V>
struct LightSample {
    Vec3<V> dir;       // unit vector from the shading point towards the light
    V distance;        // to the light; +Inf for directional lights
    Vec3<V> radiance;  // Light::color times the spot factor (0 outside a spot's cone)
};

namespace detail {

// 1 / (c + l d + q d^2) applied to the radiance (only for attenuated lights; never with
// Attenuation = false, the instantiation for scenes without attenuation).
template <bool Attenuation, class V>
inline void attenuate(const Light& light, LightSample<V>& ls) noexcept {
    using S = simd::scalar_t<V>;
    if constexpr (!Attenuation || !effect_built(Effect::attenuation)) return;
    if (!light.attenuated) return;
    const V d = ls.distance;
    const V denom = (V(S(light.attenuation.x)) + V(S(light.attenuation.y)) * d) + V(S(light.attenuation.z)) * (d * d);
    const V f = V(S(1)) / denom;
    ls.radiance = ls.radiance * f;
}

// A spot's factor for the unit directions `dir` from shading points to the light: cos of the angle
// between the axis and the light-to-point direction, 0 outside the cone, cos^falloff inside, times
// the soft edge's smoothstep.
template <class V>
inline V spot_factor(const Light& light, const Vec3<V>& dir) noexcept {
    using S = simd::scalar_t<V>;
    const Vec3<float> axis_f = normalize(light.direction);
    const Vec3<V> axis(V(S(axis_f.x)), V(S(axis_f.y)), V(S(axis_f.z)));
    const V cos_axis = simd::neg(dot(dir, axis));
    const simd::mask_t<V> in_cone = cos_axis >= V(S(light.cos_cone));
    const V c = simd::min(simd::max(cos_axis, V(S(0))), V(S(1)));  // power's domain [0, 1]
    V factor = simd::select(in_cone, power(c, V(S(light.falloff))), V(S(0)));
    if (light.cos_inner > light.cos_cone) {  // soft edge: smoothstep from the cone to the inner cone
        const V e0 = (cos_axis - V(S(light.cos_cone))) / V(S(light.cos_inner - light.cos_cone));
        const V e = simd::min(simd::max(e0, V(S(0))), V(S(1)));
        factor = factor * ((e * e) * (V(S(3)) - V(S(2)) * e));
    }
    return factor;
}

}  // namespace detail

// Attenuation = false compiles distance attenuation out (callers whose plan has none).
template <class V, bool Attenuation = true>
inline LightSample<V> sample_light(const Light& light, const Vec3<V>& p) noexcept {
    using S = simd::scalar_t<V>;
    const Vec3<V> color(V(S(light.color.x)), V(S(light.color.y)), V(S(light.color.z)));
    // One named result (NRVO): with a braced return per kind GCC assembled the 7-register struct
    // through the stack in 64-bit pieces, a third of BM_phong_one_light's SIMD time.
    LightSample<V> s;
    if (light.type == LightType::directional) {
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

    const V factor = light.type != LightType::point ? detail::spot_factor(light, s.dir) : V(S(1));
    const Vec3<V> zero(V(S(0)), V(S(0)), V(S(0)));
    s.radiance = lanecast::select(apart, color * factor, zero);
    detail::attenuate<Attenuation>(light, s);
    return s;
}

// One sample point of an area light (rect or disc): position + a edge_u + b edge_v, with the
// per-lane offsets (a, b) chosen by the caller (stratified, seeded per pixel), radiance Im / N.
template <class V>
inline LightSample<V> sample_area_light(const Light& light, const Vec3<V>& p, const V& a, const V& b) noexcept {
    using S = simd::scalar_t<V>;
    const float share = 1.0f / static_cast<float>(light.samples);
    const Vec3<V> color(V(S(light.color.x * share)), V(S(light.color.y * share)), V(S(light.color.z * share)));
    const Vec3<V> pos(V(S(light.position.x)), V(S(light.position.y)), V(S(light.position.z)));
    const Vec3<V> eu(V(S(light.edge_u.x)), V(S(light.edge_u.y)), V(S(light.edge_u.z)));
    const Vec3<V> ev(V(S(light.edge_v.x)), V(S(light.edge_v.y)), V(S(light.edge_v.z)));
    const Vec3<V> q = (pos + eu * a) + ev * b;
    const Vec3<V> to_light = q - p;
    const V dist = length(to_light);
    const simd::mask_t<V> apart = dist > V(S(0));
    const V inv = simd::select(apart, V(S(1)) / simd::select(apart, dist, V(S(1))), V(S(0)));
    const Vec3<V> zero(V(S(0)), V(S(0)), V(S(0)));
    LightSample<V> ls{to_light * inv, dist, lanecast::select(apart, color, zero)};
    if (light.area_cone) ls.radiance = ls.radiance * detail::spot_factor(light, ls.dir);  // an area spotlight
    detail::attenuate<true>(light, ls);
    return ls;
}

}  // namespace lanecast
