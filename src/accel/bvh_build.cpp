// SPDX-License-Identifier: Apache-2.0
// src/accel/bvh_build.cpp — binned SAH construction of the 8-wide BVH (see bvh.hpp).
//
// Algorithm: Wald 2007 binned SAH (bins on the centroid bounds of each range, all three axes in
// one pass, prefix/suffix sweep), a node's binary splits collapsed into up to 8 children by always
// splitting the open child of largest surface area (Embree's BVH8 builder). Leaves: at most
// max_leaf_size primitives of one kind. Ranges above 2048 primitives choose their plane from a
// fixed-stride sample of 1024..2047 primitives; the partition always sees every primitive.
//
// Data layout (the costs are memory passes and page faults, not arithmetic):
//  * PrimRef: 32 bytes, one floatv: lo.x lo.y lo.z kind | -hi.x -hi.y -hi.z index. A box union is
//    one simd::min over the 8 lanes (the kind/index lanes of an accumulated box are ignored); the
//    centroid is kept doubled, c2 = lo + hi (exact: 2c), so binning needs no 0.5 multiply.
//  * Partitions are in place and accumulate both children's boxes, centroid bounds and kinds on
//    the way, so no pass over a range recomputes them.
//  * The SAH sweep visits only the planes just right of non-empty bins (at most the range size
//    per axis), with leaf costs from a table: small ranges no longer pay for 3 x 31 planes.
//  * Ranges of >= kParallelSubtrees primitives become "top" nodes whose children build in
//    parallel tbb tasks; smaller inner children are built serially into a "fragment" (nodes and
//    leaves in depth-first order, local indices) in thread-local arena chunks. Assembly numbers
//    top nodes and fragments depth first, then copies the fragments into the flat arrays in
//    parallel, adding their offsets: the result is the depth-first layout of a serial build.
//  * Large buffers ask for transparent huge pages before their first touch (page faults cost
//    ~10 us per 4 KiB page on this VM).
// Determinism: bins hold exact min/max and integer counts; partitions are serial and follow
// std::partition's swap sequence; the sample and every split depend only on the input order; the
// assembly is a fixed depth-first numbering. So the tree is a function of the input alone, at any
// thread count.
#include "src/accel/bvh.hpp"

#include "src/accel/leaf_kernels.hpp"

#include <sys/mman.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <vector>

namespace lanecast {
namespace {

using simd::floatv;

constexpr int kMaxBins = 32;
constexpr std::size_t kParallelReduce = 1u << 15;    // ranges this large are bounded in parallel
constexpr std::size_t kParallelSubtrees = 1u << 12;  // ranges this large build children in parallel
// Ranges above 2x this bin a sample of this size (the partition still sees every primitive).
constexpr std::size_t kSampleTarget = 1u << 10;
constexpr int kMaxDepth = 100;  // deeper ranges split at the object median
// Relative widening of primitive boxes: far above the few-ulp error of a kernel's hit point.
constexpr float kBoxPad = 0x1p-20f;
constexpr float kInf = std::numeric_limits<float>::infinity();

// ---- memory -------------------------------------------------------------------------------------

constexpr std::size_t kHugePage = std::size_t(1) << 21;

// Advise transparent huge pages for the whole 2 MiB pages inside [p, p + bytes) (a hint).
void advise_huge(void* p, std::size_t bytes) noexcept {
    const auto begin = (reinterpret_cast<std::uintptr_t>(p) + kHugePage - 1) & ~(kHugePage - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHugePage - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

// An uninitialised buffer of trivially copyable T; from 2 MiB up, 2 MiB aligned and advised for
// huge pages.
template <class T>
class HugeBuffer {
public:
    HugeBuffer() = default;
    explicit HugeBuffer(std::size_t n) : size_(n) {
        const std::size_t bytes = std::max<std::size_t>(n, 1) * sizeof(T);
        const std::size_t align = bytes >= kHugePage ? kHugePage : 64;
        const std::size_t rounded = (bytes + align - 1) / align * align;
        data_.reset(static_cast<T*>(std::aligned_alloc(align, rounded)));
        if (!data_) throw std::bad_alloc();
        if (align == kHugePage) advise_huge(data_.get(), rounded);
    }
    T* data() const noexcept { return data_.get(); }
    std::size_t size() const noexcept { return size_; }
    T& operator[](std::size_t i) const noexcept { return data_.get()[i]; }

private:
    struct Free {
        void operator()(T* p) const noexcept { std::free(p); }
    };
    std::unique_ptr<T, Free> data_;
    std::size_t size_ = 0;
};

// Reserve exactly n elements of a vector, advised for huge pages before anything touches them.
template <class Vector>
void reserve_advised(Vector& v, std::size_t n) {
    v.reserve(n);
    advise_huge(v.data(), n * sizeof(typename Vector::value_type));
}

// ---- primitive references and ranges -------------------------------------------------------------

struct alignas(32) PrimRef {
    float v[8];  // lo.x lo.y lo.z kind | -hi.x -hi.y -hi.z index (kind, index: tag())
    floatv box() const noexcept { return simd::load<floatv>(v); }
    float c2(int a) const noexcept { return v[a] - v[a + 4]; }  // 2 x centroid = lo + hi
    // lo + hi | -(lo + hi) in lanes 0-2 | 4-6 (lanes 3, 7 meaningless): the doubled centroid in
    // the [lo, -hi] layout of a box, so centroid bounds are one simd::min too. The halves are
    // exchanged with a TableGather (one vpermps of the loaded ref).
    floatv c2_box() const noexcept {
        alignas(32) static constexpr std::int32_t kSwap[8] = {4, 5, 6, 7, 0, 1, 2, 3};
        return box() - simd::TableGather<floatv>(simd::load_index<floatv>(kSwap), 8)(v);
    }
    std::int32_t kind() const noexcept { return std::bit_cast<std::int32_t>(v[3]) - kTagBias; }
    std::int32_t index() const noexcept { return std::bit_cast<std::int32_t>(v[7]) - kTagBias; }
    // kind and index are stored biased by the bits of 1.0f: normal floats, so the lanes the box
    // arithmetic drags along never hold denormals (which cost microcode assists on x86).
    static constexpr std::int32_t kTagBias = 0x3f800000;
    static float tag(std::int32_t x) noexcept { return std::bit_cast<float>(x + kTagBias); }
};
static_assert(sizeof(PrimRef) == 32);

// Half the surface area of a [lo, -hi] box (non-empty).
float half_area(const floatv& b) noexcept {
    alignas(32) float t[8];
    simd::store(t, b);
    const float ex = -t[4] - t[0], ey = -t[5] - t[1], ez = -t[6] - t[2];
    return ex * ey + ey * ez + ez * ex;
}

// Box, doubled-centroid bounds (both [lo, -hi]) and kinds of a set of refs (exact in any merge
// order).
struct Acc {
    floatv box = floatv(kInf), cbox = floatv(kInf);
    std::int32_t kind_lo = std::numeric_limits<std::int32_t>::max();
    std::int32_t kind_hi = std::numeric_limits<std::int32_t>::min();

    [[gnu::always_inline]] void add(const PrimRef& r) noexcept {
        box = simd::min(box, r.box());
        cbox = simd::min(cbox, r.c2_box());
        kind_lo = std::min(kind_lo, r.kind());
        kind_hi = std::max(kind_hi, r.kind());
    }
    void merge(const Acc& o) noexcept {
        box = simd::min(box, o.box);
        cbox = simd::min(cbox, o.cbox);
        kind_lo = std::min(kind_lo, o.kind_lo);
        kind_hi = std::max(kind_hi, o.kind_hi);
    }
};

// A contiguous range of refs with its bounds.
struct Range {
    std::size_t begin = 0, end = 0;
    Acc acc;
    std::size_t size() const noexcept { return end - begin; }
    bool one_kind() const noexcept { return acc.kind_lo == acc.kind_hi; }
    // Doubled-centroid bounds: lo (lanes 0-2) and extent (lanes 4-6).
    void centroid_bounds(std::array<float, 3>& lo, std::array<float, 3>& extent) const noexcept {
        alignas(32) float t[8];
        simd::store(t, acc.cbox);
        for (int a = 0; a < 3; ++a) lo[a] = t[a], extent[a] = -t[a + 4] - t[a];
    }
    bool flat_centroids() const noexcept {
        std::array<float, 3> lo, e;
        centroid_bounds(lo, e);
        return e[0] + e[1] + e[2] == 0;
    }
};

Range make_range(const PrimRef* refs, std::size_t begin, std::size_t end) {
    Range r;
    r.begin = begin;
    r.end = end;
    if (end - begin < kParallelReduce) {
        for (std::size_t i = begin; i < end; ++i) r.acc.add(refs[i]);
    } else {
        r.acc = tbb::parallel_reduce(
            tbb::blocked_range<std::size_t>(begin, end, 4096), Acc{},
            [&](const tbb::blocked_range<std::size_t>& br, Acc a) {
                for (std::size_t i = br.begin(); i < br.end(); ++i) a.add(refs[i]);
                return a;
            },
            [](Acc a, const Acc& b) {
                a.merge(b);
                return a;
            });
    }
    return r;
}

Bounds3f to_bounds(const floatv& b) noexcept {
    alignas(32) float t[8];
    simd::store(t, b);
    Bounds3f r;
    r.lo = {t[0], t[1], t[2]};
    r.hi = {-t[4], -t[5], -t[6]};
    return r;
}

Bounds3f padded_box(const Bounds3f& b) noexcept {
    const float m = std::max({std::fabs(b.lo.x), std::fabs(b.lo.y), std::fabs(b.lo.z), std::fabs(b.hi.x),
                              std::fabs(b.hi.y), std::fabs(b.hi.z)});
    const float pad = m * kBoxPad + std::numeric_limits<float>::min();
    Bounds3f r;
    r.lo = {b.lo.x - pad, b.lo.y - pad, b.lo.z - pad};
    r.hi = {b.hi.x + pad, b.hi.y + pad, b.hi.z + pad};
    return r;
}

// ---- binning -------------------------------------------------------------------------------------

struct Binner {
    int bins;
    std::array<float, 3> lo, scale;  // bin = floor((c2 - lo) * scale), clamped; scale 0: flat axis
    floatv lo8, scale8;              // the same in lanes 0-2

    Binner(const Range& r, int n) : bins(n) {
        std::array<float, 3> e;
        r.centroid_bounds(lo, e);
        alignas(32) float l[8] = {}, sc[8] = {};
        for (int a = 0; a < 3; ++a) {
            const float s = e[a] > 0 ? float(n) * 0.99999f / e[a] : 0.0f;
            scale[a] = std::isfinite(s) ? s : 0.0f;
            l[a] = lo[a], sc[a] = scale[a];
        }
        lo8 = simd::load<floatv>(l);
        scale8 = simd::load<floatv>(sc);
    }
    int bin(float c2, int a) const noexcept {
        return static_cast<int>(std::min((c2 - lo[a]) * scale[a], float(bins - 1)));
    }
};

// Per axis and bin: the union of the refs' boxes, their count, and a mask of the non-empty bins.
struct Bins {
    std::array<std::array<floatv, kMaxBins>, 3> box;
    std::array<std::array<std::uint32_t, kMaxBins>, 3> count;
    std::array<std::uint32_t, 3> used{};

    explicit Bins(int n) noexcept {
        for (int a = 0; a < 3; ++a)
            for (int k = 0; k < n; ++k) box[a][k] = floatv(kInf), count[a][k] = 0;
    }
    // Lane a of the bin computation is Binner::bin(r.c2(a), a) exactly (same operations).
    [[gnu::always_inline]] void add(const Binner& b, const PrimRef& r) noexcept {
        const floatv v = r.box();
        alignas(32) float t[8];
        simd::store(t, simd::min((r.c2_box() - b.lo8) * b.scale8, floatv(float(b.bins - 1))));
        for (int a = 0; a < 3; ++a) {
            const int k = static_cast<int>(t[a]);
            box[a][k] = simd::min(box[a][k], v);
            ++count[a][k];
            used[a] |= 1u << k;
        }
    }
};

// ---- output fragments ----------------------------------------------------------------------------

// Thread-local bump allocation in huge-page chunks (fragments need no per-node allocation).
template <class T>
class Arena {
public:
    // Room for at least n elements; commit() afterwards with the number used.
    T* reserve(std::size_t n) {
        if (chunks_.empty() || used_ + n > chunks_.back().size()) {
            chunks_.emplace_back(std::max(4 * n, kMinChunk));
            used_ = 0;
        }
        return chunks_.back().data() + used_;
    }
    void commit(std::size_t n) noexcept { used_ += n; }

private:
    static constexpr std::size_t kMinChunk = 4096 / sizeof(T);
    std::vector<HugeBuffer<T>> chunks_;
    std::size_t used_ = 0;
};

// A serially built subtree: nodes in depth-first order with local child indices (inner >= 0,
// leaves leaf_ref_of(local leaf)); leaves with begin = the global position of their first ref.
struct Fragment {
    const WideNode* nodes = nullptr;
    const BvhLeaf* leaves = nullptr;
    std::int32_t node_count = 0, leaf_count = 0;
    std::int32_t node_base = 0, leaf_base = 0;  // set by the assembly
};

// An inner node of the parallel top of the tree.
struct TopNode {
    int count = 0;
    std::array<Range, kBvhWidth> range;
    std::array<std::unique_ptr<TopNode>, kBvhWidth> top;  // inner child of >= kParallelSubtrees refs
    std::array<Fragment, kBvhWidth> frag;                 // other inner child (frag.nodes != nullptr)
    std::array<std::int32_t, kBvhWidth> ref{};            // final child references (assembly)
    std::int32_t index = 0;
};

void write_node(WideNode& w, const std::array<Range, kBvhWidth>& kids, int n,
                const std::array<std::int32_t, kBvhWidth>& child) noexcept {
    w = WideNode{};  // zero padding: equal trees compare equal byte for byte
    for (int j = 0; j < kBvhWidth; ++j) {
        const bool used = j < n;
        const Bounds3f b = used ? to_bounds(kids[j].acc.box) : Bounds3f{};
        w.bounds[0][j] = b.lo.x;
        w.bounds[1][j] = b.lo.y;
        w.bounds[2][j] = b.lo.z;
        w.bounds[3][j] = b.hi.x;
        w.bounds[4][j] = b.hi.y;
        w.bounds[5][j] = b.hi.z;
        w.child[j] = used ? child[j] : kEmptyChild;
    }
}

// ---- the builder ---------------------------------------------------------------------------------

class Builder {
public:
    Builder(PrimRef* refs, const BvhBuildOptions& o)
        : refs_(refs), bins_(std::clamp(o.bins, 2, kMaxBins)),
          leaf_size_(std::clamp(o.max_leaf_size, 1, kMaxLeafSize)) {
        for (std::uint32_t k = 0; k < kCostTable; ++k)
            cost_[k] = float((k + std::uint32_t(leaf_size_) - 1) / std::uint32_t(leaf_size_));
    }

    bool is_leaf(const Range& r) const noexcept {
        if (r.size() <= 1) return true;
        if (!r.one_kind() || r.size() > std::size_t(kMaxLeafSize)) return false;
        // All centroids equal: no split separates them.
        return r.size() <= std::size_t(leaf_size_) || r.flat_centroids();
    }

    // The root: a top node, or a fragment for small inputs (its node 0 may have one leaf child).
    std::unique_ptr<TopNode> build_top(const Range& r, int depth) {
        auto node = std::make_unique<TopNode>();
        node->count = open_children(r, depth, node->range);
        tbb::parallel_for(0, node->count, [&](int j) {
            const Range& k = node->range[j];
            if (is_leaf(k)) return;
            if (k.size() >= kParallelSubtrees) {
                node->top[j] = build_top(k, depth + 1);
            } else {
                node->frag[j] = build_fragment(k, depth + 1);
            }
        });
        return node;
    }

    // Between reserve and commit the thread must not run another task of this build: a fragment
    // (< kParallelSubtrees refs, so below every parallel threshold) never enters tbb.
    Fragment build_fragment(const Range& r, int depth) {
        static_assert(kParallelSubtrees <= kParallelReduce);
        auto& arena = arenas_.local();
        // A subtree over m refs has at most max(1, m - 1) inner nodes and m leaves.
        Out out{arena.nodes.reserve(std::max<std::size_t>(1, r.size() - 1)), arena.leaves.reserve(r.size())};
        build_serial(r, depth, out);
        arena.nodes.commit(std::size_t(out.node_count));
        arena.leaves.commit(std::size_t(out.leaf_count));
        Fragment f;
        f.nodes = out.nodes;
        f.leaves = out.leaves;
        f.node_count = out.node_count;
        f.leaf_count = out.leaf_count;
        return f;
    }

private:
    struct Out {
        WideNode* nodes;
        BvhLeaf* leaves;
        std::int32_t node_count = 0, leaf_count = 0;
    };
    struct Arenas {
        Arena<WideNode> nodes;
        Arena<BvhLeaf> leaves;
    };

    std::int32_t build_serial(const Range& r, int depth, Out& out) {
        const std::int32_t index = out.node_count++;
        std::array<Range, kBvhWidth> kids;
        const int n = open_children(r, depth, kids);
        std::array<std::int32_t, kBvhWidth> child;
        for (int j = 0; j < n; ++j) {
            if (is_leaf(kids[j])) {
                out.leaves[out.leaf_count] = {static_cast<std::int32_t>(kids[j].begin),
                                              static_cast<std::int16_t>(refs_[kids[j].begin].kind()),
                                              static_cast<std::int16_t>(kids[j].size())};
                child[j] = leaf_ref_of(out.leaf_count++);
            } else {
                child[j] = build_serial(kids[j], depth + 1, out);
            }
        }
        write_node(out.nodes[index], kids, n, child);
        return index;
    }

    // r's children: open ones split, largest surface area first, until there are 8.
    int open_children(const Range& r, int depth, std::array<Range, kBvhWidth>& kids) {
        int n = 1;
        kids[0] = r;
        while (n < kBvhWidth) {
            int best = -1;
            float best_area = -1.0f;
            for (int j = 0; j < n; ++j) {
                if (is_leaf(kids[j])) continue;
                const float area = half_area(kids[j].acc.box);
                if (area > best_area) best_area = area, best = j;
            }
            if (best < 0) break;
            const Range parent = kids[best];
            split(parent, depth, kids[best], kids[n++]);
        }
        return n;
    }

    // Binned SAH split of r; falls back to separating kinds, then to the object median.
    void split(const Range& r, int depth, Range& left, Range& right) {
        if (depth < kMaxDepth) {
            const Binner binner(r, bins_);
            Bins bins(bins_);
            // Large ranges choose their plane from every stride-th primitive (a fixed, input-order
            // sample: still deterministic); the partition itself always sees every primitive.
            const std::size_t stride = std::max<std::size_t>(1, r.size() / kSampleTarget);
            for (std::size_t i = r.begin; i < r.end; i += stride) bins.add(binner, refs_[i]);
            int best_axis = -1, best_bin = 0;
            float best_cost = kInf;
            // Only planes just right of a non-empty bin are evaluated: every plane up to the next
            // non-empty bin makes the same partition at the same cost, and the first one wins ties.
            std::array<int, kMaxBins> used;
            std::array<float, kMaxBins> right_area;
            std::array<std::uint32_t, kMaxBins> right_count;
            for (int a = 0; a < 3; ++a) {
                if (binner.scale[a] == 0.0f) continue;
                int m = 0;
                for (std::uint32_t bits = bins.used[a]; bits != 0; bits &= bits - 1) used[m++] = std::countr_zero(bits);
                floatv acc(kInf);
                std::uint32_t count = 0;
                for (int i = m - 1; i > 0; --i) {
                    acc = simd::min(acc, bins.box[a][used[i]]);
                    count += bins.count[a][used[i]];
                    right_count[i] = count;
                    right_area[i] = half_area(acc);
                }
                acc = floatv(kInf);
                count = 0;
                for (int i = 0; i + 1 < m; ++i) {
                    acc = simd::min(acc, bins.box[a][used[i]]);
                    count += bins.count[a][used[i]];
                    const float cost =
                        half_area(acc) * leaf_cost(count) + right_area[i + 1] * leaf_cost(right_count[i + 1]);
                    if (cost < best_cost) best_cost = cost, best_axis = a, best_bin = used[i] + 1;
                }
            }
            if (best_axis >= 0) {
                partition(r, [&](const PrimRef& p) { return binner.bin(p.c2(best_axis), best_axis) < best_bin; },
                          left, right);
                return;
            }
        }
        std::size_t mid;
        if (!r.one_kind()) {
            // Same centroids, several kinds: separate the kinds (leaves hold one kind).
            mid = static_cast<std::size_t>(std::partition(refs_ + r.begin, refs_ + r.end,
                                                          [&](const PrimRef& p) { return p.kind() == r.acc.kind_lo; }) -
                                           refs_);
        } else {
            mid = r.begin + r.size() / 2;
        }
        left = make_range(refs_, r.begin, mid);
        right = make_range(refs_, mid, r.end);
    }

    // In-place partition of r by pred with std::partition's swap sequence (so the order, and with
    // it every later sample, is that of std::partition), bounding both sides on the way.
    template <class Pred>
    void partition(const Range& r, Pred pred, Range& left, Range& right) noexcept {
        Acc lacc, racc;
        PrimRef* f = refs_ + r.begin;
        PrimRef* l = refs_ + r.end;
        for (;;) {
            for (;;) {
                if (f == l) goto done;
                if (!pred(*f)) break;
                lacc.add(*f);
                ++f;
            }
            --l;  // *f belongs right
            for (;;) {
                if (f == l) {
                    racc.add(*f);
                    goto done;
                }
                if (pred(*l)) break;
                racc.add(*l);
                --l;
            }
            lacc.add(*l);
            racc.add(*f);
            const floatv a = f->box(), b = l->box();  // whole-register swap (no partial stores)
            simd::store(f->v, b);
            simd::store(l->v, a);
            ++f;
        }
    done:
        const auto mid = static_cast<std::size_t>(f - refs_);
        left.begin = r.begin, left.end = mid, left.acc = lacc;
        right.begin = mid, right.end = r.end, right.acc = racc;
    }

    // SAH cost of a leaf of n primitives in units of leaf blocks of the leaf size (a table: the
    // sweep would otherwise divide twice per plane).
    float leaf_cost(std::uint32_t n) const noexcept {
        return n < kCostTable ? cost_[n] : float((n + std::uint32_t(leaf_size_) - 1) / std::uint32_t(leaf_size_));
    }
    static constexpr std::uint32_t kCostTable = 4 * kSampleTarget;

    PrimRef* refs_;
    int bins_;
    int leaf_size_;
    std::array<float, kCostTable> cost_;
    tbb::enumerable_thread_specific<Arenas> arenas_;
};

// ---- assembly ------------------------------------------------------------------------------------

// Depth-first numbering of the top nodes, their leaf children and the fragments' blocks; collects
// the fragments and the top-level leaves (as refs ranges) in that order.
struct Numbering {
    std::int32_t nodes = 0;
    std::vector<TopNode*> tops;
    std::vector<Fragment*> frags;
    std::vector<BvhLeaf> top_leaves;  // begin = global ref position
    std::vector<std::int32_t> top_leaf_index;

    void number(TopNode& t, std::int32_t& leaves, const PrimRef* refs) {
        t.index = nodes++;
        tops.push_back(&t);
        for (int j = 0; j < t.count; ++j) {
            if (t.top[j]) {
                number(*t.top[j], leaves, refs);
                t.ref[j] = t.top[j]->index;
            } else if (t.frag[j].nodes) {
                Fragment& f = t.frag[j];
                f.node_base = nodes;
                f.leaf_base = leaves;
                nodes += f.node_count;
                leaves += f.leaf_count;
                frags.push_back(&f);
                t.ref[j] = f.node_base;
            } else {
                const Range& r = t.range[j];
                top_leaves.push_back({static_cast<std::int32_t>(r.begin), static_cast<std::int16_t>(refs[r.begin].kind()),
                                      static_cast<std::int16_t>(r.size())});
                top_leaf_index.push_back(leaves);
                t.ref[j] = leaf_ref_of(leaves++);
            }
        }
    }
};

}  // namespace

Bvh build_bvh(const PrimitiveTables& tables, const BvhBuildOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    Bvh bvh;
    std::size_t total = 0;
    for_each_kind(tables, [&](auto kind, const auto& table) {
        if constexpr (decltype(kind)::bounded) total += table.count;
    });
    HugeBuffer<PrimRef> refs(total);
    // References in kind order, then table order; primitives with NaN or inverted bounds can
    // never be hit and are dropped (marked with kind -1, then squeezed out in order).
    std::atomic<bool> dropped{false};
    std::size_t offset = 0;
    for_each_kind(tables, [&](auto kind, const auto& table) {
        using Kind = decltype(kind);
        if constexpr (Kind::bounded) {
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, table.count, 4096),
                              [&, offset](const tbb::blocked_range<std::size_t>& br) {
                                  for (std::size_t i = br.begin(); i < br.end(); ++i) {
                                      const Bounds3f b = Kind::bounds(table, i);
                                      PrimRef& r = refs[offset + i];
                                      const Bounds3f p = b.empty() ? Bounds3f{} : padded_box(b);
                                      if (b.empty()) dropped.store(true, std::memory_order_relaxed);
                                      r.v[0] = p.lo.x, r.v[1] = p.lo.y, r.v[2] = p.lo.z;
                                      r.v[4] = -p.hi.x, r.v[5] = -p.hi.y, r.v[6] = -p.hi.z;
                                      r.v[3] = PrimRef::tag(b.empty() ? std::int32_t{-1} : kind_id<Kind>);
                                      r.v[7] = PrimRef::tag(static_cast<std::int32_t>(i));
                                  }
                              });
            offset += table.count;
        }
    });
    std::size_t n = total;
    if (dropped.load()) n = static_cast<std::size_t>(std::remove_if(refs.data(), refs.data() + total,
                                                                     [](const PrimRef& r) { return r.kind() < 0; }) -
                                                      refs.data());
    bvh.stats.primitives = n;
    std::array<std::size_t, PrimitiveKinds::size> per_kind{};
    if (n > 0) {
        const Range all = make_range(refs.data(), 0, n);
        bvh.bounds = to_bounds(all.acc.box);
        Builder builder(refs.data(), options);
        // The root is always a wide node (with a single leaf child for a one-leaf scene).
        std::unique_ptr<TopNode> top;
        Fragment root_frag;
        if (n >= kParallelSubtrees && !builder.is_leaf(all)) {
            top = builder.build_top(all, 0);
        } else {
            root_frag = builder.build_fragment(all, 0);
        }
        Numbering num;
        std::int32_t leaf_total = 0;
        if (top) {
            num.number(*top, leaf_total, refs.data());
        } else {
            num.frags.push_back(&root_frag);
            num.nodes = root_frag.node_count;
            leaf_total = root_frag.leaf_count;
        }
        reserve_advised(bvh.nodes, std::size_t(num.nodes));
        bvh.nodes.resize(std::size_t(num.nodes));
        reserve_advised(bvh.leaves, std::size_t(leaf_total));
        bvh.leaves.resize(std::size_t(leaf_total));
        for (const TopNode* t : num.tops) {
            write_node(bvh.nodes[std::size_t(t->index)], t->range, t->count, t->ref);
        }
        for (std::size_t k = 0; k < num.top_leaves.size(); ++k)
            bvh.leaves[std::size_t(num.top_leaf_index[k])] = num.top_leaves[k];
        tbb::parallel_for(std::size_t(0), num.frags.size(), [&](std::size_t k) {
            const Fragment& f = *num.frags[k];
            WideNode* dst = bvh.nodes.data() + f.node_base;
            for (std::int32_t i = 0; i < f.node_count; ++i) {
                dst[i] = f.nodes[i];
                for (int j = 0; j < kBvhWidth; ++j) {
                    const std::int32_t c = dst[i].child[j];
                    if (c >= 0) dst[i].child[j] = c + f.node_base;
                    else if (is_leaf_ref(c)) dst[i].child[j] = leaf_ref_of(leaf_index_of(c) + f.leaf_base);
                }
            }
            std::copy(f.leaves, f.leaves + f.leaf_count, bvh.leaves.data() + f.leaf_base);
        });
        // Leaf tables in depth-first leaf order: each leaf's entries start where the previous
        // leaf of its kind ended. `source` keeps each leaf's first ref position for the copy.
        std::vector<std::int32_t> source(bvh.leaves.size());
        for (std::size_t k = 0; k < bvh.leaves.size(); ++k) {
            BvhLeaf& leaf = bvh.leaves[k];
            source[k] = leaf.begin;
            auto& next = per_kind[static_cast<std::size_t>(leaf.kind)];
            leaf.begin = static_cast<std::int32_t>(next);
            next += std::size_t(leaf.count);
        }
        std::array<std::int32_t*, PrimitiveKinds::size> column{};
        for_each_kind(bvh.tables, [&](auto kind, auto& leaf_table) {
            using Kind = decltype(kind);
            const std::size_t c = per_kind[kind_id<Kind>];
            if (c == 0) return;
            reserve_advised(leaf_table.ids, c + kMaxLeafSize);
            leaf_table.ids.resize(c + kMaxLeafSize, 0);  // spare entries for block loads
            column[kind_id<Kind>] = leaf_table.ids.data();
        });
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, bvh.leaves.size(), 1024),
                          [&](const tbb::blocked_range<std::size_t>& br) {
                              for (std::size_t k = br.begin(); k < br.end(); ++k) {
                                  const BvhLeaf& leaf = bvh.leaves[k];
                                  std::int32_t* dst = column[static_cast<std::size_t>(leaf.kind)] + leaf.begin;
                                  const PrimRef* src = refs.data() + source[k];
                                  for (int e = 0; e < leaf.count; ++e) dst[e] = src[e].index();
                              }
                          });
        bvh.root = 0;
    }
    for_each_kind(bvh.tables, [&](auto kind, auto& leaf_table) {
        using Kind = decltype(kind);
        leaf_table.count = per_kind[kind_id<Kind>];
        if (leaf_table.ids.empty()) leaf_table.ids.assign(kMaxLeafSize, 0);
        if constexpr (Kind::bounded) {
            LeafOps<Kind>::reorder(std::get<kind_id<Kind>>(tables), leaf_table.ids, leaf_table.count,
                                   leaf_table.table);
        }
    });
    bvh.stats.nodes = bvh.nodes.size();
    bvh.stats.leaves = bvh.leaves.size();
    std::size_t bytes = bvh.nodes.size() * sizeof(WideNode) + bvh.leaves.size() * sizeof(BvhLeaf);
    for_each_kind(bvh.tables, [&](auto kind, const auto& leaf_table) {
        using Kind = decltype(kind);
        bytes += leaf_table.ids.capacity() * sizeof(std::int32_t);
        if constexpr (Kind::bounded) bytes += LeafOps<Kind>::bytes(leaf_table.table);
        // A kind whose rows point into data of their own (a height field's grid) counts it.
        if constexpr (requires(const typename Kind::Table& t) { t.bytes(); })
            bytes += std::get<kind_id<Kind>>(tables).bytes();
    });
    bvh.stats.memory_bytes = bytes;
    bvh.stats.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return bvh;
}

}  // namespace lanecast
