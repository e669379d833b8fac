// SPDX-License-Identifier: Apache-2.0
// src/render/integrator_features.hpp — the template features of the tile integrator and the
// declaration of its instantiations (defined in src/render/integrator.hpp, instantiated in
// render_tile_scalar.cpp, and per target in render_tile_local.cpp and render_tile_extras_simd.cpp;
// chosen by render_dispatch.hpp).
//
// Why the instantiations live in separate translation units: a local-only scene must run the
// same machine code as a -DLANECAST_EFFECTS=local build, and one TU for all twenty instantiations
// makes other inlining decisions; with one TU per group, render_tile_local.cpp compiles to
// identical machine code in both builds (objdump -d of the two objects is the same).
#pragma once

#include "src/render/render_tile.hpp"

namespace lanecast::integrator {

// kSpecular: the (R.V)^q term. kNonLocal: some effect beyond local Phong shading is planned;
// without it every non-local branch folds away at compile time, so a local-only scene runs the
// very code of a -DLANECAST_EFFECTS=local build. kArea (area-light sampling) and kSecondary
// (reflection/refraction streams) imply kNonLocal.
inline constexpr unsigned kSpecular = 1u, kNonLocal = 2u, kArea = 4u, kSecondary = 8u;
inline constexpr unsigned kBuildFeatures =
    kBuildEffectBits == kLocalEffectBits ? kSpecular : (kSpecular | kNonLocal | kArea | kSecondary);

template <class V, unsigned F>
void render_tile_lanes(const CompiledScene& scene, const RenderView& view, const Tile& tile, const PixelTarget& target,
                       TileScratch& s, RayCounts& counts);

}  // namespace lanecast::integrator
