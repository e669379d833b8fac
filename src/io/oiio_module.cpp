// SPDX-License-Identifier: Apache-2.0
// src/io/oiio_module.cpp — liblanecast_oiio.so: every image format but lanecast's own PNG writer,
// through OpenImageIO (the table of src/io/oiio_module.hpp; loaded by src/io/oiio_loader.cpp).
//
// Writers encode into memory only (an IOVecOutput proxy): a format whose writer cannot
// (supports("ioproxy") is false: ico, sgi, rla, fits, heif, zfile, term) is refused rather than
// written unchecked, since some encoders ignore failed writes.
#include "src/io/oiio_module.hpp"

#include "src/io/muted_stderr.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <new>
#include <string_view>

namespace lanecast::oiio_module {

namespace {

std::string extension_of(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

bool is_float_format(const std::string& ext) { return ext == ".exr" || ext == ".hdr"; }

// OpenImageIO's reason for a failure on one line (it chains the library's own lines with "\n").
std::string one_line(std::string why, const char* otherwise) {
    while (!why.empty() && why.back() == '\n') why.pop_back();
    for (std::size_t at = why.find('\n'); at != std::string::npos; at = why.find('\n', at)) why.replace(at, 1, "; ");
    return why.empty() ? std::string(otherwise) : why;
}

OIIO::ImageSpec image_spec(const std::string& path, int width, int height, const std::string& date_time) {
    const std::string ext = extension_of(path);
    const bool linear = is_float_format(ext);
    OIIO::ImageSpec spec(width, height, 3, linear ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
    if (ext == ".tif" || ext == ".tiff") spec.set_format(OIIO::TypeDesc::UINT16);
    spec.attribute("oiio:ColorSpace", linear ? "Linear" : "sRGB");
    spec.attribute("Software", "lanecast");
    spec.attribute("DateTime", date_time);  // empty: OpenImageIO writes no time
    return spec;
}

// A writer for the path's format that encodes into memory, or null with the reason in `error`.
std::unique_ptr<OIIO::ImageOutput> memory_writer(const std::string& path, std::string& error) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        (void)OIIO::geterror();
        error = path + ": error: unknown or unsupported image format (use .png, .exr, .tif, .jpg, ...)";
        return nullptr;
    }
    if (!out->supports("ioproxy")) {
        error = path + ": error: the " + out->format_name() +
                " writer cannot be checked for write errors, so it is not used (use .png, .exr, .tif, .jpg, ...)";
        return nullptr;
    }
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

bool writer_takes(const OIIO::ImageOutput& out, const std::string& path, int width, int height, std::string& error) {
    if (std::string_view(out.format_name()) == "gif" && std::uint64_t(width) * std::uint64_t(height) > kMaxGifPixels) {
        error = path + ": error: the gif format cannot take a " + std::to_string(width) + " x " + std::to_string(height) +
                " image: OpenImageIO's GIF writer takes at most " + std::to_string(kMaxGifPixels) + " pixels";
        return false;
    }
    return true;
}

bool check_format(const std::string& path, std::string& error) noexcept try {
    return memory_writer(path, error) != nullptr;
} catch (const std::bad_alloc&) {
    error = path + ": error: out of memory";
    return false;
}

bool check_size(const std::string& path, int width, int height, std::string& error) noexcept try {
    OIIO::Filesystem::IOVecOutput scratch;  // outlives the writer
    auto out = memory_writer(path, error);
    if (!out || !writer_takes(*out, path, width, height, error)) return false;
    out->set_ioproxy(&scratch);
    const bool opened = out->open(path, image_spec(path, width, height, ""));
    const std::string why = opened ? "" : out->geterror();
    close_unwritten(*out);
    if (!opened)
        error = path + ": error: the " + out->format_name() + " format cannot take a " + std::to_string(width) + " x " +
                std::to_string(height) + " image: " + why;
    return opened;
} catch (const std::bad_alloc&) {
    error = path + ": error: out of memory";
    return false;
}

bool encode(const std::string& path, const float* pixels, int width, int height, const std::string& date_time,
            std::vector<unsigned char>& bytes, std::string& error) noexcept try {
    OIIO::Filesystem::IOVecOutput memory(bytes);  // outlives the writer
    auto out = memory_writer(path, error);
    if (!out || !writer_takes(*out, path, width, height, error)) return false;
    out->set_ioproxy(&memory);
    if (!out->open(path, image_spec(path, width, height, date_time))) {
        error = path + ": error: cannot encode: " + out->geterror();
        close_unwritten(*out);
        return false;
    }
    if (!out->write_image(OIIO::TypeDesc::FLOAT, pixels)) {
        error = path + ": error: cannot encode: " + out->geterror();
        close_unwritten(*out);
        return false;
    }
    if (!out->close()) {
        error = path + ": error: cannot encode: " + out->geterror();
        return false;
    }
    return true;
} catch (const std::bad_alloc&) {
    error = path + ": error: out of memory";
    return false;
}

// Callers hold a MutedStderr over the whole read: the image libraries' own prints (libpng)
// are not the reason; geterror() is.
std::unique_ptr<OIIO::ImageInput> open_reader(const std::string& path, std::string& error) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) error = one_line(OIIO::geterror(), "cannot open the image");
    return in;
}

bool read_size(const std::string& path, Image& header, std::string& error) noexcept try {
    const MutedStderr muted;
    const auto in = open_reader(path, error);
    if (!in) return false;
    const OIIO::ImageSpec& spec = in->spec();
    header.width = spec.width, header.height = spec.height, header.channels = spec.nchannels;
    return true;
} catch (const std::bad_alloc&) {
    error = "out of memory";
    return false;
}

bool read(const std::string& path, int max_side, Image& image, std::string& error) noexcept try {
    const MutedStderr muted;
    const auto in = open_reader(path, error);
    if (!in) return false;
    const OIIO::ImageSpec& spec = in->spec();
    image.width = spec.width, image.height = spec.height, image.channels = spec.nchannels;
    image.pixels.clear();
    if (spec.width > max_side || spec.height > max_side) return true;
    image.pixels.assign(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels, 0.0f);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
        error = one_line(in->geterror(), "cannot read the pixels");
        return false;
    }
    return true;
} catch (const std::bad_alloc&) {
    error = "out of memory";
    return false;
}

constexpr Table kTable{kVersion, sizeof(Table), check_format, check_size, encode, read_size, read};

}  // namespace

}  // namespace lanecast::oiio_module

extern "C" __attribute__((visibility("default"))) const lanecast::oiio_module::Table* lanecast_oiio_module_table() {
    return &lanecast::oiio_module::kTable;
}
