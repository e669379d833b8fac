// bench/bench_quadric.cpp — the bench_shapes program: quadric and torus kernels, scalar float vs
// 8-wide SIMD, and each quartic solver. items/s = ray-primitive tests per second, so
// 1e9 / (items/s) is the ns per test to compare with POV-Ray's micro-benchmarks
// (reference/POVRAY.md §4: quadric ~19 ns, torus ~84 ns per ray-object pair, one thread).
//
// Set-up mirrors POV-Ray's: a camera-like bundle of rays aimed into the object's bounding box so
// that roughly half of them hit (POV: ellipsoid 55%, torus 45%), K copies of the object, every ray
// against every copy (no BVH), closest-hit bookkeeping included.
#include "src/geometry/quadric.hpp"
#include "src/geometry/torus.hpp"

#include <benchmark/benchmark.h>

#include <random>

using namespace lanecast;

namespace {

constexpr std::size_t kRays = 4096;
constexpr std::size_t kCopies = 16;

RaySoA aimed_rays(const Vec3<float>& eye, const Vec3<float>& lo, const Vec3<float>& hi, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0, 1);
    RaySoA r;
    r.resize(kRays);
    for (std::size_t i = 0; i < kRays; ++i) {
        const Vec3<float> target{lo.x + (hi.x - lo.x) * u(rng), lo.y + (hi.y - lo.y) * u(rng),
                                 lo.z + (hi.z - lo.z) * u(rng)};
        r.set(i, eye, normalize(target - eye), 0.0f, 1e30f);
    }
    return r;
}

// Runs Kind over kCopies entries of `table` for every ray, scalar (V = float) or 8 rays at a time.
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

// Ellipsoid (a closed quadric, as POV-Ray's quadric_ellipsoid micro-benchmark).
template <class V>
void BM_QuadricEllipsoid(benchmark::State& state) {
    ClosedQuadricSoA table;
    table.resize(kCopies);
    for (std::size_t k = 0; k < kCopies; ++k)
        store_closed_quadric(table, k, make_quadric(QuadricShape::ellipsoid, {1.0, 0.8, 0.9}, {}, Affine3::identity()), 0);
    const RaySoA rays = aimed_rays({0, 0, -5}, {-1.1f, -1.1f, 0}, {1.1f, 1.1f, 0}, 1);
    run_rays<V>(state, rays, [&](std::size_t k, const RayPacket<V>& ray, HitPacket<V>& hit) {
        ClosedQuadricKind::intersect(table, k, 4, ray, hit);
    });
}

// A clipped quadric: a cylinder cut to a box (the clip test on both roots).
template <class V>
void BM_QuadricClipped(benchmark::State& state) {
    ClippedQuadricSoA table;
    table.resize(kCopies);
    for (std::size_t k = 0; k < kCopies; ++k)
        store_clipped_quadric(table, k,
                              make_quadric(QuadricShape::cylinder, {1.0, 1.0, 1.0}, {}, Affine3::rotate({1, 0, 0}, 20),
                                           {true, {-1, -1, -1}, {1, 1, 1}}),
                              0);
    const RaySoA rays = aimed_rays({0, 0, -5}, {-1.2f, -1.2f, 0}, {1.2f, 1.2f, 0}, 4);
    run_rays<V>(state, rays, [&](std::size_t k, const RayPacket<V>& ray, HitPacket<V>& hit) {
        ClippedQuadricKind::intersect(table, k, 5, ray, hit);
    });
}

// An unclipped general quadric (a rotated hyperboloid of one sheet: all ten coefficients live).
template <class V>
void BM_QuadricGeneral(benchmark::State& state) {
    QuadricSoA table;
    table.resize(kCopies);
    const Affine3 m = then(Affine3::rotate({1, 1, 0}, 30), Affine3::translate({0.1, 0.2, 0.3}));
    for (std::size_t k = 0; k < kCopies; ++k)
        store_quadric(table, k, make_quadric(QuadricShape::hyperboloid, {0.5, 0.7, 0.6}, {}, m), 0);
    const RaySoA rays = aimed_rays({0, 0, -5}, {-1.5f, -1.5f, 0}, {1.5f, 1.5f, 0}, 2);
    run_rays<V>(state, rays, [&](std::size_t k, const RayPacket<V>& ray, HitPacket<V>& hit) {
        QuadricKind::intersect(table, k, 3, ray, hit);
    });
}

// Torus R = 1, r = 0.25 seen from above at an angle, rays aimed into its bounding box.
template <class V, QuarticSolver Solver>
void BM_Torus(benchmark::State& state) {
    TorusSoA table;
    table.resize(kCopies);
    for (std::size_t k = 0; k < kCopies; ++k) store_torus(table, k, make_torus(1.0, 0.25, Affine3::identity()), 0);
    const RaySoA rays = aimed_rays({0, 3, -4}, {-1.25f, -0.25f, -1.25f}, {1.25f, 0.25f, 1.25f}, 3);
    run_rays<V>(state, rays, [&](std::size_t k, const RayPacket<V>& ray, HitPacket<V>& hit) {
        intersect_torus<Solver>(ray, torus_frame_at<V>(table, k), simd::index_of<V>(static_cast<std::int32_t>(k)), 5,
                                hit);
    });
}

}  // namespace

BENCHMARK_TEMPLATE(BM_QuadricEllipsoid, float);
BENCHMARK_TEMPLATE(BM_QuadricEllipsoid, simd::floatv);
BENCHMARK_TEMPLATE(BM_QuadricClipped, float);
BENCHMARK_TEMPLATE(BM_QuadricClipped, simd::floatv);
BENCHMARK_TEMPLATE(BM_QuadricGeneral, float);
BENCHMARK_TEMPLATE(BM_QuadricGeneral, simd::floatv);
BENCHMARK_TEMPLATE2(BM_Torus, float, QuarticSolver::isolate);
BENCHMARK_TEMPLATE2(BM_Torus, simd::floatv, QuarticSolver::isolate);
BENCHMARK_TEMPLATE2(BM_Torus, float, QuarticSolver::ferrari);
BENCHMARK_TEMPLATE2(BM_Torus, simd::floatv, QuarticSolver::ferrari);

BENCHMARK_MAIN();
