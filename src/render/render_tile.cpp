// SPDX-License-Identifier: Apache-2.0
// src/render/render_tile.cpp — render_tile(): picks the integrator instantiation for the
// scene's effect plan and backend (src/render/integrator.hpp has the integrator itself).
#include "src/render/render_tile.hpp"

#include "src/render/integrator_features.hpp"
#include "src/scene/compile.hpp"

#include <algorithm>

namespace lanecast {

const char* backend_name(Backend b) noexcept { return b == Backend::simd ? "simd" : "scalar"; }

namespace {

using namespace integrator;

// The instantiation for the scene's effects (features outside this build map to ones inside).
unsigned features_of(const CompiledScene& scene) noexcept {
    unsigned f = 0;
    if (scene.effects.has(Effect::specular)) f |= kSpecular;
    if ((scene.effects.bits & ~kLocalEffectBits) != 0) f |= kNonLocal;
    if (scene.effects.has(Effect::area_lights)) f |= kArea | kNonLocal;
    if (scene.effects.has(Effect::reflection) || scene.effects.has(Effect::refraction)) f |= kSecondary | kNonLocal;
    return f & kBuildFeatures;
}

template <class V, unsigned F>
void run(const CompiledScene& scene, const RenderView& view, const Tile& tile, const PixelTarget& fb, TileScratch& s,
         RayCounts& counts) {
    integrator::render_tile_lanes<V, F & kBuildFeatures>(scene, view, tile, fb, s, counts);
}

// Ten instantiations per backend: specular on/off, times local-only or extras with or without
// area lights and secondary rays.
template <class V>
void dispatch(unsigned f, const CompiledScene& scene, const RenderView& v, const Tile& tile, const PixelTarget& fb,
              TileScratch& s, RayCounts& counts) {
    const unsigned spec = f & kSpecular;
    switch (f & ~kSpecular) {
        case 0: return spec ? run<V, kSpecular>(scene, v, tile, fb, s, counts) : run<V, 0>(scene, v, tile, fb, s, counts);
        case kNonLocal:
            return spec ? run<V, kSpecular | kNonLocal>(scene, v, tile, fb, s, counts)
                        : run<V, kNonLocal>(scene, v, tile, fb, s, counts);
        case kNonLocal | kArea:
            return spec ? run<V, kSpecular | kNonLocal | kArea>(scene, v, tile, fb, s, counts)
                        : run<V, kNonLocal | kArea>(scene, v, tile, fb, s, counts);
        case kNonLocal | kSecondary:
            return spec ? run<V, kSpecular | kNonLocal | kSecondary>(scene, v, tile, fb, s, counts)
                        : run<V, kNonLocal | kSecondary>(scene, v, tile, fb, s, counts);
        default:
            return spec ? run<V, kSpecular | kNonLocal | kArea | kSecondary>(scene, v, tile, fb, s, counts)
                        : run<V, kNonLocal | kArea | kSecondary>(scene, v, tile, fb, s, counts);
    }
}

}  // namespace

RenderView camera_view(const CompiledScene& scene, const CameraSpec& camera, LightTable& storage) {
    RenderView view{camera, &scene.lights};
    const auto equal = [](const Vec3<double>& a, const Vec3<double>& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
    const bool same = equal(scene.camera.eye, camera.eye) && equal(scene.camera.target, camera.target);
    const bool headlights = std::any_of(scene.lights.lights.begin(), scene.lights.lights.end(),
                                        [](const Light& l) { return l.follows_camera; });
    if (same || !headlights) return view;
    storage.ambient = scene.lights.ambient;
    storage.lights.assign(scene.lights.lights.begin(), scene.lights.lights.end());
    for (Light& l : storage.lights)
        if (l.follows_camera) scene::aim_headlight(l, camera.eye, camera.target);
    view.lights = &storage;
    return view;
}

void render_tile(const CompiledScene& scene, const RenderView& view, Backend backend, const Tile& tile,
                 const PixelTarget& target, TileScratch& scratch, RayCounts& rays) {
    const unsigned f = features_of(scene);
    if (backend == Backend::simd)
        dispatch<simd::render_floatv>(f, scene, view, tile, target, scratch, rays);
    else
        dispatch<float>(f, scene, view, tile, target, scratch, rays);
}

}  // namespace lanecast
