// SPDX-License-Identifier: Apache-2.0
// tests/test_plane.cpp — ray/plane kernels (src/geometry/plane.hpp): known answers at float and
// double, SIMD == scalar float bit for bit on seeded random and adversarial rays (ray count not a
// multiple of 8, tail in float), the float-vs-double error bound, inactive lanes, the untouched
// lanes of a hit packet, and non-finite data.
#include "src/geometry/registry.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

using namespace lanecast;
using namespace lanecast::test;

namespace {

constexpr std::size_t kRays = 100'003;  // not a multiple of 8: the float tail is exercised
const Vec3<float> kNormal{0.36f, 0.48f, 0.8f};  // unit up to rounding
constexpr float kOffset = 2.0f;
constexpr std::int32_t kKind = kind_id<PlaneKind>;

RayTarget plane_target() {
    const Vec3<float> base = kNormal * kOffset;
    const Vec3<float> t1 = normalize(cross(kNormal, Vec3<float>{1, 0, 0}));
    const Vec3<float> t2 = cross(kNormal, t1);
    return {base, 4.0f, [=](Rng& rng) { return base + t1 * rng.uniform(-4.0f, 4.0f) + t2 * rng.uniform(-4.0f, 4.0f); }};
}

const auto kUniformPlane = [](const auto& ray, auto& hit, std::size_t) {
    using V = std::decay_t<decltype(hit.t)>;
    intersect_plane(ray, Vec3<V>(kNormal), V(kOffset), simd::index_of<V>(2), kKind, hit);
};
const auto kUniformOccluded = [](const auto& ray, std::size_t) {
    using V = std::decay_t<decltype(ray.t_min)>;
    return occluded_plane(ray, Vec3<V>(kNormal), V(kOffset));
};

template <class V>
RayPacket<V> ray_of(Vec3<double> o, Vec3<double> d, double t_min = 0.0, double t_max = 1e30) {
    using S = simd::scalar_t<V>;
    return {{V(S(o.x)), V(S(o.y)), V(S(o.z))}, {V(S(d.x)), V(S(d.y)), V(S(d.z))}, V(S(t_min)), V(S(t_max))};
}

// The plane y = 1.
template <class V>
HitPacket<V> hit_y1(const RayPacket<V>& ray) {
    HitPacket<V> h = no_hit(ray);
    intersect_plane(ray, Vec3<V>(V(0), V(1), V(0)), V(1), simd::index_of<V>(4), kKind, h);
    return h;
}

}  // namespace

TEST_CASE_TEMPLATE("intersect_plane: known answers", V, LANECAST_TEST_LANE_TYPES) {
    HitPacket<V> h = hit_y1(ray_of<V>({0, 5, 0}, {0, -1, 0}));
    CHECK(simd::all(hit_lanes(h)));
    CHECK(double(simd::get(h.t, 0)) == 4.0);
    CHECK(simd::get(h.prim, 0) == 4);
    // From below, oblique and with a non-unit direction: both sides hit.
    CHECK(double(simd::get(hit_y1(ray_of<V>({3, -1, 2}, {1, 4, 0})).t, 0)) == 0.5);
    // Parallel (n.d = +0 or -0), pointing away, segment too short: no hit.
    CHECK(simd::none(hit_lanes(hit_y1(ray_of<V>({0, 5, 0}, {1, 0, 0})))));
    CHECK(simd::none(hit_lanes(hit_y1(ray_of<V>({0, 5, 0}, {1, -0.0, 0})))));
    CHECK(simd::none(hit_lanes(hit_y1(ray_of<V>({0, 5, 0}, {0, 1, 0})))));
    CHECK(simd::none(hit_lanes(hit_y1(ray_of<V>({0, 5, 0}, {0, -1, 0}, 0.0, 3.9)))));
    // A ray lying in the plane (0 / 0): no hit, no NaN recorded.
    h = hit_y1(ray_of<V>({0, 1, 0}, {1, 0, 0}));
    CHECK(simd::none(hit_lanes(h)));
    CHECK(!std::isnan(double(simd::get(h.t, 0))));
    // Inclusive segment ends.
    CHECK(simd::all(hit_lanes(hit_y1(ray_of<V>({0, 5, 0}, {0, -1, 0}, 0.0, 4.0)))));
    CHECK(simd::all(hit_lanes(hit_y1(ray_of<V>({0, 5, 0}, {0, -1, 0}, 4.0, 4.0)))));
    CHECK(simd::all(occluded_plane(ray_of<V>({0, 5, 0}, {0, -1, 0}, 0.0, 4.0), Vec3<V>(V(0), V(1), V(0)), V(1))));
    CHECK(simd::none(occluded_plane(ray_of<V>({0, 5, 0}, {0, -1, 0}, 4.5, 10.0), Vec3<V>(V(0), V(1), V(0)), V(1))));
}

TEST_CASE("intersect_plane: SIMD equals scalar float bit for bit (uniform plane)") {
    for (const std::uint64_t seed : {11ull, 12ull}) {
        INFO("seed = " << seed);
        const RaySoA rays = make_rays(kRays, seed, plane_target(), RayMix::with_nonfinite);
        for (const HitSoA& start : {fresh_hits(rays), prior_hits(rays, seed + 100)}) {
            std::size_t first = 0;
            const std::size_t diffs =
                count_bit_differences(trace_mixed(rays, start, kUniformPlane), trace_scalar(rays, start, kUniformPlane), &first);
            INFO("first differing ray: " << first);
            CHECK(diffs == 0);
        }
        CHECK(occlusion_mixed(rays, kUniformOccluded) == occlusion_scalar(rays, kUniformOccluded));
    }
}

TEST_CASE("intersect_plane: SIMD equals scalar float bit for bit (a different plane per lane)") {
    const std::uint64_t seed = 13;
    INFO("seed = " << seed);
    const RaySoA rays = make_rays(kRays, seed, plane_target(), RayMix::adversarial);
    Rng rng(seed + 1);
    PlaneSoA planes;
    planes.resize(kRays);
    for (std::size_t i = 0; i < kRays; ++i) {
        Vec3<float> n = rng.unit_vector();
        float d = rng.uniform(-5.0f, 5.0f);
        switch (rng.below(12)) {
            case 0: d = finite_specials()[rng.below(12)]; break;
            case 1: n.y = nonfinite_specials()[rng.below(4)]; break;
            case 2: d = nonfinite_specials()[rng.below(4)]; break;
            case 3: n = {0.0f, rng.coin() ? 0.0f : -0.0f, 1.0f}; break;
            default: break;
        }
        planes.set(i, n, d, 0);
    }
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t i) {
        using V = std::decay_t<decltype(hit.t)>;
        const Vec3<V> n{simd::load_unaligned<V>(&planes.normal_x[i]), simd::load_unaligned<V>(&planes.normal_y[i]),
                        simd::load_unaligned<V>(&planes.normal_z[i])};
        intersect_plane(ray, n, simd::load_unaligned<V>(&planes.offset[i]), simd::index_of<V>(1), kKind, hit);
    };
    const HitSoA start = fresh_hits(rays);
    const HitSoA a = trace_mixed(rays, start, kernel);
    std::size_t first = 0;
    const std::size_t diffs = count_bit_differences(a, trace_scalar(rays, start, kernel), &first);
    INFO("first differing ray: " << first);
    CHECK(diffs == 0);
    const std::size_t bad = count_contract_violations(rays, start, a, kKind, &first);
    INFO("first violating ray: " << first);
    CHECK(bad == 0);
}

TEST_CASE("intersect_plane: hit records keep the contract on adversarial rays") {
    const std::uint64_t seed = 14;
    INFO("seed = " << seed);
    const RaySoA rays = make_rays(kRays, seed, plane_target(), RayMix::with_nonfinite);
    const HitSoA start = prior_hits(rays, seed);
    std::size_t first = 0;
    const std::size_t bad = count_contract_violations(rays, start, trace_mixed(rays, start, kUniformPlane), kKind, &first);
    INFO("first violating ray: " << first);
    CHECK(bad == 0);
    const HitSoA fresh = trace_mixed(rays, fresh_hits(rays), kUniformPlane);
    const std::vector<std::uint8_t> occ = occlusion_mixed(rays, kUniformOccluded);
    std::size_t disagree = 0;
    for (std::size_t i = 0; i < rays.count; ++i) disagree += (occ[i] != 0) != fresh.is_hit(i);
    CHECK(disagree == 0);
}

TEST_CASE("intersect_plane: inactive lanes never hit") {
    const std::uint64_t seed = 15;
    INFO("seed = " << seed);
    RaySoA rays = make_rays(kRays, seed, plane_target(), RayMix::adversarial);
    for (std::size_t i = 0; i < rays.count; ++i) rays.deactivate(i);
    const HitSoA start = prior_hits(rays, seed);
    CHECK(count_bit_differences(trace_mixed(rays, start, kUniformPlane), start) == 0);
    const std::vector<std::uint8_t> occ = occlusion_mixed(rays, kUniformOccluded);
    CHECK(std::count(occ.begin(), occ.end(), std::uint8_t{1}) == 0);
}

// Hits of the uniform plane on random rays with one component (chosen by pick) made non-finite.
template <class Pick>
std::size_t hits_with_nonfinite(std::uint64_t seed, Pick&& pick) {
    Rng rng(seed);
    RaySoA rays = make_rays(kRays, seed, plane_target(), RayMix::random_only);
    poison_one_component(rays, rng, pick);
    return count_hits(trace_mixed(rays, fresh_hits(rays), kUniformPlane));
}

// Regression: an infinite direction component makes n.d infinite and (offset - n.o) / (n.d)
// a plausible +-0, which plane.hpp once accepted as a hit when t_min <= 0.
TEST_CASE("intersect_plane: an infinite ray direction never hits") {
    const std::uint64_t seed = 18;
    INFO("seed = " << seed);
    CHECK(hits_with_nonfinite(seed, [](Rng& rng) { return 3 + rng.below(3); }) == 0);
}

TEST_CASE("intersect_plane: non-finite ray origin or plane data never hits") {
    const std::uint64_t seed = 16;
    INFO("seed = " << seed);
    CHECK(hits_with_nonfinite(seed, [](Rng& rng) { return rng.below(3); }) == 0);
    // NaN in any component.
    Rng rng(seed + 2);
    RaySoA rays = make_rays(kRays, seed + 2, plane_target(), RayMix::random_only);
    for (std::size_t i = 0; i < rays.count; ++i) {
        float* comps[] = {&rays.org_x[i], &rays.org_y[i], &rays.org_z[i], &rays.dir_x[i], &rays.dir_y[i], &rays.dir_z[i]};
        *comps[rng.below(6)] = rng.coin() ? kNaN : -kNaN;
    }
    CHECK(count_hits(trace_mixed(rays, fresh_hits(rays), kUniformPlane)) == 0);
    const RaySoA good = make_rays(kRays / 10, seed + 1, plane_target(), RayMix::random_only);
    for (const float bad : nonfinite_specials()) {
        for (int field = 0; field < 4; ++field) {
            Vec3<float> n = kNormal;
            float d = kOffset;
            (field == 0 ? n.x : field == 1 ? n.y : field == 2 ? n.z : d) = bad;
            const auto kernel = [&](const auto& ray, auto& hit, std::size_t) {
                using V = std::decay_t<decltype(hit.t)>;
                intersect_plane(ray, Vec3<V>(n), V(d), simd::index_of<V>(0), kKind, hit);
            };
            INFO("field " << field << " = " << bad);
            CHECK(count_hits(trace_mixed(good, fresh_hits(good), kernel)) == 0);
        }
    }
}

TEST_CASE("intersect_plane: float within a stated bound of double") {
    // t = (offset - n.o) / (n.d): bound |t_float - t_double| <= 8 * 2^-24 * (|offset| + |o| + |t| |d|) / |n.d|
    // (a few roundings of the numerator's and the denominator's scale, amplified by the
    // obliquity |d| / |n.d|). Hit/miss may differ
    // only where t is within rounding of the segment ends: at most 1 in 10^4.
    const std::uint64_t seed = 17;
    INFO("seed = " << seed);
    const RaySoA rays = make_rays(kRays, seed, plane_target(), RayMix::random_only);
    const HitSoA f = trace_scalar(rays, fresh_hits(rays), kUniformPlane);
    std::size_t disagree = 0, beyond = 0, hits = 0;
    double worst = 0;
    for (std::size_t i = 0; i < rays.count; ++i) {
        const RayPacket<double> r = ray_as_double(rays, i);
        HitPacket<double> h = no_hit(r);
        intersect_plane(r, Vec3<double>(kNormal), double(kOffset), 2, kKind, h);
        const bool dh = h.kind != kMissKind;
        if (dh != f.is_hit(i)) {
            ++disagree;
            continue;
        }
        if (!dh) continue;
        ++hits;
        const double scale = (std::fabs(double(kOffset)) + length(r.org) + std::fabs(h.t) * length(r.dir)) /
                             std::fabs(dot(Vec3<double>(kNormal), r.dir));
        const double err = std::fabs(double(f.t[i]) - h.t) / scale;
        worst = std::max(worst, err);
        beyond += err > 8.0 * 0x1p-24;
    }
    INFO("hits = " << hits << ", worst scaled error = " << worst << ", disagreements = " << disagree);
    CHECK(hits > rays.count / 4);
    CHECK(beyond == 0);
    CHECK(disagree * 10'000 <= rays.count);
}
