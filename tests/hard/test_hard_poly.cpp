// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_poly.cpp — the polynomial surface's hard cases (src/geometry/poly.hpp,
// src/geometry/polynomial.hpp), each against a naive method that fails it:
//  * rays grazing a degree-6 surface ((x^2 + y^2 + z^2)^3 = 1, two roots 2 sqrt(2 eps) apart):
//    found, where sampling the sign at 64 steps (the usual ray marcher) misses them;
//  * double roots ((x^2 + y^2 + z^2 - 1)^2 = 0, every crossing one): found as touches, where a
//    sign-only isolation finds nothing;
//  * the triple root at Taubin's heart's equator (f = g^3 - z^3 h): the kernel (float lanes,
//    double inside) against a long-double reference, where the same kernel in float is off by
//    about the cube root of float's rounding error.
// All through PolyKind's kernels in simd::floatv packets, as the renderer runs them.
#include "src/geometry/poly.hpp"
#include "src/geometry/poly_algebra.hpp"
#include "tests/hard/hard_common.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace lanecast;
using namespace lanecast::hard;
using LD = long double;

namespace {

Poly3 term(int i, int j, int k, double c = 1) { return Poly3::term(i, j, k, c); }
const Poly3 kR2 = poly_radius2();

PolySoA table_of(const Poly3& p, int degree, const Vec3<double>& lo, const Vec3<double>& hi) {
    PolySoA s;
    s.resize(1);
    s.set(0, make_poly(degree, p.coefficients(degree), lo, hi, Affine3::identity()), 0);
    return s;
}
// f at a point in long double, from the stored (float) coefficients.
LD value_at(const PolySoA& s, LD x, LD y, LD z) {
    const int n = s.degree[0];
    LD f = 0;
    int idx = 0;
    for (int i = n; i >= 0; --i)
        for (int j = n - i; j >= 0; --j)
            for (int k = n - i - j; k >= 0; --k) f += LD(s.coef[static_cast<std::size_t>(idx++)]) * std::pow(x, i) * std::pow(y, j) * std::pow(z, k);
    return f;
}
// The first t in [0, t_end] where f changes sign along o + t d, by `steps` samples then bisection
// in long double (the naive ray marcher with steps = 64; the reference with steps = 1e5).
struct March {
    bool hit;
    LD t;
};
March march(const PolySoA& s, const Vec3<float>& o, const Vec3<float>& d, LD t_end, int steps) {
    const auto f = [&](LD t) { return value_at(s, LD(o.x) + t * d.x, LD(o.y) + t * d.y, LD(o.z) + t * d.z); };
    LD a = 0, fa = f(a);
    for (int k = 1; k <= steps; ++k) {
        LD b = t_end * k / steps;
        const LD fb = f(b);
        if ((fa > 0) != (fb > 0)) {
            for (int it = 0; it < 80; ++it) {
                const LD m = (a + b) / 2;
                ((f(m) > 0) == (fa > 0) ? a : b) = m;
            }
            return {true, (a + b) / 2};
        }
        a = b, fa = fb;
    }
    return {false, 0};
}
// The kernel's first hit for each ray of `rays` (floatv packets), in double inside (the default)
// or in float (poly_first_hit_in<N, floatv>, the comparison).
template <int N, bool InFloat>
std::vector<March> kernel_hits(const PolySoA& s, RayColumns rays) {
    const std::size_t n = rays.size();
    rays.pad();
    std::vector<March> out;
    for (std::size_t i = 0; i < rays.size(); i += kW) {
        const RayPacket<V> r = rays.packet(i);
        PolyHit<V> h;
        if constexpr (InFloat)
            h = poly_first_hit_in<N>(s, 0, r, r.t_max);
        else
            h = poly_first_hit<N>(s, 0, r, r.t_max);
        for (std::size_t l = 0; l < kW && i + l < n; ++l) out.push_back({simd::get(h.found, l), LD(simd::get(h.t, l))});
    }
    return out;
}

}  // namespace

TEST_CASE("poly: rays grazing a degree-6 surface hit it (sign sampling at 64 steps misses)") {
    const Poly3 sextic = kR2.pow(3) - Poly3::constant(1);  // (x^2 + y^2 + z^2)^3 - 1
    const PolySoA s = table_of(sextic, 6, {-1.2, -1.2, -1.2}, {1.2, 1.2, 1.2});
    RayColumns rays;
    std::vector<LD> expected;
    for (const double eps : {1e-3, 1e-4, 1e-5, 1e-6})
        for (int k = 0; k < 16; ++k) {
            // A line at distance 1 - eps from the centre, in a direction turned by k.
            const double a = 0.4 * k, h = 1 - eps;
            // The chord's midpoint (t = 2.93) falls between the marcher's samples (every 0.09375).
            const Vec3<float> o{float(h * std::cos(a)), float(h * std::sin(a)), -2.93f};
            rays.push(o, {0, 0, 1});
            const LD rho2 = LD(o.x) * o.x + LD(o.y) * o.y;
            expected.push_back(-LD(o.z) - std::sqrt(1 - rho2));
        }
    const std::vector<March> got = kernel_hits<6, false>(s, rays);
    int found = 0, naive = 0;
    LD worst = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        const Vec3<float> o{rays.ox[i], rays.oy[i], rays.oz[i]};
        found += got[i].hit;
        if (got[i].hit) worst = std::max(worst, std::fabs(got[i].t - expected[i]));
        naive += march(s, o, {0, 0, 1}, 6, 64).hit;
    }
    INFO("kernel found " << found << " of " << expected.size() << ", worst " << double(worst) << "; marcher " << naive);
    CHECK(found == int(expected.size()));
    // A grazing root is ill-conditioned along the ray: 1e-6 of the size leaves about 1e-3 along it.
    CHECK(worst < 2e-3);
    CHECK(naive <= int(expected.size()) / 4);  // the widest chords (eps = 1e-3) only
}

// A sign-only isolation sees such a root only where rounding happens to push the polynomial's
// minimum below zero: about half of them.
TEST_CASE("poly: double roots are hits (a sign-only isolation misses many)") {
    const Poly3 squared = (kR2 - Poly3::constant(1)).pow(2);  // (r^2 - 1)^2
    const PolySoA s = table_of(squared, 4, {-2, -2, -2}, {2, 2, 2});
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.9, 0.9);
    RayColumns rays;
    for (int k = 0; k < 64; ++k) {
        const double x = u(rng), y = u(rng) * std::sqrt(1 - x * x);
        rays.push({float(x), float(y), -4.0f}, {0, 0, 1});
    }
    const std::vector<March> got = kernel_hits<4, false>(s, rays);
    int found = 0, sign_only = 0;
    LD worst = 0;
    for (std::size_t i = 0; i < got.size(); ++i) {
        found += got[i].hit;
        const LD rho2 = LD(rays.ox[i]) * rays.ox[i] + LD(rays.oy[i]) * rays.oy[i];
        if (got[i].hit) worst = std::max(worst, std::fabs(got[i].t - (4 - std::sqrt(1 - rho2))));
        // The same ray polynomial, isolated on signs alone (no touch).
        const double P[3] = {rays.ox[i], rays.oy[i], 0.0};
        double F[5];
        poly_along_ray<4>(s.coef.data(), Vec3<double>{P[0], P[1], P[2]}, Vec3<double>{0, 0, 1}, F);
        sign_only += polynomial_first_root<4>(F, -2.0, 2.0, [](double, double) { return 0.0; }).found;
    }
    CHECK(found == 64);
    CHECK(worst < 1e-5);
    INFO("sign-only found " << sign_only << " of 64");
    CHECK(sign_only <= 48);
}

TEST_CASE("poly: the triple root at Taubin's heart's equator (double inside; float alone is off by ~1e-2)") {
    // (x^2 + 9/4 y^2 + z^2 - 1)^3 - x^2 z^3 - 9/80 y^2 z^3, z up; along its equator (z = 0,
    // x^2 + 9/4 y^2 = 1) every ray meets a triple root of its polynomial.
    const Poly3 g = term(2, 0, 0) + term(0, 2, 0, 9.0 / 4) + term(0, 0, 2) - Poly3::constant(1);
    const Poly3 heart = g.pow(3) - term(2, 0, 3) - term(0, 2, 3, 9.0 / 80);
    const PolySoA s = table_of(heart, 6, {-1.3, -0.8, -1.1}, {1.3, 0.8, 1.3});
    RayColumns rays;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> angle(0, 6.283185307179586), height(-0.02, 0.02);
    for (int k = 0; k < 96; ++k) {
        const double a = angle(rng), z = k < 8 ? 0.0 : height(rng);
        // Horizontal rays from outside towards the axis, through the equator's neighbourhood.
        rays.push({float(3 * std::cos(a)), float(2 * std::sin(a)), float(z)}, {float(-std::cos(a)), float(-std::sin(a) * 2 / 3), 0});
    }
    const std::vector<March> in_double = kernel_hits<6, false>(s, rays);
    const std::vector<March> in_float = kernel_hits<6, true>(s, rays);
    LD worst_double = 0, worst_float = 0;
    int missed = 0;
    for (std::size_t i = 0; i < in_double.size(); ++i) {
        const Vec3<float> o{rays.ox[i], rays.oy[i], rays.oz[i]}, d{rays.dx[i], rays.dy[i], rays.dz[i]};
        const March ref = march(s, o, d, 3, 20000);
        REQUIRE(ref.hit);
        const LD len = std::sqrt(LD(d.x) * d.x + LD(d.y) * d.y);
        missed += !in_double[i].hit;
        if (in_double[i].hit) worst_double = std::max(worst_double, std::fabs(in_double[i].t - ref.t) * len);
        if (in_float[i].hit) worst_float = std::max(worst_float, std::fabs(in_float[i].t - ref.t) * len);
    }
    INFO("worst along the ray, object units: double " << double(worst_double) << ", float " << double(worst_float));
    CHECK(missed == 0);
    CHECK(worst_double < 1e-4);
    CHECK(worst_float > 1e-3);
}
