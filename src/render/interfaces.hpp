// SPDX-License-Identifier: Apache-2.0
// src/render/interfaces.hpp — which surface a ray meets where two solids touch: the rule for
// coincident faces of transparent solids (a glass box standing on a floor, two glass blocks face
// to face, a ball resting in a glass cup).
//
// Where two surfaces lie in one place, the closest-hit order between them is decided by rounding
// (their kernels compute t differently), so a pixel-to-pixel coin toss picks the glass's exit face
// or the other surface: speckle. The rule here makes the choice geometric, for every ray that
// hits a transparent surface:
//  * the interface window of a hit at t is [t - tau, t + tau], tau = rel (max|p| + max|o| + t),
//    the scale-relative bound on the hit's rounding error that every spawn offset uses
//    (src/render/spawn.hpp); a surface inside it is at the same place;
//  * a ray that leaves a transparent solid (back face) and meets the front of another surface in
//    the window meets that surface: the floor under the glass, the face of the next block;
//  * a ray that enters a transparent solid and leaves another transparent solid in the window
//    passes from one medium straight into the next: its refraction uses ior_from = the ior of the
//    solid it leaves (ior_from / ior instead of 1 / ior), so light crosses the joint of two glasses
//    as it would, not as if through a film of air.
// The probe is a scalar closest-hit query over the window that skips the primitive the ray hit
// (src/accel/exclusion.hpp), so a surface at exactly the same t (an exact tie, which the total hit
// order would otherwise always settle the same way, whatever the geometry) is seen too.
// Cost: one short single-ray query per ray that hits glass; rays that hit opaque surfaces or
// nothing are not probed, and scenes without refraction never run this.
#pragma once

#include "src/accel/brute_force.hpp"
#include "src/accel/traverse.hpp"
#include "src/render/streams.hpp"
#include "src/render/surface.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace lanecast::integrator {

// The closest hit of `ray` among every primitive but `ex`, with the scene's accuracy knobs.
inline HitPacket<float> closest_other(const CompiledScene& sc, const RayPacket<float>& ray,
                                      const detail::ExcludedPrimitive& ex) noexcept {
    HitPacket<float> hit = no_hit(ray);
    const auto run = [&](const auto& acc) {
        if (sc.bvh) {
            intersect_single<float>(*sc.bvh, sc.tables, ray, hit, acc, ex);
            closest_brute_force_excluding(sc.tables, ray, hit, kUnboundedKinds, acc, ex);
        } else {
            closest_brute_force_excluding(sc.tables, ray, hit, kAllKinds, acc, ex);
        }
    };
    if (sc.accuracy.kernels_default())
        run(DefaultAccuracy{});
    else
        run(RuntimeAccuracy{sc.accuracy});
    return hit;
}

// Applies the rule to the hits of `st` (after trace_closest): hits are replaced where a ray meets
// the front of a surface at the joint, and ior_from[i] (1 = outside every solid) is what ray i's
// refraction at its hit starts from. Returns the probes traced.
template <class V>
std::uint64_t meet_interfaces(const CompiledScene& sc, RayStream& st, InterfaceProbe& probe,
                              AlignedVector<float>& ior_from) {
    constexpr std::size_t w = simd::width_v<V>;
    const std::size_t n = st.rays.count;
    const std::size_t np = simd::is_simd_v<V> ? st.rays.padded() : n;
    const MaterialSoA& mats = sc.materials;
    ior_from.assign(st.rays.padded(), 1.0f);
    probe.glass.assign(st.rays.padded(), 0);
    probe.leaving.assign(st.rays.padded(), 0);
    probe.window.resize(st.rays.padded());
    probe.material.resize(st.rays.padded());
    const V rel(sc.shadow_offset);
    std::size_t m = 0;
    for (std::size_t i = 0; i < np; i += w) {
        const RayPacket<V> ray = load_rays<V>(st.rays, i);
        const HitPacket<V> hit = load_hits<V>(st.hits, i);
        const simd::mask_t<V> met = hit_lanes(hit);
        if (simd::none(met)) continue;
        simd::mask_t<V> front;
        const SurfacePacket<V> surf = surface_at(sc.tables, ray, hit, &front);
        const simd::mask_t<V> glass = met && (simd::gather<V>(mats.transparency.data(), surf.material) > V(0));
        if (simd::none(glass)) continue;
        const V tau = rel * (max_abs_component(surf.position) + max_abs_component(ray.org) + simd::abs(hit.t));
        simd::store<V>(&probe.window[i], hit.t + tau);
        simd::store_index<V>(&probe.glass[i], simd::select(glass, simd::index_of<V>(1), simd::index_of<V>(0)));
        simd::store_index<V>(&probe.material[i], surf.material);
        simd::store_index<V>(&probe.leaving[i],
                             simd::select(glass && simd::mask_not(front), simd::index_of<V>(1), simd::index_of<V>(0)));
        m += static_cast<std::size_t>(simd::count(glass));
    }
    if (m == 0) return 0;
    // One scalar probe per ray that hit glass, in ray order (the same in every backend): the
    // closest other surface in [t, window], the one the ray hit excluded (so an exact tie is seen).
    HitSoA& h = st.hits;
    const float* org[3] = {st.rays.org_x.data(), st.rays.org_y.data(), st.rays.org_z.data()};
    const float* dir[3] = {st.rays.dir_x.data(), st.rays.dir_y.data(), st.rays.dir_z.data()};
    for (std::size_t i = 0; i < n; ++i) {
        if (probe.glass[i] == 0) continue;
        const float tau = probe.window[i] - h.t[i];
        const RayPacket<float> ray{{org[0][i], org[1][i], org[2][i]}, {dir[0][i], dir[1][i], dir[2][i]},
                                   std::max(st.rays.t_min[i], h.t[i] - tau), probe.window[i]};
        const HitPacket<float> other = closest_other(sc, ray, detail::ExcludedPrimitive{h.kind[i], h.prim[i]});
        if (!(other.kind != kMissKind)) continue;
        bool front = false;
        const SurfacePacket<float> surf = surface_at(sc.tables, ray, other, &front);
        const auto material = static_cast<std::size_t>(surf.material);
        if (probe.leaving[i] != 0 && front) {  // leave the glass into the surface at the joint
            ior_from[i] = mats.ior[static_cast<std::size_t>(probe.material[i])];
            h.t[i] = other.t, h.u[i] = other.u, h.v[i] = other.v, h.prim[i] = other.prim, h.kind[i] = other.kind;
        } else if (probe.leaving[i] == 0 && !front && mats.transparency[material] > 0) {
            ior_from[i] = mats.ior[material];  // enter this glass straight from that one
        }
    }
    return m;
}

}  // namespace lanecast::integrator
