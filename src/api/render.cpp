// SPDX-License-Identifier: Apache-2.0
// src/api/render.cpp — lanecast/render.hpp: render_tile() and render_image() on a committed Scene.
//
// Both render through the internal tile renderer (src/render/render_tile.hpp) in its 8 x 8
// tiles, aligned to the image (a caller's tile is cut along the same grid), each into a
// tile-local buffer in RenderScratch that is then converted into the caller's pixel format: no
// buffer the size of the image is ever allocated, and every pixel gets the bits the CLI's
// framebuffer gets. A camera given per call goes into the render's RenderView: the scene's
// primitive tables are shared, only the light table is copied (into the scratch) when a
// headlight must follow that camera.
// camera_rays() writes the renderer's own camera rays (src/render/camera.hpp's make_camera and
// primary_direction, which the integrator and trace_workload use too) into caller columns.
// Nothing here throws: every failure is a Status (allocation failures are out_of_memory).
#include "lanecast/query.hpp"
#include "lanecast/render.hpp"

#include "src/api/scene_data.hpp"
#include "src/io/srgb.hpp"
#include "src/render/camera.hpp"
#include "src/render/render_tile.hpp"
#include "src/render/tile_order.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <vector>

namespace lanecast {

// Working memory of one rendering thread: the tile renderer's streams, one internal tile's
// pixels and the light table of a per-call camera.
struct RenderScratchData {
    TileScratch tile;
    float rgb[3 * kTileSize * kTileSize];
    float depth[kTileSize * kTileSize];
    std::uint8_t hit[kTileSize * kTileSize];
    LightTable lights;
};

RenderScratch::RenderScratch() : data_(std::make_unique<RenderScratchData>()) {}
RenderScratch::~RenderScratch() = default;
RenderScratch::RenderScratch(RenderScratch&&) noexcept = default;
RenderScratch& RenderScratch::operator=(RenderScratch&&) noexcept = default;

std::size_t bytes_per_pixel(PixelFormat f) noexcept {
    switch (f) {
        case PixelFormat::rgb_f32: return 3 * sizeof(float);
        case PixelFormat::rgba_f32: return 4 * sizeof(float);
        case PixelFormat::rgb8_srgb: return 3;
        case PixelFormat::rgba8_srgb: return 4;
    }
    return 0;
}

int hardware_threads() noexcept { return std::max(1, oneapi::tbb::info::default_concurrency()); }

namespace {

bool valid_format(PixelFormat f) noexcept { return bytes_per_pixel(f) != 0; }

bool finite3(const Double3& v) noexcept { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The checks the scene format makes of a camera (src/scene/load_scene.cpp, parse_camera).
bool valid_camera(const Camera& c) noexcept {
    if (!finite3(c.eye) || !finite3(c.target) || !finite3(c.up)) return false;
    if (!(c.fov_y_degrees > 0.0 && c.fov_y_degrees < 180.0)) return false;
    const Vec3<double> view{c.target.x - c.eye.x, c.target.y - c.eye.y, c.target.z - c.eye.z};
    const Vec3<double> up{c.up.x, c.up.y, c.up.z};
    if (view.x == 0 && view.y == 0 && view.z == 0) return false;
    if (up.x == 0 && up.y == 0 && up.z == 0) return false;
    return length(cross(normalize(up), normalize(view))) > 1.0e-6;
}

CameraSpec spec_of(const Camera& c) noexcept {
    return {{c.eye.x, c.eye.y, c.eye.z}, {c.target.x, c.target.y, c.target.z}, {c.up.x, c.up.y, c.up.z}, c.fov_y_degrees};
}

// A tile inside the image and inside the buffer addressed from (origin_x, origin_y).
bool tile_in_image(const Tile& t, const CompiledScene& s) noexcept {
    return t.width > 0 && t.height > 0 && t.x0 >= 0 && t.y0 >= 0 && t.x0 <= s.width - t.width &&
           t.y0 <= s.height - t.height;
}
bool holds(int origin_x, int origin_y, std::size_t row_stride, std::size_t bpp, const Tile& t) noexcept {
    if (t.x0 < origin_x || t.y0 < origin_y) return false;
    const auto right = static_cast<std::size_t>(t.x0 - origin_x) + static_cast<std::size_t>(t.width);
    return row_stride >= right * bpp;
}

Status check_outputs(const Tile& tile, const ImageView& out, const PrimaryView& primary) noexcept {
    if (out.data == nullptr || !valid_format(out.format)) return Status::invalid_argument;
    if (!holds(out.origin_x, out.origin_y, out.row_stride, bytes_per_pixel(out.format), tile)) return Status::invalid_argument;
    if (primary.depth && !holds(primary.origin_x, primary.origin_y, primary.depth_row_stride, sizeof(float), tile))
        return Status::invalid_argument;
    if (primary.hit && !holds(primary.origin_x, primary.origin_y, primary.hit_row_stride, 1, tile))
        return Status::invalid_argument;
    return Status::ok;
}

Status check_scene(const Scene& scene, Backend backend) noexcept {
    if (!scene.committed()) return Status::not_committed;
    if (backend != Backend::simd && backend != Backend::scalar) return Status::invalid_argument;
    // Both backends: the scalar instantiation is compiled for the same instruction set.
    if (!simd_supported()) return Status::cpu_unsupported;
    return Status::ok;
}

char* pixel_address(void* data, std::size_t row_stride, int origin_x, int origin_y, int x, int y, std::size_t bpp) noexcept {
    return static_cast<char*>(data) + static_cast<std::size_t>(y - origin_y) * row_stride +
           static_cast<std::size_t>(x - origin_x) * bpp;
}

// The scratch's tile-local pixels of `t` (row = t.width) into the caller's views.
void deliver(const RenderScratchData& s, const Tile& t, const ImageView& out, const PrimaryView& primary) noexcept {
    const std::size_t bpp = bytes_per_pixel(out.format);
    const Srgb8Table& srgb = Srgb8Table::get();
    for (int j = 0; j < t.height; ++j) {
        const int y = t.y0 + j;
        char* row = pixel_address(out.data, out.row_stride, out.origin_x, out.origin_y, t.x0, y, bpp);
        for (int i = 0; i < t.width; ++i) {
            const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(t.width) + static_cast<std::size_t>(i);
            const float* rgb = &s.rgb[3 * k];
            char* p = row + static_cast<std::size_t>(i) * bpp;
            switch (out.format) {
                case PixelFormat::rgb_f32: std::memcpy(p, rgb, 3 * sizeof(float)); break;
                case PixelFormat::rgba_f32: {
                    const float px[4] = {rgb[0], rgb[1], rgb[2], s.hit[k] ? 1.0f : 0.0f};
                    std::memcpy(p, px, sizeof px);
                    break;
                }
                case PixelFormat::rgb8_srgb:
                case PixelFormat::rgba8_srgb: {
                    const std::uint8_t px[4] = {srgb(rgb[0]), srgb(rgb[1]), srgb(rgb[2]),
                                                static_cast<std::uint8_t>(s.hit[k] ? 255 : 0)};
                    std::memcpy(p, px, bpp);
                    break;
                }
            }
        }
        if (primary.depth) {
            char* d = pixel_address(primary.depth, primary.depth_row_stride, primary.origin_x, primary.origin_y, t.x0, y,
                                    sizeof(float));
            std::memcpy(d, &s.depth[static_cast<std::size_t>(j) * static_cast<std::size_t>(t.width)],
                        static_cast<std::size_t>(t.width) * sizeof(float));
        }
        if (primary.hit) {
            char* h = pixel_address(primary.hit, primary.hit_row_stride, primary.origin_x, primary.origin_y, t.x0, y, 1);
            std::memcpy(h, &s.hit[static_cast<std::size_t>(j) * static_cast<std::size_t>(t.width)],
                        static_cast<std::size_t>(t.width));
        }
    }
}

// Renders a checked tile: each piece of it in one internal (image-aligned) tile, through the
// scratch's pixels. May throw std::bad_alloc (the scratch's first use).
void render_checked(const CompiledScene& scene, const RenderView& view, Backend backend, const Tile& tile,
                    const ImageView& out, const PrimaryView& primary, RenderScratchData& s, RayCounts& rays) {
    const int gx0 = tile.x0 / kTileSize * kTileSize, gy0 = tile.y0 / kTileSize * kTileSize;
    for (int gy = gy0; gy < tile.y0 + tile.height; gy += kTileSize)
        for (int gx = gx0; gx < tile.x0 + tile.width; gx += kTileSize) {
            const int x0 = std::max(gx, tile.x0), y0 = std::max(gy, tile.y0);
            const int x1 = std::min(gx + kTileSize, tile.x0 + tile.width), y1 = std::min(gy + kTileSize, tile.y0 + tile.height);
            const Tile piece{x0, y0, x1 - x0, y1 - y0};
            const PixelTarget target{s.rgb, s.depth, s.hit, static_cast<std::size_t>(piece.width), x0, y0};
            render_tile(scene, view, backend, piece, target, s.tile, rays);
            deliver(s, piece, out, primary);
        }
}

}  // namespace

Status render_tile(const Scene& scene, const Tile& tile, const ImageView& out, RenderScratch& scratch,
                   const TileOptions& options) noexcept {
    if (const Status st = check_scene(scene, options.backend); st != Status::ok) return st;
    const CompiledScene& compiled = scene.data().compiled;
    if (!tile_in_image(tile, compiled)) return Status::invalid_argument;
    if (const Status st = check_outputs(tile, out, options.primary); st != Status::ok) return st;
    if (options.camera && !valid_camera(*options.camera)) return Status::invalid_argument;
    try {
        RenderScratchData& s = scratch.data();
        const RenderView view =
            options.camera ? camera_view(compiled, spec_of(*options.camera), s.lights) : scene_view(compiled);
        RayCounts rays;
        render_checked(compiled, view, options.backend, tile, out, options.primary, s, rays);
        if (options.rays) *options.rays += rays;
        return Status::ok;
    } catch (...) {  // std::bad_alloc of the scratch's first use
        return Status::out_of_memory;
    }
}

Status render_image(const Scene& scene, const ImageView& out, const ImageOptions& options, RayCounts* rays) noexcept {
    if (const Status st = check_scene(scene, options.backend); st != Status::ok) return st;
    const CompiledScene& compiled = scene.data().compiled;
    const Tile whole{0, 0, compiled.width, compiled.height};
    if (out.origin_x != 0 || out.origin_y != 0) return Status::invalid_argument;
    if (options.primary.depth || options.primary.hit)
        if (options.primary.origin_x != 0 || options.primary.origin_y != 0) return Status::invalid_argument;
    if (!tile_in_image(whole, compiled)) return Status::invalid_argument;
    if (const Status st = check_outputs(whole, out, options.primary); st != Status::ok) return st;
    if (options.camera && !valid_camera(*options.camera)) return Status::invalid_argument;
    if (options.threads < 0) return Status::invalid_argument;

    try {
        LightTable lights;
        const RenderView view =
            options.camera ? camera_view(compiled, spec_of(*options.camera), lights) : scene_view(compiled);
        std::vector<Tile> tiles;
        for (int y = 0; y < compiled.height; y += kTileSize)
            for (int x = 0; x < compiled.width; x += kTileSize)
                tiles.push_back({x, y, std::min(kTileSize, compiled.width - x), std::min(kTileSize, compiled.height - y)});
        const std::size_t total = tiles.size();
        std::atomic<std::size_t> done{0};
        std::atomic<bool> cancelled{false};
        std::mutex progress_mutex;
        // One tile: skipped once cancel reads true; progress one call at a time.
        const auto one_tile = [&](const Tile& t, RenderScratchData& s, RayCounts& c) {
            if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
                cancelled.store(true, std::memory_order_relaxed);
                return;
            }
            render_checked(compiled, view, options.backend, t, out, options.primary, s, c);
            const std::size_t d = done.fetch_add(1) + 1;
            if (options.progress) {
                const std::lock_guard<std::mutex> lock(progress_mutex);
                options.progress(d, total);
            }
        };

        RayCounts sum;
        const int threads = options.threads > 0 ? options.threads : hardware_threads();
        if (threads == 1) {  // the caller's thread only: no task arena, no worker thread
            RenderScratch scratch;
            for (const Tile& t : tiles) one_tile(t, scratch.data(), sum);
        } else {
            // Ray counts are integer sums, so per-thread totals are the same at any thread count.
            oneapi::tbb::enumerable_thread_specific<RayCounts> counts;
            oneapi::tbb::enumerable_thread_specific<RenderScratch> scratch;
            oneapi::tbb::task_arena arena(threads);
            arena.execute([&] {
                oneapi::tbb::parallel_for(oneapi::tbb::blocked_range<std::size_t>(0, tiles.size(), 4),
                                          [&](const oneapi::tbb::blocked_range<std::size_t>& r) {
                                              RenderScratchData& s = scratch.local().data();
                                              RayCounts& c = counts.local();
                                              for (std::size_t i = r.begin(); i != r.end(); ++i) one_tile(tiles[i], s, c);
                                          });
            });
            for (const RayCounts& c : counts) sum += c;
        }
        if (rays) *rays += sum;
        return cancelled.load() ? Status::cancelled : Status::ok;
    } catch (...) {  // std::bad_alloc (tile list, scratch), or an exception TBB carried out of a worker
        return Status::out_of_memory;
    }
}

Status camera_rays(const Scene& scene, const Tile& tile, const RayOutView& out, const CameraRayOptions& options) noexcept {
    if (!scene.committed()) return Status::not_committed;
    const CompiledScene& compiled = scene.data().compiled;
    if (!tile_in_image(tile, compiled)) return Status::invalid_argument;
    if (!out.org_x || !out.org_y || !out.org_z || !out.dir_x || !out.dir_y || !out.dir_z || out.stride == 0)
        return Status::invalid_argument;
    if (options.order != RayOrder::rows && options.order != RayOrder::packets) return Status::invalid_argument;
    if (options.camera && !valid_camera(*options.camera)) return Status::invalid_argument;
    const CameraBasis cam =
        make_camera(options.camera ? spec_of(*options.camera) : compiled.camera, compiled.width, compiled.height);
    const Vec3<float> org = camera_origin(cam);
    std::size_t k = 0;
    const auto write = [&](int dx, int dy) {
        const int x = tile.x0 + dx, y = tile.y0 + dy;
        const Vec3<float> d = primary_direction(cam, x, y);
        const std::size_t at = k++ * out.stride;
        out.org_x[at] = org.x, out.org_y[at] = org.y, out.org_z[at] = org.z;
        out.dir_x[at] = d.x, out.dir_y[at] = d.y, out.dir_z[at] = d.z;
        if (out.t_min) out.t_min[at] = 0.0f;
        if (out.t_max) out.t_max[at] = std::numeric_limits<float>::infinity();
        if (out.pixel)
            out.pixel[at] = static_cast<std::uint32_t>(y) * static_cast<std::uint32_t>(compiled.width) +
                            static_cast<std::uint32_t>(x);
    };
    if (options.order == RayOrder::packets) {
        for_each_tile_pixel(tile.width, tile.height, write);
    } else {
        for (int dy = 0; dy < tile.height; ++dy)
            for (int dx = 0; dx < tile.width; ++dx) write(dx, dy);
    }
    return Status::ok;
}

}  // namespace lanecast
