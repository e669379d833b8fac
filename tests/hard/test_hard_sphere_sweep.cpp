// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_sphere_sweep.cpp — sphere sweeps at their joints (src/geometry/sphere_sweep.hpp):
// grazing rays and rays from inside.
//
// A sweep is a union of segments that overlap at every joint (each contains the joint's
// sphere), so its surface near a joint is made of two segments' envelopes and the joint sphere
// between them. Three kinds of ray are checked there against the union of 6,000 of the sweep's
// spheres (tolerances 2e-5 on the radii, for the gaps between finitely many spheres, and 1e-3
// along the ray), at the joints of a strongly curved Catmull-Rom and B-spline coil:
//  * rays tangent to the surface at a joint, moved in and out by 10^-4 of the radius;
//  * rays square to a straight segment (of the coil's linear sweep): B = c' . d vanishes, and
//    the envelope's ends are a double root of its equation, which a solver looking only for
//    sign changes misses where rounding lifts it off zero (the kernel also takes P's critical
//    points);
//  * rays from inside (a ray refracted into a glass sweep), from points on the path near
//    joints, in all directions: they leave one segment's volume inside the next one's. Taking
//    each segment's own first boundary, as a union of separate objects would, reports that inner
//    surface, and the test shows it wrong for many of them; the kernel follows the union of the
//    overlapping intervals instead.
// In simd::floatv packets, as the renderer runs them.
#include "src/geometry/registry.hpp"
#include "src/geometry/sphere_sweep.hpp"
#include "tests/hard/hard_common.hpp"
#include "tests/rng.hpp"
#include "tests/sphere_sweep_oracle.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <vector>

using namespace lanecast;
using namespace lanecast::hard;
using lanecast::test::kSweepMiss;

namespace {

constexpr std::int32_t kKind = kind_id<SphereSweepKind>;

double first_hit(const SphereSweepSoA& s, std::size_t row, Vec3<double> o, Vec3<double> d) {
    const RayPacket<V> ray{{V(float(o.x)), V(float(o.y)), V(float(o.z))}, {V(float(d.x)), V(float(d.y)), V(float(d.z))},
                           V(0.0f), V(1e30f)};
    HitPacket<V> h = no_hit(ray);
    SphereSweepKind::intersect(s, row, kKind, ray, h);
    REQUIRE(simd::all(simd::mask_eq(hit_lanes(h), SphereSweepKind::occluded(s, row, ray))));
    return simd::all(hit_lanes(h)) ? double(simd::get(h.t, 0)) : kSweepMiss;
}

// A coil with a radius that swells and shrinks: strongly curved segments, joints every 0.8 rad.
std::vector<std::array<double, 4>> coil() {
    std::vector<std::array<double, 4>> p;
    for (int k = 0; k < 10; ++k) {
        const double a = 0.8 * k;
        p.push_back({std::cos(a), 0.25 * k - 1.1, std::sin(a), 0.22 + 0.1 * std::cos(1.3 * k)});
    }
    return p;
}

Vec3<double> as_float(Vec3<double> v) { return {double(float(v.x)), double(float(v.y)), double(float(v.z))}; }

}  // namespace

TEST_CASE("T-SW1: grazing rays at a sphere sweep's joints, and rays from inside across them") {
    for (const SweepSpline spline : {SweepSpline::cubic, SweepSpline::b_spline}) {
        INFO("spline " << int(spline));
        const SphereSweepSoA s = sphere_sweep_table({make_sphere_sweep(coil(), spline, Affine3::identity())}, {0});
        const std::size_t segments = s.seg_bound.size();
        const std::vector<std::array<double, 4>> balls = test::dense_spheres(s, 6000 / int(segments));
        test::Rng rng(17 + int(spline));
        // 1. Grazing: at a joint (s = 1 of segment e), the surface point where the ray from the
        // joint's centre along n leaves the union; the ray runs tangent to the sphere there.
        int grazing = 0, grazing_wrong = 0;
        for (std::size_t e = 0; e + 1 < segments; ++e) {
            const std::array<double, 4> j = test::sphere_at(s, e, 1.0);
            const Vec3<double> c{j[0], j[1], j[2]};
            for (int k = 0; k < 120; ++k) {
                const Vec3<double> n = normalize(Vec3<double>{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
                const double r_out = test::union_first_boundary(balls, c, n, 0, 0);
                if (!std::isfinite(r_out)) continue;
                const Vec3<double> surface = c + n * r_out;
                // A tangent direction, and the ray through the surface point moved in or out.
                Vec3<double> t = cross(n, normalize(Vec3<double>{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}));
                t = normalize(t);
                for (const double shift : {-1e-4, 1e-4}) {
                    const Vec3<double> through = surface + n * (shift * std::fabs(j[3]));
                    const Vec3<double> o = as_float(through - t * 4.0), d = as_float(t);
                    const double got = first_hit(s, 0, o, d);
                    ++grazing;
                    if (!test::matches_union(balls, o, d, got, 2e-5, 1e-3)) ++grazing_wrong;
                }
            }
        }
        CHECK(grazing >= 1400);
        CHECK(grazing_wrong == 0);
        // 2. Square to the straight segments of the coil's linear sweep: B = c' . d is a rounding
        // error, and the envelope's ends a double root of its equation.
        int square = 0, square_wrong = 0;
        {
            const SphereSweepSoA lin = sphere_sweep_table({make_sphere_sweep(coil(), SweepSpline::linear, Affine3::identity())}, {0});
            const std::vector<std::array<double, 4>> lin_balls = test::dense_spheres(lin, 600);
            for (std::size_t e = 0; e < lin.seg_bound.size(); ++e) {
                const std::array<double, 4> p0 = test::sphere_at(lin, e, 0.0), p1 = test::sphere_at(lin, e, 1.0);
                const Vec3<double> tangent = normalize(Vec3<double>{p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]});
                for (int k = 0; k < 100; ++k) {
                    const std::array<double, 4> at = test::sphere_at(lin, e, rng.uniform(0, 1));
                    const Vec3<double> d = normalize(cross(tangent, normalize(Vec3<double>{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)})));
                    const Vec3<double> o = as_float(Vec3<double>{at[0], at[1], at[2]} + cross(tangent, d) * (at[3] * rng.uniform(-0.95, 0.95)) - d * 4.0);
                    const double got = first_hit(lin, 0, o, as_float(d));
                    ++square;
                    if (!test::matches_union(lin_balls, o, as_float(d), got, 2e-5, 1e-3)) ++square_wrong;
                }
            }
        }
        CHECK(square_wrong == 0);
        // 3. From inside, near joints: the sweep's exit, and the per-segment answer.
        std::vector<SphereSweepSoA::Row> pieces;
        {
            const SphereSweepSoA::Row whole = make_sphere_sweep(coil(), spline, Affine3::identity());
            for (const SphereSweepSoA::Segment& g : whole.segments) {
                SphereSweepSoA::Row one = whole;
                one.segments = {g};
                pieces.push_back(one);
            }
        }
        const SphereSweepSoA separate = sphere_sweep_table(pieces, std::vector<std::int32_t>(pieces.size(), 0));
        int inside = 0, inside_wrong = 0, separate_wrong = 0;
        for (int k = 0; k < 1500; ++k) {
            const std::size_t e = std::size_t(rng.uniform(0, double(segments - 1) - 1e-9));
            const std::array<double, 4> at = test::sphere_at(s, e, rng.uniform(0.9, 1.0));
            const Vec3<double> o = as_float({at[0], at[1], at[2]});
            const Vec3<double> d = as_float(normalize(Vec3<double>{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}));
            const double got = first_hit(s, 0, o, d);
            ++inside;
            if (!test::matches_union(balls, o, d, got, 2e-5, 1e-3)) ++inside_wrong;
            double each = kSweepMiss;
            for (std::size_t p = 0; p < pieces.size(); ++p) each = std::min(each, first_hit(separate, p, o, d));
            if (!test::matches_union(balls, o, d, each, 2e-5, 1e-3)) ++separate_wrong;
        }
        MESSAGE("grazing " << grazing << " wrong " << grazing_wrong << "; square " << square << " wrong " << square_wrong << "; inside " << inside << " wrong " << inside_wrong
                           << ", per segment wrong " << separate_wrong);
        CHECK(inside_wrong == 0);
        CHECK(separate_wrong > inside / 10);
    }
}
