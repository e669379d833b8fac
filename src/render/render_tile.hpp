// SPDX-License-Identifier: Apache-2.0
// src/render/render_tile.hpp — render one tile of the image on the caller's thread.
//
// The pipeline of DESIGN.md §2 for one tile: camera rays (RaySoA) -> trace_closest -> surface
// (point, face-forward normal, material) -> per light: light sample(s), shadow rays for the lanes
// that the light can reach (only if the light casts shadows), trace_occluded -> Phong
// accumulation -> (Whitted secondary rays, compacted into the next RaySoA stream, repeated up to
// max_depth) -> pixels. Packets are width_v<V> consecutive rays of a stream; V = simd::floatv is
// the SIMD backend, V = float the scalar backend, and both produce bit-identical pixels.
// The integrator is specialised for the scene's EffectSet (src/scene/effects.hpp): see
// render_tile.cpp for which effects are template parameters and which are uniform branches.
// Randomness (pixel jitter, area-light samples) is an integer hash of (pixel, sample, path,
// light, light sample): the same at any thread count and in both backends.
// The library never starts threads: callers (the CLI, render_image) schedule tiles.
#pragma once

#include "lanecast/types.hpp"
#include "soa/rays.hpp"
#include "src/render/framebuffer.hpp"
#include "src/render/statistics.hpp"
#include "src/scene/compiled_scene.hpp"

#include <cstdint>

namespace lanecast {

const char* backend_name(Backend b) noexcept;


inline constexpr int kTileSize = 8;  // 8 x 8 pixels: 8 packets of one row each

// A stream of rays of one generation (camera rays, or the secondary rays of one bounce), with
// what each ray carries: the accumulator slot it adds to, its random key and its throughput.
struct RayStream {
    RaySoA rays;
    HitSoA hits;
    AlignedVector<std::int32_t> slot;
    AlignedVector<std::uint32_t> key;
    AlignedVector<float> weight_r, weight_g, weight_b;
};

// Per-thread working memory reused from tile to tile (no allocation once warmed up).
struct TileScratch {
    RayStream streams[3];  // generation 0, then generations 1, 2, ... alternating in 1 and 2
    RaySoA shadow_rays;
    AlignedVector<std::int32_t> occluded;
    AlignedVector<float> pos_x, pos_y, pos_z, nrm_x, nrm_y, nrm_z, color_r, color_g, color_b;
    AlignedVector<std::int32_t> material;
    AlignedVector<std::int32_t> glow;                 // 1 where the ray sees a visible emitter
    AlignedVector<float> offset_a, offset_b;          // area-light sample offsets per ray
    AlignedVector<float> acc_r, acc_g, acc_b;         // radiance per slot
    AlignedVector<float> center_r, center_g, center_b;  // adaptive anti-aliasing: first pass
    AlignedVector<std::int32_t> refine;                 // adaptive: tile pixels to supersample
};

// Renders `tile` of the scene into `fb` (which has the scene's size) and adds its ray counts.
void render_tile(const CompiledScene& scene, Backend backend, const Tile& tile, Framebuffer& fb,
                 TileScratch& scratch, RayCounts& rays);

}  // namespace lanecast
