// SPDX-License-Identifier: Apache-2.0
// src/render/camera.hpp — the pinhole camera and its primary rays, exactly as docs/workloads.md.
//
// Left-handed (+x right, +y up, looking along +z, as POV-Ray and pbrt). The basis and each pixel's
// direction are computed in double without contraction and rounded to float once at the end:
//   f = normalize(target - eye), r = normalize(cross(up, f)), u = cross(f, r)
//   sx = (2 (px + 0.5) / W - 1) tan(fov/2) W/H,  sy = (1 - 2 (py + 0.5) / H) tan(fov/2)
//   dir = float(normalize((f + sx r) + sy u)),  org = float(eye)
// Pixel (0, 0) is the top-left; rows run top to bottom. This is scalar set-up code, not a kernel.
#pragma once

#include "soa/rays.hpp"
#include "src/scene/compiled_scene.hpp"

namespace lanecast {

struct CameraBasis {
    Vec3<double> eye, forward, right, up;
    double tan_half_fov = 0;
    int width = 0, height = 0;
};

CameraBasis make_camera(const CameraSpec& spec, int width, int height) noexcept;

// The direction through the centre of pixel (px, py), rounded to float.
Vec3<float> primary_direction(const CameraBasis& cam, int px, int py) noexcept;
Vec3<float> camera_origin(const CameraBasis& cam) noexcept;

// Rays of the pixels of the rectangle [x0, x0 + w) x [y0, y0 + h), row-major, into `rays`
// (resized to w * h; t in [0, +inf)).
void generate_primary_rays(const CameraBasis& cam, int x0, int y0, int w, int h, RaySoA& rays);

}  // namespace lanecast
