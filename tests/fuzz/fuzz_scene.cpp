// SPDX-License-Identifier: Apache-2.0
// tests/fuzz/fuzz_scene.cpp — libFuzzer harness: bytes -> lanecast::scene::parse_scene ->
// compile -> build_bvh_into -> a tiny render.
//
// The scene is named "fuzz.json", so the files it references (meshes, height maps) resolve
// against the working directory (.ci/fuzz.sh runs it in scenes/). Before rendering, the image is
// clamped to 8 x 8 pixels, pixel samples to 1 and area-light samples to 4, so an execution stays
// short whatever the input asks for; the loader and compile still see the input as written.
// SceneError is the documented outcome for a bad scene. A finding is a crash, a sanitizer report,
// any other exception, or a non-finite value in the framebuffer (colour or depth).
#include "src/render/render_image.hpp"
#include "src/scene/acceleration.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string_view>

namespace {

constexpr int kMaxSide = 8;
constexpr int kMaxLightSamples = 4;

void render_tiny(lanecast::CompiledScene& scene) {
    scene.width = std::clamp(scene.width, 1, kMaxSide);
    scene.height = std::clamp(scene.height, 1, kMaxSide);
    scene.samples_per_pixel = 1;
    for (lanecast::Light& light : scene.lights.lights) light.samples = std::clamp(light.samples, 1, kMaxLightSamples);
    lanecast::build_bvh_into(scene);
    lanecast::RenderOptions options;
    options.threads = 1;
    lanecast::Framebuffer fb;
    lanecast::render_image(scene, options, fb);
    const std::size_t pixels = static_cast<std::size_t>(fb.width) * static_cast<std::size_t>(fb.height);
    for (std::size_t i = 0; i < 3 * pixels; ++i)
        if (!std::isfinite(fb.rgb[i])) lanecast::fuzz::unexpected_exception("fuzz_scene", "non-finite colour in the framebuffer");
    for (std::size_t i = 0; i < pixels; ++i)
        if (!std::isfinite(fb.depth[i])) lanecast::fuzz::unexpected_exception("fuzz_scene", "non-finite depth in the framebuffer");
}

// A memory budget far below the machine's, so that an input's geometry is refused before it is
// built rather than built slowly under the sanitizers (a height field or patch over 256 MiB is the
// loader's refusal path, which is what the harness exercises); the default ray budget.
const lanecast::scene::Limits kLimits{256ull << 20, lanecast::scene::kDefaultMaxRays, 0, 0};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const lanecast::scene::Description description = lanecast::scene::parse_scene(text, "fuzz.json", kLimits);
        lanecast::CompiledScene scene = lanecast::scene::compile(description);
        render_tiny(scene);
    } catch (const lanecast::scene::SceneError&) {
    } catch (const std::exception& e) {
        lanecast::fuzz::unexpected_exception("fuzz_scene", e.what());
    }
    return 0;
}
