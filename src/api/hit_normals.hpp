// SPDX-License-Identifier: Apache-2.0
// src/api/hit_normals.hpp — the geometric normal the public queries report at a hit.
//
// Unlike the renderer's surface_at (src/render/surface.hpp) the normal is not turned to face the
// ray, and triangles give their geometric normal normalize(cross(v1 - v0, v2 - v0)), never the
// interpolated shading normal. Lanes without a hit get 0. Each kind's normal<V>() runs only when
// some lane hit that kind. Shared by src/api/query.cpp and bench/bench_stream.cpp, so the
// benchmark's internal baseline computes exactly what the public call does.
#pragma once

#include "soa/rays.hpp"
#include "src/geometry/registry.hpp"

#include <cstddef>
#include <type_traits>

namespace lanecast {

template <class V>
inline Vec3<V> geometric_normals(const PrimitiveTables& tables, const RayPacket<V>& ray, const HitPacket<V>& hit) noexcept {
    Vec3<V> n(V(0), V(0), V(0));
    if (simd::none(hit_lanes(hit))) return n;
    const Vec3<V> p = point_at(ray.org, ray.dir, hit.t);
    for_each_kind(tables, [&](auto kind, const auto& table) {
        using Kind = decltype(kind);
        const simd::mask_t<V> of_kind = simd::to_float_mask(hit.kind == simd::index_of<V>(kind_id<Kind>));
        if (simd::none(of_kind)) return;
        const simd::index_t<V> prim = simd::select(of_kind, hit.prim, simd::index_of<V>(0));
        if constexpr (std::is_same_v<Kind, TriangleKind>) {
            const auto g = [&](const AlignedVector<float>& c) { return simd::gather<V>(c.data(), prim); };
            n = select(of_kind,
                       triangle_normal(Vec3<V>{g(table.v0_x), g(table.v0_y), g(table.v0_z)},
                                       Vec3<V>{g(table.v1_x), g(table.v1_y), g(table.v1_z)},
                                       Vec3<V>{g(table.v2_x), g(table.v2_y), g(table.v2_z)}),
                       n);
        } else {
            // Other kinds' lanes get u = v = 0 (surface.hpp: CSG indexes its leaves by u).
            const V u = simd::select(of_kind, hit.u, V(0)), v = simd::select(of_kind, hit.v, V(0));
            n = select(of_kind, Kind::normal(table, prim, p, u, v), n);
        }
    });
    return n;
}

// The normals of lanes [i, i + width) of a traced RaySoA and its HitSoA.
template <class V>
inline Vec3<V> geometric_normals(const PrimitiveTables& tables, const RaySoA& rays, const HitSoA& hits,
                                 std::size_t i) noexcept {
    return geometric_normals<V>(tables, load_rays<V>(rays, i), load_hits<V>(hits, i));
}

}  // namespace lanecast
