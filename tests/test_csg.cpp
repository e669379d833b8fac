// SPDX-License-Identifier: Apache-2.0
// tests/test_csg.cpp — CSG solids (src/geometry/csg.hpp): the event kernel against an
// independent double-precision oracle (all crossings sorted, the expression tree evaluated
// recursively from the sign of every leaf's Q at the midpoint of each span), known answers (a
// bite out of a sphere, a union without internal surfaces, box faces), occlusion agreeing with
// the closest hit, and SIMD == scalar bit for bit, hits and normals.
#include "src/geometry/registry.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

using namespace lanecast;
using namespace lanecast::test;

namespace {

const Affine3 kId = Affine3::identity();
constexpr std::int32_t kKind = kind_id<CsgKind>;

CsgNode op(CsgNode::Op o, std::vector<CsgNode> children) {
    CsgNode n;
    n.op = o;
    n.children = std::move(children);
    return n;
}
CsgNode sphere(const Vec3<double>& c, double r) {
    return csg_quadric(QuadricShape::ellipsoid, {r, r, r}, {}, Affine3::translate(c));
}
CsgNode cylinder(double r, const Affine3& m) { return csg_quadric(QuadricShape::cylinder, {r, 1, r}, {}, m); }

// POV-Ray's CSG demo: (box and sphere) minus three axis cylinders.
CsgNode demo() {
    using O = CsgNode::Op;
    return op(O::difference, {op(O::intersection, {csg_box({-1, -1, -1}, {1, 1, 1}, kId), sphere({0, 0, 0}, 1.35)}),
                              cylinder(0.55, kId), cylinder(0.55, Affine3::rotate({1, 0, 0}, 90)),
                              cylinder(0.55, Affine3::rotate({0, 0, 1}, 90))});
}
// Assorted expressions: a union of overlapping spheres, a bite, a lens of rotated ellipsoids, and
// a sphere cut by a half-space with a box subtracted.
std::vector<CsgNode> expressions() {
    using O = CsgNode::Op;
    std::vector<CsgNode> out;
    out.push_back(demo());
    out.push_back(op(O::union_, {sphere({-0.5, 0, 0}, 1), sphere({0.6, 0.2, 0}, 0.8), sphere({0, 0.9, 0.3}, 0.5)}));
    out.push_back(op(O::difference, {sphere({0, 0, 0}, 1), sphere({0.9, 0.3, -0.2}, 0.7)}));
    out.push_back(op(O::intersection,
                     {csg_quadric(QuadricShape::ellipsoid, {1.4, 0.6, 0.9}, {}, Affine3::rotate({0, 1, 1}, 35)),
                      csg_quadric(QuadricShape::ellipsoid, {0.7, 1.3, 0.8}, {}, Affine3::translate({0.3, 0, 0}))}));
    out.push_back(op(O::difference, {op(O::intersection, {sphere({0, 0, 0}, 1.2), csg_half_space({0, 0.3, 0}, {0.2, 1, 0.1}, kId)}),
                                     csg_box({-0.3, -2, -0.3}, {0.3, 0, 0.3}, Affine3::rotate({0, 1, 0}, 20))}));
    // Tori: a ring with a box cut out of it, and a tilted ring united with a sphere through its hole.
    out.push_back(op(O::difference, {csg_torus(1, 0.35, Affine3::rotate({1, 0, 0}, 60)),
                                     csg_box({0, -1, -2}, {2, 1, 2}, Affine3::rotate({0, 1, 0}, 15))}));
    out.push_back(op(O::union_, {csg_torus(1.1, 0.3, Affine3::rotate({1, 0.5, 0}, 40)), sphere({0, 0, 0}, 0.6)}));
    return out;
}

// ---- the oracle: double precision, sorting, recursive evaluation --------------------------------

struct LeafD {
    double c[10];
    Vec3<double> center;
    bool box = false, torus = false;
    double rows[9];
    double rho = 0;
};
// The leaves as stored (float coefficients widened), so oracle and kernel see the same surfaces.
std::vector<LeafD> stored_leaves(const CsgSoA& s) {
    std::vector<LeafD> out(s.leaves.count);
    for (std::size_t i = 0; i < out.size(); ++i) {
        const QuadricSoA& q = s.leaves;
        const std::array<float, 10> c = q.coefficients(i);
        for (std::size_t k = 0; k < 10; ++k) out[i].c[k] = c[k];
        const Vec3<float> center = q.center(i);
        out[i].center = {center.x, center.y, center.z};
        out[i].box = s.leaf_solid[i] == kCsgBox;
        out[i].torus = s.leaf_solid[i] == kCsgTorus;
        out[i].rho = s.torus_rho[i];
        const float r[9] = {s.frame_r0x[i], s.frame_r0y[i], s.frame_r0z[i], s.frame_r1x[i], s.frame_r1y[i],
                            s.frame_r1z[i], s.frame_r2x[i], s.frame_r2y[i], s.frame_r2z[i]};
        for (int k = 0; k < 9; ++k) out[i].rows[k] = r[k];
    }
    return out;
}
double q_value(const LeafD& l, const Vec3<double>& w) {
    const Vec3<double> p = w - l.center;
    const double* c = l.c;
    return c[0] * p.x * p.x + c[1] * p.y * p.y + c[2] * p.z * p.z + c[3] * p.x * p.y + c[4] * p.x * p.z + c[5] * p.y * p.z +
           c[6] * p.x + c[7] * p.y + c[8] * p.z + c[9];
}
// A box leaf's frame coordinates u = R (w - centre).
Vec3<double> box_frame(const LeafD& l, const Vec3<double>& w) {
    const Vec3<double> f = w - l.center;
    const double* r = l.rows;
    return {r[0] * f.x + r[1] * f.y + r[2] * f.z, r[3] * f.x + r[4] * f.y + r[5] * f.z, r[6] * f.x + r[7] * f.y + r[8] * f.z};
}
// A torus leaf's distance-like function in its unit frame: negative inside the tube.
double torus_g(const LeafD& l, const Vec3<double>& w) {
    const Vec3<double> x = box_frame(l, w);
    const double q = std::sqrt(x.x * x.x + x.z * x.z) - 1;
    return q * q + x.y * x.y - l.rho * l.rho;
}
bool leaf_inside(const LeafD& l, const Vec3<double>& w) {
    if (l.torus) return torus_g(l, w) <= 0;
    if (!l.box) return q_value(l, w) <= 0;
    const Vec3<double> u = box_frame(l, w);
    return std::max({std::fabs(u.x), std::fabs(u.y), std::fabs(u.z)}) <= 1;
}
// A leaf's boundary crossings along o + t d: a box's slab entry and exit, or the roots of Q
// (double, textbook with the linear case: the oracle needs no stability beyond double's for
// these well-scaled scenes).
void q_roots(const LeafD& l, const Vec3<double>& o, const Vec3<double>& d, std::vector<double>& out) {
    if (l.torus) {  // sign changes of g over 4000 samples of t in (0, 20], each bisected
        const int n = 4000;
        double prev_t = 0, prev = torus_g(l, o);
        for (int k = 1; k <= n; ++k) {
            const double t = 20.0 * k / n, v = torus_g(l, o + d * t);
            if ((v > 0) != (prev > 0)) {
                double lo = prev_t, hi = t;
                for (int it = 0; it < 60; ++it) {
                    const double mid = (lo + hi) / 2;
                    ((torus_g(l, o + d * mid) > 0) == (prev > 0) ? lo : hi) = mid;
                }
                out.push_back((lo + hi) / 2);
            }
            prev_t = t, prev = v;
        }
        return;
    }
    if (l.box) {
        const Vec3<double> uo = box_frame(l, o), ud = box_frame(l, o + d) - uo;
        double lo = -1e300, hi = 1e300;
        for (const auto& [a, b] : {std::pair{uo.x, ud.x}, std::pair{uo.y, ud.y}, std::pair{uo.z, ud.z}}) {
            if (b == 0) {
                if (std::fabs(a) > 1) return;
                continue;
            }
            const double t0 = (-1 - a) / b, t1 = (1 - a) / b;
            lo = std::max(lo, std::min(t0, t1));
            hi = std::min(hi, std::max(t0, t1));
        }
        if (lo < hi) out.push_back(lo), out.push_back(hi);
        return;
    }
    const double q0 = q_value(l, o), q1 = q_value(l, o + d), qm = q_value(l, o - d);
    const double a = (q1 + qm) / 2 - q0, b = (q1 - qm) / 2, c = q0;  // Q(t) = a t^2 + b t + c exactly for a quadratic
    if (std::fabs(a) < 1e-14 * (std::fabs(b) + std::fabs(c))) {
        if (b != 0) out.push_back(-c / b);
        return;
    }
    const double disc = b * b - 4 * a * c;
    if (disc <= 0) return;
    const double r = std::sqrt(disc), qq = -0.5 * (b + std::copysign(r, b));
    out.push_back(qq / a);
    out.push_back(c / qq);
}
// The tree's value at point w; leaves are numbered in depth-first order (make_csg's order).
bool inside(const CsgNode& n, const std::vector<LeafD>& leaves, std::size_t& next, const Vec3<double>& w) {
    if (n.op == CsgNode::Op::leaf) return leaf_inside(leaves[next++], w);
    if (n.op == CsgNode::Op::complement) return !inside(n.children.front(), leaves, next, w);
    bool v = false;
    for (std::size_t c = 0; c < n.children.size(); ++c) {
        const bool x = inside(n.children[c], leaves, next, w);  // every child consumes its leaves
        if (c == 0) v = x;
        else if (n.op == CsgNode::Op::union_) v = v || x;
        else if (n.op == CsgNode::Op::intersection) v = v && x;
        else v = v && !x;
    }
    return v;
}
bool oracle_first(const CsgNode& root, const std::vector<LeafD>& leaves, const Vec3<double>& o, const Vec3<double>& d,
                  double& t_hit) {
    std::vector<double> ts;
    for (const LeafD& l : leaves) q_roots(l, o, d, ts);
    ts.erase(std::remove_if(ts.begin(), ts.end(), [](double t) { return !(t > 0) || !std::isfinite(t); }), ts.end());
    std::sort(ts.begin(), ts.end());
    const auto state = [&](double t) {
        std::size_t next = 0;
        return inside(root, leaves, next, o + d * t);
    };
    double prev_t = 0;
    bool prev = state(ts.empty() ? 1.0 : ts.front() / 2);
    for (std::size_t k = 0; k < ts.size(); ++k) {
        const double after = k + 1 < ts.size() ? (ts[k] + ts[k + 1]) / 2 : ts[k] + 1;
        const bool now = state(after);
        if (now != prev) {
            t_hit = ts[k];
            return true;
        }
        prev = now, prev_t = ts[k];
    }
    (void)prev_t;
    return false;
}

CsgSoA table_of_one(const CsgNode& n) { return csg_table({make_csg(n)}, {0}); }

RaySoA random_rays(std::uint32_t seed, std::size_t n) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1, 1);
    RaySoA r;
    r.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3<float> o{u(rng) * 5, u(rng) * 5, u(rng) * 5};
        const Vec3<float> target{u(rng) * 1.3f, u(rng) * 1.3f, u(rng) * 1.3f};
        r.set(i, o, normalize(target - o), 0.0f, 1e30f);
    }
    return r;
}

}  // namespace

TEST_CASE("csg: the event kernel finds the double oracle's first surface crossing") {
    const std::vector<CsgNode> all = expressions();
    for (std::size_t e = 0; e < all.size(); ++e) {
        INFO("expression ", e);
        const CsgSoA s = table_of_one(all[e]);
        const std::vector<LeafD> leaves = stored_leaves(s);
        const RaySoA rays = random_rays(50 + std::uint32_t(e), 20000);
        int hits = 0, disagree = 0;
        std::vector<double> errors;
        for (std::size_t i = 0; i < rays.count; ++i) {
            const RayPacket<float> ray = load_rays<float>(rays, i);
            HitPacket<float> h = no_hit(ray);
            CsgKind::intersect(s, 0, kind_id<CsgKind>, ray, h);
            double t_ref = 0;
            const bool ref = oracle_first(all[e], leaves, {ray.org.x, ray.org.y, ray.org.z}, {ray.dir.x, ray.dir.y, ray.dir.z}, t_ref);
            const bool got = h.kind != kMissKind;
            if (got != ref) {
                ++disagree;
                continue;
            }
            if (!got) continue;
            ++hits;
            errors.push_back(std::fabs(h.t - t_ref) / t_ref);
        }
        std::sort(errors.begin(), errors.end());
        const double worst = errors.empty() ? 0 : errors.back();
        const double p999 = errors.empty() ? 0 : errors[errors.size() * 999 / 1000];
        INFO("hits ", hits, ", disagreements ", disagree, ", relative t error: 99.9 % ", p999, ", worst ", worst);
        CHECK(hits > 2000);
        CHECK(disagree <= 2);  // rays through a shared edge or a tangent point within rounding
        // Float roots: ~1e-7 relative, except near a tangent, where t moves with the square root
        // of a surface's rounding (a grazing hit is ill-conditioned in any precision-limited solver).
        CHECK(p999 < 1e-5);
        CHECK(worst < 2e-3);
    }
}

TEST_CASE("csg: known answers — a bite, a union without internal surfaces, box faces") {
    using O = CsgNode::Op;
    // A unit sphere minus a sphere of radius 0.5 at (1, 0, 0): along -x from x = 3 the first
    // surface is the bite's bottom at x = 0.5, whose outward normal points +x (out of the solid,
    // into the bite), the negated normal of the subtracted sphere.
    const CsgSoA bite = table_of_one(op(O::difference, {sphere({0, 0, 0}, 1), sphere({1, 0, 0}, 0.5)}));
    const RayPacket<float> r1{{3, 0, 0}, {-1, 0, 0}, 0.0f, 1e30f};
    HitPacket<float> h1 = no_hit(r1);
    CsgKind::intersect(bite, 0, kind_id<CsgKind>, r1, h1);
    REQUIRE(h1.kind != kMissKind);
    CHECK(h1.t == doctest::Approx(2.5).epsilon(1e-6));
    const Vec3<float> n1 = CsgKind::normal<float>(bite, 0, point_at(r1.org, r1.dir, h1.t), h1.u, h1.v);
    CHECK(n1.x == doctest::Approx(1.0).epsilon(1e-6));
    // Two overlapping spheres: from inside the first the ray leaves the union at the second's far
    // side (x = 1.6), not where it leaves the first (x = 1).
    const CsgSoA both = table_of_one(op(O::union_, {sphere({0, 0, 0}, 1), sphere({1, 0, 0}, 0.6)}));
    const RayPacket<float> r2{{0, 0, 0}, {1, 0, 0}, 0.0f, 1e30f};
    HitPacket<float> h2 = no_hit(r2);
    CsgKind::intersect(both, 0, kind_id<CsgKind>, r2, h2);
    REQUIRE(h2.kind != kMissKind);
    CHECK(h2.t == doctest::Approx(1.6).epsilon(1e-6));
    // A box rotated 30 degrees about y: the ray down the y axis hits its top face, normal +y; a
    // ray along the rotated x axis hits the face x = -1 with the rotated -x normal.
    const Affine3 rot = Affine3::rotate({0, 1, 0}, 30);
    const CsgSoA box = table_of_one(csg_box({-1, -0.5, -2}, {1, 0.5, 2}, rot));
    const RayPacket<float> r3{{0.1f, 5, 0.2f}, {0, -1, 0}, 0.0f, 1e30f};
    HitPacket<float> h3 = no_hit(r3);
    CsgKind::intersect(box, 0, kind_id<CsgKind>, r3, h3);
    REQUIRE(h3.kind != kMissKind);
    CHECK(h3.t == doctest::Approx(4.5).epsilon(1e-6));
    CHECK(CsgKind::normal<float>(box, 0, point_at(r3.org, r3.dir, h3.t), h3.u, h3.v).y == doctest::Approx(1.0).epsilon(1e-6));
    const Vec3<double> ax = rot.vector({1, 0, 0});
    const RayPacket<float> r4{{float(-4 * ax.x), 0, float(-4 * ax.z)}, {float(ax.x), 0, float(ax.z)}, 0.0f, 1e30f};
    HitPacket<float> h4 = no_hit(r4);
    CsgKind::intersect(box, 0, kind_id<CsgKind>, r4, h4);
    REQUIRE(h4.kind != kMissKind);
    CHECK(h4.t == doctest::Approx(3.0).epsilon(1e-5));
    const Vec3<float> n4 = CsgKind::normal<float>(box, 0, point_at(r4.org, r4.dir, h4.t), h4.u, h4.v);
    CHECK(n4.x == doctest::Approx(-ax.x).epsilon(1e-5));
    CHECK(n4.z == doctest::Approx(-ax.z).epsilon(1e-5));
    // t_max bounds the search: the same ray stopped short of the face finds nothing.
    HitPacket<float> h5 = no_hit(r4);
    h5.t = 2.9f;
    CsgKind::intersect(box, 0, kind_id<CsgKind>, r4, h5);
    CHECK(h5.kind == kMissKind);
}

TEST_CASE("csg: a box leaf's entry face is met where its bounds coincide with it (the cut starts before it)") {
    // Camera rays at an axis-aligned box's front face z = 0.8: the kernel cuts each ray to the
    // box's bounds and takes the leaf states where the cut starts, so a cut that rounds past the
    // entry face would meet the exit face (z = 1.6) instead.
    const CsgSoA box = table_of_one(csg_box({-0.3, 0, 0.8}, {0.5, 1.4, 1.6}, kId));
    const Vec3<float> eye{0, 4.5f, -8};
    int wrong = 0, rays = 0;
    for (int iy = 0; iy < 200; ++iy)
        for (int ix = 0; ix < 200; ++ix) {
            const Vec3<float> target{-0.29f + 0.78f * float(ix) / 199, 0.01f + 1.38f * float(iy) / 199, 0.8f};
            const RayPacket<float> ray{eye, normalize(target - eye), 0.0f, 1e30f};
            HitPacket<float> h = no_hit(ray);
            CsgKind::intersect(box, 0, kind_id<CsgKind>, ray, h);
            ++rays;
            const float z = ray.org.z + h.t * ray.dir.z;
            if (h.kind == kMissKind || std::fabs(z - 0.8f) > 1e-4f) ++wrong;
        }
    INFO(wrong, " of ", rays, " rays missed the entry face");
    CHECK(wrong == 0);
}

TEST_CASE("csg: SIMD equals scalar float bit for bit on adversarial rays (hits, contract, occlusion, normals)") {
    const std::vector<CsgNode> all = expressions();
    for (std::size_t e = 0; e < all.size(); ++e) {
        INFO("expression ", e);
        const CsgSoA s = table_of_one(all[e]);
        const Bounds3f b = CsgKind::bounds(s, 0);
        const Vec3<float> mid = (b.lo + b.hi) * 0.5f;
        const RayTarget target{mid, 0.5f * length(b.hi - b.lo), [b](Rng& rng) {
                                   return Vec3<float>{float(rng.uniform(b.lo.x, b.hi.x)), float(rng.uniform(b.lo.y, b.hi.y)),
                                                      float(rng.uniform(b.lo.z, b.hi.z))};
                               }};
        const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { CsgKind::intersect(s, 0, kKind, ray, hit); };
        const auto occluded = [&](const auto& ray, std::size_t) { return CsgKind::occluded(s, 0, ray); };
        check_packets_match_scalar(target, {80ull + e}, kKind, kernel, occluded, 5000);
        check_occlusion_and_normals(target, 90 + e, kKind, kernel, occluded,
                                    [&](const auto& p, const auto& prim, const auto& u, const auto& v) {
                                        return CsgKind::normal(s, prim, p, u, v);
                                    });
    }
}

TEST_CASE("make_csg: unbounded, empty, crowded and too deep solids are refused") {
    using O = CsgNode::Op;
    CHECK_THROWS_AS(make_csg(op(O::union_, {sphere({0, 0, 0}, 1), csg_half_space({0, 0, 0}, {0, 1, 0}, kId)})),
                    std::invalid_argument);
    CHECK_THROWS_AS(make_csg(op(O::difference, {cylinder(1, kId), sphere({0, 0, 0}, 1)})), std::invalid_argument);
    CHECK_THROWS_AS(make_csg(op(O::intersection, {sphere({0, 0, 0}, 1), sphere({5, 0, 0}, 1)})), std::invalid_argument);
    CHECK_NOTHROW(make_csg(op(O::intersection, {cylinder(1, kId), sphere({0, 0, 0}, 2)})));
    // The inverse of a bounded solid is unbounded; inside an intersection it subtracts.
    CHECK_THROWS_AS(make_csg(op(O::complement, {sphere({0, 0, 0}, 1)})), std::invalid_argument);
    CHECK_NOTHROW(make_csg(op(O::intersection, {sphere({0, 0, 0}, 1), op(O::complement, {sphere({1, 0, 0}, 1)})})));
    // More than kCsgPieceLeaves leaves whose boxes share a point: refused; that many, accepted.
    std::vector<CsgNode> crowd(kCsgPieceLeaves + 1, sphere({0, 0, 0}, 1));
    CHECK_THROWS_AS(make_csg(op(O::union_, crowd)), std::invalid_argument);
    crowd.pop_back();
    CHECK_NOTHROW(make_csg(op(O::union_, crowd)));
    // More than kMaxCsgLeaves leaves, apart: refused.
    std::vector<CsgNode> many;
    for (int k = 0; k <= kMaxCsgLeaves; ++k) many.push_back(sphere({3.0 * k, 0, 0}, 1));
    CHECK_THROWS_AS(make_csg(op(O::union_, many)), std::invalid_argument);
    many.pop_back();
    CHECK_NOTHROW(make_csg(op(O::union_, many)));
    // Alternating operations nest without flattening: deeper than kCsgMaxDepth is refused.
    CsgNode deep = sphere({0, 0, 0}, 1);
    for (int level = 0; level < kCsgMaxDepth; ++level)
        deep = op(level % 2 ? O::union_ : O::intersection, {deep, sphere({0.01 * level, 0, 0}, 1)});
    CHECK_THROWS_AS(make_csg(deep), std::invalid_argument);
}

namespace {
// A cube with per_axis^3 spheres on a jittered grid subtracted: each sphere overlaps its
// neighbours', and the rays meet a few dozen of them at most.
CsgNode swiss_cheese(int per_axis, std::uint32_t seed) {
    using O = CsgNode::Op;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-0.25, 0.25);
    const double step = 2.0 / per_axis;
    std::vector<CsgNode> children{csg_box({-1, -1, -1}, {1, 1, 1}, kId)};
    for (int i = 0; i < per_axis; ++i)
        for (int j = 0; j < per_axis; ++j)
            for (int k = 0; k < per_axis; ++k) {
                const Vec3<double> c{-1 + step * (i + 0.5 + jitter(rng)), -1 + step * (j + 0.5 + jitter(rng)),
                                     -1 + step * (k + 0.5 + jitter(rng))};
                children.push_back(sphere(c, step * (0.35 + 0.2 * (jitter(rng) + 0.25))));
            }
    return op(O::difference, children);
}
// The fraction of the kernel's oracle disagreements, and the hits, over `count` rays.
void check_against_oracle(const CsgNode& n, std::uint32_t seed, std::size_t count, int min_hits) {
    const CsgSoA s = table_of_one(n);
    const std::vector<LeafD> leaves = stored_leaves(s);
    const RaySoA rays = random_rays(seed, count);
    int hits = 0, disagree = 0, far = 0;
    for (std::size_t i = 0; i < rays.count; ++i) {
        const RayPacket<float> ray = load_rays<float>(rays, i);
        HitPacket<float> h = no_hit(ray);
        CsgKind::intersect(s, 0, kKind, ray, h);
        double t_ref = 0;
        const bool ref = oracle_first(n, leaves, {ray.org.x, ray.org.y, ray.org.z}, {ray.dir.x, ray.dir.y, ray.dir.z}, t_ref);
        if ((h.kind != kMissKind) != ref) {
            ++disagree;
            continue;
        }
        if (!ref) continue;
        ++hits;
        if (std::fabs(h.t - t_ref) > 1e-4 * t_ref) ++far;
    }
    INFO("hits ", hits, ", disagreements ", disagree, ", off by more than 1e-4: ", far);
    CHECK(hits >= min_hits);
    CHECK(disagree <= 2);
    CHECK(far <= 2);
}
}  // namespace

TEST_CASE("csg: 1,000 spheres subtracted from a box, against the oracle and SIMD == scalar") {
    const CsgNode cheese = swiss_cheese(10, 7);
    check_against_oracle(cheese, 61, 4000, 2500);
    const CsgSoA s = table_of_one(cheese);
    CHECK(s.leaf_count[0] == 1001);
    const Bounds3f b = CsgKind::bounds(s, 0);
    const RayTarget target{(b.lo + b.hi) * 0.5f, 0.5f * length(b.hi - b.lo), [b](Rng& rng) {
                               return Vec3<float>{float(rng.uniform(b.lo.x, b.hi.x)), float(rng.uniform(b.lo.y, b.hi.y)),
                                                  float(rng.uniform(b.lo.z, b.hi.z))};
                           }};
    // Incoherent packets meet more than kCsgPieceLeaves leaves together: pieces and lanes one at
    // a time, with the one-pass hits bit for bit.
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { CsgKind::intersect(s, 0, kKind, ray, hit); };
    const auto occluded = [&](const auto& ray, std::size_t) { return CsgKind::occluded(s, 0, ray); };
    check_packets_match_scalar(target, {83ull}, kKind, kernel, occluded, 5000);
}

TEST_CASE("csg: a ray keeps state for the leaves near it only (the program of its piece)") {
    const CsgSoA s = table_of_one(swiss_cheese(10, 7));
    const RaySoA rays = random_rays(62, 2000);
    double slots = 0;
    int most = 0, far_kept = 0;
    for (std::size_t i = 0; i < rays.count; ++i) {
        const RayPacket<float> ray = load_rays<float>(rays, i);
        const Vec3<float> inv{1 / ray.dir.x, 1 / ray.dir.y, 1 / ray.dir.z};
        float lo = 0, hi = 1e30f;
        const float blo[3] = {s.bound_lo_x[0], s.bound_lo_y[0], s.bound_lo_z[0]};
        const float bhi[3] = {s.bound_hi_x[0], s.bound_hi_y[0], s.bound_hi_z[0]};
        csg_clip_to_box(ray.org, inv, blo, bhi, lo, hi);
        if (!(lo <= hi)) continue;
        CsgPieceProgram pc;
        const bool lane = true;
        CsgPruner<float> pruner{s, ray.org, inv, lo, hi, lane, pc};
        pruner.emit(s.node_begin[0] + s.node_count[0] - 1);
        // Every sphere kept is one whose box the ray meets: its centre within sqrt(3) of its
        // largest radius (0.12) of the ray's line.
        for (std::int32_t k = 0; k < pc.slots; ++k) {
            if (pc.leaf[k] == 0) continue;  // the cube
            const Vec3<float> c = s.leaves.center(static_cast<std::size_t>(pc.leaf[k])) - ray.org;
            const Vec3<float> off = c - ray.dir * dot(c, ray.dir);
            if (length(off) > 0.25f) ++far_kept;
        }
        slots += pc.slots;
        most = std::max(most, pc.slots);
        CHECK_FALSE(pc.overflow);
    }
    INFO("mean slots ", slots / 2000, ", most ", most, " of 1,001 leaves");
    CHECK(far_kept == 0);
    CHECK(slots / 2000 < 30);
    CHECK(most <= kCsgPieceLeaves);
}

TEST_CASE("csg: a ray along 300 spheres in a row is run in pieces, against the oracle") {
    using O = CsgNode::Op;
    std::vector<CsgNode> row;
    for (int k = 0; k < 300; ++k) row.push_back(sphere({-1.5 + 0.01 * k, 0.002 * std::sin(k), 0}, 0.006 + 0.001 * (k % 3)));
    const CsgNode n = op(O::difference, {csg_box({-1.6, -0.05, -0.05}, {1.6, 0.05, 0.05}, kId), op(O::union_, row)});
    const CsgSoA s = table_of_one(n);
    const std::vector<LeafD> leaves = stored_leaves(s);
    int wrong = 0, hits = 0;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1, 1);
    for (int i = 0; i < 400; ++i) {
        // Nearly along the row, from beyond either end: hundreds of leaves on one ray.
        const float side = i % 2 ? 1.0f : -1.0f;
        const Vec3<float> o{3 * side, 0.004f * u(rng), 0.004f * u(rng)};
        const Vec3<float> d = normalize(Vec3<float>{-side, 0.0005f * u(rng), 0.0005f * u(rng)});
        const RayPacket<float> ray{o, d, 0.0f, 1e30f};
        HitPacket<float> h = no_hit(ray);
        CsgKind::intersect(s, 0, kKind, ray, h);
        double t_ref = 0;
        const bool ref = oracle_first(n, leaves, {o.x, o.y, o.z}, {d.x, d.y, d.z}, t_ref);
        if ((h.kind != kMissKind) != ref || (ref && std::fabs(h.t - t_ref) > 1e-4 * t_ref)) ++wrong;
        hits += ref;
    }
    INFO(wrong, " wrong of 400, ", hits, " hits");
    CHECK(hits > 300);
    CHECK(wrong == 0);
}

TEST_CASE("csg: 4,000 leaves along 1 of a segment 400,000 long: pieces shrink until one lane's fits") {
    using O = CsgNode::Op;
    // Small spheres in a row along x from 0 to 1, and a sphere far away: the segment is 4e5 long,
    // so its first piece that holds at most kCsgPieceLeaves of the row is about 2^-25 of it.
    std::vector<CsgNode> row;
    for (int k = 0; k < 4000; ++k) row.push_back(sphere({2.5e-4 * k, 0, 0}, 1e-4));
    row.push_back(sphere({4e5, 0, 0}, 1000));
    const CsgSoA s = table_of_one(op(O::union_, row));
    int hits = 0;
    for (int i = 0; i < 16; ++i) {
        const RayPacket<float> ray{{-0.05f, 1e-5f * float(i % 4), -1e-5f * float(i / 4)}, {1, 0, 0}, 0.0f, 1e30f};
        HitPacket<float> h = no_hit(ray);
        CsgKind::intersect(s, 0, kKind, ray, h);
        // The first sphere, entered at x = -sqrt(r^2 - y^2 - z^2).
        const double yz2 = double(ray.org.y) * ray.org.y + double(ray.org.z) * ray.org.z;
        const double want = 0.05 - std::sqrt(1e-8 - yz2);
        if (h.kind != kMissKind && std::fabs(h.t - want) < 1e-6) ++hits;
    }
    CHECK(hits == 16);
}

TEST_CASE("csg: an inverse child subtracts — the same hits as the difference, bit for bit") {
    using O = CsgNode::Op;
    const std::vector<CsgNode> all = expressions();
    for (std::size_t e = 0; e < all.size(); ++e) {
        if (all[e].op != O::difference) continue;
        INFO("expression ", e);
        std::vector<CsgNode> meet{all[e].children.front()};
        for (std::size_t c = 1; c < all[e].children.size(); ++c) meet.push_back(op(O::complement, {all[e].children[c]}));
        const CsgNode inverted = op(O::intersection, meet);
        const CsgSoA a = table_of_one(all[e]), b = table_of_one(inverted);
        const RaySoA rays = random_rays(70 + std::uint32_t(e), 20000);
        int differ = 0, hits = 0;
        for (std::size_t i = 0; i < rays.count; ++i) {
            const RayPacket<float> ray = load_rays<float>(rays, i);
            HitPacket<float> ha = no_hit(ray), hb = no_hit(ray);
            CsgKind::intersect(a, 0, kKind, ray, ha);
            CsgKind::intersect(b, 0, kKind, ray, hb);
            hits += ha.kind != kMissKind;
            if (ha.kind != hb.kind || std::memcmp(&ha.t, &hb.t, sizeof ha.t) != 0 || ha.v != hb.v) ++differ;
        }
        CHECK(hits > 2000);
        CHECK(differ == 0);
        check_against_oracle(inverted, 90 + std::uint32_t(e), 3000, 300);
    }
}

TEST_CASE("make_csg: infinite cylinders whose axes cross bound their intersection without a box") {
    using O = CsgNode::Op;
    // Two and three crossed cylinders (Steinmetz solids), turned and moved as a whole: bounded
    // by the crossing pairs, their box within a few radii; parallel axes stay unbounded.
    const Affine3 place = then(Affine3::rotate({1, 2, 3}, 37), Affine3::translate({4, -2, 1}));
    const auto along = [&](const Affine3& r, double radius) {
        return csg_quadric(QuadricShape::cylinder, {radius, 1, radius}, {}, then(r, place));
    };
    const CsgNode two = op(O::intersection, {along(kId, 0.5), along(Affine3::rotate({1, 0, 0}, 90), 0.5)});
    const CsgNode three = op(O::intersection, {along(kId, 0.5), along(Affine3::rotate({1, 0, 0}, 90), 0.5),
                                               along(Affine3::rotate({0, 0, 1}, 90), 0.5)});
    for (const CsgNode* n : {&two, &three}) {
        const CsgPrimitive p = make_csg(*n);
        const Vec3<float> size = p.bounds.hi - p.bounds.lo;
        CHECK(std::max({size.x, size.y, size.z}) < 3.01f);  // radius 0.5: the axis segment 2 (0.5 + 0.5) / sin 90 long, grown by 0.5
        // The same solid with a generous box: the same hits.
        std::vector<CsgNode> with_box = n->children;
        with_box.push_back(csg_box({-10, -10, -10}, {10, 10, 10}, place));
        const CsgSoA a = table_of_one(*n), b = table_of_one(op(O::intersection, with_box));
        const RaySoA rays = random_rays(77, 20000);
        std::size_t differ = 0, hits = 0;
        for (std::size_t i = 0; i < rays.count; ++i) {
            RayPacket<float> ray = load_rays<float>(rays, i);
            ray.org = ray.org * 0.5f + Vec3<float>{4, -2, 1};  // about the placed solid
            HitPacket<float> ha = no_hit(ray), hb = no_hit(ray);
            CsgKind::intersect(a, 0, kind_id<CsgKind>, ray, ha);
            CsgKind::intersect(b, 0, kind_id<CsgKind>, ray, hb);
            hits += ha.kind == kind_id<CsgKind>;
            differ += (ha.kind == kind_id<CsgKind>) != (hb.kind == kind_id<CsgKind>) ||
                      (ha.kind == kind_id<CsgKind> && std::abs(ha.t - hb.t) > 1e-5f * (1 + std::abs(hb.t)));
        }
        INFO("hits " << hits << ", differ " << differ);
        CHECK(hits > 500);
        CHECK(differ == 0);
    }
    CHECK_THROWS_AS(make_csg(op(O::intersection, {along(kId, 0.5), along(Affine3::translate({0.2, 0, 0}), 0.5)})),
                    std::invalid_argument);
}
