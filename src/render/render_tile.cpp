// SPDX-License-Identifier: Apache-2.0
// src/render/render_tile.cpp — render_tile(): the scalar backend's integrator instantiation for
// the scene's effect plan (render_dispatch.hpp), or the SIMD one of the process's instruction set
// (render_kernels.hpp). src/render/integrator.hpp has the integrator itself.
#include "src/render/render_tile.hpp"

#include "src/render/render_dispatch.hpp"
#include "src/render/render_kernels.hpp"
#include "src/scene/compile.hpp"

#include <algorithm>

namespace lanecast {

const char* backend_name(Backend b) noexcept { return b == Backend::simd ? "simd" : "scalar"; }

const RenderKernels& render_kernels_for(platform::Isa isa) noexcept {
#if defined(LANECAST_AVX512_TARGET)
    if (isa == platform::Isa::avx512) return avx512::render_kernels();
#endif
    (void)isa;
    return avx2::render_kernels();
}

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
    const RenderKernels* simd = backend == Backend::simd ? simd_render_kernels() : nullptr;
    if (simd)
        simd->render_tile(scene, view, tile, target, scratch, rays);
    else
        integrator::render_tile_dispatch<float>(scene, view, tile, target, scratch, rays);
}

}  // namespace lanecast
