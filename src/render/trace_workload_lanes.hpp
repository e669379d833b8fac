// SPDX-License-Identifier: Apache-2.0
// src/render/trace_workload_lanes.hpp — `lanecast trace` over one lane type V: the rays of
// docs/workloads.md per 8x8 tile, traced by trace_closest<V> / trace_occluded<V>, timed as
// trace_workload.hpp says. Instantiated for float (trace_workload.cpp) and for each target's
// packet (render_kernels.cpp).
#pragma once

#include "src/render/camera.hpp"
#include "src/render/surface.hpp"
#include "src/render/tile_order.hpp"
#include "src/render/trace.hpp"
#include "src/render/trace_workload.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace lanecast::workload {

struct PixelRays {
    int width = 0, height = 0;
    Vec3<float> org;
    std::vector<float> dir_x, dir_y, dir_z;
};

struct PixelHits {
    std::vector<float> t, ng_x, ng_y, ng_z;
    std::vector<std::int32_t> prim, kind;
    std::vector<std::uint8_t> occluded;
};

struct Scratch {
    RaySoA rays;
    HitSoA hits;
    AlignedVector<std::int32_t> occluded;
    std::vector<std::size_t> pixel;  // tile lane -> pixel index
};

inline std::vector<Tile> image_tiles(int width, int height) {
    std::vector<Tile> tiles;
    for (int y = 0; y < height; y += kTileSize)
        for (int x = 0; x < width; x += kTileSize)
            tiles.push_back({x, y, std::min(kTileSize, width - x), std::min(kTileSize, height - y)});
    return tiles;
}

template <class V>
void primary_tile(const CompiledScene& scene, const PixelRays& pr, const Tile& tile, Scratch& s, PixelHits& out) {
    const std::size_t n = static_cast<std::size_t>(tile.width) * static_cast<std::size_t>(tile.height);
    s.rays.resize(n);
    s.hits.resize(n);
    s.pixel.resize(n);
    std::size_t k = 0;
    for_each_tile_pixel(tile.width, tile.height, [&](int dx, int dy) {
        const std::size_t p = static_cast<std::size_t>(tile.y0 + dy) * static_cast<std::size_t>(pr.width) +
                              static_cast<std::size_t>(tile.x0 + dx);
        s.pixel[k] = p;
        s.rays.set(k++, pr.org, {pr.dir_x[p], pr.dir_y[p], pr.dir_z[p]}, 0.0f, std::numeric_limits<float>::infinity());
    });
    trace_closest<V>(scene, s.rays, s.hits);
    constexpr std::size_t w = simd::width_v<V>;
    const std::size_t np = simd::is_simd_v<V> ? s.rays.padded() : n;
    for (std::size_t i = 0; i < np; i += w) {
        const RayPacket<V> ray = load_rays<V>(s.rays, i);
        const HitPacket<V> hit = load_hits<V>(s.hits, i);
        const SurfacePacket<V> surf = surface_at(scene.tables, ray, hit);
        for (std::size_t lane = 0; lane < w && i + lane < n; ++lane) {
            const std::size_t p = s.pixel[i + lane];
            out.t[p] = s.hits.t[i + lane];
            out.prim[p] = s.hits.prim[i + lane];
            out.kind[p] = s.hits.kind[i + lane];
            out.ng_x[p] = simd::get(surf.normal.x, lane);
            out.ng_y[p] = simd::get(surf.normal.y, lane);
            out.ng_z[p] = simd::get(surf.normal.z, lane);
        }
    }
}

struct ShadowRays {
    std::vector<float> org_x, org_y, org_z, dir_x, dir_y, dir_z, t_max;
};

template <class V>
void shadow_tile(const CompiledScene& scene, const PixelRays& pr, const PixelHits& prim_hits, const ShadowRays& sr,
                 float eps, const Tile& tile, Scratch& s, PixelHits& out) {
    std::size_t n = 0;
    s.pixel.clear();
    for_each_tile_pixel(tile.width, tile.height, [&](int dx, int dy) {
        const std::size_t p = static_cast<std::size_t>(tile.y0 + dy) * static_cast<std::size_t>(pr.width) +
                              static_cast<std::size_t>(tile.x0 + dx);
        if (prim_hits.kind[p] != kMissKind) s.pixel.push_back(p);
    });
    n = s.pixel.size();
    if (n == 0) return;
    s.rays.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t p = s.pixel[k];
        s.rays.set(k, {sr.org_x[p], sr.org_y[p], sr.org_z[p]}, {sr.dir_x[p], sr.dir_y[p], sr.dir_z[p]}, eps, sr.t_max[p]);
    }
    s.occluded.assign(s.rays.padded(), 0);
    trace_occluded<V>(scene, s.rays, s.occluded);
    for (std::size_t k = 0; k < n; ++k) out.occluded[s.pixel[k]] = static_cast<std::uint8_t>(s.occluded[k]);
}

template <class F>
void for_tiles(const std::vector<Tile>& tiles, int threads, F&& f) {
    if (threads <= 1) {
        for (const Tile& t : tiles) f(t);
        return;
    }
    oneapi::tbb::task_arena arena(threads);
    arena.execute([&] {
        oneapi::tbb::parallel_for(oneapi::tbb::blocked_range<std::size_t>(0, tiles.size(), 8),
                                  [&](const oneapi::tbb::blocked_range<std::size_t>& r) {
                                      for (std::size_t i = r.begin(); i != r.end(); ++i) f(tiles[i]);
                                  });
    });
}

template <class V>
TraceResult trace_lanes(const CompiledScene& scene, const TraceOptions& opt) {
    using Clock = std::chrono::steady_clock;
    const CameraBasis cam = make_camera(scene.camera, scene.width, scene.height);
    PixelRays pr;
    pr.width = scene.width;
    pr.height = scene.height;
    pr.org = camera_origin(cam);
    const std::size_t pixels = static_cast<std::size_t>(scene.width) * static_cast<std::size_t>(scene.height);
    pr.dir_x.resize(pixels), pr.dir_y.resize(pixels), pr.dir_z.resize(pixels);
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x) {
            const std::size_t p = static_cast<std::size_t>(y) * static_cast<std::size_t>(scene.width) + static_cast<std::size_t>(x);
            const Vec3<float> d = primary_direction(cam, x, y);
            pr.dir_x[p] = d.x, pr.dir_y[p] = d.y, pr.dir_z[p] = d.z;
        }

    PixelHits hits;
    for (auto* c : {&hits.t, &hits.ng_x, &hits.ng_y, &hits.ng_z}) c->assign(pixels, 0.0f);
    hits.prim.assign(pixels, 0);
    hits.kind.assign(pixels, kMissKind);
    hits.occluded.assign(pixels, 0);

    const std::vector<Tile> tiles = image_tiles(scene.width, scene.height);
    oneapi::tbb::enumerable_thread_specific<Scratch> scratch;
    TraceResult result;
    const int reps = std::max(1, opt.repeat);

    auto run_primary = [&] {
        for_tiles(tiles, opt.threads, [&](const Tile& t) { primary_tile<V>(scene, pr, t, scratch.local(), hits); });
    };
    if (opt.rays == TraceRays::primary) {
        for (int r = 0; r < reps; ++r) {
            const auto t0 = Clock::now();
            run_primary();
            result.seconds.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
        }
        result.rays = pixels;
    } else {
        run_primary();
        const Light* light = nullptr;
        for (const Light& l : scene.lights.lights)
            if (l.type != LightType::directional) {
                light = &l;
                break;
            }
        if (!light) throw std::invalid_argument("trace --rays shadow needs a point, spot or headlight in the scene");
        const float eps = static_cast<float>(1e-4 * scene.bounds.diagonal());
        result.shadow_eps = eps;
        ShadowRays sr;
        for (auto* c : {&sr.org_x, &sr.org_y, &sr.org_z, &sr.dir_x, &sr.dir_y, &sr.dir_z, &sr.t_max}) c->assign(pixels, 0.0f);
        std::uint64_t shadow_rays = 0;
        for (std::size_t p = 0; p < pixels; ++p) {
            if (hits.kind[p] == kMissKind) continue;
            ++shadow_rays;
            const double t = hits.t[p];
            const float px = static_cast<float>(double(pr.org.x) + t * double(pr.dir_x[p]));
            const float py = static_cast<float>(double(pr.org.y) + t * double(pr.dir_y[p]));
            const float pz = static_cast<float>(double(pr.org.z) + t * double(pr.dir_z[p]));
            const double lx = double(light->position.x) - px, ly = double(light->position.y) - py,
                         lz = double(light->position.z) - pz;
            const double dist = std::sqrt(lx * lx + ly * ly + lz * lz);
            const double inv = 1.0 / dist;
            sr.org_x[p] = px, sr.org_y[p] = py, sr.org_z[p] = pz;
            sr.dir_x[p] = static_cast<float>(lx * inv);
            sr.dir_y[p] = static_cast<float>(ly * inv);
            sr.dir_z[p] = static_cast<float>(lz * inv);
            sr.t_max[p] = static_cast<float>(dist);
        }
        for (int r = 0; r < reps; ++r) {
            const auto t0 = Clock::now();
            for_tiles(tiles, opt.threads,
                      [&](const Tile& t) { shadow_tile<V>(scene, pr, hits, sr, eps, t, scratch.local(), hits); });
            result.seconds.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
        }
        result.rays = shadow_rays;
        for (std::size_t p = 0; p < pixels; ++p) result.occluded += hits.occluded[p];
    }
    for (std::size_t p = 0; p < pixels; ++p) {
        if (hits.kind[p] == kMissKind) continue;
        ++result.hits;
        result.sum_t += static_cast<double>(hits.t[p]);
        result.sum_prim += static_cast<std::uint64_t>(hits.prim[p]);
    }
    return result;
}

}  // namespace lanecast::workload
