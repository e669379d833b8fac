// SPDX-License-Identifier: Apache-2.0
// tools/accuracy_report/poly_rows.cpp — the polynomial surface rows of the accuracy report: the
// poly kernel (src/geometry/poly.hpp) computing in double (the default: float lanes widened) and in
// float (poly_first_hit_in on the float lanes), on three ray sets:
//   uniform   Barth's sextic in [-1.5, 1.5]^3, rays from 4 to 6 away aimed into the box;
//   equator   Taubin's heart, horizontal rays through |z| < 0.02 about its equator, where every
//             ray's polynomial has (nearly) a triple root;
//   grazing   (x^2 + y^2 + z^2)^3 = 1, lines at 1 -+ 10^U[-6, -1] from the centre.
// Oracle: the surface's f in long double from the same float coefficients, marched in 4000 steps
// along the ray's segment in the clip box, then bisected. Band: the reference misses and f's
// distance estimate |f| / |grad f| comes within 1e-5 of the box's size along the march (a near
// tangent that rounding may decide either way).
#include "tools/accuracy_report/common.hpp"

#include "src/geometry/poly.hpp"
#include "src/geometry/poly_algebra.hpp"

namespace lanecast::accuracy_report {

namespace {

Poly3 term(int i, int j, int k, double c = 1) { return Poly3::term(i, j, k, c); }

struct PolySet {
    std::string name;
    int degree = 6;
    PolySoA table;
    Vec3<double> lo, hi;
    Column3<float> o, d;
    std::size_t n = 0;
};

PolySoA one_poly(const Poly3& p, int degree, const Vec3<double>& lo, const Vec3<double>& hi) {
    PolySoA s;
    s.resize(1);
    s.set(0, make_poly(degree, p.coefficients(degree), lo, hi, Affine3::identity()), 0);
    return s;
}

std::vector<PolySet> poly_sets(std::size_t n) {
    const Poly3 r2 = poly_radius2(), one = Poly3::constant(1);
    const double phi = (1 + std::sqrt(5.0)) / 2, p2 = phi * phi;
    const Poly3 a = term(2, 0, 0, p2) - term(0, 2, 0), b = term(0, 2, 0, p2) - term(0, 0, 2), c = term(0, 0, 2, p2) - term(2, 0, 0);
    const Poly3 barth = a * b * c * 4.0 - (r2 - one).pow(2) * (1 + 2 * phi);
    const Poly3 g = term(2, 0, 0) + term(0, 2, 0, 9.0 / 4) + term(0, 0, 2) - one;
    const Poly3 heart = g.pow(3) - term(2, 0, 3) - term(0, 2, 3, 9.0 / 80);
    const Poly3 sextic = r2.pow(3) - one;
    std::vector<PolySet> sets(3);
    sets[0].name = "uniform", sets[0].lo = {-1.5, -1.5, -1.5}, sets[0].hi = {1.5, 1.5, 1.5};
    sets[0].table = one_poly(barth, 6, sets[0].lo, sets[0].hi);
    sets[1].name = "equator", sets[1].lo = {-1.3, -0.8, -1.1}, sets[1].hi = {1.3, 0.8, 1.3};
    sets[1].table = one_poly(heart, 6, sets[1].lo, sets[1].hi);
    sets[2].name = "grazing", sets[2].lo = {-1.2, -1.2, -1.2}, sets[2].hi = {1.2, 1.2, 1.2};
    sets[2].table = one_poly(sextic, 6, sets[2].lo, sets[2].hi);
    Rng rng(0x5e17);
    for (std::size_t i = 0; i < n; ++i) {
        {
            const Vec3<double> p{rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)};
            const Vec3<double> o = p + rng.unit() * rng.uniform(4, 6);
            sets[0].o.push(o), sets[0].d.push(unit_d(p - o));
        }
        {
            const double angle = rng.uniform(0, 6.283185307179586), z = rng.uniform(-0.02, 0.02);
            sets[1].o.push({3 * std::cos(angle), 2 * std::sin(angle), z});
            sets[1].d.push(unit_d({-std::cos(angle), -std::sin(angle) * 2 / 3, 0}));
        }
        {
            const Vec3<double> axis = rng.unit(), side = perpendicular(axis, rng);
            const double h = 1 + (rng.uniform() < 0.5 ? -1 : 1) * std::pow(10.0, rng.uniform(-6, -1));
            sets[2].o.push(side * h - axis * 3.0), sets[2].d.push(axis);
        }
    }
    for (PolySet& s : sets) s.n = n;
    return sets;
}

// f and |grad f| at p in long double, from the stored (float) coefficients, by nested Horner in
// x, y and z with the partials carried along (the kernel's order of terms).
LD poly_value(const PolySoA& s, const Vec3<LD>& p, LD* gradient_length = nullptr) {
    const int n = s.degree[0];
    std::size_t idx = 0;
    LD f = 0, fx = 0, fy = 0, fz = 0;
    for (int i = n; i >= 0; --i) {
        LD h = 0, hy = 0, hz = 0;
        for (int j = n - i; j >= 0; --j) {
            LD g = s.coef[idx++], gz = 0;
            for (int k = n - i - j - 1; k >= 0; --k) {
                gz = gz * p.z + g;
                g = g * p.z + LD(s.coef[idx++]);
            }
            hy = hy * p.y + h;
            hz = hz * p.y + gz;
            h = h * p.y + g;
        }
        fx = fx * p.x + f;
        fy = fy * p.x + hy;
        fz = fz * p.x + hz;
        f = f * p.x + h;
    }
    if (gradient_length) *gradient_length = std::sqrt(fx * fx + fy * fy + fz * fz);
    return f;
}

Reference poly_reference(const PolySet& s) {
    Reference ref;
    const LD size = length(s.hi - s.lo);
    for (std::size_t i = 0; i < s.n; ++i) {
        const Vec3<LD> o = s.o.at(i), d = s.d.at(i);
        // The segment in the clip box.
        LD t0 = 0, t1 = std::numeric_limits<LD>::infinity();
        const LD lo[3] = {LD(float(s.lo.x)), LD(float(s.lo.y)), LD(float(s.lo.z))};
        const LD hi[3] = {LD(float(s.hi.x)), LD(float(s.hi.y)), LD(float(s.hi.z))};
        const LD oo[3] = {o.x, o.y, o.z}, dd[3] = {d.x, d.y, d.z};
        for (int a = 0; a < 3; ++a) {
            if (dd[a] == 0) {
                if (oo[a] < lo[a] || oo[a] > hi[a]) t1 = -1;
                continue;
            }
            const LD ta = (lo[a] - oo[a]) / dd[a], tb = (hi[a] - oo[a]) / dd[a];
            t0 = std::fmax(t0, std::fmin(ta, tb)), t1 = std::fmin(t1, std::fmax(ta, tb));
        }
        bool hit = false, near = false;
        LD t = 0;
        if (t0 <= t1) {
            const int steps = 4000;
            LD prev_t = t0, prev_f = poly_value(s.table, o + d * t0);
            for (int k = 1; k <= steps && !hit; ++k) {
                const LD tk = t0 + (t1 - t0) * k / steps;
                LD grad = 0;
                const LD fk = poly_value(s.table, o + d * tk, &grad);
                near = near || std::fabs(fk) <= LD(1e-5) * size * grad;
                if ((fk > 0) != (prev_f > 0)) {
                    LD a = prev_t, b = tk;
                    for (int it = 0; it < 90; ++it) {
                        const LD m = (a + b) / 2;
                        ((poly_value(s.table, o + d * m) > 0) == (prev_f > 0) ? a : b) = m;
                    }
                    hit = true, t = (a + b) / 2;
                }
                prev_t = tk, prev_f = fk;
            }
        }
        ref.in_band.push_back(!hit && near);
        ref.hit.push_back(hit);
        ref.t.push_back(t);
        ref.normal.push_back({0, 0, 1});
    }
    return ref;
}

template <bool InFloat>
KernelResult run_poly(const PolySet& s, int repeats) {
    using V = simd::floatv;
    return run_packets(s.n, repeats, [&](std::size_t i, simd::mask_t<V>& found, V& t) {
        const RayPacket<V> ray{s.o.load<V>(i), s.d.load<V>(i), V(0.0f), V(std::numeric_limits<float>::infinity())};
        PolyHit<V> h;
        if constexpr (InFloat)
            h = poly_first_hit_in<6>(s.table, 0, ray, ray.t_max);
        else
            h = poly_first_hit<6>(s.table, 0, ray, ray.t_max);
        found = h.found, t = h.t;
    });
}

Vec3<double> no_normal(const PolySet&, std::size_t, double) { return {0, 0, 1}; }

}  // namespace

// Normals are not compared (both variants share the normal function): "n/a".
void poly_rows(bool quick, std::vector<Row>& rows) {
    const std::size_t first = rows.size();
    const std::size_t n = quick ? 512 : 2048;
    const int repeats = quick ? 1 : 5;
    for (const PolySet& s : poly_sets(n)) {
        const Reference ref = poly_reference(s);
        rows.push_back(measure("poly", "double inside (default)", "float x8", s, ref, run_poly<false>(s, repeats), no_normal));
        rows.push_back(measure("poly", "float inside", "float x8", s, ref, run_poly<true>(s, repeats), no_normal));
    }
    for (std::size_t i = first; i < rows.size(); ++i) rows[i].max_normal_rad = -1;
}

}  // namespace lanecast::accuracy_report
