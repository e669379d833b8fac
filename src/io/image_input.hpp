// SPDX-License-Identifier: Apache-2.0
// src/io/image_input.hpp — reading a height map through OpenImageIO (height fields), in the
// module loaded on first use (src/io/oiio_module.hpp).
//
// Any format OpenImageIO reads (png, tif, exr, pgm, ...). Values are the stored pixel values,
// integer formats scaled to [0, 1] (OpenImageIO's conversion to float; no transfer curve is
// undone: a height map's 0..255 are heights, not colours). One-channel and gray + alpha images
// give their first channel; colour images their Rec. 709 luma 0.2126 R + 0.7152 G + 0.0722 B.
#pragma once

#include "src/internal_api.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace lanecast {

struct ImageInputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct HeightImage {
    int width = 0, height = 0;
    std::vector<float> values;  // row-major, row 0 = the image's top row
};

// The size of the image at `path` from its header alone (no pixels are read), so a caller can
// check the memory reading it takes first. Throws ImageInputError as read_height_image does.
struct ImageSize {
    int width = 0, height = 0, channels = 0;
};
LANECAST_INTERNAL_API ImageSize read_image_size(const std::string& path);

// Throws ImageInputError with OpenImageIO's reason when the file is missing or unreadable, or
// when the image is larger than max_side pixels along either axis.
LANECAST_INTERNAL_API HeightImage read_height_image(const std::string& path, int max_side);

}  // namespace lanecast
