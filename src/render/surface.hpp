// SPDX-License-Identifier: Apache-2.0
// src/render/surface.hpp — what shading needs at a hit: point, normals, material.
//
// Computed once per packet after tracing, from the HitPacket's (kind, prim, u, v): each kind's
// normal<V>() runs only if some lane hit that kind (a uniform branch), with the primitive index
// gathered per lane (lanes of other kinds use index 0 and u = v = 0, and are discarded by select).
#pragma once

#include "src/geometry/registry.hpp"

namespace lanecast {

template <class V>
struct SurfacePacket {
    Vec3<V> position;           // org + t dir
    Vec3<V> normal;             // unit geometric normal, facing the incoming ray
    simd::index_t<V> material;  // material index (0 in lanes without a hit)
};

// `front` (if given) receives the lanes whose ray meets the outside of its primitive (the
// geometric normal, before the face-forward flip, points against the ray). It is an out-parameter, not a field: the seven vectors
// of SurfacePacket stay in registers in the tracers' hot loops.
template <class V>
inline SurfacePacket<V> surface_at(const PrimitiveTables& tables, const RayPacket<V>& ray, const HitPacket<V>& hit,
                                   simd::mask_t<V>* front = nullptr) noexcept {
    SurfacePacket<V> s;
    s.position = point_at(ray.org, ray.dir, hit.t);
    Vec3<V> n(V(0), V(0), V(1));
    simd::index_t<V> material = simd::index_of<V>(0);
    for_each_kind(tables, [&](auto kind, const auto& table) {
        using Kind = decltype(kind);
        const simd::mask_t<V> of_kind = simd::to_float_mask(hit.kind == simd::index_of<V>(kind_id<Kind>));
        if (simd::none(of_kind)) return;
        // Lanes of other kinds get primitive 0 and u = v = 0: a kind may index by them (CSG's
        // leaf in u), and another kind's u, v are no index of its table.
        const simd::index_t<V> prim = simd::select(of_kind, hit.prim, simd::index_of<V>(0));
        const V u = simd::select(of_kind, hit.u, V(0)), v = simd::select(of_kind, hit.v, V(0));
        n = select(of_kind, Kind::normal(table, prim, s.position, u, v), n);
        // A kind whose primitives show more than one material (CSG: each child its own) says
        // which from the hit record; the others have one per primitive.
        if constexpr (requires { Kind::template material<V>(table, prim, u, v); })
            material = simd::select(of_kind, Kind::template material<V>(table, prim, u, v), material);
        else
            material = simd::select(of_kind, simd::gather_index<V>(table.material.data(), prim), material);
    });
    // Face forward: the normal on the side the ray came from.
    const simd::mask_t<V> back = dot(n, ray.dir) > V(0);
    s.normal = select(back, -n, n);
    s.material = material;
    if (front) *front = simd::mask_not(back);
    return s;
}

}  // namespace lanecast
