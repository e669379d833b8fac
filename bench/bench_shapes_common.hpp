// SPDX-License-Identifier: Apache-2.0
// bench/bench_shapes_common.hpp — ray sets and the timing loop of the bench_shapes cases
// (bench_shapes_cases.hpp, included by bench_quadric.cpp).
//
// Two ray sets per object, both aimed only where a BVH would send rays (the object's bounding box),
// as POV-Ray's micro-benchmarks do:
//   scattered: every ray from one eye to a random point of the box (incoherent packets: almost
//              every packet mixes hits and misses, so no all-miss early-out ever helps);
//   image:     a pinhole camera's 64 x 64 pixel grid over the box's projected rectangle, each
//              packet a 4 x 2 pixel tile (what a rendered image sends: coherent packets, some all
//              miss near the silhouette corners). Its camera (image_window) is also the one the
//              POV-Ray scenes of `bench_shapes --write-pov` use (bench/povray_side_by_side.sh).
// items/s = ray-primitive tests per second; the hit_rate counter is the fraction of rays that hit.
#pragma once

#include "soa/rays.hpp"
#include "soa/vec3.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

namespace lanecast::bench_shapes {

inline constexpr std::size_t kRays = 4096;
inline constexpr std::size_t kCopies = 16;

enum class RaySet { scattered, image };

// The image set's pinhole camera: looking from eye at the box centre (w), u and v spanning the
// image plane at distance 1, and the window [umin, umax] x [vmin, vmax] on it that the box
// corners project to. Shared by shape_rays and the POV-Ray scene writer (bench_quadric.cpp
// --write-pov), so both trace the same rays.
struct ImageWindow {
    Vec3<float> eye, w, u, v;
    float umin = 1e30f, umax = -1e30f, vmin = 1e30f, vmax = -1e30f;
};
inline constexpr int kImageSide = 64;  // the image set is kImageSide x kImageSide pixels = kRays

inline ImageWindow image_window(const Vec3<float>& eye, const Vec3<float>& lo, const Vec3<float>& hi) {
    ImageWindow c;
    c.eye = eye;
    const Vec3<float> mid = (lo + hi) * 0.5f;
    c.w = normalize(mid - eye);
    const Vec3<float> up0 = std::abs(c.w.y) > 0.9f ? Vec3<float>{1, 0, 0} : Vec3<float>{0, 1, 0};
    c.u = normalize(cross(up0, c.w));
    c.v = cross(c.w, c.u);
    for (int k = 0; k < 8; ++k) {
        const Vec3<float> p{(k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z};
        const Vec3<float> e = p - eye;
        const float depth = dot(e, c.w);
        c.umin = std::min(c.umin, dot(e, c.u) / depth), c.umax = std::max(c.umax, dot(e, c.u) / depth);
        c.vmin = std::min(c.vmin, dot(e, c.v) / depth), c.vmax = std::max(c.vmax, dot(e, c.v) / depth);
    }
    return c;
}

inline RaySoA shape_rays(RaySet set, const Vec3<float>& eye, const Vec3<float>& lo, const Vec3<float>& hi,
                         std::uint32_t seed) {
    RaySoA r;
    r.resize(kRays);
    if (set == RaySet::scattered) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<float> u(0, 1);
        for (std::size_t i = 0; i < kRays; ++i) {
            const Vec3<float> target{lo.x + (hi.x - lo.x) * u(rng), lo.y + (hi.y - lo.y) * u(rng),
                                     lo.z + (hi.z - lo.z) * u(rng)};
            r.set(i, eye, normalize(target - eye), 0.0f, 1e30f);
        }
        return r;
    }
    const ImageWindow cam = image_window(eye, lo, hi);
    constexpr int kSide = kImageSide;
    static_assert(std::size_t{kSide} * kSide == kRays);
    std::size_t i = 0;
    for (int ty = 0; ty < kSide; ty += 2)
        for (int tx = 0; tx < kSide; tx += 4)
            for (int py = 0; py < 2; ++py)
                for (int px = 0; px < 4; ++px, ++i) {
                    const float su = cam.umin + (cam.umax - cam.umin) * (float(tx + px) + 0.5f) / kSide;
                    const float sv = cam.vmin + (cam.vmax - cam.vmin) * (float(ty + py) + 0.5f) / kSide;
                    r.set(i, eye, normalize(cam.w + cam.u * su + cam.v * sv), 0.0f, 1e30f);
                }
    return r;
}

// Every ray (scalar, V = float, or 8 at a time) against kCopies entries, closest-hit bookkeeping.
template <class V, class Fn>
void run_rays(benchmark::State& state, const RaySoA& rays, Fn&& intersect) {
    std::size_t hits = 0;
    for (auto _ : state) {
        for (std::size_t i = 0; i < kRays; i += simd::width_v<V>) {
            const RayPacket<V> ray = load_rays<V>(rays, i);
            HitPacket<V> hit = no_hit(ray);
            for (std::size_t k = 0; k < kCopies; ++k) intersect(k, ray, hit);
            hits += static_cast<std::size_t>(simd::count(hit_lanes(hit)));
            benchmark::DoNotOptimize(hit.t);
        }
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kRays * kCopies));
    state.counters["hit_rate"] = double(hits) / double(state.iterations() * kRays);
}

}  // namespace lanecast::bench_shapes
