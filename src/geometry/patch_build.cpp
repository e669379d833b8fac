// SPDX-License-Identifier: Apache-2.0
// src/geometry/patch_build.cpp — a bicubic patch cut into the flat rows PatchKind intersects
// (src/geometry/patch.hpp), in double at scene compile time.
//
// Flatness-driven de Casteljau subdivision (Lane and Carpenter, "A generalized scan line
// algorithm for the computer display of parametrically defined surfaces", CGIP 11, 1979): a
// piece is halved, across the direction whose control polygon bends most, until its control
// points lie close to the bilinear surface of its corners and its normal cone (the cross
// products of its u- and v-hodograph control vectors) is narrow. Flat rows give Newton a start
// near the root and the BVH tight boxes; the narrow cone certifies most rays with one dot
// product (patch.hpp).
#include "src/geometry/patch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lanecast {

namespace {

using Points = PatchControlPoints;
using Vec3d = Vec3<double>;

Vec3d mid(const Vec3d& a, const Vec3d& b) { return (a + b) * 0.5; }

// The halves of the patch along u (i) or along v (j), de Casteljau at 1/2.
void halve(const Points& p, bool along_u, Points& lo, Points& hi) {
    for (int line = 0; line < 4; ++line) {
        const auto at = [&](int k) { return along_u ? 4 * line + k : 4 * k + line; };
        const Vec3d p0 = p[at(0)], p1 = p[at(1)], p2 = p[at(2)], p3 = p[at(3)];
        const Vec3d p01 = mid(p0, p1), p12 = mid(p1, p2), p23 = mid(p2, p3);
        const Vec3d p012 = mid(p01, p12), p123 = mid(p12, p23), m = mid(p012, p123);
        lo[at(0)] = p0, lo[at(1)] = p01, lo[at(2)] = p012, lo[at(3)] = m;
        hi[at(0)] = m, hi[at(1)] = p123, hi[at(2)] = p23, hi[at(3)] = p3;
    }
}

double diagonal(const Points& p) { return patch_points_diagonal(p); }

// The largest distance of a control point from the bilinear surface of the corners at its
// Greville abscissae (i / 3, j / 3).
double bilinear_deviation(const Points& p) {
    double worst = 0;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const double u = i / 3.0, v = j / 3.0;
            const Vec3d b = p[0] * ((1 - u) * (1 - v)) + p[3] * (u * (1 - v)) + p[12] * ((1 - u) * v) + p[15] * (u * v);
            worst = std::max(worst, length(p[4 * j + i] - b));
        }
    return worst;
}

// The largest second difference of the control polygon along u or v.
double bend(const Points& p, bool along_u) {
    double worst = 0;
    for (int line = 0; line < 4; ++line)
        for (int k = 0; k < 2; ++k) {
            const auto at = [&](int n) { return along_u ? p[4 * line + n] : p[4 * n + line]; };
            worst = std::max(worst, length(at(k + 2) - at(k + 1) * 2.0 + at(k)));
        }
    return worst;
}

double side_length(const Points& p, bool along_u) {
    return along_u ? length(p[3] - p[0]) + length(p[15] - p[12]) : length(p[12] - p[0]) + length(p[15] - p[3]);
}

struct Cone {
    Vec3d axis{0, 0, 1};
    double sine = 2;  // >= 1: no cone
};

// The cone of the cross products of the u-hodograph control vectors (P[i+1][j] - P[i][j]) with
// the v-hodograph ones (P[i][j+1] - P[i][j]); exact zeros (a collapsed edge) are skipped.
Cone normal_cone(const Points& p) {
    Vec3d cross_products[144];
    int n = 0;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 3; ++i)
            for (int l = 0; l < 3; ++l)
                for (int k = 0; k < 4; ++k) {
                    const Vec3d c = cross(p[4 * j + i + 1] - p[4 * j + i], p[4 * (l + 1) + k] - p[4 * l + k]);
                    const double len = length(c);
                    if (len > 0) cross_products[n++] = c * (1 / len);
                }
    Cone cone;
    if (n == 0) return cone;
    Vec3d sum{0, 0, 0};
    for (int k = 0; k < n; ++k) sum = sum + cross_products[k];
    const double len = length(sum);
    if (!(len > 0)) return cone;
    const Vec3d axis = sum * (1 / len);
    double lowest_cos = 1;
    for (int k = 0; k < n; ++k) lowest_cos = std::min(lowest_cos, dot(axis, cross_products[k]));
    if (!(lowest_cos > 0)) return cone;
    cone.axis = axis;
    // A margin for the kernel's float direction and rounded control points.
    cone.sine = std::min(2.0, std::sqrt(std::max(0.0, 1 - lowest_cos * lowest_cos)) + 1e-3);
    return cone;
}

PatchSoA::Row make_row(const Points& p, double u0, double v0, double du, double dv, const Cone& cone) {
    PatchSoA::Row r;
    Vec3<float> lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    for (std::size_t k = 0; k < 16; ++k) {
        const Vec3<float> q{float(p[k].x), float(p[k].y), float(p[k].z)};
        r.points[k] = q;
        lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
        hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
    }
    r.u0 = float(u0), r.v0 = float(v0), r.du = float(du), r.dv = float(dv);
    r.cone_axis = {float(cone.axis.x), float(cone.axis.y), float(cone.axis.z)};
    r.cone_sin = float(cone.sine);
    const double size = std::max(diagonal(p), double(std::numeric_limits<float>::min()));
    r.scale = float(size);
    // The box of the float control points holds the float patch (convex hull property), padded
    // for hit points rounded off the surface, as placed_box_bounds pads.
    const double pad = 1e-6 * std::max({size, std::fabs(double(lo.x)), std::fabs(double(lo.y)), std::fabs(double(lo.z)),
                                        std::fabs(double(hi.x)), std::fabs(double(hi.y)), std::fabs(double(hi.z))});
    const auto down = [](double x) { return std::nextafter(static_cast<float>(x), -std::numeric_limits<float>::infinity()); };
    const auto up = [](double x) { return std::nextafter(static_cast<float>(x), std::numeric_limits<float>::infinity()); };
    r.bounds.extend(Vec3<float>{down(lo.x - pad), down(lo.y - pad), down(lo.z - pad)});
    r.bounds.extend(Vec3<float>{up(hi.x + pad), up(hi.y + pad), up(hi.z + pad)});
    return r;
}

void subdivide(const Points& p, double u0, double v0, double du, double dv, int splits,
               std::vector<PatchSoA::Row>& rows) {
    const double size = diagonal(p);
    const Cone cone = normal_cone(p);
    const bool flat = bilinear_deviation(p) <= kPatchFlatness * size;
    if (splits >= kPatchBuildSplits || !(size > 0) || (flat && cone.sine <= kPatchConeSine)) {
        rows.push_back(make_row(p, u0, v0, du, dv, cone));
        return;
    }
    const double bend_u = bend(p, true), bend_v = bend(p, false);
    const bool along_u = std::max(bend_u, bend_v) > 1e-3 * size ? bend_u >= bend_v
                                                                : side_length(p, true) >= side_length(p, false);
    Points lo, hi;
    halve(p, along_u, lo, hi);
    if (along_u) {
        subdivide(lo, u0, v0, du / 2, dv, splits + 1, rows);
        subdivide(hi, u0 + du / 2, v0, du / 2, dv, splits + 1, rows);
    } else {
        subdivide(lo, u0, v0, du, dv / 2, splits + 1, rows);
        subdivide(hi, u0, v0 + dv / 2, du, dv / 2, splits + 1, rows);
    }
}

}  // namespace

double patch_points_diagonal(const PatchControlPoints& p) noexcept {
    Vec3d lo = p[0], hi = p[0];
    for (const Vec3d& q : p) {
        lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
        hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
    }
    return length(hi - lo);
}

std::vector<PatchSoA::Row> patch_rows(const PatchControlPoints& points, const Affine3& object_to_world) {
    if (!object_to_world.invertible()) throw std::invalid_argument("transform is singular or not finite");
    Points world;
    for (std::size_t k = 0; k < 16; ++k) {
        const Vec3d& q = points[k];
        if (!(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z)))
            throw std::invalid_argument("a patch's control points must be finite");
        world[k] = object_to_world.point(q);
        const Vec3d& w = world[k];
        if (!(std::fabs(w.x) <= 1e30 && std::fabs(w.y) <= 1e30 && std::fabs(w.z) <= 1e30))
            throw std::invalid_argument("a patch's placed control points must lie within +-1e30");
    }
    if (!(diagonal(world) > 0)) throw std::invalid_argument("the 16 control points are all the same point");
    std::vector<PatchSoA::Row> rows;
    subdivide(world, 0, 0, 1, 1, 0, rows);
    return rows;
}

}  // namespace lanecast
