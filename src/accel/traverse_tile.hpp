// SPDX-License-Identifier: Apache-2.0
// src/accel/traverse_tile.hpp — coherent tiles: up to 8 ray packets (64 rays) traversed together
// behind one interval-arithmetic frustum test.
//
// Reshetov, Soupikov & Hurley, "Multi-Level Ray Tracing Algorithm" (SIGGRAPH 2005) and Wald et
// al., "Ray Tracing Deformable Scenes using Dynamic Bounding Volume Hierarchies" (TOG 2007):
// a tile of rays is bounded by intervals of its origins [o_lo, o_hi] and reciprocal directions
// [i_lo, i_hi] per axis; for a box plane b the slab distance of every ray, (b - o) * i, lies in
// the interval spanned by the four corner products, so ONE SIMD test of the node's 8 children
// (children as lanes, as in single-ray traversal) culls a child for all 64 rays. Only children
// that pass are tested per packet (8 rays as lanes, the child broadcast), which yields the mask of
// packets that continue below it. Leaves test each primitive against each active packet, or, for
// kinds that opt in (lockstep_pairs_v, src/accel/leaf_kernels.hpp), against two active packets at
// a time as one simd::Lockstep packet: the same lanes, two dependency chains.
//
// Exactness: rounding is monotonic, so the corner products of the rounded (b - o) bound every
// ray's rounded slab distance, and the frustum passes whenever any ray's own test would (the far
// bound gets the same kFarScale). The per-packet test is packet_child_hits, the hit order is
// closer_than(): results are identical to intersect_packet / brute force. A tile is "coherent"
// only when, over its active lanes, each axis's 1/dir has one sign and is finite, and origins are
// finite; other tiles run intersect_packet / occluded_packet packet by packet.
//
// Set-up is lazy: the frustum comes from the rays' direction intervals (tile_frustum), and the
// packets' reciprocal directions are computed only for tiles whose frustum enters the root's
// children — in images where the model covers a small part, most tiles stop there.
#pragma once

#include "src/accel/traverse.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <type_traits>

namespace lanecast {

inline constexpr int kTilePackets = 8;
static_assert(kTilePackets == int(simd::width_v<simd::floatv>), "per-packet state is compared as one floatv");

namespace detail {

// The tile's interval bounds, one scalar interval per axis (frustum) and the per-packet set-up.
template <class V>
struct TileFrustum {
    bool coherent = false;
    float o_lo[3], o_hi[3], i_lo[3], i_hi[3];
    float t_min;  // smallest t_min of the active rays
};

// The frustum straight from the rays: 1/d is monotonic (and so is its rounding) on each side of
// 0, so over directions d in [d_lo, d_hi] of one sign every lane's 1/d lies in
// [1/d_hi, 1/d_lo], the very values the lanes' own reciprocals bound — six scalar divisions
// instead of the packets' reciprocals, which wait until a tile reaches past the root.
template <class V>
inline TileFrustum<V> tile_frustum(const RayPacket<V>* rays, int count) noexcept {
    constexpr float inf = std::numeric_limits<float>::infinity();
    TileFrustum<V> f;
    V olo[3] = {V(inf), V(inf), V(inf)}, ohi[3] = {V(-inf), V(-inf), V(-inf)};
    V dlo[3] = {V(inf), V(inf), V(inf)}, dhi[3] = {V(-inf), V(-inf), V(-inf)};
    V tmin = V(inf);
    bool any = false;
    for (int p = 0; p < count; ++p) {
        const simd::mask_t<V> act = active_lanes(rays[p]);
        any = any || simd::any(act);
        const V o[3] = {rays[p].org.x, rays[p].org.y, rays[p].org.z};
        const V d[3] = {rays[p].dir.x, rays[p].dir.y, rays[p].dir.z};
        for (int a = 0; a < 3; ++a) {
            olo[a] = simd::min(olo[a], simd::select(act, o[a], V(inf)));
            ohi[a] = simd::max(ohi[a], simd::select(act, o[a], V(-inf)));
            dlo[a] = simd::min(dlo[a], simd::select(act, d[a], V(inf)));
            dhi[a] = simd::max(dhi[a], simd::select(act, d[a], V(-inf)));
        }
        tmin = simd::min(tmin, simd::select(act, rays[p].t_min, V(inf)));
    }
    if (!any) return f;
    bool ok = true;
    for (int a = 0; a < 3; ++a) {
        f.o_lo[a] = simd::reduce_min(olo[a]), f.o_hi[a] = simd::reduce_max(ohi[a]);
        const float d_lo = simd::reduce_min(dlo[a]), d_hi = simd::reduce_max(dhi[a]);
        // NaN directions fail both comparisons; zero components give infinite reciprocals.
        const bool same_sign = (d_lo > 0) || (d_hi < 0);
        f.i_lo[a] = 1.0f / d_hi, f.i_hi[a] = 1.0f / d_lo;
        ok = ok && same_sign && std::isfinite(f.i_lo[a]) && std::isfinite(f.i_hi[a]) && std::isfinite(f.o_lo[a]) &&
             std::isfinite(f.o_hi[a]);
    }
    f.t_min = simd::reduce_min(tmin);
    f.coherent = ok;
    return f;
}

// Smallest and largest of the four corner products of [x0, x1] x [y0, y1].
template <class L>
[[gnu::always_inline]] inline void corner_products(const L& x0, const L& x1, const L& y0, const L& y1, L& lo, L& hi) noexcept {
    const L a = x0 * y0, b = x0 * y1, c = x1 * y0, d = x1 * y1;
    lo = simd::min(simd::min(a, b), simd::min(c, d));
    hi = simd::max(simd::max(a, b), simd::max(c, d));
}

// Frustum test of the 8 children of n (lanes): bit j set when some ray of the tile may enter
// child j before t_limit. t_near: the frustum's entry distance per child (a sort key), stored
// as one aligned floatv: the array must be alignas(kChildLanesAlignment).
template <class V>
[[gnu::always_inline]] inline unsigned frustum_hits(const WideNode& n, const TileFrustum<V>& f, float t_limit, float (&t_near)[kBvhWidth]) noexcept {
    using L = simd::floatv;
    L tn = L(f.t_min), tf = L(std::numeric_limits<float>::infinity());
    for (int a = 0; a < 3; ++a) {
        const bool neg = f.i_hi[a] < 0;
        const L near_b = simd::load<L>(n.bounds[neg ? a + 3 : a]);
        const L far_b = simd::load<L>(n.bounds[neg ? a : a + 3]);
        const L olo = L(f.o_lo[a]), ohi = L(f.o_hi[a]), ilo = L(f.i_lo[a]), ihi = L(f.i_hi[a]);
        L nlo, nhi, flo, fhi;
        corner_products(near_b - ohi, near_b - olo, ilo, ihi, nlo, nhi);
        corner_products(far_b - ohi, far_b - olo, ilo, ihi, flo, fhi);
        tn = simd::max(tn, nlo);
        tf = simd::min(tf, fhi);
    }
    tf = tf * L(kFarScale);
    simd::store<L>(t_near, tn);
    // Empty slots (lo = +inf, hi = -inf) give +inf - o = +inf near distances: never set.
    return simd::bits((tn <= tf) && (tn <= L(t_limit)));
}

template <class V>
[[gnu::always_inline]] inline float max_lane(const V& v) noexcept {
    return simd::reduce_max(v);
}

// True when no ray of the tile can enter the root's children: the tiles of an image that see
// only background (most of W3's and W4's, docs/workloads.md) end here, before any per-packet set-up.
template <class V>
inline bool tile_misses_root(const Bvh& bvh, const TileFrustum<V>& f) noexcept {
    if (bvh.root < 0) return false;  // a leaf root: its box is not stored, the packets test it
    alignas(kChildLanesAlignment) float t_near[kBvhWidth];
    return frustum_hits(bvh.nodes[static_cast<std::size_t>(bvh.root)], f, std::numeric_limits<float>::infinity(), t_near) == 0;
}

// The packets' kernel set-ups (Precalcs: the triangle's shear and axis masks, ~400 bytes per
// packet), each constructed in place when its packet first reaches a leaf. Raw storage because
// value-initialising eight of them (3 KiB of stores) on every tile cost more than the whole
// traversal of a tile that misses the model.
template <class V>
struct LazyPrecalcs {
    static_assert(std::is_trivially_destructible_v<Precalcs<V>>);
    struct alignas(Precalcs<V>) Slot {
        unsigned char bytes[sizeof(Precalcs<V>)];
    };
    Slot slot[kTilePackets];
    unsigned ready = 0;  // packets whose slot holds a constructed set-up

    [[gnu::always_inline]] void prepare(unsigned packets, const RayPacket<V>* rays) noexcept {
        for (unsigned b = packets & ~ready; b; b &= b - 1) {
            const int p = std::countr_zero(b);
            ::new (static_cast<void*>(slot[p].bytes)) Precalcs<V>(make_precalcs(rays[p]));
        }
        ready |= packets;
    }
    // Only for p in a prepared packet set.
    const Precalcs<V>& operator[](int p) const noexcept {
        return *std::launder(reinterpret_cast<const Precalcs<V>*>(slot[p].bytes));
    }
};

struct TileEntry {
    std::int32_t ref;
    unsigned packets;
    float key;
};

// A lockstep_pairs kind's leaf (leaf_kernels.hpp): fn(p0, p1, ray2, pre2) for the packets of
// `packets` two by two, lowest first, ray2 being packets p0 and p1 as one Lockstep packet and pre2
// the kind's set-up for it. Returns the packet left over (a mask of at most one), which the
// caller runs alone.
template <class Kind, class V, class Fn>
inline unsigned for_each_packet_pair(unsigned packets, const RayPacket<V>* rays, Fn&& fn) noexcept {
    for (; std::popcount(packets) >= 2; packets &= packets - 1, packets &= packets - 1) {
        const int p0 = std::countr_zero(packets);
        const int p1 = std::countr_zero(packets & (packets - 1));
        const RayPacket<simd::Lockstep<V>> ray2 = pair_packets(rays[p0], rays[p1]);
        fn(p0, p1, ray2, LeafOps<Kind>::template precalc<simd::Lockstep<V>>(ray2));
    }
    return packets;
}

}  // namespace detail

// Closest hits of `count` (<= 8) packets of coherent rays, narrowing hits[0..count).
template <class V, class Acc = DefaultAccuracy>
inline void intersect_tile(const Bvh& bvh, const PrimitiveTables& tables, const RayPacket<V>* rays, HitPacket<V>* hits,
                           int count, const Acc& acc = {}) noexcept {
    using namespace detail;
    static_assert(simd::is_simd_v<V>, "tiles are packets of SIMD lanes");
    if (bvh.empty() || count <= 0) return;
    const TileFrustum<V> f = tile_frustum(rays, count);
    if (!f.coherent) {
        for (int p = 0; p < count; ++p) intersect_packet(bvh, tables, rays[p], hits[p], acc);
        return;
    }
    if (tile_misses_root(bvh, f)) return;
    PacketBoxRay<V> boxes[kTilePackets];
    for (int p = 0; p < count; ++p) boxes[p] = packet_box_ray(rays[p]);
    LazyPrecalcs<V> pre;  // each packet's kernel set-up, made when the packet first reaches a leaf
    unsigned live = 0;
    alignas(32) float t_far[kTilePackets] = {};  // largest closest-hit distance of each packet so far
    for (int p = 0; p < count; ++p) {
        if (simd::any(active_lanes(rays[p]))) live |= 1u << p;
        t_far[p] = max_lane(simd::select(active_lanes(rays[p]), hits[p].t, V(-std::numeric_limits<float>::infinity())));
    }
    const auto limit = [&](unsigned packets) {
        float m = -std::numeric_limits<float>::infinity();
        for (unsigned b = packets; b; b &= b - 1) m = std::max(m, t_far[std::countr_zero(b)]);
        return m;
    };
    TileEntry stack[kTraversalStack];
    int sp = 0;
    stack[sp++] = {bvh.root, live, -std::numeric_limits<float>::infinity()};
    while (sp > 0) {
        TileEntry top = stack[--sp];
        // Packets whose every closest hit is already nearer than the child's frustum entry stop.
        // (One compare of the 8 packets' distances: no branch per packet.)
        top.packets &= ~simd::bits(simd::load<simd::floatv>(t_far) < simd::floatv(top.key));
        if (top.packets == 0) continue;
        std::int32_t ref = top.ref;
        unsigned packets = top.packets;
        while (ref >= 0) {
            const WideNode& n = bvh.nodes[static_cast<std::size_t>(ref)];
            alignas(kChildLanesAlignment) float t_near[kBvhWidth];
            unsigned children = frustum_hits(n, f, limit(packets), t_near);
            const int base = sp;
            for (; children; children &= children - 1) {
                const int j = std::countr_zero(children);
                unsigned mask = 0;
                for (unsigned b = packets; b; b &= b - 1) {
                    const int p = std::countr_zero(b);
                    V tn;
                    // Branch-free: which packets pass is unpredictable, so a branch here would be
                    // mispredicted per packet test.
                    mask |= unsigned(simd::any(packet_child_hits(n, j, boxes[p], hits[p].t, tn))) << p;
                }
                if (mask == 0) continue;
                const TileEntry e{n.child[j], mask, t_near[j]};
                int k = sp++;
                while (k > base && stack[k - 1].key < e.key) {
                    stack[k] = stack[k - 1];
                    --k;
                }
                stack[k] = e;
            }
            if (sp > base) {
                const TileEntry next = stack[--sp];
                ref = next.ref;
                packets = next.packets;
            } else {
                ref = kEmptyChild;
            }
        }
        if (!is_leaf_ref(ref)) continue;
        pre.prepare(packets, rays);
        const BvhLeaf& leaf = bvh.leaves[static_cast<std::size_t>(leaf_index_of(ref))];
        with_kind(leaf.kind, [&](auto kind) {
            using Kind = decltype(kind);
            if constexpr (Kind::bounded) with_kernel_policy<Kind>(acc, [&](auto policy) {
                using P = decltype(policy);
                const auto& lt = std::get<kind_id<Kind>>(bvh.tables);
                const auto& table = std::get<kind_id<Kind>>(tables);
                unsigned singles = packets;
                if constexpr (lockstep_pairs_v<Kind>) {
                    singles = for_each_packet_pair<Kind>(packets, rays, [&](int p0, int p1, const auto& ray2, const auto& pk) {
                        auto hit2 = pair_packets(hits[p0], hits[p1]);
                        for (int e = leaf.begin; e < leaf.begin + leaf.count; ++e) {
                            LeafOps<Kind>::template intersect<simd::Lockstep<V>, P>(lt, table, pk, e, ray2, hit2);
                        }
                        split_packets(hit2, hits[p0], hits[p1]);
                        for (const int p : {p0, p1}) {
                            t_far[p] = max_lane(simd::select(active_lanes(rays[p]), hits[p].t,
                                                             V(-std::numeric_limits<float>::infinity())));
                        }
                    });
                }
                for (unsigned b = singles; b; b &= b - 1) {
                    const int p = std::countr_zero(b);
                    const auto& pk = std::get<kind_id<Kind>>(pre[p]);
                    for (int e = leaf.begin; e < leaf.begin + leaf.count; ++e) {
                        LeafOps<Kind>::template intersect<V, P>(lt, table, pk, e, rays[p], hits[p]);
                    }
                    t_far[p] = max_lane(
                        simd::select(active_lanes(rays[p]), hits[p].t, V(-std::numeric_limits<float>::infinity())));
                }
            });
        });
    }
}

// Any hits of `count` (<= 8) packets: blocked[p] gets the lanes (among active[p]) blocked.
template <class V, class Acc = DefaultAccuracy>
inline void occluded_tile(const Bvh& bvh, const PrimitiveTables& tables, const RayPacket<V>* rays,
                          const simd::mask_t<V>* active, simd::mask_t<V>* blocked, int count,
                          const Acc& acc = {}) noexcept {
    using namespace detail;
    static_assert(simd::is_simd_v<V>, "tiles are packets of SIMD lanes");
    constexpr float inf = std::numeric_limits<float>::infinity();
    for (int p = 0; p < count; ++p) blocked[p] = simd::mask_of<V>(false);
    if (bvh.empty() || count <= 0) return;
    PacketBoxRay<V> boxes[kTilePackets];
    RayPacket<V> masked[kTilePackets];
    for (int p = 0; p < count; ++p) {
        masked[p] = rays[p];
        // Inactive lanes become empty segments so the frustum ignores them.
        masked[p].t_min = simd::select(active[p], rays[p].t_min, V(1));
        masked[p].t_max = simd::select(active[p], rays[p].t_max, V(0));
    }
    const TileFrustum<V> f = tile_frustum(masked, count);
    if (!f.coherent) {
        for (int p = 0; p < count; ++p) blocked[p] = occluded_packet(bvh, tables, rays[p], active[p], acc);
        return;
    }
    if (tile_misses_root(bvh, f)) return;
    for (int p = 0; p < count; ++p) boxes[p] = packet_box_ray(masked[p]);
    LazyPrecalcs<V> pre;  // made when a packet first reaches a leaf
    V t_limit[kTilePackets];
    unsigned live = 0;
    float t_far = -inf;
    for (int p = 0; p < count; ++p) {
        t_limit[p] = simd::select(active[p], rays[p].t_max, V(-inf));
        if (simd::any(active[p])) live |= 1u << p;
        t_far = std::max(t_far, max_lane(t_limit[p]));
    }
    struct Entry {
        std::int32_t ref;
        unsigned packets;
    };
    Entry stack[kTraversalStack];
    int sp = 0;
    stack[sp++] = {bvh.root, live};
    while (sp > 0) {
        const Entry top = stack[--sp];
        const unsigned packets = top.packets & live;
        if (packets == 0) continue;
        if (is_leaf_ref(top.ref)) {
            pre.prepare(packets, rays);
            const BvhLeaf& leaf = bvh.leaves[static_cast<std::size_t>(leaf_index_of(top.ref))];
            with_kind(leaf.kind, [&](auto kind) {
                using Kind = decltype(kind);
                if constexpr (Kind::bounded) with_kernel_policy<Kind>(acc, [&](auto policy) {
                    using P = decltype(policy);
                    const auto& lt = std::get<kind_id<Kind>>(bvh.tables);
                    const auto& table = std::get<kind_id<Kind>>(tables);
                    unsigned singles = packets;
                    if constexpr (lockstep_pairs_v<Kind>) {
                        singles = for_each_packet_pair<Kind>(packets, rays, [&](int p0, int p1, const auto& ray2, const auto& pk) {
                            using T = simd::Lockstep<V>;
                            const simd::mask_t<T> active2{active[p0], active[p1]};
                            simd::mask_t<T> blocked2{blocked[p0], blocked[p1]};
                            for (int e = leaf.begin; e < leaf.begin + leaf.count; ++e) {
                                blocked2 = blocked2 ||
                                           (active2 && LeafOps<Kind>::template occluded<T, P>(lt, table, pk, e, ray2));
                            }
                            blocked[p0] = blocked2.lo;
                            blocked[p1] = blocked2.hi;
                            for (const int p : {p0, p1}) {
                                if (simd::all(blocked[p] || simd::mask_not(active[p]))) live &= ~(1u << p);
                                t_limit[p] = simd::select(blocked[p], V(-inf), t_limit[p]);
                            }
                        });
                    }
                    for (unsigned b = singles; b; b &= b - 1) {
                        const int p = std::countr_zero(b);
                        const auto& pk = std::get<kind_id<Kind>>(pre[p]);
                        for (int e = leaf.begin; e < leaf.begin + leaf.count; ++e) {
                            blocked[p] = blocked[p] ||
                                         (active[p] && LeafOps<Kind>::template occluded<V, P>(lt, table, pk, e, rays[p]));
                        }
                        if (simd::all(blocked[p] || simd::mask_not(active[p]))) live &= ~(1u << p);
                        t_limit[p] = simd::select(blocked[p], V(-inf), t_limit[p]);
                    }
                });
            });
            if (live == 0) return;
            continue;
        }
        const WideNode& n = bvh.nodes[static_cast<std::size_t>(top.ref)];
        alignas(kChildLanesAlignment) float t_near[kBvhWidth];
        for (unsigned children = frustum_hits(n, f, t_far, t_near); children; children &= children - 1) {
            const int j = std::countr_zero(children);
            unsigned mask = 0;
            for (unsigned b = packets; b; b &= b - 1) {
                const int p = std::countr_zero(b);
                V tn;
                mask |= unsigned(simd::any(packet_child_hits(n, j, boxes[p], t_limit[p], tn))) << p;  // branch-free
            }
            if (mask) stack[sp++] = {n.child[j], mask};
        }
    }
}

}  // namespace lanecast
