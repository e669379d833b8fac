// SPDX-License-Identifier: Apache-2.0
// src/render/render_tile.cpp — render_tile(): picks the integrator instantiation for the
// scene's effect plan and backend (src/render/integrator.hpp has the integrator itself).
#include "src/render/render_tile.hpp"

#include "src/render/integrator_features.hpp"

namespace lanecast {

const char* backend_name(Backend b) noexcept { return b == Backend::simd ? "simd" : "scalar"; }

namespace {

using namespace integrator;

// The instantiation for the scene's effects (features outside this build map to ones inside).
unsigned features_of(const CompiledScene& scene) noexcept {
    unsigned f = 0;
    if (scene.effects.has(Effect::specular)) f |= kSpecular;
    if ((scene.effects.bits & ~kLocalEffectBits) != 0) f |= kExtras;
    if (scene.effects.has(Effect::area_lights)) f |= kArea | kExtras;
    if (scene.effects.has(Effect::reflection) || scene.effects.has(Effect::refraction)) f |= kSecondary | kExtras;
    return f & kBuildFeatures;
}

template <class V, unsigned F>
void run(const CompiledScene& scene, const Tile& tile, Framebuffer& fb, TileScratch& s, RayCounts& counts) {
    integrator::render_tile_lanes<V, F & kBuildFeatures>(scene, tile, fb, s, counts);
}

// Ten instantiations per backend: specular on/off, times local-only or extras with or without
// area lights and secondary rays.
template <class V>
void dispatch(unsigned f, const CompiledScene& scene, const Tile& tile, Framebuffer& fb, TileScratch& s,
              RayCounts& counts) {
    const unsigned spec = f & kSpecular;
    switch (f & ~kSpecular) {
        case 0: return spec ? run<V, kSpecular>(scene, tile, fb, s, counts) : run<V, 0>(scene, tile, fb, s, counts);
        case kExtras:
            return spec ? run<V, kSpecular | kExtras>(scene, tile, fb, s, counts) : run<V, kExtras>(scene, tile, fb, s, counts);
        case kExtras | kArea:
            return spec ? run<V, kSpecular | kExtras | kArea>(scene, tile, fb, s, counts)
                        : run<V, kExtras | kArea>(scene, tile, fb, s, counts);
        case kExtras | kSecondary:
            return spec ? run<V, kSpecular | kExtras | kSecondary>(scene, tile, fb, s, counts)
                        : run<V, kExtras | kSecondary>(scene, tile, fb, s, counts);
        default:
            return spec ? run<V, kSpecular | kExtras | kArea | kSecondary>(scene, tile, fb, s, counts)
                        : run<V, kExtras | kArea | kSecondary>(scene, tile, fb, s, counts);
    }
}

}  // namespace

void render_tile(const CompiledScene& scene, Backend backend, const Tile& tile, Framebuffer& fb, TileScratch& scratch,
                 RayCounts& rays) {
    const unsigned f = features_of(scene);
    if (backend == Backend::simd)
        dispatch<simd::floatv>(f, scene, tile, fb, scratch, rays);
    else
        dispatch<float>(f, scene, tile, fb, scratch, rays);
}

}  // namespace lanecast
