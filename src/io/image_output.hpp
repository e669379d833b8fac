// SPDX-License-Identifier: Apache-2.0
// src/io/image_output.hpp — encoding a framebuffer into an image file and writing it safely.
//
// The format follows the file extension: png with libpng (src/io/png_output.hpp), every other
// format (exr, tif, jpg, and the rest OpenImageIO writes into memory) through the OpenImageIO
// module, loaded on first use (src/io/oiio_module.hpp). Float formats (exr, hdr) get linear
// values in half floats; 8- and 16-bit formats get the sRGB transfer curve applied and are
// clamped; tif is 16-bit.
//
// What must stay true:
// - The image is encoded completely in memory first: no encoder ever writes to the file system,
//   because some of them ignore failed writes. The bytes then go through an OutputFile
//   (src/io/output_file.hpp): checked writes, fsync, rename over the target, fsync of the
//   directory; FIFOs, devices and the standard streams are written through. A format whose
//   OpenImageIO writer cannot encode into memory is refused rather than written unchecked.
// - Formats and sizes are checked before the render: check_image_format() needs only the path,
//   check_image_size() asks the format for the real size (some refuse sizes: IFF above 8192
//   pixels a side, PNG above 1,000,000), so a render is never thrown away at the end.
// - Non-finite pixels: +Inf (and any value above the format's range) becomes the format's
//   largest value (white in 8- and 16-bit formats, 65504, the largest half, in EXR and HDR);
//   negative values and -Inf become 0. NaN is an error: encode_image() throws "N pixels are not
//   a number (the first at x X, y Y)" and nothing is written. A pixel never turns silently black.
// - The files are deterministic: two renders of the same scene give identical bytes. No
//   wall-clock time is written: the time (PNG's tIME, OpenImageIO's DateTime) is left out unless
//   the environment sets SOURCE_DATE_EPOCH (seconds since 1970, UTC), whose time is then written.
#pragma once

#include "soa/framebuffer.hpp"
#include "src/io/output_file.hpp"

#include <string>
#include <vector>

namespace lanecast {

// what() is a complete message: "PATH: error: ..." (the public type, lanecast/io.hpp).
using ImageError = io::ImageError;

// Throws ImageError if the path's extension names no format that can be encoded into memory (or
// the OpenImageIO module a non-PNG format needs cannot be loaded), or if SOURCE_DATE_EPOCH is set
// but not a number of seconds.
void check_image_format(const std::string& path);

// Throws ImageError if the format refuses a width x height image.
void check_image_size(const std::string& path, int width, int height);

// The complete file, in the format of the path's extension, of width x height packed pixels of
// 3 linear floats. Throws ImageError (NaN pixels, encoder failure).
std::vector<unsigned char> encode_image(const float* rgb, int width, int height, const std::string& path);
// True for the formats encoded from the sRGB bytes themselves (png); encode_image_srgb8() takes
// 3 bytes per pixel (PixelFormat::rgb8_srgb) and gives encode_image()'s file of the same image.
bool takes_srgb8(const std::string& path);
std::vector<unsigned char> encode_image_srgb8(const unsigned char* rgb8, int width, int height, const std::string& path);
inline std::vector<unsigned char> encode_image(const Framebuffer& fb, const std::string& path) {
    return encode_image(fb.rgb.data(), fb.width, fb.height, path);
}

// encode_image() and OutputFile in one step.
void write_image(const float* rgb, int width, int height, const std::string& path);
inline void write_image(const Framebuffer& fb, const std::string& path) { write_image(fb.rgb.data(), fb.width, fb.height, path); }

}  // namespace lanecast
