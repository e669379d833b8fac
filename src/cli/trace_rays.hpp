// SPDX-License-Identifier: Apache-2.0
// src/cli/trace_rays.hpp — `lanecast trace` on the public API: docs/workloads.md's rays, timed.
//
// Casts the camera's primary rays (closest hit with t, object, primitive and geometric normal),
// or one shadow ray per primary hit toward the scene's first point-like light (any hit), as
// docs/workloads.md defines them:
//   P = float(org + t dir) in double, toL = L - P, dir = float(toL / |toL|),
//   t in [eps, float(|toL|)], eps = float(1e-4 * |bounds diagonal|).
// Only <lanecast/...> is used: camera_rays() makes the rays (in packet order, per 8 x 8 tile,
// before any timing), intersect() / occluded() trace them with one QueryScratch per thread.
// The timed region is, per tile, the query call: copying the rays in, tracing, and writing
// t, object, primitive and normal (or the occlusion flag) per ray. Checksums are summed
// afterwards in pixel order, so they do not depend on the thread count.
#pragma once

#include <lanecast/scene.hpp>
#include <lanecast/types.hpp>

#include <cstdint>
#include <vector>

namespace lanecast::cli {

struct TraceRunOptions {
    Backend backend = Backend::simd;
    bool shadow = false;  // shadow rays (after an untimed pass of primary rays)
    int threads = 1;      // std::threads tracing tiles; 1: the caller's thread only
    int repeat = 5;
};

struct TraceRun {
    std::uint64_t rays = 0;       // rays traced per repetition
    std::uint64_t hits = 0;       // primary hits
    double sum_t = 0;             // sum of primary hit t, double, pixel order
    // Sum over primary hits of the scene-wide primitive number: the object's base (the prefix
    // sum of SceneInfo::object_primitives over the objects before it) plus the primitive within
    // it. docs/workloads.md's primID: sphere k of W1/W2 is object k (base k, primitive 0), and W3/W4
    // are one mesh object (base 0, primitive = triangle index).
    std::uint64_t sum_prim = 0;
    std::uint64_t occluded = 0;   // shadow rays blocked (shadow mode)
    float shadow_eps = 0;         // the shadow rays' t_min (shadow mode)
    std::vector<double> seconds;  // each repetition's traced time
    double median_seconds() const;
};

// `scene` must be committed. Throws std::invalid_argument for a shadow trace of a scene
// without a point-like light (any but a directional one), std::bad_alloc when the ray columns
// cannot be allocated, and std::runtime_error when a query fails (its Status named).
TraceRun trace_rays(const Scene& scene, const TraceRunOptions& options);

}  // namespace lanecast::cli
