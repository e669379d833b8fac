// SPDX-License-Identifier: Apache-2.0
// src/render/render_tile.hpp — render one tile of the image on the caller's thread.
//
// The pipeline (docs/design.md, "Data in structure-of-arrays") for one tile: camera rays (RaySoA) -> trace_closest -> surface
// (point, face-forward normal, material) -> per light: light sample(s), shadow rays for the lanes
// that the light can reach (only if the light casts shadows), trace_occluded -> Phong
// accumulation -> (Whitted secondary rays, compacted into the next RaySoA stream, repeated up to
// max_depth) -> pixels. Packets are width_v<V> consecutive rays of a stream; V = simd::floatv is
// the SIMD backend, V = float the scalar backend, and both produce bit-identical pixels.
// The integrator is specialised for the scene's EffectSet (src/shading/effects.hpp): see
// render_tile.cpp for which effects are template parameters and which are uniform branches.
// Randomness (pixel jitter, area-light samples) is an integer hash of (pixel, sample, path,
// light, light sample): the same at any thread count and in both backends.
// The library never starts threads: callers (the CLI, render_image) schedule tiles.
#pragma once

#include "lanecast/types.hpp"
#include "soa/framebuffer.hpp"
#include "soa/rays.hpp"
#include "src/scene/compiled_scene.hpp"

#include <cstdint>

namespace lanecast {

const char* backend_name(Backend b) noexcept;



// A stream of rays of one generation (camera rays, or the secondary rays of one bounce), with
// what each ray carries: the accumulator slot it adds to, its random key and its throughput.
struct RayStream {
    RaySoA rays;
    HitSoA hits;
    AlignedVector<std::int32_t> slot;
    AlignedVector<std::uint32_t> key;
    AlignedVector<float> weight_r, weight_g, weight_b;
};

// The shadow rays that walk through transparent surfaces (src/render/light_through_glass.hpp),
// and what each carries between passes.
struct GlassWalk {
    RaySoA rays;
    HitSoA hits;
    AlignedVector<std::int32_t> index;               // the shadow ray it continues
    AlignedVector<float> light_r, light_g, light_b;  // the light still arriving
    AlignedVector<float> entered;                    // t of the previous crossing (absorption length)
};

// Per ray of a stream, what the interface probes of src/render/interfaces.hpp (coincident faces
// of transparent solids) need to know about its hit.
struct InterfaceProbe {
    AlignedVector<std::int32_t> glass;     // 1 where the ray hit a transparent surface
    AlignedVector<std::int32_t> leaving;   // 1 where it hit that surface's back face (it leaves the solid)
    AlignedVector<std::int32_t> material;  // the surface's material
    AlignedVector<float> window;           // t + tau: the end of the interface window
};

// Per-thread working memory reused from tile to tile (no allocation once warmed up).
struct TileScratch {
    RayStream streams[3];  // generation 0, then generations 1, 2, ... alternating in 1 and 2
    RaySoA shadow_rays;
    AlignedVector<std::int32_t> occluded;
    GlassWalk glass;                                  // transmitted shadows
    AlignedVector<float> light_r, light_g, light_b;   // transmitted shadows: light per shadow ray
    AlignedVector<std::int32_t> front;                // 1 where the ray meets the outside of its surface
    InterfaceProbe interfaces;                        // coincident faces of transparent solids
    AlignedVector<float> ior_from;                    // the ior a refraction starts from (1: outside)
    AlignedVector<float> pos_x, pos_y, pos_z, nrm_x, nrm_y, nrm_z, color_r, color_g, color_b;
    AlignedVector<std::int32_t> material;
    AlignedVector<std::int32_t> glow;                 // 1 where the ray sees a visible emitter
    AlignedVector<float> offset_a, offset_b;          // area-light sample offsets per ray
    AlignedVector<std::int32_t> area_lit;             // adaptive area lights: first samples that lit
    AlignedVector<std::int32_t> area_refine;          // adaptive area lights: rays tracing every sample
    AlignedVector<std::int32_t> area_clear;           // adaptive area lights: rays every first sample lit
    AlignedVector<float> acc_r, acc_g, acc_b;         // radiance per slot
    AlignedVector<float> pruned_weight;               // weight of the rays min_weight left out, per slot
    AlignedVector<float> center_r, center_g, center_b;  // adaptive anti-aliasing: first pass
    AlignedVector<std::int32_t> refine;                 // adaptive: tile pixels to supersample
};

// Where a tile's pixels go: pixel (x, y) of the image is element
//   (y - origin_y) * row + (x - origin_x)
// of depth and hit, and 3 times that (then r, g, b) of rgb. A whole-image Framebuffer has origin
// (0, 0) and row = width; a tile-local buffer has the tile's corner as origin. The renderer
// writes every pixel of the tile (rgb, depth and hit) and nothing outside it.
struct PixelTarget {
    float* rgb = nullptr;
    float* depth = nullptr;
    std::uint8_t* hit = nullptr;
    std::size_t row = 0;  // pixels per row
    int origin_x = 0, origin_y = 0;
};
inline PixelTarget target_of(Framebuffer& fb) noexcept {
    return {fb.rgb.data(), fb.depth.data(), fb.hit.data(), static_cast<std::size_t>(fb.width), 0, 0};
}

// The camera a render looks through and the light table it shades with: the scene's own, or a
// camera given per render with the headlights (Light::follows_camera) aimed from it. The
// primitive tables are never copied; only the (small) light table is, and only when the scene
// has a headlight and the camera differs from the scene's.
struct RenderView {
    CameraSpec camera;
    const LightTable* lights = nullptr;
};
inline RenderView scene_view(const CompiledScene& scene) noexcept { return {scene.camera, &scene.lights}; }
// The view through `camera`; `storage` holds the re-aimed light table when one is needed (it
// must outlive the view; reusing it across renders reuses its memory).
RenderView camera_view(const CompiledScene& scene, const CameraSpec& camera, LightTable& storage);

// Renders `tile` of the scene, seen through `view`, into `target` (which must hold the tile)
// and adds its ray counts. Pixel values do not depend on the target, the tiling or the backend.
void render_tile(const CompiledScene& scene, const RenderView& view, Backend backend, const Tile& tile,
                 const PixelTarget& target, TileScratch& scratch, RayCounts& rays);

// Renders `tile` of the scene into `fb` (which has the scene's size) and adds its ray counts.
inline void render_tile(const CompiledScene& scene, Backend backend, const Tile& tile, Framebuffer& fb,
                        TileScratch& scratch, RayCounts& rays) {
    render_tile(scene, scene_view(scene), backend, tile, target_of(fb), scratch, rays);
}

}  // namespace lanecast
