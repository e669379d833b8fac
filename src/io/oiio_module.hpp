// SPDX-License-Identifier: Apache-2.0
// src/io/oiio_module.hpp — the image formats behind OpenImageIO, as a module loaded on first use.
//
// Debian's OpenImageIO pulls in some 260 shared libraries (OpenCV, FFmpeg, OpenVDB, DCMTK, ...)
// whose loading and static initialisers cost about 0.3 s of wall-clock time before main(). So
// lanecast_io does not link it: PNG, the default output, is written with libdeflate
// (src/io/png_output.cpp), and every other format goes through liblanecast_oiio.so, a module
// (src/io/oiio_module.cpp) that src/io/oiio_loader.cpp opens with dlopen the first time such a
// format is checked, read or written. A process that never touches one never loads OpenImageIO.
//
// What must stay true:
// - The module and its loader come from the same build (one tree, one compiler, one libstdc++),
//   so the table below may carry C++ types; the loader refuses a table whose version or size
//   differs (a module left over from another build).
// - No exception crosses the boundary: every entry is noexcept, returns false on failure and
//   puts the complete reason in `error`; the loader's callers turn it into their error type.
// - The module holds no lanecast state: it links OpenImageIO only, never lanecast's objects
//   (two copies of a static would otherwise diverge).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lanecast::oiio_module {

inline constexpr std::uint32_t kVersion = 1;

// The reader's view of an image: pixel values as floats (integer formats scaled to [0, 1] by
// OpenImageIO), row-major from the top row, `channels` per pixel.
struct Image {
    int width = 0, height = 0, channels = 0;
    std::vector<float> pixels;
};

struct Table {
    std::uint32_t version = kVersion;
    std::uint32_t size = sizeof(Table);
    // The path's extension names a format OpenImageIO encodes into memory.
    bool (*check_format)(const std::string& path, std::string& error) noexcept;
    // The format takes a width x height image (opened on a scratch proxy, nothing written).
    bool (*check_size)(const std::string& path, int width, int height, std::string& error) noexcept;
    // The file's bytes of `pixels`: width x height x 3 floats already in the format's encoding
    // (sRGB-encoded for integer formats, clamped linear for float ones). `date_time` is written
    // as DateTime when not empty.
    bool (*encode)(const std::string& path, const float* pixels, int width, int height, const std::string& date_time,
                   std::vector<unsigned char>& bytes, std::string& error) noexcept;
    // The image's size and channel count from its header alone.
    bool (*read_size)(const std::string& path, Image& header, std::string& error) noexcept;
    // The whole image, from one open of the file; when a side exceeds max_side only its size
    // (no pixels are read or allocated: the caller refuses it).
    bool (*read)(const std::string& path, int max_side, Image& image, std::string& error) noexcept;
};

}  // namespace lanecast::oiio_module

// The module's one exported symbol.
extern "C" const lanecast::oiio_module::Table* lanecast_oiio_module_table();
