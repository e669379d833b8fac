// SPDX-License-Identifier: Apache-2.0
// src/accel/brute_force.hpp — every ray packet against every primitive of every kind.
//
// The reference the BVH is tested against, and the path for unbounded kinds (planes), which no
// bounding volume can hold. Rays are varying, each primitive is uniform (broadcast). With the total
// hit order of closer_than(), the result does not depend on the order primitives are visited in.
// `acc` (last, default DefaultAccuracy{}) picks each kind's kernel instantiation once per table
// (src/accel/accuracy_dispatch.hpp).
#pragma once

#include "src/accel/accuracy_dispatch.hpp"
#include "src/accel/exclusion.hpp"
#include "src/geometry/registry.hpp"

namespace lanecast {

// Closest hit of a packet against all primitives of the kinds selected by Filter (a predicate on
// the kind type: e.g. only the unbounded ones), narrowing `hit`.
template <class V, class Filter, class Acc = DefaultAccuracy>
inline void closest_brute_force(const PrimitiveTables& tables, const RayPacket<V>& ray, HitPacket<V>& hit,
                                Filter filter, const Acc& acc = {}) noexcept {
    for_each_kind(tables, [&](auto kind, const auto& table) {
        using Kind = decltype(kind);
        if (!filter(kind) || table.count == 0) return;
        with_kernel_policy<Kind>(acc, [&](auto policy) {
            using P = decltype(policy);
            for (std::size_t i = 0; i < table.count; ++i) kind_intersect<Kind, P>(table, i, kind_id<Kind>, ray, hit);
        });
    });
}

// Any hit: returns the lanes (among `active`) whose segment is blocked. Stops as soon as every
// active lane is blocked.
template <class V, class Filter, class Acc = DefaultAccuracy>
inline simd::mask_t<V> occluded_brute_force(const PrimitiveTables& tables, const RayPacket<V>& ray,
                                            simd::mask_t<V> active, Filter filter, const Acc& acc = {}) noexcept {
    simd::mask_t<V> blocked = simd::mask_of<V>(false);
    for_each_kind(tables, [&](auto kind, const auto& table) {
        using Kind = decltype(kind);
        if (!filter(kind) || table.count == 0) return;
        with_kernel_policy<Kind>(acc, [&](auto policy) {
            using P = decltype(policy);
            for (std::size_t i = 0; i < table.count; ++i) {
                if (simd::none(active && simd::mask_not(blocked))) return;
                blocked = blocked || (active && kind_occluded<Kind, P>(table, i, ray));
            }
        });
    });
    return blocked;
}

// closest_brute_force over one scalar ray that skips one primitive (intersect_single's `ex`).
template <class Filter, class Acc, class Ex>
inline void closest_brute_force_excluding(const PrimitiveTables& tables, const RayPacket<float>& ray,
                                          HitPacket<float>& hit, Filter filter, const Acc& acc, const Ex& ex) noexcept {
    for_each_kind(tables, [&](auto kind, const auto& table) {
        using Kind = decltype(kind);
        if (!filter(kind) || table.count == 0) return;
        with_kernel_policy<Kind>(acc, [&](auto policy) {
            using P = decltype(policy);
            for (std::size_t i = 0; i < table.count; ++i)
                detail::excluding(ex, hit, [&] { kind_intersect<Kind, P>(table, i, kind_id<Kind>, ray, hit); });
        });
    });
}

inline constexpr auto kAllKinds = [](auto) { return true; };
inline constexpr auto kUnboundedKinds = [](auto kind) { return !decltype(kind)::bounded; };

}  // namespace lanecast
