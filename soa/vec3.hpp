// SPDX-License-Identifier: Apache-2.0
// soa/vec3.hpp — Vec3<V>: a 3-vector of lanes, written once over the lane type V.
//
// With V = float or double it is an ordinary vector; with V = simd::floatv it is 8 vectors in
// SoA registers (one register per component). Every operation uses a fixed association and only
// exactly rounded operations, so lane i of a floatv result equals the float result bit for bit.
// dot() is plain multiply-add (no fusion) to match docs/workloads.md's construction arithmetic.
#pragma once

#include "soa/lanes.hpp"

namespace lanecast {

template <class V>
struct Vec3 {
    V x, y, z;

    Vec3() noexcept = default;
    constexpr Vec3(V x_, V y_, V z_) noexcept : x(x_), y(y_), z(z_) {}
    // Broadcast a scalar vector into every lane.
    template <class S, std::enable_if_t<!std::is_same_v<S, V> && std::is_convertible_v<S, V>, int> = 0>
    explicit Vec3(const Vec3<S>& s) noexcept : x(V(s.x)), y(V(s.y)), z(V(s.z)) {}
};

template <class V>
inline Vec3<V> operator+(const Vec3<V>& a, const Vec3<V>& b) noexcept {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class V>
inline Vec3<V> operator-(const Vec3<V>& a, const Vec3<V>& b) noexcept {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
// A sign-bit flip per component (simd::neg): -(+0) is -0 in every lane type.
template <class V>
inline Vec3<V> operator-(const Vec3<V>& a) noexcept {
    return {simd::neg(a.x), simd::neg(a.y), simd::neg(a.z)};
}
template <class V>
inline Vec3<V> operator*(const Vec3<V>& a, const V& s) noexcept {
    return {a.x * s, a.y * s, a.z * s};
}
template <class V>
inline Vec3<V> operator*(const V& s, const Vec3<V>& a) noexcept {
    return {s * a.x, s * a.y, s * a.z};
}
// Component-wise product (colours).
template <class V>
inline Vec3<V> mul(const Vec3<V>& a, const Vec3<V>& b) noexcept {
    return {a.x * b.x, a.y * b.y, a.z * b.z};
}

// a.x*b.x + a.y*b.y + a.z*b.z, left to right, each product rounded.
template <class V>
inline V dot(const Vec3<V>& a, const Vec3<V>& b) noexcept {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class V>
inline Vec3<V> cross(const Vec3<V>& a, const Vec3<V>& b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class V>
inline V length_squared(const Vec3<V>& a) noexcept {
    return dot(a, a);
}
template <class V>
inline V length(const Vec3<V>& a) noexcept {
    return simd::sqrt(dot(a, a));
}
// a * (1 / |a|), as docs/workloads.md defines normalize. Zero vectors give NaN: callers guard.
template <class V>
inline Vec3<V> normalize(const Vec3<V>& a) noexcept {
    return a * (V(1) / simd::sqrt(dot(a, a)));
}
// o + t * d with one rounding per multiply and add (no fusion).
template <class V>
inline Vec3<V> point_at(const Vec3<V>& o, const Vec3<V>& d, const V& t) noexcept {
    return {o.x + t * d.x, o.y + t * d.y, o.z + t * d.z};
}
template <class V>
inline Vec3<V> select(const simd::mask_t<V>& m, const Vec3<V>& a, const Vec3<V>& b) noexcept {
    return {simd::select(m, a.x, b.x), simd::select(m, a.y, b.y), simd::select(m, a.z, b.z)};
}
template <class V>
inline V max_abs_component(const Vec3<V>& a) noexcept {
    return simd::max(simd::abs(a.x), simd::max(simd::abs(a.y), simd::abs(a.z)));
}

}  // namespace lanecast
