// SPDX-License-Identifier: Apache-2.0
// src/render/render_tile_scalar.cpp — the scalar backend's integrator instantiations: the local
// ones (Phong, shadows, spot cones; with and without specular), and those with effects beyond
// (kNonLocal, with or without area lights and secondary rays), which a -DLANECAST_EFFECTS=local
// build compiles out (render_tile.cpp never asks for them).
#include "src/render/tile_pixels.hpp"

namespace lanecast::integrator {

template void render_tile_lanes<float, 0>(const CompiledScene&, const RenderView&, const Tile&, const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<float, kSpecular>(const CompiledScene&, const RenderView&, const Tile&, const PixelTarget&, TileScratch&, RayCounts&);
#if !defined(LANECAST_EFFECTS_LOCAL)
template void render_tile_lanes<float, kNonLocal>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<float, kSpecular | kNonLocal>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<float, kNonLocal | kArea>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<float, kSpecular | kNonLocal | kArea>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<float, kNonLocal | kSecondary>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<float, kSpecular | kNonLocal | kSecondary>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<float, kNonLocal | kArea | kSecondary>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<float, kSpecular | kNonLocal | kArea | kSecondary>(const CompiledScene&, const RenderView&, const Tile&,
                                                   const PixelTarget&, TileScratch&, RayCounts&);
#endif

}  // namespace lanecast::integrator
