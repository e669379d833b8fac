// SPDX-License-Identifier: Apache-2.0
// src/render/streams.hpp — ray streams of the tile integrator: sizing and resetting a stream, its
// columns as lanes, and the camera streams (pixel centres; stratified jittered samples).
//
// Anti-aliasing: samples_per_pixel stratified jittered camera rays per pixel (a grid of
// ceil(sqrt(n)) columns, one jittered sample per cell), averaged; or, adaptively (POV-Ray's +A),
// one centre ray per pixel of the tile and its one-pixel border first, then the stratified
// samples only for pixels whose colour differs from a 4-neighbour by more than the threshold in
// some channel (their colour is the mean of those samples). The border's centre rays are
// recomputed by each tile, so the decision depends on the pixel alone, not on the tiling.
#pragma once

#include "soa/aligned.hpp"
#include "soa/vec3.hpp"
#include "src/render/camera.hpp"
#include "src/render/render_tile.hpp"
#include "src/render/sampling.hpp"

#include <cstddef>
#include <cstdint>
#include <limits>

namespace lanecast::integrator {

template <class... Columns>
void size_columns(std::size_t n, Columns&... c) {
    (c.resize(n), ...);
}

template <class V>
Vec3<V> load3(const AlignedVector<float>& x, const AlignedVector<float>& y, const AlignedVector<float>& z,
              std::size_t i) noexcept {
    return {simd::load<V>(&x[i]), simd::load<V>(&y[i]), simd::load<V>(&z[i])};
}
template <class V>
void store3(AlignedVector<float>& x, AlignedVector<float>& y, AlignedVector<float>& z, std::size_t i,
            const Vec3<V>& v) noexcept {
    simd::store<V>(&x[i], v.x);
    simd::store<V>(&y[i], v.y);
    simd::store<V>(&z[i], v.z);
}

// Shrink a stream filled with m rays (its columns were sized for more, all inactive beyond m).
inline void shrink_stream(RayStream& st, std::size_t m) {
    const std::size_t p = padded_size(m);
    st.rays.count = m;
    size_columns(p, st.rays.org_x, st.rays.org_y, st.rays.org_z, st.rays.dir_x, st.rays.dir_y, st.rays.dir_z,
                 st.rays.t_min, st.rays.t_max, st.slot, st.key, st.weight_r, st.weight_g, st.weight_b);
}

// Size a stream for up to n rays, every ray inactive, unit weights, slot 0.
inline void reset_stream(RayStream& st, std::size_t n) {
    st.rays.resize(n);
    const std::size_t p = padded_size(n);
    st.slot.assign(p, 0);
    st.key.assign(p, 0);
    st.weight_r.assign(p, 1.0f);
    st.weight_g.assign(p, 1.0f);
    st.weight_b.assign(p, 1.0f);
}

// Camera rays of the pixels of a rectangle (centres, exactly camera.hpp's rays), slot = index.
// Keys and unit weights only with Extras (nothing else reads them).
template <bool Extras>
void centre_stream(const CameraBasis& cam, const CompiledScene& scene, int x0, int y0, int width, int height,
                   RayStream& st) {
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    generate_primary_rays(cam, x0, y0, width, height, st.rays);
    const std::size_t p = st.rays.padded();
    st.slot.resize(p);
    for (std::size_t k = 0; k < n; ++k) st.slot[k] = static_cast<std::int32_t>(k);
    if constexpr (Extras) {
        st.key.assign(p, 0);
        st.weight_r.assign(p, 1.0f);
        st.weight_g.assign(p, 1.0f);
        st.weight_b.assign(p, 1.0f);
        for (std::size_t k = 0; k < n; ++k) {
            const int x = x0 + static_cast<int>(k % static_cast<std::size_t>(width));
            const int y = y0 + static_cast<int>(k / static_cast<std::size_t>(width));
            st.key[k] = hash2(static_cast<std::uint32_t>(y) * static_cast<std::uint32_t>(scene.width) +
                                  static_cast<std::uint32_t>(x),
                              0xffffffffu);
        }
    }
}

// spp stratified jittered camera rays for each listed pixel, sample-major within a pixel:
// ray j * spp + k is sample k of pixel j, slot = ray index.
template <class PixelOf>
void jittered_stream(const CameraBasis& cam, const CompiledScene& scene, std::size_t pixels, const PixelOf& pixel_of,
                     RayStream& st) {
    const int spp = scene.samples_per_pixel;
    const std::size_t n = pixels * static_cast<std::size_t>(spp);
    reset_stream(st, n);
    const Vec3<float> org = camera_origin(cam);
    std::size_t r = 0;
    for (std::size_t j = 0; j < pixels; ++j) {
        int x = 0, y = 0;
        pixel_of(j, x, y);
        const std::uint32_t pixel = static_cast<std::uint32_t>(y) * static_cast<std::uint32_t>(scene.width) +
                                    static_cast<std::uint32_t>(x);
        for (int k = 0; k < spp; ++k, ++r) {
            const std::uint32_t h = hash2(pixel, static_cast<std::uint32_t>(k));
            double ox, oy;
            stratified(k, spp, unit_float(mix32(h ^ 0x68e31da4u)), unit_float(mix32(h ^ 0xb5297a4du)), ox, oy);
            st.rays.set(r, org, jittered_direction(cam, x, y, ox, oy), 0.0f, std::numeric_limits<float>::infinity());
            st.slot[r] = static_cast<std::int32_t>(r);
            st.key[r] = h;
        }
    }
}

}  // namespace lanecast::integrator
