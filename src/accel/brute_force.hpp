// src/accel/brute_force.hpp — every ray packet against every primitive of every kind.
//
// The reference the BVH is tested against, and the path for unbounded kinds (planes), which no
// bounding volume can hold. Rays are varying, each primitive is uniform (broadcast). With the total
// hit order of closer_than(), the result does not depend on the order primitives are visited in.
#pragma once

#include "src/geometry/registry.hpp"

namespace lanecast {

// Closest hit of a packet against all primitives of the kinds selected by Filter (a predicate on
// the kind type: e.g. only the unbounded ones), narrowing `hit`.
template <class V, class Filter>
inline void closest_brute_force(const PrimitiveTables& tables, const RayPacket<V>& ray, HitPacket<V>& hit,
                                Filter filter) noexcept {
    for_each_kind(tables, [&](auto kind, const auto& table) {
        using Kind = decltype(kind);
        if (!filter(kind)) return;
        for (std::size_t i = 0; i < table.count; ++i) Kind::intersect(table, i, kind_id<Kind>, ray, hit);
    });
}

// Any hit: returns the lanes (among `active`) whose segment is blocked. Stops as soon as every
// active lane is blocked.
template <class V, class Filter>
inline simd::mask_t<V> occluded_brute_force(const PrimitiveTables& tables, const RayPacket<V>& ray,
                                            simd::mask_t<V> active, Filter filter) noexcept {
    simd::mask_t<V> blocked = simd::mask_of<V>(false);
    for_each_kind(tables, [&](auto kind, const auto& table) {
        using Kind = decltype(kind);
        if (!filter(kind)) return;
        for (std::size_t i = 0; i < table.count; ++i) {
            if (simd::none(active && !blocked)) return;
            blocked = blocked || (active && Kind::occluded(table, i, ray));
        }
    });
    return blocked;
}

inline constexpr auto kAllKinds = [](auto) { return true; };
inline constexpr auto kUnboundedKinds = [](auto kind) { return !decltype(kind)::bounded; };

}  // namespace lanecast
