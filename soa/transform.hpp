// SPDX-License-Identifier: Apache-2.0
// soa/transform.hpp — affine transforms (3x4 matrices in double) for compile-time geometry math.
//
// An Affine3 maps object space to world space: w = L x + t, stored row-major as m[row][col] with
// the translation t in column 3. It lives in double because it is only used while compiling a
// scene (composing user transforms, inverting them, folding them into SoA columns); kernels never
// see it. What the kernels see instead are per-primitive float columns (a world-to-object linear
// map plus a world-space centre, see TorusSoA / QuadricSoA in soa/primitives.hpp).
//
// Conventions (POV-Ray's and pbrt's): `then(a, b)` applies a first, then b, so a list of
// transform steps composes left to right. Points transform with L and t, directions with L only,
// normals with (L^-1)^T (pbrt-v4 Transform::ApplyInverse / "Normals", PBR 4th ed. §3.10.3).
// Angles are in degrees. Rotation matrices are the standard Rodrigues matrices: rotating by
// +90 degrees about +y takes +z to +x and +x to -z (in lanecast's left-handed frame that is
// clockwise seen from +y, which is POV-Ray's left-hand rule).
#pragma once

#include "soa/vec3.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace lanecast {

struct Affine3 {
    std::array<std::array<double, 4>, 3> m{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};

    static Affine3 identity() noexcept { return {}; }
    static Affine3 from_rows(const std::array<double, 12>& v) noexcept {
        Affine3 a;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) a.m[r][c] = v[static_cast<std::size_t>(4 * r + c)];
        return a;
    }
    static Affine3 translate(const Vec3<double>& t) noexcept {
        Affine3 a;
        a.m[0][3] = t.x, a.m[1][3] = t.y, a.m[2][3] = t.z;
        return a;
    }
    static Affine3 scale(const Vec3<double>& s) noexcept {
        Affine3 a;
        a.m[0][0] = s.x, a.m[1][1] = s.y, a.m[2][2] = s.z;
        return a;
    }
    // Rotation by `degrees` about the unit-length-normalised axis (Rodrigues).
    static Affine3 rotate(const Vec3<double>& axis, double degrees) noexcept {
        const double len = std::sqrt(dot(axis, axis));
        const Vec3<double> u = axis * (1.0 / len);
        const double th = degrees * std::numbers::pi / 180.0;
        const double c = std::cos(th), s = std::sin(th), k = 1.0 - c;
        Affine3 a;
        a.m[0] = {c + u.x * u.x * k, u.x * u.y * k - u.z * s, u.x * u.z * k + u.y * s, 0};
        a.m[1] = {u.y * u.x * k + u.z * s, c + u.y * u.y * k, u.y * u.z * k - u.x * s, 0};
        a.m[2] = {u.z * u.x * k - u.y * s, u.z * u.y * k + u.x * s, c + u.z * u.z * k, 0};
        return a;
    }
    // POV-Ray's rotate <x, y, z>: about x first, then y, then z.
    static Affine3 rotate_xyz(const Vec3<double>& degrees) noexcept;

    Vec3<double> point(const Vec3<double>& p) const noexcept {
        return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
                m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
                m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]};
    }
    Vec3<double> vector(const Vec3<double>& v) const noexcept {
        return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
                m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
    }
    // L^T v: with L the inverse's linear part this is the normal rule (T^-1)^T n.
    Vec3<double> transposed_vector(const Vec3<double>& v) const noexcept {
        return {m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z, m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
                m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z};
    }
    Vec3<double> translation() const noexcept { return {m[0][3], m[1][3], m[2][3]}; }
    double determinant() const noexcept {
        return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    }
    bool all_finite() const noexcept {
        for (const auto& row : m)
            for (double v : row)
                if (!std::isfinite(v)) return false;
        return true;
    }
    // Invertible and well enough conditioned to be used in float kernels: finite, and the
    // determinant is not negligible against the product of the rows' lengths (a relative test,
    // so uniform scaling by any factor keeps a transform valid).
    bool invertible() const noexcept {
        if (!all_finite()) return false;
        double scale = 1.0;
        for (const auto& row : m) scale *= std::sqrt(row[0] * row[0] + row[1] * row[1] + row[2] * row[2]);
        const double det = determinant();
        return scale > 0.0 && std::isfinite(scale) && std::fabs(det) > 1e-12 * scale;
    }
    // The inverse (callers check invertible() first).
    Affine3 inverse() const noexcept {
        const double det = determinant();
        const double id = 1.0 / det;
        Affine3 r;
        r.m[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) * id;
        r.m[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * id;
        r.m[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * id;
        r.m[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) * id;
        r.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * id;
        r.m[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * id;
        r.m[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) * id;
        r.m[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * id;
        r.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * id;
        const Vec3<double> t = r.vector(translation());
        r.m[0][3] = -t.x, r.m[1][3] = -t.y, r.m[2][3] = -t.z;
        return r;
    }
};

// b after a: (then(a, b)).point(p) == b.point(a.point(p)).
inline Affine3 then(const Affine3& a, const Affine3& b) noexcept {
    Affine3 r;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 4; ++j) {
            double s = (j == 3) ? b.m[i][3] : 0.0;
            for (int k = 0; k < 3; ++k) s += b.m[i][k] * a.m[k][j];
            r.m[i][j] = s;
        }
    }
    return r;
}

inline Affine3 Affine3::rotate_xyz(const Vec3<double>& degrees) noexcept {
    const Affine3 rx = rotate({1, 0, 0}, degrees.x);
    const Affine3 ry = rotate({0, 1, 0}, degrees.y);
    const Affine3 rz = rotate({0, 0, 1}, degrees.z);
    return then(then(rx, ry), rz);
}

}  // namespace lanecast
