// SPDX-License-Identifier: Apache-2.0
// tools/accuracy_report/quadric_torus_rows.cpp — the quadric and torus rows of the accuracy
// report: their ray sets, long double oracles and every solver variant (method below).
#include "tools/accuracy_report/common.hpp"

namespace lanecast::accuracy_report {

namespace {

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
    // The unit torus (R = 1) of the set's float rho, stored as a scene stores it: the same kernel
    // entry the renderer calls.
    TorusSoA tori;
    tori.resize(1);
    store_torus(tori, 0, make_torus(1.0, double(static_cast<float>(s.rho)), Affine3::identity()), 0);
    return run_packets(s.n, repeats, [&](std::size_t i, simd::mask_t<V>& found, V& t) {
        const RayPacket<V> ray{s.rays.o.load<V>(i), s.rays.d.load<V>(i), V(0.0f), V(std::numeric_limits<float>::infinity())};
        const TorusHit<V> h = torus_first_hit<Solver>(ray, tori, 0, ray.t_max);
        found = h.found, t = h.t;
    });
}

template <class Set>
Vec3<double> no_normal(const Set&, std::size_t, double) {
    return {0, 0, 1};
}

}  // namespace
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

}  // namespace lanecast::accuracy_report
