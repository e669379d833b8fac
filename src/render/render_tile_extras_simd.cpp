// SPDX-License-Identifier: Apache-2.0
// src/render/render_tile_extras_simd.cpp — the integrator's instantiations with effects beyond
// local Phong shading (kNonLocal, with or without area lights and secondary rays), SIMD backend at
// the target's packet width. A -DLANECAST_EFFECTS=local build compiles them out (render_tile.cpp
// never asks for them). A per-target source (CMakeLists.txt).
#include "src/render/tile_pixels.hpp"

namespace lanecast::integrator {

#if !defined(LANECAST_EFFECTS_LOCAL)
template void render_tile_lanes<simd::render_floatv, kNonLocal>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<simd::render_floatv, kSpecular | kNonLocal>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<simd::render_floatv, kNonLocal | kArea>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<simd::render_floatv, kSpecular | kNonLocal | kArea>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<simd::render_floatv, kNonLocal | kSecondary>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<simd::render_floatv, kSpecular | kNonLocal | kSecondary>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<simd::render_floatv, kNonLocal | kArea | kSecondary>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<simd::render_floatv, kSpecular | kNonLocal | kArea | kSecondary>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
#endif

}  // namespace lanecast::integrator
