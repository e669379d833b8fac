// SPDX-License-Identifier: Apache-2.0
// src/render/trace_stream.hpp — the stream tracers' loops, over any ray source and hit sink.
//
// trace_closest / trace_occluded (src/render/trace.hpp) run these on a RaySoA; the public
// queries (src/api/query.cpp) run them on the caller's own columns, so a caller's stream is
// traced in place. What must stay true:
//  * the packets the kernels see come only from source.load(i), and a source must give, for a
//    given ray, exactly the packet a RaySoA holding that ray would (inactive and padding lanes
//    the empty segment of soa/rays.hpp): then every source's hits are the RaySoA's, bit for bit;
//  * the loops, traversal choice and accuracy dispatch are the ones trace.cpp always ran: the
//    kernels' arithmetic is not touched here;
//  * no allocation, no exception: sources and sinks must be noexcept too.
//
// A Source has `std::size_t lanes() const` (rays to run, a multiple of the lane width for SIMD
// V: padding lanes included) and `RayPacket<V> load(std::size_t i) const` (lanes [i, i + width)).
// A closest-hit Sink is called as sink(i, ray, hit) once per packet, in order; an occlusion Sink
// as sink(i, bits), bit l set where lane l is blocked.
#pragma once

#include "src/accel/brute_force.hpp"
#include "src/accel/bvh.hpp"
#include "src/accel/traverse.hpp"
#include "src/accel/traverse_tile.hpp"
#include "src/scene/compiled_scene.hpp"

#include <algorithm>
#include <cstddef>

namespace lanecast::stream {

template <class V, class Source, class Sink, class Acc>
void closest(const CompiledScene& scene, const Source& rays, Sink& sink, Traversal mode, const Acc& acc) noexcept {
    constexpr std::size_t w = simd::width_v<V>;
    const std::size_t n = rays.lanes();
    if constexpr (simd::is_simd_v<V>) {
        if (mode == Traversal::tile && scene.bvh) {
            // Groups of up to kTilePackets consecutive packets (one 8x8 tile of the renderer).
            RayPacket<V> ray[kTilePackets];
            HitPacket<V> hit[kTilePackets];
            for (std::size_t i = 0; i < n; i += w * kTilePackets) {
                const int count = static_cast<int>(std::min<std::size_t>(kTilePackets, (n - i) / w));
                for (int p = 0; p < count; ++p) {
                    ray[p] = rays.load(i + std::size_t(p) * w);
                    hit[p] = no_hit(ray[p]);
                    closest_brute_force(scene.tables, ray[p], hit[p], kUnboundedKinds, acc);
                }
                intersect_tile(*scene.bvh, scene.tables, ray, hit, count, acc);
                for (int p = 0; p < count; ++p) sink(i + std::size_t(p) * w, ray[p], hit[p]);
            }
            return;
        }
    }
    for (std::size_t i = 0; i < n; i += w) {
        const RayPacket<V> ray = rays.load(i);
        HitPacket<V> hit = no_hit(ray);
        if (scene.bvh) {
            closest_brute_force(scene.tables, ray, hit, kUnboundedKinds, acc);
            intersect_bvh(*scene.bvh, scene.tables, ray, hit, mode, acc);
        } else {
            closest_brute_force(scene.tables, ray, hit, kAllKinds, acc);
        }
        sink(i, ray, hit);
    }
}

template <class V, class Source, class Sink, class Acc>
void occluded(const CompiledScene& scene, const Source& rays, Sink& sink, Traversal mode, const Acc& acc) noexcept {
    constexpr std::size_t w = simd::width_v<V>;
    const std::size_t n = rays.lanes();
    if constexpr (simd::is_simd_v<V>) {
        if (mode == Traversal::tile && scene.bvh) {
            RayPacket<V> ray[kTilePackets];
            simd::mask_t<V> open[kTilePackets], blocked[kTilePackets], bvh_blocked[kTilePackets];
            for (std::size_t i = 0; i < n; i += w * kTilePackets) {
                const int count = static_cast<int>(std::min<std::size_t>(kTilePackets, (n - i) / w));
                for (int p = 0; p < count; ++p) {
                    ray[p] = rays.load(i + std::size_t(p) * w);
                    const simd::mask_t<V> active = active_lanes(ray[p]);
                    blocked[p] = simd::any(active)
                                     ? occluded_brute_force(scene.tables, ray[p], active, kUnboundedKinds, acc)
                                     : simd::mask_of<V>(false);
                    open[p] = active && simd::mask_not(blocked[p]);
                }
                occluded_tile(*scene.bvh, scene.tables, ray, open, bvh_blocked, count, acc);
                for (int p = 0; p < count; ++p) sink(i + std::size_t(p) * w, simd::bits(blocked[p] || bvh_blocked[p]));
            }
            return;
        }
    }
    for (std::size_t i = 0; i < n; i += w) {
        const RayPacket<V> ray = rays.load(i);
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
        sink(i, simd::bits(blocked));
    }
}

// Accuracy dispatch (src/geometry/accuracy.hpp), once per stream, on scene.accuracy: with every
// kernel knob at its default the DefaultAccuracy instantiation (the kernels fixed at compile
// time, exactly as without knobs); otherwise the RuntimeAccuracy one, which picks each kind's
// kernel instantiation once per BVH leaf or brute-force table.
template <class V, class Source, class Sink>
void trace_closest(const CompiledScene& scene, const Source& rays, Sink& sink, Traversal mode) noexcept {
    if (scene.accuracy.kernels_default())
        closest<V>(scene, rays, sink, mode, DefaultAccuracy{});
    else
        closest<V>(scene, rays, sink, mode, RuntimeAccuracy{scene.accuracy});
}

template <class V, class Source, class Sink>
void trace_occluded(const CompiledScene& scene, const Source& rays, Sink& sink, Traversal mode) noexcept {
    if (scene.accuracy.kernels_default())
        occluded<V>(scene, rays, sink, mode, DefaultAccuracy{});
    else
        occluded<V>(scene, rays, sink, mode, RuntimeAccuracy{scene.accuracy});
}

}  // namespace lanecast::stream
