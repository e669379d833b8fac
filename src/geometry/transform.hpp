// SPDX-License-Identifier: Apache-2.0
// src/geometry/transform.hpp — applying an object's affine transform at scene compile time.
//
// lanecast never keeps a per-object matrix for a kernel to multiply by when the transform can be
// folded into the primitive's own SoA data, because that is cheaper per ray:
//   * sphere  -> an ellipsoid quadric (EllipsoidKind) unless the transform is a translation
//                plus uniform scale, which stays a sphere (new centre and radius);
//   * quadric -> a quadric: Q' = M^-T Q M^-1 in 4x4 form (transform_quadric, quadric.hpp), the
//                translation kept as the quadric's centre;
//   * torus   -> its unit frame: x = L (w - c), L = (linear part)^-1 / R (torus.hpp). The kernel
//                takes the ray into that frame (o' = L(o - c), d' = L d, d' NOT renormalised, so the
//                hit distance t needs no mapping back) and maps the normal back with L^T, i.e. the
//                (T^-1)^T rule, then renormalises;
//   * plane   -> point M p, normal (M^-1)^T n (transform_normal);
//   * triangle and mesh vertices -> M v.
// Normals always use (M^-1)^T: for a non-uniform scale the naive M n is not perpendicular to the
// transformed surface (tests/test_transform.cpp asserts both). Singular or non-finite transforms
// are rejected by Affine3::invertible() with std::invalid_argument (the scene loader turns it
// into a positioned error).
#pragma once

#include "soa/transform.hpp"
#include "src/geometry/quadric.hpp"

#include <cmath>
#include <stdexcept>

namespace lanecast {

inline void require_invertible(const Affine3& m) {
    if (!m.invertible()) throw std::invalid_argument("transform is singular or not finite");
}

// (M^-1)^T n, normalised.
inline Vec3<double> transform_normal(const Affine3& object_to_world, const Vec3<double>& n) {
    require_invertible(object_to_world);
    const Vec3<double> w = object_to_world.inverse().transposed_vector(n);
    return w * (1.0 / std::sqrt(dot(w, w)));
}

// True when the linear part is a rotation times a uniform scale s (so a sphere stays a sphere).
inline bool is_similarity(const Affine3& m, double& scale) noexcept {
    const Vec3<double> c0{m.m[0][0], m.m[1][0], m.m[2][0]}, c1{m.m[0][1], m.m[1][1], m.m[2][1]},
        c2{m.m[0][2], m.m[1][2], m.m[2][2]};
    const double l0 = dot(c0, c0), l1 = dot(c1, c1), l2 = dot(c2, c2);
    const double tol = 1e-12 * (l0 + l1 + l2);
    scale = std::sqrt(l0);
    return std::fabs(l0 - l1) <= tol && std::fabs(l0 - l2) <= tol && std::fabs(dot(c0, c1)) <= tol &&
           std::fabs(dot(c0, c2)) <= tol && std::fabs(dot(c1, c2)) <= tol;
}

// A sphere under a general transform: the ellipsoid quadric through the transformed points.
inline QuadricPrimitive sphere_as_quadric(const Vec3<double>& center, double radius, const Affine3& object_to_world) {
    return make_quadric(QuadricShape::ellipsoid, {radius, radius, radius}, {},
                        then(Affine3::translate(center), object_to_world));
}

struct TransformedPlane {
    Vec3<double> point, normal;
};
inline TransformedPlane transform_plane(const Vec3<double>& point, const Vec3<double>& normal,
                                        const Affine3& object_to_world) {
    return {object_to_world.point(point), transform_normal(object_to_world, normal)};
}

}  // namespace lanecast
