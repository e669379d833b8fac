// src/render/framebuffer.hpp — the rendered image plus per-pixel primary-hit data.
//
// Linear RGB floats, row 0 at the top. `depth` keeps each pixel's primary closest-hit distance
// (0 where the primary ray missed) and `hit` whether it hit, so the statistics' primary checksum
// (hits, sum of t in double in pixel order) is computed after rendering, independent of tiling
// and threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lanecast {

struct Framebuffer {
    int width = 0, height = 0;
    std::vector<float> rgb;          // 3 floats per pixel
    std::vector<float> depth;        // primary hit distance, 0 where missed
    std::vector<std::uint8_t> hit;   // 1 where the primary ray hit

    void resize(int w, int h) {
        width = w;
        height = h;
        const auto n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
        rgb.assign(3 * n, 0.0f);
        depth.assign(n, 0.0f);
        hit.assign(n, 0);
    }
    std::size_t pixel_count() const noexcept { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
};

}  // namespace lanecast
