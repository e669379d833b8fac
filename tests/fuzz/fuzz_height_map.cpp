// SPDX-License-Identifier: Apache-2.0
// tests/fuzz/fuzz_height_map.cpp — libFuzzer harness: bytes -> an image file ->
// lanecast::read_height_image(path, 2048).
//
// The first byte picks the extension (png, pgm, exr, tif), the rest is the file. ImageInputError
// is the documented outcome for a bad file; a crash, a sanitizer report, any other exception, a
// size over the limit or a value count that does not match the size is a finding.
#include "src/io/image_input.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

#include <exception>

namespace {
const char* const kExtensions[] = {"png", "pgm", "exr", "tif"};
constexpr int kMaxSide = 2048;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const char* extension = kExtensions[data[0] % std::size(kExtensions)];
    const std::string path = lanecast::fuzz::write_input(data + 1, size - 1, extension);
    try {
        const lanecast::HeightImage image = lanecast::read_height_image(path, kMaxSide);
        if (image.width < 1 || image.height < 1 || image.width > kMaxSide || image.height > kMaxSide)
            lanecast::fuzz::unexpected_exception("fuzz_height_map", "image size outside 1..max_side");
        if (image.values.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
            lanecast::fuzz::unexpected_exception("fuzz_height_map", "value count is not width * height");
    } catch (const lanecast::ImageInputError&) {
    } catch (const std::exception& e) {
        lanecast::fuzz::unexpected_exception("fuzz_height_map", e.what());
    }
    return 0;
}
