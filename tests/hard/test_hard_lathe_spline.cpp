// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_lathe_spline.cpp — spline lathes under near-horizontal rays and along
// their axis (src/geometry/lathe_spline.hpp).
//
// A horizontal ray meets a surface of revolution twice at the same profile parameter s (entering
// and leaving at the same height), so the degree-6 equation in s that eliminates t has a double
// root there, and a ray tilted by d_y a close pair. Recovering t from a root as (y(s) - o_y) / d_y
// then divides the root's error, about the square root of the rounding, by d_y: the first
// crossing is lost or misplaced. The kernel splits the ray at its closest approach to the axis
// and refines each root on each half's own equation. Checked against an oracle that does not use
// the s equation at all: for a profile whose y(s) is monotone, the ray's first sign change of
// rho(t)^2 - r(s(y(t)))^2, found by dense sampling and bisection in double. The quotient form,
// computed here from the same double roots, is shown to miss; rays along the axis meet the pole.
// In simd::floatv packets, as the renderer runs them.
#include "src/geometry/registry.hpp"
#include "tests/hard/hard_common.hpp"
#include "tests/rng.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

using namespace lanecast;
using namespace lanecast::hard;

namespace {

constexpr std::int32_t kKind = kind_id<LatheKind>;

// Two Bézier segments with y monotone in s: from the axis at y = -1 out to 1.1, in to 0.2 at 1.0.
const std::vector<std::pair<double, double>> kVase = {{0, -1},   {0.9, -1}, {1.1, -0.2}, {0.7, 0.2},
                                                      {0.7, 0.2}, {0.3, 0.6}, {0.2, 1.0},  {0.4, 1.2}};

struct Seg {
    double r[4], y[4];
};
Vec3<float> to_float(const Vec3<double>& v) { return {float(v.x), float(v.y), float(v.z)}; }
double bez(const double* b, double t) {
    const double u = 1 - t;
    return u * u * u * b[0] + 3 * u * u * t * b[1] + 3 * u * t * t * b[2] + t * t * t * b[3];
}

std::vector<Seg> stored_segments(const LatheSoA& s) {
    std::vector<Seg> out;
    for (std::size_t e = 0; e < s.segment_total; ++e) {
        Seg g{};
        for (int k = 0; k < 4; ++k) g.r[k] = s.seg_ctrl_r[k][e], g.y[k] = s.seg_ctrl_y[k][e];
        out.push_back(g);
    }
    return out;
}

// The profile radius at height y (y(s) monotone on each segment), or -1 outside [y_lo, y_hi].
double radius_at(const std::vector<Seg>& segs, double y) {
    for (const Seg& g : segs) {
        if (y < g.y[0] || y > g.y[3]) continue;
        // Newton safeguarded by bisection: y(s) - y keeps its bracket [lo, hi].
        double lo = 0, hi = 1, s = 0.5;
        for (int it = 0; it < 60; ++it) {
            const double f = bez(g.y, s) - y;
            (f < 0 ? lo : hi) = s;
            const double u = 1 - s;
            const double slope = 3 * (u * u * (g.y[1] - g.y[0]) + 2 * u * s * (g.y[2] - g.y[1]) + s * s * (g.y[3] - g.y[2]));
            const double next = s - f / slope;
            const double prev = s;
            s = (next > lo && next < hi) ? next : 0.5 * (lo + hi);
            if (std::fabs(s - prev) <= 1e-15) break;
        }
        return std::fabs(bez(g.r, s));
    }
    return -1;
}

// The first t in [0, t_end] where the ray crosses the surface: rho^2 - r(y)^2 changes sign with
// y within the profile's range (y clamped to it elsewhere, so crossing the open top's plane is no
// change of sign), found by sampling and bisection.
double oracle_first_t(const std::vector<Seg>& segs, const Vec3<double>& o, const Vec3<double>& d, double t_end) {
    const double y_lo = segs.front().y[0], y_hi = segs.back().y[3];
    const auto f = [&](double t) {
        const Vec3<double> p = o + d * t;
        const double r = radius_at(segs, std::clamp(p.y, y_lo, y_hi));
        return p.x * p.x + p.z * p.z - r * r;
    };
    const int steps = 8000;
    double prev = f(0);
    for (int k = 1; k <= steps; ++k) {
        const double t = t_end * k / steps, cur = f(t);
        if ((prev > 0) != (cur > 0)) {
            double lo = t_end * (k - 1) / steps, hi = t;
            const bool lo_pos = prev > 0;
            for (int it = 0; it < 80; ++it) {
                const double mid = 0.5 * (lo + hi);
                ((f(mid) > 0) == lo_pos ? lo : hi) = mid;
            }
            const double tc = 0.5 * (lo + hi), yc = o.y + d.y * tc;
            if (yc >= y_lo - 1e-9 && yc <= y_hi + 1e-9) return tc;
        }
        prev = cur;
    }
    return -1;
}

// A hit at t agrees with the oracle's t_ref: within 1e-5 of it, or, where the ray grazes the
// surface (the crossing ill-conditioned along the ray), within 1e-3 and on the surface.
bool agrees(const std::vector<Seg>& segs, const Vec3<double>& o, const Vec3<double>& d, double t, double t_ref) {
    if (std::fabs(t - t_ref) <= 1e-5 * t_ref) return true;
    const Vec3<double> p = o + d * t;
    const double r = radius_at(segs, p.y);
    return std::fabs(t - t_ref) <= 1e-3 * t_ref && r >= 0 && std::fabs(std::hypot(p.x, p.z) - r) <= 1e-6;
}

// The quotient form: every double root of the degree-6 s equation, t = (y(s) - o_y) / d_y.
double quotient_first_t(const std::vector<Seg>& segs, const Vec3<double>& o, const Vec3<double>& d) {
    double best = -1;
    for (const Seg& g : segs) {
        double ra[4], ya[4];
        bezier_power_form(g.r, ra);
        bezier_power_form(g.y, ya);
        const double dd = d.x * d.x + d.z * d.z, od = o.x * d.x + o.z * d.z, oo = o.x * o.x + o.z * o.z;
        double F[7] = {};
        double ga[4] = {ya[0] - o.y, ya[1], ya[2], ya[3]};
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) F[i + j] += d.y * d.y * ra[i] * ra[j] - dd * ga[i] * ga[j];
        for (int k = 0; k < 4; ++k) F[k] -= 2 * od * d.y * ga[k];
        F[0] -= oo * d.y * d.y;
        double mag[7];
        for (int k = 0; k < 7; ++k) mag[k] = std::fabs(F[k]);
        const PolyRoots<double, 6> roots = polynomial_roots<6>(F, 0.0, 1.0, [&](double x, double) {
            return 256 * 0x1p-53 * poly_value<6>(mag, std::fabs(x));
        });
        for (int j = 0; j < PolyRoots<double, 6>::kSlots; ++j) {
            if (!roots.found[j]) continue;
            const double t = poly_value<3>(ga, roots.x[j]) / d.y;
            if (t >= 0 && (best < 0 || t < best)) best = t;
        }
    }
    return best;
}

}  // namespace

TEST_CASE("T-SL1: rays of every slope down to horizontal meet a spline lathe at their first crossing; the quotient form does not") {
    const LatheSoA s = lathe_table({make_spline_lathe(kVase, ProfileSpline::bezier, Affine3::identity())}, {0});
    const std::vector<Seg> segs = stored_segments(s);
    test::Rng rng(11);
    int rays = 0, wrong = 0, tilted = 0, quotient_wrong = 0;
    double worst = 0;
    for (const double slope : {0.0, 1e-8, -1e-6, 1e-4, -1e-3, 0.05, -0.3, 1.0, 3.0, -20.0}) {
        const bool near_horizontal = std::fabs(slope) <= 1e-3;
        for (int k = 0; k < 256; ++k) {
            const double phi = rng.uniform(0, 6.2831853f), y = rng.uniform(-0.9f, 1.1f), off = rng.uniform(-0.5f, 0.5f);
            // Through the point `off` beside the axis at height y, from 4 units back.
            const Vec3<double> side{-std::sin(phi), 0, std::cos(phi)}, in{-std::cos(phi), 0, -std::sin(phi)};
            const Vec3<float> df = to_float(normalize(in + Vec3<double>{0, slope, 0}));
            const Vec3<double> dir{df.x, df.y, df.z};
            const Vec3<float> of = to_float(side * off + Vec3<double>{0, y, 0} - dir * 4.0);
            const Vec3<double> o{of.x, of.y, of.z}, d{df.x, df.y, df.z};
            const double t_ref = oracle_first_t(segs, o, d, 8.0);
            if (t_ref < 0) continue;
            ++rays;
            const RayPacket<V> ray{{V(of.x), V(of.y), V(of.z)}, {V(df.x), V(df.y), V(df.z)}, V(0.0f), V(1e30f)};
            HitPacket<V> h = no_hit(ray);
            intersect_lathe(s, 0, kKind, ray, h);
            const double t = simd::all(hit_lanes(h)) ? double(simd::get(h.t, 0)) : -1.0;
            worst = std::max(worst, std::fabs(t - t_ref));
            wrong += !agrees(segs, o, d, t, t_ref);
            if (d.y == 0 || !near_horizontal) continue;  // the quotient form: tilted near-horizontal rays
            ++tilted;
            const double tq = quotient_first_t(segs, o, d);
            quotient_wrong += !agrees(segs, o, d, tq, t_ref);
        }
    }
    MESSAGE(rays << " rays: " << wrong << " wrong (worst |t - t_ref| " << worst << "), quotient form " << quotient_wrong
              << " wrong of " << tilted << " tilted");
    CHECK(rays > 1000);
    CHECK(wrong == 0);
    CHECK(quotient_wrong > tilted / 4);
}

TEST_CASE("T-SL1: rays along a spline lathe's axis meet its pole at the exact t") {
    const LatheSoA s = lathe_table({make_spline_lathe(kVase, ProfileSpline::bezier, Affine3::identity())}, {0});
    test::Rng rng(13);
    int wrong = 0;
    for (int k = 0; k < 2048; ++k) {
        const float below = -1.0f - rng.uniform(0.01f, 40.0f), above = 1.2f + rng.uniform(0.01f, 40.0f);
        for (const bool up : {true, false}) {
            const float y0 = up ? below : above;
            const RayPacket<V> ray{{V(0.0f), V(y0), V(0.0f)}, {V(0.0f), V(up ? 1.0f : -1.0f), V(0.0f)}, V(0.0f), V(1e30f)};
            HitPacket<V> h = no_hit(ray);
            intersect_lathe(s, 0, kKind, ray, h);
            const double expect = up ? -1.0 - double(y0) : double(y0) + 1.0;  // down the open neck to the pole
            wrong += !(simd::all(hit_lanes(h)) && std::fabs(double(simd::get(h.t, 0)) - expect) <= 1e-6 * expect);
        }
    }
    CHECK(wrong == 0);
}
