// SPDX-License-Identifier: Apache-2.0
// src/io/png_output.hpp — PNG files encoded in memory, without OpenImageIO.
//
// PNG is the default output, so it has its own writer: a process that writes PNG never loads
// OpenImageIO (src/io/oiio_module.hpp says why that matters). The file is 8-bit RGB, its bytes
// srgb8() of the linear pixels (src/io/srgb.hpp), with sRGB, gAMA and cHRM chunks, the text
// "Software: lanecast", and a tIME chunk only when SOURCE_DATE_EPOCH gives one (deterministic
// files). Two encoders give the same pixels: libpng with zlib's streaming deflate, and the
// chunks written here around libdeflate's whole-buffer zlib stream (the PNG format, ISO/IEC
// 15948, section 5: signature, chunks with a CRC-32, the image one zlib stream of filtered rows),
// which the writer uses: it deflates a frame in a fraction of zlib's time at a similar size.
// kPngCompression below is chosen from docs/performance.md, "Whole frames", which has what each
// encoder, level and filter costs in time and bytes.
#pragma once

#include <cstdint>
#include <ctime>
#include <optional>
#include <string>
#include <vector>

namespace lanecast {

// The encoder, its level and the row filters of every PNG lanecast writes.
enum class PngFilter { none, sub, up, paeth, adaptive };  // adaptive: libpng's choice per row among all five
enum class PngDeflater { libdeflate, zlib };              // zlib: through libpng
struct PngCompression {
    int level = 2;  // zlib: 0 (stored) .. 9; libdeflate: 0 .. 12
    PngFilter filter = PngFilter::up;  // adaptive: zlib only
    PngDeflater deflater = PngDeflater::libdeflate;
};
inline constexpr PngCompression kPngCompression{};

// Extension .png (any case).
bool is_png_path(const std::string& path);

// The largest side libpng writes (its default user limit); 0 is refused too.
inline constexpr int kPngMaxSide = 1000000;

// Throws ImageError unless libpng writes a width x height image (each side 1..kPngMaxSide).
void check_png_size(const std::string& path, int width, int height);

// The bytes of the PNG file of width x height packed linear RGB floats; `time` is written as
// tIME when given. Throws ImageError for a side outside 1..kPngMaxSide, a compression the encoder
// lacks (libdeflate with the adaptive filter), or an allocation that fails.
// The pixels must be free of NaN (the caller checks: encode_image).
std::vector<unsigned char> encode_png(const float* rgb, int width, int height, const std::string& path,
                                      std::optional<std::time_t> time, PngCompression compression = kPngCompression);
// The same file from the sRGB bytes of the pixels (3 per pixel, packed: srgb8() of each value,
// as render_image writes PixelFormat::rgb8_srgb).
std::vector<unsigned char> encode_png_srgb8(const unsigned char* rgb8, int width, int height, const std::string& path,
                                            std::optional<std::time_t> time, PngCompression compression = kPngCompression);

}  // namespace lanecast
