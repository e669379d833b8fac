// SPDX-License-Identifier: Apache-2.0
// src/render/render_dispatch.hpp — the integrator instantiation for a scene's effect plan: ten
// per lane type, specular on or off times local-only or extras with or without area lights and
// secondary rays (integrator_features.hpp says why they are template parameters).
#pragma once

#include "src/render/integrator_features.hpp"

namespace lanecast::integrator {

// The instantiation's features for the scene's effects (features outside this build map to ones inside).
inline unsigned features_of(const CompiledScene& scene) noexcept {
    unsigned f = 0;
    if (scene.effects.has(Effect::specular)) f |= kSpecular;
    if ((scene.effects.bits & ~kLocalEffectBits) != 0) f |= kNonLocal;
    if (scene.effects.has(Effect::area_lights)) f |= kArea | kNonLocal;
    if (scene.effects.has(Effect::reflection) || scene.effects.has(Effect::refraction)) f |= kSecondary | kNonLocal;
    return f & kBuildFeatures;
}

template <class V, unsigned F>
void run_features(const CompiledScene& scene, const RenderView& view, const Tile& tile, const PixelTarget& fb,
                  TileScratch& s, RayCounts& counts) {
    render_tile_lanes<V, F & kBuildFeatures>(scene, view, tile, fb, s, counts);
}

// Renders `tile` with the instantiation of lane type V for the scene's effect plan.
template <class V>
void render_tile_dispatch(const CompiledScene& scene, const RenderView& v, const Tile& tile, const PixelTarget& fb,
                          TileScratch& s, RayCounts& counts) {
    const unsigned f = features_of(scene);
    const unsigned spec = f & kSpecular;
    switch (f & ~kSpecular) {
        case 0:
            return spec ? run_features<V, kSpecular>(scene, v, tile, fb, s, counts)
                        : run_features<V, 0>(scene, v, tile, fb, s, counts);
        case kNonLocal:
            return spec ? run_features<V, kSpecular | kNonLocal>(scene, v, tile, fb, s, counts)
                        : run_features<V, kNonLocal>(scene, v, tile, fb, s, counts);
        case kNonLocal | kArea:
            return spec ? run_features<V, kSpecular | kNonLocal | kArea>(scene, v, tile, fb, s, counts)
                        : run_features<V, kNonLocal | kArea>(scene, v, tile, fb, s, counts);
        case kNonLocal | kSecondary:
            return spec ? run_features<V, kSpecular | kNonLocal | kSecondary>(scene, v, tile, fb, s, counts)
                        : run_features<V, kNonLocal | kSecondary>(scene, v, tile, fb, s, counts);
        default:
            return spec ? run_features<V, kSpecular | kNonLocal | kArea | kSecondary>(scene, v, tile, fb, s, counts)
                        : run_features<V, kNonLocal | kArea | kSecondary>(scene, v, tile, fb, s, counts);
    }
}

}  // namespace lanecast::integrator
