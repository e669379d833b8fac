// SPDX-License-Identifier: Apache-2.0
// src/io/png_output.cpp — PNG encoding with libpng into memory (see png_output.hpp).
#include "src/io/png_output.hpp"

#include "src/io/image_output.hpp"
#include "src/io/srgb.hpp"
#include "src/platform/page_buffer.hpp"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <filesystem>

namespace lanecast {

namespace {

// No exception may cross libpng's C frames: a failed allocation becomes png_error().
void append(png_structp png, png_bytep data, png_size_t length) {
    auto* bytes = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
    bool appended = true;
    try {
        bytes->insert(bytes->end(), data, data + length);
    } catch (...) {
        appended = false;
    }
    if (!appended) png_error(png, "out of memory");
}
void no_flush(png_structp) {}

// libpng reports errors by longjmp to the setjmp in encode_rows; the message is kept here.
struct ErrorSink {
    char message[256] = {};
};
[[noreturn]] void on_error(png_structp png, png_const_charp message) {
    auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
    std::snprintf(sink->message, sizeof sink->message, "%s", message ? message : "libpng error");
    png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

// The libpng part, with only trivially destructible locals between setjmp and every longjmp
// (a longjmp over a C++ destructor would skip it). Returns false with the reason in sink.
bool encode_rows(std::vector<unsigned char>& bytes, const std::vector<png_bytep>& rows, int width, int height,
                 const png_time* time, PngCompression compression, ErrorSink& sink) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
    if (!png) {
        std::snprintf(sink.message, sizeof sink.message, "out of memory");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, info ? &info : nullptr);
        if (!sink.message[0]) std::snprintf(sink.message, sizeof sink.message, "out of memory");
        return false;
    }
    png_set_write_fn(png, &bytes, append, no_flush);
    png_set_compression_level(png, compression.zlib_level);
    const int filters[] = {PNG_FILTER_NONE, PNG_FILTER_SUB, PNG_FILTER_UP, PNG_FILTER_PAETH, PNG_ALL_FILTERS};
    png_set_filter(png, PNG_FILTER_TYPE_BASE, filters[static_cast<int>(compression.filter)]);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
    if (time) png_set_tIME(png, info, time);
    png_text software{};
    software.compression = PNG_TEXT_COMPRESSION_NONE;
    software.key = const_cast<png_charp>("Software");
    software.text = const_cast<png_charp>("lanecast");
    png_set_text(png, info, &software, 1);
    png_set_rows(png, info, const_cast<png_bytepp>(rows.data()));
    png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace

bool is_png_path(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".png";
}

void check_png_size(const std::string& path, int width, int height) {
    if (width < 1 || height < 1 || width > kPngMaxSide || height > kPngMaxSide)
        throw ImageError(path + ": error: the png format cannot take a " + std::to_string(width) + " x " +
                         std::to_string(height) + " image: libpng writes 1 to " + std::to_string(kPngMaxSide) +
                         " pixels a side");
}

std::vector<unsigned char> encode_png(const float* rgb, int width, int height, const std::string& path,
                                      std::optional<std::time_t> time, PngCompression compression) {
    check_png_size(path, width, height);
    const std::size_t row_bytes = 3 * static_cast<std::size_t>(width);
    const std::size_t count = row_bytes * static_cast<std::size_t>(height);
    const platform::PageBuffer<unsigned char> pixels = platform::make_page_buffer<unsigned char>(count);
    const Srgb8Table& srgb = Srgb8Table::get();
    for (std::size_t i = 0; i < count; ++i) pixels[i] = srgb(rgb[i]);
    std::vector<png_bytep> rows(static_cast<std::size_t>(height));
    for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = pixels.get() + y * row_bytes;
    png_time stamp{};
    if (time) {
        std::tm utc{};
        ::gmtime_r(&*time, &utc);
        png_convert_from_struct_tm(&stamp, &utc);
    }
    std::vector<unsigned char> bytes;
    bytes.reserve(count / 4 + 1024);
    ErrorSink sink;
    if (!encode_rows(bytes, rows, width, height, time ? &stamp : nullptr, compression, sink))
        throw ImageError(path + ": error: cannot encode: " + sink.message);
    return bytes;
}

}  // namespace lanecast
