// SPDX-License-Identifier: Apache-2.0
// lanecast/io.hpp — writing images and files the way the lanecast CLI does (lanecast::io).
//
// Component lanecast::io (links libpng, libdeflate and assimp; every image format but PNG output goes through
// OpenImageIO in the module LIBDIR/lanecast/liblanecast_oiio.so, opened on first use, so a
// program that writes only PNG never loads OpenImageIO; LANECAST_OIIO_MODULE may name the
// module's file). An output is opened before the work, so a path that
// cannot be written is refused before anything is rendered, and then committed whole or not at
// all: a regular file is replaced atomically (a temporary file in its directory, checked
// writes, fsync, rename), FIFOs, devices and the standard streams ("-", /dev/stdout) are written
// through. Images are encoded completely in memory, in the format of the path's extension (png,
// exr, tif, jpg, ... as OpenImageIO writes them): float formats (exr, hdr) get linear half
// floats, 8- and 16-bit formats the sRGB curve, clamped (+Inf is the brightest value, never
// black). Files carry no wall-clock time unless SOURCE_DATE_EPOCH sets one, so equal images give
// equal bytes. Every function here may be called from any thread; an OutputFile is used by one
// thread at a time.
#pragma once

#include "lanecast/export.hpp"

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace lanecast::io {

// Every error of this header; what() is one complete line, "PATH: error: ...".
struct LANECAST_API OutputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};
// An image that cannot be encoded in the path's format (unknown format, size refused, NaN pixels).
struct LANECAST_API ImageError : OutputError {
    using OutputError::OutputError;
};

class OutputFileImpl;  // private
// A file that is either replaced whole or left untouched. Opening checks that the path can be
// written (its directory exists and is writable, it is not a directory) and holds an unnamed
// temporary file; commit() writes it. Destroying an OutputFile that was never committed leaves
// the old target as it was. SIGINT, SIGTERM and SIGHUP remove pending temporary files before the
// process dies of the signal.
class LANECAST_API OutputFile {
public:
    // Throws OutputError when the path cannot be written.
    explicit OutputFile(std::string path);
    ~OutputFile();
    OutputFile(OutputFile&&) noexcept;
    OutputFile& operator=(OutputFile&&) noexcept;
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    // Writes the whole file, once. Throws OutputError; a replaced target is then unchanged.
    void commit(std::string_view bytes);
    // The path as given.
    const std::string& path() const noexcept;
    // True when both name the same file (character devices such as /dev/null never do).
    bool same_file_as(const OutputFile& other) const;

private:
    std::unique_ptr<OutputFileImpl> impl_;
};

// Throws ImageError unless the path's extension names a format that can be encoded into memory
// (or when SOURCE_DATE_EPOCH is set but not a number of seconds). Needs only the path.
LANECAST_API void check_image_format(const std::string& path);

// Throws ImageError if the path's format refuses a width x height image (call it before
// rendering, so a render is never thrown away at the end).
LANECAST_API void check_image_size(const std::string& path, int width, int height);

// The complete file, in the format of the path's extension, of `rgb`: width x height pixels of 3
// linear floats, row-major from the top row, packed (the caller's buffer, only read). Throws
// ImageError for NaN pixels ("N pixels are not a number (the first at x X, y Y)") or an encoder
// failure.
LANECAST_API std::vector<unsigned char> encode_image(const float* rgb, int width, int height, const std::string& path);

// True when the path's format is 8-bit sRGB (png): encode_image_srgb8() then encodes the same file
// as encode_image() from the bytes render_image writes as PixelFormat::rgb8_srgb, so a caller can
// render straight into a quarter of the memory.
LANECAST_API bool takes_srgb8(const std::string& path);
// The complete file of `rgb8`: width x height pixels of 3 sRGB bytes (PixelFormat::rgb8_srgb),
// packed, row-major from the top row. Throws ImageError unless takes_srgb8(path).
LANECAST_API std::vector<unsigned char> encode_image_srgb8(const unsigned char* rgb8, int width, int height,
                                                           const std::string& path);

// encode_image() into an OutputFile of `path`, committed.
LANECAST_API void write_image(const float* rgb, int width, int height, const std::string& path);

}  // namespace lanecast::io
