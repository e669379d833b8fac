// SPDX-License-Identifier: Apache-2.0
// src/io/image_output.cpp — images encoded into memory (PNG by src/io/png_output.cpp, every other format
// through the OpenImageIO module), then written through an OutputFile.
#include "src/io/image_output.hpp"

#include "src/io/oiio_loader.hpp"
#include "src/io/png_output.hpp"
#include "src/io/srgb.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace lanecast {

namespace {

constexpr float kLargestHalf = 65504.0f;

std::string extension_of(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

bool is_float_format(const std::string& ext) { return ext == ".exr" || ext == ".hdr"; }

// SOURCE_DATE_EPOCH's time, or none (no time is written then).
std::optional<std::time_t> source_date(const std::string& path) {
    const char* epoch = std::getenv("SOURCE_DATE_EPOCH");
    if (!epoch) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const long long seconds = std::strtoll(epoch, &end, 10);
    std::tm utc{};
    const std::time_t t = static_cast<std::time_t>(seconds);
    if (*epoch == '\0' || *end != '\0' || errno != 0 || seconds < 0 || !::gmtime_r(&t, &utc))
        throw ImageError(path + ": error: SOURCE_DATE_EPOCH is not a number of seconds: '" + epoch + "'");
    return t;
}

// OpenImageIO's DateTime text of a time, or empty.
std::string date_time(std::optional<std::time_t> time) {
    if (!time) return "";
    std::tm utc{};
    ::gmtime_r(&*time, &utc);
    char text[64];
    std::snprintf(text, sizeof text, "%04d:%02d:%02d %02d:%02d:%02d", utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday,
                  utc.tm_hour, utc.tm_min, utc.tm_sec);
    return text;
}

// The module's table, or ImageError naming the path when it cannot be loaded.
const oiio_module::Table& module_for(const std::string& path) {
    try {
        return oiio_module_table();
    } catch (const std::runtime_error& e) {
        throw ImageError(path + ": error: " + e.what());
    }
}

// Throws ImageError for NaN pixels: "N pixels are not a number (the first at x X, y Y)".
void refuse_not_a_number(const float* rgb, int width, int height, const std::string& path) {
    const std::size_t n = 3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::size_t not_a_number = 0, first = 0;
    for (std::size_t i = 0; i < n; i += 3) {
        if (std::isnan(rgb[i]) || std::isnan(rgb[i + 1]) || std::isnan(rgb[i + 2]))
            if (not_a_number++ == 0) first = i / 3;
    }
    if (not_a_number == 0) return;
    const std::size_t w = static_cast<std::size_t>(std::max(width, 1));
    throw ImageError(path + ": error: " + std::to_string(not_a_number) + (not_a_number == 1 ? " pixel is" : " pixels are") +
                     " not a number (the first at x " + std::to_string(first % w) + ", y " + std::to_string(first / w) +
                     "); nothing written");
}

}  // namespace

void check_image_format(const std::string& path) {
    (void)source_date(path);
    if (is_png_path(path)) return;
    std::string error;
    if (!module_for(path).check_format(path, error)) throw ImageError(error);
}

void check_image_size(const std::string& path, int width, int height) {
    if (is_png_path(path)) return check_png_size(path, width, height);
    std::string error;
    if (!module_for(path).check_size(path, width, height, error)) throw ImageError(error);
}

std::vector<unsigned char> encode_image(const float* rgb, int width, int height, const std::string& path) {
    refuse_not_a_number(rgb, width, height, path);
    const std::optional<std::time_t> time = source_date(path);
    if (is_png_path(path)) return encode_png(rgb, width, height, path, time);

    const bool linear = is_float_format(extension_of(path));
    std::vector<float> pixels(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (std::size_t i = 0; i < pixels.size(); ++i)
        pixels[i] = linear ? std::clamp(rgb[i], 0.0f, kLargestHalf) : srgb_encode(rgb[i]);
    std::vector<unsigned char> bytes;
    std::string error;
    if (!module_for(path).encode(path, pixels.data(), width, height, date_time(time), bytes, error)) throw ImageError(error);
    return bytes;
}

bool takes_srgb8(const std::string& path) { return is_png_path(path); }

std::vector<unsigned char> encode_image_srgb8(const unsigned char* rgb8, int width, int height, const std::string& path) {
    if (!takes_srgb8(path)) throw ImageError(path + ": error: only png is encoded from sRGB bytes; encode the floats");
    return encode_png_srgb8(rgb8, width, height, path, source_date(path));
}

void write_image(const float* rgb, int width, int height, const std::string& path) {
    OutputFile file(path);
    const std::vector<unsigned char> bytes = encode_image(rgb, width, height, path);
    file.commit({reinterpret_cast<const char*>(bytes.data()), bytes.size()});
}

}  // namespace lanecast
