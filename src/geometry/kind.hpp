// SPDX-License-Identifier: Apache-2.0
// src/geometry/kind.hpp — the primitive Kind contract as a C++20 concept.
//
// A primitive kind is what the tracing loops (src/render/, src/shading/), the BVH build and its
// leaf kernels (src/accel/) and the accuracy dispatch (src/accel/accuracy_dispatch.hpp) read through
// the kind list (src/geometry/registry.hpp): a `Table` with a `count` of rows, a `name`, a
// constexpr `bounded` flag, the kernels intersect/occluded/normal for every lane type, and, when
// bounded, `bounds(table, i)` for the BVH. Each requirement is its own named concept, and
// kind_contract_holds<K>() static_asserts them one by one, so a kind missing a member fails at
// its registration with that member named, not deep in the BVH build or a tracing loop.
#pragma once

#include "soa/bounds.hpp"
#include "soa/lanes.hpp"
#include "soa/rays.hpp"
#include "soa/vec3.hpp"

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace lanecast {

// `using Table = ...;` with `std::size_t count` rows (loops run to it; the BVH copies it).
template <class K>
concept has_table = requires { typename K::Table; } && requires(const typename K::Table& t) {
    { t.count } -> std::convertible_to<std::size_t>;
};

// `static constexpr const char* name`: statistics and the public API name the kind by it.
template <class K>
concept has_name = requires {
    { K::name } -> std::convertible_to<const char*>;
};

// `static constexpr bool bounded`: bounded kinds go into the BVH, unbounded ones are tested
// against every ray; it must be a constant expression (if constexpr branches on it).
template <class K>
concept has_bounded_flag = requires {
    { K::bounded } -> std::convertible_to<bool>;
    typename std::bool_constant<K::bounded>;
};

// `static void intersect(const Table&, std::size_t i, std::int32_t kind, const RayPacket<V>&,
// HitPacket<V>&) noexcept` for lane type V (template <class V>, more parameters defaulted).
template <class K, class V>
concept has_intersect = requires(const typename K::Table& t, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                                 HitPacket<V>& hit) {
    { K::intersect(t, i, kind, ray, hit) } noexcept;
};

// `static simd::mask_t<V> occluded(const Table&, std::size_t i, const RayPacket<V>&) noexcept`.
template <class K, class V>
concept has_occluded = requires(const typename K::Table& t, std::size_t i, const RayPacket<V>& ray) {
    { K::occluded(t, i, ray) } noexcept -> std::same_as<simd::mask_t<V>>;
};

// `static Vec3<V> normal(const Table&, const simd::index_t<V>& prim, const Vec3<V>& p, const V& u,
// const V& v) noexcept`: the unit normal at the hit point of each lane's primitive.
template <class K, class V>
concept has_normal = requires(const typename K::Table& t, const simd::index_t<V>& prim, const Vec3<V>& p, const V& u,
                              const V& v) {
    { K::normal(t, prim, p, u, v) } noexcept -> std::same_as<Vec3<V>>;
};

// A bounded kind's `static Bounds3f bounds(const Table&, std::size_t i) noexcept` (BVH build,
// scene bounds); an unbounded kind needs none.
template <class K>
concept has_bounds_when_bounded = !K::bounded || requires(const typename K::Table& t, std::size_t i) {
    { K::bounds(t, i) } noexcept -> std::same_as<Bounds3f>;
};

// The kernels for one lane type.
template <class K, class V>
concept has_kernels_for = has_intersect<K, V> && has_occluded<K, V> && has_normal<K, V>;

// The lane types every kind is checked for: the scalar oracle and the packet of this build.
template <class K>
concept has_kernels = has_kernels_for<K, float> && has_kernels_for<K, simd::floatv>;

template <class K>
concept PrimitiveKind = has_table<K> && has_name<K> && has_bounded_flag<K> && has_kernels<K> &&
                        has_bounds_when_bounded<K>;

// Checks the contract requirement by requirement, each with a message naming the member; the
// later checks are only instantiated when the earlier ones hold, so the first missing member is
// the one reported. Used by KindList (registry.hpp): a kind registers only if it holds.
template <class K>
consteval bool kind_contract_holds() {
    static_assert(has_table<K>, "primitive kind: needs `using Table = ...;` (its SoA table, with a `count` member)");
    if constexpr (has_table<K>) {
        static_assert(has_name<K>, "primitive kind: needs `static constexpr const char* name`");
        static_assert(has_bounded_flag<K>, "primitive kind: needs `static constexpr bool bounded`");
        if constexpr (has_name<K> && has_bounded_flag<K>) {
            static_assert(has_intersect<K, float> && has_intersect<K, simd::floatv>,
                          "primitive kind: needs `template <class V> static void intersect(const Table&, std::size_t, "
                          "std::int32_t kind, const RayPacket<V>&, HitPacket<V>&) noexcept`");
            static_assert(has_occluded<K, float> && has_occluded<K, simd::floatv>,
                          "primitive kind: needs `template <class V> static simd::mask_t<V> occluded(const Table&, "
                          "std::size_t, const RayPacket<V>&) noexcept`");
            static_assert(has_normal<K, float> && has_normal<K, simd::floatv>,
                          "primitive kind: needs `template <class V> static Vec3<V> normal(const Table&, const "
                          "simd::index_t<V>&, const Vec3<V>&, const V&, const V&) noexcept`");
            static_assert(has_bounds_when_bounded<K>,
                          "primitive kind: bounded = true needs `static Bounds3f bounds(const Table&, std::size_t) "
                          "noexcept` (the BVH build reads it)");
        }
    }
    return PrimitiveKind<K>;
}

}  // namespace lanecast
