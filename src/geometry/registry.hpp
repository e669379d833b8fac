// SPDX-License-Identifier: Apache-2.0
// src/geometry/registry.hpp — the list of primitive kinds (PrimitiveKinds) and its compile-time iteration.
//
// A kind is a struct with a `Table` (its SoA table in soa/primitives.hpp), a `name`, `bounded`,
// and static kernels intersect<V>/occluded<V>/normal<V> (and bounds() when bounded): the
// PrimitiveKind concept of src/geometry/kind.hpp, asserted for every kind listed. The scene
// holds one table per kind (PrimitiveTables); the tracing loops and the BVH iterate over this
// list at compile time. The list is the pinned kinds below and then the kinds the shape
// bindings emit (src/shapes/shape_list.hpp).
#pragma once

#include "src/geometry/kind.hpp"
#include "src/geometry/kind_list.hpp"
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
#include "src/shapes/shape_list.hpp"

#include <cstdint>
#include <tuple>
#include <type_traits>

namespace lanecast {

// Kind ids are positions in this list; they are stored in HitSoA::kind and in statistics, and the
// tracing loops visit kinds in id order, which settles hits at exactly equal t. The kinds below
// keep their ids; a kind that a shape binding emits (src/shapes/binding.hpp, `Primitives`) and
// that is not among them is appended, in shape-list order (src/shapes/shape_list.hpp), so a new
// kind registers with its shape and nothing here changes.
using PinnedKinds = KindList<SphereKind, PlaneKind, TriangleKind, QuadricKind, ClippedQuadricKind, TorusKind,
                             EllipsoidKind, PolygonKind, PrismKind, LatheKind, SlabClippedQuadricKind, CsgKind,
                             BlobKind>;
using PrimitiveKinds = kind_union<PinnedKinds, scene::ShapeList::Primitives>;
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
