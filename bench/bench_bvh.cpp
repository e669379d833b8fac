// SPDX-License-Identifier: Apache-2.0
// bench/bench_bvh.cpp — BVH build and traversal on docs/workloads.md's W1-W4 (Google Benchmark).
//
// BM_closest / BM_occluded: the whole image's primary rays (closest hit) or shadow rays (any hit)
// through trace_closest / trace_occluded in 8x8 tiles, templated over the lane type (float: the
// scalar backend, simd::floatv: SIMD) and parameterised by workload (0..3 = W1..W4) and traversal
// (0 tile, 1 packet, 2 single ray; the scalar backend always runs single rays). Items/s = rays/s. BM_build: build_bvh on each workload's primitives
// (in the caller's TBB arena, i.e. all hardware threads). Scenes are loaded once per process.
// The W2/W3 scene files are generated into the build tree (target workload_scenes).
#include "src/accel/bvh.hpp"
#include "src/render/camera.hpp"
#include "src/render/trace.hpp"
#include "src/scene/acceleration.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace lanecast;

struct Workload {
    CompiledScene scene;
    Vec3<float> org;
    std::vector<float> dx, dy, dz;  // primary directions, pixel order
    // Shadow rays of the primary hits (docs/workloads.md's formula), per pixel; has = 0 where missed.
    std::vector<std::uint8_t> has;
    std::vector<float> sx, sy, sz, sdx, sdy, sdz, stmax;
    float eps = 0;
    std::size_t shadow_rays = 0;
};

std::string workload_path(int w) {
    switch (w) {
        case 0: return std::string(LANECAST_SOURCE_DIR) + "/scenes/bench/w1-sphere-grid.json";
        case 1: return std::string(LANECAST_WORKLOAD_DIR) + "/w2-random-spheres-64k.json";
        case 2: return std::string(LANECAST_WORKLOAD_DIR) + "/w3-icosphere-1.3M.json";
        default: return std::string(LANECAST_SOURCE_DIR) + "/scenes/bench/w4-2cylinder-engine.json";
    }
}

template <class V>
void trace_primary_image(const Workload& w, Traversal mode, RaySoA& rays, HitSoA& hits, std::vector<float>* t_out) {
    const int width = w.scene.width, height = w.scene.height;
    rays.resize(64);
    hits.resize(64);
    for (int ty = 0; ty < height; ty += 8)
        for (int tx = 0; tx < width; tx += 8) {
            for (int k = 0; k < 64; ++k) {
                const std::size_t p = std::size_t(ty + k / 8) * std::size_t(width) + std::size_t(tx + k % 8);
                rays.set(std::size_t(k), w.org, {w.dx[p], w.dy[p], w.dz[p]}, 0.0f, std::numeric_limits<float>::infinity());
            }
            trace_closest<V>(w.scene, rays, hits, mode);
            for (int k = 0; k < 64; ++k) {
                const std::size_t p = std::size_t(ty + k / 8) * std::size_t(width) + std::size_t(tx + k % 8);
                if (t_out) (*t_out)[p] = hits.is_hit(std::size_t(k)) ? hits.t[std::size_t(k)] : -1.0f;
            }
            benchmark::DoNotOptimize(hits.t.data());
        }
}

const Workload& workload(int id) {
    static std::map<int, std::unique_ptr<Workload>> cache;
    auto& slot = cache[id];
    if (slot) return *slot;
    slot = std::make_unique<Workload>();
    Workload& w = *slot;
    w.scene = scene::compile(scene::load_scene(workload_path(id)));
    build_bvh_into(w.scene);
    const CameraBasis cam = make_camera(w.scene.camera, w.scene.width, w.scene.height);
    w.org = camera_origin(cam);
    const std::size_t n = std::size_t(w.scene.width) * std::size_t(w.scene.height);
    w.dx.resize(n), w.dy.resize(n), w.dz.resize(n);
    for (int y = 0; y < w.scene.height; ++y)
        for (int x = 0; x < w.scene.width; ++x) {
            const Vec3<float> d = primary_direction(cam, x, y);
            const std::size_t p = std::size_t(y) * std::size_t(w.scene.width) + std::size_t(x);
            w.dx[p] = d.x, w.dy[p] = d.y, w.dz[p] = d.z;
        }
    std::vector<float> t(n);
    RaySoA rays;
    HitSoA hits;
    trace_primary_image<simd::floatv>(w, Traversal::packet, rays, hits, &t);
    w.eps = static_cast<float>(1e-4 * w.scene.bounds.diagonal());
    const Light* light = nullptr;
    for (const Light& l : w.scene.lights.lights)
        if (l.type != LightType::directional) {
            light = &l;
            break;
        }
    w.has.assign(n, 0);
    for (auto* c : {&w.sx, &w.sy, &w.sz, &w.sdx, &w.sdy, &w.sdz, &w.stmax}) c->assign(n, 0.0f);
    for (std::size_t p = 0; p < n && light; ++p) {
        if (t[p] < 0) continue;
        const double tp = t[p];
        const float px = float(double(w.org.x) + tp * double(w.dx[p]));
        const float py = float(double(w.org.y) + tp * double(w.dy[p]));
        const float pz = float(double(w.org.z) + tp * double(w.dz[p]));
        const double lx = double(light->position.x) - px, ly = double(light->position.y) - py,
                     lz = double(light->position.z) - pz;
        const double dist = std::sqrt(lx * lx + ly * ly + lz * lz), inv = 1.0 / dist;
        w.has[p] = 1;
        w.sx[p] = px, w.sy[p] = py, w.sz[p] = pz;
        w.sdx[p] = float(lx * inv), w.sdy[p] = float(ly * inv), w.sdz[p] = float(lz * inv);
        w.stmax[p] = float(dist);
        ++w.shadow_rays;
    }
    return w;
}

Traversal traversal_of(std::int64_t arg) {
    return arg == 0 ? Traversal::tile : (arg == 1 ? Traversal::packet : Traversal::single);
}

template <class V>
void BM_closest(benchmark::State& state) {
    const Workload& w = workload(static_cast<int>(state.range(0)));
    const Traversal mode = traversal_of(state.range(1));
    RaySoA rays;
    HitSoA hits;
    for (auto _ : state) trace_primary_image<V>(w, mode, rays, hits, nullptr);
    state.SetItemsProcessed(state.iterations() * std::int64_t(w.dx.size()));
}

template <class V>
void BM_occluded(benchmark::State& state) {
    const Workload& w = workload(static_cast<int>(state.range(0)));
    const Traversal mode = traversal_of(state.range(1));
    const int width = w.scene.width, height = w.scene.height;
    RaySoA rays;
    AlignedVector<std::int32_t> occ(64);
    for (auto _ : state) {
        for (int ty = 0; ty < height; ty += 8)
            for (int tx = 0; tx < width; tx += 8) {
                std::size_t n = 0;
                std::size_t pix[64];
                for (int k = 0; k < 64; ++k) {
                    const std::size_t p = std::size_t(ty + k / 8) * std::size_t(width) + std::size_t(tx + k % 8);
                    if (w.has[p]) pix[n++] = p;
                }
                if (n == 0) continue;
                rays.resize(n);
                for (std::size_t k = 0; k < n; ++k) {
                    const std::size_t p = pix[k];
                    rays.set(k, {w.sx[p], w.sy[p], w.sz[p]}, {w.sdx[p], w.sdy[p], w.sdz[p]}, w.eps, w.stmax[p]);
                }
                trace_occluded<V>(w.scene, rays, occ, mode);
                benchmark::DoNotOptimize(occ.data());
            }
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(w.shadow_rays));
}

void BM_build(benchmark::State& state) {
    const Workload& w = workload(static_cast<int>(state.range(0)));
    std::size_t prims = 0;
    for (auto _ : state) {
        const Bvh bvh = build_bvh(w.scene.tables);
        prims = bvh.stats.primitives;
        benchmark::DoNotOptimize(bvh.nodes.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(prims));
}

void workload_args(benchmark::internal::Benchmark* b) {
    for (int w = 0; w < 4; ++w)
        for (int mode = 0; mode < 3; ++mode) b->Args({w, mode});
    b->ArgNames({"workload", "traversal"})->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK_TEMPLATE(BM_closest, float)->Apply(workload_args);
BENCHMARK_TEMPLATE(BM_closest, simd::floatv)->Apply(workload_args);
BENCHMARK_TEMPLATE(BM_occluded, float)->Apply(workload_args);
BENCHMARK_TEMPLATE(BM_occluded, simd::floatv)->Apply(workload_args);
BENCHMARK(BM_build)->DenseRange(0, 3)->ArgName("workload")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
