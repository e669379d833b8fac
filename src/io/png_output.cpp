// SPDX-License-Identifier: Apache-2.0
// src/io/png_output.cpp — PNG encoding into memory, by libpng or by the chunks written here
// around libdeflate (see png_output.hpp).
#include "src/io/png_output.hpp"

#include "src/io/image_output.hpp"
#include "src/io/srgb.hpp"
#include "src/platform/page_buffer.hpp"

#include <libdeflate.h>
#include <png.h>

#include <algorithm>
#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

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
    png_set_compression_level(png, compression.level);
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

// ---- libdeflate ----------------------------------------------------------------------------------

void put_u32(std::vector<unsigned char>& out, std::uint32_t v) {
    const unsigned char b[4] = {static_cast<unsigned char>(v >> 24), static_cast<unsigned char>(v >> 16),
                                static_cast<unsigned char>(v >> 8), static_cast<unsigned char>(v)};
    out.insert(out.end(), b, b + 4);
}

// A chunk: length, type, data, CRC-32 of type and data.
void put_chunk(std::vector<unsigned char>& out, const char (&type)[5], const unsigned char* data, std::size_t n) {
    put_u32(out, static_cast<std::uint32_t>(n));
    const std::size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    if (n) out.insert(out.end(), data, data + n);
    put_u32(out, static_cast<std::uint32_t>(libdeflate_crc32(0, out.data() + start, n + 4)));
}

unsigned char paeth(unsigned char a, unsigned char b, unsigned char c) noexcept {
    const int p = int(a) + int(b) - int(c), pa = std::abs(p - int(a)), pb = std::abs(p - int(b)), pc = std::abs(p - int(c));
    return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// The filtered scanlines (a filter byte, then 3 * width bytes per row) of the rows row(y) gives
// (3 * width sRGB bytes each; the pointer stays valid until the next call).
template <class RowOf>
void filter_rows(const RowOf& row, int width, int height, PngFilter filter, unsigned char* out) {
    const std::size_t row_bytes = 3 * static_cast<std::size_t>(width);
    std::vector<unsigned char> previous(row_bytes, 0);  // the row above (zero above the first)
    for (int y = 0; y < height; ++y) {
        const unsigned char* cur = row(y);
        const unsigned char* prev = previous.data();
        unsigned char* o = out + static_cast<std::size_t>(y) * (row_bytes + 1);
        *o++ = filter == PngFilter::paeth ? 4 : static_cast<unsigned char>(filter);  // PNG's filter types: 3 is Average
        switch (filter) {
            case PngFilter::none: std::copy(cur, cur + row_bytes, o); break;
            case PngFilter::sub:
                for (std::size_t i = 0; i < row_bytes; ++i) o[i] = static_cast<unsigned char>(cur[i] - (i >= 3 ? cur[i - 3] : 0));
                break;
            case PngFilter::up:
                for (std::size_t i = 0; i < row_bytes; ++i) o[i] = static_cast<unsigned char>(cur[i] - prev[i]);
                break;
            default:  // paeth
                for (std::size_t i = 0; i < row_bytes; ++i)
                    o[i] = static_cast<unsigned char>(cur[i] - paeth(i >= 3 ? cur[i - 3] : 0, prev[i], i >= 3 ? prev[i - 3] : 0));
                break;
        }
        if (filter != PngFilter::none && filter != PngFilter::sub) std::copy(cur, cur + row_bytes, previous.begin());
    }
}

struct CompressorDeleter {
    void operator()(libdeflate_compressor* c) const noexcept { libdeflate_free_compressor(c); }
};

template <class RowOf>
std::vector<unsigned char> encode_libdeflate(const RowOf& row, int width, int height, const std::string& path,
                                             const std::tm* time, PngCompression compression) {
    if (compression.filter == PngFilter::adaptive || compression.level < 0 || compression.level > 12)
        throw ImageError(path + ": error: libdeflate encodes levels 0 to 12 with the none, sub, up or paeth filter");
    const std::size_t raw = (3 * static_cast<std::size_t>(width) + 1) * static_cast<std::size_t>(height);
    const platform::PageBuffer<unsigned char> filtered = platform::make_page_buffer<unsigned char>(raw);
    filter_rows(row, width, height, compression.filter, filtered.get());
    const std::unique_ptr<libdeflate_compressor, CompressorDeleter> z(libdeflate_alloc_compressor(compression.level));
    if (!z) throw std::bad_alloc();
    const std::size_t bound = libdeflate_zlib_compress_bound(z.get(), raw);
    const platform::PageBuffer<unsigned char> stream = platform::make_page_buffer<unsigned char>(bound);
    const std::size_t n = libdeflate_zlib_compress(z.get(), filtered.get(), raw, stream.get(), bound);
    if (n == 0) throw ImageError(path + ": error: cannot encode: libdeflate's output exceeds its bound");

    static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<unsigned char> out(kSignature, kSignature + 8);
    out.reserve(n + 1024);
    std::vector<unsigned char> ihdr;
    put_u32(ihdr, static_cast<std::uint32_t>(width));
    put_u32(ihdr, static_cast<std::uint32_t>(height));
    ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, adaptive filtering, not interlaced
    put_chunk(out, "IHDR", ihdr.data(), ihdr.size());
    // What libpng's png_set_sRGB_gAMA_and_cHRM writes for the absolute-colorimetric intent.
    const unsigned char intent = 3;
    put_chunk(out, "sRGB", &intent, 1);
    std::vector<unsigned char> gama;
    put_u32(gama, 45455);
    put_chunk(out, "gAMA", gama.data(), gama.size());
    std::vector<unsigned char> chrm;
    for (std::uint32_t v : {31270u, 32900u, 64000u, 33000u, 30000u, 60000u, 15000u, 6000u}) put_u32(chrm, v);
    put_chunk(out, "cHRM", chrm.data(), chrm.size());
    if (time) {
        const int year = time->tm_year + 1900;
        const unsigned char t[7] = {static_cast<unsigned char>(year >> 8), static_cast<unsigned char>(year),
                                    static_cast<unsigned char>(time->tm_mon + 1), static_cast<unsigned char>(time->tm_mday),
                                    static_cast<unsigned char>(time->tm_hour), static_cast<unsigned char>(time->tm_min),
                                    static_cast<unsigned char>(time->tm_sec)};
        put_chunk(out, "tIME", t, sizeof t);
    }
    static constexpr unsigned char kSoftware[] = {'S', 'o', 'f', 't', 'w', 'a', 'r', 'e', 0, 'l', 'a', 'n', 'e', 'c', 'a', 's', 't'};
    put_chunk(out, "tEXt", kSoftware, sizeof kSoftware);
    // IDAT chunks of at most 2^30 bytes (a chunk's length must stay below 2^31).
    constexpr std::size_t kMaxChunk = std::size_t(1) << 30;
    for (std::size_t at = 0; at < n; at += kMaxChunk) put_chunk(out, "IDAT", stream.get() + at, std::min(kMaxChunk, n - at));
    put_chunk(out, "IEND", nullptr, 0);
    return out;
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

namespace {

// The file of the rows row(y) gives (see filter_rows).
template <class RowOf>
std::vector<unsigned char> encode_rows_of(const RowOf& row, int width, int height, const std::string& path,
                                          std::optional<std::time_t> time, PngCompression compression) {
    check_png_size(path, width, height);
    std::tm utc{};
    if (time) ::gmtime_r(&*time, &utc);
    if (compression.deflater == PngDeflater::libdeflate)
        return encode_libdeflate(row, width, height, path, time ? &utc : nullptr, compression);
    const std::size_t row_bytes = 3 * static_cast<std::size_t>(width);
    const std::size_t count = row_bytes * static_cast<std::size_t>(height);
    const platform::PageBuffer<unsigned char> pixels = platform::make_page_buffer<unsigned char>(count);
    std::vector<png_bytep> rows(static_cast<std::size_t>(height));
    for (std::size_t y = 0; y < rows.size(); ++y) {
        rows[y] = pixels.get() + y * row_bytes;
        const unsigned char* r = row(static_cast<int>(y));
        std::copy(r, r + row_bytes, rows[y]);
    }
    png_time stamp{};
    if (time) png_convert_from_struct_tm(&stamp, &utc);
    std::vector<unsigned char> bytes;
    bytes.reserve(count / 4 + 1024);
    ErrorSink sink;
    if (!encode_rows(bytes, rows, width, height, time ? &stamp : nullptr, compression, sink))
        throw ImageError(path + ": error: cannot encode: " + sink.message);
    return bytes;
}

}  // namespace

std::vector<unsigned char> encode_png(const float* rgb, int width, int height, const std::string& path,
                                      std::optional<std::time_t> time, PngCompression compression) {
    const std::size_t row_bytes = 3 * static_cast<std::size_t>(width);
    std::vector<unsigned char> bytes(width > 0 ? row_bytes : 0);
    const Srgb8Table& srgb = Srgb8Table::get();
    const auto row = [&](int y) {
        const float* in = rgb + static_cast<std::size_t>(y) * row_bytes;
        for (std::size_t i = 0; i < row_bytes; ++i) bytes[i] = srgb(in[i]);
        return static_cast<const unsigned char*>(bytes.data());
    };
    return encode_rows_of(row, width, height, path, time, compression);
}

std::vector<unsigned char> encode_png_srgb8(const unsigned char* rgb8, int width, int height, const std::string& path,
                                            std::optional<std::time_t> time, PngCompression compression) {
    const std::size_t row_bytes = 3 * static_cast<std::size_t>(width);
    const auto row = [&](int y) { return rgb8 + static_cast<std::size_t>(y) * row_bytes; };
    return encode_rows_of(row, width, height, path, time, compression);
}

}  // namespace lanecast
