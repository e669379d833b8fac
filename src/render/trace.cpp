// SPDX-License-Identifier: Apache-2.0
// src/render/trace.cpp — the stream tracers, instantiated for the scalar and the SIMD backend.
//
// Accuracy dispatch (src/accuracy/policy.hpp): once per stream, on scene.accuracy. With every
// kernel knob at its default the tracers run the DefaultAccuracy instantiation (the kernels fixed
// at compile time, exactly as without knobs); otherwise the RuntimeAccuracy one, which picks each
// kind's kernel instantiation once per BVH leaf or brute-force table.
#include "src/render/trace.hpp"

#include <algorithm>

#include "src/accel/brute_force.hpp"
#include "src/accel/bvh.hpp"
#include "src/accel/traverse_tile.hpp"

namespace lanecast {

namespace {

template <class V, class Acc>
void closest_stream(const CompiledScene& scene, const RaySoA& rays, HitSoA& hits, Traversal mode,
                    const Acc& acc) noexcept {
    constexpr std::size_t w = simd::width_v<V>;
    const std::size_t n = simd::is_simd_v<V> ? rays.padded() : rays.count;
    if constexpr (simd::is_simd_v<V>) {
        if (mode == Traversal::tile && scene.bvh) {
            // Groups of up to kTilePackets consecutive packets (one 8x8 tile of the renderer).
            RayPacket<V> ray[kTilePackets];
            HitPacket<V> hit[kTilePackets];
            for (std::size_t i = 0; i < n; i += w * kTilePackets) {
                const int count = static_cast<int>(std::min<std::size_t>(kTilePackets, (n - i) / w));
                for (int p = 0; p < count; ++p) {
                    ray[p] = load_rays<V>(rays, i + std::size_t(p) * w);
                    hit[p] = no_hit(ray[p]);
                    closest_brute_force(scene.tables, ray[p], hit[p], kUnboundedKinds, acc);
                }
                intersect_tile(*scene.bvh, scene.tables, ray, hit, count, acc);
                for (int p = 0; p < count; ++p) store_hits<V>(hits, i + std::size_t(p) * w, hit[p]);
            }
            return;
        }
    }
    for (std::size_t i = 0; i < n; i += w) {
        const RayPacket<V> ray = load_rays<V>(rays, i);
        HitPacket<V> hit = no_hit(ray);
        if (scene.bvh) {
            closest_brute_force(scene.tables, ray, hit, kUnboundedKinds, acc);
            intersect_bvh(*scene.bvh, scene.tables, ray, hit, mode, acc);
        } else {
            closest_brute_force(scene.tables, ray, hit, kAllKinds, acc);
        }
        store_hits<V>(hits, i, hit);
    }
}

template <class V, class Acc>
void occluded_stream(const CompiledScene& scene, const RaySoA& rays, AlignedVector<std::int32_t>& occluded,
                     Traversal mode, const Acc& acc) noexcept {
    constexpr std::size_t w = simd::width_v<V>;
    const std::size_t n = simd::is_simd_v<V> ? rays.padded() : rays.count;
    if constexpr (simd::is_simd_v<V>) {
        if (mode == Traversal::tile && scene.bvh) {
            RayPacket<V> ray[kTilePackets];
            simd::mask_t<V> open[kTilePackets], blocked[kTilePackets], bvh_blocked[kTilePackets];
            for (std::size_t i = 0; i < n; i += w * kTilePackets) {
                const int count = static_cast<int>(std::min<std::size_t>(kTilePackets, (n - i) / w));
                for (int p = 0; p < count; ++p) {
                    ray[p] = load_rays<V>(rays, i + std::size_t(p) * w);
                    const simd::mask_t<V> active = active_lanes(ray[p]);
                    blocked[p] = simd::any(active)
                                     ? occluded_brute_force(scene.tables, ray[p], active, kUnboundedKinds, acc)
                                     : simd::mask_of<V>(false);
                    open[p] = active && simd::mask_not(blocked[p]);
                }
                occluded_tile(*scene.bvh, scene.tables, ray, open, bvh_blocked, count, acc);
                for (int p = 0; p < count; ++p) {
                    const unsigned bits = simd::bits(blocked[p] || bvh_blocked[p]);
                    for (std::size_t lane = 0; lane < w; ++lane) {
                        occluded[i + std::size_t(p) * w + lane] = static_cast<std::int32_t>((bits >> lane) & 1u);
                    }
                }
            }
            return;
        }
    }
    for (std::size_t i = 0; i < n; i += w) {
        const RayPacket<V> ray = load_rays<V>(rays, i);
        const simd::mask_t<V> active = active_lanes(ray);
        simd::mask_t<V> blocked = simd::mask_of<V>(false);
        if (simd::any(active)) {
            if (scene.bvh) {
                blocked = occluded_brute_force(scene.tables, ray, active, kUnboundedKinds, acc);
                const simd::mask_t<V> open = active && simd::mask_not(blocked);
                if (simd::any(open)) blocked = blocked || occluded_bvh(*scene.bvh, scene.tables, ray, open, mode, acc);
            } else {
                blocked = occluded_brute_force(scene.tables, ray, active, kAllKinds, acc);
            }
        }
        const unsigned bits = simd::bits(blocked);
        for (std::size_t lane = 0; lane < w; ++lane) occluded[i + lane] = static_cast<std::int32_t>((bits >> lane) & 1u);
    }
}

}  // namespace

template <class V>
void trace_closest(const CompiledScene& scene, const RaySoA& rays, HitSoA& hits, Traversal mode) noexcept {
    if (scene.accuracy.kernels_default())
        closest_stream<V>(scene, rays, hits, mode, DefaultAccuracy{});
    else
        closest_stream<V>(scene, rays, hits, mode, RuntimeAccuracy{scene.accuracy});
}

template <class V>
void trace_occluded(const CompiledScene& scene, const RaySoA& rays, AlignedVector<std::int32_t>& occluded,
                    Traversal mode) noexcept {
    if (scene.accuracy.kernels_default())
        occluded_stream<V>(scene, rays, occluded, mode, DefaultAccuracy{});
    else
        occluded_stream<V>(scene, rays, occluded, mode, RuntimeAccuracy{scene.accuracy});
}

template void trace_closest<float>(const CompiledScene&, const RaySoA&, HitSoA&, Traversal) noexcept;
template void trace_closest<simd::floatv>(const CompiledScene&, const RaySoA&, HitSoA&, Traversal) noexcept;
template void trace_occluded<float>(const CompiledScene&, const RaySoA&, AlignedVector<std::int32_t>&,
                                    Traversal) noexcept;
template void trace_occluded<simd::floatv>(const CompiledScene&, const RaySoA&, AlignedVector<std::int32_t>&,
                                           Traversal) noexcept;

}  // namespace lanecast
