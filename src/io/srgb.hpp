// SPDX-License-Identifier: Apache-2.0
// src/io/srgb.hpp — linear radiance to sRGB, as the image files and 8-bit renders get it.
//
// What must stay true: srgb8() gives the byte the PNG (and every 8-bit) output writes for the
// same linear value: the PNG writer (src/io/png_output.cpp) and render_tile's 8-bit pixels use
// it, through Srgb8Table, which equals it for every float. The formats written through
// OpenImageIO (src/io/oiio_module.cpp) get srgb_encode()'s floats, which OpenImageIO rounds to
// the nearest integer in its 4-wide path (all but the last n mod 4 values of a buffer) and by
// v * 255 + 0.5 truncated in its scalar tail (different only within an ulp of a code boundary).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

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

// srgb8() by table, for whole images: equal to srgb8() for every float (srgb8 is monotone in
// its argument, so code k begins at the smallest float whose srgb8 is k; tests/test_png.cpp
// checks every boundary and a sweep of [0, 1]). thresholds[k] is that float; bucket[i] is the
// code at the first float of bucket i, a bucket being the 2^15 floats that share their top 17
// bits; a lookup is one bucket read and at most one step up the thresholds, taken without a
// branch: a bucket spans at most two codes (a bucket is 1/256 of an octave, and one code of the
// curve is never narrower than that: tests/test_png.cpp checks the table against srgb8 on both
// sides of every code boundary). Built once, on first use, from srgb8 itself.
class Srgb8Table {
public:
    static const Srgb8Table& get() {
        static const Srgb8Table table;
        return table;
    }
    std::uint8_t operator()(float linear) const noexcept {
        if (!(linear > 0.0f)) return 0;  // NaN, negative, zero
        if (linear >= 1.0f) return 255;
        const std::uint32_t code = bucket_[bits(linear) >> kShift];
        return static_cast<std::uint8_t>(code + (linear >= thresholds_[code + 1] ? 1u : 0u));
    }

private:
    static constexpr int kShift = 15;
    static constexpr std::uint32_t kOneBits = 0x3f800000u;  // 1.0f
    static std::uint32_t bits(float x) noexcept {
        std::uint32_t b;
        std::memcpy(&b, &x, sizeof b);
        return b;
    }
    static float from_bits(std::uint32_t b) noexcept {
        float x;
        std::memcpy(&x, &b, sizeof x);
        return x;
    }
    Srgb8Table() {
        thresholds_[0] = 0.0f;
        for (std::uint32_t k = 1; k < 256; ++k) {  // the first float in [0, 1] with srgb8 >= k
            std::uint32_t lo = 0, hi = kOneBits;   // srgb8(lo) < k <= srgb8(hi)
            while (hi - lo > 1) {
                const std::uint32_t mid = lo + (hi - lo) / 2;
                (srgb8(from_bits(mid)) >= k ? hi : lo) = mid;
            }
            thresholds_[k] = from_bits(hi);
        }
        thresholds_[256] = 2.0f;  // above every value looked up (they are below 1)
        std::uint32_t code = 0;
        for (std::uint32_t i = 0; i < kBuckets; ++i) {
            const float first = from_bits(i << kShift);
            while (code < 255 && first >= thresholds_[code + 1]) ++code;
            bucket_[i] = static_cast<std::uint8_t>(code);
        }
    }
    static constexpr std::uint32_t kBuckets = kOneBits >> kShift;
    float thresholds_[257];
    std::uint8_t bucket_[kBuckets];
};

}  // namespace lanecast
