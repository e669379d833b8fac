// SPDX-License-Identifier: Apache-2.0
// src/accel/accuracy_dispatch.hpp — from a run-time AccuracyConfig to a kernel's compile-time policy.
//
// with_kernel_policy<Kind>(acc, f) calls f(P{}) with the policy tag P the kernels of Kind must be
// instantiated with:
//  * acc a static policy tag (DefaultAccuracy, Accuracy<...>): P is that tag, no run-time work;
//  * acc a RuntimeAccuracy: P is built from the config's values of the knobs Kind declares
//    relevant (Kind::accuracy_knobs, a mask of kKnob* bits; kinds without it have none), the other
//    knobs at their defaults. The branch is a chain of compares on values that are constant for
//    the frame; callers put it around a whole leaf or a whole table, never per primitive.
// kind_intersect / kind_occluded call Kind's kernels with P when Kind has knobs, and the plain
// kernels otherwise, so kinds that know nothing of accuracy knobs need no change.
#pragma once

#include "soa/rays.hpp"
#include "src/geometry/accuracy.hpp"

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace lanecast {

template <class Kind>
constexpr unsigned knobs_of() noexcept {
    if constexpr (requires { Kind::accuracy_knobs; }) {
        return Kind::accuracy_knobs;
    } else {
        return 0u;
    }
}

namespace detail {

// g(integral_constant<E, v>) for the run-time value v when Relevant, else for Default.
template <class E, bool Relevant, E Default, class G>
inline void choose_knob(E v, G&& g) {
    if constexpr (!Relevant) {
        (void)v;
        g(std::integral_constant<E, Default>{});
    } else {
        [&]<int... I>(std::integer_sequence<int, I...>) {
            (void)((v == static_cast<E>(I) ? (g(std::integral_constant<E, static_cast<E>(I)>{}), true) : false) ||
                   ...);
        }(std::make_integer_sequence<int, kKnobValues<E>>{});
    }
}

}  // namespace detail

template <class Kind, class P, class F>
inline void with_kernel_policy(const P&, F&& f) {
    f(P{});
}

template <class Kind, class F>
inline void with_kernel_policy(const RuntimeAccuracy& acc, F&& f) {
    using detail::choose_knob;
    constexpr unsigned k = knobs_of<Kind>();
    const AccuracyConfig& c = acc.config;
    choose_knob<SphereMethod, (k & kKnobSphere) != 0, DefaultAccuracy::sphere>(c.sphere, [&](auto s) {
        choose_knob<TriangleMethod, (k & kKnobTriangle) != 0, DefaultAccuracy::triangle>(c.triangle, [&](auto t) {
            choose_knob<DivisionMethod, (k & kKnobDivision) != 0, DefaultAccuracy::division>(c.division, [&](auto d) {
                choose_knob<QuadricMethod, (k & kKnobQuadric) != 0, DefaultAccuracy::quadric>(c.quadric, [&](auto q) {
                    choose_knob<TorusMethod, (k & kKnobTorus) != 0, DefaultAccuracy::torus>(c.torus, [&](auto r) {
                        f(Accuracy<decltype(s)::value, decltype(t)::value, decltype(d)::value, decltype(q)::value,
                                   decltype(r)::value>{});
                    });
                });
            });
        });
    });
}

template <class Kind, class P, class V>
inline void kind_intersect(const typename Kind::Table& table, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                           HitPacket<V>& hit) noexcept {
    if constexpr (knobs_of<Kind>() != 0) {
        Kind::template intersect<V, P>(table, i, kind, ray, hit);
    } else {
        Kind::intersect(table, i, kind, ray, hit);
    }
}

template <class Kind, class P, class V>
inline simd::mask_t<V> kind_occluded(const typename Kind::Table& table, std::size_t i,
                                     const RayPacket<V>& ray) noexcept {
    if constexpr (knobs_of<Kind>() != 0) {
        return Kind::template occluded<V, P>(table, i, ray);
    } else {
        return Kind::occluded(table, i, ray);
    }
}

}  // namespace lanecast
