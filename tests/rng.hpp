// SPDX-License-Identifier: Apache-2.0
// tests/rng.hpp — the seeded generator of the tests and of the accuracy report
// (tools/accuracy_report): SplitMix64 (Steele, Lea & Flood, OOPSLA 2014), a pure function of its
// seed, independent of the standard library's distributions, so a failing seed and a measured ray
// set reproduce anywhere. No doctest here: tools include it too.
#pragma once

#include "soa/vec3.hpp"

#include <cmath>
#include <cstdint>

namespace lanecast::test {

// SplitMix64.
struct Rng {
    std::uint64_t state;
    explicit Rng(std::uint64_t seed) noexcept : state(seed) {}
    std::uint64_t next() noexcept {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    // Uniform in [0, 1) with 24 random bits.
    float uniform() noexcept { return static_cast<float>(next() >> 40) * 0x1p-24f; }
    float uniform(float lo, float hi) noexcept { return lo + (hi - lo) * uniform(); }
    std::uint32_t below(std::uint32_t n) noexcept { return static_cast<std::uint32_t>(next() % n); }
    bool coin() noexcept { return (next() >> 63) != 0; }
    Vec3<float> in_box(float half) noexcept {
        return {uniform(-half, half), uniform(-half, half), uniform(-half, half)};
    }
    // Uniform on the unit sphere (rejection from the cube).
    Vec3<float> unit_vector() noexcept {
        for (;;) {
            const Vec3<float> v = in_box(1.0f);
            const float l2 = dot(v, v);
            if (l2 > 1e-4f && l2 <= 1.0f) return normalize(v);
        }
    }
    // 10^k for k uniform in [lo, hi]: magnitudes over many decades.
    float decades(float lo, float hi) noexcept { return std::pow(10.0f, uniform(lo, hi)); }
};

}  // namespace lanecast::test
