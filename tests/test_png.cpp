// SPDX-License-Identifier: Apache-2.0
// tests/test_png.cpp — the PNG writer (src/io/png_output.cpp) and srgb8 by table
// (src/io/srgb.hpp): the table equals srgb8 at every code boundary and over a sweep of [0, 1]
// and at the special values; a written file decodes (libpng) to srgb8 of every value, carries
// sRGB, Software and tIME exactly when SOURCE_DATE_EPOCH gives a time, and is the same bytes
// for the same pixels; sizes libpng refuses are refused before encoding, by name; a height map
// read back through the OpenImageIO module is refused by its size, and read whole within it.
#include "src/io/image_input.hpp"
#include "src/io/image_output.hpp"
#include "src/io/png_output.hpp"
#include "src/io/srgb.hpp"

#include <doctest/doctest.h>

#include <png.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

using namespace lanecast;

namespace {

float from_bits(std::uint32_t b) {
    float x;
    std::memcpy(&x, &b, sizeof x);
    return x;
}
std::uint32_t bits_of(float x) {
    std::uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

// The chunk types of a PNG file, in order.
std::vector<std::string> chunk_types(const std::vector<unsigned char>& png) {
    std::vector<std::string> types;
    for (std::size_t at = 8; at + 8 <= png.size();) {
        const std::size_t length = (std::size_t{png[at]} << 24) | (std::size_t{png[at + 1]} << 16) |
                                   (std::size_t{png[at + 2]} << 8) | std::size_t{png[at + 3]};
        types.emplace_back(reinterpret_cast<const char*>(&png[at + 4]), 4);
        at += 12 + length;
    }
    return types;
}

}  // namespace

TEST_CASE("png: srgb8 by table equals srgb8 for every value tried") {
    const Srgb8Table& table = Srgb8Table::get();
    std::size_t checked = 0;
    // Around every code boundary, 64 floats either side.
    for (int k = 1; k < 256; ++k) {
        std::uint32_t lo = 0, hi = bits_of(1.0f);
        while (hi - lo > 1) {
            const std::uint32_t mid = lo + (hi - lo) / 2;
            (srgb8(from_bits(mid)) >= k ? hi : lo) = mid;
        }
        for (std::uint32_t b = hi - 64; b <= hi + 64; ++b, ++checked) REQUIRE(table(from_bits(b)) == srgb8(from_bits(b)));
    }
    // A sweep of [0, 1] by float bits, and a little beyond.
    for (std::uint32_t b = 0; b <= bits_of(1.25f); b += 251, ++checked) REQUIRE(table(from_bits(b)) == srgb8(from_bits(b)));
    const float specials[] = {0.0f, -0.0f, -1.0f, 1.0f, 2.0f, std::numeric_limits<float>::infinity(),
                              -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::denorm_min(),
                              std::nextafter(1.0f, 0.0f)};
    for (float v : specials) CHECK(table(v) == srgb8(v));
    CHECK(table(std::numeric_limits<float>::quiet_NaN()) == 0);
    CHECK(checked > 4'000'000);
}

TEST_CASE("png: a written file decodes to srgb8 of every value, with its chunks") {
    const int w = 37, h = 11;
    std::vector<float> rgb(3 * w * h);
    for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = float(i % 97) / 80.0f - 0.1f;  // below 0 and above 1 too
    rgb[5] = std::numeric_limits<float>::infinity();
    const std::vector<unsigned char> png = encode_png(rgb.data(), w, h, "t.png", std::nullopt);

    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    REQUIRE(png_image_begin_read_from_memory(&image, png.data(), png.size()));
    CHECK(image.width == unsigned(w));
    CHECK(image.height == unsigned(h));
    image.format = PNG_FORMAT_RGB;
    std::vector<unsigned char> decoded(PNG_IMAGE_SIZE(image));
    REQUIRE(png_image_finish_read(&image, nullptr, decoded.data(), 0, nullptr));
    REQUIRE(decoded.size() == rgb.size());
    for (std::size_t i = 0; i < rgb.size(); ++i) REQUIRE(decoded[i] == srgb8(rgb[i]));

    const std::vector<std::string> types = chunk_types(png);
    CHECK(types.front() == "IHDR");
    CHECK(types.back() == "IEND");
    const auto has = [&](const char* t) { return std::find(types.begin(), types.end(), t) != types.end(); };
    CHECK(has("sRGB"));
    CHECK(has("tEXt"));
    CHECK_FALSE(has("tIME"));
    const std::vector<unsigned char> stamped = encode_png(rgb.data(), w, h, "t.png", std::time_t{1700000000});
    CHECK(std::find(chunk_types(stamped).begin(), chunk_types(stamped).end(), "tIME") != chunk_types(stamped).end());
    CHECK(encode_png(rgb.data(), w, h, "t.png", std::nullopt) == png);  // deterministic
    // Every encoder, level and filter decodes to the same pixels, with the same chunks.
    const std::vector<unsigned char> by_libpng =
        encode_png(rgb.data(), w, h, "t.png", std::time_t{1700000000}, {2, PngFilter::up, PngDeflater::zlib});
    const auto sorted_types = [&](const std::vector<unsigned char>& file) {
        std::vector<std::string> t = chunk_types(file);
        std::sort(t.begin(), t.end());
        return t;
    };
    CHECK(sorted_types(by_libpng) == sorted_types(stamped));
    std::vector<PngCompression> settings;
    for (int level : {0, 1, 9})
        for (PngFilter f : {PngFilter::none, PngFilter::sub, PngFilter::up, PngFilter::paeth, PngFilter::adaptive}) {
            settings.push_back({level, f, PngDeflater::zlib});
            if (f != PngFilter::adaptive) settings.push_back({level, f, PngDeflater::libdeflate});
        }
    settings.push_back({12, PngFilter::up, PngDeflater::libdeflate});
    CHECK_THROWS_AS(encode_png(rgb.data(), w, h, "t.png", std::nullopt, {1, PngFilter::adaptive, PngDeflater::libdeflate}),
                    ImageError);
    for (const PngCompression& c : settings) {
        INFO("level ", c.level, " filter ", int(c.filter), " zlib ", c.deflater == PngDeflater::zlib);
        {
            const std::vector<unsigned char> other = encode_png(rgb.data(), w, h, "t.png", std::nullopt, c);
            png_image again{};
            again.version = PNG_IMAGE_VERSION;
            REQUIRE(png_image_begin_read_from_memory(&again, other.data(), other.size()));
            again.format = PNG_FORMAT_RGB;
            std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(again));
            REQUIRE(png_image_finish_read(&again, nullptr, pixels.data(), 0, nullptr));
            CHECK(pixels == decoded);
        }
    }
}

TEST_CASE("png: sizes libpng refuses are refused by name, before encoding") {
    CHECK_THROWS_WITH_AS(check_image_size("big.png", kPngMaxSide + 1, 2),
                         "big.png: error: the png format cannot take a 1000001 x 2 image: libpng writes 1 to 1000000 pixels a side",
                         ImageError);
    CHECK_NOTHROW(check_image_size("ok.PNG", 4096, 4096));
    CHECK_NOTHROW(check_image_format("any.png"));
}

TEST_CASE("png: a height map over the side limit is refused by its size, through the module") {
    const int w = 40, h = 9;
    std::vector<float> rgb(3 * w * h, 0.5f);
    const std::string path =
        (std::filesystem::temp_directory_path() / ("lanecast-png-" + std::to_string(::getpid()) + ".png")).string();
    write_image(rgb.data(), w, h, path);
    CHECK_THROWS_WITH_AS(read_height_image(path, 32),
                         "the image is 40 x 9 pixels; a height map may have at most 32 per side", ImageInputError);
    const HeightImage fits = read_height_image(path, 40);
    CHECK(fits.width == w);
    CHECK(fits.height == h);
    CHECK(fits.values.size() == std::size_t(w * h));
    const ImageSize size = read_image_size(path);
    CHECK(size.channels == 3);
    std::remove(path.c_str());
}

TEST_CASE("png: the file encoded from sRGB bytes is the file encoded from the floats, byte for byte") {
    const int w = 53, h = 17;
    std::vector<float> rgb(3 * w * h);
    for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = float((i * 7919) % 1013) / 900.0f - 0.05f;
    std::vector<unsigned char> bytes(rgb.size());
    for (std::size_t i = 0; i < rgb.size(); ++i) bytes[i] = srgb8(rgb[i]);
    CHECK(takes_srgb8("a.png"));
    CHECK(takes_srgb8("A.PNG"));
    CHECK_FALSE(takes_srgb8("a.exr"));
    CHECK(encode_image_srgb8(bytes.data(), w, h, "a.png") == encode_image(rgb.data(), w, h, "a.png"));
    for (const PngCompression c : {PngCompression{2, PngFilter::up, PngDeflater::zlib}, PngCompression{1, PngFilter::paeth}})
        CHECK(encode_png_srgb8(bytes.data(), w, h, "a.png", std::nullopt, c) == encode_png(rgb.data(), w, h, "a.png", std::nullopt, c));
    CHECK_THROWS_AS(encode_image_srgb8(bytes.data(), w, h, "a.exr"), ImageError);
}
