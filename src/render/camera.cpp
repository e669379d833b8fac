// SPDX-License-Identifier: Apache-2.0
// src/render/camera.cpp — primary ray generation (see camera.hpp for the exact definition).
#include "src/render/camera.hpp"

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
    const double aspect = static_cast<double>(cam.width) / static_cast<double>(cam.height);
    const double sx = (2.0 * (px + 0.5) / cam.width - 1.0) * cam.tan_half_fov * aspect;
    const double sy = (1.0 - 2.0 * (py + 0.5) / cam.height) * cam.tan_half_fov;
    const Vec3<double> d = (cam.forward + cam.right * sx) + cam.up * sy;
    return to_float(normalize_d(d));
}

Vec3<float> camera_origin(const CameraBasis& cam) noexcept { return to_float(cam.eye); }

void generate_primary_rays(const CameraBasis& cam, int x0, int y0, int w, int h, RaySoA& rays) {
    rays.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    const Vec3<float> org = camera_origin(cam);
    std::size_t i = 0;
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x)
            rays.set(i++, org, primary_direction(cam, x, y), 0.0f, std::numeric_limits<float>::infinity());
}

}  // namespace lanecast
