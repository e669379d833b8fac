// SPDX-License-Identifier: Apache-2.0
// src/shapes/binding.hpp — the contract of a shape binding: one scene-format shape, end to end.
//
// A binding (src/shapes/<shape>.hpp, registered in src/shapes/shape_list.hpp) is a struct that
// holds, for one Description type:
//   using Description = XDesc;            its plain description struct (values as written)
//   using Primitives = KindList<...>;     the primitive kinds its compile step emits
//   static constexpr std::string_view format_name;   the "type" validate() names it by
//   static std::vector<ObjectType<XDesc>> object_types();   scene-format types read into XDesc:
//                                         name, accepted keys, parser (<shape>_format.cpp)
//   static void check(const Checker&, const std::string& path, const XDesc&);   the loader's
//                                         value checks, for Descriptions built in code
//   static void compile(const ObjectDesc&, const XDesc&, RowSink&);   rows of its kinds
// and optionally
//   static void reserve(const ObjectDesc&, const XDesc&, RowSink&);   a pass before compile
//                                         that sizes tables written in place (triangles)
//   static CsgNode csg_node(const XDesc&, const Affine3& object_to_world);   as a CSG child
//   static void estimate(const XDesc&, PrimitiveEstimate&);   its share of the compiled scene's
//                                         memory estimate (src/scene/budget.cpp); without it, one
//                                         primitive that is not a triangle.
// A binding's header declares the kinds it names and includes a kernel header only where its
// description needs a type from it (QuadricShape, BlobComponent) or the kind is not one of the
// pinned kinds registry.hpp includes (a new kind registers through its binding alone), so the
// scene description sees no kernel it does not use. The parsers live in the JSON component (lanecast_scene_json) and the rest in the core, so the
// core never links JsonCpp. The shape list makes the Shape variant of description.hpp, the
// loader's type table, validate()'s and compile()'s dispatch and (with the kinds whose ids are
// pinned) PrimitiveKinds from these members.
#pragma once

#include "soa/vec3.hpp"
#include "src/geometry/kind_list.hpp"

#include <concepts>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace lanecast {
struct Affine3;    // soa/transform.hpp
struct CsgNode;    // src/geometry/csg.hpp
}  // namespace lanecast

namespace lanecast::scene {

using Vec3d = Vec3<double>;

class Fields;        // src/scene/json_walker.hpp: a JSON object whose keys have been checked
struct Node;         // src/scene/json_walker.hpp: a JSON value and where it was written
class Checker;       // src/scene/checker.hpp: validate()'s value checks
class RowSink;       // src/shapes/row_sink.hpp: the rows compile() collects per primitive kind
struct ObjectDesc;   // src/scene/description.hpp

// One scene-format "type" value a binding reads. `keys` are the object's own keys in the order
// messages list them; the loader accepts "type" and "material" before them and "transform"
// after. As a CSG child (src/shapes/csg.hpp) the object accepts `child_keys` instead, when not
// empty (a child has no material, and may lack keys the object has).
template <class Desc>
struct ObjectType {
    ObjectType(std::string_view type_name, std::vector<std::string_view> own_keys, Desc (*parser)(const Fields&),
               std::vector<std::string_view> own_child_keys = std::vector<std::string_view>())
        : name(type_name), keys(std::move(own_keys)), parse(parser), child_keys(std::move(own_child_keys)) {}

    std::string_view name;
    std::vector<std::string_view> keys;
    Desc (*parse)(const Fields&);
    std::vector<std::string_view> child_keys;
};

template <class B>
concept ShapeBinding = requires(const Checker& c, const std::string& path, const typename B::Description& desc,
                                const ObjectDesc& o, RowSink& sink) {
    typename B::Description;
    typename B::Primitives;
    { B::format_name } -> std::convertible_to<std::string_view>;
    { B::object_types() } -> std::same_as<std::vector<ObjectType<typename B::Description>>>;
    B::check(c, path, desc);
    B::compile(o, desc, sink);
};

// How many rows an object adds to the compiled scene, for the memory budget: triangles (with
// their shading normals or not) cost what the triangle table and BVH take per row, any other
// primitive a flat allowance (src/scene/budget.cpp).
struct PrimitiveEstimate {
    double triangles = 0, others = 0;
    bool shading_normals = false;
};

template <class B>
concept has_estimate = requires(const typename B::Description& desc, PrimitiveEstimate& e) { B::estimate(desc, e); };

template <class B>
concept has_reserve_pass = requires(const ObjectDesc& o, const typename B::Description& desc, RowSink& sink) {
    B::reserve(o, desc, sink);
};

template <class B>
concept csg_child_binding = requires(const typename B::Description& desc, const Affine3& m) {
    { B::csg_node(desc, m) } -> std::same_as<CsgNode>;
};

}  // namespace lanecast::scene
