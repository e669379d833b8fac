// SPDX-License-Identifier: Apache-2.0
// src/accel/bvh.hpp — an 8-wide bounding volume hierarchy over every bounded primitive kind.
//
// Build: top-down binned SAH (Wald, "On fast Construction of SAH-based Bounding Volume
// Hierarchies", IRT 2007: 32 bins per axis on the centroid bounds), made 8-wide the way Embree's
// BVH8 builder does it (Wald, Benthin & Boulos, "Getting Rid of Packets", IRT 2008): a node's
// range is split binarily, always splitting the child with the largest surface area, until it
// has 8 children or no child is worth splitting. Every decision depends only on the primitives
// (bins hold exact min/max and integer counts, so a parallel reduction gives the same bins as a
// serial one; partitions are serial), so the tree is identical at any thread count.
//
// Layout (Structure of Arrays inside each node): WideNode holds the 8 child boxes as 6 columns of
// 8 floats, so one ray is tested against all 8 children with one SIMD instruction sequence. Empty
// child slots hold the inverted box lo = +inf, hi = -inf, which the sign-selected slab test below
// always rejects. Leaves hold 1..8 primitives of ONE kind, contiguous in a per-kind copy of that
// kind's table in leaf order (LeafTable), so a leaf is one SIMD block: one ray against up to 8
// primitives as lanes. Each LeafTable keeps the primitives' original indices: hits report (and
// closer_than() orders by) the scene's own primitive index, so BVH and brute force agree bit for
// bit, ties included.
//
// Conservative boxes: primitive boxes are widened by a few float ulps of their coordinates'
// magnitude, and the traversal's slab test follows Ize, "Robust BVH Ray Traversal", JCGT 2(2),
// 2013 (t = (b - o) * (1/d) with the far distance scaled by 1 + 2 gamma(3)), so a box is never
// culled for a ray that the primitive kernel reports as hitting it.
#pragma once

#include "soa/aligned.hpp"
#include "soa/bounds.hpp"
#include "src/geometry/registry.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <tuple>
#include <type_traits>
#include <vector>

namespace lanecast {

inline constexpr int kBvhWidth = 8;      // children per node (one floatv of boxes)
inline constexpr int kMaxLeafSize = 8;   // primitives per leaf (one floatv of primitives)

// Child references: >= 0 an inner node index; kEmptyChild an unused slot; otherwise a leaf,
// encoded as -2 - leaf index.
inline constexpr std::int32_t kEmptyChild = -1;
constexpr bool is_leaf_ref(std::int32_t ref) noexcept { return ref < kEmptyChild; }
constexpr std::int32_t leaf_index_of(std::int32_t ref) noexcept { return -2 - ref; }
constexpr std::int32_t leaf_ref_of(std::int32_t leaf) noexcept { return -2 - leaf; }

// Eight child boxes in SoA. bounds[a][j]: a = 0,1,2 lo x,y,z; a = 3,4,5 hi x,y,z of child j.
struct alignas(64) WideNode {
    float bounds[6][kBvhWidth];
    std::int32_t child[kBvhWidth];
};
static_assert(sizeof(WideNode) == 256);

// A leaf: `count` primitives of kind `kind`, entries [begin, begin + count) of that kind's
// LeafTable.
struct BvhLeaf {
    std::int32_t begin;
    std::int16_t kind;
    std::int16_t count;
};

// Per-kind primitives in leaf order. `ids` maps a leaf entry to the primitive's index in the
// scene's table. Kinds with a block kernel in src/accel/leaf_kernels.hpp also keep a reordered
// copy of their table (`table`). Both hold kMaxLeafSize spare entries past `count` (zeros, never
// reported: block lanes past a leaf's count are masked), so a block load at any leaf start stays
// in bounds.
template <class Kind>
struct LeafTable {
    AlignedVector<std::int32_t> ids;
    std::size_t count = 0;
    typename Kind::Table table;
};

namespace detail {
template <class List>
struct leaf_tables;
template <class... Kinds>
struct leaf_tables<KindList<Kinds...>> {
    using type = std::tuple<LeafTable<Kinds>...>;
};
}  // namespace detail
using LeafTables = detail::leaf_tables<PrimitiveKinds>::type;

// Peak memory of the build per bounded primitive, beyond the scene's own tables and the
// reordered table copy of each kind (the scene's memory estimate, src/scene/budget.cpp): the
// PrimRef array (32 bytes each, bvh_build.cpp), the fragments' nodes and leaves in their arenas
// and again in the final arrays (~38 bytes each time: a 256-byte WideNode per ~7.6 primitives
// and an 8-byte BvhLeaf per ~2 at max_leaf_size 3), and the leaf-table ids (4). An estimate: it
// must stay at or above what the build allocates, so the budget check refuses before the build does.
inline constexpr std::size_t kBvhBuildBytesPerPrimitive = 32 + 2 * 38 + 4;

struct BvhStats {
    double build_seconds = 0;
    std::size_t primitives = 0;  // bounded primitives in the tree
    std::size_t nodes = 0;       // wide (inner) nodes
    std::size_t leaves = 0;
    std::size_t memory_bytes = 0;  // nodes + leaves + leaf tables + data of kinds with bytes() (height grids)
    double bytes_per_primitive() const noexcept {
        return primitives ? double(memory_bytes) / double(primitives) : 0.0;
    }
};

struct Bvh {
    std::vector<WideNode, AlignedAllocator<WideNode>> nodes;
    std::vector<BvhLeaf> leaves;
    LeafTables tables;
    // The root reference: 0 (node 0) normally; a leaf reference for a scene of <= 8 primitives
    // of one kind; kEmptyChild for a scene without bounded primitives.
    std::int32_t root = kEmptyChild;
    Bounds3f bounds;
    BvhStats stats;

    bool empty() const noexcept { return root == kEmptyChild; }
};

struct BvhBuildOptions {
    int bins = 32;          // SAH bins per axis (2..32)
    // Ranges of at most this many primitives (of one kind) become leaves; the SAH counts leaf
    // cost in groups of this size. 3 trades traversal speed against build time
    // (bench/bench_bvh.cpp measures both).
    int max_leaf_size = 3;
};

// Builds the BVH over every bounded kind of `tables`. Runs on the calling thread and, for large
// inputs, in tbb tasks of the caller's arena (the CLI limits the arena to --threads). The result
// does not depend on the number of threads.
Bvh build_bvh(const PrimitiveTables& tables, const BvhBuildOptions& options = {});

}  // namespace lanecast
