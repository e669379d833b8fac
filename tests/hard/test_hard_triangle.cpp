// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_triangle.cpp — ray/triangle hard cases (docs/testing.md, T-T1, T-T2, T-T3):
// a closed mesh near and far from the origin, rays aimed exactly at shared vertices and edges,
// zero-area and needle triangles. Each runs with Möller-Trumbore (triangle=moller_trumbore), which
// must show the leak or the phantom hit, and with the default watertight kernel, which must not.
// All triangles of the mesh are tested against 8-wide ray packets (brute force: no BVH in the
// way, so a leak is the kernel's).
#include "src/geometry/triangle.hpp"
#include "tests/hard/hard_common.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace lanecast;
using namespace lanecast::hard;

namespace {

struct Tri {
    Vec3<float> a, b, c;
};

// A closed UV sphere (poles fanned), vertices computed once in double and rounded to float, so
// neighbouring triangles share bit-identical vertices.
std::vector<Tri> uv_sphere(const Vec3<double>& c, double r, int segments, int rings) {
    const auto vertex = [&](int i, int j) {
        const double th = M_PI * i / rings, ph = 2.0 * M_PI * (j % segments) / segments;
        return Vec3<float>{static_cast<float>(c.x + r * std::sin(th) * std::cos(ph)), static_cast<float>(c.y + r * std::cos(th)),
                           static_cast<float>(c.z + r * std::sin(th) * std::sin(ph))};
    };
    std::vector<Tri> t;
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const Vec3<float> p00 = vertex(i, j), p01 = vertex(i, j + 1), p10 = vertex(i + 1, j), p11 = vertex(i + 1, j + 1);
            if (i > 0) t.push_back({p00, p10, p01});
            if (i < rings - 1) t.push_back({p01, p10, p11});
        }
    return t;
}

enum class Aim { random_direction, vertex, edge };

// Rays from random points inside the mesh's sphere (|offset| < r/2 per axis); returns how many hit
// no triangle at all (leaks).
template <class P>
int leaks(const std::vector<Tri>& tris, const Vec3<double>& c, double r, int n, std::uint64_t seed, Aim aim) {
    test::Rng rng(seed);
    RayColumns rays;
    for (int k = 0; k < n; ++k) {
        const Vec3<float> o{static_cast<float>(c.x + rng.uniform(-0.5f, 0.5f) * r),
                            static_cast<float>(c.y + rng.uniform(-0.5f, 0.5f) * r),
                            static_cast<float>(c.z + rng.uniform(-0.5f, 0.5f) * r)};
        Vec3<float> d = rng.unit_vector();
        if (aim != Aim::random_direction) {
            const Tri& t = tris[rng.below(static_cast<std::uint32_t>(tris.size()))];
            // A vertex, or a point of an edge computed in double and rounded to float.
            const double w = aim == Aim::vertex ? 0.0 : rng.uniform();
            const Vec3<float> target{static_cast<float>(t.a.x + w * (double(t.b.x) - t.a.x)),
                                     static_cast<float>(t.a.y + w * (double(t.b.y) - t.a.y)),
                                     static_cast<float>(t.a.z + w * (double(t.b.z) - t.a.z))};
            d = target - o;
        }
        rays.push(o, d);
    }
    rays.pad();
    int missed = 0;
    for (std::size_t i = 0; i < rays.size(); i += kW) {
        const RayPacket<V> ray = rays.packet(i);
        HitPacket<V> hit = no_hit(ray);
        const TrianglePrecalc<V> pre = triangle_precalc(ray);
        for (std::size_t k = 0; k < tris.size(); ++k) {
            const Tri& t = tris[k];
            intersect_triangle<V, P>(pre, ray, Vec3<V>(V(t.a.x), V(t.a.y), V(t.a.z)), Vec3<V>(V(t.b.x), V(t.b.y), V(t.b.z)),
                                     Vec3<V>(V(t.c.x), V(t.c.y), V(t.c.z)), simd::index_of<V>(static_cast<int>(k)), 2, hit);
        }
        const unsigned miss = simd::bits(!hit_lanes(hit));
        for (std::size_t l = 0; l < kW && i + l < static_cast<std::size_t>(n); ++l) missed += (miss >> l) & 1u;
    }
    return missed;
}

}  // namespace

TEST_CASE("intersect_triangle: rays aimed exactly at shared vertices and edges of a closed mesh never slip through") {
    const Vec3<double> c{0.25, -0.5, 0.75};
    const std::vector<Tri> mesh = uv_sphere(c, 2.0, 50, 25);
    const std::uint64_t seed = 0x77e;
    INFO("seed ", seed, ", triangles ", mesh.size());
    const int n = 20000;
    const int mt_vertex = leaks<MollerTrumbore>(mesh, c, 2.0, n, seed, Aim::vertex);
    const int mt_edge = leaks<MollerTrumbore>(mesh, c, 2.0, n, seed + 1, Aim::edge);
    const int wt_vertex = leaks<DefaultAccuracy>(mesh, c, 2.0, n, seed, Aim::vertex);
    const int wt_edge = leaks<DefaultAccuracy>(mesh, c, 2.0, n, seed + 1, Aim::edge);
    INFO("leaks of ", n, ": Moller-Trumbore vertex ", mt_vertex, ", edge ", mt_edge, "; watertight vertex ", wt_vertex,
         ", edge ", wt_edge);
    CHECK(mt_vertex > n / 100);  // MT really leaks: each triangle rounds the shared edge its own way
    CHECK(mt_edge > n / 100);
    CHECK(wt_vertex == 0);
    CHECK(wt_edge == 0);
}

TEST_CASE("intersect_triangle: a closed mesh far from the origin is watertight (Embree's WatertightTest position)") {
    // ulp(|c|) ~ 0.0156 at (148376, 1234, -223423): the radius-2 sphere spans ~250 ulps.
    const Vec3<double> c{148376.0, 1234.0, -223423.0};
    const std::vector<Tri> mesh = uv_sphere(c, 2.0, 50, 25);
    const std::uint64_t seed = 0xfa7;
    INFO("seed ", seed, ", triangles ", mesh.size());
    const int n_random = 40000, n_vertex = 40000;
    const int mt_random = leaks<MollerTrumbore>(mesh, c, 2.0, n_random, seed, Aim::random_direction);
    const int mt_vertex = leaks<MollerTrumbore>(mesh, c, 2.0, n_vertex, seed + 1, Aim::vertex);
    const int wt_random = leaks<DefaultAccuracy>(mesh, c, 2.0, n_random, seed, Aim::random_direction);
    const int wt_vertex = leaks<DefaultAccuracy>(mesh, c, 2.0, n_vertex, seed + 1, Aim::vertex);
    INFO("leaks: Moller-Trumbore random ", mt_random, " / ", n_random, ", vertex-aimed ", mt_vertex, " / ", n_vertex,
         "; watertight random ", wt_random, ", vertex-aimed ", wt_vertex);
    CHECK(mt_vertex > 0);  // measured 6 with this seed; Embree's threshold is 2e-5 of the rays
    CHECK(wt_random == 0);
    CHECK(wt_vertex == 0);
}

namespace {

template <class P>
bool hits_triangle(const Vec3<float>& o, const Vec3<float>& d, const Tri& t, HitPacket<float>& h) {
    const RayPacket<float> r{o, d, 0.0f, test::kInf};
    h = no_hit(r);
    intersect_triangle<float, P>(triangle_precalc(r), r, t.a, t.b, t.c, 0, 2, h);
    return hit_lanes(h);
}

}  // namespace

TEST_CASE("intersect_triangle: zero-area triangles never hit, needle triangles hit where the oracle says") {
    const std::uint64_t seed = 0x2e0;
    INFO("seed ", seed);
    test::Rng rng(seed);
    int mt_phantoms = 0, wt_phantoms = 0, mt_nan_normal = 0, tested = 0;
    for (int k = 0; k < 20000; ++k) {
        // Exactly zero area in float: a repeated vertex, or three equal vertices.
        const Vec3<float> a = rng.in_box(10.0f), b = rng.in_box(10.0f);
        const Tri t = (k % 4 == 0) ? Tri{a, a, a} : Tri{a, b, b};
        const Vec3<float> o = rng.in_box(30.0f);
        const float w = rng.uniform();
        const Vec3<float> target{a.x + w * (b.x - a.x), a.y + w * (b.y - a.y), a.z + w * (b.z - a.z)};
        HitPacket<float> h;
        ++tested;
        if (hits_triangle<MollerTrumbore>(o, target - o, t, h)) {
            ++mt_phantoms;
            const Vec3<float> n = triangle_normal(t.a, t.b, t.c);
            mt_nan_normal += !(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
        }
        wt_phantoms += hits_triangle<DefaultAccuracy>(o, target - o, t, h);
    }
    INFO("zero-area triangles ", tested, ": Moller-Trumbore hits ", mt_phantoms, " (", mt_nan_normal,
         " with a NaN normal), watertight hits ", wt_phantoms);
    CHECK(mt_phantoms > tested / 100);  // MT's det is rounded, not exactly 0: phantom hits
    CHECK(mt_nan_normal == mt_phantoms);
    CHECK(wt_phantoms == 0);

    // Needles of aspect 1e6 (length 1, width 1e-6) at random positions: rays through interior
    // points (half-way across, in double) must hit, rays 2 widths off the
    // long edge must miss; the watertight kernel agrees with that on every ray.
    int needle_rays = 0, wt_wrong = 0;
    for (int k = 0; k < 4000; ++k) {
        const Vec3<float> base = rng.in_box(0.01f);
        const Vec3<float> along = rng.unit_vector();
        Vec3<float> across = normalize(cross(along, rng.unit_vector()));
        const Tri t{base, base + along, base + across * 1e-6f};
        const bool inside = (k % 2) == 0;
        const double s = 0.05 + 0.4 * rng.uniform();        // along the needle, away from the tip
        const double q = inside ? 0.5 * (1.0 - s) : -2.0;   // across, in widths
        const Vec3<double> p{t.a.x + s * (double(t.b.x) - t.a.x) + q * (double(t.c.x) - t.a.x),
                             t.a.y + s * (double(t.b.y) - t.a.y) + q * (double(t.c.y) - t.a.y),
                             t.a.z + s * (double(t.b.z) - t.a.z) + q * (double(t.c.z) - t.a.z)};
        const Vec3<float> n = normalize(cross(along, across));
        const Vec3<float> o{static_cast<float>(p.x + n.x), static_cast<float>(p.y + n.y), static_cast<float>(p.z + n.z)};
        const Vec3<float> target{static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
        HitPacket<float> h;
        ++needle_rays;
        wt_wrong += hits_triangle<DefaultAccuracy>(o, target - o, t, h) != inside;
        CHECK(!(h.t != h.t));  // never NaN
    }
    INFO("needle rays ", needle_rays, ", watertight wrong ", wt_wrong);
    CHECK(wt_wrong == 0);
}
