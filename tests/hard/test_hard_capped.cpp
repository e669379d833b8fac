// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_capped.cpp — the capped cylinder's and cone's hard cases
// (src/geometry/capped.hpp): the rim and the axis.
//
// The rim: rays through a point of a cap's rim circle and on into the solid enter it exactly
// there. A kernel that tests the wall's root against the slab (0 <= y <= 1) and the cap's point
// against the circle (x^2 + z^2 <= rho^2) separately rounds each test on its own, and where both
// round outward the ray slips through a crack between wall and cap. The kernel cuts one interval
// by the other (both from the same two numbers), so it is watertight: every such ray hits. A
// separate-tests kernel on the same frames, in the same float lanes, misses some (the case has
// teeth: it finds the exit instead). The axis: rays exactly along the axis (the wall's quadratic vanishes, a = b = 0) hit
// the caps at the right t, and rays along the wall's generator lines give no NaN. In
// simd::floatv packets, as the renderer runs them.
#include "src/geometry/cone.hpp"
#include "src/geometry/cylinder.hpp"
#include "src/geometry/registry.hpp"
#include "tests/hard/hard_common.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace lanecast;
using namespace lanecast::hard;

namespace {

// A sheared, non-uniformly scaled cylinder or cone, far from the origin.
CappedPrimitive placed(bool cone) {
    const Affine3 m = then(then(Affine3::rotate({0.3, 1, 0.2}, 50), Affine3::scale({1.7, 0.6, 1.2})), Affine3::translate({3, -1, 7}));
    return make_capped({0, 0, 0}, {0.2, 1.5, -0.1}, 0.8, cone ? 0.3 : 0.8, false, cone, m);
}

// The separate-tests kernel: the wall's roots kept where 0 <= y <= 1, each cap's point kept
// where x^2 + z^2 <= rho^2; the nearest from t_min on (inf: none).
V separate_tests_t(const CappedSoA& s, const RayPacket<V>& ray) {
    const ObjectFrame<V> fr = object_frame_at<V>(s, 0);
    const V m(s.slope[0]);
    const Vec3<V> o = apply_rows(fr, ray.org - fr.center), d = apply_rows(fr, ray.dir);
    const V rho_o = simd::fma(m, o.y, V(1)), rho_d = m * d.y;
    const RayQuadratic<V> e{d.x * d.x + d.z * d.z - rho_d * rho_d, o.x * d.x + o.z * d.z - rho_o * rho_d,
                            o.x * o.x + o.z * o.z - rho_o * rho_o};
    const RootCandidates<V> r = quadratic_candidates_stable(e);
    V best(test::kInf);
    for (const auto& [ok, t] : {std::pair{r.ok0, r.t0}, std::pair{r.ok1, r.t1}}) {
        const V y = simd::fma(t, d.y, o.y);
        best = simd::select(ok && (t >= ray.t_min) && (y >= V(0)) && (y <= V(1)) && (t < best), t, best);
    }
    for (const float cap_y : {0.0f, 1.0f}) {
        const V t = (V(cap_y) - o.y) / d.y;
        const V x = simd::fma(t, d.x, o.x), z = simd::fma(t, d.z, o.z), rho = simd::fma(m, V(cap_y), V(1));
        best = simd::select(simd::is_finite(t) && (t >= ray.t_min) && (x * x + z * z <= rho * rho) && (t < best), t, best);
    }
    return best;
}

}  // namespace

TEST_CASE("hard: rays entering a capped cylinder or cone exactly at a rim all hit (T-CC1)") {
    for (const bool cone : {false, true}) {
        CAPTURE(cone);
        const CappedPrimitive p = placed(cone);
        CappedSoA s;
        s.resize(1);
        s.set(0, capped_row(p), 0);
        const CylinderSoA& cyl = static_cast<const CylinderSoA&>(s);
        const ConeSoA& con = static_cast<const ConeSoA&>(s);
        const Affine3 back = p.to_object.inverse();
        test::Rng rng(cone ? 12 : 11);
        RayColumns rays;
        constexpr int kRays = 65'536;
        for (int k = 0; k < kRays; ++k) {
            // A point of a rim (float-rounded, in world space), a point well inside, and a ray
            // from outside through the first to the second.
            const double a = rng.uniform(0.0f, 6.2831853f), y = rng.coin() ? 0.0 : 1.0, rho = 1 + p.slope * y;
            const Vec3<double> rim = back.vector({rho * std::cos(a), y, rho * std::sin(a)}) + p.center;
            const Vec3<double> inner =
                back.vector({rng.uniform(-0.3f, 0.3f) * (1 + p.slope * 0.5), rng.uniform(0.2f, 0.8f), rng.uniform(-0.3f, 0.3f) * (1 + p.slope * 0.5)}) +
                p.center;
            const Vec3<double> dir = normalize(inner - rim);
            const Vec3<double> org = rim - dir * 5.0;
            rays.push({float(org.x), float(org.y), float(org.z)}, {float(dir.x), float(dir.y), float(dir.z)});
        }
        rays.pad();
        std::size_t missed = 0, missed_separate = 0;
        for (std::size_t i = 0; i < std::size_t(kRays); i += kW) {
            const RayPacket<V> r = rays.packet(i);
            HitPacket<V> h = no_hit(r);
            if (cone) ConeKind::intersect(con, 0, kind_id<ConeKind>, r, h);
            else CylinderKind::intersect(cyl, 0, kind_id<CylinderKind>, r, h);
            // The entry is at t = 5 (the direction is a unit vector): a farther first hit missed it.
            alignas(64) float got[kW], naive[kW];
            h.t.store_aligned(got);
            separate_tests_t(s, r).store_aligned(naive);
            for (std::size_t l = 0; l < kW && i + l < std::size_t(kRays); ++l) {
                missed += !(simd::get(h.kind, l) == (cone ? kind_id<ConeKind> : kind_id<CylinderKind>) && std::abs(got[l] - 5.0f) < 1e-4f);
                missed_separate += !(std::abs(naive[l] - 5.0f) < 1e-4f);
            }
        }
        INFO("missed " << missed << ", separate tests missed " << missed_separate << " of " << kRays);
        CHECK(missed == 0);
        CHECK(missed_separate >= 1000);
    }
}

TEST_CASE("hard: rays along a capped cylinder's or cone's axis and generators") {
    for (const bool cone : {false, true}) {
        CAPTURE(cone);
        // Axis along y (no transform): the axis ray's quadratic is exactly a = b = 0 (cylinder) or
        // a < 0 everywhere inside (cone), and the hit is the cap at the exact distance.
        const CappedPrimitive p = make_capped({0, 0, 0}, {0, 2, 0}, 1, cone ? 0.5 : 1, false, cone, Affine3::identity());
        CappedSoA s;
        s.resize(1);
        s.set(0, capped_row(p), 0);
        const auto t_of = [&](const Vec3<float>& o, const Vec3<float>& d) {
            const RayPacket<V> r{{V(o.x), V(o.y), V(o.z)}, {V(d.x), V(d.y), V(d.z)}, V(0), V(test::kInf)};
            HitPacket<V> h = no_hit(r);
            if (cone) ConeKind::intersect(static_cast<const ConeSoA&>(s), 0, kind_id<ConeKind>, r, h);
            else CylinderKind::intersect(static_cast<const CylinderSoA&>(s), 0, kind_id<CylinderKind>, r, h);
            CHECK(!std::isnan(simd::get(h.t, 0)));
            return simd::all(hit_lanes(h)) ? double(simd::get(h.t, 0)) : -1.0;
        };
        CHECK(t_of({0, 5, 0}, {0, -1, 0}) == 3.0);
        CHECK(t_of({0, -4, 0}, {0, 1, 0}) == 4.0);
        CHECK(t_of({0, 1, 0}, {0, 1, 0}) == 1.0);
        CHECK(t_of({0, 1, 0}, {0, -1, 0}) == 1.0);
        CHECK(t_of({0.25f, 5, 0.25f}, {0, -1, 0}) == 3.0);
        // Along a generator line, from outside above the top: the ray lies in the wall's surface
        // (c = 0 up to rounding, a = 0 for the cylinder); a hit, if any, is on the rim or the
        // wall's line, and never NaN.
        const double g = t_of({cone ? -0.25f : 1.0f, 5, 0}, {cone ? 0.25f : 0.0f, -1, 0});
        if (g >= 0) CHECK(g == doctest::Approx(3.0).epsilon(1e-5));
        // Past the rim by one ulp outward: no hit on the wall's line.
        CHECK(t_of({std::nextafter(1.0f, 2.0f), 5, 0}, {0, -1, 0}) < 0);
    }
}
