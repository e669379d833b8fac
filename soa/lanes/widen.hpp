// SPDX-License-Identifier: Apache-2.0
// soa/lanes/widen.hpp — a float packet's lanes in double precision: the packets of double that
// hold them (double_part_t<V>, kDoubleParts<V> of them), widen<Part>() and narrow() between the
// two, and narrow_mask() for comparisons made in double.
//
// For kernels whose float arithmetic is too short (poly.hpp: the roots of a degree-6 surface's
// ray polynomial near a triple root are good to the cube root of the unit roundoff): they widen
// the ray, compute in double and narrow the result. Conversions float -> double are exact and
// double -> float rounds to nearest in every lane type, so the scalar float kernel (which
// computes in double scalars) equals every packet bit for bit.
#pragma once

#include "soa/lanes/native.hpp"
#include "soa/lanes/pair.hpp"
#include "soa/lanes/scalar.hpp"

namespace lanecast::simd {

template <class V>
struct double_lanes;
template <>
struct double_lanes<float> {
    using type = double;
    static constexpr int parts = 1;
};
template <>
struct double_lanes<double> {
    using type = double;
    static constexpr int parts = 1;
};
template <>
struct double_lanes<floatv> {
    using type = doublev;
    static constexpr int parts = 2;
};
#if LANECAST_HAS_LANES16
using doublev8 = xsimd::batch<double, arch16>;
template <>
struct double_lanes<floatv16> {
    using type = doublev8;
    static constexpr int parts = 2;
};
// xsimd 8.1 has no AVX-512 fma kernel (floatv16's overload in avx512.hpp says why).
inline doublev8 fma(const doublev8& a, const doublev8& b, const doublev8& c) noexcept {
    return doublev8(_mm512_fmadd_pd(a, b, c));
}
inline unsigned bits(const xsimd::batch_bool<double, arch16>& m) noexcept {
    return static_cast<unsigned>(static_cast<__mmask8>(m));
}
#endif

// A Lockstep's parts are its halves' parts, lo's first.
template <class V>
struct double_lanes<Lockstep<V>> {
    using type = typename double_lanes<V>::type;
    static constexpr int parts = 2 * double_lanes<V>::parts;
};

template <class V>
using double_part_t = typename double_lanes<V>::type;
template <class V>
inline constexpr int kDoubleParts = double_lanes<V>::parts;

// Lanes [Part * w, (Part + 1) * w) of x in double, w = the width of double_part_t<V>.
template <int Part, class V>
inline double_part_t<V> widen(const V& x) noexcept {
    if constexpr (std::is_same_v<V, floatv>) {
        return doublev(_mm256_cvtps_pd(Part == 0 ? _mm256_castps256_ps128(x) : _mm256_extractf128_ps(x, 1)));
#if LANECAST_HAS_LANES16
    } else if constexpr (std::is_same_v<V, floatv16>) {
        return doublev8(_mm512_cvtps_pd(Part == 0 ? _mm512_castps512_ps256(x) : _mm512_extractf32x8_ps(x, 1)));
#endif
    } else if constexpr (is_lockstep_v<V>) {
        constexpr int half = kDoubleParts<V> / 2;
        if constexpr (Part < half)
            return widen<Part>(x.lo);
        else
            return widen<Part - half>(x.hi);
    } else {
        static_assert(!is_simd_v<V>, "widen: float, double, floatv, floatv16 and Lockstep lanes");
        return static_cast<double>(x);
    }
}

// The float packet of the parts' lanes, each rounded to nearest.
template <class V>
inline V narrow(const double_part_t<V> (&p)[kDoubleParts<V>]) noexcept {
    if constexpr (std::is_same_v<V, floatv>) {
        return floatv(_mm256_set_m128(_mm256_cvtpd_ps(p[1]), _mm256_cvtpd_ps(p[0])));
#if LANECAST_HAS_LANES16
    } else if constexpr (std::is_same_v<V, floatv16>) {
        return floatv16(_mm512_insertf32x8(_mm512_castps256_ps512(_mm512_cvtpd_ps(p[0])), _mm512_cvtpd_ps(p[1]), 1));
#endif
    } else if constexpr (is_lockstep_v<V>) {
        using H = decltype(V::lo);
        constexpr int half = kDoubleParts<V> / 2;
        double_part_t<V> lo[half], hi[half];
        for (int k = 0; k < half; ++k) lo[k] = p[k], hi[k] = p[half + k];
        return V(narrow<H>(lo), narrow<H>(hi));
    } else {
        return static_cast<V>(p[0]);
    }
}

template <class V>
inline mask_t<V> narrow_mask(const mask_t<double_part_t<V>> (&m)[kDoubleParts<V>]) noexcept {
    if constexpr (std::is_same_v<V, floatv>) {
        // Each 64-bit mask lane is all ones or all zeros: keep one 32-bit half of each.
        const __m256i even = _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6);
        const __m256 lo = _mm256_permutevar8x32_ps(_mm256_castpd_ps(m[0]), even);
        const __m256 hi = _mm256_permutevar8x32_ps(_mm256_castpd_ps(m[1]), even);
        return mask_t<floatv>(_mm256_permute2f128_ps(lo, hi, 0x20));
#if LANECAST_HAS_LANES16
    } else if constexpr (std::is_same_v<V, floatv16>) {
        return mask_t<floatv16>(static_cast<__mmask16>(bits(m[0]) | (bits(m[1]) << 8)));
#endif
    } else if constexpr (is_lockstep_v<V>) {
        using H = decltype(V::lo);
        constexpr int half = kDoubleParts<V> / 2;
        mask_t<double_part_t<V>> lo[half], hi[half];
        for (int k = 0; k < half; ++k) lo[k] = m[k], hi[k] = m[half + k];
        return mask_t<V>(narrow_mask<H>(lo), narrow_mask<H>(hi));
    } else {
        return m[0];
    }
}

}  // namespace lanecast::simd
