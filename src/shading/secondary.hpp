// SPDX-License-Identifier: Apache-2.0
// src/shading/secondary.hpp — Whitted's secondary rays: mirror reflection and Snell refraction.
//
// Whitted, "An Improved Illumination Model for Shaded Display", CACM 23(6), 1980:
//   I = local + kr R + kt T,
// R the colour seen along the mirror direction, T along the refracted one. Directions follow
// Heckbert's vector form of Snell's law (also pbrt's Refract): with N the unit normal facing the
// incoming unit direction D, cos_i = -N.D and eta = n_incident / n_transmitted,
//   reflect: D + 2 cos_i N
//   refract: eta D + (eta cos_i - sqrt(k)) N,  k = 1 - eta^2 (1 - cos_i^2),
// and k < 0 is total internal reflection (the transmitted energy goes along the mirror ray).
// Only exactly rounded operations: every SIMD lane equals the scalar instantiation.
//
// Whether a refracted ray enters the medium (eta = 1 / ior) or leaves it (eta = ior) is the facing
// surface_at() reports (src/render/surface.hpp).
#pragma once

#include "src/geometry/registry.hpp"

namespace lanecast {

template <class V>
inline Vec3<V> reflect(const Vec3<V>& d, const Vec3<V>& n) noexcept {
    using S = simd::scalar_t<V>;
    const V cos_i = simd::neg(dot(n, d));
    return d + n * (V(S(2)) * cos_i);
}

template <class V>
struct Refraction {
    Vec3<V> dir;             // unit refracted direction; the mirror direction where total
    simd::mask_t<V> total;   // total internal reflection
};

// n faces d (n.d <= 0); eta = n_incident / n_transmitted > 0.
template <class V>
inline Refraction<V> refract(const Vec3<V>& d, const Vec3<V>& n, const V& eta) noexcept {
    using S = simd::scalar_t<V>;
    const V cos_i = simd::min(simd::neg(dot(n, d)), V(S(1)));
    const V sin2_i = simd::max(V(S(1)) - cos_i * cos_i, V(S(0)));
    const V k = V(S(1)) - (eta * eta) * sin2_i;
    const simd::mask_t<V> total = k < V(S(0));
    const V root = simd::sqrt(simd::max(k, V(S(0))));
    const Vec3<V> t = d * eta + n * (eta * cos_i - root);
    return {lanecast::select(total, reflect(d, n), normalize(t)), total};
}

}  // namespace lanecast
