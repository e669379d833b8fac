// SPDX-License-Identifier: Apache-2.0
// src/io/image_input.cpp — height maps read through the OpenImageIO module (see image_input.hpp).
#include "src/io/image_input.hpp"

#include "src/io/oiio_loader.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <filesystem>
#include <memory>
#include <system_error>

namespace lanecast {

namespace {

// A chunk type on one line, as the message prints it.
std::string one_line(std::string why, const char* otherwise) {
    while (!why.empty() && why.back() == '\n') why.pop_back();
    for (std::size_t at = why.find('\n'); at != std::string::npos; at = why.find('\n', at)) why.replace(at, 1, "; ");
    return why.empty() ? std::string(otherwise) : why;
}

// A PNG's chunks walked from their headers alone (length, type; RFC 2083): libpng allocates a
// chunk's declared length before it reads it, so a 746-byte file whose tEXt chunk declares 2 GB
// costs 2 GB. A chunk that declares more bytes than the file has left is refused first. Other
// formats, and files that are not PNG, pass unchanged.
void check_png_chunks(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    unsigned char signature[8];
    if (!in.read(reinterpret_cast<char*>(signature), 8)) return;
    static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (!std::equal(signature, signature + 8, kPng)) return;
    std::error_code ec;
    const std::uint64_t file_bytes = std::filesystem::file_size(path, ec);
    if (ec) return;
    std::uint64_t at = 8;
    for (;;) {
        unsigned char header[8];
        if (!in.read(reinterpret_cast<char*>(header), 8)) return;  // a short file is libpng's to report
        const std::uint64_t length = (std::uint64_t{header[0]} << 24) | (std::uint64_t{header[1]} << 16) |
                                     (std::uint64_t{header[2]} << 8) | std::uint64_t{header[3]};
        const std::string type(reinterpret_cast<const char*>(header + 4), 4);
        const std::uint64_t left = file_bytes - std::min(file_bytes, at + 12);  // after length, type and CRC
        if (length > left)
            throw ImageInputError("the PNG chunk '" + one_line(type, "?") + "' declares " + std::to_string(length) +
                                  " bytes, but the file has " + std::to_string(left) +
                                  " left (a truncated or corrupt file)");
        if (type == "IEND") return;
        at += 12 + length;
        in.seekg(static_cast<std::streamoff>(at));
    }
}

// The module, after the checks every read needs (a regular file; PNG chunk lengths).
const oiio_module::Table& checked_module(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw ImageInputError("no such image file");
    check_png_chunks(path);
    try {
        return oiio_module_table();
    } catch (const std::runtime_error& e) {
        throw ImageInputError(e.what());
    }
}

}  // namespace

ImageSize read_image_size(const std::string& path) {
    oiio_module::Image header;
    std::string error;
    if (!checked_module(path).read_size(path, header, error)) throw ImageInputError(error);
    return {header.width, header.height, header.channels};
}

HeightImage read_height_image(const std::string& path, int max_side) {
    oiio_module::Image image;
    std::string error;
    if (!checked_module(path).read(path, max_side, image, error)) throw ImageInputError(error);
    if (image.width > max_side || image.height > max_side)
        throw ImageInputError("the image is " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                              " pixels; a height map may have at most " + std::to_string(max_side) + " per side");
    const int channels = image.channels;
    HeightImage out;
    out.width = image.width;
    out.height = image.height;
    if (channels == 1) {  // the pixels are the heights
        out.values = std::move(image.pixels);
        out.values.resize(static_cast<std::size_t>(image.width) * image.height);
        return out;
    }
    out.values.resize(static_cast<std::size_t>(image.width) * image.height);
    for (std::size_t p = 0; p < out.values.size(); ++p) {
        const float* px = &image.pixels[p * channels];
        out.values[p] = channels >= 3 ? static_cast<float>(0.2126 * px[0] + 0.7152 * px[1] + 0.0722 * px[2]) : px[0];
    }
    return out;
}

}  // namespace lanecast
