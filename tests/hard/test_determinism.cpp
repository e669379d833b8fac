// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_determinism.cpp — the default mode's promise for EVERY scene under scenes/: the
// image is bit-identical with the scalar and the SIMD backend and at 1 and 2 threads. Scenes are
// found by walking the directory (a new scene is covered without editing this file) and rendered
// at a reduced resolution (at most 80 x 60) to keep the suite fast. The generated workload scenes
// W2/W3 (64k spheres, 1.3M triangles) live in the build tree, not under scenes/, and are not
// rendered here: building their BVHs alone would take longer than this whole suite; the same code
// paths are exercised by W1 and the meshes below.
//
// Modes with hardware estimates (division=newton|estimate) differ between the backends by
// design (simd::rcp_estimate is exact in the scalar instantiation): they are held to tolerances.
#include "src/render/render_image.hpp"
#include "src/scene/acceleration.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "tests/render_fixture.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

using namespace lanecast;
using testing::same_image_bits;

namespace {

std::vector<std::string> all_scenes() {
    std::vector<std::string> out;
    const std::filesystem::path root = std::filesystem::path(LANECAST_SOURCE_DIR) / "scenes";
    for (const auto& e : std::filesystem::recursive_directory_iterator(root))
        if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

CompiledScene load_small(const std::string& path, const std::string& accuracy = "") {
    scene::Description d = scene::load_scene(path);
    const double aspect = static_cast<double>(d.image.height) / d.image.width;
    d.image.width = std::min(d.image.width, 80);
    d.image.height = std::max(1, std::min(60, static_cast<int>(std::lround(d.image.width * aspect))));
    CompiledScene s = scene::compile(d);
    if (!accuracy.empty()) s.accuracy = parse_accuracy(accuracy, s.accuracy);
    build_bvh_into(s);
    return s;
}

}  // namespace

TEST_CASE("render_image: every scene under scenes/ is bit-identical scalar vs SIMD and at 1 vs 2 threads (default mode)") {
    const std::vector<std::string> scenes = all_scenes();
    REQUIRE(scenes.size() >= 4);
    for (const std::string& path : scenes) {
        INFO("scene ", path);
        const CompiledScene s = load_small(path, "default");
        const Framebuffer simd1 = testing::render_frame(s, Backend::simd, 1);
        const Framebuffer simd2 = testing::render_frame(s, Backend::simd, 2);
        const Framebuffer scalar1 = testing::render_frame(s, Backend::scalar, 1);
        CHECK(same_image_bits(simd1, scalar1));
        CHECK(same_image_bits(simd1, simd2));
    }
}

TEST_CASE("render_image: non-default modes without estimates are bit-identical scalar vs SIMD too") {
    // division=reciprocal (one exact 1/x, then multiplies), robust and Moller-Trumbore run only
    // exactly rounded operations and report hits only inside their primitives' (padded) boxes: the
    // bitwise promise holds for them as for the default. sphere=textbook does not keep it on
    // scenes/hard/far-and-grazing.json: its discriminant error (~3u (D/r)^2 r^2 at D/r = 3e3) puts
    // phantom hits outside the sphere's bounding box, and whether a traversal tests that sphere for
    // such a ray differs between the scalar (single-ray) and the SIMD (packet) traversal, so a few
    // pixels differ. That is the textbook kernel's defect, not the traversal's.
    for (const char* scene : {"/scenes/showcase.json", "/scenes/hard/far-and-grazing.json"}) {
        for (const char* mode : {"default,division=reciprocal", "robust", "default,triangle=moller_trumbore"}) {
            INFO("scene ", std::string(scene), ", mode ", std::string(mode));
            const CompiledScene s = load_small(std::string(LANECAST_SOURCE_DIR) + scene, mode);
            CHECK(same_image_bits(testing::render_frame(s, Backend::simd, 1), testing::render_frame(s, Backend::scalar, 1)));
        }
    }
}

TEST_CASE("render_image: estimate modes stay within tolerance of the default, scalar vs SIMD") {
    const std::string path = std::string(LANECAST_SOURCE_DIR) + "/scenes/showcase.json";
    const Framebuffer reference = testing::render_frame(load_small(path, "default"), Backend::simd, 1);
    // estimate + Newton: ~full float precision, tight tolerance. The raw estimate moves hit points
    // off the surface by ~4e-4 t, more than the shadow offset: some shadow rays re-hit their own
    // surface in SIMD (acne) and not in scalar, hence the loose bound for those modes (the report,
    // docs/accuracy/, measures the image error they cost).
    const std::vector<std::pair<std::string, double>> modes{
        {"default,division=newton", 2e-3}, {"default,division=estimate", 0.15}, {"fast", 0.15}};
    for (const auto& entry : modes) {
        // Named variables, not a structured binding: doctest's INFO captures them in a lambda.
        const std::string& mode = entry.first;
        const double tolerance = entry.second;
        const CompiledScene s = load_small(path, mode);
        const Framebuffer simd = testing::render_frame(s, Backend::simd, 1);
        const Framebuffer scalar = testing::render_frame(s, Backend::scalar, 1);
        // Determinism of the mode itself: threads never change an image.
        CHECK(same_image_bits(simd, testing::render_frame(s, Backend::simd, 2)));
        double se = 0;
        std::size_t hit_diff = 0;
        for (std::size_t i = 0; i < simd.rgb.size(); ++i) se += std::pow(double(simd.rgb[i]) - scalar.rgb[i], 2);
        for (std::size_t i = 0; i < simd.hit.size(); ++i) hit_diff += simd.hit[i] != reference.hit[i];
        const double rmse = std::sqrt(se / static_cast<double>(simd.rgb.size()));
        INFO("mode ", std::string(mode), ": RMSE scalar vs SIMD ", rmse, ", primary hit/miss differences vs default ", hit_diff, " of ",
             simd.hit.size());
        CHECK(rmse <= tolerance);
        CHECK(hit_diff <= simd.hit.size() / 100);
    }
}
