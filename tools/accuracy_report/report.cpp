// SPDX-License-Identifier: Apache-2.0
// tools/accuracy_report/report.cpp — the measurements behind `lanecast accuracy -o DIR` (report.hpp).
//
// Method. Each ray set is a seeded list of (ray, primitive) pairs; every variant runs on exactly the
// same float inputs. The oracle evaluates the same pairs in long double (64-bit significand: the
// products of float inputs are exact, the rest carries ~2^-64 relative error), so "error" means the
// kernel's own rounding, not the inputs'. Hit/miss disagreements are counted only outside a
// silhouette band, the region where the answer is decided by less than the kernel's derived
// error bound and either answer is acceptable (the "exempt band"):
//   spheres    |rho / r - 1| <= 64 u (1 + |o - c| / r)   (rho: oracle distance of the line from c;
//              the stable kernels' discriminant error is ~6 u |o - c| / r)
//   triangles  |min barycentric| <= 256 u (1 + |o - v0| / size) / |cos|   (cos: ray vs the plane's
//              normal; a grazing ray's crossing point moves by its t error / |cos|)
// Timing: one thread, 8-wide floatv (4-wide doublev, or one lane for the scalar rows), the kernel
// plus its closest-hit acceptance (t >= t_min, the nearer valid root) summed into a sink so the
// compiler keeps it; best of R repeats over the whole set, divided by the number of pairs.
#include "tools/accuracy_report/report.hpp"

#include "src/geometry/accuracy.hpp"
#include "src/geometry/quadric.hpp"
#include "src/geometry/sphere.hpp"
#include "src/geometry/torus.hpp"
#include "src/geometry/triangle.hpp"
#include "src/render/render_image.hpp"
#include "src/scene/acceleration.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "tests/rng.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace lanecast {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kU = 0x1p-24;
using LD = long double;

// The tests' generator (tests/rng.hpp: SplitMix64, a pure function of the seed) read at double
// precision: 53 random bits per uniform.
struct Rng {
    test::Rng bits;
    explicit Rng(std::uint64_t seed) : bits(seed) {}
    std::uint64_t next() { return bits.next(); }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    Vec3<double> unit() {
        for (;;) {
            const Vec3<double> v{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
            const double l2 = dot(v, v);
            if (l2 > 1e-4 && l2 <= 1) return v * (1.0 / std::sqrt(l2));
        }
    }
};

Vec3<double> unit_d(const Vec3<double>& v) { return v * (1.0 / std::sqrt(dot(v, v))); }
Vec3<double> perpendicular(const Vec3<double>& axis, Rng& rng) { return unit_d(cross(axis, rng.unit())); }

template <class T>
struct Column3 {
    std::vector<T> x, y, z;
    void push(const Vec3<double>& v) {
        x.push_back(static_cast<T>(static_cast<float>(v.x)));
        y.push_back(static_cast<T>(static_cast<float>(v.y)));
        z.push_back(static_cast<T>(static_cast<float>(v.z)));
    }
    template <class V>
    Vec3<V> load(std::size_t i) const noexcept {
        return {simd::load_unaligned<V>(&x[i]), simd::load_unaligned<V>(&y[i]), simd::load_unaligned<V>(&z[i])};
    }
    Vec3<LD> at(std::size_t i) const noexcept { return {LD(x[i]), LD(y[i]), LD(z[i])}; }
};

// Every value is rounded to float once; the double columns hold the same values widened.
template <class T>
struct SphereCols {
    Column3<T> o, d, c;
    std::vector<T> r;
};
struct SphereSet {
    std::string name;
    SphereCols<float> f;
    SphereCols<double> d;
    std::size_t n = 0;
    void push(const Vec3<double>& o, const Vec3<double>& dir, const Vec3<double>& c, double r) {
        f.o.push(o), f.d.push(dir), f.c.push(c), f.r.push_back(static_cast<float>(r));
        d.o.push(o), d.d.push(dir), d.c.push(c), d.r.push_back(static_cast<double>(static_cast<float>(r)));
        ++n;
    }
};

template <class T>
struct TriangleCols {
    Column3<T> o, d, a, b, c;
};
struct TriangleSet {
    std::string name;
    TriangleCols<float> f;
    TriangleCols<double> d;
    std::size_t n = 0;
    void push(const Vec3<double>& o, const Vec3<double>& dir, const Vec3<double>& a, const Vec3<double>& b,
              const Vec3<double>& c) {
        f.o.push(o), f.d.push(dir), f.a.push(a), f.b.push(b), f.c.push(c);
        d.o.push(o), d.d.push(dir), d.a.push(a), d.b.push(b), d.c.push(c);
        ++n;
    }
};

template <class T>
const SphereCols<T>& cols_of(const SphereSet& s) {
    if constexpr (std::is_same_v<T, float>) return s.f; else return s.d;
}
template <class T>
const TriangleCols<T>& cols_of(const TriangleSet& s) {
    if constexpr (std::is_same_v<T, float>) return s.f; else return s.d;
}

// ---- ray sets ---------------------------------------------------------------------------------

// The direction of a ray from `o` whose line passes at distance `rho` from `c` (in double, then
// rounded): at angle asin(rho / |c - o|) from the direction towards c.
Vec3<double> aim_offset(const Vec3<double>& o, const Vec3<double>& c, double rho, Rng& rng) {
    const Vec3<double> to_c = c - o;
    const double dist = std::sqrt(dot(to_c, to_c));
    const double s = std::min(1.0, rho / dist), co = std::sqrt(1.0 - s * s);
    return unit_d(to_c) * co + perpendicular(to_c, rng) * s;
}

std::vector<SphereSet> sphere_sets(std::size_t n) {
    std::vector<SphereSet> sets(5);
    Rng rng(0x5e7);
    sets[0].name = "uniform";
    sets[1].name = "grazing";
    sets[2].name = "far";
    sets[3].name = "large-scale";
    sets[4].name = "near-surface";
    for (std::size_t i = 0; i < n; ++i) {
        {  // uniform: r in [0.5, 2], origin 3..20 r away, aimed within 1.5 r of the centre
            const double r = rng.uniform(0.5, 2.0);
            const Vec3<double> c{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
            const Vec3<double> o = c + rng.unit() * (r * rng.uniform(3, 20));
            sets[0].push(o, aim_offset(o, c, r * 1.5 * std::sqrt(rng.uniform()), rng), c, r);
        }
        {  // grazing: aimed at rho = r (1 +- delta), delta = 10^U[-7, -1]
            const double r = rng.uniform(0.5, 2.0);
            const Vec3<double> c{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
            const Vec3<double> o = c + rng.unit() * (r * rng.uniform(3, 20));
            const double delta = std::pow(10.0, rng.uniform(-7, -1)) * (rng.uniform() < 0.5 ? -1 : 1);
            sets[1].push(o, aim_offset(o, c, r * (1 + delta), rng), c, r);
        }
        {  // far: distance / radius = 10^U[2, 4]
            const double r = rng.uniform(0.5, 2.0);
            const Vec3<double> c{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
            const Vec3<double> o = c + rng.unit() * (r * std::pow(10.0, rng.uniform(2, 4)));
            sets[2].push(o, aim_offset(o, c, r * 1.5 * std::sqrt(rng.uniform()), rng), c, r);
        }
        {  // large-scale: the uniform configuration 10^U[4, 5] from the origin, r in [1, 100]
            const double r = std::pow(10.0, rng.uniform(0, 2));
            const Vec3<double> c = rng.unit() * std::pow(10.0, rng.uniform(4, 5));
            const Vec3<double> o = c + rng.unit() * (r * rng.uniform(3, 20));
            sets[3].push(o, aim_offset(o, c, r * 1.5 * std::sqrt(rng.uniform()), rng), c, r);
        }
        {  // near-surface: R = 10^U[3, 6], origin h = R 10^U[-6, -3] above, cos(tilt) in [0.05, 1]
            const double r = std::pow(10.0, rng.uniform(3, 6));
            const Vec3<double> up = rng.unit();
            const Vec3<double> o = up * (r * (1 + std::pow(10.0, rng.uniform(-6, -3))));
            const double ct = rng.uniform(0.05, 1.0), st = std::sqrt(1 - ct * ct);
            const Vec3<double> dir = up * (-ct) + perpendicular(up, rng) * st;
            sets[4].push(o, dir, {0, 0, 0}, r);
        }
    }
    return sets;
}

std::vector<TriangleSet> triangle_sets(std::size_t n) {
    std::vector<TriangleSet> sets(5);
    Rng rng(0x7e1);
    sets[0].name = "uniform";
    sets[1].name = "grazing";
    sets[2].name = "far";
    sets[3].name = "large-scale";
    sets[4].name = "edge";
    const auto triangle = [&](const Vec3<double>& center, double size, Vec3<double>& a, Vec3<double>& b, Vec3<double>& c) {
        a = center + rng.unit() * size;
        b = center + rng.unit() * size;
        c = center + rng.unit() * size;
    };
    // A point of the triangle's plane at barycentrics (1 - u - v, u, v).
    const auto at = [](const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c, double u, double v) {
        return a + (b - a) * u + (c - a) * v;
    };
    for (std::size_t i = 0; i < n; ++i) {
        Vec3<double> a, b, c;
        {  // uniform: size ~1 triangles, origins 3..20 away, aims at barycentrics in [-0.25, 1.25]
            triangle({rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)}, 1.0, a, b, c);
            const Vec3<double> p = at(a, b, c, rng.uniform(-0.25, 1.0), rng.uniform(-0.25, 1.0));
            const Vec3<double> o = p + rng.unit() * rng.uniform(3, 20);
            sets[0].push(o, unit_d(p - o), a, b, c);
        }
        {  // grazing: the ray within 10^U[-6, -1] rad of the triangle's plane
            triangle({0, 0, 0}, 1.0, a, b, c);
            const Vec3<double> p = at(a, b, c, rng.uniform(0, 0.5), rng.uniform(0, 0.5));
            const Vec3<double> nrm = unit_d(cross(b - a, c - a));
            const Vec3<double> in_plane = perpendicular(nrm, rng);
            const double angle = std::pow(10.0, rng.uniform(-6, -1));
            const Vec3<double> dir = unit_d(in_plane * std::cos(angle) + nrm * std::sin(angle));
            sets[1].push(p - dir * rng.uniform(3, 20), dir, a, b, c);
        }
        {  // far: 10^U[2, 4] sizes away
            triangle({rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)}, 1.0, a, b, c);
            const Vec3<double> p = at(a, b, c, rng.uniform(-0.25, 1.0), rng.uniform(-0.25, 1.0));
            const Vec3<double> o = p + rng.unit() * std::pow(10.0, rng.uniform(2, 4));
            sets[2].push(o, unit_d(p - o), a, b, c);
        }
        {  // large-scale: size-1 triangles 10^U[4, 5] from the origin
            triangle(rng.unit() * std::pow(10.0, rng.uniform(4, 5)), 1.0, a, b, c);
            const Vec3<double> p = at(a, b, c, rng.uniform(-0.25, 1.0), rng.uniform(-0.25, 1.0));
            const Vec3<double> o = p + rng.unit() * rng.uniform(3, 20);
            sets[3].push(o, unit_d(p - o), a, b, c);
        }
        {  // edge: aimed within 10^U[-7, -2] (barycentric) of an edge, either side
            triangle({rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)}, 1.0, a, b, c);
            const double w = rng.uniform(0.05, 0.95);
            const double e = std::pow(10.0, rng.uniform(-7, -2)) * (rng.uniform() < 0.5 ? -1 : 1);
            const Vec3<double> p = at(a, b, c, w, e);
            const Vec3<double> o = p + rng.unit() * rng.uniform(3, 20);
            sets[4].push(o, unit_d(p - o), a, b, c);
        }
    }
    for (auto& s : sets) {  // pad to a multiple of 8 lanes by repeating the last pair (not counted)
        while (s.f.o.x.size() % simd::kWidth != 0) {
            for (auto* col : {&s.f.o, &s.f.d, &s.f.a, &s.f.b, &s.f.c}) {
                col->x.push_back(col->x.back()), col->y.push_back(col->y.back()), col->z.push_back(col->z.back());
            }
            for (auto* col : {&s.d.o, &s.d.d, &s.d.a, &s.d.b, &s.d.c}) {
                col->x.push_back(col->x.back()), col->y.push_back(col->y.back()), col->z.push_back(col->z.back());
            }
        }
    }
    return sets;
}

void pad_spheres(std::vector<SphereSet>& sets) {
    for (auto& s : sets) {
        while (s.f.r.size() % simd::kWidth != 0) {
            for (auto* col : {&s.f.o, &s.f.d, &s.f.c}) {
                col->x.push_back(col->x.back()), col->y.push_back(col->y.back()), col->z.push_back(col->z.back());
            }
            for (auto* col : {&s.d.o, &s.d.d, &s.d.c}) {
                col->x.push_back(col->x.back()), col->y.push_back(col->y.back()), col->z.push_back(col->z.back());
            }
            s.f.r.push_back(s.f.r.back());
            s.d.r.push_back(s.d.r.back());
        }
    }
}

// ---- oracles ----------------------------------------------------------------------------------

struct Reference {
    std::vector<char> hit;
    std::vector<LD> t;
    std::vector<Vec3<LD>> normal;
    std::vector<char> in_band;
};

Reference sphere_reference(const SphereSet& s) {
    Reference ref;
    for (std::size_t i = 0; i < s.n; ++i) {
        const Vec3<LD> o = s.f.o.at(i), d = s.f.d.at(i), c = s.f.c.at(i);
        const LD r = s.f.r[i];
        const Vec3<LD> f = o - c;
        const LD a = dot(d, d), b = dot(f, d), cc = dot(f, f) - r * r;
        const Vec3<LD> perp = f - d * (b / a);
        const LD rho = std::sqrt(dot(perp, perp));
        const LD disc = b * b - a * cc;
        bool hit = false;
        LD t = 0;
        if (disc >= 0) {
            const LD q = -(b + std::copysign(std::sqrt(disc), b));
            const LD t0 = std::fmin(cc / q, q / a), t1 = std::fmax(cc / q, q / a);
            if (t0 >= 0) hit = true, t = t0;
            else if (t1 >= 0) hit = true, t = t1;
        }
        const LD dist = std::sqrt(dot(f, f));
        ref.in_band.push_back(std::fabs(rho / r - 1) <= 64 * kU * (1 + dist / r));
        ref.hit.push_back(hit);
        ref.t.push_back(t);
        const Vec3<LD> p = o + d * t - c;
        ref.normal.push_back(p * (1 / std::sqrt(dot(p, p))));
    }
    return ref;
}

Reference triangle_reference(const TriangleSet& s) {
    Reference ref;
    for (std::size_t i = 0; i < s.n; ++i) {
        const Vec3<LD> o = s.f.o.at(i), d = s.f.d.at(i), a = s.f.a.at(i), b = s.f.b.at(i), c = s.f.c.at(i);
        const Vec3<LD> e1 = b - a, e2 = c - a, tv = o - a;
        const Vec3<LD> pv = cross(d, e2), qv = cross(tv, e1);
        const LD det = dot(e1, pv);
        bool hit = false;
        LD t = 0, m = 0;
        if (det != 0) {
            const LD u = dot(tv, pv) / det, v = dot(d, qv) / det;
            t = dot(e2, qv) / det;
            m = std::fmin(std::fmin(u, v), 1 - u - v);
            hit = m >= 0 && t >= 0;
        }
        const LD size = std::fmax(std::sqrt(dot(e1, e1)), std::sqrt(dot(e2, e2)));
        const Vec3<LD> nrm = cross(e1, e2);
        const LD cosine = std::fabs(dot(nrm, d)) / std::sqrt(dot(nrm, nrm) * dot(d, d));
        ref.in_band.push_back(std::fabs(m) <= 256 * kU * (1 + std::sqrt(dot(tv, tv)) / size) / std::fmax(cosine, LD(1e-30)));
        ref.hit.push_back(hit);
        ref.t.push_back(t);
        const Vec3<LD> n = cross(e1, e2);
        ref.normal.push_back(n * (1 / std::sqrt(dot(n, n))));
    }
    return ref;
}

// ---- kernel runs ------------------------------------------------------------------------------

struct KernelResult {
    std::vector<char> hit;
    std::vector<double> t;
    std::vector<Vec3<double>> normal;
    double ns_per_test = 0;
};

template <class V>
using S = simd::scalar_t<V>;

// The closest-hit decision of the kernels' intersect_*: the nearer root >= t_min, else the farther.
template <class V, class P>
inline void sphere_lanes(const SphereCols<S<V>>& c, std::size_t i, simd::mask_t<V>& hit, V& t) noexcept {
    const RayPacket<V> ray{c.o.template load<V>(i), c.d.template load<V>(i), V(0), V(std::numeric_limits<S<V>>::infinity())};
    const SolidInterval<V> s = sphere_roots<V, P>(ray, c.c.template load<V>(i), simd::load_unaligned<V>(&c.r[i]));
    const simd::mask_t<V> near_ok = s.t_enter >= ray.t_min;
    t = simd::select(near_ok, s.t_enter, s.t_exit);
    hit = s.valid && (t >= ray.t_min);
}

template <class V, class P>
inline void triangle_lanes(const TriangleCols<S<V>>& c, std::size_t i, simd::mask_t<V>& hit, V& t) noexcept {
    const RayPacket<V> ray{c.o.template load<V>(i), c.d.template load<V>(i), V(0), V(std::numeric_limits<S<V>>::infinity())};
    const TrianglePrecalc<V> pre = triangle_precalc(ray);
    const TriangleCandidate<V> k =
        triangle_candidate<V, P>(pre, ray, c.a.template load<V>(i), c.b.template load<V>(i), c.c.template load<V>(i));
    t = k.t;
    hit = k.inside && (k.t >= ray.t_min);
}

template <class V, class Set, class Lanes>
KernelResult run_kernel(const Set& set, int repeats, Lanes lanes) {
    using T = S<V>;
    const auto& c = cols_of<T>(set);
    constexpr std::size_t w = simd::width_v<V>;
    const std::size_t n = set.n;
    KernelResult r;
    r.hit.resize(n);
    r.t.resize(n);
    for (std::size_t i = 0; i + w <= c.o.x.size() && i < n; i += w) {
        simd::mask_t<V> hit;
        V t;
        lanes(c, i, hit, t);
        for (std::size_t l = 0; l < w && i + l < n; ++l) {
            r.hit[i + l] = simd::get(hit, l);
            r.t[i + l] = static_cast<double>(simd::get(t, l));
        }
    }
    double best = std::numeric_limits<double>::infinity();
    volatile double sink = 0;
    for (int rep = 0; rep < repeats; ++rep) {
        V acc(0);
        const auto t0 = Clock::now();
        for (std::size_t i = 0; i + w <= c.o.x.size() && i < n; i += w) {
            simd::mask_t<V> hit;
            V t;
            lanes(c, i, hit, t);
            acc = acc + simd::select(hit, t, V(0));
        }
        const double sec = std::chrono::duration<double>(Clock::now() - t0).count();
        best = std::min(best, sec);
        sink = sink + static_cast<double>(simd::get(acc, 0));
    }
    (void)sink;
    r.ns_per_test = best * 1e9 / static_cast<double>(n);
    return r;
}

// ---- the closed-mesh set: watertightness ------------------------------------------------------
//
// A closed UV sphere (50 x 25, radius 2; vertices rounded to float once, so neighbours share them
// bit for bit) near the origin and at Embree's WatertightTest position (148376, 1234, -223423);
// rays from random interior points aimed exactly at a vertex or at a point of an edge (computed in
// double, rounded). The oracle answer is "hit" for every ray (the mesh is closed) at t = 1 (the
// direction is target - origin); a disagreement is a leak. Per-pair sets cannot see this: the
// decisive rays sit exactly on shared edges, inside any silhouette band.
struct MeshSet {
    std::vector<float> tri[9];               // a.xyz, b.xyz, c.xyz columns
    std::vector<double> tri_d[9];
    SphereCols<float> rays_f;                 // o, d used (c, r unused)
    SphereCols<double> rays_d;
    std::size_t rays = 0, triangles = 0;
};

MeshSet mesh_set(std::size_t rays_per_mesh) {
    MeshSet m;
    Rng rng(0x3e5);
    for (const Vec3<double> center : {Vec3<double>{0.25, -0.5, 0.75}, Vec3<double>{148376.0, 1234.0, -223423.0}}) {
        const int segments = 50, rings = 25;
        const double radius = 2.0;
        const auto vertex = [&](int i, int j) {
            const double th = M_PI * i / rings, ph = 2.0 * M_PI * (j % segments) / segments;
            return Vec3<double>{double(float(center.x + radius * std::sin(th) * std::cos(ph))),
                                double(float(center.y + radius * std::cos(th))),
                                double(float(center.z + radius * std::sin(th) * std::sin(ph)))};
        };
        std::vector<std::array<Vec3<double>, 3>> tris;
        for (int i = 0; i < rings; ++i)
            for (int j = 0; j < segments; ++j) {
                if (i > 0) tris.push_back({vertex(i, j), vertex(i + 1, j), vertex(i, j + 1)});
                if (i < rings - 1) tris.push_back({vertex(i, j + 1), vertex(i + 1, j), vertex(i + 1, j + 1)});
            }
        const std::size_t first = m.triangles;
        for (const auto& t : tris) {
            for (int k = 0; k < 3; ++k) {
                const double v[3] = {t[k].x, t[k].y, t[k].z};
                for (int a = 0; a < 3; ++a) m.tri[3 * k + a].push_back(float(v[a])), m.tri_d[3 * k + a].push_back(v[a]);
            }
        }
        m.triangles += tris.size();
        for (std::size_t r = 0; r < rays_per_mesh; ++r) {
            const Vec3<double> o{double(float(center.x + rng.uniform(-1, 1))), double(float(center.y + rng.uniform(-1, 1))),
                                 double(float(center.z + rng.uniform(-1, 1)))};
            const auto& t = tris[static_cast<std::size_t>(rng.uniform() * double(tris.size())) % tris.size()];
            const double w = (r % 2 == 0) ? 0.0 : rng.uniform();
            const Vec3<double> target{double(float(t[0].x + w * (t[1].x - t[0].x))), double(float(t[0].y + w * (t[1].y - t[0].y))),
                                      double(float(t[0].z + w * (t[1].z - t[0].z)))};
            const Vec3<double> dir = target - o;
            m.rays_f.o.push(o), m.rays_f.d.push(dir), m.rays_d.o.push(o), m.rays_d.d.push(dir);
            ++m.rays;
        }
        (void)first;
    }
    return m;
}

template <class V, class P>
KernelResult run_mesh(const MeshSet& m, int repeats) {
    using T = S<V>;
    constexpr std::size_t w = simd::width_v<V>;
    const auto& rays = [&]() -> const SphereCols<T>& {
        if constexpr (std::is_same_v<T, float>) return m.rays_f; else return m.rays_d;
    }();
    const auto tri = [&](int k) -> const std::vector<T>& {
        if constexpr (std::is_same_v<T, float>) return m.tri[k]; else return m.tri_d[k];
    };
    KernelResult r;
    r.hit.resize(m.rays);
    r.t.resize(m.rays);
    double best = std::numeric_limits<double>::infinity();
    for (int rep = 0; rep < repeats; ++rep) {
        const auto t0 = Clock::now();
        for (std::size_t i = 0; i + w <= m.rays; i += w) {
            const RayPacket<V> ray{rays.o.template load<V>(i), rays.d.template load<V>(i), V(0),
                                   V(std::numeric_limits<T>::infinity())};
            const TrianglePrecalc<V> pre = triangle_precalc(ray);
            V closest(std::numeric_limits<T>::infinity());
            for (std::size_t k = 0; k < m.triangles; ++k) {
                const Vec3<V> a(V(tri(0)[k]), V(tri(1)[k]), V(tri(2)[k])), b(V(tri(3)[k]), V(tri(4)[k]), V(tri(5)[k])),
                    c(V(tri(6)[k]), V(tri(7)[k]), V(tri(8)[k]));
                const TriangleCandidate<V> h = triangle_candidate<V, P>(pre, ray, a, b, c);
                closest = simd::select(h.inside && (h.t >= ray.t_min) && (h.t < closest), h.t, closest);
            }
            if (rep == 0)
                for (std::size_t l = 0; l < w; ++l) {
                    const double t = static_cast<double>(simd::get(closest, l));
                    r.hit[i + l] = std::isfinite(t);
                    r.t[i + l] = t;
                }
        }
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    }
    r.ns_per_test = best * 1e9 / (double(m.rays) * double(m.triangles));
    return r;
}

// ---- metrics ----------------------------------------------------------------------------------

struct Row {
    std::string kernel, variant, lanes, set;
    double ns_per_test = 0;
    std::size_t checked = 0, disagree = 0, band = 0;
    double median_rel_t = 0, max_rel_t = 0, max_normal_rad = 0;
    double rate() const { return checked ? double(disagree) / double(checked) : 0.0; }
};

// Normals at the kernel's hit, in the kernel's precision (float lanes: float arithmetic).
template <class T>
Vec3<double> sphere_normal_at(const SphereSet& s, std::size_t i, double t) {
    const auto& c = cols_of<T>(s);
    const T tt = static_cast<T>(t);
    const Vec3<T> p{c.o.x[i] + tt * c.d.x[i], c.o.y[i] + tt * c.d.y[i], c.o.z[i] + tt * c.d.z[i]};
    const Vec3<T> n = (p - Vec3<T>{c.c.x[i], c.c.y[i], c.c.z[i]}) * (T(1) / c.r[i]);
    return {double(n.x), double(n.y), double(n.z)};
}
template <class T>
Vec3<double> triangle_normal_at(const TriangleSet& s, std::size_t i, double) {
    const auto& c = cols_of<T>(s);
    const Vec3<T> a{c.a.x[i], c.a.y[i], c.a.z[i]}, b{c.b.x[i], c.b.y[i], c.b.z[i]}, cc{c.c.x[i], c.c.y[i], c.c.z[i]};
    const Vec3<T> n = triangle_normal(a, b, cc);
    return {double(n.x), double(n.y), double(n.z)};
}

template <class Set, class NormalAt>
Row measure(const std::string& kernel, const std::string& variant, const std::string& lanes, const Set& set,
            const Reference& ref, const KernelResult& k, NormalAt normal_at) {
    Row row{kernel, variant, lanes, set.name};
    row.ns_per_test = k.ns_per_test;
    std::vector<double> rel;
    for (std::size_t i = 0; i < set.n; ++i) {
        if (ref.in_band[i]) {
            ++row.band;
            continue;
        }
        ++row.checked;
        if ((k.hit[i] != 0) != (ref.hit[i] != 0)) {
            ++row.disagree;
            continue;
        }
        if (!k.hit[i] || !(ref.t[i] > 0)) continue;
        const double e = static_cast<double>(std::fabs((LD(k.t[i]) - ref.t[i]) / ref.t[i]));
        rel.push_back(std::isfinite(e) ? e : 1.0);
        const Vec3<double> n = normal_at(set, i, k.t[i]);
        const Vec3<LD> nr = ref.normal[i];
        const Vec3<LD> nl{LD(n.x), LD(n.y), LD(n.z)};
        const LD len = std::sqrt(dot(nl, nl));
        const LD cr = std::sqrt(dot(cross(nl, nr), cross(nl, nr)));
        const double ang = static_cast<double>(std::atan2(cr, dot(nl, nr))) + static_cast<double>(std::fabs(len - 1));
        row.max_normal_rad = std::max(row.max_normal_rad, std::isfinite(ang) ? ang : M_PI);
    }
    if (!rel.empty()) {
        std::sort(rel.begin(), rel.end());
        row.median_rel_t = rel[rel.size() / 2];
        row.max_rel_t = rel.back();
    }
    return row;
}

Row mesh_row(const std::string& variant, const std::string& lanes, const MeshSet& m, const KernelResult& k) {
    Row row{"triangle", variant, lanes, "closed mesh (vertex/edge aims)"};
    row.ns_per_test = k.ns_per_test;
    std::vector<double> rel;
    for (std::size_t i = 0; i < m.rays; ++i) {
        ++row.checked;
        if (!k.hit[i]) {
            ++row.disagree;
            continue;
        }
        if (i % 2 == 0) rel.push_back(std::fabs(k.t[i] - 1.0));  // vertex aims: exactly t = 1 (edge aims are rounded)
    }
    if (!rel.empty()) {
        std::sort(rel.begin(), rel.end());
        row.median_rel_t = rel[rel.size() / 2];
        row.max_rel_t = rel.back();
    }
    return row;
}

// ---- variants ---------------------------------------------------------------------------------

template <SphereMethod Sm, DivisionMethod D = DivisionMethod::exact>
using SphereP = Accuracy<Sm, TriangleMethod::watertight, D>;
template <TriangleMethod Tm, DivisionMethod D = DivisionMethod::exact>
using TriangleP = Accuracy<SphereMethod::stable_fma, Tm, D>;

void kernel_rows(bool quick, std::vector<Row>& rows) {
    const std::size_t n = quick ? 4096 : 65536;
    const int repeats = quick ? 2 : 7;
    std::vector<SphereSet> ss = sphere_sets(n);
    pad_spheres(ss);
    for (const SphereSet& s : ss) {
        const Reference ref = sphere_reference(s);
        const auto add = [&](const std::string& variant, const std::string& lanes, const KernelResult& k, bool dbl) {
            if (dbl)
                rows.push_back(measure("sphere", variant, lanes, s, ref, k, sphere_normal_at<double>));
            else
                rows.push_back(measure("sphere", variant, lanes, s, ref, k, sphere_normal_at<float>));
        };
        using F = simd::floatv;
        using Dv = simd::doublev;
        const auto lanes_of = [](auto v, auto p) {
            using Vt = decltype(v);
            using Pt = decltype(p);
            return [](const SphereCols<S<Vt>>& c, std::size_t i, simd::mask_t<Vt>& h, Vt& t) { sphere_lanes<Vt, Pt>(c, i, h, t); };
        };
#define LC_SPHERE(name, lanes, V, dbl, ...) add(name, lanes, run_kernel<V>(s, repeats, lanes_of(V{}, __VA_ARGS__{})), dbl)
        LC_SPHERE("textbook", "float x8", F, false, SphereP<SphereMethod::textbook>);
        LC_SPHERE("stable", "float x8", F, false, SphereP<SphereMethod::stable>);
        LC_SPHERE("stable_fma (default)", "float x8", F, false, SphereP<SphereMethod::stable_fma>);
        LC_SPHERE("compensated (robust)", "float x8", F, false, SphereP<SphereMethod::compensated>);
        LC_SPHERE("stable_fma + division=newton", "float x8", F, false, SphereP<SphereMethod::stable_fma, DivisionMethod::newton>);
        LC_SPHERE("stable_fma + division=estimate", "float x8", F, false, SphereP<SphereMethod::stable_fma, DivisionMethod::estimate>);
        LC_SPHERE("stable_fma + division=reciprocal", "float x8", F, false,
                  SphereP<SphereMethod::stable_fma, DivisionMethod::reciprocal>);
        LC_SPHERE("textbook + division=estimate (fast)", "float x8", F, false, SphereP<SphereMethod::textbook, DivisionMethod::estimate>);
        LC_SPHERE("stable_fma (default)", "double x4", Dv, true, SphereP<SphereMethod::stable_fma>);
        LC_SPHERE("textbook", "double x4", Dv, true, SphereP<SphereMethod::textbook>);
        LC_SPHERE("stable_fma (default)", "scalar float", float, false, SphereP<SphereMethod::stable_fma>);
        LC_SPHERE("stable_fma (default)", "scalar double", double, true, SphereP<SphereMethod::stable_fma>);
#undef LC_SPHERE
    }
    std::vector<TriangleSet> ts = triangle_sets(n);
    for (const TriangleSet& s : ts) {
        const Reference ref = triangle_reference(s);
        const auto add = [&](const std::string& variant, const std::string& lanes, const KernelResult& k, bool dbl) {
            if (dbl)
                rows.push_back(measure("triangle", variant, lanes, s, ref, k, triangle_normal_at<double>));
            else
                rows.push_back(measure("triangle", variant, lanes, s, ref, k, triangle_normal_at<float>));
        };
        using F = simd::floatv;
        using Dv = simd::doublev;
        const auto lanes_of = [](auto v, auto p) {
            using Vt = decltype(v);
            using Pt = decltype(p);
            return [](const TriangleCols<S<Vt>>& c, std::size_t i, simd::mask_t<Vt>& h, Vt& t) { triangle_lanes<Vt, Pt>(c, i, h, t); };
        };
#define LC_TRI(name, lanes, V, dbl, ...) add(name, lanes, run_kernel<V>(s, repeats, lanes_of(V{}, __VA_ARGS__{})), dbl)
        LC_TRI("moller_trumbore", "float x8", F, false, TriangleP<TriangleMethod::moller_trumbore>);
        LC_TRI("watertight (default)", "float x8", F, false, TriangleP<TriangleMethod::watertight>);
        LC_TRI("moller_trumbore + division=newton", "float x8", F, false, TriangleP<TriangleMethod::moller_trumbore, DivisionMethod::newton>);
        LC_TRI("moller_trumbore + division=estimate (fast)", "float x8", F, false, TriangleP<TriangleMethod::moller_trumbore, DivisionMethod::estimate>);
        LC_TRI("watertight + division=newton", "float x8", F, false, TriangleP<TriangleMethod::watertight, DivisionMethod::newton>);
        LC_TRI("watertight + division=estimate", "float x8", F, false, TriangleP<TriangleMethod::watertight, DivisionMethod::estimate>);
        LC_TRI("watertight + division=reciprocal", "float x8", F, false,
               TriangleP<TriangleMethod::watertight, DivisionMethod::reciprocal>);
        LC_TRI("watertight (default)", "double x4", Dv, true, TriangleP<TriangleMethod::watertight>);
        LC_TRI("watertight (default)", "scalar float", float, false, TriangleP<TriangleMethod::watertight>);
        LC_TRI("watertight (default)", "scalar double", double, true, TriangleP<TriangleMethod::watertight>);
#undef LC_TRI
    }
    const MeshSet mesh = mesh_set(quick ? 256 : 2048);
    const int mesh_repeats = quick ? 1 : 3;
    using F = simd::floatv;
    rows.push_back(mesh_row("moller_trumbore", "float x8", mesh, run_mesh<F, TriangleP<TriangleMethod::moller_trumbore>>(mesh, mesh_repeats)));
    rows.push_back(mesh_row("watertight (default)", "float x8", mesh, run_mesh<F, TriangleP<TriangleMethod::watertight>>(mesh, mesh_repeats)));
    rows.push_back(mesh_row("moller_trumbore + division=newton", "float x8", mesh,
                            run_mesh<F, TriangleP<TriangleMethod::moller_trumbore, DivisionMethod::newton>>(mesh, mesh_repeats)));
    rows.push_back(mesh_row("moller_trumbore + division=estimate (fast)", "float x8", mesh,
                            run_mesh<F, TriangleP<TriangleMethod::moller_trumbore, DivisionMethod::estimate>>(mesh, mesh_repeats)));
    rows.push_back(mesh_row("watertight + division=newton", "float x8", mesh,
                            run_mesh<F, TriangleP<TriangleMethod::watertight, DivisionMethod::newton>>(mesh, mesh_repeats)));
    rows.push_back(mesh_row("watertight + division=estimate", "float x8", mesh,
                            run_mesh<F, TriangleP<TriangleMethod::watertight, DivisionMethod::estimate>>(mesh, mesh_repeats)));
    rows.push_back(mesh_row("watertight + division=reciprocal", "float x8", mesh,
                            run_mesh<F, TriangleP<TriangleMethod::watertight, DivisionMethod::reciprocal>>(mesh, mesh_repeats)));
    rows.push_back(mesh_row("watertight (default)", "double x4", mesh,
                            run_mesh<simd::doublev, TriangleP<TriangleMethod::watertight>>(mesh, mesh_repeats)));
}

// ---- quadrics and tori -------------------------------------------------------------------------
//
// Quadrics: the infinite cylinder x^2 + y^2 = 1, the cone x^2 + y^2 = z^2 and the paraboloid
// x^2 + y^2 = z (one shape per ray, in turn), rays uniform (from a box of half-size 10 aimed at
// |p| < 2), near-axis (within 10^U[-8, -1] rad of the z axis, from z = +-10 and |x|, |y| < 0.9)
// and far (origins 10^U[2, 4] away). The oracle solves the same float coefficients' a t^2 + 2 b t
// + c in long double; band: |b^2 - a c| <= 64 u (B^2 + |a| C), B and C the sums of the magnitudes
// of the terms of b and c (what their float rounding errors scale with).
// Tori: R = 1 at the origin, r = 0.25 (uniform, grazing, far) and r = 1e-3 (thin), kernel
// torus_first_hit with each QuarticSolver. Oracle: 4000-step march of the long double implicit
// (sqrt(x^2 + z^2) - 1)^2 + y^2 - r^2 along the segment inside |p| <= 1 + r, then bisection;
// band: the line's closest approach to the tube's core circle within 1e-3 r + 64 u |o| of r.
struct QuadricSet {
    std::string name;
    std::vector<int> shape;
    SphereCols<float> rays;  // o, d
    std::size_t n = 0;
};

QuadricCoeffs<LD> quadric_shape(int shape) {
    QuadricCoeffs<LD> q{1, 1, 0, 0, 0, 0, 0, 0, 0, -1};  // cylinder
    if (shape == 1) q = {1, 1, -1, 0, 0, 0, 0, 0, 0, 0};  // cone
    if (shape == 2) q = {1, 1, 0, 0, 0, 0, 0, 0, -1, 0};  // paraboloid
    return q;
}

std::vector<QuadricSet> quadric_sets(std::size_t n) {
    std::vector<QuadricSet> sets(3);
    sets[0].name = "uniform";
    sets[1].name = "near-axis";
    sets[2].name = "far";
    Rng rng(0x9ad);
    for (std::size_t i = 0; i < n; ++i) {
        const int shape = static_cast<int>(i % 3);
        {
            const Vec3<double> o{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
            const Vec3<double> p{rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
            sets[0].rays.o.push(o), sets[0].rays.d.push(unit_d(p - o)), sets[0].shape.push_back(shape);
        }
        {
            const double side = rng.uniform() < 0.5 ? -1 : 1;
            const Vec3<double> o{rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9), 10 * side};
            const double eps = std::pow(10.0, rng.uniform(-8, -1));
            const Vec3<double> d = unit_d(Vec3<double>{0, 0, -side} + perpendicular({0, 0, 1}, rng) * eps);
            sets[1].rays.o.push(o), sets[1].rays.d.push(d), sets[1].shape.push_back(shape);
        }
        {
            const Vec3<double> p{rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
            const Vec3<double> o = p + rng.unit() * std::pow(10.0, rng.uniform(2, 4));
            sets[2].rays.o.push(o), sets[2].rays.d.push(unit_d(p - o)), sets[2].shape.push_back(shape);
        }
    }
    for (auto& s : sets) s.n = n;
    return sets;
}

Reference quadric_reference(const QuadricSet& s) {
    Reference ref;
    for (std::size_t i = 0; i < s.n; ++i) {
        const QuadricCoeffs<LD> q = quadric_shape(s.shape[i]);
        const Vec3<LD> f = s.rays.o.at(i), d = s.rays.d.at(i);
        const LD a = d.x * (q.xx * d.x + q.xy * d.y + q.xz * d.z) + d.y * (q.yy * d.y + q.yz * d.z) + q.zz * d.z * d.z;
        const Vec3<LD> g{2 * q.xx * f.x + q.xy * f.y + q.xz * f.z + q.x, 2 * q.yy * f.y + q.xy * f.x + q.yz * f.z + q.y,
                         2 * q.zz * f.z + q.xz * f.x + q.yz * f.y + q.z};
        const LD b = LD(0.5) * dot(g, d);
        const LD c = f.x * (q.xx * f.x + q.xy * f.y + q.xz * f.z + q.x) + f.y * (q.yy * f.y + q.yz * f.z + q.y) +
                     f.z * (q.zz * f.z + q.z) + q.k;
        const LD disc = b * b - a * c;
        bool hit = false;
        LD t = 0;
        if (disc >= 0) {
            const LD qq = -(b + std::copysign(std::sqrt(disc), b));
            LD r0 = qq != 0 ? c / qq : LD(-1), r1 = a != 0 ? qq / a : LD(-1);
            if (r0 > r1) std::swap(r0, r1);
            if (r0 >= 0) hit = true, t = r0;
            else if (r1 >= 0) hit = true, t = r1;
        }
        // The band uses the magnitudes of the terms (the float a, b, c round those, not their sums).
        const LD b_abs = std::fabs(f.x * d.x) + std::fabs(f.y * d.y) + std::fabs(f.z * d.z) + std::fabs(d.z);
        const LD c_abs = f.x * f.x + f.y * f.y + f.z * f.z + std::fabs(f.z) + 1;
        ref.in_band.push_back(std::fabs(disc) <= 64 * kU * (b_abs * b_abs + std::fabs(a) * c_abs));
        ref.hit.push_back(hit);
        ref.t.push_back(t);
        ref.normal.push_back({0, 0, 1});
    }
    return ref;
}

template <class P>
KernelResult run_quadric(const QuadricSet& s, int repeats) {
    using V = simd::floatv;
    constexpr std::size_t w = simd::width_v<V>;
    KernelResult r;
    r.hit.resize(s.n);
    r.t.resize(s.n);
    QuadricCoeffs<V> shapes[3];
    for (int k = 0; k < 3; ++k) {
        const QuadricCoeffs<LD> q = quadric_shape(k);
        shapes[k] = {V(float(q.xx)), V(float(q.yy)), V(float(q.zz)), V(float(q.xy)), V(float(q.xz)),
                     V(float(q.yz)), V(float(q.x)),  V(float(q.y)),  V(float(q.z)),  V(float(q.k))};
    }
    double best = std::numeric_limits<double>::infinity();
    volatile float sink = 0;
    for (int rep = 0; rep < repeats; ++rep) {
        V acc(0.0f);
        const auto t0 = Clock::now();
        // One shape per pass (the kernel is uniform in the quadric), rays of that shape as lanes.
        for (int k = 0; k < 3; ++k) {
            for (std::size_t i = 0; i + w <= s.n; i += w) {
                const RayPacket<V> ray{s.rays.o.load<V>(i), s.rays.d.load<V>(i), V(0.0f), V(std::numeric_limits<float>::infinity())};
                const QuadraticRoots<V> q =
                    quadric_candidates<false, V, P>(ray, Vec3<V>(V(0.0f), V(0.0f), V(0.0f)), shapes[k], nullptr);
                const V t = simd::select(q.near_ok, q.t_near, q.t_far);
                const simd::mask_t<V> hit = q.near_ok || q.far_ok;
                acc = acc + simd::select(hit, t, V(0.0f));
                if (rep == 0)
                    for (std::size_t l = 0; l < w; ++l)
                        if (s.shape[i + l] == k) r.hit[i + l] = simd::get(hit, l), r.t[i + l] = simd::get(t, l);
            }
        }
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
        sink = sink + simd::get(acc, 0);
    }
    (void)sink;
    r.ns_per_test = best * 1e9 / (3.0 * double(s.n));
    return r;
}

struct TorusSet {
    std::string name;
    double rho;
    SphereCols<float> rays;
    std::size_t n = 0;
};

std::vector<TorusSet> torus_sets(std::size_t n) {
    std::vector<TorusSet> sets{{"uniform", 0.25, {}, 0}, {"grazing", 0.25, {}, 0}, {"far", 0.25, {}, 0},
                               {"thin tube", 1e-3, {}, 0}};
    Rng rng(0x70f);
    for (std::size_t i = 0; i < n; ++i) {
        for (TorusSet& s : sets) {
            Vec3<double> o, p;
            const double rho = s.rho;
            const double phi = 2 * M_PI * rng.uniform();
            const Vec3<double> core{std::cos(phi), 0, std::sin(phi)};
            if (s.name == "uniform") {
                o = rng.unit() * rng.uniform(2, 6);
                p = Vec3<double>{rng.uniform(-1.3, 1.3), rng.uniform(-0.3, 0.3), rng.uniform(-1.3, 1.3)};
            } else if (s.name == "grazing") {  // aimed at 1 +- 10^U[-6, -1] tube radii from the core
                const Vec3<double> out = unit_d(core * rng.uniform(-1, 1) + Vec3<double>{0, rng.uniform(-1, 1), 0});
                p = core + out * (rho * (1 + std::pow(10.0, rng.uniform(-6, -1)) * (rng.uniform() < 0.5 ? -1 : 1)));
                o = p + perpendicular(out, rng) * 4.0;
            } else if (s.name == "far") {
                p = Vec3<double>{rng.uniform(-1.3, 1.3), rng.uniform(-0.3, 0.3), rng.uniform(-1.3, 1.3)};
                o = p + rng.unit() * std::pow(10.0, rng.uniform(1, 4));
            } else {  // thin tube: perpendicular through the core circle, offsets within 0.99 r
                const double off = 0.99 * rho * rng.uniform(-1, 1);
                p = core * (1 + off);
                o = p + Vec3<double>{0, 2, 0};
            }
            s.rays.o.push(o), s.rays.d.push(unit_d(p - o));
            ++s.n;
        }
    }
    return sets;
}

Reference torus_reference(const TorusSet& s) {
    Reference ref;
    const LD rho = static_cast<float>(s.rho);
    const auto g = [&](const Vec3<LD>& p) {
        const LD a = std::sqrt(p.x * p.x + p.z * p.z) - 1;
        return a * a + p.y * p.y - rho * rho;
    };
    const auto core_distance = [&](const Vec3<LD>& p) {
        const LD a = std::sqrt(p.x * p.x + p.z * p.z) - 1;
        return std::sqrt(a * a + p.y * p.y);
    };
    for (std::size_t i = 0; i < s.n; ++i) {
        const Vec3<LD> o = s.rays.o.at(i), d = s.rays.d.at(i);
        // The segment inside the bounding sphere |p| <= 1 + rho.
        const LD bb = dot(o, d), cc = dot(o, o) - (1 + rho) * (1 + rho), dd = dot(d, d);
        const LD disc = bb * bb - dd * cc;
        bool hit = false;
        LD t = 0, closest = std::numeric_limits<LD>::infinity();
        if (disc >= 0) {
            const LD t0 = std::fmax(LD(0), (-bb - std::sqrt(disc)) / dd), t1 = (-bb + std::sqrt(disc)) / dd;
            const int steps = 4000;
            LD prev_t = t0, prev_g = g(o + d * t0);
            if (prev_g <= 0) hit = true, t = t0;
            for (int k = 1; k <= steps && !hit; ++k) {
                const LD tk = t0 + (t1 - t0) * k / steps;
                const Vec3<LD> pk = o + d * tk;
                closest = std::fmin(closest, core_distance(pk));
                const LD gk = g(pk);
                if (gk <= 0) {
                    LD lo = prev_t, hi = tk;
                    for (int it = 0; it < 90; ++it) {
                        const LD mid = (lo + hi) / 2;
                        (g(o + d * mid) > 0 ? lo : hi) = mid;
                    }
                    hit = true, t = hi;
                }
                prev_t = tk, prev_g = gk;
            }
            (void)prev_g;
        }
        const LD scale = std::sqrt(dot(o, o));
        ref.in_band.push_back(!hit && std::fabs(closest - rho) <= LD(1e-3) * rho + 64 * kU * scale);
        ref.hit.push_back(hit);
        ref.t.push_back(t);
        ref.normal.push_back({0, 0, 1});
    }
    return ref;
}

template <QuarticSolver Solver>
KernelResult run_torus(const TorusSet& s, int repeats) {
    using V = simd::floatv;
    constexpr std::size_t w = simd::width_v<V>;
    KernelResult r;
    r.hit.resize(s.n);
    r.t.resize(s.n);
    // The unit torus (R = 1) of the set's float rho, stored as a scene stores it: the same kernel
    // entry the renderer calls.
    TorusSoA tori;
    tori.resize(1);
    store_torus(tori, 0, make_torus(1.0, double(static_cast<float>(s.rho)), Affine3::identity()), 0);
    double best = std::numeric_limits<double>::infinity();
    volatile float sink = 0;
    for (int rep = 0; rep < repeats; ++rep) {
        V acc(0.0f);
        const auto t0 = Clock::now();
        for (std::size_t i = 0; i + w <= s.n; i += w) {
            const RayPacket<V> ray{s.rays.o.load<V>(i), s.rays.d.load<V>(i), V(0.0f), V(std::numeric_limits<float>::infinity())};
            const TorusHit<V> h = torus_first_hit<Solver>(ray, tori, 0, ray.t_max);
            acc = acc + simd::select(h.found, h.t, V(0.0f));
            if (rep == 0)
                for (std::size_t l = 0; l < w; ++l) r.hit[i + l] = simd::get(h.found, l), r.t[i + l] = simd::get(h.t, l);
        }
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
        sink = sink + simd::get(acc, 0);
    }
    (void)sink;
    r.ns_per_test = best * 1e9 / double(s.n);
    return r;
}

template <class Set>
Vec3<double> no_normal(const Set&, std::size_t, double) {
    return {0, 0, 1};
}

// Normals are not compared for quadrics and tori (their kernels' normal functions are the same
// for every variant; only t differs): the rows say "n/a" (max_normal_rad < 0).
void quadric_torus_rows(bool quick, std::vector<Row>& rows) {
    const std::size_t first = rows.size();
    const std::size_t n = quick ? 2048 : 16384;
    const int repeats = quick ? 1 : 5;
    for (const QuadricSet& s : quadric_sets(n)) {
        const Reference ref = quadric_reference(s);
        rows.push_back(measure("quadric", "textbook", "float x8", s, ref,
                               run_quadric<Accuracy<SphereMethod::stable_fma, TriangleMethod::watertight, DivisionMethod::exact,
                                                    QuadricMethod::textbook>>(s, repeats),
                               no_normal<QuadricSet>));
        rows.push_back(measure("quadric", "stable (default)", "float x8", s, ref, run_quadric<DefaultAccuracy>(s, repeats),
                               no_normal<QuadricSet>));
    }
    const std::size_t nt = quick ? 512 : 4096;
    for (const TorusSet& s : torus_sets(nt)) {
        const Reference ref = torus_reference(s);
        rows.push_back(measure("torus", "isolate (default)", "float x8", s, ref, run_torus<QuarticSolver::isolate>(s, repeats),
                               no_normal<TorusSet>));
        rows.push_back(measure("torus", "ferrari", "float x8", s, ref, run_torus<QuarticSolver::ferrari>(s, repeats),
                               no_normal<TorusSet>));
    }
    for (std::size_t i = first; i < rows.size(); ++i) rows[i].max_normal_rad = -1;
}

// ---- image level ------------------------------------------------------------------------------

struct ImageRow {
    std::string scene, mode;
    double seconds = 0, rmse = 0;
    std::size_t hit_diff = 0, pixels = 0;
    bool estimates = false;
};

CompiledScene load_scene_capped(const std::string& path, int max_width) {
    scene::Description d = scene::load_scene(path);
    if (d.image.width > max_width) {
        d.image.height = std::max(1, static_cast<int>(std::lround(double(d.image.height) * max_width / d.image.width)));
        d.image.width = max_width;
    }
    CompiledScene s = scene::compile(d);
    build_bvh_into(s);
    return s;
}

void image_rows(const std::string& source_dir, bool quick, std::vector<ImageRow>& rows) {
    std::vector<std::string> scenes{source_dir + "/scenes/showcase.json"};
    for (const char* extra : {"/scenes/quadrics.json", "/scenes/tori.json"})
        if (std::filesystem::exists(source_dir + extra)) scenes.push_back(source_dir + extra);
    const std::filesystem::path hard = std::filesystem::path(source_dir) / "scenes" / "hard";
    if (std::filesystem::is_directory(hard)) {
        std::vector<std::string> found;
        for (const auto& e : std::filesystem::directory_iterator(hard))
            if (e.path().extension() == ".json") found.push_back(e.path().string());
        std::sort(found.begin(), found.end());
        scenes.insert(scenes.end(), found.begin(), found.end());
    }
    const std::vector<std::string> modes{"robust", "default", "fast", "default,sphere=textbook", "default,sphere=stable",
                                         "default,triangle=moller_trumbore", "default,division=newton",
                                         "default,division=estimate", "default,division=reciprocal", "default,offset=fixed", "default,quadric=textbook",
                                         "default,torus=ferrari"};
    const int max_width = quick ? 96 : 320;
    const int min_repeats = quick ? 1 : 5;
    const double min_seconds = quick ? 0.0 : 0.5;  // small scenes: repeat until the median is stable
    for (const std::string& path : scenes) {
        CompiledScene s = load_scene_capped(path, max_width);
        Framebuffer reference;
        {  // warm-up: page in the tables and the scratch memory before timing anything
            RenderOptions o;
            o.threads = 1;
            render_image(s, o, reference);
        }
        for (const std::string& mode : modes) {
            s.accuracy = parse_accuracy(mode);
            RenderOptions o;
            o.threads = 1;
            Framebuffer fb;
            std::vector<double> secs;
            double total = 0;
            for (int r = 0; r < min_repeats || (total < min_seconds && r < 200); ++r) {
                const auto t0 = Clock::now();
                render_image(s, o, fb);
                secs.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
                total += secs.back();
            }
            std::sort(secs.begin(), secs.end());
            if (mode == "robust") reference = fb;
            ImageRow row{std::filesystem::path(path).filename().string(), mode, secs[secs.size() / 2]};
            double se = 0;
            for (std::size_t i = 0; i < fb.rgb.size(); ++i) se += std::pow(double(fb.rgb[i]) - reference.rgb[i], 2);
            row.rmse = std::sqrt(se / static_cast<double>(std::max<std::size_t>(1, fb.rgb.size())));
            for (std::size_t i = 0; i < fb.hit.size(); ++i) row.hit_diff += fb.hit[i] != reference.hit[i];
            row.pixels = fb.hit.size();
            row.estimates = s.accuracy.uses_estimates();
            rows.push_back(row);
        }
    }
}

// ---- output -----------------------------------------------------------------------------------

std::string fmt(double x, const char* f = "%.3g") {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, x);
    return buf;
}

void write_file(const std::filesystem::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error(p.string() + ": error: cannot write");
}

std::string utc_date() {
    const std::time_t now = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    return buf;
}

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

// Worst disagreement rate over the sets, and the uniform set's ns per test, for one variant.
struct Summary {
    std::string kernel, variant, lanes;
    double ns_uniform = 0, ns_mean = 0, worst_rate = 0, worst_max_rel_t = 0, median_rel_t_uniform = 0;
    int sets = 0;
};
std::vector<Summary> summarize(const std::vector<Row>& rows) {
    std::vector<Summary> out;
    for (const Row& r : rows) {
        auto it = std::find_if(out.begin(), out.end(), [&](const Summary& s) {
            return s.kernel == r.kernel && s.variant == r.variant && s.lanes == r.lanes;
        });
        if (it == out.end()) {
            out.push_back({r.kernel, r.variant, r.lanes});
            it = out.end() - 1;
        }
        if (r.set == "uniform") it->ns_uniform = r.ns_per_test, it->median_rel_t_uniform = r.median_rel_t;
        it->ns_mean += r.ns_per_test;
        it->sets += 1;
        it->worst_rate = std::max(it->worst_rate, r.rate());
        it->worst_max_rel_t = std::max(it->worst_max_rel_t, r.max_rel_t);
    }
    for (Summary& s : out) s.ns_mean /= std::max(1, s.sets);
    return out;
}

bool is_default(const Summary& s) { return s.variant.find("(default)") != std::string::npos && s.lanes == "float x8"; }

}  // namespace

int run_accuracy_report(const AccuracyReportOptions& options) {
    const auto t_start = Clock::now();
    const std::filesystem::path dir(options.output_dir);
    std::filesystem::create_directories(dir);

    std::vector<Row> rows;
    kernel_rows(options.quick, rows);
    quadric_torus_rows(options.quick, rows);
    const double kernel_seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
    std::vector<ImageRow> images;
    image_rows(options.source_dir, options.quick, images);
    const double total_seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
    const std::vector<Summary> sums = summarize(rows);

    // CSVs.
    std::ostringstream kcsv;
    kcsv << "kernel,variant,lanes,ray_set,ns_per_test,checked,in_band,disagreements,disagreement_rate,median_rel_t,"
            "max_rel_t,max_normal_angle_rad\n";
    for (const Row& r : rows)
        kcsv << r.kernel << ",\"" << r.variant << "\"," << r.lanes << "," << r.set << "," << fmt(r.ns_per_test, "%.4f")
             << "," << r.checked << "," << r.band << "," << r.disagree << "," << fmt(r.rate(), "%.3e") << ","
             << fmt(r.median_rel_t, "%.3e") << "," << fmt(r.max_rel_t, "%.3e") << ","
             << (r.max_normal_rad < 0 ? std::string("n/a") : fmt(r.max_normal_rad, "%.3e")) << "\n";
    write_file(dir / "kernels.csv", kcsv.str());
    std::ostringstream icsv;
    icsv << "scene,mode,seconds,rmse_vs_robust,primary_hit_differences,pixels,uses_estimates\n";
    for (const ImageRow& r : images)
        icsv << r.scene << ",\"" << r.mode << "\"," << fmt(r.seconds, "%.4f") << "," << fmt(r.rmse, "%.3e") << ","
             << r.hit_diff << "," << r.pixels << "," << (r.estimates ? "yes" : "no") << "\n";
    write_file(dir / "images.csv", icsv.str());

    // Plots: one panel per kernel (per scene for images), every point labelled with its variant, the
    // default drawn larger and red. Exact results (zero error) cannot sit on a log axis: they are
    // drawn in a band below the stated floor, staggered so their labels do not stack.
    struct Point {
        double x, y;
        std::string label;
        bool highlight;
    };
    struct Panel {
        std::string title;
        std::vector<Point> points;
    };
    std::vector<Panel> kpanels, ipanels;
    const auto panel_of = [](std::vector<Panel>& panels, const std::string& title) -> Panel& {
        for (Panel& p : panels)
            if (p.title == title) return p;
        panels.push_back({title, {}});
        return panels.back();
    };
    for (const Summary& s : sums)
        panel_of(kpanels, s.kernel)
            .points.push_back({s.ns_mean, s.worst_rate,
                               s.variant + (s.lanes == "float x8" ? std::string() : " [" + s.lanes + "]"), is_default(s)});
    for (const ImageRow& r : images)
        if (r.mode != "robust")
            panel_of(ipanels, r.scene)
                .points.push_back({r.seconds, r.rmse, r.mode.rfind("default,", 0) == 0 ? "+ " + r.mode.substr(8) : r.mode,
                                   r.mode == "default"});
    // The floor: a decade below the smallest non-zero value, so every measured point sits above it.
    const auto floor_of = [](const std::vector<Panel>& panels) {
        double lo = 1e-3;
        for (const Panel& p : panels)
            for (const Point& q : p.points)
                if (q.y > 0) lo = std::min(lo, q.y);
        return std::pow(10.0, std::floor(std::log10(lo)) - 1);
    };
    const auto gp = [&](const std::string& name, std::vector<Panel> panels, const std::string& xlabel,
                        const std::string& ylabel, const std::string& title) {
        const double floor = floor_of(panels), band_lo = floor / 1000, zero_y = floor / 30;
        const std::size_t cols = panels.size() <= 4 ? 2 : 3, rowsn = (panels.size() + cols - 1) / cols;
        // Label placement works in the panel's pixels (the plot area is about 560 x 360 of each
        // 700 x 520 panel; an 8-point character is about 5.5 x 12 px).
        constexpr double kW = 560, kH = 360, kChar = 5.5, kLine = 12;
        std::ostringstream g;
        g << "set terminal pngcairo size " << 700 * cols << "," << 520 * rowsn + 60 << " font ',10' noenhanced\n"
          << "set output '" << name << ".png'\n"
          << "set multiplot layout " << rowsn << "," << cols << " title '" << title << "' font ',13'\n"
          << "set logscale xy\nset grid\nunset key\nset format y '%.0e'\n"
          << "set xtics (";
        for (int e = -5, first = 1; e <= 4; ++e)
            for (int m : {1, 2, 5}) g << (first ? "" : ", ") << m << "e" << e, first = 0;
        g << ")\nset format x '%g'\n"
          << "set xlabel '" << xlabel << "'\nset ylabel '" << ylabel << "'\n"
          << "set yrange [" << band_lo << ":1]\n"
          << "set ytics (";
        // Decades from the floor up, and one tick naming the band below it.
        for (double y = floor; y <= 1.5; y *= 10) g << "'" << fmt(y, "%.0e") << "' " << fmt(y, "%.0e") << ", ";
        g << "'exact (0)' " << zero_y << ")\n"
          << "set arrow 1 from graph 0, first " << floor << " to graph 1, first " << floor << " nohead dt 2 lc rgb 'gray40'\n";
        for (Panel& p : panels) {
            std::sort(p.points.begin(), p.points.end(), [](const Point& a, const Point& b) { return a.x < b.x; });
            double xmin = p.points.front().x, xmax = p.points.front().x;
            for (const Point& q : p.points) xmin = std::min(xmin, q.x), xmax = std::max(xmax, q.x);
            // The x range leaves room right of every point for its label (width w px needs the point
            // at most kW - 6 - w px from the left edge).
            const double x0 = std::log10(xmin / 1.3);
            double x1 = std::log10(xmin * 4);
            for (const Point& q : p.points) {
                const double w = std::min(kW - 60, kChar * double(q.label.size()));
                x1 = std::max(x1, x0 + (std::log10(q.x * 1.1) - x0) * kW / (kW - 6 - w));
            }
            const double y0 = std::log10(band_lo), y1 = 0;
            // Zero-error points: five levels inside the band, cycling in x order.
            std::vector<double> ys;
            int zeros = 0;
            for (const Point& q : p.points)
                ys.push_back(q.y > 0 ? std::max(q.y, floor) : zero_y * std::pow(10.0, 0.4 * double(zeros++ % 5) - 1.0));
            // Greedy: each label takes the first of a few positions (right of its point, then
            // shifted down or up by a line, then left of it) that overlaps no label placed so far.
            struct Box {
                double l, b, r, t;
            };
            std::vector<Box> placed;
            for (std::size_t i = 0; i < p.points.size(); ++i) {
                const double px = (std::log10(p.points[i].x) - x0) / (x1 - x0) * kW;
                const double py = (std::log10(ys[i]) - y0) / (y1 - y0) * kH;
                placed.push_back({px - 4, py - 4, px + 4, py + 4});
            }
            g << "unset label\nset label 1 'floor " << fmt(floor, "%.0e")
              << ": points below it are exact (zero), staggered apart' at graph 0.02, first " << floor * 1.6
              << " font ',8' tc rgb 'gray40'\n";
            for (std::size_t i = 0; i < p.points.size(); ++i) {
                const double px = (std::log10(p.points[i].x) - x0) / (x1 - x0) * kW;
                const double py = (std::log10(ys[i]) - y0) / (y1 - y0) * kH;
                const double w = kChar * double(p.points[i].label.size());
                const std::pair<double, double> tries[] = {{1, 0},  {1, -1}, {1, 1},  {-1, 0}, {1, -2},  {1, 2},
                                                           {-1, -1}, {-1, 1}, {1, -3}, {1, 3},  {-1, -2}, {-1, 2}};
                double dx = 1, dy = 0;
                bool have_fallback = false;
                for (const auto& [sx, sy] : tries) {
                    const double l = sx > 0 ? px + 6 : px - 6 - w, bb = py + sy * kLine - kLine / 2;
                    const Box box{l, bb, l + w, bb + kLine};
                    const bool fits = box.l >= 0 && box.r <= kW && box.b >= 0 && box.t <= kH;
                    const bool clear = std::none_of(placed.begin(), placed.end(), [&](const Box& o) {
                        return box.l < o.r && o.l < box.r && box.b < o.t && o.b < box.t;
                    });
                    if (fits && !have_fallback) dx = sx, dy = sy, have_fallback = true;  // in bounds, overlapping
                    if (fits && clear) {
                        dx = sx, dy = sy;
                        break;
                    }
                }
                const double l = dx > 0 ? px + 6 : px - 6 - w, bb = py + dy * kLine - kLine / 2;
                placed.push_back({l, bb, l + w, bb + kLine});
                g << "set label " << i + 2 << " \"" << p.points[i].label << "\" at first " << fmt(p.points[i].x, "%.6g")
                  << ", first " << fmt(ys[i], "%.6g") << (dx > 0 ? " left" : " right") << " offset "
                  << (dx > 0 ? 0.8 : -0.8) << "," << dy << " font ',8' tc rgb '" << (p.points[i].highlight ? "#b01010" : "gray10")
                  << "'\n";
            }
            g << "set title '" << p.title << "' font ',12'\n"
              << "set xrange [" << fmt(std::pow(10.0, x0), "%.6g") << ":" << fmt(std::pow(10.0, x1), "%.6g") << "]\n"
              << "plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', "
                 "'-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'\n";
            for (int pass = 0; pass < 2; ++pass) {
                for (std::size_t i = 0; i < p.points.size(); ++i)
                    if (p.points[i].highlight == (pass == 1)) g << fmt(p.points[i].x, "%.6g") << " " << fmt(ys[i], "%.6g") << "\n";
                if (std::none_of(p.points.begin(), p.points.end(), [&](const Point& q) { return q.highlight == (pass == 1); }))
                    g << "1e30 1e30\n";
                g << "e\n";
            }
        }
        g << "unset multiplot\n";
        write_file(dir / (name + ".gp"), g.str());
        if (!options.plots) return false;
        const std::string cmd = "cd '" + dir.string() + "' && gnuplot '" + name + ".gp' 2>/dev/null";
        return std::system(cmd.c_str()) == 0;
    };
    const bool plot1 = gp("kernel_error_vs_time", kpanels, "ns per ray-primitive test (mean over the ray sets)",
                          "worst hit/miss disagreement rate",
                          "Kernels: error against time, one point per variant (float x8 lanes unless named; red: the default)");
    const bool plot2 = gp("image_error_vs_time", ipanels, "seconds per frame (1 thread)", "RMSE against the robust render",
                          "Images: error against time, one point per accuracy mode or knob change (red: the default)");

    // The bars: the default's disagreement per set, and its cost against the fastest variant
    // (float lanes) whose worst disagreement is <= 1e-3.
    std::ostringstream md;
    md << "# What accuracy costs in time\n\n"
       << "Generated by `lanecast accuracy" << (options.quick ? " --quick" : "") << " -o " << options.output_dir
       << "` (bench/report.sh runs it) on " << utc_date() << ", " << cpu_model() << " in " << fmt(total_seconds, "%.1f") << " s (kernels " << fmt(kernel_seconds, "%.1f")
       << " s). Method and bands: tools/accuracy_report/report.cpp; knobs: src/geometry/accuracy.hpp. One thread; the machine "
          "was shared, so timings carry a few per cent of noise.\n\n";
    md << "Regenerate from the repository root with `build/lanecast accuracy -o docs/accuracy` (add `--quick` for a "
          "smoke test). Select variants per scene with `\"render\": {\"accuracy\": \"robust\"}` or on the command "
          "line, e.g. `lanecast render scene.json --accuracy default,sphere=textbook,triangle=moller_trumbore`.\n\n"
       << "| knob | variants (default first) | what it changes |\n| --- | --- | --- |\n"
       << "| sphere | stable_fma, textbook, stable, compensated | discriminant (b^2 - ac vs Hearn-Baker perpendicular, "
          "plain or fma) and near root (citardauq; compensated c = f.f - r^2) |\n"
       << "| triangle | watertight, moller_trumbore | Woop-Benthin-Wald sheared edge functions vs Moller-Trumbore |\n"
       << "| division | exact, newton, estimate, reciprocal | kernels' divisions: exact, rcp estimate + 1 Newton "
          "step, raw rcp estimate (estimates: not bitwise scalar == SIMD), one exact 1/x times each numerator |\n"
       << "| offset | relative, fixed | shadow-ray origin: scale-relative offset vs fixed 1e-4 |\n"
       << "| quadric | stable, textbook | quadric root formula (wired in by the quadric kernel's own policy "
          "parameter) |\n"
       << "| torus | isolate, ferrari | quartic solver (likewise) |\n\n"
       << "Modes: `default`; `fast` = sphere=textbook, triangle=moller_trumbore, division=estimate, offset=fixed, "
          "quadric=textbook, torus=ferrari; `robust` = default with sphere=compensated. Lane precision (float x8, "
          "double x4, scalar float, scalar double) is measured per kernel below; the renderer runs float lanes.\n\n";
    md << "Silhouette bands (pairs excluded from the hit/miss count): spheres |rho/r - 1| <= 64u(1 + |o-c|/r), "
          "triangles |min barycentric| <= 256u(1 + |o-v0|/size)/|cos(ray, normal)|, quadrics |b^2 - ac| <= 64u(B^2 + "
          "|a|C) (B, C: sums of the magnitudes of the terms of b and c), tori: misses whose closest approach to the "
          "core circle is within 1e-3 r + 64u|o| of r; u = 2^-24. The oracle is long double on the same float "
          "inputs.\n\n";
    md << "Quadrics have no origin shift: for far rays c = Q(o - center) carries an error ~u |o - center|^2, so "
          "their band (which scales with it) holds most of the far set; an origin move to the closest approach (as "
          "the torus kernel does) would shrink it. Triangle per-pair sets include the per-ray set-up in ns/test; the "
          "closed-mesh set amortises it over 2400 triangles.\n\n";
    md << "![kernels](kernel_error_vs_time.png)\n\n![images](image_error_vs_time.png)\n\n";
    if (!plot1 || !plot2) md << "(gnuplot failed or was skipped: the .gp scripts, with their data inline, are next to this file.)\n\n";

    md << "## Bars\n\n";
    for (const char* kernel : {"sphere", "triangle", "quadric", "torus"}) {
        const Summary* def = nullptr;
        const Summary* fastest = nullptr;
        for (const Summary& s : sums) {
            if (s.kernel != kernel) continue;
            if (is_default(s)) def = &s;
            if (s.lanes == "float x8" && s.worst_rate <= 1e-3 && (!fastest || s.ns_mean < fastest->ns_mean)) fastest = &s;
        }
        if (!def || !fastest) continue;
        double worst_default = 0;
        std::string worst_set;
        for (const Row& r : rows)
            if (r.kernel == kernel && r.variant == def->variant && r.lanes == def->lanes && r.rate() >= worst_default)
                worst_default = r.rate(), worst_set = r.set;
        const double overhead = def->ns_mean / fastest->ns_mean - 1.0;
        md << "- **" << kernel << "**: default `" << def->variant << "` worst disagreement rate " << fmt(worst_default, "%.2e")
           << " (" << worst_set << ") " << (worst_default <= 1e-5 ? "<= 1e-5: **met**" : "> 1e-5: **not met**")
           << "; fastest variant with worst rate <= 1e-3: `" << fastest->variant << "` at " << fmt(fastest->ns_mean, "%.2f")
           << " ns/test vs the default's " << fmt(def->ns_mean, "%.2f") << " ns/test: the default costs "
           << fmt(100.0 * overhead, "%+.1f") << "% " << (overhead <= 0.15 ? "(<= 15%: **met**)" : "(> 15%: **not met**)")
           << ".\n";
    }
    md << "\nNoise: every figure above comes from this one run on a shared machine; compare variants with each "
          "other, not with another run, and read differences of a few tens of per cent between close variants as "
          "noise.\n";
    md << "\n## Kernels: per variant (worst over the ray sets)\n\n"
       << "| kernel | variant | lanes | ns/test (uniform) | ns/test (mean) | worst disagreement | median rel. t error (uniform) | worst max rel. t error |\n"
       << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: |\n";
    for (const Summary& s : sums)
        md << "| " << s.kernel << " | " << s.variant << " | " << s.lanes << " | " << fmt(s.ns_uniform, "%.2f") << " | "
           << fmt(s.ns_mean, "%.2f") << " | " << fmt(s.worst_rate, "%.2e") << " | " << fmt(s.median_rel_t_uniform, "%.2e")
           << " | " << fmt(s.worst_max_rel_t, "%.2e") << " |\n";
    md << "\n## Kernels: per ray set\n\n"
       << "| kernel | variant | lanes | set | ns/test | checked | in band | disagree | rate | median rel. t | max rel. t | max normal angle (rad) |\n"
       << "| --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const Row& r : rows)
        md << "| " << r.kernel << " | " << r.variant << " | " << r.lanes << " | " << r.set << " | " << fmt(r.ns_per_test, "%.2f")
           << " | " << r.checked << " | " << r.band << " | " << r.disagree << " | " << fmt(r.rate(), "%.2e") << " | "
           << fmt(r.median_rel_t, "%.2e") << " | " << fmt(r.max_rel_t, "%.2e") << " | "
           << (r.max_normal_rad < 0 ? std::string("n/a") : fmt(r.max_normal_rad, "%.2e")) << " |\n";
    md << "\n## Images: time against error (reference: the robust mode's render)\n\n"
       << "| scene | mode | seconds/frame | RMSE | primary hit/miss pixels differing | estimates |\n"
       << "| --- | --- | ---: | ---: | ---: | --- |\n";
    for (const ImageRow& r : images)
        md << "| " << r.scene << " | " << r.mode << " | " << fmt(r.seconds, "%.4f") << " | " << fmt(r.rmse, "%.2e") << " | "
           << r.hit_diff << " / " << r.pixels << " | " << (r.estimates ? "yes (not bitwise scalar == SIMD)" : "no") << " |\n";
    write_file(dir / "README.md", md.str());
    std::printf("lanecast accuracy: wrote %s (README.md, kernels.csv, images.csv, plots) in %.1f s\n", dir.string().c_str(),
                total_seconds);
    return 0;
}

}  // namespace lanecast
