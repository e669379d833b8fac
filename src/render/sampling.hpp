// SPDX-License-Identifier: Apache-2.0
// src/render/sampling.hpp — the integrator's random numbers and stratified camera samples.
//
// Random numbers: lowbias32 (C. Wellons, "Prospecting for Hash Functions", 2018), an integer
// hash; the top 24 bits of a hash give an exact float in [0, 1). Keys: pixel index and sample
// number for camera rays, chained per bounce and branch, then (light, light sample).
#pragma once

#include "soa/vec3.hpp"
#include "src/render/camera.hpp"

#include <cmath>
#include <cstdint>

namespace lanecast::integrator {

inline std::uint32_t mix32(std::uint32_t x) noexcept {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}
inline std::uint32_t hash2(std::uint32_t a, std::uint32_t b) noexcept { return mix32(a ^ mix32(b + 0x9e3779b9u)); }
// The top 24 bits as a float in [0, 1): exact (an integer < 2^24 times a power of two).
inline float unit_float(std::uint32_t h) noexcept { return static_cast<float>(h >> 8) * 0x1p-24f; }

// Sample k of n in a stratified grid of ceil(sqrt(n)) columns, jittered by (u, v): a point of
// [0, 1)^2 (computed in double, rounded once).
inline void stratified(int k, int n, float u, float v, double& x, double& y) noexcept {
    const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    const int rows = (n + cols - 1) / cols;
    x = (static_cast<double>(k % cols) + u) / cols;
    y = (static_cast<double>(k / cols) + v) / rows;
}

// The camera ray through (px + ox, py + oy), ox, oy in [0, 1): camera.hpp's formula with the
// pixel centre's 0.5 replaced by the jitter (in double, rounded to float once).
inline Vec3<float> jittered_direction(const CameraBasis& cam, int px, int py, double ox, double oy) noexcept {
    const double aspect = static_cast<double>(cam.width) / static_cast<double>(cam.height);
    const double sx = (2.0 * (px + ox) / cam.width - 1.0) * cam.tan_half_fov * aspect;
    const double sy = (1.0 - 2.0 * (py + oy) / cam.height) * cam.tan_half_fov;
    const Vec3<double> d = (cam.forward + cam.right * sx) + cam.up * sy;
    const Vec3<double> u = d * (1.0 / std::sqrt(dot(d, d)));
    return {static_cast<float>(u.x), static_cast<float>(u.y), static_cast<float>(u.z)};
}

}  // namespace lanecast::integrator
