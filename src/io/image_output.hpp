// src/io/image_output.hpp — writing a framebuffer through OpenImageIO, atomically.
//
// The format follows the file extension (png, exr, tif, jpg, and whatever else OpenImageIO
// writes). Float formats (exr, hdr, float tiff) get linear values; 8- and 16-bit formats get the
// sRGB transfer curve applied and are clamped. The image is written to a temporary file in the
// target's directory and renamed over the target, so a failure never leaves a partial image.
#pragma once

#include "src/render/framebuffer.hpp"

#include <stdexcept>
#include <string>

namespace lanecast {

struct ImageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Throws ImageError with "PATH: error: ..." on any failure (unknown extension, I/O error).
void write_image(const Framebuffer& fb, const std::string& path);

// True if OpenImageIO can write files with this path's extension.
bool image_format_supported(const std::string& path);

}  // namespace lanecast
