// SPDX-License-Identifier: Apache-2.0
// src/render/render_image.cpp — tile scheduling with oneTBB.
#include "src/render/render_image.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <atomic>
#include <vector>

namespace lanecast {

int default_thread_count() noexcept { return oneapi::tbb::info::default_concurrency(); }

RayCounts render_image(const CompiledScene& scene, const RenderOptions& options, Framebuffer& fb) {
    fb.resize(scene.width, scene.height);
    std::vector<Tile> tiles;
    for (int y = 0; y < scene.height; y += kTileSize)
        for (int x = 0; x < scene.width; x += kTileSize)
            tiles.push_back({x, y, std::min(kTileSize, scene.width - x), std::min(kTileSize, scene.height - y)});

    // Ray counts are integer sums, so per-thread totals give the same result at any thread count
    // (and need no serially zeroed per-tile array).
    oneapi::tbb::enumerable_thread_specific<RayCounts> counts;
    oneapi::tbb::enumerable_thread_specific<TileScratch> scratch;
    std::atomic<std::size_t> done{0};
    const int threads = options.threads > 0 ? options.threads : default_thread_count();
    oneapi::tbb::task_arena arena(threads);
    arena.execute([&] {
        oneapi::tbb::parallel_for(oneapi::tbb::blocked_range<std::size_t>(0, tiles.size(), 4),
                                  [&](const oneapi::tbb::blocked_range<std::size_t>& r) {
                                      TileScratch& s = scratch.local();
                                      RayCounts& c = counts.local();
                                      for (std::size_t t = r.begin(); t != r.end(); ++t) {
                                          // First touch of the tile's framebuffer pages, on this thread.
                                          fb.clear_rect(tiles[t].x0, tiles[t].y0, tiles[t].width, tiles[t].height);
                                          render_tile(scene, options.backend, tiles[t], fb, s, c);
                                          const std::size_t d = done.fetch_add(1) + 1;
                                          if (options.progress) options.progress(d, tiles.size());
                                      }
                                  });
    });
    RayCounts total;
    for (const RayCounts& c : counts) total += c;
    return total;
}

}  // namespace lanecast
