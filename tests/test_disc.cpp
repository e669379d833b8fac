// SPDX-License-Identifier: Apache-2.0
// tests/test_disc.cpp — the disc (src/geometry/disc.hpp, src/shapes/disc.hpp): known answers at
// float and double (hits from both sides, misses beyond the rim and in the hole, parallel and
// in-plane rays, inclusive segment ends), SIMD equals scalar float bit for bit on seeded random
// and adversarial rays, and the scene side: the loader's and validate()'s checks and messages,
// the compiled row, its owner, its bounds holding the disc, and the transforms it refuses.
#include "src/geometry/registry.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "src/scene/validate.hpp"
#include "tests/lane_types.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <string>
#include <variant>

using namespace lanecast;
using namespace lanecast::test;

namespace {

constexpr std::int32_t kKind = kind_id<DiscKind>;
const Vec3<float> kCenter{0.5f, 1.0f, -0.25f};
const Vec3<float> kNormal{0.36f, 0.48f, 0.8f};  // unit up to rounding
constexpr float kRadius = 2.0f, kHole = 0.5f;

RayTarget disc_target() {
    const Vec3<float> t1 = normalize(cross(kNormal, Vec3<float>{1, 0, 0}));
    const Vec3<float> t2 = cross(kNormal, t1);
    return {kCenter, kRadius, [=](Rng& rng) {
                const float a = rng.uniform(0.0f, 6.2831853f), r = rng.uniform(0.0f, 1.2f * kRadius);
                return kCenter + t1 * (r * std::cos(a)) + t2 * (r * std::sin(a));
            }};
}

const auto kUniformDisc = [](const auto& ray, auto& hit, std::size_t) {
    using V = std::decay_t<decltype(hit.t)>;
    intersect_disc(ray, Vec3<V>(kCenter), Vec3<V>(kNormal), V(kRadius * kRadius), V(kHole * kHole), simd::index_of<V>(3),
                   kKind, hit);
};
const auto kUniformOccluded = [](const auto& ray, std::size_t) {
    using V = std::decay_t<decltype(ray.t_min)>;
    return occluded_disc(ray, Vec3<V>(kCenter), Vec3<V>(kNormal), V(kRadius * kRadius), V(kHole * kHole));
};

template <class V>
RayPacket<V> ray_of(Vec3<double> o, Vec3<double> d, double t_min = 0.0, double t_max = 1e30) {
    using S = simd::scalar_t<V>;
    return {{V(S(o.x)), V(S(o.y)), V(S(o.z))}, {V(S(d.x)), V(S(d.y)), V(S(d.z))}, V(S(t_min)), V(S(t_max))};
}

// The disc in the plane y = 1 about (0, 1, 0), radius 2, hole 0.5.
template <class V>
HitPacket<V> hit_ring(const RayPacket<V>& ray) {
    HitPacket<V> h = no_hit(ray);
    intersect_disc(ray, Vec3<V>(V(0), V(1), V(0)), Vec3<V>(V(0), V(1), V(0)), V(4), V(0.25), simd::index_of<V>(4), kKind, h);
    return h;
}
template <class V>
bool ring_hit(const RayPacket<V>& ray) {
    return simd::all(hit_lanes(hit_ring(ray)));
}
template <class V>
bool ring_occludes(const RayPacket<V>& ray) {
    return simd::all(occluded_disc(ray, Vec3<V>(V(0), V(1), V(0)), Vec3<V>(V(0), V(1), V(0)), V(4), V(0.25)));
}

}  // namespace

TEST_CASE_TEMPLATE("intersect_disc: known answers", V, LANECAST_TEST_LANE_TYPES) {
    const HitPacket<V> h = hit_ring(ray_of<V>({1, 5, 0}, {0, -1, 0}));
    CHECK(simd::all(hit_lanes(h)));
    CHECK(double(simd::get(h.t, 0)) == 4.0);
    CHECK(simd::get(h.prim, 0) == 4);
    CHECK(simd::get(h.kind, 0) == kKind);
    // From below, and with a non-unit direction: both sides hit.
    CHECK(double(simd::get(hit_ring(ray_of<V>({1, -1, 0}, {0, 4, 0})).t, 0)) == 0.5);
    // Beyond the rim, in the hole, on the rim and on the hole's edge (both inclusive).
    CHECK(!ring_hit(ray_of<V>({2.5, 5, 0}, {0, -1, 0})));
    CHECK(!ring_hit(ray_of<V>({0.25, 5, 0}, {0, -1, 0})));
    CHECK(!ring_hit(ray_of<V>({0, 5, 0}, {0, -1, 0})));
    CHECK(ring_hit(ray_of<V>({2, 5, 0}, {0, -1, 0})));
    CHECK(ring_hit(ray_of<V>({0, 5, 0.5}, {0, -1, 0})));
    // Parallel (n.d = +0 or -0) and in the plane (0 / 0): no hit, no NaN recorded.
    CHECK(!ring_hit(ray_of<V>({1, 5, 0}, {1, 0, 0})));
    CHECK(!ring_hit(ray_of<V>({1, 5, 0}, {1, -0.0, 0})));
    const HitPacket<V> in_plane = hit_ring(ray_of<V>({-3, 1, 1}, {1, 0, 0}));
    CHECK(simd::none(hit_lanes(in_plane)));
    CHECK(!std::isnan(double(simd::get(in_plane.t, 0))));
    // Grazing: a ray at a shallow angle that meets the plane inside the ring, and one outside.
    CHECK(ring_hit(ray_of<V>({-10, 1.1, 1}, {10, -0.1, 0})));
    CHECK(!ring_hit(ray_of<V>({-10, 1.1, 3}, {10, -0.1, 0})));
    // Pointing away, segment too short; inclusive segment ends.
    CHECK(!ring_hit(ray_of<V>({1, 5, 0}, {0, 1, 0})));
    CHECK(!ring_hit(ray_of<V>({1, 5, 0}, {0, -1, 0}, 0.0, 3.9)));
    CHECK(ring_hit(ray_of<V>({1, 5, 0}, {0, -1, 0}, 4.0, 4.0)));
    CHECK(ring_occludes(ray_of<V>({1, 5, 0}, {0, -1, 0}, 0.0, 4.0)));
    CHECK(!ring_occludes(ray_of<V>({1, 5, 0}, {0, -1, 0}, 4.5, 10.0)));
    CHECK(!ring_occludes(ray_of<V>({0, 5, 0}, {0, -1, 0}, 0.0, 10.0)));  // through the hole
}

TEST_CASE("intersect_disc: SIMD equals scalar float bit for bit, hit records keep the contract") {
    check_packets_match_scalar(disc_target(), {21, 22}, kKind, kUniformDisc, kUniformOccluded, 1000);
}

TEST_CASE("intersect_disc: a different disc per lane, SIMD equals scalar float bit for bit") {
    const std::uint64_t seed = 23;
    INFO("seed = " << seed);
    const RaySoA rays = make_rays(100'003, seed, disc_target(), RayMix::adversarial);
    Rng rng(seed + 1);
    DiscSoA discs;
    discs.resize(rays.count);
    for (std::size_t i = 0; i < rays.count; ++i) {
        DiscSoA::Row r;
        r.center = kCenter + Vec3<float>{rng.uniform(-1.0f, 1.0f), rng.uniform(-1.0f, 1.0f), rng.uniform(-1.0f, 1.0f)};
        r.normal = rng.unit_vector();
        r.radius2 = rng.uniform(0.1f, 9.0f);
        r.hole2 = rng.coin() ? 0.0f : r.radius2 * rng.uniform(0.0f, 0.9f);
        if (rng.below(10) == 0) r.normal.x = nonfinite_specials()[rng.below(4)];
        discs.set(i, r, 0);
    }
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t i) {
        using V = std::decay_t<decltype(hit.t)>;
        const auto load = [&](const AlignedVector<float>& c) { return simd::load_unaligned<V>(&c[i]); };
        intersect_disc(ray, Vec3<V>{load(discs.center_x), load(discs.center_y), load(discs.center_z)},
                       Vec3<V>{load(discs.normal_x), load(discs.normal_y), load(discs.normal_z)}, load(discs.radius2),
                       load(discs.hole2), simd::index_of<V>(1), kKind, hit);
    };
    const HitSoA start = fresh_hits(rays);
    const HitSoA a = trace_mixed(rays, start, kernel);
    std::size_t first = 0;
    CHECK(count_bit_differences(a, trace_scalar(rays, start, kernel), &first) == 0);
    INFO("first differing ray: " << first);
    CHECK(count_contract_violations(rays, start, a, kKind, &first) == 0);
    CHECK(count_hits(a) > 1000);
}

namespace {

std::string scene_with(const std::string& disc) {
    return R"({"lanecast": 1, "camera": {"eye": [0, 3, -6], "target": [0, 0, 0]},
 "materials": {"m": {"color": [0.8, 0.8, 0.8]}},
 "lights": [{"type": "point", "position": [2, 5, -3]}],
 "objects": [{"type": "sphere", "material": "m", "center": [0, 1, 0], "radius": 0.5},
  )" + disc + "]}";
}

std::string message_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const scene::SceneError& e) {
        return e.where().path + ": " + e.what();
    }
    return "(no error)";
}

}  // namespace

TEST_CASE("disc: the loader reads it, compile lays out one row with its owner and bounds") {
    const scene::Description d = scene::parse_scene(
        scene_with(R"({"type": "disc", "material": "m", "center": [1, 0, 2], "normal": [0, 2, 0], "radius": 1.5,
                       "hole_radius": 0.5, "transform": [{"rotate": [90, 0, 0]}, {"scale": 2}]})"),
        "disc.json");
    REQUIRE(std::holds_alternative<scene::DiscDesc>(d.objects[1].shape));
    const CompiledScene s = scene::compile(d);
    const DiscSoA& t = table_of<DiscKind>(s.tables);
    REQUIRE(t.count == 1);
    CHECK(s.row_owner[kKind].size() == 1);
    CHECK(s.row_owner[kKind][0] == 1);
    // rotate x by 90 degrees, then scale 2: centre (2, -4, 0), normal (0, 0, 1), radii doubled.
    CHECK(t.center_x[0] == doctest::Approx(2));
    CHECK(t.center_y[0] == doctest::Approx(-4));
    CHECK(std::abs(t.center_z[0]) < 1e-5f);
    CHECK(t.normal_z[0] == doctest::Approx(1));
    CHECK(t.radius2[0] == doctest::Approx(9));
    CHECK(t.hole2[0] == doctest::Approx(1));
    const Bounds3f b = DiscKind::bounds(t, 0);
    CHECK(b.lo.x <= -1.0f);
    CHECK(b.hi.x >= 5.0f);
    CHECK(b.lo.y <= -7.0f);
    CHECK(b.hi.y >= -1.0f);
    CHECK(b.lo.z <= 0.0f);
    CHECK(b.hi.z >= 0.0f);
    CHECK(b.hi.z - b.lo.z < 1e-3f);
}

TEST_CASE("disc: refused values, the loader's and validate()'s message and path alike") {
    const std::string good = R"({"type": "disc", "material": "m", "center": [0, 0, 0], "normal": [0, 1, 0], "radius": 2})";
    struct Case {
        const char* text;                            // the disc as written
        std::function<void(scene::DiscDesc&)> edit;  // the same value set in code
        const char* path;
        const char* message;
    };
    const Case cases[] = {
        {R"({"type": "disc", "material": "m", "center": [0, 0, 0], "normal": [0, 0, 0], "radius": 2})",
         [](scene::DiscDesc& d) { d.normal = {0, 0, 0}; }, "objects[1].normal", "normal must not be the zero vector"},
        {R"({"type": "disc", "material": "m", "center": [0, 0, 0], "normal": [0, 1, 0], "radius": 0})",
         [](scene::DiscDesc& d) { d.radius = 0; }, "objects[1].radius", "radius must be > 0, got 0"},
        {R"({"type": "disc", "material": "m", "center": [0, 0, 0], "normal": [0, 1, 0], "radius": 2, "hole_radius": -1})",
         [](scene::DiscDesc& d) { d.hole_radius = -1; }, "objects[1].hole_radius", "hole_radius must be >= 0, got -1"},
        {R"({"type": "disc", "material": "m", "center": [0, 0, 0], "normal": [0, 1, 0], "radius": 2, "hole_radius": 2})",
         [](scene::DiscDesc& d) { d.hole_radius = 2; }, "objects[1].hole_radius",
         "hole_radius must be smaller than radius (2), got 2"},
    };
    for (const Case& c : cases) {
        const std::string path = c.path, message = c.message;
        INFO("case: " << path << ": " << message);
        const std::string loaded = message_of([&] { scene::parse_scene(scene_with(c.text), "disc.json"); });
        CHECK(loaded.rfind(path + ": ", 0) == 0);
        CHECK(loaded.find(message) != std::string::npos);
        scene::Description d = scene::parse_scene(scene_with(good), "code");
        c.edit(std::get<scene::DiscDesc>(d.objects[1].shape));
        const std::string checked = message_of([&] { scene::validate(d); });
        CHECK(checked.rfind(path + ": ", 0) == 0);
        CHECK(checked.find(message) != std::string::npos);
    }
    // An unknown key gets a "did you mean" from the keys the binding accepts.
    const std::string typo = message_of([&] {
        scene::parse_scene(scene_with(R"({"type": "disc", "material": "m", "center": [0, 0, 0], "normal": [0, 1, 0],
                                          "radius": 2, "hole_radus": 1})"),
                           "disc.json");
    });
    CHECK(typo.find("unknown key 'hole_radus', did you mean 'hole_radius'?") != std::string::npos);
}

TEST_CASE("disc: a transform that is not a similarity is refused at the object") {
    const scene::Description d = scene::parse_scene(
        scene_with(R"({"type": "disc", "material": "m", "center": [0, 0, 0], "normal": [0, 1, 0], "radius": 1,
                       "transform": [{"scale": [1, 2, 1]}]})"),
        "disc.json");
    const std::string m = message_of([&] { scene::compile(d); });
    CHECK(m.rfind("objects[1]: ", 0) == 0);
    CHECK(m.find("a disc's transform must be a similarity") != std::string::npos);
}
