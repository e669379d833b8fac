// SPDX-License-Identifier: Apache-2.0
// src/render/render_tile_local.cpp — the integrator's local instantiations (Phong, shadows,
// spot cones; with and without specular), for both backends: the same TU in the full and the
// -DLANECAST_EFFECTS=local build (see integrator_features.hpp).
#include "src/render/tile_pixels.hpp"

namespace lanecast::integrator {

template void render_tile_lanes<simd::render_floatv, 0>(const CompiledScene&, const RenderView&, const Tile&, const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<simd::render_floatv, kSpecular>(const CompiledScene&, const RenderView&, const Tile&, const PixelTarget&, TileScratch&,
                                                         RayCounts&);
template void render_tile_lanes<float, 0>(const CompiledScene&, const RenderView&, const Tile&, const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<float, kSpecular>(const CompiledScene&, const RenderView&, const Tile&, const PixelTarget&, TileScratch&, RayCounts&);

}  // namespace lanecast::integrator
