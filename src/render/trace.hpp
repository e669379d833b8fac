// src/render/trace.hpp — closest-hit and any-hit tracing of ray streams against a compiled scene.
//
// Stream level: a RaySoA in, a HitSoA (or an occlusion column) out, so the acceleration structure
// may pick its own traversal (packets for coherent rays, single rays for incoherent ones).
// V = simd::floatv is the SIMD backend; V = float is the scalar backend (one ray at a time, the
// same kernels): both give identical hits. The caller's thread only; no allocation.
#pragma once

#include "soa/rays.hpp"
#include "src/accel/traverse.hpp"
#include "src/scene/compiled_scene.hpp"

#include <cstdint>

namespace lanecast {

//
// With a BVH (scene.bvh, built by prepare_for_rendering), bounded kinds are found through it and
// unbounded kinds (planes) by brute force; without one, everything by brute force. `mode` picks
// the SIMD backend's BVH traversal (src/accel/traverse.hpp); the defaults were chosen by
// measurement on WORKLOADS.md's W1-W4 (bench/bench_embree.cpp, one thread): 8-ray packets, for
// primary rays (W1 25.3 vs 6.4 Mrays/s single-ray, W4 16.6 vs 8.3) and for shadow rays of a tile
// (W1 18.8 vs 4.7, W4 10.2 vs 4.4). The scalar backend always runs one ray at a time; every mode
// returns identical hits.
inline constexpr Traversal kClosestTraversal = Traversal::packet;
inline constexpr Traversal kOccludedTraversal = Traversal::packet;

template <class V>
void trace_closest(const CompiledScene& scene, const RaySoA& rays, HitSoA& hits,
                   Traversal mode = kClosestTraversal) noexcept;

// occluded[i] = 1 where ray i is blocked in [t_min, t_max], else 0 (inactive rays: 0).
template <class V>
void trace_occluded(const CompiledScene& scene, const RaySoA& rays, AlignedVector<std::int32_t>& occluded,
                    Traversal mode = kOccludedTraversal) noexcept;

extern template void trace_closest<float>(const CompiledScene&, const RaySoA&, HitSoA&, Traversal) noexcept;
extern template void trace_closest<simd::floatv>(const CompiledScene&, const RaySoA&, HitSoA&, Traversal) noexcept;
extern template void trace_occluded<float>(const CompiledScene&, const RaySoA&, AlignedVector<std::int32_t>&,
                                           Traversal) noexcept;
extern template void trace_occluded<simd::floatv>(const CompiledScene&, const RaySoA&,
                                                  AlignedVector<std::int32_t>&, Traversal) noexcept;

}  // namespace lanecast
