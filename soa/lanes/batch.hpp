// SPDX-License-Identifier: Apache-2.0
// soa/lanes/batch.hpp — the lane vocabulary for xsimd batches of any ISA: traits, masks and the
// exactly rounded arithmetic, as thin wrappers over xsimd's public API.
//
// The soa/lanes/ headers are the only files that include xsimd and <immintrin.h>, so upgrading
// xsimd touches them alone. Nothing here specialises or overloads xsimd's own templates: where
// an xsimd operation does not give the scalar bits (its AVX-512 negation is 0 - x), lanecast
// spells its own (simd::neg) and kernels use that.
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

#include "soa/lanes/scalar.hpp"

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace lanecast::simd {

template <class T, class A>
struct lane_traits<xsimd::batch<T, A>> {
    using scalar = T;
    using mask = xsimd::batch_bool<T, A>;
    // The index lane type pairs with a float lane type of the same width.
    using index = std::conditional_t<sizeof(T) == 8, xsimd::batch<std::int64_t, A>,
                                     xsimd::batch<std::int32_t, A>>;
    static constexpr std::size_t width = xsimd::batch<T, A>::size;
};

// ---- masks -----------------------------------------------------------------------------------
// Mask complement: xsimd 8.1 implements !m and m == n on AVX2 masks as 32-bit integer compares
// on the two 128-bit halves (a cross-lane round trip on the dependency chain), while ~m is one
// xor with an all-ones register and m != n one xor. Kernels therefore write simd::mask_not(m)
// and simd::mask_eq(m, n), never !m or m == n on masks.
template <class T, class A>
inline xsimd::batch_bool<T, A> mask_not(const xsimd::batch_bool<T, A>& m) noexcept {
    return ~m;
}

// xsimd 8.1 has no scalar select/any/all/none (added in 9.0 and 11.0), so the scalar ones are
// lanecast's (scalar.hpp) and these forward to xsimd's.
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
template <class T, class A>
inline bool any(const xsimd::batch_bool<T, A>& m) noexcept { return xsimd::any(m); }
template <class T, class A>
inline bool all(const xsimd::batch_bool<T, A>& m) noexcept { return xsimd::all(m); }
template <class T, class A>
inline bool none(const xsimd::batch_bool<T, A>& m) noexcept { return xsimd::none(m); }

template <class A>
inline xsimd::batch_bool<float, A> to_float_mask(const xsimd::batch_bool<std::int32_t, A>& m) noexcept {
    return xsimd::bool_cast(m);
}
template <class A>
inline xsimd::batch_bool<double, A> to_float_mask(const xsimd::batch_bool<std::int64_t, A>& m) noexcept {
    return xsimd::bool_cast(m);
}

// ---- arithmetic ------------------------------------------------------------------------------

// -x as a sign-bit xor in every lane (the scalar -x): -(+0) is -0, whatever xsimd's operator-
// does for the ISA. A signed zero can reach a division (c / q) or a returned t.
template <class T, class A>
inline xsimd::batch<T, A> neg(const xsimd::batch<T, A>& x) noexcept {
    static_assert(std::is_floating_point_v<T>, "simd::neg negates float and double lanes");
    return x ^ xsimd::batch<T, A>(T(-0.0));
}

template <class T, class A>
inline xsimd::batch<T, A> fma(const xsimd::batch<T, A>& a, const xsimd::batch<T, A>& b,
                              const xsimd::batch<T, A>& c) noexcept {
    return xsimd::fma(a, b, c);
}
template <class T, class A>
inline xsimd::batch<T, A> sqrt(const xsimd::batch<T, A>& x) noexcept {
    return xsimd::sqrt(x);
}
template <class T, class A>
inline xsimd::batch<T, A> abs(const xsimd::batch<T, A>& x) noexcept {
    return xsimd::abs(x);
}
template <class T, class A>
inline xsimd::batch<T, A> copysign(const xsimd::batch<T, A>& a, const xsimd::batch<T, A>& b) noexcept {
    return xsimd::copysign(a, b);
}

// ---- bit-level helpers (scalar.hpp states what each computes) --------------------------------

template <class A>
inline xsimd::batch<float, A> split_exponent(const xsimd::batch<float, A>& x, xsimd::batch<float, A>& mantissa) noexcept {
    using I = xsimd::batch<std::int32_t, A>;
    const I bits_x = xsimd::bitwise_cast<I>(x);
    mantissa = xsimd::bitwise_cast<xsimd::batch<float, A>>((bits_x & I(0x007fffff)) | I(0x3f800000));
    return xsimd::to_float((bits_x >> 23) - I(127));
}
template <class A>
inline xsimd::batch<float, A> pow2_int(const xsimd::batch<float, A>& n) noexcept {
    using I = xsimd::batch<std::int32_t, A>;
    return xsimd::bitwise_cast<xsimd::batch<float, A>>((xsimd::to_int(n) + I(127)) << 23);
}
// vroundps with _MM_FROUND_TO_NEAREST_INT: ties to even, as std::nearbyint.
template <class A>
inline xsimd::batch<float, A> round_even(const xsimd::batch<float, A>& x) noexcept {
    return xsimd::nearbyint(x);
}

template <class T, class A>
inline bool get(const xsimd::batch_bool<T, A>& m, std::size_t i) noexcept {
    return m.get(i);
}

}  // namespace lanecast::simd
