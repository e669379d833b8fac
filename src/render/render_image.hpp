// SPDX-License-Identifier: Apache-2.0
// src/render/render_image.hpp — the optional helper that renders a whole image on N threads.
//
// Tiles (kTileSize square) are scheduled with oneTBB inside a task_arena of exactly `threads`
// threads, so --threads bounds every thread used. Each tile writes only its own pixels, and all
// randomness is per pixel, so the image is bit-identical at any thread count. Embedders who
// schedule their own threads call render_tile() directly instead.
#pragma once

#include "src/render/render_tile.hpp"

#include <functional>

namespace lanecast {

struct RenderOptions {
    Backend backend = Backend::simd;
    int threads = 1;
    // Called from worker threads as tiles finish (done, total); must be thread-safe.
    std::function<void(std::size_t, std::size_t)> progress;
};

// Renders the whole image into fb (resized to the scene's size); returns the ray counts.
RayCounts render_image(const CompiledScene& scene, const RenderOptions& options, Framebuffer& fb);

// Hardware threads available (what --threads 0 means).
int default_thread_count() noexcept;

}  // namespace lanecast
