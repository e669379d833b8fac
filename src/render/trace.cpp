// src/render/trace.cpp — the stream tracers, instantiated for the scalar and the SIMD backend.
#include "src/render/trace.hpp"

#include "src/accel/brute_force.hpp"
#include "src/accel/bvh.hpp"

namespace lanecast {

template <class V>
void trace_closest(const CompiledScene& scene, const RaySoA& rays, HitSoA& hits, Traversal mode) noexcept {
    constexpr std::size_t w = simd::width_v<V>;
    const std::size_t n = simd::is_simd_v<V> ? rays.padded() : rays.count;
    for (std::size_t i = 0; i < n; i += w) {
        const RayPacket<V> ray = load_rays<V>(rays, i);
        HitPacket<V> hit = no_hit(ray);
        if (scene.bvh) {
            closest_brute_force(scene.tables, ray, hit, kUnboundedKinds);
            intersect_bvh(*scene.bvh, scene.tables, ray, hit, mode);
        } else {
            closest_brute_force(scene.tables, ray, hit, kAllKinds);
        }
        store_hits<V>(hits, i, hit);
    }
}

template <class V>
void trace_occluded(const CompiledScene& scene, const RaySoA& rays, AlignedVector<std::int32_t>& occluded,
                    Traversal mode) noexcept {
    constexpr std::size_t w = simd::width_v<V>;
    const std::size_t n = simd::is_simd_v<V> ? rays.padded() : rays.count;
    for (std::size_t i = 0; i < n; i += w) {
        const RayPacket<V> ray = load_rays<V>(rays, i);
        const simd::mask_t<V> active = active_lanes(ray);
        simd::mask_t<V> blocked = simd::mask_of<V>(false);
        if (simd::any(active)) {
            if (scene.bvh) {
                blocked = occluded_brute_force(scene.tables, ray, active, kUnboundedKinds);
                const simd::mask_t<V> open = active && !blocked;
                if (simd::any(open)) blocked = blocked || occluded_bvh(*scene.bvh, scene.tables, ray, open, mode);
            } else {
                blocked = occluded_brute_force(scene.tables, ray, active, kAllKinds);
            }
        }
        const unsigned bits = simd::bits(blocked);
        for (std::size_t lane = 0; lane < w; ++lane) occluded[i + lane] = static_cast<std::int32_t>((bits >> lane) & 1u);
    }
}

template void trace_closest<float>(const CompiledScene&, const RaySoA&, HitSoA&, Traversal) noexcept;
template void trace_closest<simd::floatv>(const CompiledScene&, const RaySoA&, HitSoA&, Traversal) noexcept;
template void trace_occluded<float>(const CompiledScene&, const RaySoA&, AlignedVector<std::int32_t>&,
                                    Traversal) noexcept;
template void trace_occluded<simd::floatv>(const CompiledScene&, const RaySoA&, AlignedVector<std::int32_t>&,
                                           Traversal) noexcept;

}  // namespace lanecast
