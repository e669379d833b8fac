// SPDX-License-Identifier: Apache-2.0
// lanecast/render.hpp — render a committed scene into the caller's pixels.
//
// render_tile() renders one rectangle on the caller's thread (embedders who schedule their own
// threads call it per tile); render_image() renders the whole image on a thread count of the
// caller's choosing. Every pixel's randomness (jitter, area-light samples) is a hash of the
// pixel, so the image is bit-identical at any tiling, thread count and backend. camera_rays()
// hands out the primary rays themselves, for a caller who traces them with query.hpp.
#pragma once

#include "lanecast/export.hpp"
#include "lanecast/scene.hpp"
#include "lanecast/types.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

namespace lanecast {

enum class PixelFormat {
    rgb_f32,     // 3 floats per pixel, linear radiance (may exceed 1)
    rgba_f32,    // 4 floats, alpha 1 where the primary ray hit something, 0 where it missed
    rgb8_srgb,   // 3 bytes, sRGB-encoded, clamped to [0, 1] (as the PNG output)
    rgba8_srgb,  // 4 bytes, alpha 255 where the primary ray hit, 0 where it missed
};
LANECAST_API std::size_t bytes_per_pixel(PixelFormat f) noexcept;

// The caller's pixels: pixel (x, y) of the image lives at
//   data + (y - origin_y) * row_stride + (x - origin_x) * bytes_per_pixel(format).
// For a whole-image buffer the origin is (0, 0); for a buffer holding one tile, the tile's
// corner. row_stride is in bytes (at least width * bytes_per_pixel).
struct ImageView {
    void* data = nullptr;
    std::size_t row_stride = 0;
    PixelFormat format = PixelFormat::rgb_f32;
    int origin_x = 0, origin_y = 0;
};

// Optional per-pixel data of the primary rays, addressed as ImageView is (stride in bytes):
// depth = the closest hit's distance (0 where the primary ray missed), hit = 1 or 0.
struct PrimaryView {
    float* depth = nullptr;
    std::size_t depth_row_stride = 0;
    std::uint8_t* hit = nullptr;
    std::size_t hit_row_stride = 0;
    int origin_x = 0, origin_y = 0;
};

struct RenderScratchData;  // private
// Working memory of render_tile, reused from tile to tile (one per thread; about a megabyte,
// independent of the image size). It allocates on first use.
class LANECAST_API RenderScratch {
public:
    RenderScratch();
    ~RenderScratch();
    RenderScratch(RenderScratch&&) noexcept;
    RenderScratch& operator=(RenderScratch&&) noexcept;
    RenderScratch(const RenderScratch&) = delete;
    RenderScratch& operator=(const RenderScratch&) = delete;
    RenderScratchData& data() noexcept { return *data_; }

private:
    std::unique_ptr<RenderScratchData> data_;
};

struct TileOptions {
    Backend backend = Backend::simd;
    // A camera for this render instead of the scene's (a headlight follows it).
    std::optional<Camera> camera;
    PrimaryView primary;       // optional
    RayCounts* rays = nullptr;  // optional: the tile's rays are added here
};

// Renders `tile` (inside the scene's image) into `out` on the caller's thread. Never throws,
// never starts a thread, and allocates nothing once `scratch` has rendered a tile. Returns
// Status::invalid_argument for a tile outside the image or a null buffer.
LANECAST_API Status render_tile(const Scene& scene, const Tile& tile, const ImageView& out, RenderScratch& scratch,
                   const TileOptions& options = {}) noexcept;

struct ImageOptions {
    Backend backend = Backend::simd;
    int threads = 1;  // 1: the caller's thread only; 0: all hardware threads (oneTBB workers)
    std::optional<Camera> camera;
    PrimaryView primary;  // optional
    // Called as tiles finish with (tiles done, tiles in all), from the rendering threads (one at
    // a time); must not throw.
    std::function<void(std::size_t, std::size_t)> progress;
    // Polled between tiles: once it reads true, no more tiles start and render_image returns
    // Status::cancelled (the pixels of tiles not rendered are left as they were).
    const std::atomic<bool>* cancel = nullptr;
};

// Renders the whole image (the scene's width x height) into `out`; adds the rays to *rays when
// given. Never throws. Status::out_of_memory when the per-thread scratch cannot be allocated.
LANECAST_API Status render_image(const Scene& scene, const ImageView& out, const ImageOptions& options = {},
                    RayCounts* rays = nullptr) noexcept;

// Hardware threads available (what threads = 0 means).
LANECAST_API int hardware_threads() noexcept;

// ---- camera rays: the primary rays the renderer casts, for the caller to trace -----------------

// Where camera_rays() writes: one column per component, ray k of the tile at pointer[k * stride]
// (a RayView over the same columns, stride and count reads them back). The origin and direction
// columns are required; t_min (written 0), t_max (+infinity) and pixel (y * image width + x of
// the ray's pixel) may be null and are then not written.
struct RayOutView {
    float* org_x = nullptr;
    float* org_y = nullptr;
    float* org_z = nullptr;
    float* dir_x = nullptr;
    float* dir_y = nullptr;
    float* dir_z = nullptr;
    float* t_min = nullptr;
    float* t_max = nullptr;
    std::uint32_t* pixel = nullptr;
    std::size_t stride = 1;
};

// The order of a tile's rays. rows: row by row, left to right (ray k is pixel
// (x0 + k % width, y0 + k / width)). packets: blocks of 4 x 2 pixels, the blocks row by row,
// pixels row by row inside a block, blocks clipped at the tile's right and bottom edges; each
// block of 8 becomes one SIMD packet when traced, which touches fewer BVH nodes than a row of 8.
// The order changes how fast the rays trace, never a ray.
enum class RayOrder { rows, packets };

struct CameraRayOptions {
    std::optional<Camera> camera;  // a camera instead of the scene's (the image size stays)
    RayOrder order = RayOrder::rows;
};

// Writes the camera ray through the centre of every pixel of `tile` (inside the scene's
// image): tile.width * tile.height rays, bit for bit the float rays the renderer casts at one
// sample per pixel (origin float(eye), direction rounded to float once from double, t in
// [0, +inf)). Never throws, never allocates, never starts a thread; safe from any number of
// threads at once on one committed scene. The caller owns the columns. Status::not_committed,
// or Status::invalid_argument for a tile outside the image, a null origin or direction column,
// stride 0 or an invalid camera.
LANECAST_API Status camera_rays(const Scene& scene, const Tile& tile, const RayOutView& out,
                   const CameraRayOptions& options = {}) noexcept;

}  // namespace lanecast
