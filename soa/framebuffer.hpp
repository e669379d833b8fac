// SPDX-License-Identifier: Apache-2.0
// soa/framebuffer.hpp — the rendered image plus per-pixel primary-hit data.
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
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace lanecast {

// The renderer fills the framebuffer in square tiles of kTileSize pixels (src/render/render_tile.hpp);
// the memory budget (src/scene/budget.cpp) counts them. 8 x 8 pixels: 8 packets of one row each.
inline constexpr int kTileSize = 8;

// Large buffers are first touched by the page-fault handler, which on virtual machines costs
// ~10 us per 4 KiB page: value-initialising a 1080p framebuffer (46 MB) took ~90 ms on ONE
// thread before the tiles start (~21 ms with transparent huge pages, still a tenth of a W3
// render, and serial). So the buffers are allocated without initialisation
// (UninitializedAllocator) and with the huge-page hint, and render_image() has every tile clear
// its own pixels first: the pages are first touched by the tiles, in parallel, and no pixel is
// ever read before a tile has written it. The advice is only a hint: where it is refused the
// buffer is an ordinary one.
template <class T>
struct UninitializedAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = UninitializedAllocator<U>;
    };
    UninitializedAllocator() noexcept = default;
    template <class U>
    UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;  // default-initialisation: no store for scalars
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};
template <class T>
using PixelBuffer = std::vector<T, UninitializedAllocator<T>>;

// n elements of unspecified value, in memory advised for huge pages.
template <class T>
void allocate_advised(PixelBuffer<T>& v, std::size_t n) {
    if (v.size() == n) return;
    PixelBuffer<T>().swap(v);
    v.reserve(n);
    constexpr std::uintptr_t kPage = 4096;
    const auto begin = (reinterpret_cast<std::uintptr_t>(v.data()) + kPage - 1) & ~(kPage - 1);
    const auto end = reinterpret_cast<std::uintptr_t>(v.data() + n) & ~(kPage - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    v.resize(n);
}

struct Framebuffer {
    int width = 0, height = 0;
    PixelBuffer<float> rgb;          // 3 floats per pixel
    PixelBuffer<float> depth;        // primary hit distance, 0 where missed
    PixelBuffer<std::uint8_t> hit;   // 1 where the primary ray hit
    // Memory per pixel (the scene's memory estimate, src/scene/budget.cpp): rgb, depth, hit.
    static constexpr std::size_t kBytesPerPixel = 3 * sizeof(float) + sizeof(float) + sizeof(std::uint8_t);

    // Sizes the buffers for w x h pixels; their contents are unspecified until clear_rect() or a
    // tile writes them (render_image() does both for every pixel).
    void resize(int w, int h) {
        width = w;
        height = h;
        const auto n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
        allocate_advised(rgb, 3 * n);
        allocate_advised(depth, n);
        allocate_advised(hit, n);
    }
    // Zeroes the pixels of the rectangle [x0, x0 + w) x [y0, y0 + h).
    void clear_rect(int x0, int y0, int w, int h) noexcept {
        for (int y = y0; y < y0 + h; ++y) {
            const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x0);
            const std::size_t n = static_cast<std::size_t>(w);
            std::fill_n(rgb.begin() + static_cast<std::ptrdiff_t>(3 * row), 3 * n, 0.0f);
            std::fill_n(depth.begin() + static_cast<std::ptrdiff_t>(row), n, 0.0f);
            std::fill_n(hit.begin() + static_cast<std::ptrdiff_t>(row), n, std::uint8_t{0});
        }
    }
    std::size_t pixel_count() const noexcept { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
};

}  // namespace lanecast
