// SPDX-License-Identifier: Apache-2.0
// tests/test_image_output.cpp — the image writer's policy for values outside the format's range.
//
// +Inf must come out as the format's largest value (white in 8- and 16-bit formats, the largest
// half in EXR), never black; NaN must be refused with the count and the first pixel. The checks
// compare encoded bytes with the encoding of the expected values, so no decoder is needed.
#include "src/io/image_output.hpp"

#include <doctest/doctest.h>

#include <cstdlib>
#include <ctime>
#include <limits>
#include <string>

namespace {

lanecast::Framebuffer filled(int w, int h, float value) {
    lanecast::Framebuffer fb;
    fb.resize(w, h);
    for (float& v : fb.rgb) v = value;
    return fb;
}

}  // namespace

TEST_CASE("image output: +Inf is the format's brightest value, not black") {
    constexpr float inf = std::numeric_limits<float>::infinity();
    const struct { const char* path; float brightest; } formats[] = {
        {"x.png", 1.0f}, {"x.tif", 1.0f}, {"x.exr", 65504.0f}};
    for (const auto& f : formats) {
        CAPTURE(f.path);
        const auto with_inf = lanecast::encode_image(filled(4, 3, inf), f.path);
        CHECK(with_inf == lanecast::encode_image(filled(4, 3, f.brightest), f.path));
        CHECK(with_inf != lanecast::encode_image(filled(4, 3, 0.0f), f.path));
        // -Inf and negative values are black
        CHECK(lanecast::encode_image(filled(4, 3, -inf), f.path) == lanecast::encode_image(filled(4, 3, 0.0f), f.path));
    }
    // finite values above the half range clamp too (they would become +Inf in half floats)
    CHECK(lanecast::encode_image(filled(4, 3, 1e6f), "x.exr") == lanecast::encode_image(filled(4, 3, 65504.0f), "x.exr"));
}

TEST_CASE("image output: NaN pixels are an error naming the count and the first pixel") {
    lanecast::Framebuffer fb = filled(5, 4, 0.5f);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    fb.rgb[3 * (2 * 5 + 3) + 1] = nan;  // x 3, y 2, green
    fb.rgb[3 * (2 * 5 + 3) + 2] = nan;  // the same pixel, blue: still one pixel
    fb.rgb[3 * (3 * 5 + 0) + 0] = nan;  // x 0, y 3
    for (const char* path : {"x.png", "x.exr"}) {
        CAPTURE(path);
        std::string message;
        try {
            (void)lanecast::encode_image(fb, path);
        } catch (const lanecast::ImageError& e) {
            message = e.what();
        }
        CHECK(message == std::string(path) + ": error: 2 pixels are not a number (the first at x 3, y 2); nothing written");
    }
}

TEST_CASE("image output: no wall-clock time, SOURCE_DATE_EPOCH sets it") {
    const lanecast::Framebuffer fb = filled(4, 3, 0.25f);
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    ::localtime_r(&now, &local);
    char today[16];
    std::strftime(today, sizeof today, "%Y:%m:%d", &local);
    for (const char* path : {"x.png", "x.tif", "x.exr"}) {
        CAPTURE(path);
        ::unsetenv("SOURCE_DATE_EPOCH");
        const auto plain = lanecast::encode_image(fb, path);
        CHECK(std::string(plain.begin(), plain.end()).find(today) == std::string::npos);
        ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
        const auto dated = lanecast::encode_image(fb, path);
        ::unsetenv("SOURCE_DATE_EPOCH");
        CHECK(dated != plain);
        if (std::string(path) != "x.png")  // PNG keeps the time in a binary tIME chunk
            CHECK(std::string(dated.begin(), dated.end()).find("2023:11:14 22:13:20") != std::string::npos);
    }
}
