// SPDX-License-Identifier: Apache-2.0
// tests/test_blob.cpp — blobs (src/geometry/blob.hpp, src/geometry/exp.hpp): the lane exp against
// std::exp; a one-component blob is the sphere of radius r sqrt(1 - sqrt(T / s)) (polynomial) or
// r sqrt(ln(s / (T (1 + cutoff)))) (exponential), a cylinder component the capsule of that radius
// (known answers, and under a non-uniform scale the ellipsoid with (T^-1)^T normals); several
// components, one negative, against an independent double oracle that samples the summed field
// densely and bisects; normals against the field's numerical gradient; a blob split into cells
// against the same blob in one cell; SIMD == scalar bit for bit for both fields and cylinders.
#include "src/geometry/registry.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace lanecast;
using namespace lanecast::test;

namespace {

constexpr std::int32_t kKind = kind_id<BlobKind>;

BlobSoA table_of(const BlobPrimitive& b) { return blob_table({b}, {0}); }

// The field F(w) - threshold in double, in world space, from the stored (float) data of row 0
// (a blob of one cell): spheres and cylinders, both fields.
double field(const BlobSoA& s, const Vec3<double>& w) {
    const Vec3<double> q = w - Vec3<double>{s.center_x[0], s.center_y[0], s.center_z[0]};
    const Vec3<double> x{s.l0x[0] * q.x + s.l0y[0] * q.y + s.l0z[0] * q.z, s.l1x[0] * q.x + s.l1y[0] * q.y + s.l1z[0] * q.z,
                         s.l2x[0] * q.x + s.l2y[0] * q.y + s.l2z[0] * q.z};
    double f = -double(s.threshold[0]);
    for (std::size_t k = 0; k < s.component_total; ++k) {
        Vec3<double> d = x - Vec3<double>{s.comp_x[k], s.comp_y[k], s.comp_z[k]};
        const Vec3<double> a{s.comp_ax[k], s.comp_ay[k], s.comp_az[k]};
        if (s.comp_inv_len2[k] != 0) d = d - a * std::clamp(dot(d, a) / dot(a, a), 0.0, 1.0);
        const double u = dot(d, d) * double(s.comp_inv_r2[k]);
        if (s.field[0] == 1) {
            f += double(s.comp_strength[k]) * std::max(std::exp(-u) - double(s.comp_floor[k]), 0.0);
        } else if (u < 1) {
            f += double(s.comp_strength[k]) * (1 - u) * (1 - u);
        }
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

// Targets: points of the surface of row 0, found along random chords through its bounds by
// bisection.
RayTarget surface_target(const BlobSoA& s) {
    const Bounds3f b = BlobKind::bounds(s, 0);
    return RayTarget{(b.lo + b.hi) * 0.5f, 0.5f * length(b.hi - b.lo), [&s, b](Rng& rng) {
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
}

// SIMD against scalar on row 0 (a blob of one cell), from three seeds on: hits and the hit
// contract on adversarial rays, occlusion, normals.
void check_simd_matches_scalar(const BlobSoA& s, std::uint64_t seed) {
    const RayTarget target = surface_target(s);
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { BlobKind::intersect(s, 0, kKind, ray, hit); };
    const auto occluded = [&](const auto& ray, std::size_t) { return BlobKind::occluded(s, 0, ray); };
    check_packets_match_scalar(target, {seed, seed + 1}, kKind, kernel, occluded, 5000);
    check_occlusion_and_normals(target, seed + 2, kKind, kernel, occluded,
                                [&](const auto& p, const auto& prim, const auto& u, const auto& v) {
                                    return BlobKind::normal(s, prim, p, u, v);
                                });
}

BlobPrimitive three_with_a_dent(const Affine3& m) {
    return make_blob(0.6,
                     {{{-0.7, 1, 0}, 1.2, 1}, {{0.7, 1, 0}, 1.2, 1}, {{0, 1.8, 0}, 0.9, 1}, {{0, 1, -0.9}, 0.7, -1}}, m);
}

}  // namespace

// Rays from z = -6 at the capsule of radius rho around the segment [a, b] (a sphere where a == b),
// placed by `shift`: hits lie on it within 1e-5, with normals along the radial direction; rays
// that pass clearly inside or outside it hit or miss; for a sphere, t is the sphere's own.
void check_capsule(const BlobSoA& s, const Vec3<double>& a, const Vec3<double>& b, double rho, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1, 1);
    const Vec3<double> ab = b - a;
    const auto nearest = [&](const Vec3<double>& p) {
        const double len2 = dot(ab, ab);
        return len2 == 0 ? a : a + ab * std::clamp(dot(p - a, ab) / len2, 0.0, 1.0);
    };
    int hits = 0;
    for (int k = 0; k < 4000; ++k) {
        const Vec3<double> c = (a + b) * 0.5;
        const Vec3<float> o{u(rng) * 4, u(rng) * 4, -6};
        const Vec3<float> target{float(c.x + u(rng) * (1.2 + std::fabs(ab.x) / 2)), float(c.y + u(rng) * (1.2 + std::fabs(ab.y) / 2)),
                                 float(c.z)};
        const RayPacket<float> ray{o, target - o, 0.0f, 1e30f};
        HitPacket<float> h = no_hit(ray);
        BlobKind::intersect(s, 0, kind_id<BlobKind>, ray, h);
        // The line's distance from the segment (convex in the segment's parameter: golden search).
        const Vec3<double> od{o.x, o.y, o.z}, dd = normalize(Vec3<double>{ray.dir.x, ray.dir.y, ray.dir.z});
        const auto line_distance = [&](double w) {
            const Vec3<double> q = a + ab * w - od;
            return length(q - dd * dot(q, dd));
        };
        double lo = 0, hi = 1;
        for (int it = 0; it < 100; ++it) {
            const double m1 = lo + (hi - lo) * 0.382, m2 = lo + (hi - lo) * 0.618;
            (line_distance(m1) < line_distance(m2) ? hi : lo) = (line_distance(m1) < line_distance(m2) ? m2 : m1);
        }
        const double miss_by = line_distance((lo + hi) / 2) - rho;
        if (std::fabs(miss_by) <= 1e-3 * rho) continue;  // near tangents either answer is right
        if (miss_by > 0) {
            CHECK(h.kind == kMissKind);
            continue;
        }
        REQUIRE(h.kind != kMissKind);
        ++hits;
        const Vec3<float> p = point_at(ray.org, ray.dir, h.t);
        const Vec3<double> pd{p.x, p.y, p.z};
        CHECK(std::fabs(length(pd - nearest(pd)) - rho) <= 1e-5 * rho);
        if (dot(ab, ab) == 0) {  // the sphere's own t in double
            const Vec3<double> oc = od - a, rd{ray.dir.x, ray.dir.y, ray.dir.z};
            const double qa = dot(rd, rd), qb = dot(oc, rd), qc = dot(oc, oc) - rho * rho, disc = qb * qb - qa * qc;
            const double t = (-qb - std::sqrt(disc)) / qa;
            if (disc > 0.05 * qa * rho * rho) CHECK(std::fabs(h.t - t) <= 1e-5 * t);
        }
        const Vec3<float> n = BlobKind::normal<float>(s, 0, p, 0.0f, 0.0f);
        CHECK(dot(Vec3<double>{n.x, n.y, n.z}, normalize(pd - nearest(pd))) >= 1 - 1e-5);
    }
    CHECK(hits > 1000);
}

TEST_CASE("blob: one component is the sphere of radius r sqrt(1 - sqrt(T / s))") {
    const BlobSoA s = table_of(make_blob(0.5, {{{0, 0, 0}, 1.5, 2}}, Affine3::translate({0.2, 0.1, 0})));
    check_capsule(s, {0.2, 0.1, 0}, {0.2, 0.1, 0}, 1.5 * std::sqrt(1 - std::sqrt(0.5 / 2)), 61);
}

TEST_CASE("blob: one exponential component is the sphere of radius r sqrt(ln(s / (T (1 + cutoff))))") {
    const BlobSoA s = table_of(make_blob(0.5, {{{0, 0, 0}, 1.2, 2}}, Affine3::translate({0.2, 0.1, 0}), BlobFieldKind::exponential));
    check_capsule(s, {0.2, 0.1, 0}, {0.2, 0.1, 0}, 1.2 * std::sqrt(std::log(2 / (0.5 * (1 + kBlobCutoff)))), 64);
}

TEST_CASE("blob: a cylinder component is the capsule of the sphere's radius around its segment, for both fields") {
    BlobComponent c{{-0.8, -0.3, 0.1}, 1.0, 2};
    c.cylinder = true, c.end = {0.9, 0.4, -0.2};
    const Affine3 shift = Affine3::translate({0.2, 0.1, 0});
    const Vec3<double> a = shift.point(c.center), b = shift.point(c.end);
    check_capsule(table_of(make_blob(0.5, {c}, shift)), a, b, std::sqrt(1 - std::sqrt(0.5 / 2)), 65);
    check_capsule(table_of(make_blob(0.5, {c}, shift, BlobFieldKind::exponential)), a, b,
                  std::sqrt(std::log(2 / (0.5 * (1 + kBlobCutoff)))), 66);
}

TEST_CASE("exp_nonpositive: within kExpRelativeError of std::exp, and packets equal scalar bit for bit") {
    std::mt19937 rng(67);
    std::uniform_real_distribution<float> u(-87.0f, 0.0f);
    double worst = 0;
    std::vector<float> xs;
    for (int k = 0; k < 200000; ++k) xs.push_back(k < 1000 ? -float(k) * 1e-4f : u(rng));
    for (float x : xs) {
        const double ref = std::exp(double(x));
        worst = std::max(worst, std::fabs(double(exp_nonpositive(x)) - ref) / ref);
    }
    INFO("worst relative error ", worst);
    CHECK(worst <= kExpRelativeError);
    CHECK(exp_nonpositive(0.0f) == 1.0f);
    CHECK(exp_nonpositive(-104.0f) == 0.0f);
    CHECK(exp_nonpositive(-std::numeric_limits<float>::infinity()) == 0.0f);
    CHECK(exp_nonpositive(std::numeric_limits<float>::quiet_NaN()) == 0.0f);
    constexpr std::size_t w = simd::width_v<simd::floatv>;
    for (std::size_t i = 0; i + w <= xs.size(); i += w) {
        const simd::floatv e = exp_nonpositive(simd::floatv::load_unaligned(&xs[i]));
        for (std::size_t l = 0; l < w; ++l) REQUIRE(simd::get(e, l) == exp_nonpositive(xs[i + l]));
    }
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
    check_simd_matches_scalar(s, 71);
}

TEST_CASE("blob: SIMD equals scalar bit for bit for the exponential field and cylinder components") {
    BlobComponent bar{{-0.9, 0.8, 0}, 0.5, 1.5};
    bar.cylinder = true, bar.end = {0.9, 1.3, 0.2};
    const BlobSoA s = table_of(make_blob(0.6, {{{-0.7, 1, 0}, 0.8, 1}, {{0.7, 1, 0}, 0.8, 1}, bar, {{0, 1, -0.6}, 0.4, -0.8}},
                                         Affine3::rotate({1, 0, 1}, 25), BlobFieldKind::exponential));
    check_simd_matches_scalar(s, 74);
}

// The blob split into cells (each a row, traced brute force: the closest hit over rows) against
// the same blob as one cell: the same rays hit, at the same t to float rounding; every cell is
// small, and a component reaches only the cells near it.
void check_split(BlobFieldKind field, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<BlobComponent> comps;
    for (int k = 0; k < 400; ++k) {  // a slab of components, some negative, a few cylinders
        BlobComponent c{{u(rng) * 6, u(rng) * 0.6, u(rng) * 6}, 0.35 + 0.1 * u(rng), k % 7 == 3 ? -0.5 : 1.0};
        if (k % 5 == 1) c.cylinder = true, c.end = c.center + Vec3<double>{u(rng) * 0.6, u(rng) * 0.6, u(rng) * 0.6};
        comps.push_back(c);
    }
    const BlobPrimitive whole = make_blob(0.5, comps, Affine3::rotate({0, 1, 0}, 10), field);
    const std::vector<BlobPrimitive> cells = split_blob(whole);
    const BlobSoA one = table_of(whole), split = blob_table(cells, std::vector<std::int32_t>(cells.size(), 0));
    std::size_t listed = 0, held = 0;  // components listed, and the room the cells' lists hold
    for (const BlobPrimitive& c : cells) listed += c.components.size(), held += c.components.capacity();
    CHECK(held <= 2 * listed);  // memory follows what the cells list, not cells x the blob
    INFO("cells ", cells.size(), ", largest ", split.max_components, ", listed ", listed);
    // The exponential supports are about 3 radii: cells stop at twice that, with more components.
    const bool exponential = field == BlobFieldKind::exponential;
    CHECK(cells.size() >= (exponential ? 12u : 40u));
    CHECK(split.max_components <= (exponential ? 120 : 40));
    CHECK(listed <= 20 * comps.size());
    int hits = 0, disagree = 0;
    double worst = 0;
    for (int k = 0; k < 1500; ++k) {
        const Vec3<float> o{float(u(rng) * 8), 4.0f, float(u(rng) * 8)};
        const Vec3<float> target{float(u(rng) * 6), float(u(rng) * 0.5), float(u(rng) * 6)};
        const RayPacket<float> ray{o, target - o, 0.0f, 1e30f};
        HitPacket<float> a = no_hit(ray), b = no_hit(ray);
        BlobKind::intersect(one, 0, kKind, ray, a);
        for (std::size_t i = 0; i < split.count; ++i) BlobKind::intersect(split, i, kKind, ray, b);
        if ((a.kind == kMissKind) != (b.kind == kMissKind)) {
            ++disagree;
            continue;
        }
        if (a.kind == kMissKind) continue;
        ++hits;
        worst = std::max(worst, double(std::fabs(a.t - b.t)) / double(a.t));
    }
    INFO("hits ", hits, ", disagreements ", disagree, ", worst relative |t - t_one_cell| ", worst);
    CHECK(hits > 500);
    CHECK(disagree <= 2);  // grazing rays, where the rounding of two different sums decides
    CHECK(worst < 1e-5);
}

TEST_CASE("split_blob: cells give the hits of one cell, polynomial field") { check_split(BlobFieldKind::polynomial, 77); }
TEST_CASE("split_blob: cells give the hits of one cell, exponential field") { check_split(BlobFieldKind::exponential, 78); }

TEST_CASE("make_blob: bad components are refused") {
    const Affine3 id = Affine3::identity();
    CHECK_THROWS_AS(make_blob(0.5, {}, id), std::invalid_argument);
    CHECK_THROWS_AS(make_blob(0.5, {{{0, 0, 0}, 1, -1}}, id), std::invalid_argument);
    CHECK_THROWS_AS(make_blob(0.5, {{{0, 0, 0}, 0, 1}}, id), std::invalid_argument);
    CHECK_THROWS_AS(make_blob(0.0, {{{0, 0, 0}, 1, 1}}, id), std::invalid_argument);
    CHECK_THROWS_AS(make_blob(0.5, {{{0, 0, 0}, 1, 1}}, Affine3::scale({1, 0, 1})), std::invalid_argument);
    BlobComponent flat{{1, 2, 3}, 1, 1};
    flat.cylinder = true, flat.end = flat.center;  // a cylinder with coincident ends
    CHECK_THROWS_AS(make_blob(0.5, {flat}, id), std::invalid_argument);
    // An exponential component too weak to have a support.
    CHECK_THROWS_AS(make_blob(0.5, {{{0, 0, 0}, 1, 1}, {{1, 0, 0}, 1, 4e-5}}, id, BlobFieldKind::exponential),
                    std::invalid_argument);
    CHECK_NOTHROW(make_blob(0.5, {{{0, 0, 0}, 1, 1}, {{1, 0, 0}, 1, 4e-5}}, id));
}
