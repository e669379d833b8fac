// SPDX-License-Identifier: Apache-2.0
// src/api/query_kernels.hpp — the public queries' SIMD entry points of one target (intersect and
// occluded over caller columns at the target's packet width), chosen per process as the render
// kernels are (src/render/render_kernels.hpp says how and why).
#pragma once

#include "lanecast/query.hpp"
#include "src/api/scene_data.hpp"
#include "src/platform/cpu.hpp"

namespace lanecast {

struct QueryKernels {
    platform::Isa isa;
    void (*intersect)(const SceneData&, const RayView&, const HitView&) noexcept;
    void (*occluded)(const SceneData&, const RayView&, const OcclusionView&) noexcept;
};

namespace avx2 {
const QueryKernels& query_kernels() noexcept;
}
namespace avx512 {
const QueryKernels& query_kernels() noexcept;  // only where platform::isa_compiled(Isa::avx512)
}

// The table of `isa` (avx512 or avx2).
const QueryKernels& query_kernels_for(platform::Isa isa) noexcept;
// The table of the process's instruction set, or nullptr where it is scalar.
inline const QueryKernels* simd_query_kernels() noexcept {
    const platform::Isa isa = platform::active_isa();
    return isa == platform::Isa::scalar ? nullptr : &query_kernels_for(isa);
}

}  // namespace lanecast
