// SPDX-License-Identifier: Apache-2.0
// src/io/png_output.hpp — PNG files encoded in memory with libpng, without OpenImageIO.
//
// PNG is the default output, so it has its own writer: a process that writes PNG never loads
// OpenImageIO (src/io/oiio_module.hpp says why that matters). The file is 8-bit RGB, its bytes
// srgb8() of the linear pixels (src/io/srgb.hpp), with sRGB, gAMA and cHRM chunks, the text
// "Software: lanecast", and a tIME chunk only when SOURCE_DATE_EPOCH gives one (deterministic
// files). Compression: kPngCompression below (docs/performance.md, "Whole frames", has what each
// zlib level and filter costs in time and bytes).
#pragma once

#include <cstdint>
#include <ctime>
#include <optional>
#include <string>
#include <vector>

namespace lanecast {

// The zlib level and the row filters of every PNG lanecast writes.
enum class PngFilter { none, sub, up, paeth, adaptive };  // adaptive: libpng's choice per row among all five
struct PngCompression {
    int zlib_level = 2;  // 0 (stored) .. 9
    PngFilter filter = PngFilter::up;
};
inline constexpr PngCompression kPngCompression{};

// Extension .png (any case).
bool is_png_path(const std::string& path);

// The largest side libpng writes (its default user limit); 0 is refused too.
inline constexpr int kPngMaxSide = 1000000;

// Throws ImageError unless libpng writes a width x height image (each side 1..kPngMaxSide).
void check_png_size(const std::string& path, int width, int height);

// The bytes of the PNG file of width x height packed linear RGB floats; `time` is written as
// tIME when given. Throws ImageError when libpng refuses (a side outside 1..kPngMaxSide).
// The pixels must be free of NaN (the caller checks: encode_image).
std::vector<unsigned char> encode_png(const float* rgb, int width, int height, const std::string& path,
                                      std::optional<std::time_t> time, PngCompression compression = kPngCompression);

}  // namespace lanecast
