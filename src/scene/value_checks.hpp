// SPDX-License-Identifier: Apache-2.0
// src/scene/value_checks.hpp — what the JSON loader (load_scene.cpp) and validate()
// (validate.cpp) share, so a scene built in code is held to the same limits and its errors read
// the same: the value limits, the number format of messages and the JSON path of a member.
// A limit changed here changes both; the loader's bad-scene corpus and tests/test_validate.cpp
// check that they still agree.
#pragma once

#include "src/scene/suggest.hpp"

#include <algorithm>
#include <cctype>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>

namespace lanecast::scene {

// Every number of a scene must fit a float: the kernels work in float.
inline constexpr double kFloatMax = std::numeric_limits<float>::max();

// Bounds that keep every pixel sum finite in float (each value alone may be in the float range
// while products and sums of them are not, and an overflowing pixel renders black). Per camera
// sample the renderer adds ambient * ka * color + emission + sum over lights (and area-light
// samples, which split a light's radiance) of radiance * (kd * color + ks * specular_color),
// with every cosine, spot and shadow factor in [0, 1]; a visible emitter shows its colour.
// Reflection and refraction add children of weight kr w and kt w (kr, kt <= 1) over at most 16
// bounces, at most 2^17 paths in all, and a pixel sums at most 256 samples before dividing. With
//   ambient + sum of every light's color * intensity <= kMaxRadiance (per channel),
//   emission and a visible area light's colour <= kMaxRadiance,
//   ka * color, kd * color and ks * specular_color <= kMaxReflectance (per channel),
// one sample is at most 3 kMaxReflectance kMaxRadiance + kMaxRadiance < 4e26 and a pixel sum at
// most 2^17 * 256 * 4e26 < 1.4e34, far inside FLT_MAX (3.4e38) even with rounding. Distance
// attenuation 1 / (c + l d + q d^2) is the one factor that can exceed 1 and is not bounded here.
inline constexpr double kMaxRadiance = 1e20;
inline constexpr double kMaxReflectance = 1e6;

// Integer ranges (inclusive); the bound of 16 bounces and 256 samples is the one above.
inline constexpr int kMaxAreaLightSamples = 4096;  // rect, disc "samples": 1..
inline constexpr int kMaxRenderDepth = 16;          // "max_depth": 0..
inline constexpr int kMaxSamplesPerPixel = 256;     // "samples_per_pixel": 1..

// A number as messages print it: the shortest form of ostream's default (6 significant digits),
// "1e+20", "0.5", "-1". A value written in the file as it prints reads the same in the loader's
// messages (which quote the file's text) and in validate()'s.
inline std::string format_number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// A key that a JSON path may name with a dot: [A-Za-z_][A-Za-z0-9_]*.
inline bool is_identifier(std::string_view s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// A member's JSON path, for messages: parent.key, or parent["key"] when the key is not an
// identifier (quotes and backslashes escaped); keys over kMaxQuotedName bytes are shortened.
inline std::string member_path(const std::string& parent, std::string_view key) {
    const std::string name = shortened(key);
    if (!is_identifier(key)) {
        std::string escaped;
        for (char c : name) escaped += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
        return parent + "[\"" + escaped + "\"]";
    }
    return parent.empty() ? name : parent + "." + name;
}

}  // namespace lanecast::scene
