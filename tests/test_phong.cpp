// SPDX-License-Identifier: Apache-2.0
// tests/test_phong.cpp — the real-exponent power (src/shading/power.hpp) and the Phong kernels
// (src/shading/phong.hpp): known answers at float and double, relative error against std::pow,
// SIMD == scalar float bit for bit on seeded random and adversarial inputs (counts not a multiple
// of 8, tail in float), the float-vs-double bound, and the light-behind-the-surface rule.
#include "src/shading/phong.hpp"
#include "src/shading/power.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace lanecast;
using namespace lanecast::test;

namespace {

constexpr std::size_t kCount = 100'003;  // not a multiple of 8

// Apply f(V-lanes...) over columns: floatv packets then a float tail, or float throughout.
template <class F>
void for_lanes(std::size_t n, bool mixed, F&& f) {
    std::size_t i = 0;
    if (mixed)
        for (; i + simd::kWidth <= n; i += simd::kWidth) f(simd::floatv{}, i);
    for (; i < n; ++i) f(float{}, i);
}

template <class V>
V lanes_of(const AlignedVector<float>& c, std::size_t i) {
    return simd::load_unaligned<V>(&c[i]);
}

// (x, q) pairs: random over the domain plus the adversarial values.
void power_inputs(std::uint64_t seed, AlignedVector<float>& x, AlignedVector<float>& q) {
    Rng rng(seed);
    x = column(kCount);
    q = column(kCount);
    const float xs[] = {0.0f, std::numeric_limits<float>::denorm_min(), 1e-40f, std::numeric_limits<float>::min(),
                        1e-30f, 0.5f, 0.70710677f, 0.70710683f, 0.99999994f, 1.0f};
    const float qs[] = {0.0f, std::numeric_limits<float>::denorm_min(), 1e-7f, 0.5f, 1.0f, 2.0f, 1e3f, 1e6f, 3e38f};
    for (std::size_t i = 0; i < kCount; ++i) {
        switch (rng.below(4)) {
            case 0: x[i] = xs[rng.below(10)], q[i] = qs[rng.below(9)]; break;
            case 1: x[i] = rng.uniform(), q[i] = qs[rng.below(9)]; break;
            case 2: x[i] = 1.0f - rng.uniform() * rng.decades(-7.0f, 0.0f), q[i] = rng.decades(-3.0f, 4.0f); break;
            default: x[i] = rng.uniform(), q[i] = rng.uniform(0.0f, 200.0f); break;
        }
    }
}

}  // namespace

TEST_CASE_TEMPLATE("power: known answers", V, LANECAST_TEST_LANE_TYPES) {
    using S = simd::scalar_t<V>;
    const auto p = [](double x, double q) { return double(simd::get(power(V(S(x)), V(S(q))), 0)); };
    CHECK(p(0.5, 2.0) == doctest::Approx(0.25).epsilon(2e-6));
    CHECK(p(0.25, 0.5) == doctest::Approx(0.5).epsilon(2e-6));
    CHECK(p(0.125, 1.0 / 3.0) == doctest::Approx(0.5).epsilon(2e-6));
    CHECK(p(0.8, 20.5) == doctest::Approx(std::pow(double(S(0.8)), double(S(20.5)))).epsilon(2e-6));
    CHECK(p(0.3, 1.0) == doctest::Approx(double(S(0.3))).epsilon(2e-6));
    // Exact special values.
    CHECK(p(1.0, 37.25) == 1.0);
    CHECK(p(0.3, 0.0) == 1.0);
    CHECK(p(0.0, 0.0) == 1.0);
    CHECK(p(0.0, 2.5) == 0.0);
    CHECK(p(0.0, 1e-7) == 0.0);
    // A result far below the normal range flushes to 0 instead of wrapping the exponent.
    CHECK(p(0.5, 2000.0) == 0.0);
}

TEST_CASE("power: relative error vs std::pow") {
    // Float lanes: <= 2e-6 wherever the true result is >= 1e-30 (power.hpp states this bound);
    // double lanes: <= 2e-8.
    AlignedVector<float> x, q;
    const std::uint64_t seed = 31;
    INFO("seed = " << seed);
    power_inputs(seed, x, q);
    Rng rng(seed + 1);
    double worst = 0, worst_d = 0;
    std::size_t checked = 0;
    for (std::size_t i = 0; i < 2 * kCount; ++i) {
        // Half the domain inputs above, half results spread over 30 decades.
        const float xi = i < kCount ? x[i] : rng.uniform(0.01f, 1.0f);
        const float qi = i < kCount ? q[i] : rng.uniform(0.0f, 30.0f) / -std::log10(std::max(xi, 1e-30f));
        const double ref = std::pow(double(xi), double(qi));
        if (!(ref >= 1e-30) || !std::isfinite(qi)) continue;
        ++checked;
        worst = std::max(worst, std::fabs(double(power(xi, qi)) - ref) / ref);
        worst_d = std::max(worst_d, std::fabs(power(double(xi), double(qi)) - ref) / ref);
    }
    INFO("checked = " << checked << ", worst float = " << worst << ", worst double = " << worst_d);
    CHECK(checked > kCount);
    CHECK(worst <= 2e-6);
    CHECK(worst_d <= 2e-8);
}

TEST_CASE("power: SIMD equals scalar float bit for bit") {
    AlignedVector<float> x, q;
    const std::uint64_t seed = 32;
    INFO("seed = " << seed);
    power_inputs(seed, x, q);
    AlignedVector<float> a = column(kCount), b = column(kCount);
    const auto run = [&](AlignedVector<float>& out) {
        return [&](auto tag, std::size_t i) {
            using V = decltype(tag);
            simd::store_unaligned<V>(&out[i], power(lanes_of<V>(x, i), lanes_of<V>(q, i)));
        };
    };
    for_lanes(kCount, true, run(a));
    for_lanes(kCount, false, run(b));
    std::size_t diffs = 0, nans = 0, out_of_range = 0;
    for (std::size_t i = 0; i < kCount; ++i) {
        diffs += !same_bits(a[i], b[i]);
        nans += std::isnan(a[i]);
        out_of_range += !(a[i] >= 0.0f && a[i] <= 1.0f);
    }
    CHECK(diffs == 0);
    CHECK(nans == 0);
    CHECK(out_of_range == 0);
}

namespace {

MaterialSoA random_materials(std::size_t n, Rng& rng) {
    MaterialSoA m;
    m.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        m.color_r[i] = rng.uniform(), m.color_g[i] = rng.uniform(), m.color_b[i] = rng.uniform();
        m.specular_r[i] = rng.uniform(), m.specular_g[i] = rng.uniform(), m.specular_b[i] = rng.uniform();
        m.ka[i] = rng.uniform(), m.kd[i] = rng.uniform(), m.ks[i] = rng.uniform();
        m.shininess[i] = rng.coin() ? rng.uniform(0.0f, 200.0f) : static_cast<float>(rng.below(64));
    }
    return m;
}

// Random shading points: material index, unit N, L, V (some lights behind, some grazing).
struct ShadingPoints {
    std::vector<std::int32_t, AlignedAllocator<std::int32_t>> material;
    AlignedVector<float> nx, ny, nz, lx, ly, lz, vx, vy, vz;
};

ShadingPoints random_points(std::size_t n, std::size_t materials, Rng& rng) {
    ShadingPoints s;
    s.material.assign(padded_size(n), 0);
    for (auto* c : {&s.nx, &s.ny, &s.nz, &s.lx, &s.ly, &s.lz, &s.vx, &s.vy, &s.vz}) *c = column(n);
    for (std::size_t i = 0; i < n; ++i) {
        s.material[i] = static_cast<std::int32_t>(rng.below(static_cast<std::uint32_t>(materials)));
        const Vec3<float> nn = rng.unit_vector();
        Vec3<float> l = rng.unit_vector();
        Vec3<float> v = rng.unit_vector();
        switch (rng.below(6)) {
            case 0: l = nn; v = nn; break;                                   // head-on highlight
            case 1: l = normalize(nn * 2.0f * dot(nn, v) - v); break;         // exact mirror direction
            case 2: l = normalize(cross(nn, v)); break;                      // grazing light (N.L ~ 0)
            case 3: l = -nn; break;                                          // behind
            default: break;
        }
        s.nx[i] = nn.x, s.ny[i] = nn.y, s.nz[i] = nn.z;
        s.lx[i] = l.x, s.ly[i] = l.y, s.lz[i] = l.z;
        s.vx[i] = v.x, s.vy[i] = v.y, s.vz[i] = v.z;
    }
    return s;
}

template <class V>
Vec3<V> lanes3(const AlignedVector<float>& x, const AlignedVector<float>& y, const AlignedVector<float>& z, std::size_t i) {
    return {lanes_of<V>(x, i), lanes_of<V>(y, i), lanes_of<V>(z, i)};
}

template <class V>
simd::index_t<V> index_lanes(const std::vector<std::int32_t, AlignedAllocator<std::int32_t>>& c, std::size_t i) {
    if constexpr (simd::is_simd_v<V>) {
        return simd::index_t<V>::load_unaligned(&c[i]);
    } else {
        return c[i];
    }
}

// Phong of one light for every point (f = phong_light) and ambient, into colour columns.
struct Shaded {
    AlignedVector<float> r, g, b, ar, ag, ab;
};

Shaded shade(const ShadingPoints& s, const MaterialSoA& m, std::size_t n, bool mixed) {
    Shaded out{column(n), column(n), column(n), column(n), column(n), column(n)};
    for_lanes(n, mixed, [&](auto tag, std::size_t i) {
        using V = decltype(tag);
        const MaterialPacket<V> mp = gather_material<V>(m, index_lanes<V>(s.material, i));
        const Vec3<V> f = phong_light(lanes3<V>(s.nx, s.ny, s.nz, i), lanes3<V>(s.lx, s.ly, s.lz, i),
                                      lanes3<V>(s.vx, s.vy, s.vz, i), mp);
        const Vec3<V> a = phong_ambient(Vec3<float>{0.2f, 0.3f, 0.4f}, mp);
        simd::store_unaligned<V>(&out.r[i], f.x), simd::store_unaligned<V>(&out.g[i], f.y);
        simd::store_unaligned<V>(&out.b[i], f.z);
        simd::store_unaligned<V>(&out.ar[i], a.x), simd::store_unaligned<V>(&out.ag[i], a.y);
        simd::store_unaligned<V>(&out.ab[i], a.z);
    });
    return out;
}

template <class V>
MaterialPacket<V> one_material(double kd, double ks, double q) {
    using S = simd::scalar_t<V>;
    return {{V(S(1.0)), V(S(0.5)), V(S(0.25))}, {V(S(1.0)), V(S(1.0)), V(S(0.5))}, V(S(0.1)), V(S(kd)), V(S(ks)), V(S(q))};
}
template <class V>
Vec3<V> unit(double x, double y, double z) {
    using S = simd::scalar_t<V>;
    const double l = std::sqrt(x * x + y * y + z * z);
    return {V(S(x / l)), V(S(y / l)), V(S(z / l))};
}

}  // namespace

TEST_CASE_TEMPLATE("phong_light: known answers", V, LANECAST_TEST_LANE_TYPES) {
    const MaterialPacket<V> m = one_material<V>(0.6, 0.3, 20.5);
    const auto get = [](const Vec3<V>& c) { return Vec3<double>{double(simd::get(c.x, 0)), double(simd::get(c.y, 0)), double(simd::get(c.z, 0))}; };
    // N = L = V: diffuse kd color, specular ks specular (R.V = 1).
    Vec3<double> f = get(phong_light(unit<V>(0, 1, 0), unit<V>(0, 1, 0), unit<V>(0, 1, 0), m));
    CHECK(f.x == doctest::Approx(0.6 + 0.3).epsilon(1e-6));
    CHECK(f.y == doctest::Approx(0.3 + 0.3).epsilon(1e-6));
    CHECK(f.z == doctest::Approx(0.15 + 0.15).epsilon(1e-6));
    // Light at 60 degrees, viewer on the mirror direction: N.L = 1/2, R.V = 1.
    f = get(phong_light(unit<V>(0, 1, 0), unit<V>(std::sqrt(3.0), 1, 0), unit<V>(-std::sqrt(3.0), 1, 0), m));
    CHECK(f.x == doctest::Approx(0.3 + 0.3).epsilon(1e-5));
    // Viewer along N, light at 60 degrees: R = 2 (N.L) N - L = (-sqrt3/2, 1/2, 0), R.V = 1/2.
    f = get(phong_light(unit<V>(0, 1, 0), unit<V>(std::sqrt(3.0), 1, 0), unit<V>(0, 1, 0), m));
    CHECK(f.x == doctest::Approx(0.6 * 0.5 + 0.3 * std::pow(0.5, 20.5)).epsilon(1e-5));
    CHECK(f.z == doctest::Approx(0.15 * 0.5 + 0.15 * std::pow(0.5, 20.5)).epsilon(1e-5));
    // Light behind or exactly in the tangent plane: nothing, specular included.
    for (const Vec3<V>& l : {unit<V>(0, -1, 0), unit<V>(1, 0, 0), unit<V>(1, -0.01, 0)}) {
        f = get(phong_light(unit<V>(0, 1, 0), l, unit<V>(-1, 0.0001, 0), m));
        CHECK(f.x == 0.0);
        CHECK(f.y == 0.0);
        CHECK(f.z == 0.0);
    }
    // Ambient: Ia ka color.
    const Vec3<double> a = get(phong_ambient(Vec3<float>{0.5f, 1.0f, 2.0f}, m));
    CHECK(a.x == doctest::Approx(0.5 * 0.1 * 1.0).epsilon(1e-6));
    CHECK(a.y == doctest::Approx(1.0 * 0.1 * 0.5).epsilon(1e-6));
    CHECK(a.z == doctest::Approx(2.0 * 0.1 * 0.25).epsilon(1e-6));
}

TEST_CASE("gather_material: each lane takes its own material") {
    Rng rng(33);
    INFO("seed = 33");
    const MaterialSoA m = random_materials(13, rng);
    alignas(32) const std::int32_t idx[simd::kWidth] = {12, 0, 5, 5, 7, 1, 12, 3};
    const MaterialPacket<simd::floatv> p = gather_material<simd::floatv>(m, simd::load_index<simd::floatv>(idx));
    for (std::size_t k = 0; k < simd::kWidth; ++k) {
        const MaterialPacket<float> s = gather_material<float>(m, idx[k]);
        CHECK(same_bits(p.color.x.get(k), m.color_r[idx[k]]));
        CHECK(same_bits(p.specular.z.get(k), m.specular_b[idx[k]]));
        CHECK(same_bits(p.shininess.get(k), s.shininess));
        CHECK(same_bits(p.ka.get(k), s.ka));
        CHECK(same_bits(p.kd.get(k), s.kd));
        CHECK(same_bits(p.ks.get(k), s.ks));
    }
}

TEST_CASE("phong_light: SIMD equals scalar float bit for bit") {
    const std::uint64_t seed = 34;
    INFO("seed = " << seed);
    Rng rng(seed);
    const MaterialSoA m = random_materials(37, rng);
    const ShadingPoints s = random_points(kCount, 37, rng);
    const Shaded a = shade(s, m, kCount, true);
    const Shaded b = shade(s, m, kCount, false);
    std::size_t diffs = 0, nans = 0;
    for (std::size_t i = 0; i < kCount; ++i) {
        diffs += !(same_bits(a.r[i], b.r[i]) && same_bits(a.g[i], b.g[i]) && same_bits(a.b[i], b.b[i]) &&
                   same_bits(a.ar[i], b.ar[i]) && same_bits(a.ag[i], b.ag[i]) && same_bits(a.ab[i], b.ab[i]));
        nans += std::isnan(a.r[i]) || std::isnan(a.g[i]) || std::isnan(a.b[i]);
    }
    CHECK(diffs == 0);
    CHECK(nans == 0);
}

TEST_CASE("phong_light: a light behind the surface contributes nothing") {
    const std::uint64_t seed = 35;
    INFO("seed = " << seed);
    Rng rng(seed);
    const MaterialSoA m = random_materials(5, rng);
    const ShadingPoints s = random_points(kCount, 5, rng);
    const Shaded a = shade(s, m, kCount, true);
    std::size_t wrong = 0, lit = 0;
    for (std::size_t i = 0; i < kCount; ++i) {
        const float n_dot_l = s.nx[i] * s.lx[i] + s.ny[i] * s.ly[i] + s.nz[i] * s.lz[i];
        const bool zero = a.r[i] == 0.0f && a.g[i] == 0.0f && a.b[i] == 0.0f;
        if (n_dot_l <= 0.0f) {
            wrong += !zero;
        } else {
            lit += !zero;
            wrong += !(a.r[i] >= 0.0f && a.g[i] >= 0.0f && a.b[i] >= 0.0f);
        }
    }
    CHECK(wrong == 0);
    CHECK(lit > kCount / 4);
}

TEST_CASE("phong_light: float within a stated bound of double") {
    // Each channel within (1 + q) * 4e-7 (absolute; colours and coefficients are <= 1): the dot
    // products lose a few ulp, which (R.V)^q amplifies by q, and power() adds its 2e-6 relative
    // error. Points with |N.L| < 1e-6 are excluded: there float and double may decide "lit"
    // differently, and the specular term is discontinuous at N.L = 0 by design (a light behind
    // contributes nothing); random_points makes one point in six grazing on purpose.
    const std::uint64_t seed = 36;
    INFO("seed = " << seed);
    Rng rng(seed);
    const MaterialSoA m = random_materials(11, rng);
    const ShadingPoints s = random_points(kCount, 11, rng);
    const Shaded f = shade(s, m, kCount, false);
    double worst = 0;
    std::size_t excluded = 0;
    for (std::size_t i = 0; i < kCount; ++i) {
        const MaterialPacket<double> mp = gather_material<double>(m, s.material[i]);
        const Vec3<double> n{s.nx[i], s.ny[i], s.nz[i]}, l{s.lx[i], s.ly[i], s.lz[i]}, v{s.vx[i], s.vy[i], s.vz[i]};
        if (std::fabs(dot(n, l)) < 1e-6) {
            ++excluded;
            continue;
        }
        const Vec3<double> d = phong_light(n, l, v, mp);
        const double scale = 1.0 + double(m.shininess[static_cast<std::size_t>(s.material[i])]);
        worst = std::max({worst, std::fabs(d.x - f.r[i]) / scale, std::fabs(d.y - f.g[i]) / scale,
                          std::fabs(d.z - f.b[i]) / scale});
    }
    INFO("worst difference / (1 + q) = " << worst << ", excluded = " << excluded);
    CHECK(excluded * 5 < kCount);
    CHECK(worst <= 4e-7);
}
