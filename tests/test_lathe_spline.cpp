// SPDX-License-Identifier: Apache-2.0
// tests/test_lathe_spline.cpp — spline lathes (src/geometry/lathe_spline.hpp, make_spline_lathe):
// straight splines against the polyline lathe, a curved Bézier vase against a fine tessellation
// of itself, hit points on the surface for rays of every slope down to horizontal, a ray along
// the axis, no crack at joints, SIMD == scalar float bit for bit, and construction errors. The
// first crossing of near-horizontal and steep rays against an independent oracle: T-SL1
// (tests/hard/test_hard_lathe_spline.cpp).
#include "src/geometry/registry.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

using namespace lanecast;
using namespace lanecast::test;

namespace {

using Profile = std::vector<std::pair<double, double>>;
constexpr std::int32_t kKind = kind_id<LatheKind>;

// A vase: two Bézier segments from the axis at y = -1 to r = 0.4 at y = 1.2, joined smoothly.
const Profile kVase = {{0, -1}, {0.9, -1}, {1.1, -0.2}, {0.7, 0.2}, {0.7, 0.2}, {0.3, 0.6}, {0.2, 1.0}, {0.4, 1.2}};

template <class V = float>
HitPacket<V> trace_one(const LatheSoA& s, Vec3<double> o, Vec3<double> d) {
    using S = simd::scalar_t<V>;
    const RayPacket<V> ray{{V(S(o.x)), V(S(o.y)), V(S(o.z))}, {V(S(d.x)), V(S(d.y)), V(S(d.z))}, V(0), V(S(1e30))};
    HitPacket<V> h = no_hit(ray);
    intersect_lathe(s, 0, kKind, ray, h);
    CHECK(simd::all(simd::mask_eq(hit_lanes(h), occluded_lathe(s, 0, ray))));
    return h;
}

// The stored Bézier segments of a spline lathe, in double: (r, y) at s, and the point's
// distance from the profile curve in the meridian plane (by dense sampling and Newton).
struct StoredCurve {
    std::vector<std::array<double, 8>> segs;  // r0..r3, y0..y3
    explicit StoredCurve(const LatheSoA& s) {
        for (std::size_t e = 0; e < s.segment_total; ++e)
            segs.push_back({s.seg_ctrl_r[0][e], s.seg_ctrl_r[1][e], s.seg_ctrl_r[2][e], s.seg_ctrl_r[3][e],
                            s.seg_ctrl_y[0][e], s.seg_ctrl_y[1][e], s.seg_ctrl_y[2][e], s.seg_ctrl_y[3][e]});
    }
    static double bez(const double* b, double t) {
        const double u = 1 - t;
        return u * u * u * b[0] + 3 * u * u * t * b[1] + 3 * u * t * t * b[2] + t * t * t * b[3];
    }
    double distance(double rho, double y) const {
        double best = 1e30;
        for (const auto& g : segs) {
            double bs = 0, bd = 1e30;
            for (int k = 0; k <= 400; ++k) {
                const double t = k / 400.0, dr = std::fabs(bez(&g[0], t)) - rho, dy = bez(&g[4], t) - y;
                if (dr * dr + dy * dy < bd) bd = dr * dr + dy * dy, bs = t;
            }
            // Golden-section refinement of the squared distance about the best sample.
            double lo = std::max(0.0, bs - 1.0 / 400), hi = std::min(1.0, bs + 1.0 / 400);
            for (int it = 0; it < 80; ++it) {
                const double a = lo + (hi - lo) * 0.382, b = lo + (hi - lo) * 0.618;
                const auto f = [&](double t) {
                    const double dr = std::fabs(bez(&g[0], t)) - rho, dy = bez(&g[4], t) - y;
                    return dr * dr + dy * dy;
                };
                if (f(a) < f(b)) hi = b;
                else lo = a;
            }
            const double t = 0.5 * (lo + hi), dr = std::fabs(bez(&g[0], t)) - rho, dy = bez(&g[4], t) - y;
            best = std::min(best, std::sqrt(dr * dr + dy * dy));
        }
        return best;
    }
    // A polyline of n points per segment along the stored curve.
    Profile polyline(int n) const {
        Profile p;
        for (const auto& g : segs)
            for (int k = p.empty() ? 0 : 1; k <= n; ++k) p.push_back({std::fabs(bez(&g[0], k / double(n))), bez(&g[4], k / double(n))});
        return p;
    }
};

}  // namespace

TEST_CASE("spline lathes: straight splines are the polyline lathe") {
    // Collinear points read by every spline give the cone frustum r = 0.5 + 0.25 (y + 1).
    const Profile line = {{0.5, -1}, {0.75, 0}, {1.0, 1}, {1.25, 2}};
    const LatheSoA poly = lathe_table({make_lathe({{0.75, 0}, {1.0, 1}}, Affine3::identity())}, {0});
    const LatheSoA quad = lathe_table({make_spline_lathe({{0.5, -1}, {0.75, 0}, {1.0, 1}}, ProfileSpline::quadratic, Affine3::identity())}, {0});
    const LatheSoA cub = lathe_table({make_spline_lathe(line, ProfileSpline::cubic, Affine3::identity())}, {0});
    const LatheSoA bez = lathe_table(
        {make_spline_lathe({{0.75, 0}, {0.75 + 0.25 / 3, 1.0 / 3}, {0.75 + 0.5 / 3, 2.0 / 3}, {1.0, 1}}, ProfileSpline::bezier,
                           Affine3::identity())},
        {0});
    Rng rng(71);
    int compared = 0;
    for (int n = 0; n < 4000; ++n) {
        const Vec3<double> o{rng.uniform(-3, 3), rng.uniform(-2, 3), rng.uniform(-3, 3)};
        const Vec3<double> aim{rng.uniform(-1, 1), rng.uniform(0.05f, 0.95f), rng.uniform(-1, 1)};
        const Vec3<double> d = normalize(aim - o);
        const HitPacket<float> ref = trace_one(poly, o, d);
        for (const LatheSoA* s : {&quad, &cub, &bez}) {
            const HitPacket<float> h = trace_one(*s, o, d);
            CHECK(bool(hit_lanes(h)) == bool(hit_lanes(ref)));
            if (hit_lanes(h) && hit_lanes(ref)) {
                CHECK(double(h.t) == doctest::Approx(double(ref.t)).epsilon(1e-5));
                CHECK(double(h.u) == doctest::Approx(double(ref.u)).epsilon(1e-4));
                CHECK(double(h.v) == doctest::Approx(double(ref.v)).epsilon(1e-4));
                ++compared;
            }
        }
    }
    CHECK(compared > 3000);
}

TEST_CASE("spline lathes: a curved vase agrees with a fine tessellation of itself, and hits lie on the curve") {
    const LatheSoA s = lathe_table({make_spline_lathe(kVase, ProfileSpline::bezier, Affine3::identity())}, {0});
    const StoredCurve curve(s);
    const LatheSoA fine = lathe_table({make_lathe(curve.polyline(2000), Affine3::identity())}, {0});
    Rng rng(73);
    int agree = 0, disagree = 0, off_surface = 0;
    double worst = 0;
    for (int n = 0; n < 4000; ++n) {
        const Vec3<double> o{rng.uniform(-4, 4), rng.uniform(-3, 3), rng.uniform(-4, 4)};
        const Vec3<double> aim{rng.uniform(-0.8f, 0.8f), rng.uniform(-0.9f, 1.1f), rng.uniform(-0.8f, 0.8f)};
        const Vec3<double> d = normalize(aim - o);
        const HitPacket<float> h = trace_one(s, o, d), ref = trace_one(fine, o, d);
        if (bool(hit_lanes(h)) != bool(hit_lanes(ref))) {
            // Only within the tessellation's chord error of a silhouette.
            ++disagree;
            continue;
        }
        if (!hit_lanes(h)) continue;
        ++agree;
        const Vec3<double> p = o + d * double(h.t);
        const double dist = curve.distance(std::hypot(p.x, p.z), p.y);
        worst = std::max(worst, dist);
        off_surface += dist > 2e-6;
        CHECK(double(h.t) == doctest::Approx(double(ref.t)).epsilon(1e-4));
    }
    MESSAGE("agree " << agree << ", disagree " << disagree << ", worst distance " << worst);
    CHECK(agree > 1500);
    CHECK(disagree <= 4);
    CHECK(off_surface == 0);
}

TEST_CASE("spline lathes: rays of every slope down to horizontal hit on the surface") {
    // The first crossing's t against an independent oracle: tests/hard/test_hard_lathe_spline.cpp.
    const LatheSoA s = lathe_table({make_spline_lathe(kVase, ProfileSpline::bezier, Affine3::identity())}, {0});
    const StoredCurve curve(s);
    Rng rng(79);
    int hits = 0, off_surface = 0;
    for (const double slope : {0.0, 1e-9, -1e-7, 1e-5, -1e-3, 0.05, -0.3, 0.9, 1.0, 3.0, -20.0}) {
        for (int n = 0; n < 600; ++n) {
            const double phi = rng.uniform(0, 6.2831853f), y = rng.uniform(-0.95f, 1.15f), off = rng.uniform(-0.6f, 0.6f);
            // From far outside toward the axis (offset sideways by `off`), rising by `slope` per unit.
            const Vec3<double> side{-std::sin(phi), 0, std::cos(phi)};
            const Vec3<double> in{-std::cos(phi), 0, -std::sin(phi)};
            const Vec3<double> o = Vec3<double>{std::cos(phi) * 5, y - slope * 5, std::sin(phi) * 5} + side * off;
            const Vec3<double> d = normalize(in + Vec3<double>{0, slope, 0});
            const HitPacket<float> h = trace_one(s, o, d);
            if (!hit_lanes(h)) continue;
            ++hits;
            // Within the rounding of the float t (and of the far origins of the steepest rays).
            const Vec3<double> p = o + d * double(h.t);
            off_surface += curve.distance(std::hypot(p.x, p.z), p.y) > 2e-6 + 1e-7 * double(h.t);
        }
    }
    MESSAGE(hits << " hits");
    CHECK(hits > 3000);
    CHECK(off_surface == 0);
}

TEST_CASE("spline lathes: a ray along the axis meets the pole") {
    const LatheSoA s = lathe_table({make_spline_lathe(kVase, ProfileSpline::bezier, Affine3::identity())}, {0});
    const HitPacket<float> up = trace_one(s, {0, -5, 0}, {0, 1, 0});
    REQUIRE(hit_lanes(up));
    CHECK(double(up.t) == doctest::Approx(4.0).epsilon(1e-6));
    CHECK(double(up.v) == doctest::Approx(-1.0).epsilon(1e-6));  // the pole's normal points down
    // Down the open top: through the neck (r = 0.2 at most 0.4) to the pole from inside.
    const HitPacket<float> down = trace_one(s, {0, 5, 0}, {0, -1, 0});
    REQUIRE(hit_lanes(down));
    CHECK(double(down.t) == doctest::Approx(6.0).epsilon(1e-6));
}

TEST_CASE("spline lathes: no crack where two segments meet") {
    // Catmull-Rom through a wavy profile: rays aimed exactly at each joint ring must hit.
    const Profile p = {{0.5, -0.5}, {0.5, 0}, {0.8, 0.6}, {0.6, 1.3}, {0.9, 2}, {0.9, 2.5}};
    const LatheSoA s = lathe_table({make_spline_lathe(p, ProfileSpline::cubic, Affine3::identity())}, {0});
    int missed = 0;
    Rng rng(83);
    for (std::size_t k = 2; k + 2 < p.size(); ++k)
        for (int a = 0; a < 2000; ++a) {
            const double phi = a * 3.141592653589793 / 1000;
            const double y = p[k].second + 1e-7 * rng.uniform(-3, 3);
            const Vec3<double> joint{p[k].first * std::cos(phi), y, p[k].first * std::sin(phi)};
            const Vec3<double> o = joint + Vec3<double>{std::cos(phi), 0.3 * rng.uniform(-1, 1), std::sin(phi)} * 4.0;
            missed += !hit_lanes(trace_one(s, o, normalize(joint - o)));
        }
    CHECK(missed == 0);
}

TEST_CASE("spline lathes: SIMD equals scalar float bit for bit, and the hit contract holds") {
    const Affine3 m = then(then(Affine3::scale({1.3, 0.8, 0.9}), Affine3::rotate({1, 0.5, 2}, 40)),
                           Affine3::translate({0.5, 0.2, -0.3}));
    for (const ProfileSpline spline : {ProfileSpline::quadratic, ProfileSpline::cubic, ProfileSpline::bezier}) {
        const Profile prof = spline == ProfileSpline::bezier
                                 ? kVase
                                 : Profile{{0.2, -1.2}, {0.1, -1}, {0.9, -0.6}, {1.0, 0.1}, {0.5, 0.6}, {0.6, 1.2}, {0.9, 1.4}};
        const LatheSoA s = lathe_table({make_spline_lathe(prof, spline, m)}, {0});
        const StoredCurve curve(s);
        const RayTarget target{Vec3<float>{0.5f, 0.2f, -0.3f}, 2.5f, [m, curve](Rng& rng) {
                                   const auto& g = curve.segs[rng.below(static_cast<std::uint32_t>(curve.segs.size()))];
                                   const double f = rng.uniform(0, 1), phi = rng.uniform(0, 6.2831853f);
                                   const double r = StoredCurve::bez(&g[0], f), y = StoredCurve::bez(&g[4], f);
                                   const Vec3<double> w = m.point({r * std::cos(phi), y, r * std::sin(phi)});
                                   return Vec3<float>{float(w.x), float(w.y), float(w.z)};
                               }};
        const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { intersect_lathe(s, 0, kKind, ray, hit); };
        const auto occluded = [&](const auto& ray, std::size_t) { return occluded_lathe(s, 0, ray); };
        check_packets_match_scalar(target, {87ull, 88ull}, kKind, kernel, occluded, 4000);
    }
}

TEST_CASE("make_spline_lathe: rejects bad profiles") {
    const Affine3 id = Affine3::identity();
    CHECK_THROWS_AS(make_spline_lathe({{1, 0}, {1, 1}}, ProfileSpline::quadratic, id), std::invalid_argument);
    CHECK_THROWS_AS(make_spline_lathe({{1, 0}, {1, 1}, {1, 2}}, ProfileSpline::cubic, id), std::invalid_argument);
    CHECK_THROWS_AS(make_spline_lathe({{1, 0}, {1, 1}, {1, 2}, {1, 3}, {1, 4}}, ProfileSpline::bezier, id), std::invalid_argument);
    CHECK_THROWS_AS(make_spline_lathe({{1, 0}, {-1, 1}, {1, 2}}, ProfileSpline::quadratic, id), std::invalid_argument);
    CHECK_THROWS_AS(make_spline_lathe({{0, 0}, {0, 1}, {0, 2}, {0, 3}}, ProfileSpline::bezier, id), std::invalid_argument);
    CHECK_THROWS_AS(make_spline_lathe({{1, 0}, {1, 1}, {1, 2}}, ProfileSpline::quadratic, Affine3::scale({1, 0, 1})),
                    std::invalid_argument);
    CHECK_THROWS_AS(make_spline_lathe({{1, 0}, {1e39, 1}, {1, 2}}, ProfileSpline::quadratic, id), std::invalid_argument);
    // Counts: quadratic n - 2 segments, cubic n - 3, Bézier n / 4.
    CHECK(make_spline_lathe({{1, 0}, {1, 1}, {1, 2}, {2, 3}}, ProfileSpline::quadratic, id).segments.size() == 2);
    CHECK(make_spline_lathe({{1, 0}, {1, 1}, {1, 2}, {2, 3}}, ProfileSpline::cubic, id).segments.size() == 1);
    CHECK(make_spline_lathe(kVase, ProfileSpline::bezier, id).segments.size() == 2);
}
