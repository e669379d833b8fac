// SPDX-License-Identifier: Apache-2.0
// src/shapes/shape_list.hpp — the one list of shape bindings (src/shapes/binding.hpp).
//
// Adding a shape: its binding header here and its name in ShapeList (docs/adding-a-shape.md).
// Order matters twice: it is the order of the Shape variant's alternatives and of the loader's
// "known: ..." list of object types, and kinds a binding emits that are not yet registered get
// the next kind ids in this order (src/geometry/registry.hpp).
#pragma once

#include "src/shapes/binding.hpp"
#include "src/shapes/blob.hpp"
#include "src/shapes/box.hpp"
#include "src/shapes/cone.hpp"
#include "src/shapes/csg.hpp"
#include "src/shapes/cylinder.hpp"
#include "src/shapes/disc.hpp"
#include "src/shapes/heightfield.hpp"
#include "src/shapes/lathe.hpp"
#include "src/shapes/mesh.hpp"
#include "src/shapes/patch.hpp"
#include "src/shapes/plane.hpp"
#include "src/shapes/poly.hpp"
#include "src/shapes/polygon.hpp"
#include "src/shapes/prism.hpp"
#include "src/shapes/quadric.hpp"
#include "src/shapes/sor.hpp"
#include "src/shapes/sphere.hpp"
#include "src/shapes/sphere_sweep.hpp"
#include "src/shapes/torus.hpp"
#include "src/shapes/triangle.hpp"

#include <cstddef>
#include <type_traits>
#include <variant>

namespace lanecast::scene {

template <class... Bindings>
struct ShapeTypes {
    static_assert((ShapeBinding<Bindings> && ...), "a registered shape binding breaks the binding contract (binding.hpp)");
    static constexpr std::size_t size = sizeof...(Bindings);
    using Variant = std::variant<typename Bindings::Description...>;
    using Primitives = kind_union<typename Bindings::Primitives...>;

    // f(std::type_identity<Binding>{}) for every binding, in list order.
    template <class F>
    static void for_each(F&& f) {
        (f(std::type_identity<Bindings>{}), ...);
    }
};

// One binding a line, comma first, so that a shape registers with one line here (and its include).
// clang-format off
using ShapeList = ShapeTypes<
      SphereBinding
    , PlaneBinding
    , TriangleBinding
    , MeshBinding
    , QuadricBinding
    , TorusBinding
    , PolygonBinding
    , PrismBinding
    , LatheBinding
    , BoxBinding
    , CsgBinding
    , BlobBinding
    , DiscBinding
    , PolyBinding
    , PatchBinding
    , CylinderBinding
    , ConeBinding
    , HeightFieldBinding
    , SorBinding
    , SphereSweepBinding
    >;
// clang-format on

namespace detail {
template <class Desc, class... Bindings>
struct binding_of_desc;
template <class Desc, class First, class... Rest>
struct binding_of_desc<Desc, ShapeTypes<First, Rest...>>
    : std::conditional_t<std::is_same_v<Desc, typename First::Description>, std::type_identity<First>,
                         binding_of_desc<Desc, ShapeTypes<Rest...>>> {};
}  // namespace detail

// The binding whose Description is Desc.
template <class Desc>
using binding_of = typename detail::binding_of_desc<Desc, ShapeList>::type;

}  // namespace lanecast::scene
