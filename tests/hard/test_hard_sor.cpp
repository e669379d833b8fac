// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_sor.cpp — surfaces of revolution along their axis (src/geometry/sor.hpp,
// the lathe kernel's cubic segments): rays exactly on the axis.
//
// On the axis x = z = 0 the ray's cubic loses its x^2 + z^2 part: F(t) = -P(y(t)), zero only
// where the curve meets the axis. A closed sor is entered through its bottom disc at the exact t,
// and left through the top one from inside. A sor pinched onto the axis at an interior point
// (r = 0 there, r > 0 on both sides) is touched there: P has a double root (P >= 0 with P' = 0),
// so F does not change sign there, and a solver that looks for sign changes alone passes through
// (the pinch is also a joint, where both segments' cubics end). The kernel's derivative isolation
// counts a critical point where |F| is within its rounding error as a root, and widens each
// segment's part past the joint, so every axis ray, from below and from above, at any start,
// finds the pinch. Off the axis by a tiny radius the ray crosses the neck as two near roots, and
// still hits there. In simd::floatv packets, as the renderer runs them.
#include "src/geometry/registry.hpp"
#include "src/geometry/sor.hpp"
#include "tests/hard/hard_common.hpp"
#include "tests/rng.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace lanecast;
using namespace lanecast::hard;

namespace {

constexpr std::int32_t kKind = kind_id<LatheKind>;

double t_on_axis(const LatheSoA& s, float y0, float dy, float x = 0) {
    const RayPacket<V> ray{{V(x), V(y0), V(0.0f)}, {V(0.0f), V(dy), V(0.0f)}, V(0.0f), V(1e30f)};
    HitPacket<V> h = no_hit(ray);
    intersect_lathe(s, 0, kKind, ray, h);
    REQUIRE(simd::all(simd::mask_eq(hit_lanes(h), occluded_lathe(s, 0, ray))));
    return simd::all(hit_lanes(h)) ? double(simd::get(h.t, 0)) : -1.0;
}

}  // namespace

TEST_CASE("T-SR1: rays exactly along a sor's axis hit its discs at the exact t, and touch a pinch onto the axis") {
    // A closed sor from y = 0 to y = 3.
    const LatheSoA closed = lathe_table({make_sor({{0.6, -1}, {0.5, 0}, {0.8, 1}, {0.4, 2}, {0.6, 3}, {0.5, 4}}, false,
                                                  Affine3::identity())},
                                        {0});
    test::Rng rng(5);
    int wrong = 0;
    for (int k = 0; k < 4096; ++k) {
        const float below = -rng.uniform(0.01f, 50.0f), above = 3.0f + rng.uniform(0.01f, 50.0f), inside = rng.uniform(0.1f, 2.9f);
        wrong += std::fabs(t_on_axis(closed, below, 1.0f) - double(-below)) > 1e-6 * (1 - below);
        wrong += std::fabs(t_on_axis(closed, above, -1.0f) - double(above - 3.0f)) > 1e-6 * above;
        wrong += std::fabs(t_on_axis(closed, inside, 1.0f) - double(3.0f - inside)) > 1e-6 * 3;
    }
    CHECK(wrong == 0);
    // Pinched onto the axis at y = 1.5 (an hourglass, open: no discs).
    const std::vector<std::pair<double, double>> hourglass = {{0.9, -0.5}, {0.8, 0}, {0.5, 0.75}, {0, 1.5},
                                                              {0.5, 2.25}, {0.8, 3}, {0.9, 3.5}};
    const LatheSoA pinch = lathe_table({make_sor(hourglass, true, Affine3::identity())}, {0});
    int missed = 0, off = 0;
    double worst = 0;
    for (int k = 0; k < 4096; ++k) {
        const bool up = (k & 1) != 0;
        const float start = up ? -rng.uniform(0.0f, 40.0f) : 3.0f + rng.uniform(0.0f, 40.0f);
        const double t = t_on_axis(pinch, start, up ? 1.0f : -1.0f);
        if (t < 0) {
            ++missed;
            continue;
        }
        worst = std::max(worst, std::fabs((up ? start + t : start - t) - 1.5));
        // Just off the axis the neck is crossed, not touched: a hit near the pinch all the same.
        const double t_off = t_on_axis(pinch, start, up ? 1.0f : -1.0f, 1e-4f);
        off += !(t_off >= 0 && std::fabs((up ? start + t_off : start - t_off) - 1.5) < 0.05);
    }
    INFO("missed " << missed << ", worst |y - 1.5| " << worst << ", off-axis misses " << off);
    CHECK(missed == 0);
    CHECK(worst < 1e-3);
    CHECK(off == 0);
}
