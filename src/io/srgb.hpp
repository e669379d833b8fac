// SPDX-License-Identifier: Apache-2.0
// src/io/srgb.hpp — linear radiance to sRGB, as the image files and 8-bit renders get it.
//
// What must stay true: srgb8() gives the byte the PNG (and every 8-bit) output writes for the
// same linear value. The image writer (src/io/image_output.cpp) applies srgb_encode() and hands
// the floats to OpenImageIO, whose float -> uint8 conversion rounds v * 255 to the nearest
// integer (its 4-wide path, which converts all but the last n mod 4 values of a buffer) and
// clamps to [0, 255]; srgb8() does the same. (Its scalar tail computes v * 255 + 0.5 in float
// and truncates, which differs only where that sum rounds up to the next integer, within an ulp
// of a code boundary.) tests/test_api_render.cpp checks srgb8 against decoded PNG files.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace lanecast {

// The sRGB transfer curve of a linear value, clamped to [0, 1] first (+Inf -> 1, -Inf -> 0).
inline float srgb_encode(float linear) noexcept {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

// The 8-bit sRGB code of a linear value (NaN is not a value the renderer produces: it gives 0).
inline std::uint8_t srgb8(float linear) noexcept {
    const float s = std::round(srgb_encode(linear) * 255.0f);
    return s > 0.0f ? static_cast<std::uint8_t>(std::min(s, 255.0f)) : std::uint8_t{0};
}

}  // namespace lanecast
