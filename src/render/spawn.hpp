// src/render/spawn.hpp — origins of secondary (shadow) rays, offset off the surface.
//
// A hit point p = o + t d carries a rounding error of about u (|o| + t |d|) per coordinate
// (u = 2^-24), and the kernels' t adds a few u t more. Moving the origin along the face-forward
// normal by rel * (max|p_i| + max|o_i| + t) — a distance relative to those magnitudes, not a
// fixed epsilon — clears that error at every scale (rel = 1e-5 is about 170 u), while contact
// shadows of geometry farther than that distance stay. (Wächter & Binder, "A Fast and Robust
// Method for Avoiding Self-Intersection", Ray Tracing Gems ch. 6, motivates the scale-relative
// offset; this is the simpler magnitude-proportional form, with no integer ULP arithmetic.)
#pragma once

#include "soa/vec3.hpp"

namespace lanecast {

template <class V>
inline Vec3<V> offset_origin(const Vec3<V>& p, const Vec3<V>& n, const Vec3<V>& ray_org, const V& t,
                             const V& rel) noexcept {
    const V scale = max_abs_component(p) + max_abs_component(ray_org) + simd::abs(t);
    return p + n * (rel * scale);
}

}  // namespace lanecast
