// SPDX-License-Identifier: Apache-2.0
// src/geometry/sphere_sweep_build.cpp — make_sphere_sweep: a sphere sweep's segments in power form,
// their bounding spheres and the sweep's bounds (src/geometry/sphere_sweep.hpp).
//
// Catmull-Rom segments take the spheres k - 1 .. k + 2 and run from sphere k to k + 1 with
// tangents half the difference of their neighbours; uniform B-spline segments blend the same
// four with the cubic B-spline basis (POV-Ray's Catmull_Rom_Matrix and B_Matrix, the standard
// forms). Centre and radius follow the same basis. A segment's bounding sphere comes from its
// Bézier form: the curve lies in the hull of its Bézier control points and r(s) is at most the
// largest |radius control|, so a sphere about the controls' box centre of radius max |b_j - m| +
// max |rho_j| holds every sphere of the segment.
#include "src/geometry/sphere_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lanecast {

namespace {

// Power form (coefficients of s^0 .. s^3) of one coordinate of a segment over the four inputs.
using Power = std::array<double, 4>;

Power catmull_rom(double p0, double p1, double p2, double p3) {
    return {p1, 0.5 * (p2 - p0), 0.5 * (2 * p0 - 5 * p1 + 4 * p2 - p3), 0.5 * (-p0 + 3 * p1 - 3 * p2 + p3)};
}
Power b_spline(double p0, double p1, double p2, double p3) {
    return {(p0 + 4 * p1 + p2) / 6, (p2 - p0) / 2, (p0 - 2 * p1 + p2) / 2, (-p0 + 3 * p1 - 3 * p2 + p3) / 6};
}
// The Bézier controls of a cubic power form.
std::array<double, 4> bezier_controls(const Power& a) {
    return {a[0], a[0] + a[1] / 3, a[0] + (2 * a[1] + a[2]) / 3, a[0] + a[1] + a[2] + a[3]};
}

}  // namespace

SphereSweepSoA::Row make_sphere_sweep(const std::vector<std::array<double, 4>>& spheres, SweepSpline spline,
                                      const Affine3& object_to_world) {
    if (!object_to_world.invertible()) throw std::invalid_argument("transform is singular or not finite");
    const std::size_t n = spheres.size(), least = spline == SweepSpline::linear ? 2 : 4;
    const char* name = spline == SweepSpline::linear ? "linear" : spline == SweepSpline::cubic ? "cubic" : "b_spline";
    if (n < least)
        throw std::invalid_argument(std::string("a ") + name + " sphere sweep needs at least " + std::to_string(least) +
                                    " spheres, got " + std::to_string(n));
    for (std::size_t k = 0; k < n; ++k) {
        for (const double x : spheres[k])
            if (!std::isfinite(x)) throw std::invalid_argument("sphere sweep values must be finite (sphere " + std::to_string(k) + ")");
        if (!(spheres[k][3] > 0))
            throw std::invalid_argument("a sphere sweep radius must be > 0 (sphere " + std::to_string(k) + ")");
    }
    SphereSweepSoA::Row row;
    row.degree = spline == SweepSpline::linear ? 1 : 3;
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    const std::size_t segments = spline == SweepSpline::linear ? n - 1 : n - 3;
    for (std::size_t k = 0; k < segments; ++k) {
        // power[c]: the coordinate c (x, y, z, radius) of the segment.
        Power power[4];
        for (int c = 0; c < 4; ++c) {
            if (spline == SweepSpline::linear) {
                const double a = spheres[k][c], b = spheres[k + 1][c];
                power[c] = {a, b - a, 0, 0};
            } else {
                const double p0 = spheres[k][c], p1 = spheres[k + 1][c], p2 = spheres[k + 2][c], p3 = spheres[k + 3][c];
                power[c] = spline == SweepSpline::cubic ? catmull_rom(p0, p1, p2, p3) : b_spline(p0, p1, p2, p3);
            }
        }
        // The bounding sphere, from the Bézier controls.
        std::array<double, 4> ctrl[4];
        for (int c = 0; c < 4; ++c) ctrl[c] = bezier_controls(power[c]);
        double m[3];
        for (int c = 0; c < 3; ++c) {
            const auto [mn, mx] = std::minmax_element(ctrl[c].begin(), ctrl[c].end());
            m[c] = static_cast<double>(static_cast<float>(0.5 * (*mn + *mx)));
        }
        double reach = 0, rho = 0;
        for (int j = 0; j < 4; ++j) {
            reach = std::max(reach, std::hypot(ctrl[0][j] - m[0], ctrl[1][j] - m[1], ctrl[2][j] - m[2]));
            rho = std::max(rho, std::fabs(ctrl[3][j]));
        }
        SphereSweepSoA::Segment g;
        g.m = {static_cast<float>(m[0]), static_cast<float>(m[1]), static_cast<float>(m[2])};
        // Padded against the float rounding of the coefficients below (relative 2^-20 of the
        // segment's size).
        g.bound = static_cast<float>((reach + rho) * (1 + 0x1p-20));
        for (std::size_t j = 0; j < 4; ++j) {
            g.cx[j] = static_cast<float>(power[0][j] - (j == 0 ? m[0] : 0));
            g.cy[j] = static_cast<float>(power[1][j] - (j == 0 ? m[1] : 0));
            g.cz[j] = static_cast<float>(power[2][j] - (j == 0 ? m[2] : 0));
            g.r[j] = static_cast<float>(power[3][j]);
        }
        row.segments.push_back(g);
        for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], m[c] - double(g.bound)), hi[c] = std::max(hi[c], m[c] + double(g.bound));
    }
    const Vec3<double> center = object_to_world.translation();
    row.center = {static_cast<float>(center.x), static_cast<float>(center.y), static_cast<float>(center.z)};
    const Affine3 l = inverse_linear_part(object_to_world);
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) row.rows[static_cast<std::size_t>(3 * r + k)] = static_cast<float>(l.m[r][k]);
    row.bounds = placed_box_bounds(object_to_world, {lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]});
    return row;
}

}  // namespace lanecast
