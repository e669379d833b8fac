// SPDX-License-Identifier: Apache-2.0
// src/render/render_tile_local.cpp — the SIMD backend's local integrator instantiations (Phong,
// shadows, spot cones; with and without specular) at the target's packet width: the same TU in
// the full and the -DLANECAST_EFFECTS=local build (see integrator_features.hpp). A per-target
// source (CMakeLists.txt).
#include "src/render/tile_pixels.hpp"

namespace lanecast::integrator {

template void render_tile_lanes<simd::render_floatv, 0>(const CompiledScene&, const RenderView&, const Tile&, const PixelTarget&, TileScratch&, RayCounts&);
template void render_tile_lanes<simd::render_floatv, kSpecular>(const CompiledScene&, const RenderView&, const Tile&, const PixelTarget&, TileScratch&,
                                                         RayCounts&);

}  // namespace lanecast::integrator
