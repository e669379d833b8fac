// src/accel/bvh_build.cpp — binned SAH construction of the 8-wide BVH (see bvh.hpp).
//
// Algorithm: Wald 2007 binned SAH (bins on the centroid bounds of each range, all three axes in
// one pass, prefix/suffix sweep), a node's binary splits collapsed into up to 8 children by always
// splitting the open child of largest surface area (Embree's BVH8 builder). Leaves: at most
// kMaxLeafSize primitives of one kind. Determinism: bins are exact (float min/max, integer
// counts) whatever order a parallel reduction combines them in; partitions and the final
// depth-first flattening are serial; so the tree is a function of the input alone.
#include "src/accel/bvh.hpp"

#include "src/accel/leaf_kernels.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>

namespace lanecast {
namespace {

constexpr int kMaxBins = 32;
constexpr std::size_t kParallelBinning = 1u << 15;   // ranges this large bin in parallel
constexpr std::size_t kParallelSubtrees = 1u << 12;  // ranges this large build children in parallel
// Ranges above 2x this bin a sample of this size (the partition still sees every primitive).
constexpr std::size_t kSampleTarget = 1u << 10;
constexpr int kMaxDepth = 100;                       // deeper ranges split at the object median
// Relative widening of primitive boxes: far above the few-ulp error of a kernel's hit point.
constexpr float kBoxPad = 0x1p-20f;

struct PrimRef {
    Bounds3f box;
    Vec3<float> centroid;
    std::int32_t kind;
    std::int32_t index;
};

// A contiguous range of refs with its primitive and centroid bounds and the kinds it holds.
struct Range {
    std::size_t begin = 0, end = 0;
    Bounds3f box, cbox;
    std::int32_t kind_lo = 0, kind_hi = 0;
    std::size_t size() const noexcept { return end - begin; }
    bool one_kind() const noexcept { return kind_lo == kind_hi; }
};

// a := a u b for a non-empty b (Bounds3f::extend without its emptiness test: the binning loop).
inline void grow(Bounds3f& a, const Bounds3f& b) noexcept {
    a.lo = {std::min(a.lo.x, b.lo.x), std::min(a.lo.y, b.lo.y), std::min(a.lo.z, b.lo.z)};
    a.hi = {std::max(a.hi.x, b.hi.x), std::max(a.hi.y, b.hi.y), std::max(a.hi.z, b.hi.z)};
}

float axis_of(const Vec3<float>& v, int a) noexcept { return a == 0 ? v.x : (a == 1 ? v.y : v.z); }

Bounds3f padded_box(const Bounds3f& b) noexcept {
    const float m = std::max({std::fabs(b.lo.x), std::fabs(b.lo.y), std::fabs(b.lo.z), std::fabs(b.hi.x),
                              std::fabs(b.hi.y), std::fabs(b.hi.z)});
    const float pad = m * kBoxPad + std::numeric_limits<float>::min();
    Bounds3f r;
    r.lo = {b.lo.x - pad, b.lo.y - pad, b.lo.z - pad};
    r.hi = {b.hi.x + pad, b.hi.y + pad, b.hi.z + pad};
    return r;
}

// Bounds of refs[begin, end): serial below kParallelBinning, else an exact parallel reduction.
Range make_range(const std::vector<PrimRef>& refs, std::size_t begin, std::size_t end) {
    struct Acc {
        Bounds3f box, cbox;
        std::int32_t lo = std::numeric_limits<std::int32_t>::max(), hi = std::numeric_limits<std::int32_t>::min();
        void add(const PrimRef& r) noexcept {
            grow(box, r.box);
            cbox.extend(r.centroid);
            lo = std::min(lo, r.kind);
            hi = std::max(hi, r.kind);
        }
        void merge(const Acc& o) noexcept {
            box.extend(o.box);
            cbox.extend(o.cbox);
            lo = std::min(lo, o.lo);
            hi = std::max(hi, o.hi);
        }
    };
    Acc acc;
    if (end - begin < kParallelBinning) {
        for (std::size_t i = begin; i < end; ++i) acc.add(refs[i]);
    } else {
        acc = tbb::parallel_reduce(
            tbb::blocked_range<std::size_t>(begin, end, 4096), Acc{},
            [&](const tbb::blocked_range<std::size_t>& r, Acc a) {
                for (std::size_t i = r.begin(); i < r.end(); ++i) a.add(refs[i]);
                return a;
            },
            [](Acc a, const Acc& b) {
                a.merge(b);
                return a;
            });
    }
    Range r;
    r.begin = begin;
    r.end = end;
    r.box = acc.box;
    r.cbox = acc.cbox;
    r.kind_lo = acc.lo;
    r.kind_hi = acc.hi;
    return r;
}

struct Binner {
    int bins;
    Vec3<float> lo, scale;  // bin = floor((c - lo) * scale), clamped

    Binner(const Range& r, int n) : bins(n), lo(r.cbox.lo) {
        const Vec3<float> e = r.cbox.extent();
        const auto s = [&](float x) { return x > 0 ? float(n) * 0.99999f / x : 0.0f; };
        scale = {s(e.x), s(e.y), s(e.z)};
    }
    int bin(const Vec3<float>& c, int a) const noexcept {
        const int b = static_cast<int>((axis_of(c, a) - axis_of(lo, a)) * axis_of(scale, a));
        return std::clamp(b, 0, bins - 1);
    }
};

// Per axis and bin: primitive bounds and count (exact to merge in any order).
struct Bin {
    Bounds3f box;
    std::uint32_t count = 0;
    void merge(const Bin& o) noexcept {
        box.extend(o.box);
        count += o.count;
    }
};

struct Bins {
    std::array<std::array<Bin, kMaxBins>, 3> bin;
    void add(const Binner& b, const PrimRef& r) noexcept {
        for (int a = 0; a < 3; ++a) {
            Bin& x = bin[a][b.bin(r.centroid, a)];
            grow(x.box, r.box);
            ++x.count;
        }
    }
    void merge(const Bins& o) noexcept {
        for (int a = 0; a < 3; ++a)
            for (int k = 0; k < kMaxBins; ++k) bin[a][k].merge(o.bin[a][k]);
    }
};

class Builder {
public:
    Builder(std::vector<PrimRef>& refs, const BvhBuildOptions& o)
        : refs_(refs), bins_(std::clamp(o.bins, 2, kMaxBins)),
          leaf_size_(std::clamp(o.max_leaf_size, 1, kMaxLeafSize)) {}

    // An inner node under construction: up to 8 child ranges, inner children built recursively
    // (child[j] null: child j is a leaf).
    struct Node {
        int count = 0;
        std::array<Range, kBvhWidth> child_range;
        std::array<std::unique_ptr<Node>, kBvhWidth> child;
    };

    bool is_leaf(const Range& r) const noexcept {
        if (r.size() <= 1) return true;
        if (!r.one_kind() || r.size() > std::size_t(kMaxLeafSize)) return false;
        // All centroids equal: no split separates them.
        return r.size() <= std::size_t(leaf_size_) || r.cbox.extent().x + r.cbox.extent().y + r.cbox.extent().z == 0;
    }

    // r is not a leaf. Open children are split, largest surface area first, until there are 8.
    std::unique_ptr<Node> build(const Range& r, int depth) {
        auto node = std::make_unique<Node>();
        std::array<Range, kBvhWidth> kids;
        int n = 1;
        kids[0] = r;
        while (n < kBvhWidth) {
            int best = -1;
            float best_area = -1.0f;
            for (int j = 0; j < n; ++j) {
                if (is_leaf(kids[j])) continue;
                const float area = kids[j].box.half_area();
                if (area > best_area) best_area = area, best = j;
            }
            if (best < 0) break;
            const auto [left, right] = split(kids[best], depth);
            kids[best] = left;
            kids[n++] = right;
        }
        node->count = n;
        for (int j = 0; j < n; ++j) node->child_range[j] = kids[j];
        const auto make_child = [&](int j) {
            if (!is_leaf(kids[j])) node->child[j] = build(kids[j], depth + 1);
        };
        if (r.size() >= kParallelSubtrees) {
            tbb::parallel_for(0, n, make_child);
        } else {
            for (int j = 0; j < n; ++j) make_child(j);
        }
        return node;
    }

private:
    // Binned SAH split of r; falls back to separating kinds, then to the object median.
    std::pair<Range, Range> split(const Range& r, int depth) {
        const auto first = refs_.begin() + static_cast<std::ptrdiff_t>(r.begin);
        const auto last = refs_.begin() + static_cast<std::ptrdiff_t>(r.end);
        if (depth < kMaxDepth) {
            const Binner binner(r, bins_);
            Bins bins;
            // Large ranges choose their plane from every stride-th primitive (a fixed, input-order
            // sample: still deterministic); the partition itself always sees every primitive.
            const std::size_t stride = std::max<std::size_t>(1, r.size() / kSampleTarget);
            if (r.size() < kParallelBinning) {
                for (std::size_t i = r.begin; i < r.end; i += stride) bins.add(binner, refs_[i]);
            } else {
                const std::size_t samples = (r.size() + stride - 1) / stride;
                bins = tbb::parallel_reduce(
                    tbb::blocked_range<std::size_t>(0, samples, 2048), Bins{},
                    [&](const tbb::blocked_range<std::size_t>& br, Bins b) {
                        for (std::size_t i = br.begin(); i < br.end(); ++i) b.add(binner, refs_[r.begin + i * stride]);
                        return b;
                    },
                    [](Bins a, const Bins& b) {
                        a.merge(b);
                        return a;
                    });
            }
            int best_axis = -1, best_bin = 0;
            float best_cost = std::numeric_limits<float>::infinity();
            std::array<Bin, kMaxBins> right{};
            for (int a = 0; a < 3; ++a) {
                if (axis_of(binner.scale, a) == 0.0f) continue;
                const auto& b = bins.bin[a];
                Bin acc;
                for (int k = bins_ - 1; k > 0; --k) {
                    acc.merge(b[k]);
                    right[k] = acc;
                }
                acc = Bin{};
                for (int k = 1; k < bins_; ++k) {
                    acc.merge(b[k - 1]);
                    if (acc.count == 0 || right[k].count == 0) continue;
                    const float cost = acc.box.half_area() * leaf_cost(acc.count) +
                                       right[k].box.half_area() * leaf_cost(right[k].count);
                    if (cost < best_cost) best_cost = cost, best_axis = a, best_bin = k;
                }
            }
            if (best_axis >= 0) {
                const auto mid = static_cast<std::size_t>(
                    std::partition(first, last,
                                   [&](const PrimRef& p) { return binner.bin(p.centroid, best_axis) < best_bin; }) -
                    refs_.begin());
                return {make_range(refs_, r.begin, mid), make_range(refs_, mid, r.end)};
            }
        }
        std::size_t mid;
        if (!r.one_kind()) {
            // Same centroids, several kinds: separate the kinds (leaves hold one kind).
            mid = static_cast<std::size_t>(
                std::partition(first, last, [&](const PrimRef& p) { return p.kind == r.kind_lo; }) - refs_.begin());
        } else {
            mid = r.begin + r.size() / 2;
        }
        return {make_range(refs_, r.begin, mid), make_range(refs_, mid, r.end)};
    }

    // SAH cost of a leaf of n primitives in units of leaf blocks of the leaf size.
    float leaf_cost(std::uint32_t n) const noexcept {
        return float((n + std::uint32_t(leaf_size_) - 1) / std::uint32_t(leaf_size_));
    }

    std::vector<PrimRef>& refs_;
    int bins_;
    int leaf_size_;
};

// Inner nodes and leaves of the tree under n (n included): the flat arrays' exact sizes.
void count_nodes(const Builder::Node& n, std::size_t& nodes, std::size_t& leaves) noexcept {
    ++nodes;
    for (int j = 0; j < n.count; ++j) {
        if (n.child[j]) {
            count_nodes(*n.child[j], nodes, leaves);
        } else {
            ++leaves;
        }
    }
}

struct Flattener {
    Bvh& bvh;
    const std::vector<PrimRef>& refs;
    std::array<AlignedVector<std::int32_t>, PrimitiveKinds::size>& ids;

    std::int32_t leaf(const Range& r) {
        const std::int32_t kind = refs[r.begin].kind;
        auto& column = ids[static_cast<std::size_t>(kind)];
        const auto begin = static_cast<std::int32_t>(column.size());
        for (std::size_t i = r.begin; i < r.end; ++i) column.push_back(refs[i].index);
        bvh.leaves.push_back({begin, static_cast<std::int16_t>(kind), static_cast<std::int16_t>(r.size())});
        return leaf_ref_of(static_cast<std::int32_t>(bvh.leaves.size() - 1));
    }

    // Depth-first, parent before children; child boxes in the parent.
    std::int32_t node(const Builder::Node& n) {
        const auto index = static_cast<std::int32_t>(bvh.nodes.size());
        bvh.nodes.emplace_back();
        std::array<std::int32_t, kBvhWidth> child;
        child.fill(kEmptyChild);
        for (int j = 0; j < n.count; ++j) child[j] = n.child[j] ? node(*n.child[j]) : leaf(n.child_range[j]);
        WideNode& w = bvh.nodes[static_cast<std::size_t>(index)];
        for (int j = 0; j < kBvhWidth; ++j) {
            const bool used = j < n.count;
            const Bounds3f& b = n.child_range[j].box;
            constexpr float inf = std::numeric_limits<float>::infinity();
            w.bounds[0][j] = used ? b.lo.x : inf;
            w.bounds[1][j] = used ? b.lo.y : inf;
            w.bounds[2][j] = used ? b.lo.z : inf;
            w.bounds[3][j] = used ? b.hi.x : -inf;
            w.bounds[4][j] = used ? b.hi.y : -inf;
            w.bounds[5][j] = used ? b.hi.z : -inf;
            w.child[j] = child[j];
        }
        return index;
    }
};

}  // namespace

Bvh build_bvh(const PrimitiveTables& tables, const BvhBuildOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    Bvh bvh;
    std::vector<PrimRef> refs;
    std::size_t total = 0;
    for_each_kind(tables, [&](auto kind, const auto& table) {
        if constexpr (decltype(kind)::bounded) total += table.count;
    });
    refs.reserve(total);
    std::array<std::size_t, PrimitiveKinds::size> per_kind{};
    for_each_kind(tables, [&](auto kind, const auto& table) {
        using Kind = decltype(kind);
        if constexpr (Kind::bounded) {
            for (std::size_t i = 0; i < table.count; ++i) {
                const Bounds3f b = Kind::bounds(table, i);
                if (b.empty()) continue;  // NaN or inverted bounds: the primitive can never be hit
                const Bounds3f p = padded_box(b);
                refs.push_back({p, p.centroid(), kind_id<Kind>, static_cast<std::int32_t>(i)});
                ++per_kind[kind_id<Kind>];
            }
        }
    });
    bvh.stats.primitives = refs.size();
    std::array<AlignedVector<std::int32_t>, PrimitiveKinds::size> ids;
    if (!refs.empty()) {
        const Range all = make_range(refs, 0, refs.size());
        bvh.bounds = all.box;
        Builder builder(refs, options);
        // The root is always a wide node (with a single leaf child for a one-leaf scene).
        std::unique_ptr<Builder::Node> root;
        if (builder.is_leaf(all)) {
            root = std::make_unique<Builder::Node>();
            root->count = 1;
            root->child_range[0] = all;
        } else {
            root = builder.build(all, 0);
        }
        // Exact sizes up front: no reallocation (copy and fresh pages) while flattening.
        std::size_t nodes = 0, leaves = 0;
        count_nodes(*root, nodes, leaves);
        bvh.nodes.reserve(nodes);
        bvh.leaves.reserve(leaves);
        for_each_kind(tables, [&](auto kind, const auto&) {
            using Kind = decltype(kind);
            if constexpr (Kind::bounded) ids[static_cast<std::size_t>(kind_id<Kind>)].reserve(per_kind[kind_id<Kind>] + kMaxLeafSize);
        });
        Flattener f{bvh, refs, ids};
        bvh.root = f.node(*root);
    }
    for_each_kind(bvh.tables, [&](auto kind, auto& leaf_table) {
        using Kind = decltype(kind);
        leaf_table.ids = std::move(ids[static_cast<std::size_t>(kind_id<Kind>)]);
        leaf_table.count = leaf_table.ids.size();
        leaf_table.ids.resize(leaf_table.count + kMaxLeafSize, 0);  // spare entries for block loads
        if constexpr (Kind::bounded) {
            LeafOps<Kind>::reorder(std::get<kind_id<Kind>>(tables), leaf_table.ids, leaf_table.count,
                                   leaf_table.table);
        }
    });
    bvh.nodes.shrink_to_fit();
    bvh.leaves.shrink_to_fit();
    bvh.stats.nodes = bvh.nodes.size();
    bvh.stats.leaves = bvh.leaves.size();
    std::size_t bytes = bvh.nodes.size() * sizeof(WideNode) + bvh.leaves.size() * sizeof(BvhLeaf);
    for_each_kind(bvh.tables, [&](auto kind, const auto& leaf_table) {
        using Kind = decltype(kind);
        bytes += leaf_table.ids.capacity() * sizeof(std::int32_t);
        if constexpr (Kind::bounded) bytes += LeafOps<Kind>::bytes(leaf_table.table);
    });
    bvh.stats.memory_bytes = bytes;
    bvh.stats.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return bvh;
}

}  // namespace lanecast
