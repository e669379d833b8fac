// src/render/render_tile.hpp — render one tile of the image on the caller's thread.
//
// The pipeline of DESIGN.md §2 for one tile: camera rays (RaySoA) -> trace_closest -> surface
// (point, face-forward normal, material) -> per light: light sample, shadow rays for the lanes that
// the light can reach (only if the light casts shadows), trace_occluded -> Phong accumulation ->
// pixels. Packets are width_v<V> consecutive pixels of the tile's rows; V = simd::floatv is the
// SIMD backend, V = float the scalar backend, and both produce bit-identical pixels.
// The library never starts threads: callers (the CLI, render_image) schedule tiles.
#pragma once

#include "soa/rays.hpp"
#include "src/render/framebuffer.hpp"
#include "src/render/statistics.hpp"
#include "src/scene/compiled_scene.hpp"

#include <cstdint>

namespace lanecast {

enum class Backend { simd, scalar };
const char* backend_name(Backend b) noexcept;

struct Tile {
    int x0 = 0, y0 = 0, width = 0, height = 0;
};

inline constexpr int kTileSize = 8;  // 8 x 8 pixels: 8 packets of one row each

// Per-thread working memory reused from tile to tile (no allocation once warmed up).
struct TileScratch {
    RaySoA rays, shadow_rays;
    HitSoA hits;
    AlignedVector<std::int32_t> occluded;
    AlignedVector<float> pos_x, pos_y, pos_z, nrm_x, nrm_y, nrm_z, color_r, color_g, color_b;
    AlignedVector<std::int32_t> material;
};

// Renders `tile` of the scene into `fb` (which has the scene's size) and adds its ray counts.
void render_tile(const CompiledScene& scene, Backend backend, const Tile& tile, Framebuffer& fb,
                 TileScratch& scratch, RayCounts& rays);

}  // namespace lanecast
