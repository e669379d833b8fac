// SPDX-License-Identifier: Apache-2.0
// tests/test_sor.cpp — POV-Ray's sor as a lathe of cubic segments (src/geometry/sor.hpp, the
// lathe kernel's kLatheCubic segments, src/shapes/sor.*): known answers on a sor that is a
// capped cylinder (sides, caps, along the axis, from inside, open), a sor that is exactly a
// sphere's zone against the analytic sphere, no crack at joints, float against the double
// instantiation, SIMD equals scalar bit for bit (hits, contract, occlusion, normals) under an
// affine transform, and construction and loader errors.
#include "src/geometry/registry.hpp"
#include "src/geometry/sor.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "tests/lane_types.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

using namespace lanecast;
using namespace lanecast::test;

namespace {

using Points = std::vector<std::pair<double, double>>;
constexpr std::int32_t kKind = kind_id<LatheKind>;

LatheSoA sor_of(const Points& p, bool open = false, const Affine3& m = Affine3::identity()) {
    return lathe_table({make_sor(p, open, m)}, {0});
}

template <class V = float>
HitPacket<V> trace_one(const LatheSoA& s, Vec3<double> o, Vec3<double> d) {
    using S = simd::scalar_t<V>;
    const RayPacket<V> ray{{V(S(o.x)), V(S(o.y)), V(S(o.z))}, {V(S(d.x)), V(S(d.y)), V(S(d.z))}, V(0), V(S(1e30))};
    HitPacket<V> h = no_hit(ray);
    intersect_lathe(s, 0, kKind, ray, h);
    CHECK(simd::all(simd::mask_eq(hit_lanes(h), occluded_lathe(s, 0, ray))));
    return h;
}
template <class V>
double t_of(const LatheSoA& s, Vec3<double> o, Vec3<double> d) {
    const HitPacket<V> h = trace_one<V>(s, o, d);
    return simd::all(hit_lanes(h)) ? double(simd::get(h.t, 0)) : -1.0;
}

// r = 1 at every point: r^2 = 1 on every segment, a cylinder from y = 0 to y = 2.
const Points kCylinder = {{1, -1}, {1, 0}, {1, 1}, {1, 2}, {1, 3}};

// Points on the unit sphere, r^2 = 1 - y^2, evenly spaced in y: the central-difference slopes of
// a quadratic are exact, so every Hermite segment is the sphere itself on y in [-0.75, 0.75].
Points sphere_points() {
    Points p;
    for (int k = 0; k <= 8; ++k) {
        const double y = -1.0 + 0.25 * k;
        p.push_back({std::sqrt(std::max(0.0, 1 - y * y)), y});
    }
    return p;
}

}  // namespace

TEST_CASE_TEMPLATE("sor: known answers on a capped cylinder: sides, caps, the axis, inside, open", V, float,
                   LANECAST_TEST_PACKET_TYPES) {
    const LatheSoA cyl = sor_of(kCylinder);
    CHECK(t_of<V>(cyl, {0.3, 1.2, -5}, {0, 0, 1}) == doctest::Approx(5 - std::sqrt(1 - 0.09)).epsilon(1e-6));
    CHECK(t_of<V>(cyl, {0.3, 5, 0.2}, {0, -1, 0}) == doctest::Approx(3.0).epsilon(1e-6));  // top cap at y = 2
    CHECK(t_of<V>(cyl, {0, -5, 0}, {0, 1, 0}) == doctest::Approx(5.0).epsilon(1e-6));       // along the axis: the bottom cap
    CHECK(t_of<V>(cyl, {0, 5, 0}, {0, -1, 0}) == doctest::Approx(3.0).epsilon(1e-6));
    CHECK(t_of<V>(cyl, {0, 1, 0}, {1, 0, 0}) == doctest::Approx(1.0).epsilon(1e-6));        // from inside
    CHECK(t_of<V>(cyl, {0, 1, 0}, {0, 1, 0}) == doctest::Approx(1.0).epsilon(1e-6));        // inside, up the axis
    CHECK(t_of<V>(cyl, {1.2, 1, -5}, {0, 0, 1}) == -1);
    CHECK(t_of<V>(cyl, {0, 2.5, -5}, {0, 0, 1}) == -1);   // above the curve's last point
    CHECK(t_of<V>(cyl, {0, -0.5, -5}, {0, 0, 1}) == -1);  // below its second
    // Parallel to the wall, inside its radius: the bottom cap.
    CHECK(t_of<V>(cyl, {0.99, -5, 0}, {0, 1, 0}) == doctest::Approx(5.0).epsilon(1e-6));
    // Open: down the middle misses; the wall from inside is still hit.
    const LatheSoA tube = sor_of(kCylinder, true);
    CHECK(t_of<V>(tube, {0, 5, 0}, {0, -1, 0}) == -1);
    CHECK(t_of<V>(tube, {0, 1, 0}, {0, 0, 1}) == doctest::Approx(1.0).epsilon(1e-6));
}

TEST_CASE("sor: a sor through points of a sphere is that sphere's zone (t and normals against the analytic sphere)") {
    const LatheSoA s = sor_of(sphere_points(), true);
    Rng rng(33);
    int hits = 0;
    double worst_t = 0, worst_n = 0;
    for (int k = 0; k < 20000; ++k) {
        const Vec3<double> o = Vec3<double>{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)} * 4.0;
        const Vec3<double> at{rng.uniform(-0.7, 0.7), rng.uniform(-0.7, 0.7), rng.uniform(-0.7, 0.7)};
        const Vec3<double> d = normalize(at - o);
        // The sphere's first crossing whose y is inside the zone.
        const double b = dot(o, d), c = dot(o, o) - 1, disc = b * b - c;
        if (disc <= 0) continue;
        double t_true = -1;
        bool near_rim = false;  // a crossing within rounding of the zone's rim: either answer
        for (const double t : {-b - std::sqrt(disc), -b + std::sqrt(disc)}) {
            const double y = o.y + t * d.y;
            near_rim = near_rim || std::fabs(std::fabs(y) - 0.75) < 1e-4;
            if (t > 0 && std::fabs(y) <= 0.75 && t_true < 0) t_true = t;
        }
        if (t_true < 0 || near_rim) continue;
        const Vec3<double> p = o + d * t_true;
        const HitPacket<float> h = trace_one(s, o, d);
        REQUIRE(h.kind == kKind);
        ++hits;
        worst_t = std::max(worst_t, std::fabs(h.t - t_true));
        const Vec3<float> q{float(o.x + d.x * h.t), float(o.y + d.y * h.t), float(o.z + d.z * h.t)};
        const Vec3<float> n = LatheKind::normal(s, 0, q, h.u, h.v);
        worst_n = std::max(worst_n, 1 - (n.x * p.x + n.y * p.y + n.z * p.z));
    }
    INFO("hits " << hits << ", worst |t - t_true| " << worst_t << ", worst 1 - n.n_true " << worst_n);
    CHECK(hits > 5000);
    CHECK(worst_t < 2e-5);
    CHECK(worst_n < 1e-5);
}

TEST_CASE("sor: no crack where two segments meet, and float agrees with double") {
    const Points p = {{0.2, -0.5}, {0.5, 0}, {0.8, 0.6}, {0.55, 1.3}, {0.9, 2}, {0.7, 2.6}};
    const LatheSoA s = sor_of(p);
    int missed = 0;
    Rng rng(57);
    for (std::size_t k = 2; k + 2 < p.size(); ++k)
        for (int a = 0; a < 3600; ++a) {
            const double phi = a * 3.141592653589793 / 1800;
            const double y = p[k].second + 1e-7 * rng.uniform(-3, 3);
            const Vec3<double> joint{p[k].first * std::cos(phi), y, p[k].first * std::sin(phi)};
            const Vec3<double> o = joint + Vec3<double>{std::cos(phi), 0.1 * rng.uniform(-1, 1), std::sin(phi)} * 4.0;
            missed += !hit_lanes(trace_one(s, o, normalize(joint - o)));
        }
    CHECK(missed == 0);
    // The same kernel in double, on random rays at the sor: hit or miss agrees but within rounding
    // of a silhouette, and t to float precision.
    int disagree = 0, far = 0, hits = 0;
    for (int k = 0; k < 20000; ++k) {
        const Vec3<double> o = Vec3<double>{rng.uniform(-1, 1), rng.uniform(-0.5, 1.5), rng.uniform(-1, 1)} * 4.0;
        const Vec3<double> at{rng.uniform(-0.9, 0.9), rng.uniform(0, 2), rng.uniform(-0.9, 0.9)};
        const Vec3<double> d = at - o;
        const HitPacket<float> hf = trace_one<float>(s, o, d);
        const HitPacket<double> hd = trace_one<double>(s, o, d);
        if ((hf.kind == kKind) != (hd.kind == kKind)) {
            ++disagree;
            continue;
        }
        if (hf.kind != kKind) continue;
        ++hits;
        far += std::fabs(double(hf.t) - hd.t) > 1e-4 * std::max(1.0, hd.t);
    }
    INFO("hits " << hits << ", disagreements " << disagree << ", t apart " << far);
    CHECK(hits > 5000);
    CHECK(disagree <= hits / 500);
    CHECK(far <= hits / 1000);
}

TEST_CASE("sor: SIMD equals scalar float bit for bit (hits, contract, occlusion, normals) under an affine map") {
    const Affine3 m = then(then(Affine3::scale({1.3, 0.8, 0.9}), Affine3::rotate({1, 0.5, 2}, 40)),
                           Affine3::translate({0.5, 0.2, -0.3}));
    const Points prof = {{0.2, -0.5}, {0.5, 0}, {0.8, 0.6}, {0.55, 1.3}, {0.9, 2}, {0.7, 2.6}};
    const LathePrimitive prim = make_sor(prof, false, m);
    const LatheSoA s = lathe_table({prim}, {0});
    const RayTarget target{Vec3<float>{0.5f, 1.0f, -0.3f}, 2.5f, [m, prof](Rng& rng) {
                               // Points on the curve through the profile's points (its joints) at
                               // random azimuths, placed.
                               const std::size_t k = 1 + rng.below(static_cast<std::uint32_t>(prof.size() - 2));
                               const double phi = rng.uniform(0, 6.2831853f);
                               const Vec3<double> w = m.point({prof[k].first * std::cos(phi), prof[k].second,
                                                               prof[k].first * std::sin(phi)});
                               return Vec3<float>{float(w.x), float(w.y), float(w.z)};
                           }};
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { intersect_lathe(s, 0, kKind, ray, hit); };
    const auto occluded = [&](const auto& ray, std::size_t) { return occluded_lathe(s, 0, ray); };
    check_packets_match_scalar(target, {71ull}, kKind, kernel, occluded, 5000);
    check_occlusion_and_normals(target, 72, kKind, kernel, occluded,
                                [&](const auto& q, const auto& prim_index, const auto& u, const auto& v) {
                                    return LatheKind::normal(s, prim_index, q, u, v);
                                });
}

TEST_CASE("sor: construction and loader errors") {
    CHECK_THROWS_WITH_AS(make_sor({{1, 0}, {1, 1}, {1, 2}}, false, Affine3::identity()), "a sor needs at least 4 points, got 3",
                         std::invalid_argument);
    CHECK_THROWS_WITH_AS(make_sor({{1, 0}, {1, 1}, {1, 1}, {1, 2}}, false, Affine3::identity()),
                         "sor points need strictly increasing y (point 2 is not above point 1)", std::invalid_argument);
    CHECK_THROWS_AS(make_sor({{1, 0}, {-1, 1}, {1, 2}, {1, 3}}, false, Affine3::identity()), std::invalid_argument);
    CHECK_THROWS_AS(make_sor({{0, 0}, {0, 1}, {0, 2}, {0, 3}}, false, Affine3::identity()), std::invalid_argument);
    const auto load = [](const std::string& object) {
        return scene::parse_scene(R"({"lanecast": 1, "camera": {"eye": [0, 1, -5], "target": [0, 1, 0]},
            "materials": {"m": {"color": [1, 1, 1]}}, "lights": [{"type": "point", "position": [0, 5, -5]}],
            "objects": [)" + object + "]}",
                                  "sor.json");
    };
    CHECK_THROWS_WITH(load(R"({"type": "sor", "material": "m", "points": [[1, 0], [1, 1], [1, 2]]})"),
                      doctest::Contains("a sor needs at least 4 points, got 3"));
    CHECK_THROWS_WITH(load(R"({"type": "sor", "material": "m", "points": [[1, 0], [1, 1], [1, 0.5], [1, 2]]})"),
                      doctest::Contains("sor points need strictly increasing y, got 0.5 after 1"));
    CHECK_THROWS_WITH(load(R"({"type": "sor", "material": "m", "points": [[1, 0], [-1, 1], [1, 2], [1, 3]]})"),
                      doctest::Contains("a sor radius must be >= 0, got -1"));
    // A good one compiles to one lathe row: three cubic segments and two caps.
    const CompiledScene s = scene::compile(load(R"({"type": "sor", "material": "m", "points": [[0.5, 0], [1, 1], [0.7, 2], [0.8, 3], [0.6, 4], [0.2, 5]]})"));
    const LatheSoA& t = table_of<LatheKind>(s.tables);
    REQUIRE(t.count == 1);
    CHECK(t.segment_count[0] == 3 + 2);
}

TEST_CASE("sor: rays from far away meet the widest ring (the bounding cylinder's margin)") {
    // scenes/sweeps.json's vase: the upper segment's r_max is reached at its joint (0.75, 1), where
    // the curve touches the segment's bounding cylinder. From 9 units away the rounding of the
    // origin's x^2 + z^2 moves the cylinder's entry past the crossing unless the bound has a margin;
    // float must then agree with double on hit and t.
    const Points p = {{0.2, -0.3}, {0.45, 0}, {0.7, 0.5}, {0.75, 1.0}, {0.45, 1.6}, {0.3, 1.9}, {0.42, 2.1}, {0.5, 2.3}};
    const LatheSoA s = sor_of(p);
    Rng rng(5);
    int apart = 0, both = 0;
    for (int k = 0; k < 100000; ++k) {
        const Vec3<double> o{rng.uniform(-0.5, 0.5), 3.2, -9.0};
        const double phi = rng.uniform(-1.4, 1.4) - 1.5707963267948966;
        const Vec3<double> at{0.75 * std::cos(phi), 1.0 + rng.uniform(-0.02, 0.02), 0.75 * std::sin(phi)};
        const Vec3<double> d = normalize(at - o);
        const HitPacket<float> hf = trace_one<float>(s, o, d);
        const HitPacket<double> hd = trace_one<double>(s, o, d);
        if (hf.kind != kKind || hd.kind != kKind) continue;
        ++both;
        apart += std::fabs(double(hf.t) - hd.t) > 1e-4;
    }
    CHECK(both > 90000);
    CHECK(apart == 0);
}
