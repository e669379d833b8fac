// SPDX-License-Identifier: Apache-2.0
// src/geometry/sphere.hpp — ray/sphere intersection, written once over the lane type V.
//
// Numerically stable form of Haines, Günther & Akenine-Möller, "Precision Improvements for
// Ray/Sphere Intersection", Ray Tracing Gems ch. 7 (2019), method 5 (any |d|):
//   f = o - c, b = f.d, a = d.d, l = f - (b/a) d  (the centre-to-ray perpendicular, Hearn-Baker)
//   disc = a (r^2 - l.l)                           (no b^2 - ac cancellation for far spheres)
// with l and r^2 - l.l evaluated by fused multiply-adds (one rounding each): on W1 the plain form
// reports 2 grazing hits of 1,123,682 that the exact answer (and Embree) call misses; this one
// agrees with the exact answer on every pixel.
//   q = -(b + sign(b) sqrt(disc)), t0 = c / q, t1 = q / a   (Press et al.: no -b +- sqrt cancellation)
// The kernel is shape-agnostic about lanes: rays varying with one sphere broadcast, or one ray
// broadcast against width_v<V> spheres. sphere_roots() returns the entry/exit interval (CSG);
// intersect_sphere() narrows a closest-hit packet; occluded_sphere() is the any-hit test.
//
// Accuracy variants (policy tag P, src/geometry/accuracy.hpp; the default P is the form above):
//   textbook     disc = b^2 - a c, t = (-b -+ sqrt(disc)) / a (RTG ch. 7 method 0: fails for far
//                tiny spheres and near roots of huge spheres, docs/testing.md T-S1/T-S2);
//   stable       the form above with plain multiply/subtract for l and r^2 - l.l;
//   stable_fma   the form above (the default);
//   compensated  stable_fma with c = f.f - r^2 by Ogita-Rump-Oishi Dot2 (error-free products by
//                fma, sums by TwoSum): c keeps its relative accuracy when the origin is just above
//                a huge sphere, so the near root c / q does too (docs/testing.md T-S2 variant iii).
// P::division picks exact quotients or a shared reciprocal of a (and of q) by estimate.
#pragma once

#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "src/geometry/accuracy.hpp"

namespace lanecast {

template <class V>
struct SolidInterval {
    simd::mask_t<V> valid;  // the line meets the solid; t_enter <= t_exit in those lanes
    V t_enter, t_exit;      // finite in valid lanes; unspecified (but not used) elsewhere
};

namespace detail {
// (s, e) with s + e == a + b exactly (Knuth's TwoSum, 6 exactly rounded ops, no ordering needed).
template <class V>
inline void two_sum(const V& a, const V& b, V& s, V& e) noexcept {
    s = a + b;
    const V bb = s - a;
    e = (a - (s - bb)) + (b - bb);
}
// f.f - r^2 as if computed in twice the working precision, then rounded (Ogita, Rump & Oishi,
// "Accurate Sum and Dot Product", SIAM J. Sci. Comput. 26(6), 2005, Dot2).
template <class V>
inline V compensated_c(const Vec3<V>& f, const V& radius) noexcept {
    V s = f.x * f.x;
    V err = simd::fma(f.x, f.x, simd::neg(s));
    const auto add_product = [&](const V& a, const V& b) {
        const V h = a * b;
        const V q = simd::fma(a, b, simd::neg(h));
        V sum, e;
        two_sum(s, h, sum, e);
        s = sum;
        err = err + (q + e);
    };
    add_product(f.y, f.y);
    add_product(f.z, f.z);
    add_product(simd::neg(radius), radius);
    return s + err;
}
}  // namespace detail

template <class V, class P = DefaultAccuracy>
inline SolidInterval<V> sphere_roots(const RayPacket<V>& ray, const Vec3<V>& center, const V& radius) noexcept {
    constexpr DivisionMethod kDiv = P::division;
    const Vec3<V> f = ray.org - center;
    const V a = dot(ray.dir, ray.dir);
    const V b = dot(f, ray.dir);
    const V r2 = radius * radius;
    if constexpr (P::sphere == SphereMethod::textbook) {
        const V c = dot(f, f) - r2;
        const V disc = b * b - a * c;
        const simd::mask_t<V> valid = disc >= V(0);
        if (simd::none(valid)) return {valid, V(0), V(0)};
        const V root = simd::sqrt(simd::select(valid, disc, V(0)));
        V t0, t1;
        if constexpr (kDiv == DivisionMethod::exact) {
            t0 = (simd::neg(b) - root) / a;
            t1 = (simd::neg(b) + root) / a;
        } else {
            const V inv_a = reciprocal<kDiv>(a);
            t0 = (simd::neg(b) - root) * inv_a;
            t1 = (simd::neg(b) + root) * inv_a;
        }
        return {valid, simd::min(t0, t1), simd::max(t0, t1)};
    } else {
        const V inv_a = kDiv == DivisionMethod::exact ? V(0) : reciprocal<kDiv>(a);  // used when not exact
        const V t_closest = kDiv == DivisionMethod::exact ? b / a : b * inv_a;
        V disc;
        if constexpr (P::sphere == SphereMethod::stable) {
            const Vec3<V> l = f - ray.dir * t_closest;
            disc = a * (r2 - dot(l, l));
        } else {
            // l and r^2 - l.l with one rounding per component (fma): the perpendicular is the small
            // difference of two vectors of size |f|, the term that decides grazing hits.
            const Vec3<V> l(simd::fma(simd::neg(t_closest), ray.dir.x, f.x), simd::fma(simd::neg(t_closest), ray.dir.y, f.y),
                            simd::fma(simd::neg(t_closest), ray.dir.z, f.z));
            disc = a * simd::fma(simd::neg(l.x), l.x, simd::fma(simd::neg(l.y), l.y, simd::fma(simd::neg(l.z), l.z, r2)));
        }
        const simd::mask_t<V> valid = disc >= V(0);  // NaN-aware: NaN inputs compare false
        // A packet that misses (the common case for the spheres of a leaf its box test let
        // through) skips the square root and two divisions; the interval is unused then.
        if (simd::none(valid)) return {valid, V(0), V(0)};
        const V root = simd::sqrt(simd::select(valid, disc, V(0)));  // dead lanes: sqrt(0), never NaN
        const V q = simd::neg(b + simd::copysign(root, b));
        V c;
        if constexpr (P::sphere == SphereMethod::compensated) {
            c = detail::compensated_c(f, radius);
        } else {
            c = dot(f, f) - r2;
        }
        const V t0 = quotient<kDiv>(c, q);
        const V t1 = kDiv == DivisionMethod::exact ? q / a : q * inv_a;
        return {valid, simd::min(t0, t1), simd::max(t0, t1)};
    }
}

// Closest hit: narrows hit.t in the lanes where this sphere is nearer than anything so far.
template <class V, class P = DefaultAccuracy>
inline void intersect_sphere(const RayPacket<V>& ray, const Vec3<V>& center, const V& radius,
                             const simd::index_t<V>& prim, std::int32_t kind, HitPacket<V>& hit) noexcept {
    const SolidInterval<V> s = sphere_roots<V, P>(ray, center, radius);
    const simd::mask_t<V> near_ok = s.t_enter >= ray.t_min;
    const V t = simd::select(near_ok, s.t_enter, s.t_exit);
    const simd::mask_t<V> accept = s.valid && (t >= ray.t_min) && closer_than(hit, t, prim, kind);
    blend_hit_if_any(hit, accept, t, V(0), V(0), prim, kind);
}

// Any hit in [t_min, t_max].
template <class V, class P = DefaultAccuracy>
inline simd::mask_t<V> occluded_sphere(const RayPacket<V>& ray, const Vec3<V>& center, const V& radius) noexcept {
    const SolidInterval<V> s = sphere_roots<V, P>(ray, center, radius);
    const simd::mask_t<V> enter_in = (s.t_enter >= ray.t_min) && (s.t_enter <= ray.t_max);
    const simd::mask_t<V> exit_in = (s.t_exit >= ray.t_min) && (s.t_exit <= ray.t_max);
    return s.valid && (enter_in || exit_in);
}

// Outward unit normal at a point p on the sphere (the normalised gradient of |p - c|^2 - r^2).
template <class V>
inline Vec3<V> sphere_normal(const Vec3<V>& center, const V& radius, const Vec3<V>& p) noexcept {
    return (p - center) * (V(1) / radius);
}

// Registration of the kind: how the scene, the brute-force loops and the BVH see spheres.
struct SphereKind {
    using Table = SphereSoA;
    static constexpr const char* name = "sphere";
    static constexpr bool bounded = true;
    static constexpr unsigned accuracy_knobs = kKnobSphere | kKnobDivision;

    template <class V>
    static Vec3<V> center(const Table& s, std::size_t i) noexcept {
        return {column_broadcast<V>(s.center_x, i), column_broadcast<V>(s.center_y, i), column_broadcast<V>(s.center_z, i)};
    }
    // Primitive i (uniform) against the packet's rays (varying).
    template <class V, class P = DefaultAccuracy>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        intersect_sphere<V, P>(ray, center<V>(s, i), column_broadcast<V>(s.radius, i),
                         simd::index_of<V>(static_cast<std::int32_t>(i)), kind, hit);
    }
    template <class V, class P = DefaultAccuracy>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return occluded_sphere<V, P>(ray, center<V>(s, i), column_broadcast<V>(s.radius, i));
    }
    // Unit geometric normal at the hit point p of each lane's primitive (prim gathered; lanes
    // not of this kind hold prim 0 and their result is discarded by the caller).
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>& p, const V&, const V&) noexcept {
        const Vec3<V> c{simd::gather<V>(s.center_x.data(), prim), simd::gather<V>(s.center_y.data(), prim),
                        simd::gather<V>(s.center_z.data(), prim)};
        return sphere_normal(c, simd::gather<V>(s.radius.data(), prim), p);
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept {
        const float r = s.radius[i];
        Bounds3f b;
        b.extend(Vec3<float>{s.center_x[i] - r, s.center_y[i] - r, s.center_z[i] - r});
        b.extend(Vec3<float>{s.center_x[i] + r, s.center_y[i] + r, s.center_z[i] + r});
        return b;
    }
};

}  // namespace lanecast
