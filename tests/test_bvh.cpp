// SPDX-License-Identifier: Apache-2.0
// tests/test_bvh.cpp — the BVH against brute force, bit for bit, on seeded random scenes.
//
// For every ray of every scene, each traversal (scalar single ray, SIMD single ray, SIMD packet)
// must return exactly the brute-force closest hit (t, u, v bits, kind, prim) and the same
// occlusion answer. Ray sets include the hard cases of box culling: origins inside primitive
// boxes, axis-parallel directions with +0 and -0 components, and rays lying in a primitive box's
// face planes. The build must be identical at 1 and 2 threads.
#include "src/accel/brute_force.hpp"
#include "src/accel/bvh.hpp"
#include "src/accel/traverse.hpp"
#include "src/accel/traverse_tile.hpp"

#include <doctest/doctest.h>
#include <tbb/task_arena.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

using namespace lanecast;

namespace {

struct SplitMix {
    std::uint64_t s;
    std::uint64_t next() noexcept {
        std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    float uniform(float lo, float hi) noexcept {
        return lo + (hi - lo) * static_cast<float>(next() >> 40) * 0x1p-24f;
    }
    Vec3<float> in_box(float lo, float hi) noexcept { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
    Vec3<float> direction() noexcept {
        for (;;) {
            const Vec3<float> d = in_box(-1, 1);
            const float l = dot(d, d);
            if (l > 0.01f && l <= 1.0f) return normalize(d);
        }
    }
};

enum class SceneKind { spheres, triangles, mixed };

PrimitiveTables random_scene(SceneKind kind, std::uint64_t seed, std::size_t n) {
    SplitMix rng{seed};
    PrimitiveTables t;
    auto& spheres = table_of<SphereKind>(t);
    auto& tris = table_of<TriangleKind>(t);
    const std::size_t ns = kind == SceneKind::triangles ? 0 : (kind == SceneKind::mixed ? n / 2 : n);
    const std::size_t nt = n - ns;
    spheres.resize(ns);
    for (std::size_t i = 0; i < ns; ++i) spheres.set(i, rng.in_box(-10, 10), rng.uniform(0.05f, 1.5f), 0);
    // Triangles: half a connected grid mesh (shared edges and vertices: exact ties), half random.
    tris.resize(nt);
    const std::size_t grid = nt / 2, side = 8;
    for (std::size_t i = 0; i < grid; ++i) {
        const std::size_t cell = i / 2, cx = cell % side, cz = (cell / side) % side, layer = cell / (side * side);
        const float y = -5.0f + 3.0f * float(layer);
        const Vec3<float> a{float(cx) - 4, y, float(cz) - 4}, b{float(cx) - 3, y, float(cz) - 4},
            c{float(cx) - 4, y, float(cz) - 3}, d{float(cx) - 3, y, float(cz) - 3};
        if (i % 2 == 0) tris.set(i, a, b, c, 0);
        else tris.set(i, b, d, c, 0);
    }
    for (std::size_t i = grid; i < nt; ++i) {
        const Vec3<float> p = rng.in_box(-10, 10);
        tris.set(i, p, p + rng.in_box(-2, 2), p + rng.in_box(-2, 2), 0);
    }
    if (kind == SceneKind::mixed) {
        auto& planes = table_of<PlaneKind>(t);
        planes.resize(1);
        planes.set(0, {0, 1, 0}, -9.0f, 0);
    }
    return t;
}

// Random rays plus the adversarial sets (see the file comment).
RaySoA test_rays(const PrimitiveTables& t, const Bvh& bvh, std::uint64_t seed, std::size_t n_random) {
    SplitMix rng{seed};
    std::vector<std::pair<Vec3<float>, Vec3<float>>> rays;
    for (std::size_t i = 0; i < n_random; ++i) rays.push_back({rng.in_box(-14, 14), rng.direction()});
    // Axis-parallel rays, +0 and -0 in the other components.
    for (std::size_t i = 0; i < n_random / 4; ++i) {
        const int axis = int(rng.next() % 3);
        const float s = (rng.next() & 1) ? 1.0f : -1.0f;
        const float z0 = (rng.next() & 1) ? 0.0f : -0.0f, z1 = (rng.next() & 1) ? 0.0f : -0.0f;
        const Vec3<float> d = axis == 0 ? Vec3<float>{s, z0, z1} : (axis == 1 ? Vec3<float>{z0, s, z1} : Vec3<float>{z0, z1, s});
        rays.push_back({rng.in_box(-12, 12), d});
    }
    // Origins inside primitive boxes, and rays lying in their face planes (leaf boxes of the BVH).
    std::vector<Bounds3f> boxes;
    for_each_kind(t, [&](auto kind, const auto& table) {
        if constexpr (decltype(kind)::bounded)
            for (std::size_t i = 0; i < table.count; ++i) boxes.push_back(decltype(kind)::bounds(table, i));
    });
    for (const WideNode& node : bvh.nodes)
        for (int j = 0; j < kBvhWidth; ++j)
            if (node.child[j] != kEmptyChild)
                boxes.push_back({{node.bounds[0][j], node.bounds[1][j], node.bounds[2][j]},
                                 {node.bounds[3][j], node.bounds[4][j], node.bounds[5][j]}});
    for (std::size_t i = 0; i < n_random && !boxes.empty(); ++i) {
        const Bounds3f& b = boxes[rng.next() % boxes.size()];
        const Vec3<float> inside{rng.uniform(b.lo.x, b.hi.x), rng.uniform(b.lo.y, b.hi.y), rng.uniform(b.lo.z, b.hi.z)};
        rays.push_back({inside, rng.direction()});
        // In the face plane x = lo.x (or hi), direction with a zero x component of either sign.
        Vec3<float> d = rng.direction();
        Vec3<float> o = inside;
        const int axis = int(rng.next() % 3);
        const bool hi = rng.next() & 1;
        const float zero = (rng.next() & 1) ? 0.0f : -0.0f;
        if (axis == 0) o.x = hi ? b.hi.x : b.lo.x, d.x = zero;
        if (axis == 1) o.y = hi ? b.hi.y : b.lo.y, d.y = zero;
        if (axis == 2) o.z = hi ? b.hi.z : b.lo.z, d.z = zero;
        // Start outside the box, along the face, so the ray grazes it.
        rays.push_back({o - d * 30.0f, d});
        rays.push_back({o, d});
    }
    RaySoA r;
    r.resize(rays.size());
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const float t_min = (i % 5 == 0) ? 0.5f : 0.0f;
        const float t_max = (i % 3 == 0) ? rng.uniform(1.0f, 20.0f) : std::numeric_limits<float>::infinity();
        r.set(i, rays[i].first, rays[i].second, t_min, t_max);
    }
    return r;
}

std::uint32_t fbits(float x) { return std::bit_cast<std::uint32_t>(x); }

void check_against_brute_force(const PrimitiveTables& t, const Bvh& bvh, const RaySoA& rays, std::uint64_t seed) {
    using V = simd::floatv;
    std::size_t mismatches = 0, hits = 0, occluded_count = 0;
    for (std::size_t i = 0; i < rays.padded(); i += simd::kWidth) {
        const RayPacket<V> ray = load_rays<V>(rays, i);
        HitPacket<V> ref = no_hit(ray);
        closest_brute_force(t, ray, ref, kAllKinds);
        HitPacket<V> packet = no_hit(ray), single = no_hit(ray);
        closest_brute_force(t, ray, packet, kUnboundedKinds);
        closest_brute_force(t, ray, single, kUnboundedKinds);
        intersect_bvh(bvh, t, ray, packet, Traversal::packet);
        intersect_bvh(bvh, t, ray, single, Traversal::single);
        const auto active = active_lanes(ray);
        const unsigned occ_ref = simd::bits(occluded_brute_force(t, ray, active, kAllKinds));
        const unsigned occ_packet = simd::bits(occluded_packet(bvh, t, ray, active) ||
                                               occluded_brute_force(t, ray, active, kUnboundedKinds));
        const unsigned occ_single = simd::bits(occluded_bvh(bvh, t, ray, active, Traversal::single) ||
                                               occluded_brute_force(t, ray, active, kUnboundedKinds));
        for (std::size_t lane = 0; lane < simd::kWidth && i + lane < rays.count; ++lane) {
            const RayPacket<float> r = load_rays<float>(rays, i + lane);
            HitPacket<float> scalar = no_hit(r);
            closest_brute_force(t, r, scalar, kUnboundedKinds);
            intersect_bvh(bvh, t, r, scalar, Traversal::single);
            const bool occ_scalar =
                occluded_bvh(bvh, t, r, active_lanes(r), Traversal::single) ||
                occluded_brute_force(t, r, active_lanes(r), kUnboundedKinds);
            const float rt = simd::get(ref.t, lane);
            const std::int32_t rk = simd::get(ref.kind, lane), rp = simd::get(ref.prim, lane);
            hits += rk != kMissKind;
            occluded_count += (occ_ref >> lane) & 1u;
            const auto same = [&](float tt, std::int32_t k, std::int32_t p, float u, float v) {
                return fbits(tt) == fbits(rt) && k == rk && p == rp && fbits(u) == fbits(simd::get(ref.u, lane)) &&
                       fbits(v) == fbits(simd::get(ref.v, lane));
            };
            const bool ok =
                same(simd::get(packet.t, lane), simd::get(packet.kind, lane), simd::get(packet.prim, lane),
                     simd::get(packet.u, lane), simd::get(packet.v, lane)) &&
                same(simd::get(single.t, lane), simd::get(single.kind, lane), simd::get(single.prim, lane),
                     simd::get(single.u, lane), simd::get(single.v, lane)) &&
                same(scalar.t, scalar.kind, scalar.prim, scalar.u, scalar.v) &&
                ((occ_packet >> lane) & 1u) == ((occ_ref >> lane) & 1u) &&
                ((occ_single >> lane) & 1u) == ((occ_ref >> lane) & 1u) && occ_scalar == bool((occ_ref >> lane) & 1u);
            if (!ok && mismatches++ < 5) {
                INFO("seed " << seed << " ray " << i + lane << " org (" << r.org.x << ", " << r.org.y << ", " << r.org.z
                             << ") dir (" << r.dir.x << ", " << r.dir.y << ", " << r.dir.z << ") brute t=" << rt
                             << " kind=" << rk << " prim=" << rp << " packet t=" << simd::get(packet.t, lane) << "/"
                             << simd::get(packet.prim, lane) << " single t=" << simd::get(single.t, lane) << "/"
                             << simd::get(single.prim, lane) << " scalar t=" << scalar.t << "/" << scalar.prim
                             << " occluded ref " << ((occ_ref >> lane) & 1u) << " packet " << ((occ_packet >> lane) & 1u)
                             << " single " << ((occ_single >> lane) & 1u) << " scalar " << occ_scalar);
                CHECK(ok);
            }
        }
    }
    INFO("seed " << seed << ": " << rays.count << " rays, " << hits << " hits, " << occluded_count << " occluded");
    CHECK(mismatches == 0);
    // The scenes are built so that the ray sets are not trivial.
    CHECK(hits > rays.count / 10);
    CHECK(occluded_count > rays.count / 10);
}

}  // namespace

TEST_CASE("intersect_bvh: equals brute force on random sphere scenes") {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const PrimitiveTables t = random_scene(SceneKind::spheres, seed, 200 + 150 * seed);
        const Bvh bvh = build_bvh(t);
        check_against_brute_force(t, bvh, test_rays(t, bvh, seed * 7919, 1500), seed);
    }
}

TEST_CASE("intersect_bvh: equals brute force on random triangle scenes") {
    for (std::uint64_t seed : {11u, 12u, 13u}) {
        const PrimitiveTables t = random_scene(SceneKind::triangles, seed, 300 + 100 * (seed - 10));
        const Bvh bvh = build_bvh(t);
        check_against_brute_force(t, bvh, test_rays(t, bvh, seed * 7919, 1500), seed);
    }
}

TEST_CASE("intersect_bvh: equals brute force on mixed spheres, triangles and a plane") {
    for (std::uint64_t seed : {21u, 22u}) {
        const PrimitiveTables t = random_scene(SceneKind::mixed, seed, 400);
        const Bvh bvh = build_bvh(t);
        check_against_brute_force(t, bvh, test_rays(t, bvh, seed * 7919, 1500), seed);
    }
}

TEST_CASE("intersect_bvh: tiny scenes (one primitive, one leaf, empty)") {
    for (std::size_t n : {0u, 1u, 5u, 9u}) {
        const std::uint64_t seed = 100 + n;
        const PrimitiveTables t = random_scene(SceneKind::mixed, seed, n);
        const Bvh bvh = build_bvh(t);
        INFO("n = " << n << " seed " << seed);
        CHECK(bvh.empty() == (n == 0));
        CHECK(bvh.stats.primitives == n);
        const RaySoA rays = test_rays(t, bvh, seed, 400);
        using V = simd::floatv;
        for (std::size_t i = 0; i < rays.padded(); i += simd::kWidth) {
            const RayPacket<V> ray = load_rays<V>(rays, i);
            HitPacket<V> ref = no_hit(ray), got = no_hit(ray);
            closest_brute_force(t, ray, ref, kAllKinds);
            closest_brute_force(t, ray, got, kUnboundedKinds);
            intersect_bvh(bvh, t, ray, got, Traversal::single);
            CHECK(simd::all(simd::to_float_mask(ref.prim == got.prim) && simd::to_float_mask(ref.kind == got.kind) &&
                            (ref.t == got.t || (ref.t != ref.t))));
        }
    }
}

TEST_CASE("intersect_bvh: rays with NaN or Inf in origin or direction hit nothing in any traversal") {
    // NaN slab distances drop out of the traversal's max/min, which would open every child slot,
    // the empty ones included (a NaN origin once crashed single-ray any-hit traversal).
    const PrimitiveTables t = random_scene(SceneKind::mixed, 31, 400);
    const Bvh bvh = build_bvh(t);
    constexpr float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const float bad[] = {nan, inf, -inf};
    RaySoA rays;
    rays.resize(8 * 6 * 3);
    std::size_t k = 0;
    for (float b : bad)
        for (int component = 0; component < 6; ++component)
            for (int variant = 0; variant < 8; ++variant, ++k) {
                float v[6] = {0.5f * float(variant) - 2.0f, 0.25f, -12.0f, 0.01f * float(variant), 0.02f, 1.0f};
                v[component] = b;
                rays.set(k, {v[0], v[1], v[2]}, {v[3], v[4], v[5]}, 0.0f, inf);
            }
    using V = simd::floatv;
    for (std::size_t i = 0; i < rays.padded(); i += simd::kWidth) {
        const RayPacket<V> ray = load_rays<V>(rays, i);
        const simd::mask_t<V> active = active_lanes(ray);
        HitPacket<V> ref = no_hit(ray);
        closest_brute_force(t, ray, ref, kAllKinds);
        CHECK(simd::none(hit_lanes(ref)));
        CHECK(simd::none(occluded_brute_force(t, ray, active, kAllKinds)));
        for (Traversal mode : {Traversal::packet, Traversal::single}) {
            HitPacket<V> got = no_hit(ray);
            intersect_bvh(bvh, t, ray, got, mode);
            CHECK(simd::none(hit_lanes(got)));
            CHECK(simd::none(occluded_bvh(bvh, t, ray, active, mode)));
        }
        for (std::size_t lane = 0; lane < simd::kWidth; ++lane) {
            const RayPacket<float> r = load_rays<float>(rays, i + lane);
            HitPacket<float> scalar = no_hit(r);
            intersect_bvh(bvh, t, r, scalar, Traversal::single);
            CHECK(scalar.kind == kMissKind);
            CHECK(!occluded_bvh(bvh, t, r, active_lanes(r), Traversal::single));
        }
    }
    // Tiles of such rays (non-coherent: they fall back to packets) as well.
    RayPacket<V> tile[kTilePackets];
    HitPacket<V> hits[kTilePackets];
    simd::mask_t<V> active[kTilePackets], blocked[kTilePackets];
    for (int p = 0; p < kTilePackets; ++p) {
        tile[p] = load_rays<V>(rays, std::size_t(p) * simd::kWidth);
        hits[p] = no_hit(tile[p]);
        active[p] = active_lanes(tile[p]);
    }
    intersect_tile(bvh, t, tile, hits, kTilePackets);
    occluded_tile(bvh, t, tile, active, blocked, kTilePackets);
    for (int p = 0; p < kTilePackets; ++p) {
        CHECK(simd::none(hit_lanes(hits[p])));
        CHECK(simd::none(blocked[p]));
    }
}

TEST_CASE("build_bvh: the same tree at 1 and 2 threads") {
    const std::uint64_t seed = 77;
    INFO("seed " << seed);
    PrimitiveTables t = random_scene(SceneKind::mixed, seed, 80000);
    Bvh one, two;
    tbb::task_arena(1).execute([&] { one = build_bvh(t); });
    tbb::task_arena(2).execute([&] { two = build_bvh(t); });
    REQUIRE(one.nodes.size() == two.nodes.size());
    REQUIRE(one.leaves.size() == two.leaves.size());
    CHECK(std::memcmp(one.nodes.data(), two.nodes.data(), one.nodes.size() * sizeof(WideNode)) == 0);
    CHECK(std::memcmp(one.leaves.data(), two.leaves.data(), one.leaves.size() * sizeof(BvhLeaf)) == 0);
    const auto& a = std::get<kind_id<TriangleKind>>(one.tables).ids;
    const auto& b = std::get<kind_id<TriangleKind>>(two.tables).ids;
    CHECK(a == b);
    CHECK(one.stats.primitives == 80000);  // the plane stays outside
}

// Degenerate inputs exercise the builder's fallbacks: all-NaN triangles (empty bounds: dropped),
// thousands of coincident triangles (no SAH plane separates equal centroids: object-median
// splits), and spheres sharing those centroids (several kinds: separated by kind first).
TEST_CASE("build_bvh: degenerate inputs give a valid tree, the same at 1 and 2 threads") {
    const std::uint64_t seed = 31;
    INFO("seed " << seed);
    const PrimitiveTables base = random_scene(SceneKind::mixed, seed, 12000);
    const auto& bs = table_of<SphereKind>(base);
    const auto& bt = table_of<TriangleKind>(base);
    constexpr std::size_t kCoincidentTris = 3000, kCoincidentSpheres = 400, kNanTris = 150;
    PrimitiveTables t;
    auto& spheres = table_of<SphereKind>(t);
    auto& tris = table_of<TriangleKind>(t);
    spheres.resize(bs.count + kCoincidentSpheres);
    tris.resize(bt.count + kCoincidentTris + kNanTris);
    for (std::size_t i = 0; i < bs.count; ++i)
        spheres.set(i, {bs.center_x[i], bs.center_y[i], bs.center_z[i]}, bs.radius[i], 0);
    for (std::size_t i = 0; i < bt.count; ++i)
        tris.set(i, {bt.v0_x[i], bt.v0_y[i], bt.v0_z[i]}, {bt.v1_x[i], bt.v1_y[i], bt.v1_z[i]},
                 {bt.v2_x[i], bt.v2_y[i], bt.v2_z[i]}, 0);
    const Vec3<float> c{1.5f, 2.0f, -0.5f};
    for (std::size_t i = 0; i < kCoincidentSpheres; ++i) spheres.set(bs.count + i, c, 0.75f, 0);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t i = 0; i < kCoincidentTris + kNanTris; ++i) {
        const bool bad = i % 21 == 20 && i / 21 < kNanTris;
        const std::size_t k = bt.count + i;
        if (bad) tris.set(k, {nan, nan, nan}, {nan, nan, nan}, {nan, nan, nan}, 0);
        else tris.set(k, c + Vec3<float>{-1, -1, 0}, c + Vec3<float>{1, -1, 0}, c + Vec3<float>{0, 1, 0}, 0);
    }
    Bvh one, two;
    tbb::task_arena(1).execute([&] { one = build_bvh(t); });
    tbb::task_arena(2).execute([&] { two = build_bvh(t); });
    CHECK(one.stats.primitives == spheres.count + tris.count - kNanTris);
    REQUIRE(one.nodes.size() == two.nodes.size());
    REQUIRE(one.leaves.size() == two.leaves.size());
    CHECK(std::memcmp(one.nodes.data(), two.nodes.data(), one.nodes.size() * sizeof(WideNode)) == 0);
    CHECK(std::memcmp(one.leaves.data(), two.leaves.data(), one.leaves.size() * sizeof(BvhLeaf)) == 0);
    CHECK(std::get<kind_id<TriangleKind>>(one.tables).ids == std::get<kind_id<TriangleKind>>(two.tables).ids);
    CHECK(std::get<kind_id<SphereKind>>(one.tables).ids == std::get<kind_id<SphereKind>>(two.tables).ids);
    // Every primitive with finite bounds in exactly one leaf of at most kMaxLeafSize entries.
    std::vector<int> seen_s(spheres.count), seen_t(tris.count);
    for (const BvhLeaf& leaf : one.leaves) {
        CHECK(leaf.count >= 1);
        CHECK(leaf.count <= kMaxLeafSize);
        const bool sphere = leaf.kind == kind_id<SphereKind>;
        const auto& ids = sphere ? std::get<kind_id<SphereKind>>(one.tables).ids : std::get<kind_id<TriangleKind>>(one.tables).ids;
        for (int e = leaf.begin; e < leaf.begin + leaf.count; ++e) ++(sphere ? seen_s : seen_t)[static_cast<std::size_t>(ids[e])];
    }
    std::size_t missing = 0, repeated = 0;
    for (int x : seen_s) missing += x == 0, repeated += x > 1;
    for (std::size_t i = 0; i < tris.count; ++i) {
        const bool bad = i >= bt.count && (i - bt.count) % 21 == 20 && (i - bt.count) / 21 < kNanTris;
        if (bad) CHECK(seen_t[i] == 0);
        else missing += seen_t[i] == 0, repeated += seen_t[i] > 1;
    }
    CHECK(missing == 0);
    CHECK(repeated == 0);
    // Rays aimed from the random primitives' boxes (an empty box would give NaN origins) and
    // the tree's boxes.
    check_against_brute_force(t, one, test_rays(base, one, seed * 7919, 1200), seed);
}

TEST_CASE("build_bvh: every bounded primitive is in exactly one leaf") {
    const PrimitiveTables t = random_scene(SceneKind::mixed, 5, 3000);
    const Bvh bvh = build_bvh(t);
    std::vector<int> seen_s(table_of<SphereKind>(t).count), seen_t(table_of<TriangleKind>(t).count);
    for (const BvhLeaf& leaf : bvh.leaves) {
        CHECK(leaf.count >= 1);
        CHECK(leaf.count <= kMaxLeafSize);
        auto& seen = leaf.kind == kind_id<SphereKind> ? seen_s : seen_t;
        const auto& ids = leaf.kind == kind_id<SphereKind> ? std::get<kind_id<SphereKind>>(bvh.tables).ids
                                                            : std::get<kind_id<TriangleKind>>(bvh.tables).ids;
        for (int e = leaf.begin; e < leaf.begin + leaf.count; ++e) ++seen[static_cast<std::size_t>(ids[e])];
    }
    for (int s : seen_s) CHECK(s == 1);
    for (int s : seen_t) CHECK(s == 1);
    CHECK(bvh.stats.memory_bytes > 0);
}

namespace {

// Coherent tiles: 64 rays from one origin (camera-like) or from 64 nearby points toward one
// point (shadow-like), through an 8 x 8 grid of directions; some tiles straddle an axis so their
// direction signs differ (the fallback path).
void check_tiles(const PrimitiveTables& t, const Bvh& bvh, std::uint64_t seed, int tiles) {
    using V = simd::floatv;
    SplitMix rng{seed};
    std::size_t mismatches = 0, hits = 0, blocked_count = 0;
    for (int tile = 0; tile < tiles; ++tile) {
        const bool shadow = tile % 2 == 1;
        const Vec3<float> eye = rng.in_box(-14, 14);
        const Vec3<float> target = rng.in_box(-8, 8);
        const float spread = rng.uniform(0.001f, 0.3f);
        RayPacket<V> ray[kTilePackets];
        alignas(32) float ox[64], oy[64], oz[64], dx[64], dy[64], dz[64], tmin[64], tmax[64];
        for (int k = 0; k < 64; ++k) {
            const Vec3<float> aim{target.x + spread * float(k % 8 - 4), target.y + spread * float(k / 8 - 4), target.z};
            Vec3<float> o = eye;
            if (shadow) o = {aim.x + rng.uniform(-0.5f, 0.5f), aim.y + rng.uniform(-0.5f, 0.5f), aim.z};
            const Vec3<float> to = shadow ? eye - o : aim - eye;
            const Vec3<float> d = normalize(to);
            ox[k] = o.x, oy[k] = o.y, oz[k] = o.z, dx[k] = d.x, dy[k] = d.y, dz[k] = d.z;
            tmin[k] = shadow ? 1e-3f : 0.0f;
            tmax[k] = shadow ? length(to) : std::numeric_limits<float>::infinity();
            if (k == 13 && tile % 5 == 0) tmin[k] = 1.0f, tmax[k] = 0.0f;  // an inactive lane
        }
        HitPacket<V> got[kTilePackets];
        simd::mask_t<V> active[kTilePackets], blocked[kTilePackets];
        for (int p = 0; p < kTilePackets; ++p) {
            const int b = 8 * p;
            ray[p] = {{simd::load<V>(ox + b), simd::load<V>(oy + b), simd::load<V>(oz + b)},
                      {simd::load<V>(dx + b), simd::load<V>(dy + b), simd::load<V>(dz + b)},
                      simd::load<V>(tmin + b), simd::load<V>(tmax + b)};
            got[p] = no_hit(ray[p]);
            closest_brute_force(t, ray[p], got[p], kUnboundedKinds);
            active[p] = active_lanes(ray[p]) && !occluded_brute_force(t, ray[p], active_lanes(ray[p]), kUnboundedKinds);
        }
        intersect_tile(bvh, t, ray, got, kTilePackets);
        occluded_tile(bvh, t, ray, active, blocked, kTilePackets);
        for (int p = 0; p < kTilePackets; ++p) {
            HitPacket<V> ref = no_hit(ray[p]);
            closest_brute_force(t, ray[p], ref, kAllKinds);
            const auto act = active_lanes(ray[p]);
            const unsigned occ_ref = simd::bits(occluded_brute_force(t, ray[p], act, kAllKinds));
            const unsigned occ_got =
                simd::bits(blocked[p] || occluded_brute_force(t, ray[p], act, kUnboundedKinds));
            const bool same = simd::all(ref.t == got[p].t || ref.t != ref.t) &&
                              simd::all(simd::to_float_mask(ref.prim == got[p].prim)) &&
                              simd::all(simd::to_float_mask(ref.kind == got[p].kind)) && occ_ref == occ_got;
            hits += static_cast<std::size_t>(simd::count(hit_lanes(ref)));
            blocked_count += static_cast<std::size_t>(std::popcount(occ_ref));
            if (!same && mismatches++ < 5) {
                INFO("seed " << seed << " tile " << tile << " packet " << p << " occluded ref " << occ_ref << " got "
                             << occ_got);
                CHECK(same);
            }
        }
    }
    INFO("seed " << seed << ": " << tiles << " tiles, " << hits << " hits, " << blocked_count << " blocked");
    CHECK(mismatches == 0);
    CHECK(hits > std::size_t(tiles) * 4);
    CHECK(blocked_count > std::size_t(tiles) * 2);
}

}  // namespace

TEST_CASE("intersect_tile: equals brute force on coherent tiles (spheres, triangles, mixed)") {
    for (std::uint64_t seed : {31u, 32u, 33u}) {
        const auto kind = seed == 31 ? SceneKind::spheres : (seed == 32 ? SceneKind::triangles : SceneKind::mixed);
        const PrimitiveTables t = random_scene(kind, seed, 600);
        const Bvh bvh = build_bvh(t);
        check_tiles(t, bvh, seed, 120);
    }
}
