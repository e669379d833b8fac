// SPDX-License-Identifier: Apache-2.0
// tests/test_api_render.cpp — lanecast/render.hpp: render_tile and render_image on a Scene.
//
// What must stay true: every pixel format, every tiling (odd tile sizes, tiles in their own
// buffers), thread count and backend gives the bits of the internal renderer's framebuffer
// (8-bit formats: the bytes the PNG writer writes for it); cancellation leaves the pixels of
// tiles not rendered as they were; a camera given per render equals the scene described with
// that camera, headlight included.
#include "lanecast/render.hpp"
#include "lanecast/scene_json.hpp"

#include "src/api/scene_data.hpp"
#include "src/io/image_input.hpp"
#include "src/io/image_output.hpp"
#include "src/io/srgb.hpp"
#include "src/render/render_image.hpp"
#include "tests/render_fixture.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

using namespace lanecast;

namespace {

Scene committed(const std::string& relative, int width, int height) {
    LoadOptions o;
    o.width = width;
    o.height = height;
    Scene s = load_file(std::string(LANECAST_SOURCE_DIR) + "/" + relative, o);
    s.commit();
    return s;
}

// A whole image in one format, with its primary data.
struct Image {
    int width = 0, height = 0;
    PixelFormat format = PixelFormat::rgb_f32;
    std::vector<unsigned char> pixels;
    std::vector<float> depth;
    std::vector<std::uint8_t> hit;
    Image(int w, int h, PixelFormat f, unsigned char fill = 0xA5)
        : width(w), height(h), format(f),
          pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * bytes_per_pixel(f), fill),
          depth(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), -1.0f),
          hit(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 7) {}
    std::size_t stride() const { return static_cast<std::size_t>(width) * bytes_per_pixel(format); }
    ImageView view() { return {pixels.data(), stride(), format, 0, 0}; }
    PrimaryView primary() {
        return {depth.data(), static_cast<std::size_t>(width) * sizeof(float), hit.data(), static_cast<std::size_t>(width), 0, 0};
    }
    bool operator==(const Image& o) const {
        return width == o.width && height == o.height && format == o.format && pixels == o.pixels &&
               std::memcmp(depth.data(), o.depth.data(), depth.size() * sizeof(float)) == 0 && hit == o.hit;
    }
};

Image render_whole(const Scene& s, PixelFormat f, ImageOptions o = {}) {
    Image im(s.data().compiled.width, s.data().compiled.height, f);
    o.primary = im.primary();
    const Status st = render_image(s, im.view(), o);
    CHECK(st == Status::ok);
    return im;
}

// The framebuffer's pixels as `f` would hold them.
Image expected_from(const Framebuffer& fb, PixelFormat f) {
    Image im(fb.width, fb.height, f);
    const std::size_t bpp = bytes_per_pixel(f);
    for (std::size_t i = 0; i < fb.pixel_count(); ++i) {
        unsigned char* p = &im.pixels[i * bpp];
        const float* rgb = &fb.rgb[3 * i];
        if (f == PixelFormat::rgb_f32 || f == PixelFormat::rgba_f32) {
            const float px[4] = {rgb[0], rgb[1], rgb[2], fb.hit[i] ? 1.0f : 0.0f};
            std::memcpy(p, px, bpp);
        } else {
            const std::uint8_t px[4] = {srgb8(rgb[0]), srgb8(rgb[1]), srgb8(rgb[2]), std::uint8_t(fb.hit[i] ? 255 : 0)};
            std::memcpy(p, px, bpp);
        }
        im.depth[i] = fb.depth[i];
        im.hit[i] = fb.hit[i];
    }
    return im;
}

// The image assembled from tiles of tw x th, each rendered into a buffer of its own (origin
// at the tile's corner, rows padded by 3 bytes) and then copied in.
Image render_tiled(const Scene& s, PixelFormat f, int tw, int th, Backend backend = Backend::simd) {
    const int w = s.data().compiled.width, h = s.data().compiled.height;
    Image im(w, h, f);
    RenderScratch scratch;
    const std::size_t bpp = bytes_per_pixel(f);
    for (int y0 = 0; y0 < h; y0 += th)
        for (int x0 = 0; x0 < w; x0 += tw) {
            const Tile t{x0, y0, std::min(tw, w - x0), std::min(th, h - y0)};
            const std::size_t stride = static_cast<std::size_t>(t.width) * bpp + 3;
            std::vector<unsigned char> buf(stride * static_cast<std::size_t>(t.height));
            std::vector<float> depth(static_cast<std::size_t>(t.width * t.height));
            std::vector<std::uint8_t> hit(static_cast<std::size_t>(t.width * t.height));
            TileOptions o;
            o.backend = backend;
            o.primary = {depth.data(), static_cast<std::size_t>(t.width) * sizeof(float), hit.data(),
                         static_cast<std::size_t>(t.width), t.x0, t.y0};
            const Status st = render_tile(s, t, {buf.data(), stride, f, t.x0, t.y0}, scratch, o);
            CHECK(st == Status::ok);
            for (int j = 0; j < t.height; ++j) {
                const std::size_t dst = static_cast<std::size_t>(t.y0 + j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(t.x0);
                const std::size_t src = static_cast<std::size_t>(j) * static_cast<std::size_t>(t.width);
                std::memcpy(&im.pixels[dst * bpp], &buf[static_cast<std::size_t>(j) * stride], static_cast<std::size_t>(t.width) * bpp);
                std::memcpy(&im.depth[dst], &depth[src], static_cast<std::size_t>(t.width) * sizeof(float));
                std::memcpy(&im.hit[dst], &hit[src], static_cast<std::size_t>(t.width));
            }
        }
    return im;
}

constexpr PixelFormat kFormats[] = {PixelFormat::rgb_f32, PixelFormat::rgba_f32, PixelFormat::rgb8_srgb,
                                    PixelFormat::rgba8_srgb};

// Scenes covering every integrator path: local shading, area lights, secondary rays, emitters,
// supersampling (plain and adaptive), spots and a headlight.
const char* const kScenes[] = {
    "scenes/effects/local-only.json",   "scenes/effects/area-light.json",        "scenes/effects/reflection.json",
    "scenes/effects/refraction.json",   "scenes/effects/antialias-adaptive.json", "scenes/effects/antialias.json",
    "scenes/effects/emission.json",     "scenes/examples/spots-and-mesh.json",   "scenes/showcase.json",
};

}  // namespace

TEST_CASE("api render: render_image and odd-sized tiles in every format equal the internal framebuffer") {
    for (const char* path : kScenes) {
        const std::string name = path;
        CAPTURE(name);
        const Scene s = committed(path, 37, 29);
        const Framebuffer fb = testing::render_frame(s.data().compiled, Backend::simd, 1);
        for (PixelFormat f : kFormats) {
            const int format = static_cast<int>(f);
            CAPTURE(format);
            const Image expected = expected_from(fb, f);
            CHECK(render_whole(s, f) == expected);
            CHECK(render_tiled(s, f, 5, 3) == expected);
            CHECK(render_tiled(s, f, 13, 11) == expected);
            CHECK(render_tiled(s, f, 37, 1) == expected);
        }
    }
}

TEST_CASE("api render: 1 and 2 threads, scalar and simd give the same bits; rays are counted") {
    for (const char* path : {"scenes/showcase.json", "scenes/effects/antialias-adaptive.json", "scenes/effects/area-light.json"}) {
        const std::string name = path;
        CAPTURE(name);
        const Scene s = committed(path, 41, 23);
        ImageOptions one, two, scalar;
        two.threads = 2;
        scalar.backend = Backend::scalar;
        RayCounts rays_one, rays_two;
        Image a(41, 23, PixelFormat::rgba_f32), b = a, c = a;
        one.primary = a.primary();
        two.primary = b.primary();
        scalar.primary = c.primary();
        CHECK(render_image(s, a.view(), one, &rays_one) == Status::ok);
        CHECK(render_image(s, b.view(), two, &rays_two) == Status::ok);
        CHECK(render_image(s, c.view(), scalar) == Status::ok);
        CHECK(a == b);
        CHECK(a == c);
        CHECK(rays_one.primary >= 41u * 23u);
        CHECK(rays_one.total() == rays_two.total());
        CHECK(rays_one.shadow == rays_two.shadow);
        CHECK(render_tiled(s, PixelFormat::rgba_f32, 7, 9, Backend::scalar) == a);
    }
}

TEST_CASE("api render: the cancel flag stops between tiles and leaves the other pixels as they were") {
    const Scene s = committed("scenes/showcase.json", 40, 24);  // 5 x 3 tiles
    const Image untouched(40, 24, PixelFormat::rgb8_srgb);
    {
        std::atomic<bool> cancel{true};
        Image im(40, 24, PixelFormat::rgb8_srgb);
        ImageOptions o;
        o.cancel = &cancel;
        o.threads = 2;
        CHECK(render_image(s, im.view(), o) == Status::cancelled);
        CHECK(im.pixels == untouched.pixels);
    }
    {  // raised by the progress callback after the second tile: exactly two tiles rendered
        std::atomic<bool> cancel{false};
        std::vector<std::size_t> calls;
        Image im(40, 24, PixelFormat::rgb8_srgb);
        ImageOptions o;
        o.cancel = &cancel;
        o.progress = [&](std::size_t done, std::size_t total) {
            calls.push_back(done);
            CHECK(total == 15);
            if (done == 2) cancel = true;
        };
        CHECK(render_image(s, im.view(), o) == Status::cancelled);
        CHECK(calls == std::vector<std::size_t>{1, 2});
        const Image full = render_whole(s, PixelFormat::rgb8_srgb);
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < 40; ++x) {
                const std::size_t p = 3 * (static_cast<std::size_t>(y) * 40 + static_cast<std::size_t>(x));
                const bool rendered = y < 8 && x < 16;
                const bool same = std::memcmp(&im.pixels[p], rendered ? &full.pixels[p] : &untouched.pixels[p], 3) == 0;
                if (!same) {
                    CAPTURE(x);
                    CAPTURE(y);
                    CHECK(same);
                }
            }
    }
}

TEST_CASE("api render: a camera given per render equals that camera in the scene, headlight included") {
    const std::string text = R"({
  "lanecast": 1,
  "image": {"width": 33, "height": 21},
  "camera": {"eye": EYE, "target": [0, 0, 0], "up": [0, 1, 0], "fov": 50},
  "materials": {"m": {"color": [0.8, 0.7, 0.6], "ks": 0.3}},
  "lights": [{"type": "headlight", "intensity": 1.0, "cone_angle": 30, "falloff": 2},
             {"type": "point", "position": [5, 5, -5], "intensity": 0.3}],
  "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"},
              {"type": "sphere", "center": [1.5, 0.5, 1], "radius": 0.6, "material": "m"},
              {"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "m"}]
})";
    const auto with_eye = [&](const std::string& eye) {
        std::string t = text;
        t.replace(t.find("EYE"), 3, eye);
        Scene s = load_json(t, "headlight.json");
        s.commit();
        return s;
    };
    const Scene a = with_eye("[0, 1, -6]");
    const Scene b = with_eye("[-4, 2, -3]");
    Camera moved;
    moved.eye = {-4, 2, -3};
    moved.target = {0, 0, 0};
    moved.up = {0, 1, 0};
    moved.fov_y_degrees = 50;
    ImageOptions o;
    o.camera = moved;
    Image through(33, 21, PixelFormat::rgb_f32);
    o.primary = through.primary();
    CHECK(render_image(a, through.view(), o) == Status::ok);
    const Image described = render_whole(b, PixelFormat::rgb_f32);
    CHECK(through == described);
    CHECK(!(render_whole(a, PixelFormat::rgb_f32) == described));  // the camera does change the image
    // render_tile takes the camera too (and its scratch keeps no light table between calls)
    TileOptions to;
    to.camera = moved;
    RenderScratch scratch;
    Image tiled(33, 21, PixelFormat::rgb_f32);
    to.primary = tiled.primary();
    CHECK(render_tile(a, {0, 0, 33, 21}, tiled.view(), scratch, to) == Status::ok);
    CHECK(tiled == described);
    to.camera.reset();
    CHECK(render_tile(a, {0, 0, 33, 21}, tiled.view(), scratch, to) == Status::ok);
    CHECK(tiled == render_whole(a, PixelFormat::rgb_f32));
    // an invalid camera is refused, nothing written
    Camera bad = moved;
    bad.up = {4, -2, 3};  // parallel to the view
    o.camera = bad;
    CHECK(render_image(a, through.view(), o) == Status::invalid_argument);
}

TEST_CASE("api render: invalid arguments are a Status, never a crash") {
    const Scene s = committed("scenes/effects/local-only.json", 16, 16);
    RenderScratch scratch;
    Image im(16, 16, PixelFormat::rgb_f32);
    CHECK(render_tile(s, {0, 0, 16, 16}, im.view(), scratch) == Status::ok);
    CHECK(render_tile(s, {8, 8, 9, 8}, im.view(), scratch) == Status::invalid_argument);   // past the right edge
    CHECK(render_tile(s, {-1, 0, 4, 4}, im.view(), scratch) == Status::invalid_argument);
    CHECK(render_tile(s, {0, 0, 0, 4}, im.view(), scratch) == Status::invalid_argument);
    CHECK(render_tile(s, {0, 0, 4, 4}, ImageView{}, scratch) == Status::invalid_argument);
    ImageView narrow = im.view();
    narrow.row_stride = 15 * 12;
    CHECK(render_tile(s, {0, 0, 16, 4}, narrow, scratch) == Status::invalid_argument);
    ImageView moved = im.view();
    moved.origin_x = 4;  // a buffer starting at x 4 cannot hold x 0
    CHECK(render_tile(s, {0, 0, 4, 4}, moved, scratch) == Status::invalid_argument);
    CHECK(render_image(s, narrow) == Status::invalid_argument);
    const Scene uncommitted = load_file(std::string(LANECAST_SOURCE_DIR) + "/scenes/effects/local-only.json");
    CHECK(render_tile(uncommitted, {0, 0, 4, 4}, im.view(), scratch) == Status::not_committed);
    CHECK(render_image(uncommitted, im.view()) == Status::not_committed);
    CHECK(bytes_per_pixel(PixelFormat::rgba8_srgb) == 4);
    CHECK(bytes_per_pixel(PixelFormat::rgba_f32) == 16);
    CHECK(hardware_threads() >= 1);
}

TEST_CASE("api render: srgb8 is the byte the PNG writer writes") {
    // Linear values: a dense sweep of [0, 1], values outside it, and the floats next to every
    // code boundary (where srgb_encode(v) * 255 crosses k + 0.5).
    std::vector<float> values;
    for (int i = 0; i <= 20000; ++i) values.push_back(static_cast<float>(i) / 20000.0f);
    for (float v : {-1.0f, -0.0f, 1.0f, 1.5f, 1e30f, INFINITY, -INFINITY}) values.push_back(v);
    for (int k = 0; k < 255; ++k) {
        float lo = 0.0f, hi = 1.0f;  // srgb8(lo) <= k < srgb8(hi)
        for (int it = 0; it < 60; ++it) {
            const float mid = 0.5f * (lo + hi);
            (srgb8(mid) <= k ? lo : hi) = mid;
        }
        float v = lo;
        for (int n = 0; n < 6; ++n) v = std::nextafter(v, 0.0f);
        for (int n = 0; n < 12; ++n, v = std::nextafter(v, 2.0f)) values.push_back(v);
    }
    Framebuffer fb;
    const int w = 128;
    const int h = static_cast<int>((values.size() + w - 1) / w);
    fb.resize(w, h);
    for (std::size_t i = 0; i < fb.pixel_count(); ++i) {
        const float v = i < values.size() ? values[i] : 0.0f;
        fb.rgb[3 * i] = fb.rgb[3 * i + 1] = fb.rgb[3 * i + 2] = v;
    }
    const std::string path = (std::filesystem::temp_directory_path() / ("lanecast-srgb8-" + std::to_string(::getpid()) + ".png")).string();
    write_image(fb, path);
    const HeightImage decoded = read_height_image(path, 1 << 14);  // grey: luma = the channels' code / 255
    std::remove(path.c_str());
    REQUIRE(decoded.values.size() == fb.pixel_count());
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const long code = std::lround(decoded.values[i] * 255.0);
        if (code != srgb8(values[i]) && wrong++ < 5) {
            const float v = values[i];
            CAPTURE(v);
            CHECK(code == srgb8(v));
        }
    }
    CHECK(wrong == 0);
}
