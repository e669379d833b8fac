// SPDX-License-Identifier: Apache-2.0
// tests/oracle.hpp — shared helpers for the kernel tests: bit comparison, a portable seeded RNG,
// seeded random and adversarial ray sets in RaySoA form, and drivers that run one kernel the way
// the renderer does (floatv packets, the tail of a ray count that is not a multiple of 8 in float)
// or purely in float (the scalar oracle), so the two results can be compared bit for bit.
// Compiled for x86-64-v4 (lanecast_tests_avx512, LANECAST_HAS_LANES16) the packet checks run at
// 16 lanes too.
//
// Every generator is a pure function of its seed (tests/rng.hpp: SplitMix64, shared with the tools),
// independent of the standard library's distributions, so a failing seed reproduces anywhere.
#pragma once

#include "soa/rays.hpp"
#include "tests/lane_types.hpp"
#include "tests/rng.hpp"

#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <vector>

namespace lanecast::test {

inline constexpr float kInf = std::numeric_limits<float>::infinity();
inline constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

inline std::uint32_t bits_of(float x) noexcept { return std::bit_cast<std::uint32_t>(x); }
inline std::uint64_t bits_of(double x) noexcept { return std::bit_cast<std::uint64_t>(x); }
inline bool same_bits(float a, float b) noexcept { return bits_of(a) == bits_of(b); }
inline bool same_bits(double a, double b) noexcept { return bits_of(a) == bits_of(b); }

// Values that break naive kernels: signed zeros, extremes of the float range, non-finite values.
inline const std::vector<float>& finite_specials() {
    static const std::vector<float> v{0.0f, -0.0f, 1.0f, -1.0f, 1e-30f, -1e-30f, 1e30f, -1e30f,
                                      std::numeric_limits<float>::denorm_min(),
                                      std::numeric_limits<float>::min(),
                                      std::numeric_limits<float>::max(),
                                      -std::numeric_limits<float>::max()};
    return v;
}
inline const std::vector<float>& nonfinite_specials() {
    static const std::vector<float> v{kInf, -kInf, kNaN, -kNaN};
    return v;
}

// Where the rays of a test are aimed: a region (centre, radius) and a sampler of points exactly
// on the primitive's surface (for grazing chords and origins on the surface).
struct RayTarget {
    Vec3<float> center{0, 0, 0};
    float radius = 1.0f;
    std::function<Vec3<float>(Rng&)> surface_point;
};

enum class RayMix { random_only, adversarial, with_nonfinite };

// n rays (n need not be a multiple of 8) mixing, by ray index:
//  random rays at the target region (varied direction lengths and t ranges); axis-parallel
//  directions with +-0 components; chords between two surface points (grazing, edges); origins
//  on the surface and inside the target; huge and tiny coordinates; special values in single
//  components (with RayMix::with_nonfinite, also +-Inf and NaN); and inactive rays (t_min 1 > t_max 0).
inline RaySoA make_rays(std::size_t n, std::uint64_t seed, const RayTarget& target, RayMix mix) {
    Rng rng(seed);
    RaySoA rays;
    rays.resize(n);
    const auto aim = [&](float spread) { return target.center + rng.in_box(target.radius * spread); };
    const auto surface = [&]() { return target.surface_point ? target.surface_point(rng) : aim(1.0f); };
    for (std::size_t i = 0; i < n; ++i) {
        Vec3<float> org = target.center + rng.in_box(10.0f * target.radius);
        Vec3<float> dir = aim(1.3f) - org;
        float t_min = 0.0f, t_max = kInf;
        const std::uint32_t category = mix == RayMix::random_only ? 0 : rng.below(16);
        switch (category) {
            case 8: {  // axis-parallel with signed zeros, aimed through the target's extent
                const std::uint32_t axis = rng.below(3);
                const float sign = rng.coin() ? 1.0f : -1.0f;
                const float z0 = rng.coin() ? 0.0f : -0.0f, z1 = rng.coin() ? 0.0f : -0.0f;
                dir = axis == 0 ? Vec3<float>{sign, z0, z1} : axis == 1 ? Vec3<float>{z0, sign, z1} : Vec3<float>{z0, z1, sign};
                org = aim(1.2f) - dir * (5.0f * target.radius);
                break;
            }
            case 9: {  // chord through two surface points: grazing rays, rays along edges
                const Vec3<float> a = surface(), b = surface();
                dir = b - a;
                org = a - dir * rng.uniform(0.0f, 2.0f);
                break;
            }
            case 10:  // origin exactly on the surface
                org = surface();
                dir = rng.unit_vector();
                break;
            case 11:  // origin inside the target region
                org = aim(0.5f);
                dir = rng.unit_vector() * rng.decades(-3.0f, 3.0f);
                break;
            case 12: {  // huge or tiny scales of origin or direction
                const float s = rng.coin() ? rng.decades(15.0f, 30.0f) : rng.decades(-30.0f, -15.0f);
                if (rng.coin()) {
                    dir = dir * s;
                } else {
                    org = org * s;
                }
                break;
            }
            case 13: {  // one component replaced by a special value
                const auto& pool = (mix == RayMix::with_nonfinite && rng.coin()) ? nonfinite_specials() : finite_specials();
                float* comps[] = {&org.x, &org.y, &org.z, &dir.x, &dir.y, &dir.z};
                *comps[rng.below(6)] = pool[rng.below(static_cast<std::uint32_t>(pool.size()))];
                break;
            }
            case 14:  // a bounded segment, maybe starting behind the origin
                t_min = rng.coin() ? -rng.uniform(0.0f, 5.0f) : rng.uniform(0.0f, 1e-3f);
                t_max = rng.uniform(0.0f, 20.0f) * target.radius;
                break;
            case 15:  // inactive
                t_min = 1.0f;
                t_max = 0.0f;
                break;
            default:  // random: direction length over several decades
                dir = dir * rng.decades(-2.0f, 2.0f);
                if (rng.below(4) == 0) t_max = rng.uniform(0.0f, 30.0f) * target.radius;
                break;
        }
        rays.set(i, org, dir, t_min, t_max);
    }
    return rays;
}

// A fresh HitSoA in which every lane already holds an earlier hit with random fields (kind 7,
// prim 100 + i, t a fraction of the ray's t_max), to check that lanes without a hit are untouched.
inline HitSoA prior_hits(const RaySoA& rays, std::uint64_t seed) {
    Rng rng(seed);
    HitSoA h;
    h.resize(rays.count);
    for (std::size_t i = 0; i < rays.count; ++i) {
        const bool keep_miss = rng.below(4) == 0;
        const float tm = rays.t_max[i];
        h.t[i] = keep_miss ? tm : (std::isfinite(tm) ? tm * rng.uniform() : rng.decades(-1.0f, 2.0f));
        h.u[i] = rng.uniform();
        h.v[i] = rng.uniform();
        h.prim[i] = keep_miss ? 0 : 100 + static_cast<std::int32_t>(i);
        h.kind[i] = keep_miss ? kMissKind : 7;
    }
    return h;
}

// Runs kernel(ray_packet, hit_packet, first_index) over every ray, starting from `start` hits.
// mixed: Packet packets (floatv by default), then the tail (count % width rays) in float, as the
// renderer does. scalar: float for every ray (the oracle).
template <class Packet = simd::floatv, class Kernel>
inline HitSoA trace_mixed(const RaySoA& rays, const HitSoA& start, Kernel&& kernel) {
    constexpr std::size_t w = simd::width_v<Packet>;
    HitSoA hits = start;
    std::size_t i = 0;
    for (; i + w <= rays.count; i += w) {
        const RayPacket<Packet> r = load_rays<Packet>(rays, i);
        HitPacket<Packet> h = load_hits<Packet>(hits, i);
        kernel(r, h, i);
        store_hits(hits, i, h);
    }
    for (; i < rays.count; ++i) {
        const RayPacket<float> r = load_rays<float>(rays, i);
        HitPacket<float> h = load_hits<float>(hits, i);
        kernel(r, h, i);
        store_hits(hits, i, h);
    }
    return hits;
}
template <class Kernel>
inline HitSoA trace_scalar(const RaySoA& rays, const HitSoA& start, Kernel&& kernel) {
    HitSoA hits = start;
    for (std::size_t i = 0; i < rays.count; ++i) {
        const RayPacket<float> r = load_rays<float>(rays, i);
        HitPacket<float> h = load_hits<float>(hits, i);
        kernel(r, h, i);
        store_hits(hits, i, h);
    }
    return hits;
}
// Fresh (no hit yet) start for the drivers above.
inline HitSoA fresh_hits(const RaySoA& rays) {
    HitSoA h;
    h.resize(rays.count);
    for (std::size_t i = 0; i < rays.count; ++i) h.t[i] = rays.t_max[i];
    return h;
}

// Occlusion masks, mixed and scalar, as 0/1 per ray.
template <class Packet = simd::floatv, class Kernel>
inline std::vector<std::uint8_t> occlusion_mixed(const RaySoA& rays, Kernel&& kernel) {
    constexpr std::size_t w = simd::width_v<Packet>;
    std::vector<std::uint8_t> out(rays.count);
    std::size_t i = 0;
    for (; i + w <= rays.count; i += w) {
        const unsigned m = simd::bits(kernel(load_rays<Packet>(rays, i), i));
        for (std::size_t k = 0; k < w; ++k) out[i + k] = static_cast<std::uint8_t>((m >> k) & 1u);
    }
    for (; i < rays.count; ++i) out[i] = kernel(load_rays<float>(rays, i), i) ? 1 : 0;
    return out;
}
template <class Kernel>
inline std::vector<std::uint8_t> occlusion_scalar(const RaySoA& rays, Kernel&& kernel) {
    std::vector<std::uint8_t> out(rays.count);
    for (std::size_t i = 0; i < rays.count; ++i) out[i] = kernel(load_rays<float>(rays, i), i) ? 1 : 0;
    return out;
}

// Ray i widened to double lanes (the higher-precision instantiation of the same kernel).
inline RayPacket<double> ray_as_double(const RaySoA& r, std::size_t i) {
    return {{r.org_x[i], r.org_y[i], r.org_z[i]}, {r.dir_x[i], r.dir_y[i], r.dir_z[i]}, r.t_min[i], r.t_max[i]};
}

// Number of rays whose hit records differ in any bit (t, u, v, prim, kind); the first one in *first.
inline std::size_t count_bit_differences(const HitSoA& a, const HitSoA& b, std::size_t* first = nullptr) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.count; ++i) {
        const bool same = same_bits(a.t[i], b.t[i]) && same_bits(a.u[i], b.u[i]) && same_bits(a.v[i], b.v[i]) &&
                          a.prim[i] == b.prim[i] && a.kind[i] == b.kind[i];
        if (!same && n++ == 0 && first) *first = i;
    }
    return n;
}

// Checks the hit-record contract of one kernel run that started from `start`:
// lanes the kernel did not accept (kind/prim not the candidate's) are bit-identical to `start`;
// accepted lanes have a finite t inside [t_min, t_max], no farther than the earlier hit, and
// non-NaN u, v. Returns the number of violations.
inline std::size_t count_contract_violations(const RaySoA& rays, const HitSoA& start, const HitSoA& out,
                                             std::int32_t kind, std::size_t* first = nullptr) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < rays.count; ++i) {
        bool ok;
        if (out.kind[i] == kind && !(start.kind[i] == kind && start.prim[i] == out.prim[i] &&
                                     same_bits(start.t[i], out.t[i]))) {
            ok = std::isfinite(out.t[i]) && out.t[i] >= rays.t_min[i] && out.t[i] <= rays.t_max[i] &&
                 out.t[i] <= start.t[i] &&
                 !std::isnan(out.u[i]) && !std::isnan(out.v[i]);
        } else {
            ok = same_bits(start.t[i], out.t[i]) && same_bits(start.u[i], out.u[i]) &&
                 same_bits(start.v[i], out.v[i]) && start.prim[i] == out.prim[i] && start.kind[i] == out.kind[i];
        }
        if (!ok && n++ == 0 && first) *first = i;
    }
    return n;
}

// Per-ray columns of a primitive table filled with random data, one primitive per ray (lanes vary).
// Number of rays of a hit table that hit something.
inline std::size_t count_hits(const HitSoA& h) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < h.count; ++i) n += h.is_hit(i);
    return n;
}

// Replace one component of each ray's origin or direction (index chosen by pick(rng), 0..5 =
// org x, y, z, dir x, y, z) with a random non-finite value.
template <class Pick>
inline void poison_one_component(RaySoA& rays, Rng& rng, Pick&& pick) {
    for (std::size_t i = 0; i < rays.count; ++i) {
        float* comps[] = {&rays.org_x[i], &rays.org_y[i], &rays.org_z[i], &rays.dir_x[i], &rays.dir_y[i], &rays.dir_z[i]};
        const float value = nonfinite_specials()[rng.below(4)];
        *comps[pick(rng)] = value;
    }
}
inline void poison_one_component(RaySoA& rays, Rng& rng) {
    poison_one_component(rays, rng, [](Rng& r) { return r.below(6); });
}

inline AlignedVector<float> column(std::size_t n, float value = 0.0f) { return AlignedVector<float>(padded_size(n), value); }

// The packet-against-scalar checks of a kernel on one primitive, per seed and packet type: 100,003
// rays aimed at the target (RayMix::with_nonfinite), traced from fresh hits and from earlier
// ones; SIMD equals scalar bit for bit, the hit-record contract holds, occlusion agrees, and more
// than min_hits rays hit (so the rays reach the primitive at all).
template <class Kernel, class Occluded>
inline void check_packets_match_scalar(const RayTarget& target, std::initializer_list<std::uint64_t> seeds, std::int32_t kind,
                                       Kernel&& kernel, Occluded&& occluded, std::size_t min_hits) {
    for (const std::uint64_t seed : seeds) {
        INFO("seed = " << seed);
        const RaySoA rays = make_rays(100'003, seed, target, RayMix::with_nonfinite);
        const std::vector<std::uint8_t> occ_scalar = occlusion_scalar(rays, occluded);
        for_each_packet_type([&](auto packet) {
            using P = typename decltype(packet)::type;
            INFO("lanes = " << simd::width_v<P>);
            for (const HitSoA& start : {fresh_hits(rays), prior_hits(rays, seed + 100)}) {
                const HitSoA a = trace_mixed<P>(rays, start, kernel);
                std::size_t first = 0;
                CHECK(count_bit_differences(a, trace_scalar(rays, start, kernel), &first) == 0);
                INFO("first: " << first);
                CHECK(count_contract_violations(rays, start, a, kind, &first) == 0);
            }
            CHECK(occlusion_mixed<P>(rays, occluded) == occ_scalar);
            CHECK(count_hits(trace_mixed<P>(rays, fresh_hits(rays), kernel)) > min_hits);
        });
    }
}

// Normals at the hits of `hits` (kind `kind`), computed by normal(position, prim, u, v) in floatv
// packets (every lane of a packet, the hit ones compared) and in float: the number of hit rays
// whose three components differ in any bit.
template <class Normal>
inline std::size_t count_normal_bit_differences(const RaySoA& rays, const HitSoA& hits, std::int32_t kind, Normal&& normal) {
    std::size_t n = 0;
    for (std::size_t i = 0; i + simd::kWidth <= rays.count; i += simd::kWidth) {
        const RayPacket<simd::floatv> r = load_rays<simd::floatv>(rays, i);
        const HitPacket<simd::floatv> h = load_hits<simd::floatv>(hits, i);
        const simd::index_t<simd::floatv> prim = simd::select(simd::to_float_mask(h.kind == simd::index_of<simd::floatv>(kind)),
                                                             h.prim, simd::index_of<simd::floatv>(0));
        const Vec3<simd::floatv> nv = normal(point_at(r.org, r.dir, h.t), prim, h.u, h.v);
        alignas(32) float nx[8], ny[8], nz[8];
        nv.x.store_aligned(nx), nv.y.store_aligned(ny), nv.z.store_aligned(nz);
        for (std::size_t l = 0; l < simd::kWidth; ++l) {
            if (hits.kind[i + l] != kind) continue;
            const RayPacket<float> rs = load_rays<float>(rays, i + l);
            const HitPacket<float> hs = load_hits<float>(hits, i + l);
            const Vec3<float> ns = normal(point_at(rs.org, rs.dir, hs.t), hs.prim, hs.u, hs.v);
            n += !same_bits(ns.x, nx[l]) || !same_bits(ns.y, ny[l]) || !same_bits(ns.z, nz[l]);
        }
    }
    return n;
}

// For kernels whose normal depends on the hit record: on n adversarial rays at `target`, occlusion
// is exactly the closest hit's existence, and normal(position, prim, u, v) is bit-identical in
// packets and in float.
template <class Kernel, class Occluded, class Normal>
inline void check_occlusion_and_normals(const RayTarget& target, std::uint64_t seed, std::int32_t kind, Kernel&& kernel,
                                        Occluded&& occluded, Normal&& normal, std::size_t n = 20'000) {
    INFO("seed = " << seed);
    const RaySoA rays = make_rays(n, seed, target, RayMix::adversarial);
    const HitSoA hits = trace_scalar(rays, fresh_hits(rays), kernel);
    const std::vector<std::uint8_t> occ = occlusion_scalar(rays, occluded);
    std::size_t disagree = 0;
    for (std::size_t i = 0; i < rays.count; ++i) disagree += (hits.kind[i] == kind) != (occ[i] != 0);
    CHECK(disagree == 0);
    CHECK(count_normal_bit_differences(rays, hits, kind, normal) == 0);
}

}  // namespace lanecast::test
