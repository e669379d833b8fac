// SPDX-License-Identifier: Apache-2.0
// tests/test_render.cpp — image-level contracts: scalar == SIMD bit for bit, 1 == 2 threads bit
// for bit, no NaN in pixels, and W1's primary checksum equal to docs/workloads.md.
#include "src/render/render_image.hpp"
#include "src/render/trace_workload.hpp"
#include "src/scene/acceleration.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "tests/render_fixture.hpp"
#include "tests/isa.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <string>

using namespace lanecast;
using testing::same_bits;

namespace {

CompiledScene load_compiled(const std::string& relative, int width = 0, int height = 0) {
    scene::Description d = scene::load_scene(std::string(LANECAST_SOURCE_DIR) + "/" + relative);
    if (width > 0) d.image.width = width;
    if (height > 0) d.image.height = height;
    CompiledScene s = scene::compile(d);
    build_bvh_into(s);
    return s;
}

template <class A, class B>
std::size_t count_different(const A& a, const B& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) n += std::memcmp(&a[i], &b[i], sizeof(float)) != 0;
    return n;
}

}  // namespace

TEST_CASE("render_image: the showcase is bit-identical with the scalar and the SIMD backend, every ISA") {
    const CompiledScene s = load_compiled("scenes/showcase.json");
    const Framebuffer scalar_fb = testing::render_frame(s, Backend::scalar, 2);
    test::for_each_isa([&](platform::Isa) {
        const Framebuffer simd_fb = testing::render_frame(s, Backend::simd, 2);
        INFO("differing channel values: ", count_different(simd_fb.rgb, scalar_fb.rgb));
        CHECK(same_bits(simd_fb.rgb, scalar_fb.rgb));
        CHECK(same_bits(simd_fb.depth, scalar_fb.depth));
        CHECK(simd_fb.hit == scalar_fb.hit);
    });
}

TEST_CASE("render_image: the scalar ISA renders with the scalar kernels, and an unknown ISA changes nothing") {
    const CompiledScene s = load_compiled("scenes/showcase.json", 61, 37);
    const Framebuffer scalar_fb = testing::render_frame(s, Backend::scalar, 1);
    const platform::Isa before = platform::active_isa();
    CHECK(platform::select_isa("avx1024") == platform::IsaChoice::unknown);
    CHECK(platform::active_isa() == before);
    REQUIRE(platform::select_isa("scalar") == platform::IsaChoice::ok);
    const Framebuffer fb = testing::render_frame(s, Backend::simd, 1);
    CHECK(same_bits(fb.rgb, scalar_fb.rgb));
    CHECK(platform::select_isa("auto") == platform::IsaChoice::ok);
    CHECK(platform::active_isa() == platform::best_isa());
    CHECK(platform::best_isa() == (platform::isa_runs(platform::Isa::avx512) ? platform::Isa::avx512 : platform::Isa::avx2));
}

TEST_CASE("render_image: the showcase is bit-identical at 1 and 2 threads") {
    const CompiledScene s = load_compiled("scenes/showcase.json");
    const Framebuffer one = testing::render_frame(s, Backend::simd, 1);
    const Framebuffer two = testing::render_frame(s, Backend::simd, 2);
    CHECK(same_bits(one.rgb, two.rgb));
    CHECK(same_bits(one.depth, two.depth));
}

TEST_CASE("render_image: odd image sizes (partial tiles and packets) match between backends, every ISA") {
    const CompiledScene s = load_compiled("scenes/showcase.json", 61, 37);
    const Framebuffer scalar_fb = testing::render_frame(s, Backend::scalar, 1);
    test::for_each_isa([&](platform::Isa) {
        const Framebuffer simd_fb = testing::render_frame(s, Backend::simd, 2);
        CHECK(simd_fb.width == 61);
        CHECK(same_bits(simd_fb.rgb, scalar_fb.rgb));
    });
}

TEST_CASE("render_image: every pixel of the showcase is finite and non-negative, and shading is not flat") {
    const CompiledScene s = load_compiled("scenes/showcase.json", 240, 135);
    const Framebuffer fb = testing::render_frame(s, Backend::simd, 2);
    float lo = 1e30f, hi = -1e30f;
    for (float v : fb.rgb) {
        REQUIRE(std::isfinite(v));
        CHECK(v >= 0.0f);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    CHECK(hi - lo > 0.5f);
}

TEST_CASE("trace_workload: W1 primary rays reproduce docs/workloads.md's checksum") {
    const CompiledScene s = load_compiled("scenes/bench/w1-sphere-grid.json");
    REQUIRE(s.width == 1920);
    REQUIRE(s.height == 1080);
    TraceOptions o;
    o.repeat = 1;
    o.threads = 2;
    const TraceResult r = trace_workload(s, o);
    CHECK(r.rays == 2073600u);
    CHECK(r.hits == 1123680u);
    const double expected_sum_t = 26694329.220737457;
    CHECK(std::fabs(r.sum_t - expected_sum_t) / expected_sum_t <= 1e-6);
    CHECK(r.sum_prim == 570955566u);
}
