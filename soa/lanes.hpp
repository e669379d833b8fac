// SPDX-License-Identifier: Apache-2.0
// soa/lanes.hpp — lane types and the lane vocabulary shared by scalar and SIMD code.
//
// A kernel is a template over a lane type V: `float` or `double` (the scalar fallback and the
// oracle) or `simd::floatv` (8 x float on xsimd::fma3<xsimd::avx2>), plus `simd::doublev`
// (4 x double) for the precision experiments and, in the optional x86-64-v4 build only,
// `simd::floatv16` (16 x float on xsimd::avx512bw) for the 16-lane kernels, and `simd::Twin<V>`
// (two packets of V in lockstep: floatv_x2, floatv16_x2) for latency-bound kernels. Kernels spell every
// operation `simd::op(...)`, qualified: with xsimd arguments an unqualified select/any/min is
// ambiguous (ADL also finds xsimd's). This is the ONLY file that includes xsimd, so upgrading
// xsimd is a one-file change.
//
// Only exactly rounded operations live here (+ - * /, sqrt, fma, compares, select, bit moves),
// so every SIMD lane equals the scalar instantiation bit for bit (-ffp-contract=off). The one
// deliberate exception is `rcp_estimate`, a raw hardware estimate for the named fast modes.
#pragma once

#if defined(__AVX512F__) && defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
// GCC 12's AVX-512 intrinsics pass _mm512_undefined_ps() (a self-initialised variable) as the
// unused source of unmasked operations, and -Wuninitialized reports it wherever one is inlined
// (GCC bug 105593, fixed in 13). The headers' own lines are exempted; user code keeps the warning.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
#endif
#include <xsimd/xsimd.hpp>

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace lanecast::simd {

// Fixed ISA, named explicitly: xsimd::batch<float> follows -march (16 wide under -march=native
// on AVX-512) and plain xsimd::avx2 makes fma() two roundings. Every TU is built with
// -march=x86-64-v3; a TU without AVX2+FMA fails to compile here (xsimd's static_assert).
using arch = xsimd::fma3<xsimd::avx2>;
template <class T>
using batch = xsimd::batch<T, arch>;
using floatv = batch<float>;
using doublev = batch<double>;
using intv = batch<std::int32_t>;
using longv = batch<std::int64_t>;
inline constexpr std::size_t kWidth = floatv::size;
static_assert(kWidth == 8, "lanecast's default build is 8 lanes of float");

// The optional 16-lane kernels (DESIGN.md §3: "a 16-wide build (x86-64-v4) is welcome as an
// option"): a build configured with -DLANECAST_ARCH=x86-64-v4 compiles every TU for AVX-512 and
// adds floatv16 (16 x float on xsimd::avx512bw), which kernels, their tests and bench_shapes
// instantiate beside floatv. The renderer, the BVH and the tiles stay on floatv: only the
// per-primitive kernels run at 16 lanes so far (README, "Open ends").
#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512DQ__) && defined(__AVX512VL__)
#define LANECAST_HAS_LANES16 1
using arch16 = xsimd::avx512bw;
using floatv16 = xsimd::batch<float, arch16>;
using intv16 = xsimd::batch<std::int32_t, arch16>;
inline constexpr std::size_t kWidestNative = floatv16::size;
static_assert(kWidestNative == 16, "AVX-512 batches are 16 lanes of float");
}  // namespace lanecast::simd
// xsimd 8.1 negates AVX-512 batches as 0 - x, which turns -(+0) into +0 where the scalar -x and
// the AVX2 kernels (a sign-bit xor) give -0; a signed zero can reach a division (c / q) or a
// returned t, so the float case is specialised to the sign-bit xor. An explicit specialisation
// of xsimd's own template, because batch::operator- calls it by qualified name.
namespace xsimd::kernel {
template <>
inline batch<float, avx512bw> neg<avx512bw, float>(batch<float, avx512bw> const& self, requires_arch<avx512f>) noexcept {
    return _mm512_xor_ps(self, _mm512_castsi512_ps(_mm512_set1_epi32(static_cast<int>(0x80000000u))));
}
}  // namespace xsimd::kernel
namespace lanecast::simd {
#else
#define LANECAST_HAS_LANES16 0
inline constexpr std::size_t kWidestNative = kWidth;
#endif
// Columns are padded for the widest lane type, a Twin of the widest native batch (below).
inline constexpr std::size_t kPadWidth = 2 * kWidestNative;

// ---- traits: scalar_t<V>, mask_t<V>, index_t<V>, width_v<V> -------------------------------

template <class V>
struct lane_traits {
    static_assert(std::is_floating_point_v<V> || std::is_integral_v<V>,
                  "scalar lane types are float, double or an integer");
    using scalar = V;
    using mask = bool;
    using index = std::int32_t;
    static constexpr std::size_t width = 1;
};
template <class T, class A>
struct lane_traits<xsimd::batch<T, A>> {
    using scalar = T;
    using mask = xsimd::batch_bool<T, A>;
    // The index lane type pairs with a float lane type of the same width.
    using index = std::conditional_t<sizeof(T) == 8, xsimd::batch<std::int64_t, A>,
                                     xsimd::batch<std::int32_t, A>>;
    static constexpr std::size_t width = xsimd::batch<T, A>::size;
};
template <class V>
using scalar_t = typename lane_traits<V>::scalar;
template <class V>
using mask_t = typename lane_traits<V>::mask;
template <class V>
using index_t = typename lane_traits<V>::index;
template <class V>
inline constexpr std::size_t width_v = lane_traits<V>::width;
template <class V>
inline constexpr bool is_simd_v = (width_v<V> > 1);

// Mask complement and mask equality, for every mask type (bool and xsimd masks here, TwinMask below).
// xsimd 8.1 implements !m and m == n on AVX2 masks as 32-bit integer compares on the two 128-bit
// halves (an extract, two compares and an insert: five instructions and a cross-lane round trip
// on the dependency chain), while ~m is one xor with an all-ones register and m != n one xor.
// Kernels therefore write simd::mask_not(m) and simd::mask_eq(m, n), never !m or m == n on masks.
inline bool mask_not(bool m) noexcept { return !m; }
template <class T, class A>
inline xsimd::batch_bool<T, A> mask_not(const xsimd::batch_bool<T, A>& m) noexcept {
    return ~m;
}

// ---- Twin<V>: two packets of V in lockstep ---------------------------------------------------
// A gang twice the hardware width, as ISPC's double-pumped targets (avx2-i32x16,
// avx512skx-x32): every operation is applied to both halves, lo (lanes 0 .. w-1) and hi (lanes
// w .. 2w-1), so each lane computes exactly what V's lane computes, and what the scalar kernel
// computes, bit for bit. The only change is in the schedule: a kernel instantiated on Twin runs
// two independent dependency chains where V runs one, which the out-of-order core overlaps. That
// pays where a kernel is latency-bound (the torus's Halley iterations: each step waits for a
// division) and the halves fit in registers: with AVX-512's 32 zmm registers floatv16_x2 is
// faster for the torus, CSG, lathe and polygon kernels; with AVX2's 16 ymm registers the twin
// spills: in one side-by-side run floatv_x2 was faster than floatv for the torus (-20 %) and CSG
// (-7 %), within 5 % for the ellipsoid, general quadric, polygon, lathe and blob, and slower for
// the prism (+8 %) and the clipped cylinder (+59 %) (bench_shapes measures every kernel at every
// lane type; README).
// Packet-level skips (`if (simd::none(...))`) then look at all 2w lanes; they never change a
// lane's bits, only whether work that changes no lane is done.
// Copies are written out member by member. With the implicit (trivial) copy, GCC 12 copied
// Twin values in the x86-64-v3 build's twin torus kernel as block moves: 16-byte pieces, the low
// one through general registers, then a 32-byte load of the slot so written, which cannot take
// its data from the store buffer (a store-to-load forwarding stall on the dependency chain).
// Member copies compile to plain vector moves. Measured with bench_shapes, binaries before and
// after run alternately on one core (README, "Measured figures"): the default build's floatv_x2
// torus 9.69 -> 8.14 ns, ellipsoid 2.79 -> 1.20 ns, CSG demo 29.4 -> 17.6 ns (image set). An AVX-512 mask
// is a 2-byte k-register value (xsimd's batch_bool for avx512f): its TwinMask keeps the trivial
// copy, which measured faster there (x86-64-v4 floatv16_x2 CSG demo).
template <class M>
struct TwinMask {
    M lo, hi;
    static constexpr std::size_t half = M::size;
    TwinMask() = default;
    TwinMask(const M& a, const M& b) noexcept : lo(a), hi(b) {}
    // Member copies for vector masks, the trivial copy for bit masks (see above).
    static constexpr bool vector_mask = sizeof(M) >= 16;
    TwinMask(const TwinMask&) requires(!vector_mask) = default;
    TwinMask(const TwinMask& o) noexcept requires vector_mask : lo(o.lo), hi(o.hi) {}
    TwinMask& operator=(const TwinMask&) requires(!vector_mask) = default;
    TwinMask& operator=(const TwinMask& o) noexcept requires vector_mask {
        lo = o.lo;
        hi = o.hi;
        return *this;
    }
    explicit TwinMask(bool b) noexcept : lo(b), hi(b) {}
    bool get(std::size_t i) const noexcept { return i < half ? lo.get(i) : hi.get(i - half); }
    friend TwinMask operator&&(const TwinMask& a, const TwinMask& b) noexcept { return {a.lo && b.lo, a.hi && b.hi}; }
    friend TwinMask operator||(const TwinMask& a, const TwinMask& b) noexcept { return {a.lo || b.lo, a.hi || b.hi}; }
    friend TwinMask operator!=(const TwinMask& a, const TwinMask& b) noexcept { return {a.lo != b.lo, a.hi != b.hi}; }
};
template <class M>
inline TwinMask<M> mask_not(const TwinMask<M>& m) noexcept {
    return {simd::mask_not(m.lo), simd::mask_not(m.hi)};
}
// a == b lane by lane, for any mask type (declared after every mask_not overload it calls).
template <class M>
inline M mask_eq(const M& a, const M& b) noexcept {
    return simd::mask_not(a != b);
}
template <class V>
struct Twin {
    using scalar = typename lane_traits<V>::scalar;
    using mask = TwinMask<typename lane_traits<V>::mask>;
    static constexpr std::size_t half = lane_traits<V>::width;
    static constexpr std::size_t size = 2 * half;
    V lo, hi;
    Twin() = default;
    Twin(scalar x) noexcept : lo(x), hi(x) {}  // implicit, as a batch's broadcast
    Twin(const V& a, const V& b) noexcept : lo(a), hi(b) {}
    Twin(const Twin& o) noexcept : lo(o.lo), hi(o.hi) {}  // member copies (see above)
    Twin& operator=(const Twin& o) noexcept {
        lo = o.lo;
        hi = o.hi;
        return *this;
    }
    static Twin load_aligned(const scalar* p) noexcept { return {V::load_aligned(p), V::load_aligned(p + half)}; }
    static Twin load_unaligned(const scalar* p) noexcept { return {V::load_unaligned(p), V::load_unaligned(p + half)}; }
    void store_aligned(scalar* p) const noexcept { lo.store_aligned(p), hi.store_aligned(p + half); }
    void store_unaligned(scalar* p) const noexcept { lo.store_unaligned(p), hi.store_unaligned(p + half); }
    scalar get(std::size_t i) const noexcept { return i < half ? lo.get(i) : hi.get(i - half); }
    friend Twin operator+(const Twin& a, const Twin& b) noexcept { return {a.lo + b.lo, a.hi + b.hi}; }
    friend Twin operator-(const Twin& a, const Twin& b) noexcept { return {a.lo - b.lo, a.hi - b.hi}; }
    friend Twin operator*(const Twin& a, const Twin& b) noexcept { return {a.lo * b.lo, a.hi * b.hi}; }
    friend Twin operator/(const Twin& a, const Twin& b) noexcept { return {a.lo / b.lo, a.hi / b.hi}; }
    friend Twin operator-(const Twin& a) noexcept { return {-a.lo, -a.hi}; }
    friend mask operator<(const Twin& a, const Twin& b) noexcept { return {a.lo < b.lo, a.hi < b.hi}; }
    friend mask operator<=(const Twin& a, const Twin& b) noexcept { return {a.lo <= b.lo, a.hi <= b.hi}; }
    friend mask operator>(const Twin& a, const Twin& b) noexcept { return {a.lo > b.lo, a.hi > b.hi}; }
    friend mask operator>=(const Twin& a, const Twin& b) noexcept { return {a.lo >= b.lo, a.hi >= b.hi}; }
    friend mask operator==(const Twin& a, const Twin& b) noexcept { return {a.lo == b.lo, a.hi == b.hi}; }
    friend mask operator!=(const Twin& a, const Twin& b) noexcept { return {a.lo != b.lo, a.hi != b.hi}; }
    Twin& operator+=(const Twin& b) noexcept { return *this = *this + b; }
    Twin& operator-=(const Twin& b) noexcept { return *this = *this - b; }
    Twin& operator*=(const Twin& b) noexcept { return *this = *this * b; }
    Twin& operator/=(const Twin& b) noexcept { return *this = *this / b; }
};
template <class V>
struct lane_traits<Twin<V>> {
    using scalar = typename lane_traits<V>::scalar;
    using mask = TwinMask<typename lane_traits<V>::mask>;
    using index = Twin<typename lane_traits<V>::index>;
    static constexpr std::size_t width = 2 * lane_traits<V>::width;
};
template <class V>
inline constexpr bool is_twin_v = false;
template <class V>
inline constexpr bool is_twin_v<Twin<V>> = true;

using floatv_x2 = Twin<floatv>;
#if LANECAST_HAS_LANES16
using floatv16_x2 = Twin<floatv16>;
#endif

// ---- masks -----------------------------------------------------------------------------------
// xsimd 8.1 has no scalar select/any/all/none (added in 9.0 and 11.0), so they are supplied here.

template <class S, std::enable_if_t<std::is_arithmetic_v<S>, int> = 0>
constexpr S select(bool m, S a, S b) noexcept {
    return m ? a : b;
}
template <class T, class A>
inline xsimd::batch<T, A> select(const xsimd::batch_bool<T, A>& m, const xsimd::batch<T, A>& a,
                                 const xsimd::batch<T, A>& b) noexcept {
    return xsimd::select(m, a, b);
}
// Index lanes chosen by a float mask of the same width (hit bookkeeping: prim ids, kinds).
template <class A>
inline xsimd::batch<std::int32_t, A> select(const xsimd::batch_bool<float, A>& m, const xsimd::batch<std::int32_t, A>& a,
                                            const xsimd::batch<std::int32_t, A>& b) noexcept {
    return xsimd::select(xsimd::bool_cast(m), a, b);
}
template <class A>
inline xsimd::batch<std::int64_t, A> select(const xsimd::batch_bool<double, A>& m, const xsimd::batch<std::int64_t, A>& a,
                                            const xsimd::batch<std::int64_t, A>& b) noexcept {
    return xsimd::select(xsimd::bool_cast(m), a, b);
}

constexpr bool any(bool m) noexcept { return m; }
constexpr bool all(bool m) noexcept { return m; }
constexpr bool none(bool m) noexcept { return !m; }
template <class T, class A>
inline bool any(const xsimd::batch_bool<T, A>& m) noexcept { return xsimd::any(m); }
template <class T, class A>
inline bool all(const xsimd::batch_bool<T, A>& m) noexcept { return xsimd::all(m); }
template <class T, class A>
inline bool none(const xsimd::batch_bool<T, A>& m) noexcept { return xsimd::none(m); }

// Number of set lanes (statistics only; never steers a kernel).
constexpr int count(bool m) noexcept { return m ? 1 : 0; }
inline int count(const xsimd::batch_bool<float, arch>& m) noexcept {
    return std::popcount(static_cast<unsigned>(_mm256_movemask_ps(m)));
}
inline int count(const xsimd::batch_bool<double, arch>& m) noexcept {
    return std::popcount(static_cast<unsigned>(_mm256_movemask_pd(m)));
}
// Lane i of a mask as a bitmask bit (tests, compaction of active lanes).
constexpr unsigned bits(bool m) noexcept { return m ? 1u : 0u; }
inline unsigned bits(const xsimd::batch_bool<float, arch>& m) noexcept {
    return static_cast<unsigned>(_mm256_movemask_ps(m));
}
inline unsigned bits(const xsimd::batch_bool<double, arch>& m) noexcept {
    return static_cast<unsigned>(_mm256_movemask_pd(m));
}
#if LANECAST_HAS_LANES16
// AVX-512 masks are bit registers already (k0-k7).
inline unsigned bits(const xsimd::batch_bool<float, arch16>& m) noexcept {
    return static_cast<unsigned>(static_cast<__mmask16>(m));
}
inline int count(const xsimd::batch_bool<float, arch16>& m) noexcept { return std::popcount(bits(m)); }
#endif

// Float mask from an index-lane comparison, and back.
constexpr bool to_float_mask(bool m) noexcept { return m; }
template <class A>
inline xsimd::batch_bool<float, A> to_float_mask(const xsimd::batch_bool<std::int32_t, A>& m) noexcept {
    return xsimd::bool_cast(m);
}
template <class A>
inline xsimd::batch_bool<double, A> to_float_mask(const xsimd::batch_bool<std::int64_t, A>& m) noexcept {
    return xsimd::bool_cast(m);
}

// Twin masks: each half by its own overload; `none` and `any` test the halves' union once.
template <class M, class V>
inline Twin<V> select(const TwinMask<M>& m, const Twin<V>& a, const Twin<V>& b) noexcept {
    return {simd::select(m.lo, a.lo, b.lo), simd::select(m.hi, a.hi, b.hi)};
}
template <class M>
inline bool any(const TwinMask<M>& m) noexcept { return simd::any(m.lo || m.hi); }
template <class M>
inline bool all(const TwinMask<M>& m) noexcept { return simd::all(m.lo && m.hi); }
template <class M>
inline bool none(const TwinMask<M>& m) noexcept { return simd::none(m.lo || m.hi); }
template <class M>
inline int count(const TwinMask<M>& m) noexcept { return simd::count(m.lo) + simd::count(m.hi); }
template <class M>
inline unsigned bits(const TwinMask<M>& m) noexcept {
    static_assert(2 * M::size <= 32, "a Twin mask fits an unsigned");
    return simd::bits(m.lo) | (simd::bits(m.hi) << M::size);
}
template <class M>
inline auto to_float_mask(const TwinMask<M>& m) noexcept {
    return TwinMask<decltype(simd::to_float_mask(m.lo))>{simd::to_float_mask(m.lo), simd::to_float_mask(m.hi)};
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

// ---- arithmetic ------------------------------------------------------------------------------

// std::min / std::max semantics in both instantiations: min(a, b) = (b < a) ? b : a. The batch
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

// Fused multiply-add, one rounding: std::fma for scalars, vfmadd for fma3<avx2> and AVX-512 batches.
inline float fma(float a, float b, float c) noexcept { return std::fma(a, b, c); }
inline double fma(double a, double b, double c) noexcept { return std::fma(a, b, c); }
template <class T, class A>
inline xsimd::batch<T, A> fma(const xsimd::batch<T, A>& a, const xsimd::batch<T, A>& b,
                              const xsimd::batch<T, A>& c) noexcept {
    return xsimd::fma(a, b, c);
}
#if LANECAST_HAS_LANES16
// xsimd 8.1 has no AVX-512 fma kernel: its generic fallback is a * b + c, two roundings.
inline floatv16 fma(const floatv16& a, const floatv16& b, const floatv16& c) noexcept {
    return floatv16(_mm512_fmadd_ps(a, b, c));
}
#endif

inline float sqrt(float x) noexcept { return std::sqrt(x); }
inline double sqrt(double x) noexcept { return std::sqrt(x); }
template <class T, class A>
inline xsimd::batch<T, A> sqrt(const xsimd::batch<T, A>& x) noexcept {
    return xsimd::sqrt(x);
}

inline float abs(float x) noexcept { return std::fabs(x); }
inline double abs(double x) noexcept { return std::fabs(x); }
template <class T, class A>
inline xsimd::batch<T, A> abs(const xsimd::batch<T, A>& x) noexcept {
    return xsimd::abs(x);
}

// |a| with the sign of b (exact: a bit move).
inline float copysign(float a, float b) noexcept { return std::copysign(a, b); }
inline double copysign(double a, double b) noexcept { return std::copysign(a, b); }
template <class T, class A>
inline xsimd::batch<T, A> copysign(const xsimd::batch<T, A>& a, const xsimd::batch<T, A>& b) noexcept {
    return xsimd::copysign(a, b);
}

template <class V>
inline Twin<V> fma(const Twin<V>& a, const Twin<V>& b, const Twin<V>& c) noexcept {
    return {simd::fma(a.lo, b.lo, c.lo), simd::fma(a.hi, b.hi, c.hi)};
}
template <class V>
inline Twin<V> sqrt(const Twin<V>& x) noexcept { return {simd::sqrt(x.lo), simd::sqrt(x.hi)}; }
template <class V>
inline Twin<V> abs(const Twin<V>& x) noexcept { return {simd::abs(x.lo), simd::abs(x.hi)}; }
template <class V>
inline Twin<V> copysign(const Twin<V>& a, const Twin<V>& b) noexcept {
    return {simd::copysign(a.lo, b.lo), simd::copysign(a.hi, b.hi)};
}

// True where x is finite (not NaN, not +-Inf): x - x is 0 exactly for finite x, NaN otherwise.
template <class V>
inline mask_t<V> is_finite(const V& x) noexcept {
    return (x - x) == V(0);
}

// Raw reciprocal estimate (~12 bits on AVX: max relative error 1.5 * 2^-12). Only the named fast
// accuracy modes use it; the scalar side emulates no hardware table, so those modes are tested
// with tolerances, not bitwise. Scalars return the exact quotient.
inline float rcp_estimate(float x) noexcept { return 1.0f / x; }
inline double rcp_estimate(double x) noexcept { return 1.0 / x; }
inline floatv rcp_estimate(const floatv& x) noexcept { return floatv(_mm256_rcp_ps(x)); }
#if LANECAST_HAS_LANES16
inline floatv16 rcp_estimate(const floatv16& x) noexcept { return floatv16(_mm512_rcp14_ps(x)); }  // ~14 bits
#endif
inline doublev rcp_estimate(const doublev& x) noexcept { return doublev(1.0) / x; }

template <class V>
inline Twin<V> rcp_estimate(const Twin<V>& x) noexcept { return {simd::rcp_estimate(x.lo), simd::rcp_estimate(x.hi)}; }

// ---- bit-level helpers for exactly rounded transcendental code (pow in Phong) ---------------

// x = m * 2^e with m in [1, 2), for finite normal x > 0. Exact (a bit move).
inline float split_exponent(float x, float& mantissa) noexcept {
    const auto bits_x = std::bit_cast<std::int32_t>(x);
    mantissa = std::bit_cast<float>((bits_x & 0x007fffff) | 0x3f800000);
    return static_cast<float>((bits_x >> 23) - 127);
}
template <class A>
inline xsimd::batch<float, A> split_exponent(const xsimd::batch<float, A>& x, xsimd::batch<float, A>& mantissa) noexcept {
    using I = xsimd::batch<std::int32_t, A>;
    const I bits_x = xsimd::bitwise_cast<I>(x);
    mantissa = xsimd::bitwise_cast<xsimd::batch<float, A>>((bits_x & I(0x007fffff)) | I(0x3f800000));
    return xsimd::to_float((bits_x >> 23) - I(127));
}
inline double split_exponent(double x, double& mantissa) noexcept {
    const auto bits_x = std::bit_cast<std::int64_t>(x);
    mantissa = std::bit_cast<double>((bits_x & 0x000fffffffffffffLL) | 0x3ff0000000000000LL);
    return static_cast<double>((bits_x >> 52) - 1023);
}

// 2^n for integral n in [-126, 127] (float) or [-1022, 1023] (double). Exact.
inline float pow2_int(float n) noexcept {
    return std::bit_cast<float>((static_cast<std::int32_t>(n) + 127) << 23);
}
template <class A>
inline xsimd::batch<float, A> pow2_int(const xsimd::batch<float, A>& n) noexcept {
    using I = xsimd::batch<std::int32_t, A>;
    return xsimd::bitwise_cast<xsimd::batch<float, A>>((xsimd::to_int(n) + I(127)) << 23);
}
inline double pow2_int(double n) noexcept {
    return std::bit_cast<double>((static_cast<std::int64_t>(n) + 1023) << 52);
}

// Round to the nearest integer, ties to even, in both instantiations (std::nearbyint in the
// default rounding mode; vroundps with _MM_FROUND_TO_NEAREST_INT). Exact.
inline float round_even(float x) noexcept { return std::nearbyint(x); }
inline double round_even(double x) noexcept { return std::nearbyint(x); }
template <class A>
inline xsimd::batch<float, A> round_even(const xsimd::batch<float, A>& x) noexcept {
    return xsimd::nearbyint(x);
}

template <class V>
inline Twin<V> split_exponent(const Twin<V>& x, Twin<V>& mantissa) noexcept {
    return {simd::split_exponent(x.lo, mantissa.lo), simd::split_exponent(x.hi, mantissa.hi)};
}
template <class V>
inline Twin<V> pow2_int(const Twin<V>& n) noexcept { return {simd::pow2_int(n.lo), simd::pow2_int(n.hi)}; }
template <class V>
inline Twin<V> round_even(const Twin<V>& x) noexcept { return {simd::round_even(x.lo), simd::round_even(x.hi)}; }

// Horizontal minimum / maximum of the lanes (std::min / std::max semantics are not needed:
// callers pass finite values or +-inf; a NaN lane gives an unspecified lane's value). Scalars
// return themselves. Three shuffle + min/max steps instead of a store and a scalar loop.
inline float reduce_min(float x) noexcept { return x; }
inline float reduce_max(float x) noexcept { return x; }
inline float reduce_min(const floatv& v) noexcept {
    __m256 m = _mm256_min_ps(v, _mm256_permute2f128_ps(v, v, 1));
    m = _mm256_min_ps(m, _mm256_shuffle_ps(m, m, 0x4e));
    m = _mm256_min_ps(m, _mm256_shuffle_ps(m, m, 0xb1));
    return _mm256_cvtss_f32(m);
}
#if LANECAST_HAS_LANES16
inline float reduce_min(const floatv16& v) noexcept { return _mm512_reduce_min_ps(v); }
inline float reduce_max(const floatv16& v) noexcept { return _mm512_reduce_max_ps(v); }
#endif
inline float reduce_max(const floatv& v) noexcept {
    __m256 m = _mm256_max_ps(v, _mm256_permute2f128_ps(v, v, 1));
    m = _mm256_max_ps(m, _mm256_shuffle_ps(m, m, 0x4e));
    m = _mm256_max_ps(m, _mm256_shuffle_ps(m, m, 0xb1));
    return _mm256_cvtss_f32(m);
}
template <class V>
inline float reduce_min(const Twin<V>& v) noexcept { return simd::reduce_min(simd::min(v.lo, v.hi)); }
template <class V>
inline float reduce_max(const Twin<V>& v) noexcept { return simd::reduce_max(simd::max(v.lo, v.hi)); }

// ---- loads, stores, gathers ------------------------------------------------------------------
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
    if constexpr (is_twin_v<V>) {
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

// Index lanes spilled to memory once, for several gathers with the same indices. On this
// project's AMD Zen 4 machine vgatherdps costs ~3 ns per 8-lane gather, eight scalar loads and
// inserts ~1.3 ns (measured for ten gathers from a 16-entry table); both are the same exact
// loads, so the result is bit-identical to gather(base, index).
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
// blend above 8); larger tables use the index spill above. Every path moves the same floats, so
// the result is bit-identical to gather(base, index) and to the scalar base[index].
template <class V>
class TableGather {
  public:
    TableGather(const index_t<V>& index, std::size_t count) noexcept : index_(index), count_(count) {
        if constexpr (std::is_same_v<V, floatv>) {
            upper_ = _mm256_castsi256_ps(_mm256_cmpgt_epi32(index, _mm256_set1_epi32(7)));
            if (count_ > 16) spill_ = spill_index<V>(index);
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
    if constexpr (is_twin_v<V>) {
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
    if constexpr (is_twin_v<I>) {
        return {block_slot<W, Stride>(i.lo), block_slot<W, Stride>(i.hi)};
    } else {
        return ((i >> shift) * I(Stride)) + (i & I(W - 1));
    }
}
// Integral float lanes (exact in float: |x| < 2^24) as index lanes (a CSG hit's leaf number).
template <class V>
inline index_t<V> index_from_float(const V& x) noexcept {
    if constexpr (is_twin_v<V>) {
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
    if constexpr (is_twin_v<V>) {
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

// Lane i of a value (tests, statistics and checksums only: one spill per call). The deduced
// return type keeps lane_traits out of overload resolution, so masks reach the overloads below.
template <class V>
inline auto get(const V& v, std::size_t i) noexcept {
    if constexpr (is_simd_v<V>) {
        return v.get(i);
    } else {
        (void)i;
        return v;
    }
}
inline bool get(bool m, std::size_t) noexcept { return m; }
template <class T, class A>
inline bool get(const xsimd::batch_bool<T, A>& m, std::size_t i) noexcept {
    return m.get(i);
}
template <class M>
inline bool get(const TwinMask<M>& m, std::size_t i) noexcept {
    return m.get(i);
}

// Refuse to run (instead of SIGILL) on CPUs without the build's ISA (required_isa()).
// A 16-lane build needs AVX-512 (F, BW, DQ, VL: x86-64-v4) as well.
inline bool cpu_supported() noexcept {
    const auto a = xsimd::available_architectures();
#if LANECAST_HAS_LANES16
    if (a.avx512bw == 0 || a.avx512dq == 0) return false;
#endif
    return a.fma3_avx2 != 0;
}
// What cpu_supported() asks for, for the error message.
inline const char* required_isa() noexcept {
#if LANECAST_HAS_LANES16
    return "AVX-512 F, BW, DQ and VL (x86-64-v4)";
#else
    return "AVX2 and FMA (x86-64-v3)";
#endif
}
inline const char* arch_name() noexcept {
#if LANECAST_HAS_LANES16
    return "fma3<avx2> (kernels also avx512bw)";
#else
    return arch::name();
#endif
}

}  // namespace lanecast::simd
