// SPDX-License-Identifier: Apache-2.0
// src/accel/leaf_kernels.hpp — how BVH leaves run a primitive kind's kernels.
//
// Two shapes of one kernel (docs/design.md, "One kernel template over the lane type"):
//  * block: one ray broadcast to every lane, up to 8 consecutive entries of a LeafTable as lanes
//    (single-ray traversal); lanes past the leaf's count are masked off by the caller;
//  * broadcast: one leaf entry broadcast, the rays of a packet varying (packet traversal).
// Either way the kernel is the kind's own (intersect_sphere, intersect_triangle, ...) fed with the
// primitive's ORIGINAL index, so a BVH hit equals the brute-force hit bit for bit.
//
// LeafOps<Kind> is specialised for kinds whose table is copied into leaf order (spheres,
// triangles): contiguous lane loads. Any other bounded kind gets the generic LeafOps, which calls
// Kind::intersect / Kind::occluded on the scene's own table one entry at a time: correct for every
// kind registered with bounded = true, only without the SIMD block.
//
// Uniform interface (Pre<V> is the kind's per-ray set-up, computed once per traversal):
//   precalc<V>(ray); intersect / occluded (entry e broadcast); and, when kEntriesAsLanes,
//   entries_intersect / entries_occluded (entries e .. e+width-1 as lanes).
// Each kernel entry point takes the accuracy policy tag P last (src/geometry/accuracy.hpp; default
// DefaultAccuracy); the traversal picks P once per leaf with with_kernel_policy<Kind>.
#pragma once

#include "src/accel/accuracy_dispatch.hpp"
#include "src/accel/bvh.hpp"
#include "src/geometry/registry.hpp"

#include <cstdint>

namespace lanecast {

// Original primitive indices of the block starting at leaf entry e (V = floatv), or of entry e.
template <class V>
[[gnu::always_inline]] inline simd::index_t<V> load_leaf_ids(const AlignedVector<std::int32_t>& ids, std::int32_t e) noexcept {
    if constexpr (simd::is_simd_v<V>) {
        return simd::index_t<V>::load_unaligned(&ids[e]);
    } else {
        return ids[e];
    }
}

// Entries [0, count) of a block as a lane mask (lane numbers from a constant column).
alignas(64) inline constexpr float kLaneNumbers[kMaxLeafSize] = {0, 1, 2, 3, 4, 5, 6, 7};
template <class V>
[[gnu::always_inline]] inline simd::mask_t<V> leaf_entry_mask(int count) noexcept {
    static_assert(simd::width_v<V> <= std::size_t(kMaxLeafSize));
    return simd::load<V>(kLaneNumbers) < V(static_cast<float>(count));
}

// Consecutive entries e.. of three columns as lanes, or entry e broadcast.
template <class V>
[[gnu::always_inline]] inline Vec3<V> entries_vec3(const AlignedVector<float>& x, const AlignedVector<float>& y, const AlignedVector<float>& z,
                          std::int32_t e) noexcept {
    return {simd::load_unaligned<V>(&x[e]), simd::load_unaligned<V>(&y[e]), simd::load_unaligned<V>(&z[e])};
}
template <class V>
[[gnu::always_inline]] inline Vec3<V> entry_vec3(const AlignedVector<float>& x, const AlignedVector<float>& y, const AlignedVector<float>& z,
                          std::int32_t e) noexcept {
    return {V(x[e]), V(y[e]), V(z[e])};
}

// Kinds whose packet kernel is latency-bound opt in with `static constexpr bool lockstep_pairs =
// true`: the tile traversal then runs two of a tile's packets in lockstep at their leaves, as one
// simd::Lockstep packet (soa/lanes/pair.hpp; same lanes, two dependency chains): the torus and the
// CSG solid, whose kernels are long dependency chains that one packet leaves the core waiting on
// (docs/performance.md, Kernels).
template <class Kind>
inline constexpr bool lockstep_pairs_v = requires { requires Kind::lockstep_pairs; };

template <class V>
struct NoPrecalc {};

template <class Kind>
struct LeafOps {
    static constexpr bool kEntriesAsLanes = false;
    using Table = typename Kind::Table;
    template <class V>
    using Pre = NoPrecalc<V>;

    static void reorder(const Table&, const AlignedVector<std::int32_t>&, std::size_t, Table&) {}
    static std::size_t bytes(const Table&) noexcept { return 0; }
    template <class V>
    static Pre<V> precalc(const RayPacket<V>&) noexcept {
        return {};
    }
    template <class V, class P = DefaultAccuracy>
    static void intersect(const LeafTable<Kind>& leaf, const Table& scene, const Pre<V>&, std::int32_t e,
                          const RayPacket<V>& ray, HitPacket<V>& hit) noexcept {
        kind_intersect<Kind, P>(scene, static_cast<std::size_t>(leaf.ids[e]), kind_id<Kind>, ray, hit);
    }
    template <class V, class P = DefaultAccuracy>
    static simd::mask_t<V> occluded(const LeafTable<Kind>& leaf, const Table& scene, const Pre<V>&, std::int32_t e,
                                    const RayPacket<V>& ray) noexcept {
        return kind_occluded<Kind, P>(scene, static_cast<std::size_t>(leaf.ids[e]), ray);
    }
};

template <>
struct LeafOps<SphereKind> {
    static constexpr bool kEntriesAsLanes = true;
    using Table = SphereSoA;
    template <class V>
    using Pre = NoPrecalc<V>;

    static void reorder(const Table& s, const AlignedVector<std::int32_t>& ids, std::size_t n, Table& out) {
        // kMaxLeafSize spare entries: a block load at the last leaf's start stays in bounds.
        out.resize(n + kMaxLeafSize);
        out.count = n;
        for (std::size_t e = 0; e < n; ++e) {
            const auto i = static_cast<std::size_t>(ids[e]);
            out.set(e, {s.center_x[i], s.center_y[i], s.center_z[i]}, s.radius[i], s.material[i]);
        }
    }
    static std::size_t bytes(const Table& t) noexcept { return t.center_x.size() * 5 * sizeof(float); }
    template <class V>
    [[gnu::always_inline]] static Pre<V> precalc(const RayPacket<V>&) noexcept {
        return {};
    }
    template <class V, class P = DefaultAccuracy>
    [[gnu::always_inline]] static void entries_intersect(const LeafTable<SphereKind>& leaf, const Table&, const Pre<V>&, std::int32_t e,
                                const RayPacket<V>& ray, HitPacket<V>& hit) noexcept {
        const Table& t = leaf.table;
        intersect_sphere<V, P>(ray, entries_vec3<V>(t.center_x, t.center_y, t.center_z, e),
                         simd::load_unaligned<V>(&t.radius[e]), load_leaf_ids<V>(leaf.ids, e), kind_id<SphereKind>,
                         hit);
    }
    template <class V, class P = DefaultAccuracy>
    [[gnu::always_inline]] static simd::mask_t<V> entries_occluded(const LeafTable<SphereKind>& leaf, const Table&, const Pre<V>&,
                                          std::int32_t e, const RayPacket<V>& ray) noexcept {
        const Table& t = leaf.table;
        return occluded_sphere<V, P>(ray, entries_vec3<V>(t.center_x, t.center_y, t.center_z, e),
                               simd::load_unaligned<V>(&t.radius[e]));
    }
    template <class V, class P = DefaultAccuracy>
    [[gnu::always_inline]] static void intersect(const LeafTable<SphereKind>& leaf, const Table&, const Pre<V>&, std::int32_t e,
                          const RayPacket<V>& ray, HitPacket<V>& hit) noexcept {
        const Table& t = leaf.table;
        intersect_sphere<V, P>(ray, entry_vec3<V>(t.center_x, t.center_y, t.center_z, e), V(t.radius[e]),
                         simd::index_of<V>(leaf.ids[e]), kind_id<SphereKind>, hit);
    }
    template <class V, class P = DefaultAccuracy>
    [[gnu::always_inline]] static simd::mask_t<V> occluded(const LeafTable<SphereKind>& leaf, const Table&, const Pre<V>&, std::int32_t e,
                                    const RayPacket<V>& ray) noexcept {
        const Table& t = leaf.table;
        return occluded_sphere<V, P>(ray, entry_vec3<V>(t.center_x, t.center_y, t.center_z, e), V(t.radius[e]));
    }
};

template <>
struct LeafOps<TriangleKind> {
    static constexpr bool kEntriesAsLanes = true;
    using Table = TriangleSoA;
    template <class V>
    using Pre = TrianglePrecalc<V>;

    static void reorder(const Table& s, const AlignedVector<std::int32_t>& ids, std::size_t n, Table& out) {
        out.resize(n + kMaxLeafSize);
        out.count = n;
        for (std::size_t e = 0; e < n; ++e) {
            const auto i = static_cast<std::size_t>(ids[e]);
            out.set(e, {s.v0_x[i], s.v0_y[i], s.v0_z[i]}, {s.v1_x[i], s.v1_y[i], s.v1_z[i]},
                    {s.v2_x[i], s.v2_y[i], s.v2_z[i]}, s.material[i]);
        }
    }
    static std::size_t bytes(const Table& t) noexcept { return t.v0_x.size() * 10 * sizeof(float); }
    template <class V>
    [[gnu::always_inline]] static Pre<V> precalc(const RayPacket<V>& ray) noexcept {
        return triangle_precalc(ray);
    }
    template <class V, class P = DefaultAccuracy>
    [[gnu::always_inline]] static void entries_intersect(const LeafTable<TriangleKind>& leaf, const Table&, const Pre<V>& pre, std::int32_t e,
                                const RayPacket<V>& ray, HitPacket<V>& hit) noexcept {
        const Table& t = leaf.table;
        intersect_triangle<V, P>(pre, ray, entries_vec3<V>(t.v0_x, t.v0_y, t.v0_z, e), entries_vec3<V>(t.v1_x, t.v1_y, t.v1_z, e),
                           entries_vec3<V>(t.v2_x, t.v2_y, t.v2_z, e), load_leaf_ids<V>(leaf.ids, e),
                           kind_id<TriangleKind>, hit);
    }
    template <class V, class P = DefaultAccuracy>
    [[gnu::always_inline]] static simd::mask_t<V> entries_occluded(const LeafTable<TriangleKind>& leaf, const Table&, const Pre<V>& pre,
                                          std::int32_t e, const RayPacket<V>& ray) noexcept {
        const Table& t = leaf.table;
        return occluded_triangle<V, P>(pre, ray, entries_vec3<V>(t.v0_x, t.v0_y, t.v0_z, e),
                                 entries_vec3<V>(t.v1_x, t.v1_y, t.v1_z, e), entries_vec3<V>(t.v2_x, t.v2_y, t.v2_z, e));
    }
    template <class V, class P = DefaultAccuracy>
    [[gnu::always_inline]] static void intersect(const LeafTable<TriangleKind>& leaf, const Table&, const Pre<V>& pre, std::int32_t e,
                          const RayPacket<V>& ray, HitPacket<V>& hit) noexcept {
        const Table& t = leaf.table;
        intersect_triangle<V, P>(pre, ray, entry_vec3<V>(t.v0_x, t.v0_y, t.v0_z, e), entry_vec3<V>(t.v1_x, t.v1_y, t.v1_z, e),
                           entry_vec3<V>(t.v2_x, t.v2_y, t.v2_z, e), simd::index_of<V>(leaf.ids[e]),
                           kind_id<TriangleKind>, hit);
    }
    template <class V, class P = DefaultAccuracy>
    [[gnu::always_inline]] static simd::mask_t<V> occluded(const LeafTable<TriangleKind>& leaf, const Table&, const Pre<V>& pre,
                                    std::int32_t e, const RayPacket<V>& ray) noexcept {
        const Table& t = leaf.table;
        return occluded_triangle<V, P>(pre, ray, entry_vec3<V>(t.v0_x, t.v0_y, t.v0_z, e),
                                 entry_vec3<V>(t.v1_x, t.v1_y, t.v1_z, e), entry_vec3<V>(t.v2_x, t.v2_y, t.v2_z, e));
    }
};

}  // namespace lanecast
