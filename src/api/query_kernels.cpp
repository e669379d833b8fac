// SPDX-License-Identifier: Apache-2.0
// src/api/query_kernels.cpp — this target's QueryKernels (query_kernels.hpp): the public queries'
// stream loops (query_streams.hpp) at simd::render_floatv, 8 lanes in lanecast::avx2 and 16 in
// lanecast::avx512. A per-target source (CMakeLists.txt).
#include "src/api/query_kernels.hpp"

#include "src/api/query_streams.hpp"
#include "src/platform/target.hpp"

namespace lanecast::LANECAST_TARGET {

namespace {

using V = simd::render_floatv;

void intersect(const SceneData& data, const RayView& rays, const HitView& hits) noexcept {
    query_streams::intersect_stream<V>(data, rays, hits);
}

void occluded(const SceneData& data, const RayView& rays, const OcclusionView& out) noexcept {
    query_streams::occluded_stream<V>(data, rays, out);
}

}  // namespace

const QueryKernels& query_kernels() noexcept {
    static constexpr QueryKernels kernels{platform::Isa::LANECAST_TARGET, &intersect, &occluded};
    return kernels;
}

}  // namespace lanecast::LANECAST_TARGET
