// SPDX-License-Identifier: Apache-2.0
// src/geometry/registry.hpp — the list of primitive kinds: the one place a new kind registers.
//
// A kind is a struct with a `Table` (its SoA table in soa/primitives.hpp), a `name`, `bounded`,
// and static kernels intersect<V>/occluded<V>/normal<V> (and bounds() when bounded): the
// PrimitiveKind concept of src/geometry/kind.hpp, asserted for every kind listed. The scene
// holds one table per kind (PrimitiveTables); the tracing loops and the BVH iterate over this
// list at compile time, so adding a kind here is all the rest of the code needs.
#pragma once

#include "src/geometry/kind.hpp"
#include "src/geometry/blob.hpp"
#include "src/geometry/csg.hpp"
#include "src/geometry/lathe.hpp"
#include "src/geometry/plane.hpp"
#include "src/geometry/polygon.hpp"
#include "src/geometry/prism.hpp"
#include "src/geometry/quadric.hpp"
#include "src/geometry/sphere.hpp"
#include "src/geometry/torus.hpp"
#include "src/geometry/triangle.hpp"

#include <cstdint>
#include <tuple>
#include <type_traits>

namespace lanecast {

// A list of primitive kinds; every kind in it must hold the Kind contract (src/geometry/kind.hpp),
// checked here so a missing member is reported at the registration.
template <class... Kinds>
struct KindList {
    static_assert((kind_contract_holds<Kinds>() && ...), "a registered primitive kind breaks the Kind contract");
    static constexpr std::size_t size = sizeof...(Kinds);
    using Tables = std::tuple<typename Kinds::Table...>;
};

// Kind ids are positions in this list; they are stored in HitSoA::kind. Append new kinds at the
// end so existing ids (and statistics) stay stable.
using PrimitiveKinds =
    KindList<SphereKind, PlaneKind, TriangleKind, QuadricKind, ClippedQuadricKind, TorusKind, ClosedQuadricKind, PolygonKind,
             PrismKind, LatheKind, SlabClippedQuadricKind, CsgKind, BlobKind>;
using PrimitiveTables = PrimitiveKinds::Tables;

namespace detail {
template <class Kind, class List>
struct kind_index;
template <class Kind, class... Rest>
struct kind_index<Kind, KindList<Kind, Rest...>> : std::integral_constant<std::int32_t, 0> {};
template <class Kind, class First, class... Rest>
struct kind_index<Kind, KindList<First, Rest...>>
    : std::integral_constant<std::int32_t, 1 + kind_index<Kind, KindList<Rest...>>::value> {};
}  // namespace detail

template <class Kind>
inline constexpr std::int32_t kind_id = detail::kind_index<Kind, PrimitiveKinds>::value;

template <class Kind>
inline const typename Kind::Table& table_of(const PrimitiveTables& t) noexcept {
    return std::get<kind_id<Kind>>(t);
}
template <class Kind>
inline typename Kind::Table& table_of(PrimitiveTables& t) noexcept {
    return std::get<kind_id<Kind>>(t);
}

// Call f(Kind{}, table) for every registered kind, in id order.
template <class F, class Tables>
inline void for_each_kind(Tables& tables, F&& f) {
    [&]<class... Kinds>(KindList<Kinds...>) {
        (f(Kinds{}, std::get<kind_id<Kinds>>(tables)), ...);
    }(PrimitiveKinds{});
}

}  // namespace lanecast
