// SPDX-License-Identifier: Apache-2.0
// src/accel/traverse.hpp — closest-hit and any-hit traversal of the 8-wide BVH.
//
// Two traversals, both stack based and front to back:
//  * single ray against wide nodes (Wald, Benthin & Boulos, "Getting Rid of Packets", IRT 2008;
//    Embree's BVH8 single-ray kernel): the ray is uniform, the node's 8 child boxes are the
//    lanes, one slab-test instruction sequence per node; hit children are visited nearest first;
//    leaves test one ray against up to 8 primitives as lanes. With L = float the same code runs
//    one child and one primitive at a time: the scalar backend.
//  * packet (Wald, Slusallek, Benthin & Wagner, "Interactive Rendering with Coherent Ray
//    Tracing", 2001, on wide nodes): 8 rays as lanes, each child box broadcast; a child is
//    visited when any ray of the packet hits it; leaves test each primitive (broadcast) against
//    the 8 rays.
// Any-hit (occluded) variants stop at the first blocking primitive (packets: when every active
// ray is blocked) and do not order children.
//
// Slab test (Kay-Kajiya with Ize's robustness, JCGT 2013): t = (plane - org) * (1/dir), the near
// plane of each axis chosen by the sign of 1/dir (so dir = -0 picks the far side correctly), far
// distances scaled by kFarScale = 1 + 2 gamma(3) and more. Zero direction components give
// inv = +-inf: a ray off the slab gets +-inf and is culled, a ray inside the open slab gets
// -inf/+inf, and a ray lying exactly in a face plane gets NaN, which the std-semantics max/min
// accumulators ignore (NaN only ever arrives as their second operand): the ray is in the closed
// slab. Empty child slots (lo = +inf, hi = -inf) always give t_near = +inf: never visited.
// Culling is conservative, and hits are chosen by closer_than()'s total order, so the result is
// exactly the brute-force closest hit whatever the visiting order.
//
// Accuracy (src/geometry/accuracy.hpp): every traversal takes an accuracy tag `acc` last (default
// DefaultAccuracy{}, i.e. today's kernels). A static tag fixes the kernels at compile time; a
// RuntimeAccuracy picks each leaf's kernel instantiation from the config once per leaf
// (with_kernel_policy), never per primitive. Box tests do not depend on it.
#pragma once

#include "src/accel/bvh.hpp"
#include "src/accel/exclusion.hpp"
#include "src/accel/leaf_kernels.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <tuple>

namespace lanecast {

inline constexpr float kFarScale = 1.0f + 4.0f * 0x1p-23f;  // >= 1 + 2 gamma(3) (Ize 2013)
inline constexpr int kTraversalStack = 1024;                  // >= 7 * kMaxDepth + 8
// Alignment of a node's per-child distance array (float t_near[kBvhWidth]): the child lanes are
// one floatv (32 bytes, 8 lanes, in every build: a node has eight children whatever the packet
// width), written with an aligned store (frustum_hits), so every such array is declared
// alignas(kChildLanesAlignment). Without it the store's alignment is undefined behaviour, and a
// frame laid out differently faults.
inline constexpr std::size_t kChildLanesAlignment = alignof(simd::floatv);
static_assert(kBvhWidth * sizeof(float) == sizeof(simd::floatv), "a node's children are one floatv of lanes");

enum class Traversal : std::uint8_t {
    packet,  // coherent rays: 8 rays per packet against each child box
    single,  // incoherent rays: one ray against the 8 children of a node
    tile,    // coherent streams: up to 8 packets behind one frustum test (traverse_tile.hpp);
             // a lone packet runs as `packet`
};

namespace detail {

// The lanes a single ray's leaf test spreads a leaf's entries over: the packet type, but never
// wider than a leaf (kMaxLeafSize entries: one floatv), so 16-lane packets use floatv there.
template <class V>
using LeafLanes = std::conditional_t<(simd::width_v<V> > std::size_t(kMaxLeafSize)), simd::floatv, V>;

// Call f(Kind{}) for the kind whose id is `kind`.
template <class F>
inline void with_kind(std::int32_t kind, F&& f) {
    [&]<class... Kinds>(KindList<Kinds...>) {
        (void)((kind == kind_id<Kinds> ? (f(Kinds{}), true) : false) || ...);  // the first match stops the fold
    }(PrimitiveKinds{});
}

template <class V, class List>
struct precalc_tuple;
template <class V, class... Kinds>
struct precalc_tuple<V, KindList<Kinds...>> {
    using type = std::tuple<typename LeafOps<Kinds>::template Pre<V>...>;
    [[gnu::always_inline]] static type make(const RayPacket<V>& ray) noexcept { return {LeafOps<Kinds>::precalc(ray)...}; }
};
template <class V>
using Precalcs = typename precalc_tuple<V, PrimitiveKinds>::type;
template <class V>
[[gnu::always_inline]] inline Precalcs<V> make_precalcs(const RayPacket<V>& ray) noexcept {
    return precalc_tuple<V, PrimitiveKinds>::make(ray);
}

// Reciprocal direction per lane (1/0 = +-inf on purpose, see the header comment).
template <class V>
[[gnu::always_inline]] inline Vec3<V> inverse_direction(const Vec3<V>& d) noexcept {
    return {V(1) / d.x, V(1) / d.y, V(1) / d.z};
}

// Single ray: the rows of WideNode::bounds holding each axis's near and far planes.
struct SingleBoxRay {
    Vec3<float> org, inv;
    float t_min;
    int near[3], far[3];
};
[[gnu::always_inline]] inline SingleBoxRay single_box_ray(const RayPacket<float>& ray) noexcept {
    SingleBoxRay r;
    r.org = ray.org;
    r.inv = inverse_direction(ray.dir);
    r.t_min = ray.t_min;
    const float inv[3] = {r.inv.x, r.inv.y, r.inv.z};
    for (int a = 0; a < 3; ++a) {
        r.near[a] = inv[a] < 0 ? a + 3 : a;
        r.far[a] = inv[a] < 0 ? a : a + 3;
    }
    return r;
}

// Slab test of child boxes starting at column j: all 8 (L = floatv, j = 0) or child j (L = float).
// Returns the hit mask (t_near <= t_far and t_near <= t_limit) and t_near.
template <class L>
[[gnu::always_inline]] inline simd::mask_t<L> child_hits(const WideNode& n, int j, const SingleBoxRay& r, float t_limit, L& t_near) noexcept {
    const auto row = [&](int a) { return simd::load_unaligned<L>(&n.bounds[a][j]); };
    const L nx = (row(r.near[0]) - L(r.org.x)) * L(r.inv.x);
    const L ny = (row(r.near[1]) - L(r.org.y)) * L(r.inv.y);
    const L nz = (row(r.near[2]) - L(r.org.z)) * L(r.inv.z);
    const L fx = (row(r.far[0]) - L(r.org.x)) * L(r.inv.x);
    const L fy = (row(r.far[1]) - L(r.org.y)) * L(r.inv.y);
    const L fz = (row(r.far[2]) - L(r.org.z)) * L(r.inv.z);
    const L tn = simd::max(simd::max(simd::max(L(r.t_min), nx), ny), nz);
    const L tf = simd::min(simd::min(simd::min(L(std::numeric_limits<float>::infinity()), fx), fy), fz) * L(kFarScale);
    t_near = tn;
    return (tn <= tf) && (tn <= L(t_limit));
}

// Hit mask bits and near distances of the 8 children of n for one ray.
template <class L>
[[gnu::always_inline]] inline unsigned node_hits(const WideNode& n, const SingleBoxRay& r, float t_limit, float (&t_near)[kBvhWidth]) noexcept {
    if constexpr (simd::is_simd_v<L>) {
        L tn;
        const unsigned bits = simd::bits(child_hits<L>(n, 0, r, t_limit, tn));
        simd::store_unaligned<L>(t_near, tn);
        return bits;
    } else {
        unsigned bits = 0;
        for (int j = 0; j < kBvhWidth; ++j) {
            if (n.child[j] == kEmptyChild) break;
            float tn;
            if (child_hits<float>(n, j, r, t_limit, tn)) bits |= 1u << j;
            t_near[j] = tn;
        }
        return bits;
    }
}

struct StackEntry {
    std::int32_t ref;
    float t;
};

// Pushes the children in `bits` onto the stack, farthest deepest, and pops the nearest.
[[gnu::always_inline]] inline std::int32_t push_children(const WideNode& n, unsigned bits, const float (&t_near)[kBvhWidth],
                                  StackEntry* stack, int& sp) noexcept {
    const int base = sp;
    while (bits) {
        const int j = std::countr_zero(bits);
        bits &= bits - 1;
        StackEntry e{n.child[j], t_near[j]};
        int k = sp++;
        while (k > base && stack[k - 1].t < e.t) {  // keep [base, sp) sorted by decreasing t
            stack[k] = stack[k - 1];
            --k;
        }
        stack[k] = e;
    }
    return stack[--sp].ref;
}

// True where (t, kind, prim) precedes (bt, bkind, bprim) in closer_than()'s order (both hits).
[[gnu::always_inline]] inline bool precedes(float t, std::int32_t kind, std::int32_t prim, float bt, std::int32_t bkind,
                     std::int32_t bprim) noexcept {
    return t < bt || (t == bt && (kind < bkind || (kind == bkind && prim < bprim)));
}

// Single ray against one leaf (closest hit).
template <class L, class Acc, class Ex = NoExclusion>
[[gnu::always_inline]] inline void leaf_closest(const Bvh& bvh, const PrimitiveTables& tables, const BvhLeaf& leaf,
                         const RayPacket<float>& ray, const RayPacket<L>& lanes_ray, const Precalcs<L>& pre,
                         HitPacket<float>& hit, const Acc& acc, const Ex& ex = {}) noexcept {
    static_assert(!Ex::active || !simd::is_simd_v<L>, "exclusion is a scalar leaf test");
    with_kind(leaf.kind, [&](auto kind) {
        using Kind = decltype(kind);
        if constexpr (Kind::bounded) with_kernel_policy<Kind>(acc, [&](auto policy) {
            using P = decltype(policy);
            using Ops = LeafOps<Kind>;
            const auto& lt = std::get<kind_id<Kind>>(bvh.tables);
            const auto& table = std::get<kind_id<Kind>>(tables);
            if constexpr (Ops::kEntriesAsLanes && simd::is_simd_v<L>) {
                using I = simd::index_t<L>;
                HitPacket<L> h{L(hit.t), L(hit.u), L(hit.v), I(hit.prim), I(hit.kind)};
                Ops::template entries_intersect<L, P>(lt, table, std::get<kind_id<Kind>>(pre), leaf.begin, lanes_ray, h);
                const simd::mask_t<L> accepted =
                    simd::to_float_mask((h.prim != I(hit.prim)) || (h.kind != I(hit.kind))) &&
                    leaf_entry_mask<L>(leaf.count);
                unsigned bits = simd::bits(accepted);
                if (bits == 0) return;
                alignas(32) float t[kBvhWidth], u[kBvhWidth], v[kBvhWidth];
                alignas(32) std::int32_t prim[kBvhWidth];
                simd::store<L>(t, h.t);
                simd::store<L>(u, h.u);
                simd::store<L>(v, h.v);
                simd::store_index<L>(prim, h.prim);
                int best = std::countr_zero(bits);
                for (bits &= bits - 1; bits; bits &= bits - 1) {
                    const int i = std::countr_zero(bits);
                    if (precedes(t[i], kind_id<Kind>, prim[i], t[best], kind_id<Kind>, prim[best])) best = i;
                }
                hit = {t[best], u[best], v[best], prim[best], kind_id<Kind>};
            } else if constexpr (Ops::kEntriesAsLanes) {
                const auto& p = std::get<kind_id<Kind>>(pre);
                for (int e = leaf.begin; e < leaf.begin + leaf.count; ++e) {
                    excluding(ex, hit, [&] { Ops::template entries_intersect<float, P>(lt, table, p, e, ray, hit); });
                }
            } else {
                const auto p = Ops::precalc(ray);
                for (int e = leaf.begin; e < leaf.begin + leaf.count; ++e) {
                    excluding(ex, hit, [&] { Ops::template intersect<float, P>(lt, table, p, e, ray, hit); });
                }
            }
        });
    });
}

template <class L, class Acc>
[[gnu::always_inline]] inline bool leaf_occluded(const Bvh& bvh, const PrimitiveTables& tables, const BvhLeaf& leaf,
                          const RayPacket<float>& ray, const RayPacket<L>& lanes_ray, const Precalcs<L>& pre,
                          const Acc& acc) noexcept {
    bool blocked = false;
    with_kind(leaf.kind, [&](auto kind) {
        using Kind = decltype(kind);
        if constexpr (Kind::bounded) with_kernel_policy<Kind>(acc, [&](auto policy) {
            using P = decltype(policy);
            using Ops = LeafOps<Kind>;
            const auto& lt = std::get<kind_id<Kind>>(bvh.tables);
            const auto& table = std::get<kind_id<Kind>>(tables);
            if constexpr (Ops::kEntriesAsLanes && simd::is_simd_v<L>) {
                blocked = simd::any(Ops::template entries_occluded<L, P>(lt, table, std::get<kind_id<Kind>>(pre),
                                                                        leaf.begin, lanes_ray) &&
                                    leaf_entry_mask<L>(leaf.count));
            } else if constexpr (Ops::kEntriesAsLanes) {
                const auto& p = std::get<kind_id<Kind>>(pre);
                for (int e = leaf.begin; e < leaf.begin + leaf.count && !blocked; ++e) {
                    blocked = Ops::template entries_occluded<float, P>(lt, table, p, e, ray);
                }
            } else {
                const auto p = Ops::precalc(ray);
                for (int e = leaf.begin; e < leaf.begin + leaf.count && !blocked; ++e) {
                    blocked = Ops::template occluded<float, P>(lt, table, p, e, ray);
                }
            }
        });
    });
    return blocked;
}

// True when the ray's origin and direction are finite. Other rays hit no bounded primitive (every
// kernel's contract: NaN or Inf in a ray never hits), and their NaN slab distances would drop out
// of the max/min accumulators and open every child slot, the empty ones included: single-ray
// traversal returns before touching the tree.
[[gnu::always_inline]] inline bool finite_ray(const RayPacket<float>& ray) noexcept {
    return std::isfinite(ray.org.x) && std::isfinite(ray.org.y) && std::isfinite(ray.org.z) &&
           std::isfinite(ray.dir.x) && std::isfinite(ray.dir.y) && std::isfinite(ray.dir.z);
}

}  // namespace detail

// Closest hit of one ray (narrowing `hit`, which may already hold a hit, e.g. from planes).
// L = simd::floatv: SIMD node and leaf tests; L = float: the scalar backend, which may skip one
// primitive (ex: src/render/interfaces.hpp's probe).
template <class L, class Acc = DefaultAccuracy, class Ex = detail::NoExclusion>
inline void intersect_single(const Bvh& bvh, const PrimitiveTables& tables, const RayPacket<float>& ray,
                             HitPacket<float>& hit, const Acc& acc = {}, const Ex& ex = {}) noexcept {
    using namespace detail;
    if (bvh.empty() || !(ray.t_min <= ray.t_max) || !finite_ray(ray)) return;
    const SingleBoxRay br = single_box_ray(ray);
    const RayPacket<L> lanes_ray = broadcast_ray<L>(ray);
    const Precalcs<L> pre = make_precalcs(lanes_ray);
    StackEntry stack[kTraversalStack];
    int sp = 0;
    std::int32_t ref = bvh.root;
    for (;;) {
        while (ref >= 0) {
            const WideNode& n = bvh.nodes[static_cast<std::size_t>(ref)];
            alignas(kChildLanesAlignment) float t_near[kBvhWidth];
            const unsigned bits = node_hits<L>(n, br, hit.t, t_near);
            if (bits == 0) {
                ref = kEmptyChild;
            } else if ((bits & (bits - 1)) == 0) {
                ref = n.child[std::countr_zero(bits)];
            } else {
                ref = push_children(n, bits, t_near, stack, sp);
            }
        }
        if (is_leaf_ref(ref)) {
            leaf_closest<L>(bvh, tables, bvh.leaves[static_cast<std::size_t>(leaf_index_of(ref))], ray, lanes_ray, pre,
                            hit, acc, ex);
        }
        ref = kEmptyChild;
        while (sp > 0) {
            const StackEntry e = stack[--sp];
            if (e.t <= hit.t) {
                ref = e.ref;
                break;
            }
        }
        if (ref == kEmptyChild) return;
    }
}

// Any hit of one ray in [t_min, t_max].
template <class L, class Acc = DefaultAccuracy>
inline bool occluded_single(const Bvh& bvh, const PrimitiveTables& tables, const RayPacket<float>& ray,
                            const Acc& acc = {}) noexcept {
    using namespace detail;
    if (bvh.empty() || !(ray.t_min <= ray.t_max) || !finite_ray(ray)) return false;
    const SingleBoxRay br = single_box_ray(ray);
    const RayPacket<L> lanes_ray = broadcast_ray<L>(ray);
    const Precalcs<L> pre = make_precalcs(lanes_ray);
    std::int32_t stack[kTraversalStack];
    int sp = 0;
    stack[sp++] = bvh.root;
    while (sp > 0) {
        const std::int32_t ref = stack[--sp];
        if (is_leaf_ref(ref)) {
            if (leaf_occluded<L>(bvh, tables, bvh.leaves[static_cast<std::size_t>(leaf_index_of(ref))], ray, lanes_ray,
                                 pre, acc)) {
                return true;
            }
            continue;
        }
        const WideNode& n = bvh.nodes[static_cast<std::size_t>(ref)];
        alignas(kChildLanesAlignment) float t_near[kBvhWidth];
        for (unsigned bits = node_hits<L>(n, br, ray.t_max, t_near); bits; bits &= bits - 1) {
            stack[sp++] = n.child[std::countr_zero(bits)];
        }
    }
    return false;
}

namespace detail {

// Packet slab test of child j (broadcast) against the rays (lanes). neg_*: lanes with 1/dir < 0.
template <class V>
struct PacketBoxRay {
    Vec3<V> org, inv;
    V t_min;
    simd::mask_t<V> neg_x, neg_y, neg_z;
    // Every lane's 1/dir has the same sign per axis (coherent packets): the near and far rows
    // are then chosen once for the packet, as for a single ray, and no lane selects are needed.
    bool uniform;
    int near[3], far[3];
};
template <class V>
[[gnu::always_inline]] inline PacketBoxRay<V> packet_box_ray(const RayPacket<V>& ray) noexcept {
    PacketBoxRay<V> r;
    r.org = ray.org;
    r.inv = inverse_direction(ray.dir);
    r.t_min = ray.t_min;
    r.neg_x = r.inv.x < V(0);
    r.neg_y = r.inv.y < V(0);
    r.neg_z = r.inv.z < V(0);
    constexpr unsigned all = (1u << simd::width_v<V>) - 1u;
    const unsigned sx = simd::bits(r.neg_x), sy = simd::bits(r.neg_y), sz = simd::bits(r.neg_z);
    r.uniform = (sx == 0 || sx == all) && (sy == 0 || sy == all) && (sz == 0 || sz == all);
    const unsigned sign[3] = {sx, sy, sz};
    for (int a = 0; a < 3; ++a) {
        r.near[a] = sign[a] ? a + 3 : a;
        r.far[a] = sign[a] ? a : a + 3;
    }
    return r;
}
template <class V>
[[gnu::always_inline]] inline simd::mask_t<V> packet_child_hits(const WideNode& n, int j, const PacketBoxRay<V>& r, const V& t_limit,
                                         V& t_near) noexcept {
    const auto slab = [&](int a, const V& o, const V& inv, const simd::mask_t<V>& neg, V& tn, V& tf) {
        const V t0 = (V(n.bounds[a][j]) - o) * inv;
        const V t1 = (V(n.bounds[a + 3][j]) - o) * inv;
        tn = simd::select(neg, t1, t0);
        tf = simd::select(neg, t0, t1);
    };
    V nx, ny, nz, fx, fy, fz;
    if (r.uniform) {
        // The same values as the selects below would pick, without them.
        const auto plane = [&](int row, const V& o, const V& inv) { return (V(n.bounds[row][j]) - o) * inv; };
        nx = plane(r.near[0], r.org.x, r.inv.x), fx = plane(r.far[0], r.org.x, r.inv.x);
        ny = plane(r.near[1], r.org.y, r.inv.y), fy = plane(r.far[1], r.org.y, r.inv.y);
        nz = plane(r.near[2], r.org.z, r.inv.z), fz = plane(r.far[2], r.org.z, r.inv.z);
    } else {
        slab(0, r.org.x, r.inv.x, r.neg_x, nx, fx);
        slab(1, r.org.y, r.inv.y, r.neg_y, ny, fy);
        slab(2, r.org.z, r.inv.z, r.neg_z, nz, fz);
    }
    const V tn = simd::max(simd::max(simd::max(r.t_min, nx), ny), nz);
    const V tf = simd::min(simd::min(simd::min(V(std::numeric_limits<float>::infinity()), fx), fy), fz) * V(kFarScale);
    t_near = tn;
    return (tn <= tf) && (tn <= t_limit);
}

// A packet stack entry: the child, its sort key (the entry distance of the first ray that hits
// it) and every ray's entry distance (+inf where the ray misses): popped children are skipped
// unless some ray enters them before its closest hit so far.
template <class V>
struct PacketEntry {
    V t;
    std::int32_t ref;
    float key;
};

}  // namespace detail

// Closest hit of a packet of rays (lanes) traversed together.
template <class V, class Acc = DefaultAccuracy>
inline void intersect_packet(const Bvh& bvh, const PrimitiveTables& tables, const RayPacket<V>& ray,
                             HitPacket<V>& hit, const Acc& acc = {}) noexcept {
    using namespace detail;
    if (bvh.empty() || simd::none(active_lanes(ray))) return;
    const PacketBoxRay<V> br = packet_box_ray(ray);
    const Precalcs<V> pre = make_precalcs(ray);
    constexpr float inf = std::numeric_limits<float>::infinity();
    PacketEntry<V> stack[kTraversalStack];
    int sp = 0;
    stack[sp++] = {V(-inf), bvh.root, -inf};
    while (sp > 0) {
        const PacketEntry<V> top = stack[--sp];
        if (simd::none(top.t <= hit.t)) continue;
        std::int32_t ref = top.ref;
        while (ref >= 0) {
            const WideNode& n = bvh.nodes[static_cast<std::size_t>(ref)];
            // Hit children go onto the stack sorted by decreasing key; the nearest is popped at once.
            const int base = sp;
            for (int j = 0; j < kBvhWidth && n.child[j] != kEmptyChild; ++j) {
                V tn;
                const simd::mask_t<V> m = packet_child_hits(n, j, br, hit.t, tn);
                const unsigned bits = simd::bits(m);
                if (bits == 0) continue;
                const PacketEntry<V> e{simd::select(m, tn, V(inf)), n.child[j],
                                       simd::get(tn, static_cast<std::size_t>(std::countr_zero(bits)))};
                int k = sp++;
                while (k > base && stack[k - 1].key < e.key) {
                    stack[k] = stack[k - 1];
                    --k;
                }
                stack[k] = e;
            }
            ref = sp > base ? stack[--sp].ref : kEmptyChild;
        }
        if (!is_leaf_ref(ref)) continue;
        const BvhLeaf& leaf = bvh.leaves[static_cast<std::size_t>(leaf_index_of(ref))];
        with_kind(leaf.kind, [&](auto kind) {
            using Kind = decltype(kind);
            if constexpr (Kind::bounded) with_kernel_policy<Kind>(acc, [&](auto policy) {
                using P = decltype(policy);
                const auto& lt = std::get<kind_id<Kind>>(bvh.tables);
                const auto& table = std::get<kind_id<Kind>>(tables);
                const auto& p = std::get<kind_id<Kind>>(pre);
                for (int e = leaf.begin; e < leaf.begin + leaf.count; ++e) {
                    LeafOps<Kind>::template intersect<V, P>(lt, table, p, e, ray, hit);
                }
            });
        });
    }
}

// Any hit of a packet: the lanes (among `active`) blocked in [t_min, t_max].
template <class V, class Acc = DefaultAccuracy>
inline simd::mask_t<V> occluded_packet(const Bvh& bvh, const PrimitiveTables& tables, const RayPacket<V>& ray,
                                       simd::mask_t<V> active, const Acc& acc = {}) noexcept {
    using namespace detail;
    simd::mask_t<V> blocked = simd::mask_of<V>(false);
    if (bvh.empty() || simd::none(active)) return blocked;
    const PacketBoxRay<V> br = packet_box_ray(ray);
    const Precalcs<V> pre = make_precalcs(ray);
    // Blocked and inactive lanes get t_limit = -inf: they no longer open any box.
    V t_limit = simd::select(active, ray.t_max, V(-std::numeric_limits<float>::infinity()));
    std::int32_t stack[kTraversalStack];
    int sp = 0;
    stack[sp++] = bvh.root;
    while (sp > 0) {
        const std::int32_t ref = stack[--sp];
        if (is_leaf_ref(ref)) {
            const BvhLeaf& leaf = bvh.leaves[static_cast<std::size_t>(leaf_index_of(ref))];
            with_kind(leaf.kind, [&](auto kind) {
                using Kind = decltype(kind);
                if constexpr (Kind::bounded) with_kernel_policy<Kind>(acc, [&](auto policy) {
                    using P = decltype(policy);
                    const auto& lt = std::get<kind_id<Kind>>(bvh.tables);
                    const auto& table = std::get<kind_id<Kind>>(tables);
                    const auto& p = std::get<kind_id<Kind>>(pre);
                    for (int e = leaf.begin; e < leaf.begin + leaf.count; ++e) {
                        blocked = blocked || (active && LeafOps<Kind>::template occluded<V, P>(lt, table, p, e, ray));
                    }
                });
            });
            if (simd::all(blocked || simd::mask_not(active))) return blocked;
            t_limit = simd::select(blocked, V(-std::numeric_limits<float>::infinity()), t_limit);
            continue;
        }
        const WideNode& n = bvh.nodes[static_cast<std::size_t>(ref)];
        for (int j = 0; j < kBvhWidth && n.child[j] != kEmptyChild; ++j) {
            V tn;
            stack[sp] = n.child[j];  // pushed only if hit, without a branch on the outcome
            sp += int(simd::any(packet_child_hits(n, j, br, t_limit, tn)));
        }
    }
    return blocked;
}

// Closest hit of each lane of a packet (V = floatv: the chosen traversal; V = float: one ray,
// scalar). `hit` may already hold hits (from unbounded kinds).
template <class V, class Acc = DefaultAccuracy>
inline void intersect_bvh(const Bvh& bvh, const PrimitiveTables& tables, const RayPacket<V>& ray, HitPacket<V>& hit,
                          Traversal mode, const Acc& acc = {}) noexcept {
    if constexpr (!simd::is_simd_v<V>) {
        (void)mode;
        intersect_single<float>(bvh, tables, ray, hit, acc);
    } else if (mode != Traversal::single) {
        intersect_packet(bvh, tables, ray, hit, acc);
    } else {
        constexpr std::size_t w = simd::width_v<V>;
        alignas(64) float ox[w], oy[w], oz[w], dx[w], dy[w], dz[w], t0[w], t1[w], ht[w], hu[w], hv[w];
        alignas(64) std::int32_t hp[w], hk[w];
        simd::store<V>(ox, ray.org.x), simd::store<V>(oy, ray.org.y), simd::store<V>(oz, ray.org.z);
        simd::store<V>(dx, ray.dir.x), simd::store<V>(dy, ray.dir.y), simd::store<V>(dz, ray.dir.z);
        simd::store<V>(t0, ray.t_min), simd::store<V>(t1, ray.t_max);
        simd::store<V>(ht, hit.t), simd::store<V>(hu, hit.u), simd::store<V>(hv, hit.v);
        simd::store_index<V>(hp, hit.prim), simd::store_index<V>(hk, hit.kind);
        for (std::size_t i = 0; i < w; ++i) {
            const RayPacket<float> r{{ox[i], oy[i], oz[i]}, {dx[i], dy[i], dz[i]}, t0[i], t1[i]};
            HitPacket<float> h{ht[i], hu[i], hv[i], hp[i], hk[i]};
            intersect_single<detail::LeafLanes<V>>(bvh, tables, r, h, acc);
            ht[i] = h.t, hu[i] = h.u, hv[i] = h.v, hp[i] = h.prim, hk[i] = h.kind;
        }
        hit = {simd::load<V>(ht), simd::load<V>(hu), simd::load<V>(hv), simd::load_index<V>(hp),
               simd::load_index<V>(hk)};
    }
}

// Blocked lanes among `active` (V = float: one ray, scalar).
template <class V, class Acc = DefaultAccuracy>
inline simd::mask_t<V> occluded_bvh(const Bvh& bvh, const PrimitiveTables& tables, const RayPacket<V>& ray,
                                    const simd::mask_t<V>& active, Traversal mode, const Acc& acc = {}) noexcept {
    if constexpr (!simd::is_simd_v<V>) {
        (void)mode;
        return active && occluded_single<float>(bvh, tables, ray, acc);
    } else if (mode != Traversal::single) {
        return occluded_packet(bvh, tables, ray, active, acc);
    } else {
        constexpr std::size_t w = simd::width_v<V>;
        alignas(64) float ox[w], oy[w], oz[w], dx[w], dy[w], dz[w], t0[w], t1[w], out[w];
        simd::store<V>(ox, ray.org.x), simd::store<V>(oy, ray.org.y), simd::store<V>(oz, ray.org.z);
        simd::store<V>(dx, ray.dir.x), simd::store<V>(dy, ray.dir.y), simd::store<V>(dz, ray.dir.z);
        simd::store<V>(t0, ray.t_min), simd::store<V>(t1, ray.t_max);
        const unsigned act = simd::bits(active);
        for (std::size_t i = 0; i < w; ++i) {
            const RayPacket<float> r{{ox[i], oy[i], oz[i]}, {dx[i], dy[i], dz[i]}, t0[i], t1[i]};
            out[i] = ((act >> i) & 1u) && occluded_single<detail::LeafLanes<V>>(bvh, tables, r, acc) ? 1.0f : 0.0f;
        }
        return simd::load<V>(out) != V(0);
    }
}

}  // namespace lanecast
