// SPDX-License-Identifier: Apache-2.0
// soa/lanes/generic.hpp — operations written once over every lane type V, from the per-type
// vocabulary declared before it (scalar.hpp, batch.hpp and the ISA headers): std::min/max
// semantics, mask equality, is_finite, a broadcast mask, lane access.
#pragma once

#include "soa/lanes/native.hpp"
#include "soa/lanes/scalar.hpp"

#include <cstddef>

namespace lanecast::simd {

// std::min / std::max semantics in every instantiation: min(a, b) = (b < a) ? b : a. The batch
// xsimd::min follows minps (returns the second operand on NaN), the scalar one does not, so
// neither is used: a slab test with 0 * inf = NaN must behave the same in every lane.
template <class V>
inline V min(const V& a, const V& b) noexcept {
    return simd::select(b < a, b, a);
}
template <class V>
inline V max(const V& a, const V& b) noexcept {
    return simd::select(a < b, b, a);
}

// a == b lane by lane, for a bool or xsimd mask (batch.hpp: why not m == n).
template <class M>
inline M mask_eq(const M& a, const M& b) noexcept {
    return simd::mask_not(a != b);
}

// True where x is finite (not NaN, not +-Inf): x - x is 0 exactly for finite x, NaN otherwise.
template <class V>
inline mask_t<V> is_finite(const V& x) noexcept {
    return (x - x) == V(0);
}

// A mask with every lane set to b.
template <class V>
inline mask_t<V> mask_of(bool b) noexcept {
    if constexpr (is_simd_v<V>) {
        return mask_t<V>(b);
    } else {
        return b;
    }
}

// Lane i of a value (tests, statistics and checksums only: one spill per call). The deduced
// return type keeps lane_traits out of overload resolution, so masks reach their own overloads.
template <class V>
inline auto get(const V& v, std::size_t i) noexcept {
    if constexpr (is_simd_v<V>) {
        return v.get(i);
    } else {
        (void)i;
        return v;
    }
}

}  // namespace lanecast::simd
