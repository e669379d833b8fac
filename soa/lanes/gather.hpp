// SPDX-License-Identifier: Apache-2.0
// soa/lanes/gather.hpp — moving lanes between SoA columns and packets: aligned loads and stores,
// gathers (hardware, spilled-index and small-table), index lanes and the lane sequence.
//
// Every path moves the same floats or integers as the scalar base[index], so a gathered lane is
// bit-identical to the scalar instantiation's load whichever path a lane type takes.
#pragma once

#include "soa/lanes/native.hpp"
#include "soa/lanes/pair.hpp"
#include "soa/lanes/scalar.hpp"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace lanecast::simd {

// Columns are 64-byte aligned and padded to kPadWidth (soa/aligned.hpp), so packet loads are
// aligned; a scalar "load" is one element.

template <class V>
inline V load(const scalar_t<V>* p) noexcept {
    if constexpr (is_simd_v<V>) {
        return V::load_aligned(p);
    } else {
        return *p;
    }
}
template <class V>
inline V load_unaligned(const scalar_t<V>* p) noexcept {
    if constexpr (is_simd_v<V>) {
        return V::load_unaligned(p);
    } else {
        return *p;
    }
}
template <class V>
inline void store(scalar_t<V>* p, const V& v) noexcept {
    if constexpr (is_simd_v<V>) {
        v.store_aligned(p);
    } else {
        *p = v;
    }
}
template <class V>
inline void store_unaligned(scalar_t<V>* p, const V& v) noexcept {
    if constexpr (is_simd_v<V>) {
        v.store_unaligned(p);
    } else {
        *p = v;
    }
}

// Gather base[index] per lane. Every lane's index must be valid (inactive lanes use 0).
// (xsimd 8.1's batch::gather is a lane-by-lane loop on AVX2; the vpgatherdd/vgatherdps
// instructions are used directly for the 8-lane types.)
template <class V>
inline V gather(const scalar_t<V>* base, const index_t<V>& index) noexcept {
    if constexpr (is_lockstep_v<V>) {
        using H = decltype(V::lo);
        return {gather<H>(base, index.lo), gather<H>(base, index.hi)};
    } else if constexpr (std::is_same_v<V, floatv>) {
        return floatv(_mm256_i32gather_ps(base, index, 4));
#if LANECAST_HAS_LANES16
    } else if constexpr (std::is_same_v<V, floatv16>) {
        return floatv16(_mm512_i32gather_ps(index, base, 4));
#endif
    } else if constexpr (is_simd_v<V>) {
        return V::gather(base, index);
    } else {
        return base[index];
    }
}

// Index lanes spilled to memory once, for several gathers with the same indices: eight scalar
// loads and inserts beat vgatherdps for a run of gathers from a small table (docs/performance.md,
// Kernels). Both are the same exact loads, so the result is bit-identical to gather(base, index).
template <class V>
struct IndexSpill {
    alignas(32) std::int32_t lane[width_v<V>];
};
template <class V>
inline IndexSpill<V> spill_index(const index_t<V>& index) noexcept {
    IndexSpill<V> s;
    if constexpr (std::is_same_v<V, floatv>) {
        index.store_aligned(s.lane);
    } else {
        static_assert(!is_simd_v<V>, "index spills are for float, double and floatv lanes");
        s.lane[0] = index;
    }
    return s;
}
template <class V>
inline V gather(const scalar_t<V>* base, const IndexSpill<V>& index) noexcept {
    if constexpr (std::is_same_v<V, floatv>) {
        const std::int32_t* i = index.lane;
        __m128 lo = _mm_load_ss(base + i[0]);
        lo = _mm_insert_ps(lo, _mm_load_ss(base + i[1]), 0x10);
        lo = _mm_insert_ps(lo, _mm_load_ss(base + i[2]), 0x20);
        lo = _mm_insert_ps(lo, _mm_load_ss(base + i[3]), 0x30);
        __m128 hi = _mm_load_ss(base + i[4]);
        hi = _mm_insert_ps(hi, _mm_load_ss(base + i[5]), 0x10);
        hi = _mm_insert_ps(hi, _mm_load_ss(base + i[6]), 0x20);
        hi = _mm_insert_ps(hi, _mm_load_ss(base + i[7]), 0x30);
        return floatv(_mm256_insertf128_ps(_mm256_castps128_ps256(lo), hi, 1));
    } else {
        static_assert(!is_simd_v<V>, "index spills are for float, double and floatv lanes");
        return base[index.lane[0]];
    }
}

// Gathers from a small table with one index per lane, for several columns of the same table
// (the ten fields of a material). The column holds `count` entries padded to kPadWidth (soa/aligned.hpp).
// Up to 16 entries the lanes are picked from the loaded table with vpermps (two permutes and a
// blend above 8); larger tables use the index spill above. The 16-lane packet picks from up to
// 16 entries with one vpermps, up to 32 with one vpermt2ps, and gathers beyond. Every path moves
// the same floats, so the result is bit-identical to gather(base, index) and to the scalar
// base[index].
template <class V>
class TableGather {
  public:
    TableGather(const index_t<V>& index, std::size_t count) noexcept : index_(index), count_(count) {
        if constexpr (std::is_same_v<V, floatv>) {
            upper_ = _mm256_castsi256_ps(_mm256_cmpgt_epi32(index, _mm256_set1_epi32(7)));
            if (count_ > 16) spill_ = spill_index<V>(index);
#if LANECAST_HAS_LANES16
        } else if constexpr (std::is_same_v<V, floatv16>) {
#endif
        } else {
            static_assert(!is_simd_v<V>, "table gathers are for float, double and floatv lanes");
        }
    }
    V operator()(const scalar_t<V>* base) const noexcept {
        if constexpr (std::is_same_v<V, floatv>) {
            if (count_ <= 8) return floatv(_mm256_permutevar8x32_ps(_mm256_load_ps(base), index_));
            if (count_ <= 16) {
                const __m256 lo = _mm256_permutevar8x32_ps(_mm256_load_ps(base), index_);
                const __m256 hi = _mm256_permutevar8x32_ps(_mm256_load_ps(base + 8), index_);
                return floatv(_mm256_blendv_ps(lo, hi, upper_));
            }
            return gather<V>(base, spill_);
#if LANECAST_HAS_LANES16
        } else if constexpr (std::is_same_v<V, floatv16>) {
            // The table is 64-byte aligned and padded to kPadWidth (32).
            if (count_ <= 16) return floatv16(_mm512_permutexvar_ps(index_, _mm512_load_ps(base)));
            if (count_ <= 32)
                return floatv16(_mm512_permutex2var_ps(_mm512_load_ps(base), index_, _mm512_load_ps(base + 16)));
            return gather<V>(base, index_);
#endif
        } else {
            return base[index_];
        }
    }

  private:
    index_t<V> index_;
    std::size_t count_;
    __m256 upper_{};         // lanes whose index is >= 8 (floatv only)
    IndexSpill<V> spill_{};  // filled for tables of more than 16 entries (floatv only)
};

// Gather int32 base[index] per lane (material ids and other integer columns).
template <class V>
inline index_t<V> gather_index(const std::int32_t* base, const index_t<V>& index) noexcept {
    if constexpr (is_lockstep_v<V>) {
        using H = decltype(V::lo);
        return {gather_index<H>(base, index.lo), gather_index<H>(base, index.hi)};
    } else if constexpr (std::is_same_v<V, floatv>) {
        return intv(_mm256_i32gather_epi32(base, index, 4));
#if LANECAST_HAS_LANES16
    } else if constexpr (std::is_same_v<V, floatv16>) {
        return intv16(_mm512_i32gather_epi32(index, base, 4));
#endif
    } else {
        static_assert(!is_simd_v<V>, "integer columns are gathered for float and floatv lanes");
        return base[index];
    }
}

// The two consecutive 16-bit values base[index] and base[index + 1] per lane, as floats (exact:
// every uint16 is a float): one 32-bit gather at 2-byte granularity (vpgatherdd, scale 2), split
// into its halves (x86 is little-endian: base[index] is the low half). Both elements must be
// valid for every lane (inactive lanes use 0). Height fields read a cell's two corners of one
// row, and a min-max node's (min, max), with one gather.
template <class V>
inline void gather_u16_pair(const std::uint16_t* base, const index_t<V>& index, V& first, V& second) noexcept {
    if constexpr (is_lockstep_v<V>) {
        using H = decltype(V::lo);
        gather_u16_pair<H>(base, index.lo, first.lo, second.lo);
        gather_u16_pair<H>(base, index.hi, first.hi, second.hi);
    } else if constexpr (std::is_same_v<V, floatv>) {
        const __m256i w = _mm256_i32gather_epi32(reinterpret_cast<const int*>(base), index, 2);
        first = floatv(_mm256_cvtepi32_ps(_mm256_and_si256(w, _mm256_set1_epi32(0xFFFF))));
        second = floatv(_mm256_cvtepi32_ps(_mm256_srli_epi32(w, 16)));
#if LANECAST_HAS_LANES16
    } else if constexpr (std::is_same_v<V, floatv16>) {
        const __m512i w = _mm512_i32gather_epi32(index, reinterpret_cast<const int*>(base), 2);
        first = floatv16(_mm512_cvtepi32_ps(_mm512_and_si512(w, _mm512_set1_epi32(0xFFFF))));
        second = floatv16(_mm512_cvtepi32_ps(_mm512_srli_epi32(w, 16)));
#endif
    } else {
        static_assert(!is_simd_v<V>, "16-bit pairs are gathered for float lanes");
        first = static_cast<float>(base[index]);
        second = static_cast<float>(base[index + 1]);
    }
}
// Float lanes from index lanes (exact below 2^24).
template <class V>
inline V float_from_index(const index_t<V>& i) noexcept {
    if constexpr (is_lockstep_v<V>) {
        using H = decltype(V::lo);
        return {float_from_index<H>(i.lo), float_from_index<H>(i.hi)};
    } else if constexpr (is_simd_v<V>) {
        static_assert(sizeof(scalar_t<V>) == 4, "float lanes are converted from int32 index lanes");
        return xsimd::to_float(i);
    } else {
        return static_cast<scalar_t<V>>(i);
    }
}

// Index lanes paired with V: broadcast, load/store of int32 columns, and the lane sequence.
template <class V>
inline index_t<V> index_of(std::int32_t i) noexcept {
    return index_t<V>(i);
}
// Index lanes mapped to slots of a blocked table (soa/blocks.hpp): i -> (i / W) * Stride + i % W,
// W a power of two. Integer shifts and masks only: exact for every i >= 0.
template <std::int32_t W, std::int32_t Stride, class I>
inline I block_slot(const I& i) noexcept {
    static_assert(W > 0 && (W & (W - 1)) == 0, "block widths are powers of two");
    constexpr int shift = std::countr_zero(static_cast<unsigned>(W));
    if constexpr (is_lockstep_v<I>) {
        return {block_slot<W, Stride>(i.lo), block_slot<W, Stride>(i.hi)};
    } else {
        return ((i >> shift) * I(Stride)) + (i & I(W - 1));
    }
}
// Integral float lanes (exact in float: |x| < 2^24) as index lanes (a CSG hit's leaf number).
template <class V>
inline index_t<V> index_from_float(const V& x) noexcept {
    if constexpr (is_lockstep_v<V>) {
        using H = decltype(V::lo);
        return {index_from_float<H>(x.lo), index_from_float<H>(x.hi)};
    } else if constexpr (is_simd_v<V>) {
        static_assert(sizeof(scalar_t<V>) == 4, "index lanes are converted from float lanes");
        return xsimd::to_int(x);
    } else {
        static_assert(!is_simd_v<V>, "index lanes are converted for float and floatv lanes");
        return static_cast<std::int32_t>(x);
    }
}
template <class V>
inline index_t<V> load_index(const std::int32_t* p) noexcept {
    if constexpr (is_simd_v<V>) {
        static_assert(sizeof(scalar_t<V>) == 4, "index columns are loaded for float lanes");
        return index_t<V>::load_aligned(p);
    } else {
        static_assert(!is_simd_v<V>, "index columns are loaded for float and floatv lanes");
        return *p;
    }
}
template <class V>
inline void store_index(std::int32_t* p, const index_t<V>& v) noexcept {
    if constexpr (is_simd_v<V>) {
        static_assert(sizeof(scalar_t<V>) == 4, "index columns are stored for float lanes");
        v.store_aligned(p);
    } else {
        *p = v;
    }
}
// (0, 1, ..., width-1): lane numbers, for masks built from counts.
template <class V>
inline V lane_sequence() noexcept {
    // xsimd 8.1 has no 8-value batch constructor on fma3<avx2>: load the lanes from memory.
    if constexpr (is_lockstep_v<V>) {
        using H = decltype(V::lo);
        const H lanes = lane_sequence<H>();
        return {lanes, lanes + H(static_cast<scalar_t<V>>(V::half))};
    } else if constexpr (std::is_same_v<V, floatv>) {
        alignas(32) static constexpr float kLanes[8] = {0.f, 1.f, 2.f, 3.f, 4.f, 5.f, 6.f, 7.f};
        return floatv::load_aligned(kLanes);
    } else if constexpr (std::is_same_v<V, doublev>) {
        alignas(32) static constexpr double kLanes[4] = {0.0, 1.0, 2.0, 3.0};
        return doublev::load_aligned(kLanes);
#if LANECAST_HAS_LANES16
    } else if constexpr (std::is_same_v<V, floatv16>) {
        alignas(64) static constexpr float kLanes[16] = {0.f, 1.f, 2.f,  3.f,  4.f,  5.f,  6.f,  7.f,
                                                         8.f, 9.f, 10.f, 11.f, 12.f, 13.f, 14.f, 15.f};
        return floatv16::load_aligned(kLanes);
#endif
    } else {
        return V(0);
    }
}

}  // namespace lanecast::simd
