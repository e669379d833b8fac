// SPDX-License-Identifier: Apache-2.0
// src/render/render_kernels.cpp — this target's RenderKernels (render_kernels.hpp): the tile
// renderer, the stream tracers and `lanecast trace` at simd::render_floatv, the widest packet of
// the target (8 lanes in lanecast::avx2, 16 in lanecast::avx512). A per-target source
// (CMakeLists.txt).
#include "src/render/render_kernels.hpp"

#include "src/platform/target.hpp"
#include "src/render/render_dispatch.hpp"
#include "src/render/trace_workload_lanes.hpp"

namespace lanecast {
namespace LANECAST_TARGET {

namespace {

using V = simd::render_floatv;

void render_tile(const CompiledScene& scene, const RenderView& view, const Tile& tile, const PixelTarget& target,
                 TileScratch& scratch, RayCounts& rays) {
    integrator::render_tile_dispatch<V>(scene, view, tile, target, scratch, rays);
}

void trace_closest(const CompiledScene& scene, const RaySoA& rays, HitSoA& hits, Traversal mode) noexcept {
    lanecast::trace_closest<V>(scene, rays, hits, mode);
}

void trace_occluded(const CompiledScene& scene, const RaySoA& rays, AlignedVector<std::int32_t>& occluded,
                    Traversal mode) noexcept {
    lanecast::trace_occluded<V>(scene, rays, occluded, mode);
}

TraceResult trace_workload(const CompiledScene& scene, const TraceOptions& options) {
    return workload::trace_lanes<V>(scene, options);
}

}  // namespace

const RenderKernels& render_kernels() noexcept {
    static constexpr RenderKernels kernels{platform::Isa::LANECAST_TARGET, &render_tile, &trace_closest,
                                           &trace_occluded, &trace_workload};
    return kernels;
}

}  // namespace LANECAST_TARGET

}  // namespace lanecast
