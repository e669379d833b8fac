// src/render/framebuffer.hpp — the rendered image plus per-pixel primary-hit data.
//
// Linear RGB floats, row 0 at the top. `depth` keeps each pixel's primary closest-hit distance
// (0 where the primary ray missed) and `hit` whether it hit, so the statistics' primary checksum
// (hits, sum of t in double in pixel order) is computed after rendering, independent of tiling
// and threads.
#pragma once

#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lanecast {

// Large buffers are first touched by the page-fault handler, which on virtual machines costs
// ~10 us per 4 KiB page: a 1080p framebuffer (36 MB) took ~90 ms to zero, all on one thread
// before the tiles start. Asking for transparent huge pages (2 MiB) first cuts that ~10x. The
// advice is only a hint: where it is refused the buffer is an ordinary one.
template <class T>
void resize_advised(std::vector<T>& v, std::size_t n, const T& value) {
    if (v.size() == n) {
        std::fill(v.begin(), v.end(), value);
        return;
    }
    std::vector<T>().swap(v);
    v.reserve(n);
    constexpr std::uintptr_t kPage = 4096;
    const auto begin = (reinterpret_cast<std::uintptr_t>(v.data()) + kPage - 1) & ~(kPage - 1);
    const auto end = reinterpret_cast<std::uintptr_t>(v.data() + n) & ~(kPage - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    v.assign(n, value);
}

struct Framebuffer {
    int width = 0, height = 0;
    std::vector<float> rgb;          // 3 floats per pixel
    std::vector<float> depth;        // primary hit distance, 0 where missed
    std::vector<std::uint8_t> hit;   // 1 where the primary ray hit

    void resize(int w, int h) {
        width = w;
        height = h;
        const auto n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
        resize_advised(rgb, 3 * n, 0.0f);
        resize_advised(depth, n, 0.0f);
        resize_advised(hit, n, std::uint8_t{0});
    }
    std::size_t pixel_count() const noexcept { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
};

}  // namespace lanecast
