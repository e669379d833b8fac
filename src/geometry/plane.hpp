// SPDX-License-Identifier: Apache-2.0
// src/geometry/plane.hpp — ray/infinite-plane intersection, written once over the lane type V.
//
// Plane {p : n.p = offset} with unit n. t = (offset - n.o) / (n.d). Rays parallel to the plane
// (n.d = 0) give +-Inf or NaN for t, which the inclusive range test rejects (NaN compares false,
// Inf exceeds any finite t_max; an infinite t_max is excluded explicitly), and so is every ray
// whose direction is not finite. Planes are unbounded:
// they stay outside the BVH and are tested against every ray.
#pragma once

#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"

#include <limits>

namespace lanecast {

// NaN where n.d is not finite (an infinite or NaN direction): such a ray never hits, although
// (offset - n.o) / Inf would be a plausible-looking +-0.
template <class V>
inline V plane_distance(const RayPacket<V>& ray, const Vec3<V>& normal, const V& offset) noexcept {
    using S = simd::scalar_t<V>;
    const V denom = dot(normal, ray.dir);
    const V t = (offset - dot(normal, ray.org)) / denom;
    return simd::select(simd::is_finite(denom), t, V(std::numeric_limits<S>::quiet_NaN()));
}

template <class V>
inline void intersect_plane(const RayPacket<V>& ray, const Vec3<V>& normal, const V& offset,
                            const simd::index_t<V>& prim, std::int32_t kind, HitPacket<V>& hit) noexcept {
    const V t = plane_distance(ray, normal, offset);
    const simd::mask_t<V> accept = simd::is_finite(t) && (t >= ray.t_min) && closer_than(hit, t, prim, kind);
    blend_hit_if_any(hit, accept, t, V(0), V(0), prim, kind);
}

template <class V>
inline simd::mask_t<V> occluded_plane(const RayPacket<V>& ray, const Vec3<V>& normal, const V& offset) noexcept {
    const V t = plane_distance(ray, normal, offset);
    return simd::is_finite(t) && (t >= ray.t_min) && (t <= ray.t_max);
}

struct PlaneKind {
    using Table = PlaneSoA;
    static constexpr const char* name = "plane";
    static constexpr bool bounded = false;

    template <class V>
    static Vec3<V> normal_at(const Table& s, std::size_t i) noexcept {
        return {column_broadcast<V>(s.normal_x, i), column_broadcast<V>(s.normal_y, i), column_broadcast<V>(s.normal_z, i)};
    }
    template <class V>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        intersect_plane(ray, normal_at<V>(s, i), column_broadcast<V>(s.offset, i),
                        simd::index_of<V>(static_cast<std::int32_t>(i)), kind, hit);
    }
    template <class V>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return occluded_plane(ray, normal_at<V>(s, i), column_broadcast<V>(s.offset, i));
    }
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>&, const V&, const V&) noexcept {
        return {simd::gather<V>(s.normal_x.data(), prim), simd::gather<V>(s.normal_y.data(), prim),
                simd::gather<V>(s.normal_z.data(), prim)};
    }
};

}  // namespace lanecast
