// SPDX-License-Identifier: Apache-2.0
// tests/test_budget.cpp — the resource budgets of src/scene/budget.hpp: sizes as the command line
// reads them, and the ray estimate an upper bound of what a render really traces.
#include "src/render/render_image.hpp"
#include "src/scene/acceleration.hpp"
#include "src/scene/budget.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

using namespace lanecast;

TEST_CASE("parse_size: bytes and binary multiples; anything else is refused") {
    CHECK(scene::parse_size("123") == 123u);
    CHECK(scene::parse_size("512M") == 512ull << 20);
    CHECK(scene::parse_size("4G") == 4ull << 30);
    CHECK(scene::parse_size("4GiB") == 4ull << 30);
    CHECK(scene::parse_size("1.5g") == 3ull << 29);
    CHECK(scene::parse_size("2K") == 2048u);
    CHECK(scene::parse_size("1T") == 1ull << 40);
    for (const char* bad : {"", "0", "M", "12X", "-1", "4G4", "1e9", "99999999999T"})
        CHECK_MESSAGE(!scene::parse_size(bad), "accepted: " << bad);
}

TEST_CASE("format_bytes: three significant digits in binary units") {
    CHECK(scene::format_bytes(812) == "812 bytes");
    CHECK(scene::format_bytes(1536) == "1.50 KiB");
    CHECK(scene::format_bytes(3.0 * (1ull << 30)) == "3.00 GiB");
    CHECK(scene::format_bytes(700.0 * (1 << 20)) == "700 MiB");
}

TEST_CASE("estimated_rays: never below the rays a render traces (every effect scene and the showcase)") {
    const std::filesystem::path root(LANECAST_SOURCE_DIR);
    std::vector<std::filesystem::path> scenes{root / "scenes/showcase.json"};
    for (const auto& entry : std::filesystem::directory_iterator(root / "scenes/effects"))
        if (entry.path().extension() == ".json") scenes.push_back(entry.path());
    REQUIRE(scenes.size() > 5);
    for (const auto& path : scenes) {
        INFO("scene: " << path.string());
        scene::Limits limits = scene::default_limits();
        limits.width = 36, limits.height = 20;  // partial tiles on both axes
        const scene::Description d = scene::load_scene(path.string(), limits);
        const scene::RayEstimate estimate = scene::estimated_rays(d, d.image.width, d.image.height);
        CompiledScene s = scene::compile(d);
        build_bvh_into(s);
        Framebuffer fb;
        const RayCounts counts = render_image(s, RenderOptions{}, fb);
        CHECK(static_cast<double>(counts.total()) <= estimate.rays);
        CHECK(static_cast<double>(counts.primary) <= estimate.camera_rays);
    }
}

TEST_CASE("load_scene: --max-rays below a scene's estimate refuses it, naming the knobs") {
    scene::Limits limits = scene::default_limits();
    limits.max_rays = 1000;
    const std::string path = std::string(LANECAST_SOURCE_DIR) + "/scenes/effects/area-light.json";
    try {
        (void)scene::load_scene(path, limits);
        FAIL("the scene loaded");
    } catch (const scene::SceneError& e) {
        const std::string m = e.message();
        CHECK(m.find("over the budget of 1000 (--max-rays)") != std::string::npos);
        CHECK(m.find("samples_per_pixel") != std::string::npos);
        CHECK(m.find("max_depth") != std::string::npos);
    }
}
