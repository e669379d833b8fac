// SPDX-License-Identifier: Apache-2.0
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
// With a BVH (scene.bvh, built by build_bvh_into), bounded kinds are found through it and
// unbounded kinds (planes) by brute force; without one, everything by brute force. `mode` picks
// the SIMD backend's BVH traversal (src/accel/traverse.hpp, traverse_tile.hpp); the defaults are
// tiles (up to 8 packets of 8 consecutive rays behind one frustum test) for primary and shadow
// rays, the fastest layout on W1-W4 (docs/performance.md, "Workloads W1-W4 with Embree"). Tiles whose rays are not coherent (mixed direction
// signs) run packet by packet. The scalar backend always runs one ray at a time; every mode
// returns identical hits.
inline constexpr Traversal kClosestTraversal = Traversal::tile;
inline constexpr Traversal kOccludedTraversal = Traversal::tile;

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
#if LANECAST_HAS_LANES16  // in the avx512 copy of the per-target sources (render_kernels.hpp)
extern template void trace_closest<simd::floatv16>(const CompiledScene&, const RaySoA&, HitSoA&, Traversal) noexcept;
extern template void trace_occluded<simd::floatv16>(const CompiledScene&, const RaySoA&,
                                                    AlignedVector<std::int32_t>&, Traversal) noexcept;
#endif

}  // namespace lanecast
