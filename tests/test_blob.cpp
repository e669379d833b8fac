// SPDX-License-Identifier: Apache-2.0
// tests/test_blob.cpp — blobs (src/geometry/blob.hpp): a one-component blob is the sphere of
// radius r sqrt(1 - sqrt(T / s)) (known answers, and under a non-uniform scale the ellipsoid with
// (T^-1)^T normals); several components, one negative, against an independent double oracle that
// samples the summed field densely and bisects; normals against the field's numerical gradient;
// SIMD == scalar bit for bit.
#include "src/geometry/registry.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

using namespace lanecast;
using namespace lanecast::test;

namespace {

constexpr std::int32_t kKind = kind_id<BlobKind>;

BlobSoA table_of(const BlobPrimitive& b) { return blob_table({b}, {0}); }

// The field F(w) - threshold in double, in world space, from the stored (float) data.
double field(const BlobSoA& s, const Vec3<double>& w) {
    const Vec3<double> q = w - Vec3<double>{s.center_x[0], s.center_y[0], s.center_z[0]};
    const Vec3<double> x{s.l0x[0] * q.x + s.l0y[0] * q.y + s.l0z[0] * q.z, s.l1x[0] * q.x + s.l1y[0] * q.y + s.l1z[0] * q.z,
                         s.l2x[0] * q.x + s.l2y[0] * q.y + s.l2z[0] * q.z};
    double f = -double(s.threshold[0]);
    for (std::size_t k = 0; k < s.component_total; ++k) {
        const Vec3<double> d = x - Vec3<double>{s.comp_x[k], s.comp_y[k], s.comp_z[k]};
        const double r = s.comp_radius[k];
        const double u = 1 - dot(d, d) / double(float(r * r));
        if (u > 0) f += double(s.comp_strength[k]) * u * u;
    }
    return f;
}

// The first t in (0, t_far] where F changes sign: 40,000 samples, then 80 bisection steps.
bool oracle_first(const BlobSoA& s, const Vec3<double>& o, const Vec3<double>& d, double t_far, double& t_hit) {
    const int n = 40000;
    double prev_t = 0, prev = field(s, o);
    for (int k = 1; k <= n; ++k) {
        const double t = t_far * k / n, v = field(s, o + d * t);
        if ((v > 0) != (prev > 0)) {
            double lo = prev_t, hi = t;
            for (int it = 0; it < 80; ++it) {
                const double mid = (lo + hi) / 2;
                ((field(s, o + d * mid) > 0) == (prev > 0) ? lo : hi) = mid;
            }
            t_hit = (lo + hi) / 2;
            return true;
        }
        prev_t = t, prev = v;
    }
    return false;
}

BlobPrimitive three_with_a_dent(const Affine3& m) {
    return make_blob(0.6,
                     {{{-0.7, 1, 0}, 1.2, 1}, {{0.7, 1, 0}, 1.2, 1}, {{0, 1.8, 0}, 0.9, 1}, {{0, 1, -0.9}, 0.7, -1}}, m);
}

}  // namespace

TEST_CASE("blob: one component is the sphere of radius r sqrt(1 - sqrt(T / s))") {
    const BlobSoA s = table_of(make_blob(0.5, {{{0, 0, 0}, 1.5, 2}}, Affine3::translate({0.2, 0.1, 0})));
    const double rho = 1.5 * std::sqrt(1 - std::sqrt(0.5 / 2));
    std::mt19937 rng(61);
    std::uniform_real_distribution<float> u(-1, 1);
    int hits = 0;
    for (int k = 0; k < 4000; ++k) {
        const Vec3<float> o{u(rng) * 4, u(rng) * 4, -6};
        const Vec3<float> target{0.2f + u(rng) * 1.2f, 0.1f + u(rng) * 1.2f, 0};
        const RayPacket<float> ray{o, target - o, 0.0f, 1e30f};
        HitPacket<float> h = no_hit(ray);
        BlobKind::intersect(s, 0, kind_id<BlobKind>, ray, h);
        // The sphere's own answer in double.
        const Vec3<double> od{o.x - 0.2, o.y - 0.1, o.z}, dd{ray.dir.x, ray.dir.y, ray.dir.z};
        const double a = dot(dd, dd), b = dot(od, dd), c = dot(od, od) - rho * rho, disc = b * b - a * c;
        if (disc <= 1e-6 * a) {  // misses (and tangents, where either answer is right) skipped
            if (disc < -1e-6 * a) CHECK(h.kind == kMissKind);
            continue;
        }
        REQUIRE(h.kind != kMissKind);
        ++hits;
        const double t = (-b - std::sqrt(disc)) / a;
        const Vec3<float> p = point_at(ray.org, ray.dir, h.t);
        // On the sphere within 1e-5 (the piece quartic is solved in float over sigma in [0, 1]);
        // t too, except near a tangent, where t moves with the square root of that rounding.
        CHECK(std::fabs(std::sqrt(dot(Vec3<double>{p.x - 0.2, p.y - 0.1, p.z}, Vec3<double>{p.x - 0.2, p.y - 0.1, p.z})) - rho) <= 1e-5 * rho);
        if (disc > 0.05 * a * rho * rho) CHECK(std::fabs(h.t - t) <= 1e-5 * t);
        const Vec3<float> n = BlobKind::normal<float>(s, 0, p, 0.0f, 0.0f);
        const Vec3<double> radial = normalize(Vec3<double>{p.x - 0.2, p.y - 0.1, p.z});
        CHECK(dot(Vec3<double>{n.x, n.y, n.z}, radial) >= 1 - 1e-5);
    }
    CHECK(hits > 1000);
}

TEST_CASE("blob: a non-uniformly scaled blob has (T^-1)^T normals perpendicular to its surface") {
    const Affine3 m = then(Affine3::scale({1, 2.5, 0.5}), Affine3::rotate({1, 1, 0}, 30));
    const BlobSoA s = table_of(make_blob(0.5, {{{0, 0, 0}, 1.5, 2}}, m));
    const double rho = 1.5 * std::sqrt(1 - std::sqrt(0.5 / 2));
    const Affine3 inv = m.inverse();
    std::mt19937 rng(62);
    std::uniform_real_distribution<float> u(-1, 1);
    int hits = 0, naive_fails = 0;
    for (int k = 0; k < 4000; ++k) {
        const Vec3<float> o{u(rng) * 4, u(rng) * 4, -8};
        const Vec3<float> target{u(rng) * 1.5f, u(rng) * 2.5f, u(rng) * 0.5f};
        const RayPacket<float> ray{o, target - o, 0.0f, 1e30f};
        HitPacket<float> h = no_hit(ray);
        BlobKind::intersect(s, 0, kind_id<BlobKind>, ray, h);
        if (h.kind == kMissKind) continue;
        ++hits;
        const Vec3<float> p = point_at(ray.org, ray.dir, h.t);
        const Vec3<double> x = inv.point({p.x, p.y, p.z});  // on the object-space sphere of radius rho
        CHECK(std::sqrt(dot(x, x)) == doctest::Approx(rho).epsilon(1e-4));
        const Vec3<float> nf = BlobKind::normal<float>(s, 0, p, 0.0f, 0.0f);
        const Vec3<double> n{nf.x, nf.y, nf.z};
        // Tangents of the sphere at x, mapped by T: the normal must be perpendicular to both.
        const Vec3<double> r = normalize(x);
        const Vec3<double> a = std::fabs(r.x) < 0.6 ? Vec3<double>{1, 0, 0} : Vec3<double>{0, 1, 0};
        const Vec3<double> t1 = normalize(m.vector(normalize(cross(r, a)))), t2 = normalize(m.vector(normalize(cross(r, cross(r, a)))));
        CHECK(std::fabs(dot(n, t1)) <= 1e-4);
        CHECK(std::fabs(dot(n, t2)) <= 1e-4);
        const Vec3<double> naive = normalize(m.vector(r));
        naive_fails += std::max(std::fabs(dot(naive, t1)), std::fabs(dot(naive, t2))) > 0.05;
    }
    CHECK(hits > 1000);
    CHECK(naive_fails > hits / 2);
}

TEST_CASE("blob: several components, one negative, match a sampling double oracle; normals follow the field") {
    const BlobSoA s = table_of(three_with_a_dent(Affine3::rotate({0, 1, 0}, 20)));
    std::mt19937 rng(63);
    std::uniform_real_distribution<float> u(-1, 1);
    int hits = 0, disagree = 0;
    double worst = 0, worst_angle = 0;
    for (int k = 0; k < 3000; ++k) {
        const Vec3<float> o{u(rng) * 5, 1 + u(rng) * 5, -6};
        const Vec3<float> target{u(rng) * 2, 1 + u(rng) * 1.5f, u(rng) * 1.5f};
        const RayPacket<float> ray{o, normalize(target - o), 0.0f, 1e30f};
        HitPacket<float> h = no_hit(ray);
        BlobKind::intersect(s, 0, kind_id<BlobKind>, ray, h);
        double t_ref = 0;
        const Vec3<double> od{o.x, o.y, o.z}, dd{ray.dir.x, ray.dir.y, ray.dir.z};
        const bool ref = oracle_first(s, od, dd, 14, t_ref);
        if (ref != (h.kind != kMissKind)) {
            ++disagree;
            continue;
        }
        if (!ref) continue;
        ++hits;
        worst = std::max(worst, std::fabs(h.t - t_ref));
        // -grad F by central differences in double at the hit.
        const Vec3<double> p = od + dd * double(h.t);
        const double e = 1e-6;
        const Vec3<double> g{field(s, p + Vec3<double>{e, 0, 0}) - field(s, p - Vec3<double>{e, 0, 0}),
                             field(s, p + Vec3<double>{0, e, 0}) - field(s, p - Vec3<double>{0, e, 0}),
                             field(s, p + Vec3<double>{0, 0, e}) - field(s, p - Vec3<double>{0, 0, e})};
        const Vec3<float> nf = BlobKind::normal<float>(s, 0, point_at(ray.org, ray.dir, h.t), 0.0f, 0.0f);
        const double c = -dot(Vec3<double>{nf.x, nf.y, nf.z}, normalize(g));
        worst_angle = std::max(worst_angle, std::acos(std::min(1.0, c)));
    }
    INFO("hits ", hits, ", disagreements ", disagree, ", worst |t - oracle| ", worst, ", worst normal angle ", worst_angle);
    CHECK(hits > 800);
    CHECK(disagree <= 3);  // grazing rays the sampling or the float solver resolves differently
    CHECK(worst < 1e-4);
    CHECK(worst_angle < 1e-3);
}

TEST_CASE("blob: SIMD equals scalar float bit for bit on adversarial rays (hits, contract, occlusion, normals)") {
    const BlobSoA s = table_of(three_with_a_dent(then(Affine3::scale({1, 1.2, 0.8}), Affine3::rotate({1, 0, 1}, 25))));
    const Bounds3f b = BlobKind::bounds(s, 0);
    // Targets: points of the surface, found along random chords through the bounds by bisection.
    const RayTarget target{(b.lo + b.hi) * 0.5f, 0.5f * length(b.hi - b.lo), [&s, b](Rng& rng) {
                               const Vec3<double> lo{b.lo.x, b.lo.y, b.lo.z}, hi{b.hi.x, b.hi.y, b.hi.z};
                               const Vec3<double> c = (lo + hi) * 0.5;
                               for (int attempt = 0; attempt < 64; ++attempt) {
                                   const Vec3<double> q{rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y), rng.uniform(lo.z, hi.z)};
                                   if ((field(s, c) > 0) == (field(s, q) > 0)) continue;
                                   double t0 = 0, t1 = 1;
                                   for (int it = 0; it < 50; ++it) {
                                       const double m = (t0 + t1) / 2;
                                       ((field(s, c + (q - c) * m) > 0) == (field(s, c) > 0) ? t0 : t1) = m;
                                   }
                                   const Vec3<double> p = c + (q - c) * t0;
                                   return Vec3<float>{float(p.x), float(p.y), float(p.z)};
                               }
                               return Vec3<float>{float(c.x), float(c.y), float(c.z)};
                           }};
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { BlobKind::intersect(s, 0, kKind, ray, hit); };
    const auto occluded = [&](const auto& ray, std::size_t) { return BlobKind::occluded(s, 0, ray); };
    check_packets_match_scalar(target, {71ull, 72ull}, kKind, kernel, occluded, 5000);
    check_occlusion_and_normals(target, 73, kKind, kernel, occluded,
                                [&](const auto& p, const auto& prim, const auto& u, const auto& v) {
                                    return BlobKind::normal(s, prim, p, u, v);
                                });
}

TEST_CASE("make_blob: bad components are refused") {
    const Affine3 id = Affine3::identity();
    CHECK_THROWS_AS(make_blob(0.5, {}, id), std::invalid_argument);
    CHECK_THROWS_AS(make_blob(0.5, {{{0, 0, 0}, 1, -1}}, id), std::invalid_argument);
    CHECK_THROWS_AS(make_blob(0.5, {{{0, 0, 0}, 0, 1}}, id), std::invalid_argument);
    CHECK_THROWS_AS(make_blob(0.0, {{{0, 0, 0}, 1, 1}}, id), std::invalid_argument);
    CHECK_THROWS_AS(make_blob(0.5, {{{0, 0, 0}, 1, 1}}, Affine3::scale({1, 0, 1})), std::invalid_argument);
}
