// SPDX-License-Identifier: Apache-2.0
// src/render/tile_pixels.hpp — one tile's pixels: the camera stream of its pixel centres or of
// its jittered supersamples (src/render/streams.hpp), the integrator over it
// (src/render/integrator.hpp), adaptive anti-aliasing (centre rays over the tile and a one-pixel
// border; a pixel whose centre differs from a 4-neighbour by more than the scene's threshold is
// rendered again from its jittered samples), and the write-back of radiance and primary-hit data.
// A template over the lane type V and the effect features F, included only by the TUs that
// instantiate it (render_tile_local.cpp, render_tile_extras_*.cpp).
//
// What must stay true: every pixel is written once, from finite values (finite_or_zero), and the
// samples of a pixel are generated and summed in the same order for every lane type, so SIMD and
// scalar frames are bit-identical.
#pragma once

#include "src/render/integrator.hpp"

namespace lanecast::integrator {

template <class V, unsigned F>
void render_tile_lanes(const CompiledScene& scene, const RenderView& view, const Tile& tile, const PixelTarget& fb,
                       TileScratch& s, RayCounts& counts) {
    const CameraBasis cam = make_camera(view.camera, scene.width, scene.height);
    TileIntegrator<V, F> integrator(scene, *view.lights, s, counts);
    const std::size_t npix = static_cast<std::size_t>(tile.width) * static_cast<std::size_t>(tile.height);
    const int spp = scene.samples_per_pixel;
    const auto pixel_index = [&](int x, int y) {
        return static_cast<std::size_t>(y - fb.origin_y) * fb.row + static_cast<std::size_t>(x - fb.origin_x);
    };
    const auto write = [&](int x, int y, float r, float g, float b) {
        const std::size_t pixel = pixel_index(x, y);
        fb.rgb[3 * pixel + 0] = finite_or_zero(r);
        fb.rgb[3 * pixel + 1] = finite_or_zero(g);
        fb.rgb[3 * pixel + 2] = finite_or_zero(b);
    };
    // Primary hit data (the statistics' checksum) from stream 0 ray `k` at pixel (x, y).
    const auto record_primary = [&](int x, int y, const RayStream& st, std::size_t k) {
        const std::size_t pixel = pixel_index(x, y);
        const bool hit = st.hits.is_hit(k);
        fb.hit[pixel] = hit ? 1 : 0;
        fb.depth[pixel] = hit ? st.hits.t[k] : 0.0f;
    };

    constexpr bool kWithNonLocal = (F & kNonLocal) != 0;
    if (!(kWithNonLocal && effect_built(Effect::supersampling) && scene.effects.has(Effect::supersampling))) {
        centre_stream<kWithNonLocal>(cam, scene, tile.x0, tile.y0, tile.width, tile.height, s.streams[0]);
        counts.primary += npix;
        integrator.shade_all(npix);
        for (std::size_t k = 0; k < npix; ++k) {
            const int x = tile.x0 + static_cast<int>(k % static_cast<std::size_t>(tile.width));
            const int y = tile.y0 + static_cast<int>(k / static_cast<std::size_t>(tile.width));
            write(x, y, s.acc_r[k], s.acc_g[k], s.acc_b[k]);
            record_primary(x, y, s.streams[0], k);
        }
        return;
    }

    const auto tile_pixel = [&](std::size_t j, int& x, int& y) {
        x = tile.x0 + static_cast<int>(j % static_cast<std::size_t>(tile.width));
        y = tile.y0 + static_cast<int>(j / static_cast<std::size_t>(tile.width));
    };
    const auto average = [&](std::size_t first, float& r, float& g, float& b) {
        r = g = b = 0.0f;
        for (int k = 0; k < spp; ++k) {
            r += s.acc_r[first + static_cast<std::size_t>(k)];
            g += s.acc_g[first + static_cast<std::size_t>(k)];
            b += s.acc_b[first + static_cast<std::size_t>(k)];
        }
        const float count = static_cast<float>(spp);
        r /= count, g /= count, b /= count;
    };

    if (!(kWithNonLocal && effect_built(Effect::adaptive_aa) && scene.effects.has(Effect::adaptive_aa))) {
        jittered_stream(cam, scene, npix, tile_pixel, s.streams[0]);
        counts.primary += npix * static_cast<std::size_t>(spp);
        integrator.shade_all(npix * static_cast<std::size_t>(spp));
        for (std::size_t j = 0; j < npix; ++j) {
            int x, y;
            tile_pixel(j, x, y);
            float r, g, b;
            average(j * static_cast<std::size_t>(spp), r, g, b);
            write(x, y, r, g, b);
            record_primary(x, y, s.streams[0], j * static_cast<std::size_t>(spp));  // sample 0
        }
        return;
    }

    // Adaptive: centre rays over the tile and its border (clipped to the image).
    const int bx0 = std::max(tile.x0 - 1, 0), by0 = std::max(tile.y0 - 1, 0);
    const int bx1 = std::min(tile.x0 + tile.width + 1, scene.width), by1 = std::min(tile.y0 + tile.height + 1, scene.height);
    const int bw = bx1 - bx0, bh = by1 - by0;
    const std::size_t nb = static_cast<std::size_t>(bw) * static_cast<std::size_t>(bh);
    centre_stream<kWithNonLocal>(cam, scene, bx0, by0, bw, bh, s.streams[0]);
    counts.primary += nb;
    const auto border_index = [&](int x, int y) {
        return static_cast<std::size_t>(y - by0) * static_cast<std::size_t>(bw) + static_cast<std::size_t>(x - bx0);
    };
    integrator.shade_all(nb);
    for (int y = tile.y0; y < tile.y0 + tile.height; ++y)
        for (int x = tile.x0; x < tile.x0 + tile.width; ++x) record_primary(x, y, s.streams[0], border_index(x, y));
    s.center_r.assign(s.acc_r.begin(), s.acc_r.begin() + static_cast<std::ptrdiff_t>(nb));
    s.center_g.assign(s.acc_g.begin(), s.acc_g.begin() + static_cast<std::ptrdiff_t>(nb));
    s.center_b.assign(s.acc_b.begin(), s.acc_b.begin() + static_cast<std::ptrdiff_t>(nb));
    const float threshold = scene.adaptive_threshold;
    const auto differs = [&](std::size_t a, std::size_t b) {
        return std::fabs(s.center_r[a] - s.center_r[b]) > threshold || std::fabs(s.center_g[a] - s.center_g[b]) > threshold ||
               std::fabs(s.center_b[a] - s.center_b[b]) > threshold;
    };
    s.refine.clear();
    for (int y = tile.y0; y < tile.y0 + tile.height; ++y)
        for (int x = tile.x0; x < tile.x0 + tile.width; ++x) {
            const std::size_t c = border_index(x, y);
            const bool edge = (x > bx0 && differs(c, border_index(x - 1, y))) ||
                              (x + 1 < bx1 && differs(c, border_index(x + 1, y))) ||
                              (y > by0 && differs(c, border_index(x, y - 1))) ||
                              (y + 1 < by1 && differs(c, border_index(x, y + 1)));
            if (edge)
                s.refine.push_back((y - tile.y0) * tile.width + (x - tile.x0));
            else
                write(x, y, s.center_r[c], s.center_g[c], s.center_b[c]);
        }
    if (s.refine.empty()) return;
    const std::size_t nr = s.refine.size();
    jittered_stream(cam, scene, nr, [&](std::size_t j, int& x, int& y) { tile_pixel(static_cast<std::size_t>(s.refine[j]), x, y); },
                    s.streams[0]);
    counts.primary += nr * static_cast<std::size_t>(spp);
    integrator.shade_all(nr * static_cast<std::size_t>(spp));
    for (std::size_t j = 0; j < nr; ++j) {
        int x, y;
        tile_pixel(static_cast<std::size_t>(s.refine[j]), x, y);
        float r, g, b;
        average(j * static_cast<std::size_t>(spp), r, g, b);
        write(x, y, r, g, b);
    }
}

}  // namespace lanecast::integrator
