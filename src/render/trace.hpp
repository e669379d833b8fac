// src/render/trace.hpp — closest-hit and any-hit tracing of ray streams against a compiled scene.
//
// Stream level: a RaySoA in, a HitSoA (or an occlusion column) out, so the acceleration structure
// may pick its own traversal (packets for coherent rays, single rays for incoherent ones).
// V = simd::floatv is the SIMD backend; V = float is the scalar backend (one ray at a time, the
// same kernels): both give identical hits. The caller's thread only; no allocation.
#pragma once

#include "soa/rays.hpp"
#include "src/scene/compiled_scene.hpp"

#include <cstdint>

namespace lanecast {

template <class V>
void trace_closest(const CompiledScene& scene, const RaySoA& rays, HitSoA& hits) noexcept;

// occluded[i] = 1 where ray i is blocked in [t_min, t_max], else 0 (inactive rays: 0).
template <class V>
void trace_occluded(const CompiledScene& scene, const RaySoA& rays, AlignedVector<std::int32_t>& occluded) noexcept;

extern template void trace_closest<float>(const CompiledScene&, const RaySoA&, HitSoA&) noexcept;
extern template void trace_closest<simd::floatv>(const CompiledScene&, const RaySoA&, HitSoA&) noexcept;
extern template void trace_occluded<float>(const CompiledScene&, const RaySoA&, AlignedVector<std::int32_t>&) noexcept;
extern template void trace_occluded<simd::floatv>(const CompiledScene&, const RaySoA&,
                                                  AlignedVector<std::int32_t>&) noexcept;

}  // namespace lanecast
