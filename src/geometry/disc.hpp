// SPDX-License-Identifier: Apache-2.0
// src/geometry/disc.hpp — ray/disc intersection (POV-Ray's disc), written once over the lane type V.
//
// A ray/plane intersection followed by a radius test (Haines, "Essential Ray Tracing
// Algorithms", in Glassner (ed.), An Introduction to Ray Tracing, 1989): with unit normal n and
// centre c, t = n.(c - o) / (n.d), p = o + t d, and the ray hits where hole^2 <= |p - c|^2 <=
// radius^2. Both sides of the disc are hit (the geometry has one normal; shading lights both
// sides, as for planes). As in plane.hpp, a ray parallel to the disc (n.d = 0) or with a
// non-finite direction gets t = NaN and never hits; every comparison is written so that NaN
// fails it. No lane reads data of another: SIMD and scalar float agree bit for bit.
#pragma once

#include "soa/bounds.hpp"
#include "soa/disc.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"

#include <limits>

namespace lanecast {

// t of the disc's plane along the ray (NaN where n.d is not finite), and whether the point at t
// lies in the ring hole^2 <= |p - c|^2 <= radius^2.
template <class V>
struct DiscCandidate {
    V t;
    simd::mask_t<V> inside;
};
template <class V>
inline DiscCandidate<V> disc_candidate(const RayPacket<V>& ray, const Vec3<V>& center, const Vec3<V>& normal,
                                       const V& radius2, const V& hole2) noexcept {
    using S = simd::scalar_t<V>;
    const V denom = dot(normal, ray.dir);
    const V t0 = dot(normal, center - ray.org) / denom;
    const V t = simd::select(simd::is_finite(denom), t0, V(std::numeric_limits<S>::quiet_NaN()));
    const Vec3<V> q = ray.org + ray.dir * t - center;
    const V d2 = dot(q, q);
    return {t, (d2 <= radius2) && (d2 >= hole2)};
}

template <class V>
inline void intersect_disc(const RayPacket<V>& ray, const Vec3<V>& center, const Vec3<V>& normal, const V& radius2,
                           const V& hole2, const simd::index_t<V>& prim, std::int32_t kind, HitPacket<V>& hit) noexcept {
    const DiscCandidate<V> c = disc_candidate(ray, center, normal, radius2, hole2);
    const simd::mask_t<V> accept = c.inside && simd::is_finite(c.t) && (c.t >= ray.t_min) && closer_than(hit, c.t, prim, kind);
    blend_hit_if_any(hit, accept, c.t, V(0), V(0), prim, kind);
}

template <class V>
inline simd::mask_t<V> occluded_disc(const RayPacket<V>& ray, const Vec3<V>& center, const Vec3<V>& normal,
                                     const V& radius2, const V& hole2) noexcept {
    const DiscCandidate<V> c = disc_candidate(ray, center, normal, radius2, hole2);
    return c.inside && simd::is_finite(c.t) && (c.t >= ray.t_min) && (c.t <= ray.t_max);
}

struct DiscKind {
    using Table = DiscSoA;
    static constexpr const char* name = "disc";
    static constexpr bool bounded = true;

    template <class V>
    static Vec3<V> center_at(const Table& s, std::size_t i) noexcept {
        return {column_broadcast<V>(s.center_x, i), column_broadcast<V>(s.center_y, i), column_broadcast<V>(s.center_z, i)};
    }
    template <class V>
    static Vec3<V> normal_at(const Table& s, std::size_t i) noexcept {
        return {column_broadcast<V>(s.normal_x, i), column_broadcast<V>(s.normal_y, i), column_broadcast<V>(s.normal_z, i)};
    }
    template <class V>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        intersect_disc(ray, center_at<V>(s, i), normal_at<V>(s, i), column_broadcast<V>(s.radius2, i), column_broadcast<V>(s.hole2, i),
                       simd::index_of<V>(static_cast<std::int32_t>(i)), kind, hit);
    }
    template <class V>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return occluded_disc(ray, center_at<V>(s, i), normal_at<V>(s, i), column_broadcast<V>(s.radius2, i),
                             column_broadcast<V>(s.hole2, i));
    }
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>&, const V&, const V&) noexcept {
        return {simd::gather<V>(s.normal_x.data(), prim), simd::gather<V>(s.normal_y.data(), prim),
                simd::gather<V>(s.normal_z.data(), prim)};
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept { return stored_bounds(s, i); }
};

}  // namespace lanecast
