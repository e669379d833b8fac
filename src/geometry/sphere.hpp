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
#pragma once

#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"

namespace lanecast {

template <class V>
struct SolidInterval {
    simd::mask_t<V> valid;  // the line meets the solid; t_enter <= t_exit in those lanes
    V t_enter, t_exit;      // finite in valid lanes; unspecified (but not used) elsewhere
};

template <class V>
inline SolidInterval<V> sphere_roots(const RayPacket<V>& ray, const Vec3<V>& center, const V& radius) noexcept {
    const Vec3<V> f = ray.org - center;
    const V a = dot(ray.dir, ray.dir);
    const V b = dot(f, ray.dir);
    // l and r^2 - l.l with one rounding per component (fma): the perpendicular is the small
    // difference of two vectors of size |f|, the term that decides grazing hits.
    const V t_closest = b / a;
    const Vec3<V> l(simd::fma(-t_closest, ray.dir.x, f.x), simd::fma(-t_closest, ray.dir.y, f.y),
                    simd::fma(-t_closest, ray.dir.z, f.z));
    const V r2 = radius * radius;
    const V disc = a * simd::fma(-l.x, l.x, simd::fma(-l.y, l.y, simd::fma(-l.z, l.z, r2)));
    const simd::mask_t<V> valid = disc >= V(0);  // NaN-aware: NaN inputs compare false
    const V root = simd::sqrt(simd::select(valid, disc, V(0)));  // dead lanes: sqrt(0), never NaN
    const V q = -(b + simd::copysign(root, b));
    const V c = dot(f, f) - r2;
    const V t0 = c / q;
    const V t1 = q / a;
    return {valid, simd::min(t0, t1), simd::max(t0, t1)};
}

// Closest hit: narrows hit.t in the lanes where this sphere is nearer than anything so far.
template <class V>
inline void intersect_sphere(const RayPacket<V>& ray, const Vec3<V>& center, const V& radius,
                             const simd::index_t<V>& prim, std::int32_t kind, HitPacket<V>& hit) noexcept {
    const SolidInterval<V> s = sphere_roots(ray, center, radius);
    const simd::mask_t<V> near_ok = s.t_enter >= ray.t_min;
    const V t = simd::select(near_ok, s.t_enter, s.t_exit);
    const simd::mask_t<V> accept = s.valid && (t >= ray.t_min) && closer_than(hit, t, prim, kind);
    record_hit(hit, accept, t, V(0), V(0), prim, kind);
}

// Any hit in [t_min, t_max].
template <class V>
inline simd::mask_t<V> occluded_sphere(const RayPacket<V>& ray, const Vec3<V>& center, const V& radius) noexcept {
    const SolidInterval<V> s = sphere_roots(ray, center, radius);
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

    template <class V>
    static Vec3<V> center(const Table& s, std::size_t i) noexcept {
        return {column_at<V>(s.center_x, i), column_at<V>(s.center_y, i), column_at<V>(s.center_z, i)};
    }
    // Primitive i (uniform) against the packet's rays (varying).
    template <class V>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        intersect_sphere(ray, center<V>(s, i), column_at<V>(s.radius, i),
                         simd::index_of<V>(static_cast<std::int32_t>(i)), kind, hit);
    }
    template <class V>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return occluded_sphere(ray, center<V>(s, i), column_at<V>(s.radius, i));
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
