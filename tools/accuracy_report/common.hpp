// SPDX-License-Identifier: Apache-2.0
// tools/accuracy_report/common.hpp — what the accuracy report's parts share: the ray-set columns
// (every value rounded to float once, the double columns the same values widened), the long
// double oracle's reference, a kernel run's result and timing loop, and a report row with the
// metrics that compare the two (report.cpp states the method and the exempt bands).
#pragma once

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
#include <utility>
#include <vector>

namespace lanecast::accuracy_report {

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

inline Vec3<double> unit_d(const Vec3<double>& v) { return v * (1.0 / std::sqrt(dot(v, v))); }
inline Vec3<double> perpendicular(const Vec3<double>& axis, Rng& rng) { return unit_d(cross(axis, rng.unit())); }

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

// The float and double kernels must be fed the same rays: every double column holds exactly its
// float column's values, widened. The sets round each value with `double(float(x))` once; a
// compiler that drops such a rounding breaks this silently (GCC 12's basic-block vectorizer does
// in the closed-mesh set, so CMakeLists.txt builds these sources without it), and then a row
// compares two different ray sets. The report checks every set and refuses to go on.
inline void require_widened(const std::string& set, const std::vector<float>& f, const std::vector<double>& d) {
    bool same = f.size() == d.size();
    for (std::size_t i = 0; same && i < f.size(); ++i) same = static_cast<double>(f[i]) == d[i];
    if (!same)
        throw std::runtime_error("accuracy report: the double columns of ray set '" + set +
                                 "' are not its float columns widened (a rounding to float was dropped by the compiler)");
}
inline void require_widened(const std::string& set, const Column3<float>& f, const Column3<double>& d) {
    require_widened(set, f.x, d.x), require_widened(set, f.y, d.y), require_widened(set, f.z, d.z);
}

struct Reference {
    std::vector<char> hit;
    std::vector<LD> t;
    std::vector<Vec3<LD>> normal;
    std::vector<char> in_band;
};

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

// A kernel over floatv packets of a set's n rays: lanes(i, found, t) for the packet at ray i.
// The first run records every ray's result; the best of `repeats` timed runs gives ns per test.
template <class Lanes>
KernelResult run_packets(std::size_t n, int repeats, Lanes&& lanes) {
    using V = simd::floatv;
    constexpr std::size_t w = simd::width_v<V>;
    KernelResult r;
    r.hit.resize(n);
    r.t.resize(n);
    double best = std::numeric_limits<double>::infinity();
    volatile float sink = 0;
    for (int rep = 0; rep < repeats; ++rep) {
        V acc(0.0f);
        const auto t0 = Clock::now();
        for (std::size_t i = 0; i + w <= n; i += w) {
            simd::mask_t<V> found;
            V t;
            lanes(i, found, t);
            acc = acc + simd::select(found, t, V(0.0f));
            if (rep == 0)
                for (std::size_t l = 0; l < w; ++l) r.hit[i + l] = simd::get(found, l), r.t[i + l] = simd::get(t, l);
        }
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
        sink = sink + simd::get(acc, 0);
    }
    (void)sink;
    r.ns_per_test = best * 1e9 / double(n);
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

struct ImageRow {
    std::string scene, mode;
    double seconds = 0, rmse = 0;
    std::size_t hit_diff = 0, pixels = 0;
    bool estimates = false;
};

// Adaptive depth: one scene at one render.min_weight against its exhaustive (min_weight 0) image.
struct DepthRow {
    std::string scene;
    double min_weight = 0, seconds = 0, rmse = 0, max_error = 0, over_fraction = 0;  // over: > 1/255
    std::uint64_t secondary = 0, pruned = 0;  // reflection + refraction rays traced; rays left out
};

// The rows of each part: sphere and triangle kernels (kernel_rows.cpp), quadric and torus kernels
// (quadric_torus_rows.cpp), polynomial surfaces (poly_rows.cpp), whole images (image_rows.cpp),
// adaptive depth (image_rows.cpp).
void kernel_rows(bool quick, std::vector<Row>& rows);
void quadric_torus_rows(bool quick, std::vector<Row>& rows);
void poly_rows(bool quick, std::vector<Row>& rows);
void patch_rows(bool quick, std::vector<Row>& rows);
void image_rows(const std::string& source_dir, bool quick, std::vector<ImageRow>& rows);
void depth_rows(const std::string& source_dir, bool quick, std::vector<DepthRow>& rows);

}  // namespace lanecast::accuracy_report
