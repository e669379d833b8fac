// SPDX-License-Identifier: Apache-2.0
// src/render/trace_workload.hpp — `lanecast trace`: the benchmark mode, rays only, no shading.
//
// Casts the camera's primary rays (closest hit: t, primitive, geometric normal), or one shadow ray
// per primary hit toward the scene's first light (any hit), exactly as docs/workloads.md defines them:
//   P = float(org + t dir) in double, toL = L - P, dir = float(toL / |toL|),
//   t in [eps, float(|toL|)], eps = float(1e-4 * |bounds diagonal|).
// The timed region matches how Embree was timed there: per 8x8 tile, filling the ray SoA from the
// precomputed float directions, tracing, and storing t, primitive and normal (or the occlusion
// flag) per pixel. Checksums are summed afterwards in pixel order.
#pragma once

#include "src/render/render_tile.hpp"

#include <cstdint>
#include <vector>

namespace lanecast {

enum class TraceRays { primary, shadow };

struct TraceOptions {
    Backend backend = Backend::simd;
    TraceRays rays = TraceRays::primary;
    int threads = 1;
    int repeat = 5;
};

struct TraceResult {
    std::uint64_t rays = 0;          // rays traced per repetition
    std::uint64_t hits = 0;          // primary hits
    double sum_t = 0;                // sum of primary hit t, double, pixel order
    std::uint64_t sum_prim = 0;      // sum of primary hit primitive indices
    std::uint64_t occluded = 0;      // shadow rays blocked (shadow mode)
    float shadow_eps = 0;            // the shadow rays' t_min (shadow mode)
    std::vector<double> seconds;     // each repetition's traced time
    double median_seconds() const;
};

// Throws std::invalid_argument for a shadow trace of a scene without a point-like light.
TraceResult trace_workload(const CompiledScene& scene, const TraceOptions& options);

}  // namespace lanecast
