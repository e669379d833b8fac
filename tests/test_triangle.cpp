// SPDX-License-Identifier: Apache-2.0
// tests/test_triangle.cpp — ray/triangle kernels (src/geometry/triangle.hpp): known answers at
// float and double for every dominant axis and sign, SIMD == scalar float bit for bit on seeded
// random and adversarial rays (ray count not a multiple of 8, tail in float) for the watertight
// and the Möller-Trumbore kernels, the float-vs-double bound, inactive lanes, untouched lanes,
// non-finite and degenerate data, and watertightness on a mesh far from the origin (where
// Möller-Trumbore leaks and the watertight kernel must not).
#include "src/geometry/registry.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>

using namespace lanecast;
using namespace lanecast::test;

namespace {

constexpr std::size_t kRays = 100'003;  // not a multiple of 8: the float tail is exercised
const Vec3<float> kV0{1.0f, 0.5f, 3.0f}, kV1{4.0f, 1.0f, 2.5f}, kV2{2.0f, 3.5f, 4.0f};
constexpr std::int32_t kKind = kind_id<TriangleKind>;

RayTarget triangle_target() {
    // Surface points: vertices, points on edges and inside (barycentric in float).
    return {(kV0 + kV1 + kV2) * (1.0f / 3.0f), 2.0f, [](Rng& rng) {
                const std::array<Vec3<float>, 3> v{kV0, kV1, kV2};
                const std::uint32_t a = rng.below(3), b = (a + 1) % 3;
                switch (rng.below(3)) {
                    case 0: return v[a];
                    case 1: return v[a] + (v[b] - v[a]) * rng.uniform();
                    default: {
                        float u = rng.uniform(), w = rng.uniform();
                        if (u + w > 1.0f) u = 1.0f - u, w = 1.0f - w;
                        return kV0 + (kV1 - kV0) * u + (kV2 - kV0) * w;
                    }
                }
            }};
}

const auto kWatertight = [](const auto& ray, auto& hit, std::size_t) {
    using V = std::decay_t<decltype(hit.t)>;
    intersect_triangle(ray, Vec3<V>(kV0), Vec3<V>(kV1), Vec3<V>(kV2), simd::index_of<V>(6), kKind, hit);
};
const auto kMollerTrumbore = [](const auto& ray, auto& hit, std::size_t) {
    using V = std::decay_t<decltype(hit.t)>;
    intersect_triangle_mt(ray, Vec3<V>(kV0), Vec3<V>(kV1), Vec3<V>(kV2), simd::index_of<V>(6), kKind, hit);
};
const auto kOccluded = [](const auto& ray, std::size_t) {
    using V = std::decay_t<decltype(ray.t_min)>;
    return occluded_triangle(ray, Vec3<V>(kV0), Vec3<V>(kV1), Vec3<V>(kV2));
};

template <class V>
RayPacket<V> ray_of(Vec3<double> o, Vec3<double> d, double t_min = 0.0, double t_max = 1e30) {
    using S = simd::scalar_t<V>;
    return {{V(S(o.x)), V(S(o.y)), V(S(o.z))}, {V(S(d.x)), V(S(d.y)), V(S(d.z))}, V(S(t_min)), V(S(t_max))};
}
template <class V>
Vec3<V> vec(double x, double y, double z) {
    using S = simd::scalar_t<V>;
    return {V(S(x)), V(S(y)), V(S(z))};
}

// Closest hit of one triangle, watertight (mt = false) or Möller-Trumbore.
template <class V>
HitPacket<V> hit_of(const RayPacket<V>& ray, const Vec3<V>& a, const Vec3<V>& b, const Vec3<V>& c, bool mt = false) {
    HitPacket<V> h = no_hit(ray);
    if (mt) {
        intersect_triangle_mt(ray, a, b, c, simd::index_of<V>(9), kKind, h);
    } else {
        intersect_triangle(ray, a, b, c, simd::index_of<V>(9), kKind, h);
    }
    return h;
}

template <class V>
void check_hit(const HitPacket<V>& h, double t, double u, double v) {
    CHECK(simd::all(hit_lanes(h)));
    CHECK(double(simd::get(h.t, 0)) == doctest::Approx(t).epsilon(1e-6));
    CHECK(double(simd::get(h.u, 0)) == doctest::Approx(u).epsilon(1e-6));
    CHECK(double(simd::get(h.v, 0)) == doctest::Approx(v).epsilon(1e-6));
    CHECK(simd::get(h.prim, 0) == 9);
    CHECK(simd::get(h.kind, 0) == kKind);
}

}  // namespace

TEST_CASE_TEMPLATE("intersect_triangle: known answers", V, LANECAST_TEST_LANE_TYPES) {
    for (const bool mt : {false, true}) {
        INFO("Moller-Trumbore = " << mt);
        // Triangle in z = 0; u is the weight of v1 (x), v the weight of v2 (y). Dyadic: exact.
        const Vec3<V> a = vec<V>(0, 0, 0), b = vec<V>(1, 0, 0), c = vec<V>(0, 1, 0);
        check_hit(hit_of(ray_of<V>({0.25, 0.25, -1}, {0, 0, 1}), a, b, c, mt), 1.0, 0.25, 0.25);
        check_hit(hit_of(ray_of<V>({0.25, 0.5, 3}, {0, 0, -2}), a, b, c, mt), 1.5, 0.25, 0.5);  // other side
        // Misses: outside, parallel in the plane, behind, segment too short.
        CHECK(simd::none(hit_lanes(hit_of(ray_of<V>({0.6, 0.6, -1}, {0, 0, 1}), a, b, c, mt))));
        CHECK(simd::none(hit_lanes(hit_of(ray_of<V>({-1, 0.25, 0}, {1, 0, 0}), a, b, c, mt))));
        CHECK(simd::none(hit_lanes(hit_of(ray_of<V>({0.25, 0.25, 1}, {0, 0, 1}), a, b, c, mt))));
        CHECK(simd::none(hit_lanes(hit_of(ray_of<V>({0.25, 0.25, -1}, {0, 0, 1}, 0.0, 0.99), a, b, c, mt))));
        // Inclusive segment end.
        CHECK(simd::all(hit_lanes(hit_of(ray_of<V>({0.25, 0.25, -1}, {0, 0, 1}, 1.0, 1.0), a, b, c, mt))));
    }
    // Watertight: edges and vertices are inside (inclusive test).
    const Vec3<V> a = vec<V>(0, 0, 0), b = vec<V>(1, 0, 0), c = vec<V>(0, 1, 0);
    check_hit(hit_of(ray_of<V>({0, 0, -1}, {0, 0, 1}), a, b, c), 1.0, 0.0, 0.0);
    check_hit(hit_of(ray_of<V>({0.5, 0, -1}, {0, 0, 1}), a, b, c), 1.0, 0.5, 0.0);
    check_hit(hit_of(ray_of<V>({0.5, 0.5, -1}, {0, 0, 1}), a, b, c), 1.0, 0.5, 0.5);
    check_hit(hit_of(ray_of<V>({0, 1, -1}, {0, 0, 1}), a, b, c), 1.0, 0.0, 1.0);
    // Every dominant axis and sign (the per-lane permutation): a triangle across each axis.
    for (int axis = 0; axis < 3; ++axis) {
        for (const double sign : {1.0, -1.0}) {
            INFO("axis " << axis << ", sign " << sign);
            const auto on = [&](double along, double p, double q) {  // point with coordinate `along` on axis
                double w[3];
                w[axis] = along, w[(axis + 1) % 3] = p, w[(axis + 2) % 3] = q;
                return Vec3<double>{w[0], w[1], w[2]};
            };
            const auto lift = [](Vec3<double> p) { return vec<V>(p.x, p.y, p.z); };
            // Triangle in the plane {axis = 2 sign}; the ray starts at -3 sign and advances 0.5 sign
            // per unit t (the dominant component), so t = 10 at the point (1.5, -0.125) of the other
            // two coordinates: p - v0 = (1.5, 0.875) = u (4, 0) + v (0, 4).
            const Vec3<double> d = on(sign * 0.5, 0.125, -0.0625);
            const Vec3<double> o = on(-sign * 3.0, 0.25, 0.5);
            const HitPacket<V> h = hit_of(ray_of<V>(o, d), lift(on(2 * sign, 0, -1)), lift(on(2 * sign, 4, -1)),
                                          lift(on(2 * sign, 0, 3)));
            check_hit(h, 10.0, 0.375, 0.21875);
        }
    }
    // Degenerate triangles never hit: coincident vertices, exactly collinear vertices.
    CHECK(simd::none(hit_lanes(hit_of(ray_of<V>({0, 0, -1}, {0, 0, 1}), a, a, c))));
    CHECK(simd::none(hit_lanes(hit_of(ray_of<V>({0, 0, -1}, {0, 0, 1}), a, a, a))));
    CHECK(simd::none(hit_lanes(hit_of(ray_of<V>({0.5, 0.5, -1}, {0, 0, 1}), a, vec<V>(1, 1, 0), vec<V>(2, 2, 0)))));
    CHECK(simd::none(hit_lanes(hit_of(ray_of<V>({1, 1, 1}, {-1, -1, -1}), a, vec<V>(1, 1, 1), vec<V>(2, 2, 2)))));
    // Any-hit.
    CHECK(simd::all(occluded_triangle(ray_of<V>({0.25, 0.25, -1}, {0, 0, 1}, 0.0, 1.0), a, b, c)));
    CHECK(simd::none(occluded_triangle(ray_of<V>({0.25, 0.25, -1}, {0, 0, 1}, 0.0, 0.5), a, b, c)));
    // Geometric normal: cross(v1 - v0, v2 - v0), unit.
    const Vec3<V> n = triangle_normal(a, vec<V>(2, 0, 0), vec<V>(0, 3, 0));
    CHECK(double(simd::get(n.z, 0)) == 1.0);
    CHECK(double(simd::get(n.x, 0)) == 0.0);
}

TEST_CASE("TriangleKind: table kernels, normal and bounds") {
    TriangleSoA t;
    t.resize(3);
    t.set(0, {0, 0, 5}, {1, 0, 5}, {0, 1, 5}, 0);
    t.set(1, {0, 0, 2}, {0, 1, 2}, {1, 0, 2}, 0);  // nearer, opposite winding
    t.set(2, {-1, -2, 7}, {3, 0, 6}, {0, 4, 9}, 0);
    RayPacket<float> r{{0.25f, 0.25f, 0}, {0, 0, 1}, 0, kInf};
    HitPacket<float> h = no_hit(r);
    for (std::size_t i = 0; i < t.count; ++i) TriangleKind::intersect(t, i, kKind, r, h);
    CHECK(h.prim == 1);
    CHECK(h.t == 2.0f);
    CHECK(TriangleKind::occluded<float>(t, 0, r));
    const Vec3<float> n = TriangleKind::normal<float>(t, 1, point_at(r.org, r.dir, h.t), h.u, h.v);
    CHECK(n.z == -1.0f);
    const Bounds3f b = TriangleKind::bounds(t, 2);
    CHECK(b.lo.x == -1.0f);
    CHECK(b.lo.y == -2.0f);
    CHECK(b.lo.z == 6.0f);
    CHECK(b.hi.x == 3.0f);
    CHECK(b.hi.y == 4.0f);
    CHECK(b.hi.z == 9.0f);
    CHECK(std::string(TriangleKind::name) == "triangle");
    CHECK(kind_id<TriangleKind> == 2);
    // SIMD normals equal scalar normals.
    alignas(32) const std::int32_t prim_ids[simd::kWidth] = {0, 1, 2, 0, 1, 2, 0, 1};
    const simd::intv prims = simd::load_index<simd::floatv>(prim_ids);
    const Vec3<simd::floatv> nv = TriangleKind::normal<simd::floatv>(t, prims, Vec3<simd::floatv>(), simd::floatv(0), simd::floatv(0));
    for (std::size_t k = 0; k < simd::kWidth; ++k) {
        const Vec3<float> ns = TriangleKind::normal<float>(t, prims.get(k), Vec3<float>(), 0.0f, 0.0f);
        CHECK(same_bits(nv.x.get(k), ns.x));
        CHECK(same_bits(nv.y.get(k), ns.y));
        CHECK(same_bits(nv.z.get(k), ns.z));
    }
}

TEST_CASE("intersect_triangle: SIMD equals scalar float bit for bit (uniform triangle)") {
    for (const std::uint64_t seed : {21ull, 22ull}) {
        INFO("seed = " << seed);
        const RaySoA rays = make_rays(kRays, seed, triangle_target(), RayMix::with_nonfinite);
        for (const HitSoA& start : {fresh_hits(rays), prior_hits(rays, seed + 100)}) {
            std::size_t first = 0;
            std::size_t diffs = count_bit_differences(trace_mixed(rays, start, kWatertight), trace_scalar(rays, start, kWatertight), &first);
            INFO("watertight, first differing ray: " << first);
            CHECK(diffs == 0);
            diffs = count_bit_differences(trace_mixed(rays, start, kMollerTrumbore), trace_scalar(rays, start, kMollerTrumbore), &first);
            INFO("Moller-Trumbore, first differing ray: " << first);
            CHECK(diffs == 0);
        }
        CHECK(occlusion_mixed(rays, kOccluded) == occlusion_scalar(rays, kOccluded));
    }
}

TEST_CASE("intersect_triangle: SIMD equals scalar float bit for bit (coherent packets)") {
    // Rays from one eye region: packets share their permutation (TrianglePrecalc::perm), the
    // renaming path, while the scalar oracle always renames; both must pick the same floats.
    const std::uint64_t seed = 29;
    INFO("seed = " << seed);
    Rng rng(seed);
    for (const Vec3<float> eye : {Vec3<float>{2.0f, 1.5f, -6.0f}, Vec3<float>{9.0f, 2.0f, 3.0f}, Vec3<float>{2.5f, -7.0f, 3.5f}}) {
        RaySoA rays;
        rays.resize(kRays);
        for (std::size_t i = 0; i < kRays; ++i) {
            const Vec3<float> target = triangle_target().center + rng.in_box(2.5f);
            rays.set(i, eye + rng.in_box(0.01f), target - eye, 0.0f, kInf);
        }
        const HitSoA start = fresh_hits(rays);
        std::size_t first = 0;
        const HitSoA a = trace_mixed(rays, start, kWatertight);
        const std::size_t diffs = count_bit_differences(a, trace_scalar(rays, start, kWatertight), &first);
        std::size_t hits = 0;
        for (std::size_t i = 0; i < a.count; ++i) hits += a.is_hit(i);
        INFO("eye " << eye.x << " " << eye.y << " " << eye.z << ", first differing ray: " << first);
        CHECK(diffs == 0);
        CHECK(hits > kRays / 50);
    }
}

TEST_CASE("intersect_triangle: SIMD equals scalar float bit for bit (a different triangle per lane)") {
    const std::uint64_t seed = 23;
    INFO("seed = " << seed);
    const RaySoA rays = make_rays(kRays, seed, triangle_target(), RayMix::adversarial);
    Rng rng(seed + 1);
    TriangleSoA tris;
    tris.resize(kRays);
    for (std::size_t i = 0; i < kRays; ++i) {
        std::array<Vec3<float>, 3> v{kV0 + rng.in_box(1.0f), kV1 + rng.in_box(1.0f), kV2 + rng.in_box(1.0f)};
        switch (rng.below(12)) {
            case 0: v[1] = v[0]; break;                                          // degenerate
            case 1: v[2] = v[0] + (v[1] - v[0]) * 2.0f; break;                    // collinear
            case 2: v[rng.below(3)].y = nonfinite_specials()[rng.below(4)]; break;
            case 3: v[rng.below(3)].x = finite_specials()[rng.below(12)]; break;
            default: break;
        }
        tris.set(i, v[0], v[1], v[2], 0);
    }
    const auto load3 = [&](const auto& x, const auto& y, const auto& z, std::size_t i, auto tag) {
        using V = decltype(tag);
        return Vec3<V>{simd::load_unaligned<V>(&x[i]), simd::load_unaligned<V>(&y[i]), simd::load_unaligned<V>(&z[i])};
    };
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t i) {
        using V = std::decay_t<decltype(hit.t)>;
        intersect_triangle(ray, load3(tris.v0_x, tris.v0_y, tris.v0_z, i, V{}), load3(tris.v1_x, tris.v1_y, tris.v1_z, i, V{}),
                           load3(tris.v2_x, tris.v2_y, tris.v2_z, i, V{}), simd::index_of<V>(1), kKind, hit);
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

TEST_CASE("intersect_triangle: hit records keep the contract on adversarial rays") {
    const std::uint64_t seed = 24;
    INFO("seed = " << seed);
    const RaySoA rays = make_rays(kRays, seed, triangle_target(), RayMix::with_nonfinite);
    const HitSoA start = prior_hits(rays, seed);
    std::size_t first = 0;
    std::size_t bad = count_contract_violations(rays, start, trace_mixed(rays, start, kWatertight), kKind, &first);
    INFO("watertight, first violating ray: " << first);
    CHECK(bad == 0);
    bad = count_contract_violations(rays, start, trace_mixed(rays, start, kMollerTrumbore), kKind, &first);
    INFO("Moller-Trumbore, first violating ray: " << first);
    CHECK(bad == 0);
    const HitSoA fresh = trace_mixed(rays, fresh_hits(rays), kWatertight);
    const std::vector<std::uint8_t> occ = occlusion_mixed(rays, kOccluded);
    std::size_t disagree = 0, hits = 0;
    for (std::size_t i = 0; i < rays.count; ++i) {
        disagree += (occ[i] != 0) != fresh.is_hit(i);
        hits += fresh.is_hit(i);
    }
    CHECK(disagree == 0);
    CHECK(hits > rays.count / 10);
}

TEST_CASE("intersect_triangle: inactive lanes never hit") {
    const std::uint64_t seed = 25;
    INFO("seed = " << seed);
    RaySoA rays = make_rays(kRays, seed, triangle_target(), RayMix::adversarial);
    for (std::size_t i = 0; i < rays.count; ++i) rays.deactivate(i);
    const HitSoA start = prior_hits(rays, seed);
    CHECK(count_bit_differences(trace_mixed(rays, start, kWatertight), start) == 0);
    CHECK(count_bit_differences(trace_mixed(rays, start, kMollerTrumbore), start) == 0);
    const std::vector<std::uint8_t> occ = occlusion_mixed(rays, kOccluded);
    CHECK(std::count(occ.begin(), occ.end(), std::uint8_t{1}) == 0);
}

TEST_CASE("intersect_triangle: non-finite ray or triangle data never hits") {
    const std::uint64_t seed = 26;
    INFO("seed = " << seed);
    Rng rng(seed);
    RaySoA rays = make_rays(kRays, seed, triangle_target(), RayMix::random_only);
    poison_one_component(rays, rng);
    for (const auto& kernel : {+[](const RayPacket<simd::floatv>& r, HitPacket<simd::floatv>& h) { kWatertight(r, h, 0); },
                               +[](const RayPacket<simd::floatv>& r, HitPacket<simd::floatv>& h) { kMollerTrumbore(r, h, 0); }}) {
        std::size_t hits = 0;
        for (std::size_t i = 0; i + simd::kWidth <= rays.count; i += simd::kWidth) {
            const RayPacket<simd::floatv> r = load_rays<simd::floatv>(rays, i);
            HitPacket<simd::floatv> h = no_hit(r);
            kernel(r, h);
            hits += static_cast<std::size_t>(simd::count(hit_lanes(h)));
        }
        CHECK(hits == 0);
    }
    const RaySoA good = make_rays(kRays / 10, seed + 1, triangle_target(), RayMix::random_only);
    for (const float bad : nonfinite_specials()) {
        for (int field = 0; field < 9; ++field) {
            std::array<Vec3<float>, 3> v{kV0, kV1, kV2};
            float* comps[] = {&v[0].x, &v[0].y, &v[0].z, &v[1].x, &v[1].y, &v[1].z, &v[2].x, &v[2].y, &v[2].z};
            *comps[field] = bad;
            const auto kernel = [&](const auto& ray, auto& hit, std::size_t) {
                using V = std::decay_t<decltype(hit.t)>;
                intersect_triangle(ray, Vec3<V>(v[0]), Vec3<V>(v[1]), Vec3<V>(v[2]), simd::index_of<V>(0), kKind, hit);
                intersect_triangle_mt(ray, Vec3<V>(v[0]), Vec3<V>(v[1]), Vec3<V>(v[2]), simd::index_of<V>(0), kKind, hit);
            };
            INFO("field " << field << " = " << bad);
            CHECK(count_hits(trace_mixed(good, fresh_hits(good), kernel)) == 0);
        }
    }
}

TEST_CASE("intersect_triangle: float within a stated bound of double") {
    // Bound: |t_float - t_double| <= 16 * 2^-24 * R / |n.d|, R the largest |v_i - o| and n the
    // unit normal: the sheared coordinates carry a few ulp of R, amplified by the obliquity as for
    // a plane. The float barycentrics put the hit point within 64 * 2^-24 * R of the double hit
    // point. Hit/miss may differ only within rounding of an edge: at most 1 in 10^3 rays.
    const std::uint64_t seed = 27;
    INFO("seed = " << seed);
    const RaySoA rays = make_rays(kRays, seed, triangle_target(), RayMix::random_only);
    const HitSoA f = trace_scalar(rays, fresh_hits(rays), kWatertight);
    const Vec3<double> v0(kV0), v1(kV1), v2(kV2);
    const Vec3<double> n = normalize(cross(v1 - v0, v2 - v0));
    std::size_t disagree = 0, beyond_t = 0, beyond_p = 0, hits = 0;
    double worst_t = 0, worst_p = 0;
    for (std::size_t i = 0; i < rays.count; ++i) {
        const RayPacket<double> r = ray_as_double(rays, i);
        HitPacket<double> h = no_hit(r);
        intersect_triangle(r, v0, v1, v2, 6, kKind, h);
        const bool dh = h.kind != kMissKind;
        if (dh != f.is_hit(i)) {
            ++disagree;
            continue;
        }
        if (!dh) continue;
        ++hits;
        const double reach = std::max({length(v0 - r.org), length(v1 - r.org), length(v2 - r.org)});
        const double err_t = std::fabs(double(f.t[i]) - h.t) * std::fabs(dot(n, r.dir)) / reach;
        const Vec3<double> p_bary = v0 * (1.0 - f.u[i] - f.v[i]) + v1 * double(f.u[i]) + v2 * double(f.v[i]);
        const double err_p = length(p_bary - point_at(r.org, r.dir, h.t)) / reach;
        worst_t = std::max(worst_t, err_t);
        worst_p = std::max(worst_p, err_p);
        beyond_t += err_t > 16.0 * 0x1p-24;
        beyond_p += err_p > 64.0 * 0x1p-24;
    }
    INFO("hits = " << hits << ", worst t error = " << worst_t << ", worst point error = " << worst_p
                   << ", disagreements = " << disagree);
    CHECK(hits > rays.count / 20);
    CHECK(beyond_t == 0);
    CHECK(beyond_p == 0);
    CHECK(disagree * 1'000 <= rays.count);
}

namespace {

// A jittered 12 x 12 grid of quads (288 triangles) far from the origin (Embree's verify
// WatertightTest places its plane at (148376, 1234, -223423)). Rays from in front are aimed at
// points on interior edges and at interior vertices; every such ray must hit some triangle.
struct Mesh {
    std::vector<std::array<Vec3<float>, 3>> tris;
    std::vector<Vec3<float>> edge_points;  // interior edge points and vertices
    Vec3<float> eye;
};

Mesh far_mesh(std::uint64_t seed) {
    constexpr int kN = 12;
    const Vec3<float> base{148376.0f, 1234.0f, -223423.0f};
    Rng rng(seed);
    std::vector<Vec3<float>> grid((kN + 1) * (kN + 1));
    for (int j = 0; j <= kN; ++j)
        for (int i = 0; i <= kN; ++i)
            grid[j * (kN + 1) + i] = base + Vec3<float>{i + rng.uniform(-0.3f, 0.3f), j + rng.uniform(-0.3f, 0.3f),
                                                        0.7f * i + 0.2f * j + rng.uniform(-0.3f, 0.3f)};
    Mesh m;
    m.eye = base + Vec3<float>{kN * 0.5f, kN * 0.5f, -40.0f};
    const auto at = [&](int i, int j) { return grid[j * (kN + 1) + i]; };
    for (int j = 0; j < kN; ++j)
        for (int i = 0; i < kN; ++i) {
            m.tris.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            m.tris.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    for (int k = 0; k < 20'000; ++k) {
        const int i = 1 + static_cast<int>(rng.below(kN - 2)), j = 1 + static_cast<int>(rng.below(kN - 2));
        const float s = rng.uniform();
        switch (rng.below(4)) {
            case 0: m.edge_points.push_back(at(i, j)); break;
            case 1: m.edge_points.push_back(at(i, j) + (at(i + 1, j) - at(i, j)) * s); break;
            case 2: m.edge_points.push_back(at(i, j) + (at(i, j + 1) - at(i, j)) * s); break;
            default: m.edge_points.push_back(at(i, j) + (at(i + 1, j + 1) - at(i, j)) * s); break;
        }
    }
    return m;
}

// Rays (mixed lanes, tail in float as always) from points near the eye towards the edge points;
// returns how many hit no triangle at all.
template <class Kernel>
std::size_t count_leaks(const Mesh& m, std::uint64_t seed, Kernel&& kernel) {
    Rng rng(seed);
    RaySoA rays;
    rays.resize(m.edge_points.size());
    for (std::size_t k = 0; k < m.edge_points.size(); ++k) {
        const Vec3<float> o = m.eye + rng.in_box(2.0f);
        rays.set(k, o, m.edge_points[k] - o, 0.0f, kInf);
    }
    const HitSoA hits = trace_mixed(rays, fresh_hits(rays), [&](const auto& ray, auto& hit, std::size_t) {
        using V = std::decay_t<decltype(hit.t)>;
        for (std::size_t t = 0; t < m.tris.size(); ++t)
            kernel(ray, Vec3<V>(m.tris[t][0]), Vec3<V>(m.tris[t][1]), Vec3<V>(m.tris[t][2]),
                   simd::index_of<V>(static_cast<std::int32_t>(t)), hit);
    });
    std::size_t leaks = 0;
    for (std::size_t k = 0; k < hits.count; ++k) leaks += !hits.is_hit(k);
    return leaks;
}

}  // namespace

TEST_CASE("intersect_triangle: watertight on shared edges and vertices far from the origin") {
    const std::uint64_t seed = 28;
    INFO("seed = " << seed);
    const Mesh m = far_mesh(seed);
    const std::size_t watertight = count_leaks(m, seed + 1, [](const auto& r, const auto& a, const auto& b, const auto& c,
                                                                const auto& prim, auto& hit) {
        intersect_triangle(r, a, b, c, prim, kKind, hit);
    });
    const std::size_t mt = count_leaks(m, seed + 1, [](const auto& r, const auto& a, const auto& b, const auto& c,
                                                        const auto& prim, auto& hit) {
        intersect_triangle_mt(r, a, b, c, prim, kKind, hit);
    });
    INFO("rays = " << m.edge_points.size() << ", watertight leaks = " << watertight << ", Moller-Trumbore leaks = " << mt);
    CHECK(watertight == 0);
    CHECK(mt > 0);  // the case has teeth: the non-watertight kernel leaks on it
}
