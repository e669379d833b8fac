// SPDX-License-Identifier: Apache-2.0
// src/cli/trace_rays.cpp — the timed primary/shadow ray casting of `lanecast trace` (see the header).
//
// What must stay true: every ray is bit for bit the ray docs/workloads.md defines (camera_rays() is
// the renderer's own ray generation; the shadow rays are built here in double exactly as the
// definition says), each query call sees one tile's rays in packet order as the renderer's
// tracers do, and the checksums are summed in pixel order in double, so hits, sum t, sum prim
// and occluded are the same at every thread count, repeat count and backend.
#include "src/cli/trace_rays.hpp"

#include <lanecast/query.hpp>
#include <lanecast/render.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <functional>
#include <thread>

namespace lanecast::cli {

double TraceRun::median_seconds() const {
    if (seconds.empty()) return 0.0;
    std::vector<double> s = seconds;
    std::sort(s.begin(), s.end());
    const std::size_t m = s.size() / 2;
    return s.size() % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]);
}

namespace {

// The renderer's tile: 8 x 8 pixels, 8 packets of 8 rays.
constexpr int kTile = 8;
// Tiles a thread takes at a time (as the renderer's parallel loop's grain).
constexpr std::size_t kTilesPerGrab = 8;

// Ray columns, tile after tile: tile i's rays are [first[i], first[i] + count[i]).
struct Rays {
    std::vector<float> org_x, org_y, org_z, dir_x, dir_y, dir_z, t_min, t_max;
    RayView view(std::size_t first, std::size_t n) const {
        RayView v;
        v.org_x = org_x.data() + first, v.org_y = org_y.data() + first, v.org_z = org_z.data() + first;
        v.dir_x = dir_x.data() + first, v.dir_y = dir_y.data() + first, v.dir_z = dir_z.data() + first;
        v.t_min = t_min.empty() ? nullptr : t_min.data() + first;
        v.t_max = t_max.empty() ? nullptr : t_max.data() + first;
        v.count = n;
        return v;
    }
};

struct Tiles {
    std::vector<Tile> tile;
    std::vector<std::size_t> first;
};

Tiles image_tiles(int width, int height) {
    Tiles t;
    std::size_t first = 0;
    for (int y = 0; y < height; y += kTile)
        for (int x = 0; x < width; x += kTile) {
            const Tile tile{x, y, std::min(kTile, width - x), std::min(kTile, height - y)};
            t.tile.push_back(tile);
            t.first.push_back(first);
            first += static_cast<std::size_t>(tile.width) * static_cast<std::size_t>(tile.height);
        }
    return t;
}

void check(Status s, const char* what) {
    if (s != Status::ok) throw std::runtime_error(std::string(what) + " failed: " + status_name(s));
}

// Calls f(tile index, scratch) for every tile, on the caller's thread (threads <= 1) or on
// `threads` std::threads taking kTilesPerGrab tiles at a time; returns the first failure.
template <class F>
Status for_tiles(std::size_t tiles, std::vector<QueryScratch>& scratch, F&& f) {
    if (scratch.size() <= 1) {
        for (std::size_t i = 0; i < tiles; ++i)
            if (const Status s = f(i, scratch[0]); s != Status::ok) return s;
        return Status::ok;
    }
    std::atomic<std::size_t> next{0};
    std::atomic<int> failure{static_cast<int>(Status::ok)};
    const auto work = [&](QueryScratch& qs) {
        for (;;) {
            const std::size_t begin = next.fetch_add(kTilesPerGrab);
            if (begin >= tiles) return;
            const std::size_t end = std::min(tiles, begin + kTilesPerGrab);
            for (std::size_t i = begin; i < end; ++i)
                if (const Status s = f(i, qs); s != Status::ok) {
                    int ok = static_cast<int>(Status::ok);
                    failure.compare_exchange_strong(ok, static_cast<int>(s));
                }
        }
    };
    std::vector<std::thread> pool;
    pool.reserve(scratch.size() - 1);
    for (std::size_t t = 1; t < scratch.size(); ++t) pool.emplace_back(work, std::ref(scratch[t]));
    work(scratch[0]);
    for (std::thread& t : pool) t.join();
    return static_cast<Status>(failure.load());
}

}  // namespace

TraceRun trace_rays(const Scene& scene, const TraceRunOptions& opt) {
    using Clock = std::chrono::steady_clock;
    const SceneInfo info = scene.info();
    const std::size_t pixels = static_cast<std::size_t>(info.width) * static_cast<std::size_t>(info.height);
    const Tiles tiles = image_tiles(info.width, info.height);
    const std::size_t ntiles = tiles.tile.size();
    std::vector<QueryScratch> scratch(static_cast<std::size_t>(std::max(1, opt.threads)));
    const QueryOptions base_query{opt.backend, nullptr};
    const int reps = std::max(1, opt.repeat);

    // The camera's rays, before any timing.
    Rays pr;
    for (auto* c : {&pr.org_x, &pr.org_y, &pr.org_z, &pr.dir_x, &pr.dir_y, &pr.dir_z}) c->resize(pixels);
    std::vector<std::uint32_t> pixel(pixels);
    CameraRayOptions cro;
    cro.order = RayOrder::packets;
    for (std::size_t i = 0; i < ntiles; ++i) {
        const std::size_t f = tiles.first[i];
        const RayOutView out{pr.org_x.data() + f, pr.org_y.data() + f, pr.org_z.data() + f, pr.dir_x.data() + f,
                             pr.dir_y.data() + f, pr.dir_z.data() + f, nullptr, nullptr, pixel.data() + f, 1};
        check(camera_rays(scene, tiles.tile[i], out, cro), "camera_rays");
    }

    // Closest hits, per ray (tile order).
    std::vector<float> t(pixels), ng_x(pixels), ng_y(pixels), ng_z(pixels);
    std::vector<ObjectId> object(pixels);
    std::vector<std::uint32_t> primitive(pixels);
    const auto primary_tile = [&](std::size_t i, QueryScratch& qs) {
        const std::size_t f = tiles.first[i];
        const std::size_t n = static_cast<std::size_t>(tiles.tile[i].width) * static_cast<std::size_t>(tiles.tile[i].height);
        HitView hv;
        hv.t = t.data() + f, hv.object = object.data() + f, hv.primitive = primitive.data() + f;
        hv.ng_x = ng_x.data() + f, hv.ng_y = ng_y.data() + f, hv.ng_z = ng_z.data() + f;
        QueryOptions qo = base_query;
        qo.scratch = &qs;
        return intersect(scene, pr.view(f, n), hv, qo);
    };

    TraceRun result;
    if (!opt.shadow) {
        for (int r = 0; r < reps; ++r) {
            const auto t0 = Clock::now();
            check(for_tiles(ntiles, scratch, primary_tile), "intersect");
            result.seconds.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
        }
        result.rays = pixels;
    } else {
        check(for_tiles(ntiles, scratch, primary_tile), "intersect");
        const SceneInfo::Light* light = nullptr;
        for (const SceneInfo::Light& l : info.light_table)
            if (l.kind != "directional") {
                light = &l;
                break;
            }
        if (!light) throw std::invalid_argument("trace --rays shadow needs a point, spot or headlight in the scene");
        double diagonal = 0;  // of the float bounds, in double (docs/workloads.md's |bmax - bmin|)
        if (info.bounded) {
            const double dx = info.bounds_max.x - info.bounds_min.x, dy = info.bounds_max.y - info.bounds_min.y,
                         dz = info.bounds_max.z - info.bounds_min.z;
            diagonal = std::sqrt(dx * dx + dy * dy + dz * dz);
        }
        const float eps = static_cast<float>(1e-4 * diagonal);
        result.shadow_eps = eps;
        // One shadow ray per primary hit, packed at the front of its tile's range.
        Rays sr;
        for (auto* c : {&sr.org_x, &sr.org_y, &sr.org_z, &sr.dir_x, &sr.dir_y, &sr.dir_z, &sr.t_max}) c->resize(pixels);
        sr.t_min.assign(pixels, eps);
        std::vector<std::size_t> count(ntiles, 0);
        for (std::size_t i = 0; i < ntiles; ++i) {
            const std::size_t f = tiles.first[i];
            const std::size_t n = static_cast<std::size_t>(tiles.tile[i].width) * static_cast<std::size_t>(tiles.tile[i].height);
            for (std::size_t k = f; k < f + n; ++k) {
                if (object[k] == kNoObject) continue;
                const std::size_t s = f + count[i]++;
                const double th = t[k];
                const float px = static_cast<float>(double(pr.org_x[k]) + th * double(pr.dir_x[k]));
                const float py = static_cast<float>(double(pr.org_y[k]) + th * double(pr.dir_y[k]));
                const float pz = static_cast<float>(double(pr.org_z[k]) + th * double(pr.dir_z[k]));
                const double lx = light->position.x - px, ly = light->position.y - py, lz = light->position.z - pz;
                const double dist = std::sqrt(lx * lx + ly * ly + lz * lz);
                const double inv = 1.0 / dist;
                sr.org_x[s] = px, sr.org_y[s] = py, sr.org_z[s] = pz;
                sr.dir_x[s] = static_cast<float>(lx * inv);
                sr.dir_y[s] = static_cast<float>(ly * inv);
                sr.dir_z[s] = static_cast<float>(lz * inv);
                sr.t_max[s] = static_cast<float>(dist);
            }
            result.rays += count[i];
        }
        std::vector<std::uint8_t> flags(pixels, 0);
        const auto shadow_tile = [&](std::size_t i, QueryScratch& qs) {
            if (count[i] == 0) return Status::ok;
            const std::size_t f = tiles.first[i];
            QueryOptions qo = base_query;
            qo.scratch = &qs;
            return occluded(scene, sr.view(f, count[i]), OcclusionView{flags.data() + f, 1}, qo);
        };
        for (int r = 0; r < reps; ++r) {
            const auto t0 = Clock::now();
            check(for_tiles(ntiles, scratch, shadow_tile), "occluded");
            result.seconds.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
        }
        for (std::size_t i = 0; i < ntiles; ++i)
            for (std::size_t k = 0; k < count[i]; ++k) result.occluded += flags[tiles.first[i] + k];
    }

    // Checksums in pixel order: each ray's hit moved to its pixel first.
    std::vector<std::uint64_t> prim_base(info.object_primitives.size(), 0);
    for (std::size_t o = 1; o < prim_base.size(); ++o) prim_base[o] = prim_base[o - 1] + info.object_primitives[o - 1];
    std::vector<float> t_at(pixels, 0.0f);
    std::vector<std::uint64_t> prim_at(pixels, 0);
    std::vector<std::uint8_t> hit_at(pixels, 0);
    for (std::size_t k = 0; k < pixels; ++k) {
        if (object[k] == kNoObject) continue;
        const std::uint32_t p = pixel[k];
        hit_at[p] = 1;
        t_at[p] = t[k];
        prim_at[p] = (object[k] < prim_base.size() ? prim_base[object[k]] : 0) + primitive[k];
    }
    for (std::size_t p = 0; p < pixels; ++p) {
        if (!hit_at[p]) continue;
        ++result.hits;
        result.sum_t += static_cast<double>(t_at[p]);
        result.sum_prim += prim_at[p];
    }
    return result;
}

}  // namespace lanecast::cli
