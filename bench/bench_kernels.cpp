// SPDX-License-Identifier: Apache-2.0
// bench/bench_kernels.cpp — the foundation's kernels, scalar float against 8-wide SIMD.
//
// Each benchmark is a BENCHMARK_TEMPLATE over float (the scalar fallback) and simd::floatv, run on
// the same SoA data, so the ratio of their items/s is the SIMD speed-up of the kernel itself:
//  * sphere, plane, polygon (16 concave 10-edge stars), prism (the stars swept), lathe (a vase
//    of 6 segments), triangle (watertight, Möller-Trumbore): 4096 coherent rays (a 64 x 64 pinhole grid) against a small
//    set of 16 primitives, each primitive broadcast to the lanes (as a brute-force loop or a BVH
//    leaf with rays varying does); items = rays. The watertight kernel computes its per-ray
//    precalc once per packet and shares it over the 16 triangles.
//  * phong: 4096 shading points with materials gathered by per-point index (every lane of a packet
//    a different material) from a table of 16 (the register-permute path of simd::TableGather) or
//    256 (the spilled-index path), one point light (sample_light + phong_light + ambient);
//    items = shading points.
//  * power: 4096 (x, q) pairs; items = powers.
// Targets: SIMD >= 5x scalar for sphere and triangle, >= 4x for Phong with one light.
// Run: bench_kernels --benchmark_min_time=0.2
#include "src/geometry/registry.hpp"
#include "src/shading/lights.hpp"
#include "src/shading/phong.hpp"
#include "src/shading/power.hpp"

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace {

using namespace lanecast;

constexpr std::size_t kRays = 4096;
constexpr std::size_t kPrims = 16;

// Portable seeded generator (SplitMix64) so every run benchmarks the same data.
struct Rng {
    std::uint64_t s;
    float uniform(float lo, float hi) {
        std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        z ^= z >> 31;
        return lo + (hi - lo) * static_cast<float>(z >> 40) * 0x1p-24f;
    }
};

// 64 x 64 rays from (0, 0, -10) through the square [-4, 4]^2 at z = 0.
RaySoA coherent_rays() {
    RaySoA rays;
    rays.resize(kRays);
    for (std::size_t i = 0; i < kRays; ++i) {
        const float x = -4.0f + 8.0f * (static_cast<float>(i % 64) + 0.5f) / 64.0f;
        const float y = -4.0f + 8.0f * (static_cast<float>(i / 64) + 0.5f) / 64.0f;
        rays.set(i, {0.0f, 0.0f, -10.0f}, normalize(Vec3<float>{x, y, 10.0f}), 0.0f, 1e30f);
    }
    return rays;
}

// Runs kernel(ray_packet, hit_packet) over all rays, V lanes at a time, storing the hits.
template <class V, class Kernel>
void run_rays(benchmark::State& state, const RaySoA& rays, Kernel&& kernel) {
    HitSoA hits;
    hits.resize(rays.count);
    for (auto _ : state) {
        for (std::size_t i = 0; i < rays.count; i += simd::width_v<V>) {
            const RayPacket<V> r = load_rays<V>(rays, i);
            HitPacket<V> h = no_hit(r);
            kernel(r, h);
            store_hits(hits, i, h);
        }
        benchmark::DoNotOptimize(hits.t.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * rays.count));
}

// ---- geometry ---------------------------------------------------------------------------------

SphereSoA bench_spheres() {
    SphereSoA s;
    s.resize(kPrims);
    for (std::size_t i = 0; i < kPrims; ++i)
        s.set(i, {-3.0f + 2.0f * static_cast<float>(i % 4), -3.0f + 2.0f * static_cast<float>(i / 4), 2.0f}, 0.8f, 0);
    return s;
}

template <class V>
void BM_sphere(benchmark::State& state) {
    const RaySoA rays = coherent_rays();
    const SphereSoA s = bench_spheres();
    run_rays<V>(state, rays, [&](const RayPacket<V>& r, HitPacket<V>& h) {
        for (std::size_t p = 0; p < kPrims; ++p) SphereKind::intersect(s, p, kind_id<SphereKind>, r, h);
    });
}

template <class V>
void BM_plane(benchmark::State& state) {
    const RaySoA rays = coherent_rays();
    PlaneSoA planes;
    planes.resize(kPrims);
    Rng rng{7};
    for (std::size_t i = 0; i < kPrims; ++i) {
        const Vec3<float> n = normalize(Vec3<float>{rng.uniform(-0.5f, 0.5f), rng.uniform(-0.5f, 0.5f), -1.0f});
        planes.set(i, n, rng.uniform(-20.0f, -2.0f), 0);
    }
    run_rays<V>(state, rays, [&](const RayPacket<V>& r, HitPacket<V>& h) {
        for (std::size_t p = 0; p < kPrims; ++p) PlaneKind::intersect(planes, p, kind_id<PlaneKind>, r, h);
    });
}

// Point k of the 10 of a concave 5-pointed star (outer radius 0.9, inner 0.38), counter-clockwise
// from the top.
std::pair<double, double> star_point(int k) {
    const double a = 1.5707963267948966 + k * 3.141592653589793 / 5, r = (k % 2 == 0) ? 0.9 : 0.38;
    return {r * std::cos(a), r * std::sin(a)};
}
// Grid cell i of 4 x 4 over [-4, 4]^2 at z = 2 (the spheres' grid), after a small random tilt.
Affine3 tilted_cell(Rng& rng, std::size_t i) {
    const Vec3<double> axis{rng.uniform(-1, 1), rng.uniform(-1, 1), 0};
    const double degrees = rng.uniform(5, 25);
    const Vec3<double> at{-3.0 + 2.0 * static_cast<double>(i % 4), -3.0 + 2.0 * static_cast<double>(i / 4), 2};
    return then(Affine3::rotate(axis, degrees), Affine3::translate(at));
}

// 16 polygons: the stars (10 edges each) in the xy plane, one per grid cell.
PolygonSoA bench_polygons() {
    Rng rng{11};
    std::vector<PolygonPrimitive> stars;
    for (std::size_t i = 0; i < kPrims; ++i) {
        std::vector<Vec3<double>> loop;
        for (int k = 0; k < 10; ++k) loop.push_back({star_point(k).first, star_point(k).second, 0});
        stars.push_back(make_polygon({loop}, tilted_cell(rng, i)));
    }
    return polygon_table(stars, std::vector<std::int32_t>(kPrims, 0));
}

template <class V>
void BM_polygon(benchmark::State& state) {
    const RaySoA rays = coherent_rays();
    const PolygonSoA s = bench_polygons();
    run_rays<V>(state, rays, [&](const RayPacket<V>& r, HitPacket<V>& h) {
        for (std::size_t p = 0; p < kPrims; ++p) PolygonKind::intersect(s, p, kind_id<PolygonKind>, r, h);
    });
}

// 16 prisms: the stars swept over a height of 0.5 along the view axis, one per grid cell.
PrismSoA bench_prisms() {
    Rng rng{13};
    std::vector<PrismPrimitive> prisms;
    std::vector<std::pair<double, double>> loop;
    for (int k = 0; k < 10; ++k) loop.push_back(star_point(k));
    for (std::size_t i = 0; i < kPrims; ++i)
        prisms.push_back(make_prism({loop}, -0.25, 0.25, then(Affine3::rotate({1, 0, 0}, -90), tilted_cell(rng, i))));
    return prism_table(prisms, std::vector<std::int32_t>(kPrims, 0));
}

template <class V>
void BM_prism(benchmark::State& state) {
    const RaySoA rays = coherent_rays();
    const PrismSoA s = bench_prisms();
    run_rays<V>(state, rays, [&](const RayPacket<V>& r, HitPacket<V>& h) {
        for (std::size_t p = 0; p < kPrims; ++p) PrismKind::intersect(s, p, kind_id<PrismKind>, r, h);
    });
}

// 16 lathes: a vase profile of 6 segments (radius up to 0.8), one per grid cell.
LatheSoA bench_lathes() {
    Rng rng{15};
    const std::vector<std::pair<double, double>> vase = {{0, -0.8},  {0.5, -0.8}, {0.7, -0.4}, {0.8, 0.1},
                                                          {0.5, 0.5}, {0.35, 0.7}, {0.45, 0.8}};
    std::vector<LathePrimitive> lathes;
    for (std::size_t i = 0; i < kPrims; ++i) lathes.push_back(make_lathe(vase, tilted_cell(rng, i)));
    return lathe_table(lathes, std::vector<std::int32_t>(kPrims, 0));
}

template <class V>
void BM_lathe(benchmark::State& state) {
    const RaySoA rays = coherent_rays();
    const LatheSoA s = bench_lathes();
    run_rays<V>(state, rays, [&](const RayPacket<V>& r, HitPacket<V>& h) {
        for (std::size_t p = 0; p < kPrims; ++p) LatheKind::intersect(s, p, kind_id<LatheKind>, r, h);
    });
}

// 16 triangles: a 4 x 2 grid of quads over [-4, 4] x [-2, 2] at z from 1 to 3 (jittered).
TriangleSoA bench_triangles() {
    TriangleSoA t;
    t.resize(kPrims);
    Rng rng{9};
    std::array<Vec3<float>, 15> g;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 5; ++i)
            g[static_cast<std::size_t>(j * 5 + i)] = {-4.0f + 2.0f * static_cast<float>(i), -2.0f + 2.0f * static_cast<float>(j),
                                                      rng.uniform(1.0f, 3.0f)};
    std::size_t k = 0;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i) {
            const auto at = [&](int x, int y) { return g[static_cast<std::size_t>(y * 5 + x)]; };
            t.set(k++, at(i, j), at(i + 1, j), at(i + 1, j + 1), 0);
            t.set(k++, at(i, j), at(i + 1, j + 1), at(i, j + 1), 0);
        }
    return t;
}

template <class V>
void BM_triangle_watertight(benchmark::State& state) {
    const RaySoA rays = coherent_rays();
    const TriangleSoA t = bench_triangles();
    run_rays<V>(state, rays, [&](const RayPacket<V>& r, HitPacket<V>& h) {
        const TrianglePrecalc<V> pre = triangle_precalc(r);
        for (std::size_t p = 0; p < kPrims; ++p)
            intersect_triangle(pre, r, TriangleKind::vertex<V>(t, p, 0), TriangleKind::vertex<V>(t, p, 1),
                               TriangleKind::vertex<V>(t, p, 2), simd::index_of<V>(static_cast<std::int32_t>(p)),
                               kind_id<TriangleKind>, h);
    });
}

template <class V>
void BM_triangle_mt(benchmark::State& state) {
    const RaySoA rays = coherent_rays();
    const TriangleSoA t = bench_triangles();
    run_rays<V>(state, rays, [&](const RayPacket<V>& r, HitPacket<V>& h) {
        for (std::size_t p = 0; p < kPrims; ++p)
            intersect_triangle_mt(r, TriangleKind::vertex<V>(t, p, 0), TriangleKind::vertex<V>(t, p, 1),
                                  TriangleKind::vertex<V>(t, p, 2), simd::index_of<V>(static_cast<std::int32_t>(p)),
                                  kind_id<TriangleKind>, h);
    });
}

// ---- shading ----------------------------------------------------------------------------------

struct ShadingData {
    AlignedVector<float> px, py, pz, nx, ny, nz, vx, vy, vz;
    std::vector<std::int32_t, AlignedAllocator<std::int32_t>> material;
    MaterialSoA materials;
};

// Hit points on a sphere seen from (0, 0, -10), with normals, view directions and materials.
ShadingData shading_data(std::size_t materials) {
    ShadingData d;
    for (auto* c : {&d.px, &d.py, &d.pz, &d.nx, &d.ny, &d.nz, &d.vx, &d.vy, &d.vz}) c->assign(kRays, 0.0f);
    d.material.assign(kRays, 0);
    Rng rng{11};
    for (std::size_t i = 0; i < kRays; ++i) {
        const float u = rng.uniform(-0.9f, 0.9f), v = rng.uniform(-0.4f, 0.4f);
        const Vec3<float> n = normalize(Vec3<float>{u, v, -1.0f});
        const Vec3<float> p = n * 2.0f;
        const Vec3<float> view = normalize(Vec3<float>{0.0f, 0.0f, -10.0f} - p);
        d.px[i] = p.x, d.py[i] = p.y, d.pz[i] = p.z;
        d.nx[i] = n.x, d.ny[i] = n.y, d.nz[i] = n.z;
        d.vx[i] = view.x, d.vy[i] = view.y, d.vz[i] = view.z;
        d.material[i] = static_cast<std::int32_t>(i * 7 % materials);
    }
    d.materials.resize(materials);
    for (std::size_t m = 0; m < materials; ++m) {
        d.materials.color_r[m] = rng.uniform(0, 1), d.materials.color_g[m] = rng.uniform(0, 1);
        d.materials.color_b[m] = rng.uniform(0, 1);
        d.materials.specular_r[m] = d.materials.specular_g[m] = d.materials.specular_b[m] = 1.0f;
        d.materials.ka[m] = 0.1f, d.materials.kd[m] = 0.6f, d.materials.ks[m] = 0.3f;
        d.materials.shininess[m] = rng.uniform(5.0f, 80.0f);
    }
    return d;
}

template <class V>
simd::index_t<V> load_material_index(const std::vector<std::int32_t, AlignedAllocator<std::int32_t>>& c, std::size_t i) {
    return simd::load_index<V>(&c[i]);
}

template <class V>
void BM_phong_one_light(benchmark::State& state) {
    const ShadingData d = shading_data(static_cast<std::size_t>(state.range(0)));
    Light light;
    light.type = LightType::point;
    light.position = {-5.0f, 8.0f, -10.0f};
    light.color = {0.9f, 0.9f, 0.8f};
    const Vec3<float> ambient{0.2f, 0.2f, 0.2f};
    AlignedVector<float> out_r(kRays), out_g(kRays), out_b(kRays);
    using simd::load;
    for (auto _ : state) {
        for (std::size_t i = 0; i < kRays; i += simd::width_v<V>) {
            const MaterialPacket<V> m = gather_material<V>(d.materials, load_material_index<V>(d.material, i));
            const Vec3<V> p{load<V>(&d.px[i]), load<V>(&d.py[i]), load<V>(&d.pz[i])};
            const Vec3<V> n{load<V>(&d.nx[i]), load<V>(&d.ny[i]), load<V>(&d.nz[i])};
            const Vec3<V> view{load<V>(&d.vx[i]), load<V>(&d.vy[i]), load<V>(&d.vz[i])};
            const LightSample<V> s = sample_light(light, p);
            const Vec3<V> c = phong_ambient(ambient, m) + mul(s.radiance, phong_light(n, s.dir, view, m));
            simd::store<V>(&out_r[i], c.x);
            simd::store<V>(&out_g[i], c.y);
            simd::store<V>(&out_b[i], c.z);
        }
        benchmark::DoNotOptimize(out_r.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kRays));
}

template <class V>
void BM_power(benchmark::State& state) {
    AlignedVector<float> x(kRays), q(kRays), out(kRays);
    Rng rng{13};
    for (std::size_t i = 0; i < kRays; ++i) x[i] = rng.uniform(0.0f, 1.0f), q[i] = rng.uniform(1.0f, 100.0f);
    for (auto _ : state) {
        for (std::size_t i = 0; i < kRays; i += simd::width_v<V>)
            simd::store<V>(&out[i], power(simd::load<V>(&x[i]), simd::load<V>(&q[i])));
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kRays));
}

}  // namespace

BENCHMARK_TEMPLATE(BM_sphere, float);
BENCHMARK_TEMPLATE(BM_sphere, lanecast::simd::floatv);
BENCHMARK_TEMPLATE(BM_plane, float);
BENCHMARK_TEMPLATE(BM_plane, lanecast::simd::floatv);
BENCHMARK_TEMPLATE(BM_polygon, float);
BENCHMARK_TEMPLATE(BM_polygon, lanecast::simd::floatv);
BENCHMARK_TEMPLATE(BM_prism, float);
BENCHMARK_TEMPLATE(BM_prism, lanecast::simd::floatv);
BENCHMARK_TEMPLATE(BM_lathe, float);
BENCHMARK_TEMPLATE(BM_lathe, lanecast::simd::floatv);
BENCHMARK_TEMPLATE(BM_triangle_watertight, float);
BENCHMARK_TEMPLATE(BM_triangle_watertight, lanecast::simd::floatv);
BENCHMARK_TEMPLATE(BM_triangle_mt, float);
BENCHMARK_TEMPLATE(BM_triangle_mt, lanecast::simd::floatv);
BENCHMARK_TEMPLATE(BM_phong_one_light, float)->Arg(16)->Arg(256);
BENCHMARK_TEMPLATE(BM_phong_one_light, lanecast::simd::floatv)->Arg(16)->Arg(256);
BENCHMARK_TEMPLATE(BM_power, float);
BENCHMARK_TEMPLATE(BM_power, lanecast::simd::floatv);

BENCHMARK_MAIN();
