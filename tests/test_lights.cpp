// SPDX-License-Identifier: Apache-2.0
// tests/test_lights.cpp — sample_light (src/shading/lights.hpp): known answers for point,
// directional, spot and headlight at float and double, SIMD == scalar float bit for bit on seeded
// random shading points (count not a multiple of 8, tail in float), the float-vs-double bound,
// and the degenerate point at the light itself.
#include "src/shading/lights.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace lanecast;
using namespace lanecast::test;

namespace {

constexpr std::size_t kPoints = 100'003;  // not a multiple of 8

Light make_light(LightType kind) {
    Light l;
    l.type = kind;
    l.position = {1.0f, 8.0f, -2.0f};
    l.direction = normalize(Vec3<float>{-0.1f, -1.0f, 0.2f});
    l.color = {0.9f, 0.8f, 0.7f};
    l.cos_cone = 0.8f;
    l.falloff = 3.5f;
    return l;
}

template <class V>
Vec3<V> point(double x, double y, double z) {
    using S = simd::scalar_t<V>;
    return {V(S(x)), V(S(y)), V(S(z))};
}
template <class V>
Vec3<double> first(const Vec3<V>& v) {
    return {double(simd::get(v.x, 0)), double(simd::get(v.y, 0)), double(simd::get(v.z, 0))};
}

// Every field of n samples, for the bitwise comparison: dir, distance, radiance.
using Samples = std::vector<AlignedVector<float>>;

Samples sample_all(const Light& light, const AlignedVector<float>& px, const AlignedVector<float>& py,
                   const AlignedVector<float>& pz, bool mixed) {
    Samples out(7, column(kPoints));
    const auto one = [&](auto tag, std::size_t i) {
        using V = decltype(tag);
        const Vec3<V> p{simd::load_unaligned<V>(&px[i]), simd::load_unaligned<V>(&py[i]), simd::load_unaligned<V>(&pz[i])};
        const LightSample<V> s = sample_light(light, p);
        const V fields[] = {s.dir.x, s.dir.y, s.dir.z, s.distance, s.radiance.x, s.radiance.y, s.radiance.z};
        for (std::size_t k = 0; k < 7; ++k) simd::store_unaligned<V>(&out[k][i], fields[k]);
    };
    std::size_t i = 0;
    if (mixed)
        for (; i + simd::kWidth <= kPoints; i += simd::kWidth) one(simd::floatv{}, i);
    for (; i < kPoints; ++i) one(float{}, i);
    return out;
}

// Random shading points around the light, some on its axis, some at the light itself.
void random_points(std::uint64_t seed, const Light& l, AlignedVector<float>& px, AlignedVector<float>& py,
                   AlignedVector<float>& pz) {
    Rng rng(seed);
    px = column(kPoints), py = column(kPoints), pz = column(kPoints);
    for (std::size_t i = 0; i < kPoints; ++i) {
        Vec3<float> p = l.position + rng.in_box(20.0f);
        switch (rng.below(8)) {
            case 0: p = l.position; break;
            case 1: p = l.position + l.direction * rng.uniform(0.0f, 30.0f); break;
            case 2: p = l.position * rng.decades(-15.0f, 15.0f); break;
            default: break;
        }
        px[i] = p.x, py[i] = p.y, pz[i] = p.z;
    }
}

}  // namespace

TEST_CASE_TEMPLATE("sample_light: known answers", V, LANECAST_TEST_LANE_TYPES) {
    Light l;
    l.color = {0.5f, 1.0f, 2.0f};
    l.position = {0.0f, 10.0f, 0.0f};
    // Point: direction to the light, its distance, its full colour.
    l.type = LightType::point;
    LightSample<V> s = sample_light(l, point<V>(0, 2, 0));
    CHECK(first(s.dir).y == 1.0);
    CHECK(first(s.dir).x == 0.0);
    CHECK(double(simd::get(s.distance, 0)) == 8.0);
    CHECK(first(s.radiance).z == 2.0);
    s = sample_light(l, point<V>(3, 6, 0));
    CHECK(double(simd::get(s.distance, 0)) == doctest::Approx(5.0).epsilon(1e-6));
    CHECK(first(s.dir).x == doctest::Approx(-0.6).epsilon(1e-6));
    CHECK(first(s.dir).y == doctest::Approx(0.8).epsilon(1e-6));
    // Directional: Light::direction is where the light travels; the light is at -direction, at +Inf.
    l.type = LightType::directional;
    l.direction = {0.0f, -1.0f, 0.0f};
    s = sample_light(l, point<V>(5, -3, 7));
    CHECK(first(s.dir).y == 1.0);
    CHECK(std::isinf(double(simd::get(s.distance, 0))));
    CHECK(first(s.radiance).x == 0.5);
    // Spot pointing down, cone of 60 degrees (cos 0.5), falloff 2: cos^2 inside, 0 outside.
    for (const LightType kind : {LightType::spot, LightType::headlight}) {
        INFO("kind " << static_cast<int>(kind));
        l.type = kind;
        l.cos_cone = 0.5f;
        l.falloff = 2.0f;
        s = sample_light(l, point<V>(0, 0, 0));  // on the axis: factor 1
        CHECK(first(s.radiance).y == doctest::Approx(1.0).epsilon(2e-6));
        s = sample_light(l, point<V>(6, 2, 0));  // cos = 8/10
        CHECK(double(simd::get(s.distance, 0)) == doctest::Approx(10.0).epsilon(1e-6));
        CHECK(first(s.radiance).y == doctest::Approx(0.64).epsilon(2e-6));
        CHECK(first(s.radiance).z == doctest::Approx(1.28).epsilon(2e-6));
        s = sample_light(l, point<V>(10, 9, 0));  // cos ~ 0.0995 < 0.5: outside the cone
        CHECK(first(s.radiance).y == 0.0);
        s = sample_light(l, point<V>(0, 20, 0));  // behind the spot
        CHECK(first(s.radiance).y == 0.0);
        CHECK(first(s.dir).y == -1.0);
    }
    // A spot without a cone and falloff 0 is a point light.
    l.type = LightType::spot;
    l.cos_cone = -1.0f;
    l.falloff = 0.0f;
    s = sample_light(l, point<V>(0, 20, 0));
    CHECK(first(s.radiance).z == 2.0);
    // A point light at the shading point: no direction, no light, no NaN.
    l.type = LightType::point;
    s = sample_light(l, point<V>(0, 10, 0));
    CHECK(first(s.dir).x == 0.0);
    CHECK(first(s.dir).y == 0.0);
    CHECK(first(s.radiance).y == 0.0);
    CHECK(double(simd::get(s.distance, 0)) == 0.0);
}

TEST_CASE("sample_light: SIMD equals scalar float bit for bit") {
    for (const LightType kind : {LightType::point, LightType::directional, LightType::spot, LightType::headlight}) {
        const std::uint64_t seed = 41 + static_cast<std::uint64_t>(kind);
        INFO("kind " << static_cast<int>(kind) << ", seed = " << seed);
        const Light l = make_light(kind);
        AlignedVector<float> px, py, pz;
        random_points(seed, l, px, py, pz);
        const Samples a = sample_all(l, px, py, pz, true);
        const Samples b = sample_all(l, px, py, pz, false);
        std::size_t diffs = 0, nans = 0;
        for (std::size_t k = 0; k < 7; ++k)
            for (std::size_t i = 0; i < kPoints; ++i) {
                diffs += !same_bits(a[k][i], b[k][i]);
                nans += std::isnan(a[k][i]);
            }
        CHECK(diffs == 0);
        CHECK(nans == 0);
    }
}

TEST_CASE("sample_light: a headlight is exactly a spot") {
    const std::uint64_t seed = 45;
    INFO("seed = " << seed);
    AlignedVector<float> px, py, pz;
    random_points(seed, make_light(LightType::spot), px, py, pz);
    const Samples a = sample_all(make_light(LightType::spot), px, py, pz, true);
    const Samples b = sample_all(make_light(LightType::headlight), px, py, pz, true);
    std::size_t diffs = 0;
    for (std::size_t k = 0; k < 7; ++k)
        for (std::size_t i = 0; i < kPoints; ++i) diffs += !same_bits(a[k][i], b[k][i]);
    CHECK(diffs == 0);
}

TEST_CASE("sample_light: float within a stated bound of double") {
    // Direction: unit within 4 * 2^-24 per component; distance within 4 * 2^-24 relative;
    // radiance within 1e-5 relative to |color| (power's 2e-6 and the cos rounding amplified by the
    // falloff 3.5), except within 1e-6 of the cone edge, where the cut-off may fall either way.
    for (const LightType kind : {LightType::point, LightType::directional, LightType::spot}) {
        const std::uint64_t seed = 46 + static_cast<std::uint64_t>(kind);
        INFO("kind " << static_cast<int>(kind) << ", seed = " << seed);
        const Light l = make_light(kind);
        AlignedVector<float> px, py, pz;
        random_points(seed, l, px, py, pz);
        const Samples f = sample_all(l, px, py, pz, false);
        double worst_dir = 0, worst_dist = 0, worst_rad = 0;
        for (std::size_t i = 0; i < kPoints; ++i) {
            const Vec3<double> p{px[i], py[i], pz[i]};
            const LightSample<double> d = sample_light(l, p);
            const double cos_axis = -dot(d.dir, Vec3<double>(normalize(l.direction)));
            if (kind == LightType::spot && std::fabs(cos_axis - l.cos_cone) < 1e-6) continue;
            worst_dir = std::max({worst_dir, std::fabs(d.dir.x - f[0][i]), std::fabs(d.dir.y - f[1][i]), std::fabs(d.dir.z - f[2][i])});
            if (std::isfinite(d.distance) && d.distance > 0)
                worst_dist = std::max(worst_dist, std::fabs(d.distance - f[3][i]) / d.distance);
            worst_rad = std::max({worst_rad, std::fabs(d.radiance.x - f[4][i]), std::fabs(d.radiance.y - f[5][i]),
                                  std::fabs(d.radiance.z - f[6][i])});
        }
        INFO("worst dir = " << worst_dir << ", worst distance = " << worst_dist << ", worst radiance = " << worst_rad);
        CHECK(worst_dir <= 4.0 * 0x1p-24);
        CHECK(worst_dist <= 4.0 * 0x1p-24);
        CHECK(worst_rad <= 1e-5);
    }
}
