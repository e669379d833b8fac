// SPDX-License-Identifier: Apache-2.0
// src/render/camera.cpp — primary ray generation (see camera.hpp for the exact definition).
//
// A rectangle's rays come from one template over the lane type D (double for one pixel,
// simd::doublev for a run of pixels of a row): the screen offsets sx (per column) and sy (per row)
// are scalar, every other step is an exactly rounded lane operation, so a pixel's direction is the
// same bits whichever D computed it (-ffp-contract=off).
#include "src/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace lanecast {

namespace {
Vec3<double> normalize_d(const Vec3<double>& a) noexcept {
    return a * (1.0 / std::sqrt(dot(a, a)));
}
Vec3<float> to_float(const Vec3<double>& a) noexcept {
    return {static_cast<float>(a.x), static_cast<float>(a.y), static_cast<float>(a.z)};
}
double screen_x(const CameraBasis& cam, int px) noexcept {
    const double aspect = static_cast<double>(cam.width) / static_cast<double>(cam.height);
    return (2.0 * (px + 0.5) / cam.width - 1.0) * cam.tan_half_fov * aspect;
}
double screen_y(const CameraBasis& cam, int py) noexcept {
    return (1.0 - 2.0 * (py + 0.5) / cam.height) * cam.tan_half_fov;
}
// normalize((f + sx r) + sy u) in lanes of D.
template <class D>
Vec3<D> direction_lanes(const CameraBasis& cam, const D& sx, const D& sy) noexcept {
    const Vec3<D> f{D(cam.forward.x), D(cam.forward.y), D(cam.forward.z)};
    const Vec3<D> r{D(cam.right.x), D(cam.right.y), D(cam.right.z)};
    const Vec3<D> u{D(cam.up.x), D(cam.up.y), D(cam.up.z)};
    const Vec3<D> d = (f + r * sx) + u * sy;
    return d * (D(1.0) / simd::sqrt(dot(d, d)));
}
}  // namespace

CameraBasis make_camera(const CameraSpec& spec, int width, int height) noexcept {
    CameraBasis cam;
    cam.eye = spec.eye;
    cam.forward = normalize_d(spec.target - spec.eye);
    cam.right = normalize_d(cross(spec.up, cam.forward));
    cam.up = cross(cam.forward, cam.right);
    cam.tan_half_fov = std::tan(0.5 * spec.fov_y_degrees * std::numbers::pi / 180.0);
    cam.width = width;
    cam.height = height;
    return cam;
}

Vec3<float> primary_direction(const CameraBasis& cam, int px, int py) noexcept {
    return to_float(direction_lanes<double>(cam, screen_x(cam, px), screen_y(cam, py)));
}

Vec3<float> camera_origin(const CameraBasis& cam) noexcept { return to_float(cam.eye); }

void generate_primary_rays(const CameraBasis& cam, int x0, int y0, int w, int h, RaySoA& rays) {
    using D = simd::doublev;
    constexpr int kLanes = static_cast<int>(simd::width_v<D>);
    rays.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    const Vec3<float> org = camera_origin(cam);
    // Runs of kLanes columns; the lanes past the rectangle's right edge are computed and dropped.
    for (int xr = x0; xr < x0 + w; xr += kLanes) {
        const int lanes = std::min(kLanes, x0 + w - xr);
        alignas(64) double sx[kLanes];
        for (int l = 0; l < kLanes; ++l) sx[l] = screen_x(cam, xr + std::min(l, lanes - 1));
        const D sx_lanes = simd::load<D>(sx);
        for (int y = y0; y < y0 + h; ++y) {
            const Vec3<D> d = direction_lanes<D>(cam, sx_lanes, D(screen_y(cam, y)));
            alignas(64) double dx[kLanes], dy[kLanes], dz[kLanes];
            simd::store<D>(dx, d.x), simd::store<D>(dy, d.y), simd::store<D>(dz, d.z);
            std::size_t i = static_cast<std::size_t>(y - y0) * static_cast<std::size_t>(w) + static_cast<std::size_t>(xr - x0);
            for (int l = 0; l < lanes; ++l, ++i)
                rays.set(i, org, {static_cast<float>(dx[l]), static_cast<float>(dy[l]), static_cast<float>(dz[l])}, 0.0f,
                         std::numeric_limits<float>::infinity());
        }
    }
}

}  // namespace lanecast
