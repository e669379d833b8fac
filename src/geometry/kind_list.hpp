// SPDX-License-Identifier: Apache-2.0
// src/geometry/kind_list.hpp — KindList, a compile-time list of primitive kinds, and its union.
//
// Every kind listed must hold the Kind contract (src/geometry/kind.hpp); the check runs when the
// list is first used, so a kind missing a member is reported at its registration. Naming a
// KindList of kinds (a shape binding's `Primitives`, src/shapes/binding.hpp) checks nothing
// until then, so it may name kinds whose kernel headers it has not seen.
#pragma once

#include "src/geometry/kind.hpp"

#include <cstddef>
#include <tuple>
#include <type_traits>

namespace lanecast {

template <class... Kinds>
struct KindList {
    static_assert((kind_contract_holds<Kinds>() && ...), "a registered primitive kind breaks the Kind contract");
    static constexpr std::size_t size = sizeof...(Kinds);
    using Tables = std::tuple<typename Kinds::Table...>;
};

namespace detail {
template <class Kind, class... Kinds>
inline constexpr bool kind_listed = (std::is_same_v<Kind, Kinds> || ...);

// Appends the kinds of the lists that follow to the first, each once, in order of first
// appearance (pattern matching only: no KindList is instantiated here).
template <class Out, class... Lists>
struct kind_union_of;
template <class... Out>
struct kind_union_of<KindList<Out...>> {
    using type = KindList<Out...>;
};
template <class... Out, class... Rest>
struct kind_union_of<KindList<Out...>, KindList<>, Rest...> : kind_union_of<KindList<Out...>, Rest...> {};
template <class... Out, class First, class... More, class... Rest>
struct kind_union_of<KindList<Out...>, KindList<First, More...>, Rest...>
    : kind_union_of<std::conditional_t<kind_listed<First, Out...>, KindList<Out...>, KindList<Out..., First>>,
                    KindList<More...>, Rest...> {};
}  // namespace detail

// The kinds of Lists..., each once, in order of first appearance.
template <class... Lists>
using kind_union = typename detail::kind_union_of<KindList<>, Lists...>::type;

}  // namespace lanecast
