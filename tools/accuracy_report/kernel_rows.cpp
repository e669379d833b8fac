// SPDX-License-Identifier: Apache-2.0
// tools/accuracy_report/kernel_rows.cpp — the sphere and triangle rows of the accuracy report:
// the seeded ray sets, their long double oracles, the closed-mesh watertightness set, and every
// variant of the two kernels run on them (report.cpp states the method and the exempt bands).
#include "tools/accuracy_report/common.hpp"

namespace lanecast::accuracy_report {

namespace {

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

}  // namespace

void kernel_rows(bool quick, std::vector<Row>& rows) {
    const std::size_t n = quick ? 4096 : 65536;
    const int repeats = quick ? 2 : 7;
    std::vector<SphereSet> ss = sphere_sets(n);
    pad_spheres(ss);
    for (const SphereSet& s : ss) {
        require_widened(s.name, s.f.o, s.d.o), require_widened(s.name, s.f.d, s.d.d);
        require_widened(s.name, s.f.c, s.d.c), require_widened(s.name, s.f.r, s.d.r);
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
        for (const auto& [f, d] : {std::pair{&s.f.o, &s.d.o}, std::pair{&s.f.d, &s.d.d}, std::pair{&s.f.a, &s.d.a},
                                   std::pair{&s.f.b, &s.d.b}, std::pair{&s.f.c, &s.d.c}})
            require_widened(s.name, *f, *d);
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
    require_widened("closed mesh", mesh.rays_f.o, mesh.rays_d.o), require_widened("closed mesh", mesh.rays_f.d, mesh.rays_d.d);
    for (int k = 0; k < 9; ++k) require_widened("closed mesh", mesh.tri[k], mesh.tri_d[k]);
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

}  // namespace lanecast::accuracy_report
