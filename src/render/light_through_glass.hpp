// SPDX-License-Identifier: Apache-2.0
// src/render/light_through_glass.hpp — shadow rays through transparent surfaces: the light a
// blocked shadow ray still delivers, surface by surface (Effect::transmitted_shadows).
//
// The shadow model is POV-Ray's for filter and transmit (its shadow rays through transparency):
// walking the segment from the shading point to the light, every surface met multiplies the
// light by its material's transmitted colour (transmit + filter * color, MaterialSoA), a surface
// of an opaque material (kt = 0) stops it, and a segment that ends on a back face (it ran inside
// that solid) is multiplied by exp(-absorption * length) (Beer-Lambert). Directions are not bent
// at the surfaces: light focused by refraction (caustics) is not simulated, so a glass sphere's
// shadow is a uniformly dimmed disc, not a bright spot.
//
// The walk is a loop of closest-hit traces over the rays still walking, compacted in ray order
// between passes (so packets stay full and the result does not depend on the backend):
//  * pass k traces [t_min_k, t_max]; t_min_{k+1} = t_k + tau_k, tau_k = rel (max|p| + max|o| + t_k)
//    the same scale-relative distance as every spawn offset (src/render/spawn.hpp). Surfaces
//    closer than tau_k behind the one just crossed are the same interface: two faces that touch
//    (a glass box on a glass box, a box's face on a plane) count once, whichever of the two the
//    rounding of their t puts first, so coincident faces give the same light in every pixel;
//  * a ray whose light's largest component falls below the scene's min_weight, or that is
//    still walking after kMaxShadowCrossings passes, counts as blocked (0).
// Only rays the occlusion pass found blocked walk: unblocked ones keep the light whole, at the
// cost of one any-hit trace, as in a scene without glass.
#pragma once

#include "src/render/streams.hpp"
#include "src/render/surface.hpp"
#include "src/render/trace.hpp"
#include "src/shading/power.hpp"

#include <cstddef>
#include <cstdint>

namespace lanecast::integrator {

inline constexpr int kMaxShadowCrossings = 32;
// 1/e in float: exp(-x) = power(1/e, x) keeps scalar and SIMD bit-identical (power.hpp); its
// rounding (3e-8 relative) costs x * 3e-8 of relative error, below float resolution for x < 3.
inline constexpr float kInverseE = 0.36787944117144233f;
// exp(-200) is far below float's smallest normal: larger exponents are clamped to it.
inline constexpr float kMaxOpticalDepth = 200.0f;

// Beer-Lambert transmittance exp(-sigma * d) per channel, in [0, 1].
template <class V>
inline Vec3<V> beer_lambert(const Vec3<V>& sigma, const V& d) noexcept {
    const V inv_e(kInverseE), cap(kMaxOpticalDepth);
    const auto one = [&](const V& s) { return power(inv_e, simd::min(s * d, cap)); };
    return Vec3<V>(one(sigma.x), one(sigma.y), one(sigma.z));
}

template <class V>
inline Vec3<V> gather3(const AlignedVector<float>& x, const AlignedVector<float>& y, const AlignedVector<float>& z,
                       const simd::index_t<V>& i) noexcept {
    return {simd::gather<V>(x.data(), i), simd::gather<V>(y.data(), i), simd::gather<V>(z.data(), i)};
}

// light_* [i] = what shadow ray i lets through, for i < shadow.count: 1 where occluded[i] == 0,
// else the walk's product. Returns the rays traced by the walk (every pass counts its rays).
template <class V>
std::uint64_t light_through_glass(const CompiledScene& sc, const RaySoA& shadow,
                                  const AlignedVector<std::int32_t>& occluded, bool absorption, GlassWalk& g,
                                  AlignedVector<float>& light_r, AlignedVector<float>& light_g,
                                  AlignedVector<float>& light_b) {
    constexpr std::size_t w = simd::width_v<V>;
    const std::size_t n = shadow.count;
    size_columns(shadow.padded(), light_r, light_g, light_b);
    std::size_t m = 0;
    for (std::size_t i = 0; i < n; ++i) m += occluded[i] != 0 ? 1 : 0;
    g.rays.resize(m);
    const std::size_t gp = g.rays.padded();
    g.index.assign(gp, 0);
    g.light_r.assign(gp, 1.0f), g.light_g.assign(gp, 1.0f), g.light_b.assign(gp, 1.0f);
    g.entered.assign(gp, 0.0f);
    m = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const bool blocked = occluded[i] != 0;
        light_r[i] = light_g[i] = light_b[i] = blocked ? 0.0f : 1.0f;
        if (!blocked) continue;
        g.rays.set(m, {shadow.org_x[i], shadow.org_y[i], shadow.org_z[i]},
                   {shadow.dir_x[i], shadow.dir_y[i], shadow.dir_z[i]}, shadow.t_min[i], shadow.t_max[i]);
        g.entered[m] = shadow.t_min[i];
        g.index[m] = static_cast<std::int32_t>(i);
        ++m;
    }
    const MaterialSoA& mats = sc.materials;
    const V rel(sc.shadow_offset), floor(sc.min_weight);
    std::uint64_t traced = 0;
    for (int pass = 0; pass < kMaxShadowCrossings && m > 0; ++pass) {
        traced += m;
        g.hits.resize(m);
        trace_closest<V>(sc, g.rays, g.hits);
        const std::size_t np = simd::is_simd_v<V> ? padded_size(m) : m;
        for (std::size_t i = 0; i < np; i += w) {
            const RayPacket<V> ray = load_rays<V>(g.rays, i);
            const HitPacket<V> hit = load_hits<V>(g.hits, i);
            const simd::mask_t<V> met = hit_lanes(hit);
            if (simd::none(met)) continue;
            simd::mask_t<V> front;
            const SurfacePacket<V> surf = surface_at(sc.tables, ray, hit, &front);
            const V kt = simd::gather<V>(mats.transparency.data(), surf.material);
            const simd::mask_t<V> clear = met && (kt > V(0));
            Vec3<V> light = load3<V>(g.light_r, g.light_g, g.light_b, i);
            Vec3<V> through = gather3<V>(mats.transmit_r, mats.transmit_g, mats.transmit_b, surf.material);
            const V entered = simd::load<V>(&g.entered[i]);
            if (absorption) {
                const simd::mask_t<V> leaving = clear && simd::mask_not(front);
                const Vec3<V> sigma = gather3<V>(mats.absorb_r, mats.absorb_g, mats.absorb_b, surf.material);
                const Vec3<V> one(V(1), V(1), V(1));
                through = mul(through, select(leaving, beer_lambert(sigma, hit.t - entered), one));
            }
            light = select(clear, mul(light, through), select(met, Vec3<V>(V(0), V(0), V(0)), light));
            const V most = simd::max(light.x, simd::max(light.y, light.z));
            const simd::mask_t<V> faint = clear && (most < floor);
            light = select(faint, Vec3<V>(V(0), V(0), V(0)), light);
            store3(g.light_r, g.light_g, g.light_b, i, light);
            simd::store<V>(&g.entered[i], simd::select(clear, hit.t, entered));
            // Walking lanes go on past the interface; the others are done (t_min > t_max).
            const simd::mask_t<V> walking = clear && simd::mask_not(faint);
            const V tau = rel * (max_abs_component(surf.position) + max_abs_component(ray.org) + simd::abs(hit.t));
            simd::store<V>(&g.rays.t_min[i], simd::select(walking, hit.t + tau, V(1)));
            simd::store<V>(&g.rays.t_max[i], simd::select(walking, ray.t_max, simd::select(met, V(0), ray.t_max)));
        }
        // Finished rays hand their light back; walking ones move down, in order.
        std::size_t k = 0;
        for (std::size_t j = 0; j < m; ++j) {
            const auto i = static_cast<std::size_t>(g.index[j]);
            const bool walking = g.hits.is_hit(j) && g.rays.t_min[j] <= g.rays.t_max[j];
            if (!walking) {
                light_r[i] = g.light_r[j], light_g[i] = g.light_g[j], light_b[i] = g.light_b[j];
                continue;
            }
            g.rays.set(k, {g.rays.org_x[j], g.rays.org_y[j], g.rays.org_z[j]},
                       {g.rays.dir_x[j], g.rays.dir_y[j], g.rays.dir_z[j]}, g.rays.t_min[j], g.rays.t_max[j]);
            g.index[k] = g.index[j];
            g.light_r[k] = g.light_r[j], g.light_g[k] = g.light_g[j], g.light_b[k] = g.light_b[j];
            g.entered[k] = g.entered[j];
            ++k;
        }
        m = k;
        g.rays.count = m;
        size_columns(padded_size(m), g.rays.org_x, g.rays.org_y, g.rays.org_z, g.rays.dir_x, g.rays.dir_y,
                     g.rays.dir_z, g.rays.t_min, g.rays.t_max);
        for (std::size_t j = m; j < g.rays.padded(); ++j) g.rays.deactivate(j);
    }
    // Still walking after the last pass: blocked (light_* stays 0).
    return traced;
}

}  // namespace lanecast::integrator
