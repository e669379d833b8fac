// SPDX-License-Identifier: Apache-2.0
// soa/lanes/pair.hpp — simd::Lockstep<V>: two packets of V in lockstep, a gang twice the hardware
// width, as ISPC's double-pumped targets (avx2-i32x16, avx512skx-x32).
//
// Every operation is applied to both halves, lo (lanes 0 .. w-1) and hi (lanes w .. 2w-1), so
// each lane computes exactly what V's lane computes, and what the scalar kernel computes, bit
// for bit. Only the schedule changes: a kernel instantiated on Lockstep runs two independent
// dependency chains where V runs one, which the out-of-order core overlaps; that pays where a
// kernel is latency-bound and the halves fit in registers (docs/performance.md, Kernels).
// Packet-level skips (`if (simd::none(...))`) look at all 2w lanes; they never change a lane's
// bits, only whether work that changes no lane is done.
//
// Declared after every half's overloads (scalar.hpp, batch.hpp, native.hpp, generic.hpp):
// the pair's operations call the halves' by qualified name.
#pragma once

#include "soa/lanes/generic.hpp"
#include "soa/lanes/native.hpp"
#include "soa/lanes/scalar.hpp"

#include <cstddef>

namespace lanecast::simd {

// Copies are written out member by member: GCC 12 compiles the implicit copy of a pair of
// vectors as 16-byte block moves followed by a 32-byte load of the slot so written, which cannot
// take its data from the store buffer (a forwarding stall on the dependency chain). A 2-byte
// AVX-512 mask (a k-register value) keeps the trivial copy, which is the faster one there.
template <class M>
struct LockstepMask {
    M lo, hi;
    static constexpr std::size_t half = M::size;
    LockstepMask() = default;
    LockstepMask(const M& a, const M& b) noexcept : lo(a), hi(b) {}
    // Member copies for vector masks, the trivial copy for bit masks (see above).
    static constexpr bool vector_mask = sizeof(M) >= 16;
    LockstepMask(const LockstepMask&) requires(!vector_mask) = default;
    LockstepMask(const LockstepMask& o) noexcept requires vector_mask : lo(o.lo), hi(o.hi) {}
    LockstepMask& operator=(const LockstepMask&) requires(!vector_mask) = default;
    LockstepMask& operator=(const LockstepMask& o) noexcept requires vector_mask {
        lo = o.lo;
        hi = o.hi;
        return *this;
    }
    explicit LockstepMask(bool b) noexcept : lo(b), hi(b) {}
    bool get(std::size_t i) const noexcept { return i < half ? lo.get(i) : hi.get(i - half); }
    friend LockstepMask operator&&(const LockstepMask& a, const LockstepMask& b) noexcept { return {a.lo && b.lo, a.hi && b.hi}; }
    friend LockstepMask operator||(const LockstepMask& a, const LockstepMask& b) noexcept { return {a.lo || b.lo, a.hi || b.hi}; }
    friend LockstepMask operator!=(const LockstepMask& a, const LockstepMask& b) noexcept { return {a.lo != b.lo, a.hi != b.hi}; }
};
template <class M>
inline LockstepMask<M> mask_not(const LockstepMask<M>& m) noexcept {
    return {simd::mask_not(m.lo), simd::mask_not(m.hi)};
}
template <class M>
inline LockstepMask<M> mask_eq(const LockstepMask<M>& a, const LockstepMask<M>& b) noexcept {
    return {simd::mask_eq(a.lo, b.lo), simd::mask_eq(a.hi, b.hi)};
}

template <class V>
struct Lockstep {
    using scalar = typename lane_traits<V>::scalar;
    using mask = LockstepMask<typename lane_traits<V>::mask>;
    static constexpr std::size_t half = lane_traits<V>::width;
    static constexpr std::size_t size = 2 * half;
    V lo, hi;
    Lockstep() = default;
    Lockstep(scalar x) noexcept : lo(x), hi(x) {}  // implicit, as a batch's broadcast
    Lockstep(const V& a, const V& b) noexcept : lo(a), hi(b) {}
    Lockstep(const Lockstep& o) noexcept : lo(o.lo), hi(o.hi) {}  // member copies (see above)
    Lockstep& operator=(const Lockstep& o) noexcept {
        lo = o.lo;
        hi = o.hi;
        return *this;
    }
    static Lockstep load_aligned(const scalar* p) noexcept { return {V::load_aligned(p), V::load_aligned(p + half)}; }
    static Lockstep load_unaligned(const scalar* p) noexcept { return {V::load_unaligned(p), V::load_unaligned(p + half)}; }
    void store_aligned(scalar* p) const noexcept { lo.store_aligned(p), hi.store_aligned(p + half); }
    void store_unaligned(scalar* p) const noexcept { lo.store_unaligned(p), hi.store_unaligned(p + half); }
    scalar get(std::size_t i) const noexcept { return i < half ? lo.get(i) : hi.get(i - half); }
    friend Lockstep operator+(const Lockstep& a, const Lockstep& b) noexcept { return {a.lo + b.lo, a.hi + b.hi}; }
    friend Lockstep operator-(const Lockstep& a, const Lockstep& b) noexcept { return {a.lo - b.lo, a.hi - b.hi}; }
    friend Lockstep operator*(const Lockstep& a, const Lockstep& b) noexcept { return {a.lo * b.lo, a.hi * b.hi}; }
    friend Lockstep operator/(const Lockstep& a, const Lockstep& b) noexcept { return {a.lo / b.lo, a.hi / b.hi}; }
    // A sign-bit flip per half, as simd::neg (kernels write simd::neg, which forwards here).
    friend Lockstep operator-(const Lockstep& a) noexcept { return {simd::neg(a.lo), simd::neg(a.hi)}; }
    friend mask operator<(const Lockstep& a, const Lockstep& b) noexcept { return {a.lo < b.lo, a.hi < b.hi}; }
    friend mask operator<=(const Lockstep& a, const Lockstep& b) noexcept { return {a.lo <= b.lo, a.hi <= b.hi}; }
    friend mask operator>(const Lockstep& a, const Lockstep& b) noexcept { return {a.lo > b.lo, a.hi > b.hi}; }
    friend mask operator>=(const Lockstep& a, const Lockstep& b) noexcept { return {a.lo >= b.lo, a.hi >= b.hi}; }
    friend mask operator==(const Lockstep& a, const Lockstep& b) noexcept { return {a.lo == b.lo, a.hi == b.hi}; }
    friend mask operator!=(const Lockstep& a, const Lockstep& b) noexcept { return {a.lo != b.lo, a.hi != b.hi}; }
    Lockstep& operator+=(const Lockstep& b) noexcept { return *this = *this + b; }
    Lockstep& operator-=(const Lockstep& b) noexcept { return *this = *this - b; }
    Lockstep& operator*=(const Lockstep& b) noexcept { return *this = *this * b; }
    Lockstep& operator/=(const Lockstep& b) noexcept { return *this = *this / b; }
};
template <class V>
struct lane_traits<Lockstep<V>> {
    using scalar = typename lane_traits<V>::scalar;
    using mask = LockstepMask<typename lane_traits<V>::mask>;
    using index = Lockstep<typename lane_traits<V>::index>;
    static constexpr std::size_t width = 2 * lane_traits<V>::width;
};
template <class V>
inline constexpr bool is_lockstep_v = false;
template <class V>
inline constexpr bool is_lockstep_v<Lockstep<V>> = true;

using floatv_pair = Lockstep<floatv>;
#if LANECAST_HAS_LANES16
using floatv16_pair = Lockstep<floatv16>;
#endif

// ---- masks: each half by its own overload; `none` and `any` test the halves' union once ------

template <class M, class V>
inline Lockstep<V> select(const LockstepMask<M>& m, const Lockstep<V>& a, const Lockstep<V>& b) noexcept {
    return {simd::select(m.lo, a.lo, b.lo), simd::select(m.hi, a.hi, b.hi)};
}
template <class M>
inline bool any(const LockstepMask<M>& m) noexcept { return simd::any(m.lo || m.hi); }
template <class M>
inline bool all(const LockstepMask<M>& m) noexcept { return simd::all(m.lo && m.hi); }
template <class M>
inline bool none(const LockstepMask<M>& m) noexcept { return simd::none(m.lo || m.hi); }
template <class M>
inline int count(const LockstepMask<M>& m) noexcept { return simd::count(m.lo) + simd::count(m.hi); }
template <class M>
inline unsigned bits(const LockstepMask<M>& m) noexcept {
    static_assert(2 * M::size <= 32, "a Lockstep mask fits an unsigned");
    return simd::bits(m.lo) | (simd::bits(m.hi) << M::size);
}
template <class M>
inline auto to_float_mask(const LockstepMask<M>& m) noexcept {
    return LockstepMask<decltype(simd::to_float_mask(m.lo))>{simd::to_float_mask(m.lo), simd::to_float_mask(m.hi)};
}
template <class M>
inline bool get(const LockstepMask<M>& m, std::size_t i) noexcept {
    return m.get(i);
}

// ---- arithmetic, half by half ------------------------------------------------------------------

template <class V>
inline Lockstep<V> neg(const Lockstep<V>& x) noexcept { return {simd::neg(x.lo), simd::neg(x.hi)}; }
template <class V>
inline Lockstep<V> min(const Lockstep<V>& a, const Lockstep<V>& b) noexcept { return {simd::min(a.lo, b.lo), simd::min(a.hi, b.hi)}; }
template <class V>
inline Lockstep<V> max(const Lockstep<V>& a, const Lockstep<V>& b) noexcept { return {simd::max(a.lo, b.lo), simd::max(a.hi, b.hi)}; }
template <class V>
inline Lockstep<V> fma(const Lockstep<V>& a, const Lockstep<V>& b, const Lockstep<V>& c) noexcept {
    return {simd::fma(a.lo, b.lo, c.lo), simd::fma(a.hi, b.hi, c.hi)};
}
template <class V>
inline Lockstep<V> sqrt(const Lockstep<V>& x) noexcept { return {simd::sqrt(x.lo), simd::sqrt(x.hi)}; }
template <class V>
inline Lockstep<V> abs(const Lockstep<V>& x) noexcept { return {simd::abs(x.lo), simd::abs(x.hi)}; }
template <class V>
inline Lockstep<V> copysign(const Lockstep<V>& a, const Lockstep<V>& b) noexcept {
    return {simd::copysign(a.lo, b.lo), simd::copysign(a.hi, b.hi)};
}
template <class V>
inline Lockstep<V> rcp_estimate(const Lockstep<V>& x) noexcept { return {simd::rcp_estimate(x.lo), simd::rcp_estimate(x.hi)}; }
template <class V>
inline Lockstep<V> split_exponent(const Lockstep<V>& x, Lockstep<V>& mantissa) noexcept {
    return {simd::split_exponent(x.lo, mantissa.lo), simd::split_exponent(x.hi, mantissa.hi)};
}
template <class V>
inline Lockstep<V> pow2_int(const Lockstep<V>& n) noexcept { return {simd::pow2_int(n.lo), simd::pow2_int(n.hi)}; }
template <class V>
inline Lockstep<V> round_even(const Lockstep<V>& x) noexcept { return {simd::round_even(x.lo), simd::round_even(x.hi)}; }
template <class V>
inline float reduce_min(const Lockstep<V>& v) noexcept { return simd::reduce_min(simd::min(v.lo, v.hi)); }
template <class V>
inline float reduce_max(const Lockstep<V>& v) noexcept { return simd::reduce_max(simd::max(v.lo, v.hi)); }

}  // namespace lanecast::simd
