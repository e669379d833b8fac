// SPDX-License-Identifier: Apache-2.0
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
#include "src/geometry/accuracy.hpp"

namespace lanecast {

template <class V>
inline Vec3<V> offset_origin(const Vec3<V>& p, const Vec3<V>& n, const Vec3<V>& ray_org, const V& t,
                             const V& rel) noexcept {
    const V scale = max_abs_component(p) + max_abs_component(ray_org) + simd::abs(t);
    return p + n * (rel * scale);
}

// The shadow-ray origin of the accuracy knob `offset` (src/geometry/accuracy.hpp): `relative` is
// offset_origin() above; `fixed` moves p by the constant kFixedShadowEpsilon along n, the classic
// scene-scale epsilon (POV-Ray's DEPTH_TOLERANCE), which re-hits its own surface once ulp(|p|)
// exceeds it (acne at |p| ~ 1e3 and beyond) and skips real contact shadows of gaps below it
// (tests/hard/test_hard_offset.cpp shows both). The branch is uniform: one per packet.
inline constexpr float kFixedShadowEpsilon = 1.0e-4f;

template <class V>
inline Vec3<V> offset_origin(OffsetMethod method, const Vec3<V>& p, const Vec3<V>& n, const Vec3<V>& ray_org,
                             const V& t, const V& rel) noexcept {
    if (method == OffsetMethod::fixed) return p + n * V(kFixedShadowEpsilon);
    return offset_origin(p, n, ray_org, t, rel);
}

}  // namespace lanecast
