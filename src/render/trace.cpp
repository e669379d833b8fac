// SPDX-License-Identifier: Apache-2.0
// src/render/trace.cpp — the stream tracers, instantiated for the scalar and the SIMD backend.
//
// The loops and the accuracy dispatch are src/render/trace_stream.hpp's, here over a RaySoA
// source and a HitSoA (or occlusion column) sink.
#include "src/render/trace.hpp"

#include "src/render/trace_stream.hpp"

namespace lanecast {

namespace {

// A RaySoA as a stream source: its padded columns, loaded aligned.
template <class V>
struct SoASource {
    const RaySoA& rays;
    std::size_t lanes() const noexcept { return simd::is_simd_v<V> ? rays.padded() : rays.count; }
    RayPacket<V> load(std::size_t i) const noexcept { return load_rays<V>(rays, i); }
};

template <class V>
struct SoAHits {
    HitSoA& hits;
    void operator()(std::size_t i, const RayPacket<V>&, const HitPacket<V>& hit) noexcept { store_hits<V>(hits, i, hit); }
};

template <class V>
struct SoAFlags {
    AlignedVector<std::int32_t>& occluded;
    void operator()(std::size_t i, unsigned bits) noexcept {
        for (std::size_t lane = 0; lane < simd::width_v<V>; ++lane)
            occluded[i + lane] = static_cast<std::int32_t>((bits >> lane) & 1u);
    }
};

}  // namespace

template <class V>
void trace_closest(const CompiledScene& scene, const RaySoA& rays, HitSoA& hits, Traversal mode) noexcept {
    SoAHits<V> sink{hits};
    stream::trace_closest<V>(scene, SoASource<V>{rays}, sink, mode);
}

template <class V>
void trace_occluded(const CompiledScene& scene, const RaySoA& rays, AlignedVector<std::int32_t>& occluded,
                    Traversal mode) noexcept {
    SoAFlags<V> sink{occluded};
    stream::trace_occluded<V>(scene, SoASource<V>{rays}, sink, mode);
}

// A per-target source (CMakeLists.txt): the baseline copy instantiates the scalar backend and the
// 8-lane packet, the avx512 copy the 16-lane one (the tile renderer's packet there).
#if LANECAST_HAS_LANES16
template void trace_closest<simd::floatv16>(const CompiledScene&, const RaySoA&, HitSoA&, Traversal) noexcept;
template void trace_occluded<simd::floatv16>(const CompiledScene&, const RaySoA&, AlignedVector<std::int32_t>&,
                                             Traversal) noexcept;
#else
template void trace_closest<float>(const CompiledScene&, const RaySoA&, HitSoA&, Traversal) noexcept;
template void trace_closest<simd::floatv>(const CompiledScene&, const RaySoA&, HitSoA&, Traversal) noexcept;
template void trace_occluded<float>(const CompiledScene&, const RaySoA&, AlignedVector<std::int32_t>&,
                                    Traversal) noexcept;
template void trace_occluded<simd::floatv>(const CompiledScene&, const RaySoA&, AlignedVector<std::int32_t>&,
                                           Traversal) noexcept;
#endif

}  // namespace lanecast
