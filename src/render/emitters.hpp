// SPDX-License-Identifier: Apache-2.0
// src/render/emitters.hpp — where rays meet a visible area light's glowing shape (rect or disc).
#pragma once

#include "soa/lights.hpp"
#include "soa/rays.hpp"
#include "soa/vec3.hpp"

#include <limits>

namespace lanecast::integrator {

// Distance along the ray to a visible emitter (rect or disc of a light), +Inf where missed.
// The emitter {position + a u + b v}: t from the plane, (a, b) from cross products with
// n = u x v (exact for any parallelogram, orthogonality not needed).
template <class V>
V emitter_distance(const Light& light, const RayPacket<V>& ray) noexcept {
    const Vec3<float> nf = cross(light.edge_u, light.edge_v);
    const float inv_nn = 1.0f / dot(nf, nf);
    const Vec3<V> n(V(nf.x), V(nf.y), V(nf.z));
    const Vec3<V> pos(V(light.position.x), V(light.position.y), V(light.position.z));
    const Vec3<V> eu(V(light.edge_u.x), V(light.edge_u.y), V(light.edge_u.z));
    const Vec3<V> ev(V(light.edge_v.x), V(light.edge_v.y), V(light.edge_v.z));
    const V denom = dot(ray.dir, n);
    const simd::mask_t<V> crosses = denom != V(0);
    const V t = dot(pos - ray.org, n) / simd::select(crosses, denom, V(1));
    const Vec3<V> rel = point_at(ray.org, ray.dir, t) - pos;
    const V a = dot(cross(rel, ev), n) * V(inv_nn);
    const V b = dot(cross(eu, rel), n) * V(inv_nn);
    const simd::mask_t<V> inside = light.shape == LightType::disc
                                       ? (a * a + b * b <= V(1))
                                       : (simd::abs(a) <= V(1)) && (simd::abs(b) <= V(1));
    const simd::mask_t<V> valid = crosses && inside && (t >= ray.t_min) && (t <= ray.t_max);
    return simd::select(valid, t, V(std::numeric_limits<float>::infinity()));
}

}  // namespace lanecast::integrator
