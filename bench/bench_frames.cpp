// SPDX-License-Identifier: Apache-2.0
// bench/bench_frames.cpp — whole-frame throughput: W1's primary rays, the showcase render, and
// the tessellated surfaces (scenes/heightfield.json: 131,072 smooth-shaded triangles of a height
// map; scenes/patches.json: 11 bicubic patches, intersected directly and, in
// BM_RenderPatchesTessellated, all tessellated), a blob of N = 100 to 10,000 exponential
// components at one density seen through the same window (BM_RenderBlobCloud: its cost per ray
// should not grow with N, the blob being cut into cells), and the PNG encoding of a W1 frame at
// 1920 x 1080 per zlib level and row filter (counter `bytes`: the file's size), from which
// src/io/png_output.hpp's kPngCompression is chosen (encoder, level and filter).
//
// Google Benchmark over the two backends (the same kernels at float and at simd::floatv), one
// thread, on the committed scene files. items/s = rays/s: primary rays for the W1 trace (as
// docs/workloads.md times them: fill the ray SoA per 8x8 tile, trace, store t/prim/normal), all rays
// (primary + shadow) for the showcase render.
#include "src/io/png_output.hpp"
#include "src/render/render_image.hpp"
#include "src/render/trace_workload.hpp"
#include "src/scene/acceleration.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"

#include <benchmark/benchmark.h>

#include <fstream>
#include <iterator>
#include <random>
#include <string>

using namespace lanecast;

namespace {

CompiledScene load(const char* relative) {
    CompiledScene s = scene::compile(scene::load_scene(std::string(LANECAST_SOURCE_DIR) + "/" + relative));
    build_bvh_into(s);
    return s;
}

template <Backend B>
void BM_TraceW1Primary(benchmark::State& state) {
    static const CompiledScene scene = load("scenes/bench/w1-sphere-grid.json");
    TraceOptions o;
    o.backend = B;
    o.repeat = 1;
    std::uint64_t rays = 0;
    for (auto _ : state) {
        const TraceResult r = trace_workload(scene, o);
        benchmark::DoNotOptimize(r.sum_t);
        rays += r.rays;
        state.SetIterationTime(r.seconds.front());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(rays));
}

void render_rays(benchmark::State& state, const CompiledScene& scene, Backend backend) {
    RenderOptions o;
    o.backend = backend;
    o.threads = 1;
    Framebuffer fb;
    std::uint64_t rays = 0;
    for (auto _ : state) {
        rays += render_image(scene, o, fb).total();
        benchmark::DoNotOptimize(fb.rgb.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(rays));
}

template <Backend B>
void BM_RenderShowcase(benchmark::State& state) {
    static const CompiledScene scene = load("scenes/showcase.json");
    render_rays(state, scene, B);
}

template <Backend B>
void BM_RenderHeightField(benchmark::State& state) {
    static const CompiledScene scene = load("scenes/heightfield.json");
    render_rays(state, scene, B);
}

template <Backend B>
void BM_RenderPatches(benchmark::State& state) {
    static const CompiledScene scene = load("scenes/patches.json");
    render_rays(state, scene, B);
}

// scenes/patches.json with every patch tessellated (the default tolerance, 1e-3 of a patch's
// size, where no grid is given): the other side of BM_RenderPatches, whose patches are
// intersected directly, in the same run.
template <Backend B>
void BM_RenderPatchesTessellated(benchmark::State& state) {
    static const CompiledScene scene = [] {
        const std::string path = std::string(LANECAST_SOURCE_DIR) + "/scenes/patches.json";
        std::ifstream in(path);
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::string from = "\"type\": \"bicubic_patch\"", to = from + ", \"method\": \"tessellated\"";
        for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
            text.replace(at, from.size(), to);
        CompiledScene s = scene::compile(scene::parse_scene(text, path));
        build_bvh_into(s);
        return s;
    }();
    state.counters["triangles"] = static_cast<double>(table_of<TriangleKind>(scene.tables).count);
    render_rays(state, scene, B);
}

// A square slab of N exponential spheres (radius 0.12 to 0.2, 25 per unit of area, seeded)
// whose side grows as sqrt(N), under a camera that sees the same central 2 x 1.2 units of it
// from above (inside the slab of the smallest N).
std::string blob_cloud_scene(int n) {
    const double side = std::sqrt(n / 25.0);
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> u(0, 1);
    std::string comps;
    for (int k = 0; k < n; ++k) {
        comps += (k ? "," : "") + std::string("{\"center\":[") + std::to_string((u(rng) - 0.5) * side) + "," +
                 std::to_string(u(rng) * 0.3) + "," + std::to_string((u(rng) - 0.5) * side) + "],\"radius\":" +
                 std::to_string(0.12 + 0.08 * u(rng)) + "}";
    }
    return R"({"lanecast": 1, "image": {"width": 320, "height": 192},
      "camera": {"eye": [0, 1.6, -0.5], "target": [0, 0, 0], "fov": 40},
      "materials": {"m": {"color": [0.8, 0.7, 0.5], "ks": 0.4}},
      "lights": [{"type": "point", "position": [-3, 8, -4]}],
      "objects": [{"type": "blob", "field": "exponential", "threshold": 0.5, "material": "m", "components": [)" +
           comps + "]}]}";
}

template <Backend B>
void BM_RenderBlobCloud(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    CompiledScene scene = scene::compile(scene::parse_scene(blob_cloud_scene(n), "blob cloud"));
    build_bvh_into(scene);
    state.counters["cells"] = static_cast<double>(table_of<BlobKind>(scene.tables).count);
    render_rays(state, scene, B);
}

// Args: encoder (PngDeflater: 0 libdeflate, 1 zlib through libpng), level, row filter (PngFilter:
// 0 none, 1 sub, 2 up, 3 paeth, 4 adaptive).
void BM_EncodePngW1Frame(benchmark::State& state) {
    static const Framebuffer frame = [] {
        CompiledScene scene = load("scenes/bench/w1-sphere-grid.json");
        scene.width = 1920, scene.height = 1080;
        RenderOptions o;
        o.threads = 1;
        Framebuffer fb;
        render_image(scene, o, fb);
        return fb;
    }();
    const PngCompression compression{static_cast<int>(state.range(1)), static_cast<PngFilter>(state.range(2)),
                                     static_cast<PngDeflater>(state.range(0))};
    std::size_t bytes = 0;
    for (auto _ : state) {
        const std::vector<unsigned char> png =
            encode_png(frame.rgb.data(), frame.width, frame.height, "w1.png", std::nullopt, compression);
        bytes = png.size();
        benchmark::DoNotOptimize(png.data());
    }
    state.counters["bytes"] = static_cast<double>(bytes);
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * frame.width * frame.height * 3);
}

}  // namespace

// W1: the timed region is the tracing itself (the rays' set-up is outside, as for Embree).
BENCHMARK_TEMPLATE(BM_TraceW1Primary, Backend::scalar)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_TraceW1Primary, Backend::simd)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_RenderShowcase, Backend::scalar)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_RenderShowcase, Backend::simd)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_RenderHeightField, Backend::scalar)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_RenderHeightField, Backend::simd)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_RenderPatches, Backend::scalar)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_RenderPatches, Backend::simd)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_RenderPatchesTessellated, Backend::simd)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_RenderBlobCloud, Backend::simd)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK(BM_EncodePngW1Frame)->ArgsProduct({{1}, {1, 2, 3, 6}, {0, 1, 2, 3, 4}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodePngW1Frame)->ArgsProduct({{0}, {1, 2, 4, 6}, {0, 2, 3}})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
