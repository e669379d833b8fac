// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_patch.cpp — the bicubic patch's hard case (src/geometry/patch.hpp): its
// silhouette. Rays tangent to a wavy height patch, passing within 1e-3 above or below it, meet
// it twice close together or not at all: the projected map (u, v) -> (a, b) folds there, so
// Newton from a row's centre (Toth's method alone) converges to the farther root, to a root of
// the polynomial outside the row, or nowhere. PatchKind, whose subdivision certifies each piece,
// finds the first hit the double oracle finds (sampling the ray's height function densely and
// bisecting) on every ray; Newton alone, on the same rows, misses or mistakes some. In
// simd::floatv packets, as the renderer runs them.
#include "src/geometry/patch.hpp"
#include "src/geometry/registry.hpp"
#include "src/geometry/tessellate.hpp"
#include "tests/hard/hard_common.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace lanecast;
using namespace lanecast::hard;

namespace {

const double kWavy[16] = {0, 0.8, -0.8, 0, -0.6, 2.4, -1.6, 0.5, 0.7, -1.9, 2.2, -0.4, 0, -0.5, 0.9, 0.1};

PatchControlPoints wavy_patch() {
    PatchControlPoints p;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) p[4 * j + i] = {i / 3.0, j / 3.0, kWavy[4 * j + i]};
    return p;
}

// The ray's height over the patch, g(t) = z(t) - h(x(t), y(t)), where (x, y) is in the unit square.
struct Oracle {
    PatchControlPoints p;
    double g(const Vec3<double>& o, const Vec3<double>& d, double t) const {
        const Vec3<double> q = o + d * t;
        const double u = std::clamp(q.x, 0.0, 1.0), v = std::clamp(q.y, 0.0, 1.0);
        const double bu[4] = {(1 - u) * (1 - u) * (1 - u), 3 * u * (1 - u) * (1 - u), 3 * u * u * (1 - u), u * u * u};
        const double bv[4] = {(1 - v) * (1 - v) * (1 - v), 3 * v * (1 - v) * (1 - v), 3 * v * v * (1 - v), v * v * v};
        double h = 0;
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) h += bu[i] * bv[j] * kWavy[4 * j + i];
        return q.z - h;
    }
    // The first sign change in [0, 6] over the square: 30,000 samples (steps of at most 2e-4,
    // finer than the chords of these rays), then 80 bisections.
    bool first(const Vec3<double>& o, const Vec3<double>& d, double& t_hit) const {
        double t0 = 0, t1 = 6;
        for (int axis = 0; axis < 2; ++axis) {
            const double oa = axis ? o.y : o.x, da = axis ? d.y : d.x;
            if (da == 0) {
                if (oa < 0 || oa > 1) return false;
                continue;
            }
            const double a = -oa / da, b = (1 - oa) / da;
            t0 = std::max(t0, std::min(a, b)), t1 = std::min(t1, std::max(a, b));
        }
        if (!(t0 < t1)) return false;
        const int n = 30000;
        double prev_t = t0, prev = g(o, d, t0);
        for (int k = 1; k <= n; ++k) {
            const double t = t0 + (t1 - t0) * k / n, v = g(o, d, t);
            if ((v > 0) != (prev > 0)) {
                double lo = prev_t, hi = t;
                for (int it = 0; it < 80; ++it) {
                    const double m = (lo + hi) / 2;
                    ((g(o, d, m) > 0) == (prev > 0) ? lo : hi) = m;
                }
                t_hit = (lo + hi) / 2;
                return true;
            }
            prev_t = t, prev = v;
        }
        return false;
    }
};

float lane_of(const V& x, std::size_t l) {
    float v[kW];
    simd::store_unaligned(v, x);
    return v[l];
}

// Toth's Newton alone on every row: from the row's centre, the nearest converged root in a row.
PatchHit<V> newton_alone(const PatchSoA& s, const RayPacket<V>& ray) {
    using M = simd::mask_t<V>;
    PatchHit<V> out{simd::mask_of<V>(false), ray.t_max, V(0.0f), V(0.0f)};
    for (std::size_t i = 0; i < s.count; ++i) {
        const Vec3<V> center{V(0.5f * (s.bound_lo_x[i] + s.bound_hi_x[i])), V(0.5f * (s.bound_lo_y[i] + s.bound_hi_y[i])),
                             V(0.5f * (s.bound_lo_z[i] + s.bound_hi_z[i]))};
        const detail::PatchRayFrame<V> f = detail::patch_ray_frame(ray.org, ray.dir, center);
        detail::PatchNet<V> net;
        detail::patch_project(s.points.data() + kPatchRowFloats * i, f, net);
        V u(0.5f), w(0.5f);
        const M conv = detail::patch_newton(net, u, w, simd::mask_of<V>(true));
        V bu[4], dbu[4], bv[4], dbv[4];
        detail::patch_basis(u, bu, dbu);
        detail::patch_basis(w, bv, dbv);
        const V t = f.tc + detail::patch_value(net.c, bu, bv) / f.len;
        const M take = conv && (u >= V(0.0f)) && (u <= V(1.0f)) && (w >= V(0.0f)) && (w <= V(1.0f)) && (t >= V(0.0f)) &&
                       (t < out.t);
        out.t = simd::select(take, t, out.t);
        out.found = out.found || take;
    }
    return out;
}

}  // namespace

TEST_CASE("hard: patch silhouettes: grazing rays get the oracle's first hit; Newton alone misses or mistakes some") {
    const Oracle oracle{wavy_patch()};
    const std::vector<PatchSoA::Row> rows = patch_rows(oracle.p, Affine3{});
    PatchSoA s;
    s.resize(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) s.set(i, rows[i], 0);

    // Rays along the tangent plane at a random point, lifted off it by up to 1e-3.
    RayColumns rays;
    test::Rng rng(17);
    while (rays.size() < 2048) {
        const double u = 0.05 + 0.9 * rng.uniform(), v = 0.05 + 0.9 * rng.uniform();
        Vec3<double> su, sv;
        bezier_patch_partials(oracle.p, u, v, su, sv);
        const Vec3<double> n = cross(su, sv) * (1 / length(cross(su, sv)));
        Vec3<double> d{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        d = d - n * dot(d, n);
        if (!(length(d) > 0.1)) continue;
        d = d * (1 / length(d));
        const Vec3<double> q = bezier_patch_point(oracle.p, u, v) + n * double(rng.uniform(-1e-3f, 1e-3f));
        const Vec3<double> o = q - d * 3.0;
        rays.push({float(o.x), float(o.y), float(o.z)}, {float(d.x), float(d.y), float(d.z)});
    }
    std::size_t wrong = 0, naive_wrong = 0, hits = 0;
    const auto wrong_answer = [&](bool found, double t, bool ref, double t_ref, const Vec3<double>& o,
                                  const Vec3<double>& d) {
        if (found && ref) return std::fabs(t - t_ref) > 1e-4;
        if (found == ref) return false;
        // A touch the data's rounding cannot decide: the ray within 1e-5 of the surface there.
        return std::fabs(oracle.g(o, d, ref ? t_ref : t)) > 1e-5;
    };
    constexpr std::int32_t kKind = kind_id<PatchKind>;
    for (std::size_t i = 0; i < rays.size(); i += kW) {
        const RayPacket<V> ray = rays.packet(i, 0.0f, 6.0f);
        HitPacket<V> h = no_hit(ray);
        for (std::size_t r = 0; r < s.count; ++r) PatchKind::intersect(s, r, kKind, ray, h);
        const PatchHit<V> naive = newton_alone(s, ray);
        for (std::size_t l = 0; l < kW; ++l) {
            const Vec3<double> o{rays.ox[i + l], rays.oy[i + l], rays.oz[i + l]};
            const Vec3<double> d{rays.dx[i + l], rays.dy[i + l], rays.dz[i + l]};
            double t_ref = 0;
            const bool ref = oracle.first(o, d, t_ref);
            hits += ref;
            const bool found = simd::get(h.kind == simd::index_of<V>(kKind), l);
            const double t = lane_of(h.t, l);
            if (wrong_answer(found, t, ref, t_ref, o, d)) {
                ++wrong;
                INFO("ray " << i + l << ": oracle " << ref << " " << t_ref << ", patch " << found << " " << t);
                CHECK(false);
            }
            naive_wrong += wrong_answer(simd::get(naive.found, l), lane_of(naive.t, l), ref, t_ref, o, d);
        }
    }
    MESSAGE("grazing rays: " << rays.size() << ", hits " << hits << ", wrong: PatchKind " << wrong << ", Newton alone "
                             << naive_wrong);
    CHECK(hits > 1000);
    CHECK(wrong == 0);
    CHECK(naive_wrong >= 40);  // teeth: the fold defeats Newton alone
}
