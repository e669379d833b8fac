// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_offset.cpp — spawned shadow rays at scales 1e-3 .. 1e5 (docs/testing.md,
// T-S4, T-O1): with the scale-relative origin offset (the default, src/render/spawn.hpp) no shadow
// ray re-hits its own surface (no acne) and a blocker at a gap of 1e-3 of the scale still casts
// its contact shadow; the fixed epsilon (offset=fixed) must show acne at large scales and lose the
// contact shadow at small ones. The hit points come from the default sphere kernel, 8-wide, and
// the offset from the integrator's own offset_origin().
#include "src/geometry/sphere.hpp"
#include "src/render/spawn.hpp"
#include "src/scene/compiled_scene.hpp"
#include "tests/hard/hard_common.hpp"

#include <doctest/doctest.h>

using namespace lanecast;
using namespace lanecast::hard;

namespace {

struct SpawnStats {
    int shadow_rays = 0;
    int acne = 0;          // shadow ray blocked by the surface it starts on
    int lost_contact = 0;  // shadow ray not blocked by the shell at gap g above that surface
};

// Sphere A (radius s) centred off the origin at s (2, 1, 3); camera rays from 4 s in front of it
// aimed at random points of its front half; at each hit, shadow rays into random directions of
// the outward hemisphere (cosines 0.02 .. 1). The blocker is the concentric shell of radius
// s (1 + gap).
SpawnStats spawn_stats(OffsetMethod method, float scale, float gap, std::uint64_t seed) {
    test::Rng rng(seed);
    const Vec3<float> c{2 * scale, 1 * scale, 3 * scale};
    const float r = scale;
    const float shell = scale * (1.0f + gap);
    const Vec3<float> eye{c.x, c.y, c.z - 4 * scale};
    const V rel(CompiledScene{}.shadow_offset);
    SpawnStats st;
    for (int packet = 0; packet < 250; ++packet) {
        RayColumns cam;
        for (std::size_t l = 0; l < kW; ++l) {
            Vec3<float> u = rng.unit_vector();
            if (u.z > 0) u.z = -u.z;  // the half facing the eye
            const Vec3<float> target{c.x + 0.98f * r * u.x, c.y + 0.98f * r * u.y, c.z + 0.98f * r * u.z};
            cam.push(eye, normalize(target - eye));  // unit directions, as the camera's
        }
        const RayPacket<V> ray = cam.packet(0);
        HitPacket<V> hit = no_hit(ray);
        const Vec3<V> cv(V(c.x), V(c.y), V(c.z));
        intersect_sphere(ray, cv, V(r), simd::index_of<V>(0), 0, hit);
        REQUIRE(simd::all(hit_lanes(hit)));
        const Vec3<V> p = point_at(ray.org, ray.dir, hit.t);
        const Vec3<V> n = sphere_normal(cv, V(r), p);
        for (int k = 0; k < 4; ++k) {
            alignas(32) float sx[kW], sy[kW], sz[kW];
            for (std::size_t l = 0; l < kW; ++l) {
                const Vec3<float> nl{simd::get(n.x, l), simd::get(n.y, l), simd::get(n.z, l)};
                Vec3<float> w = rng.unit_vector();
                if (dot(w, nl) < 0) w = -w;
                const float cosine = dot(w, nl);
                if (cosine < 0.02f) w = normalize(w + nl * 0.05f);
                sx[l] = w.x, sy[l] = w.y, sz[l] = w.z;
            }
            const Vec3<V> dir{V::load_aligned(sx), V::load_aligned(sy), V::load_aligned(sz)};
            const Vec3<V> org = offset_origin(method, p, n, ray.org, hit.t, rel);
            const RayPacket<V> shadow{org, dir, V(0), V(10 * scale)};
            st.shadow_rays += static_cast<int>(kW);
            st.acne += simd::count(occluded_sphere(shadow, cv, V(r)));
            st.lost_contact += simd::count(!occluded_sphere(shadow, cv, V(shell)));
        }
    }
    return st;
}

}  // namespace

TEST_CASE("offset_origin: shadow rays never re-hit their own surface and keep contact shadows at scales 1e-3 .. 1e5") {
    const float gap = 1e-3f;  // the blocker's gap, relative to the scale
    for (const float scale : {1e-3f, 1.0f, 1e3f, 1e5f}) {
        const std::uint64_t seed = 0xacde + static_cast<std::uint64_t>(std::log10(scale) + 10);
        const SpawnStats relative = spawn_stats(OffsetMethod::relative, scale, gap, seed);
        const SpawnStats fixed = spawn_stats(OffsetMethod::fixed, scale, gap, seed);
        INFO("seed ", seed, ", scale ", scale, ", shadow rays ", relative.shadow_rays, "; relative: acne ", relative.acne,
             ", lost contact ", relative.lost_contact, "; fixed 1e-4: acne ", fixed.acne, ", lost contact ",
             fixed.lost_contact);
        CHECK(relative.acne == 0);
        CHECK(relative.lost_contact == 0);
        // The fixed epsilon is below ulp(|p|) at |p| ~ 4e3 and beyond (acne), and larger than the
        // real gap 1e-3 s at s = 1e-3 (the contact shadow is skipped).
        if (scale >= 1e3f) CHECK(fixed.acne > fixed.shadow_rays / 100);
        if (scale <= 1e-3f) CHECK(fixed.lost_contact > fixed.shadow_rays / 2);
    }
}
