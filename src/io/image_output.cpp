// SPDX-License-Identifier: Apache-2.0
// src/io/image_output.cpp — OpenImageIO encoding into memory, then an OutputFile.
#include "src/io/image_output.hpp"

#include "src/io/muted_stderr.hpp"
#include "src/io/srgb.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string_view>

namespace lanecast {

namespace {

constexpr float kLargestHalf = 65504.0f;

std::string extension_of(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

bool is_float_format(const std::string& ext) { return ext == ".exr" || ext == ".hdr"; }

// DateTime: SOURCE_DATE_EPOCH's time in UTC, or empty (OpenImageIO writes no time then).
std::string date_time(const std::string& path) {
    const char* epoch = std::getenv("SOURCE_DATE_EPOCH");
    if (!epoch) return "";
    char* end = nullptr;
    errno = 0;
    const long long seconds = std::strtoll(epoch, &end, 10);
    std::tm utc{};
    const std::time_t t = static_cast<std::time_t>(seconds);
    if (*epoch == '\0' || *end != '\0' || errno != 0 || seconds < 0 || !::gmtime_r(&t, &utc))
        throw ImageError(path + ": error: SOURCE_DATE_EPOCH is not a number of seconds: '" + epoch + "'");
    char text[64];
    std::snprintf(text, sizeof text, "%04d:%02d:%02d %02d:%02d:%02d", utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday,
                  utc.tm_hour, utc.tm_min, utc.tm_sec);
    return text;
}

OIIO::ImageSpec image_spec(const std::string& path, int width, int height) {
    const std::string ext = extension_of(path);
    const bool linear = is_float_format(ext);
    OIIO::ImageSpec spec(width, height, 3, linear ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
    if (ext == ".tif" || ext == ".tiff") spec.set_format(OIIO::TypeDesc::UINT16);
    spec.attribute("oiio:ColorSpace", linear ? "Linear" : "sRGB");
    spec.attribute("Software", "lanecast");
    spec.attribute("DateTime", date_time(path));
    return spec;
}

// A writer for the path's format that encodes into memory; throws ImageError otherwise.
std::unique_ptr<OIIO::ImageOutput> memory_writer(const std::string& path) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        (void)OIIO::geterror();
        throw ImageError(path + ": error: unknown or unsupported image format (use .png, .exr, .tif, .jpg, ...)");
    }
    if (!out->supports("ioproxy"))
        throw ImageError(path + ": error: the " + out->format_name() +
                         " writer cannot be checked for write errors, so it is not used (use .png, .exr, .tif, .jpg, ...)");
    return out;
}

// Closes a writer that was opened but given no pixels. Some encoders report that on stderr
// (libpng: "No IDATs written"), which is not an error here.
void close_unwritten(OIIO::ImageOutput& out) {
    const MutedStderr muted;
    (void)out.close();
    (void)out.geterror();
}

// OpenImageIO 2.4's GIF writer (gif.h) crashes on frames of more than about 2^24 pixels, with
// pixel data or without: that size is refused before the writer is opened.
constexpr std::uint64_t kMaxGifPixels = std::uint64_t{1} << 24;

void check_writer_limits(const OIIO::ImageOutput& out, const std::string& path, int width, int height) {
    if (std::string_view(out.format_name()) == "gif" && std::uint64_t(width) * std::uint64_t(height) > kMaxGifPixels)
        throw ImageError(path + ": error: the gif format cannot take a " + std::to_string(width) + " x " +
                         std::to_string(height) + " image: OpenImageIO's GIF writer takes at most " +
                         std::to_string(kMaxGifPixels) + " pixels");
}

}  // namespace

void check_image_format(const std::string& path) {
    (void)memory_writer(path);
    (void)date_time(path);
}

void check_image_size(const std::string& path, int width, int height) {
    OIIO::Filesystem::IOVecOutput scratch;  // outlives the writer
    auto out = memory_writer(path);
    check_writer_limits(*out, path, width, height);
    out->set_ioproxy(&scratch);
    const bool opened = out->open(path, image_spec(path, width, height));
    const std::string why = opened ? "" : out->geterror();
    close_unwritten(*out);
    if (!opened)
        throw ImageError(path + ": error: the " + out->format_name() + " format cannot take a " + std::to_string(width) +
                         " x " + std::to_string(height) + " image: " + why);
}

std::vector<unsigned char> encode_image(const float* rgb, int width, int height, const std::string& path) {
    const bool linear = is_float_format(extension_of(path));
    std::vector<float> pixels(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    std::size_t not_a_number = 0, first = 0;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        const float v = rgb[i];
        if (std::isnan(v)) {
            if (not_a_number++ == 0) first = i / 3;
            // count pixels, not channels: skip the rest of this pixel
            const std::size_t next = (i / 3 + 1) * 3;
            i = next - 1;
            continue;
        }
        pixels[i] = linear ? std::clamp(v, 0.0f, kLargestHalf) : srgb_encode(v);
    }
    if (not_a_number > 0) {
        const std::size_t w = static_cast<std::size_t>(std::max(width, 1));
        throw ImageError(path + ": error: " + std::to_string(not_a_number) + (not_a_number == 1 ? " pixel is" : " pixels are") +
                         " not a number (the first at x " + std::to_string(first % w) + ", y " + std::to_string(first / w) +
                         "); nothing written");
    }

    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);  // outlives the writer
    auto out = memory_writer(path);
    check_writer_limits(*out, path, width, height);
    out->set_ioproxy(&memory);
    if (!out->open(path, image_spec(path, width, height))) {
        const std::string why = out->geterror();
        close_unwritten(*out);
        throw ImageError(path + ": error: cannot encode: " + why);
    }
    if (!out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) {
        const std::string why = out->geterror();
        close_unwritten(*out);
        throw ImageError(path + ": error: cannot encode: " + why);
    }
    if (!out->close()) throw ImageError(path + ": error: cannot encode: " + out->geterror());
    out.reset();
    return bytes;
}

void write_image(const float* rgb, int width, int height, const std::string& path) {
    OutputFile file(path);
    const std::vector<unsigned char> bytes = encode_image(rgb, width, height, path);
    file.commit({reinterpret_cast<const char*>(bytes.data()), bytes.size()});
}

}  // namespace lanecast
