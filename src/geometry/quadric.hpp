// SPDX-License-Identifier: Apache-2.0
// src/geometry/quadric.hpp — ray/general-quadric intersection, written once over the lane type V,
// and the compile-time construction of quadrics (named surfaces, transforms, clip boxes).
//
// Kernel (rays varying, one quadric broadcast; or one ray against width_v<V> quadrics):
//   f = o - center (coefficients are stored relative to the centre: no cancellation between big
//   linear terms and the constant), and along the ray Q(f + t d) = a t^2 + 2 b t + c with
//     a = d^T S d, b = grad Q(f) . d / 2, c = Q(f).
//   disc = b^2 - a c with Kahan's fma difference of products (pbrt-v4 DifferenceOfProducts; relative
//   error <= 2 ulp, Jeannerod, Louvet & Muller 2013), then Citardauq / Press et al.:
//     q = -(b + sign(b) sqrt(disc)), t = c / q and t = q / a.
//   c / q tends to the linear root -c / (2 b) as a -> 0 (rays parallel to a cylinder or
//   paraboloid axis, or to a cone or hyperboloid asymptote) where the textbook (-b + sqrt)/a
//   cancels catastrophically (Press et al., Numerical Recipes, §5.6, test T-Q1); a == 0 exactly takes the linear path
//   (q / a is dropped), and a double root (disc == 0) returns the same t twice.
//   No branches: every case is a mask. NaN or Inf never becomes a hit (roots must be finite).
//   Cost: a, b and c are nested Horner forms in fma (one rounding per coefficient, about half
//   the operations of multiply-then-add); the intersect/occluded kernels test each root against
//   t_min (and the clip box) on its own and keep the smaller accepted one, without ordering them,
//   and skip the far root q / a in packets where every lane's near root c / q is known to be first.
//
// Normal: grad Q at the hit point, normalised (outward: Q grows outside).
// Accuracy knob (src/geometry/accuracy.hpp): P::quadric = stable (the above, default) or textbook
// (solve_quadratic_textbook), for every quadric kind (Kind::accuracy_knobs = kKnobQuadric).
//
// Construction (double, at scene compile time): a quadric is the symmetric 4x4 matrix S with
// Q(x) = [x 1] S [x 1]^T. Under an affine object-to-world map w = M x, Q'(w) = Q(M^-1 w), so
// S' = M^-T S M^-1 (transform_quadric). We keep M's translation as the quadric's `center` and fold
// only the linear part into the coefficients, then rescale so the largest |coefficient| is 1
// (float range). A transformed sphere is built as the ellipsoid quadric this way.
//
// Kinds (bounded is a per-kind constant, so the three cases are three kinds over one kernel):
//   QuadricKind ("quadric"): unbounded, tested against every ray like planes;
//   EllipsoidKind ("closed_quadric"): ellipsoids (and transformed spheres), bounded by their
//     analytic box, in the BVH, no clip test;
//   ClippedQuadricKind ("clipped_quadric"): any quadric clipped by a box given in object space
//     (transformed with the object), bounded by the clipped part, in the BVH;
//   SlabClippedQuadricKind ("slab_clipped_quadric"): the same when only one of the box's slabs
//     can cut the surface (below), with a one-row clip test.
// The clip test maps f and d into the box's [-1, 1]^3 frame once per ray and primitive, then
// each root costs 3 fma and 3 compares, one per clip row (x, y, z slab of the object-space box).
// A row that cannot reject any point of the surface is dropped at compile time (make_quadric):
// for an ellipsoid or elliptic cylinder every point of the surface has |x| <= r_x (and so on), so
// a slab at least that wide is implied. The kept rows come first, dropped rows are stored as
// zeros (|0| <= 1 always holds, so a kernel that runs all three rows gives the same answer), and
// a quadric left with one row (a cylinder or ellipsoid clipped at its ends, POV-Ray's finite
// cylinder) is its own kind, SlabClippedQuadricKind, whose kernel tests that row only. A kind
// rather than a per-primitive switch: kinds are chosen per BVH leaf, and a switch in every call
// splits the closest-hit loop into separate regions (docs/performance.md, Kernels).
#pragma once

#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "soa/transform.hpp"
#include "src/geometry/sphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace lanecast {

// ---- kernels ----------------------------------------------------------------------------------

template <class V>
struct QuadricCoeffs {
    V xx, yy, zz, xy, xz, yz, x, y, z, k;
};

// a*b - c*d, Kahan's fma algorithm (one extra fma: relative error <= 2 ulp).
template <class V>
inline V quadric_difference_of_products(const V& a, const V& b, const V& c, const V& d) noexcept {
    const V w = c * d;
    const V e = simd::fma(simd::neg(c), d, w);
    const V f = simd::fma(a, b, simd::neg(w));
    return f + e;
}

// The doubled diagonal terms are xx (p.x + p.x): the same exact product as (2 xx) p.x, so the
// same fma result, with one vector add per axis instead of doubling each broadcast coefficient.
template <class V>
inline Vec3<V> quadric_gradient(const QuadricCoeffs<V>& q, const Vec3<V>& p) noexcept {
    return {simd::fma(q.xx, p.x + p.x, simd::fma(q.xy, p.y, simd::fma(q.xz, p.z, q.x))),
            simd::fma(q.yy, p.y + p.y, simd::fma(q.xy, p.x, simd::fma(q.yz, p.z, q.y))),
            simd::fma(q.zz, p.z + p.z, simd::fma(q.xz, p.x, simd::fma(q.yz, p.y, q.z)))};
}

// Q(p) by nested Horner in fma (one rounding per coefficient).
template <class V>
inline V quadric_value(const QuadricCoeffs<V>& q, const Vec3<V>& p) noexcept {
    const V hx = simd::fma(q.xx, p.x, simd::fma(q.xy, p.y, simd::fma(q.xz, p.z, q.x)));
    const V hy = simd::fma(q.yy, p.y, simd::fma(q.yz, p.z, q.y));
    const V hz = simd::fma(q.zz, p.z, q.z);
    return simd::fma(p.x, hx, simd::fma(p.y, hy, simd::fma(p.z, hz, q.k)));
}

// The ray's quadratic a t^2 + 2 b t + c (b is the half coefficient), f = o - center.
template <class V>
struct RayQuadratic {
    V a, b, c;
};
template <class V>
inline RayQuadratic<V> quadric_ray_quadratic(const QuadricCoeffs<V>& q, const Vec3<V>& f, const Vec3<V>& d) noexcept {
    const V ax = simd::fma(q.xx, d.x, simd::fma(q.xy, d.y, q.xz * d.z));
    const V ay = simd::fma(q.yy, d.y, q.yz * d.z);
    const V a = simd::fma(d.x, ax, simd::fma(d.y, ay, q.zz * d.z * d.z));
    const Vec3<V> g = quadric_gradient(q, f);
    const V b = V(0.5f) * simd::fma(g.x, d.x, simd::fma(g.y, d.y, g.z * d.z));
    return {a, b, quadric_value(q, f)};
}

// Real roots of a t^2 + 2 b t + c = 0, ordered. Lane invariants: near_ok implies t_near finite;
// far_ok implies near_ok and t_far finite with t_near <= t_far. Where only one root exists (a == 0,
// the linear case) it is t_near and far_ok is false.
template <class V>
struct QuadraticRoots {
    simd::mask_t<V> near_ok, far_ok;
    V t_near, t_far;
};

// The two roots of a quadratic, unordered. Lane invariant: okN implies tN finite (and a real
// discriminant); where only one root exists (a == 0) ok1 is false.
template <class V>
struct RootCandidates {
    simd::mask_t<V> ok0, ok1;
    V t0, t1;
};

// Stable form: t0 = c / q, t1 = q / a. Where a == 0 exactly, q / a is +-Inf or NaN, so ok1 is false
// and only the linear root c / q -> -c / (2 b) remains (no separate test needed).
template <class V>
inline RootCandidates<V> quadratic_candidates_stable(const RayQuadratic<V>& e) noexcept {
    const V disc = quadric_difference_of_products(e.b, e.b, e.a, e.c);
    const simd::mask_t<V> real = disc >= V(0.0f);  // NaN compares false
    const V root = simd::sqrt(simd::select(real, disc, V(0.0f)));
    const V q = simd::neg(e.b + simd::copysign(root, e.b));
    const V t_c = e.c / q;
    const V t_q = q / e.a;
    return {real && simd::is_finite(t_c), real && simd::is_finite(t_q), t_c, t_q};
}

// The textbook form (the accuracy knob quadric=textbook, docs/testing.md T-Q1's failing reference):
// disc = b^2 - a c, t = (-b -+ sqrt(disc)) / a, and the linear root -c / (2 b) where a == 0
// (POV-Ray quadric.cpp's structure). Cancels catastrophically for the near root as a -> 0.
template <class V>
inline RootCandidates<V> quadratic_candidates_textbook(const RayQuadratic<V>& e) noexcept {
    const V inf = V(std::numeric_limits<float>::infinity());
    const V disc = e.b * e.b - e.a * e.c;
    const simd::mask_t<V> real = disc >= V(0.0f);
    const V root = simd::sqrt(simd::select(real, disc, V(0.0f)));
    const simd::mask_t<V> linear = e.a == V(0.0f);
    const V t_lin = simd::neg(e.c) / (V(2.0f) * e.b);
    const V t0 = simd::select(linear, t_lin, (simd::neg(e.b) - root) / e.a);
    const V t1 = simd::select(linear, inf, (simd::neg(e.b) + root) / e.a);
    return {real && simd::is_finite(t0), real && simd::is_finite(t1), t0, t1};
}

template <QuadricMethod M, class V>
inline RootCandidates<V> quadratic_candidates(const RayQuadratic<V>& e) noexcept {
    if constexpr (M == QuadricMethod::textbook) {
        return quadratic_candidates_textbook(e);
    } else {
        return quadratic_candidates_stable(e);
    }
}

template <class V>
inline QuadraticRoots<V> order_roots(const RootCandidates<V>& r) noexcept {
    const V inf = V(std::numeric_limits<float>::infinity());
    const V a0 = simd::select(r.ok0, r.t0, inf), a1 = simd::select(r.ok1, r.t1, inf);
    return {r.ok0 || r.ok1, r.ok0 && r.ok1, simd::min(a0, a1), simd::max(a0, a1)};
}

template <class V>
inline QuadraticRoots<V> solve_quadratic_stable(const RayQuadratic<V>& e) noexcept {
    return order_roots(quadratic_candidates_stable(e));
}
template <class V>
inline QuadraticRoots<V> solve_quadratic_textbook(const RayQuadratic<V>& e) noexcept {
    return order_roots(quadratic_candidates_textbook(e));
}
template <QuadricMethod M, class V>
inline QuadraticRoots<V> solve_quadratic(const RayQuadratic<V>& e) noexcept {
    return order_roots(quadratic_candidates<M>(e));
}

template <class V>
inline QuadricCoeffs<V> quadric_coeffs_at(const QuadricSoA& s, std::size_t i) noexcept {
    using F = QuadricField;
    const float* p = s.fields.field_base(i);
    return {field_broadcast<V>(p, F::xx), field_broadcast<V>(p, F::yy), field_broadcast<V>(p, F::zz), field_broadcast<V>(p, F::xy),
            field_broadcast<V>(p, F::xz), field_broadcast<V>(p, F::yz), field_broadcast<V>(p, F::x),  field_broadcast<V>(p, F::y),
            field_broadcast<V>(p, F::z),  field_broadcast<V>(p, F::k)};
}
template <class V>
inline QuadricCoeffs<V> quadric_coeffs_gather(const QuadricSoA& s, const simd::index_t<V>& i) noexcept {
    using F = QuadricField;
    const auto g = [&](F f) { return gather_field<V>(s.fields, f, i); };
    return {g(F::xx), g(F::yy), g(F::zz), g(F::xy), g(F::xz), g(F::yz), g(F::x), g(F::y), g(F::z), g(F::k)};
}
template <class V>
inline Vec3<V> quadric_center_at(const QuadricSoA& s, std::size_t i) noexcept {
    using F = QuadricField;
    const float* p = s.fields.field_base(i);
    return {field_broadcast<V>(p, F::center_x), field_broadcast<V>(p, F::center_y), field_broadcast<V>(p, F::center_z)};
}
template <class V>
inline Vec3<V> quadric_center_gather(const QuadricSoA& s, const simd::index_t<V>& i) noexcept {
    using F = QuadricField;
    return {gather_field<V>(s.fields, F::center_x, i), gather_field<V>(s.fields, F::center_y, i),
            gather_field<V>(s.fields, F::center_z, i)};
}

// Three clip rows (x, y, z, w): a local point p is kept when |r . p + w| <= 1 for every row.
template <class V>
struct ClipBox {
    V m[12];
};
// The ray in clip coordinates, row k: u_k(t) = uf[k] + t ud[k]; Rows: how many rows are tested
// (the first Rows of the box; the others are zero rows, which every point passes).
template <class V, int Rows = 3>
struct ClipRay {
    V uf[Rows], ud[Rows];
};
template <int Rows = 3, class V>
inline ClipRay<V, Rows> clip_ray(const ClipBox<V>& b, const Vec3<V>& f, const Vec3<V>& d) noexcept {
    static_assert(Rows >= 1 && Rows <= 3, "one to three clip rows");
    ClipRay<V, Rows> c;
    for (int k = 0; k < Rows; ++k) {
        const V* r = &b.m[4 * k];
        c.uf[k] = simd::fma(r[0], f.x, simd::fma(r[1], f.y, simd::fma(r[2], f.z, r[3])));
        c.ud[k] = simd::fma(r[0], d.x, simd::fma(r[1], d.y, r[2] * d.z));
    }
    return c;
}
template <class V, int Rows>
inline simd::mask_t<V> clip_contains(const ClipRay<V, Rows>& c, const V& t) noexcept {
    const V one(1.0f);
    simd::mask_t<V> in = simd::abs(simd::fma(t, c.ud[0], c.uf[0])) <= one;
    for (int k = 1; k < Rows; ++k) in = in && (simd::abs(simd::fma(t, c.ud[k], c.uf[k])) <= one);
    return in;
}
template <class V>
inline ClipBox<V> clip_box_at(const ClippedQuadricSoA& s, std::size_t i) noexcept {
    using F = ClipField;
    const float* p = s.clip.field_base(i);
    return {{field_broadcast<V>(p, F::r0x), field_broadcast<V>(p, F::r0y), field_broadcast<V>(p, F::r0z), field_broadcast<V>(p, F::r0w),
             field_broadcast<V>(p, F::r1x), field_broadcast<V>(p, F::r1y), field_broadcast<V>(p, F::r1z), field_broadcast<V>(p, F::r1w),
             field_broadcast<V>(p, F::r2x), field_broadcast<V>(p, F::r2y), field_broadcast<V>(p, F::r2z), field_broadcast<V>(p, F::r2w)}};
}

// The first surface distance of one quadric at or after t_min (and, when Clipped, inside the clip
// box): each root is tested on its own, then the smaller accepted one is kept (the same answer as
// ordering the roots first, with fewer operations). Lane invariant: found implies t finite.
// Stable solver: where t0 = c / q is accepted and q a > 0, t0 is the first root (c / q <= q / a
// because a c <= b^2 <= q^2), and it is returned without looking at t1; t1 = q / a (a division
// and the second clip test) is computed only when some lane needs it, and nothing after the
// discriminant when no lane has a real root (packet-level skips: every lane's result is the same
// either way (docs/performance.md, Kernels)).
template <class V>
struct QuadricFirst {
    simd::mask_t<V> found;
    V t;
};
template <bool Clipped, class V, class P = DefaultAccuracy, int ClipRows = 3>
inline QuadricFirst<V> quadric_first_root(const RayPacket<V>& ray, const Vec3<V>& center, const QuadricCoeffs<V>& q,
                                          const ClipBox<V>* clip) noexcept {
    const V inf = V(std::numeric_limits<float>::infinity());
    const Vec3<V> f = ray.org - center;
    const RayQuadratic<V> e = quadric_ray_quadratic(q, f, ray.dir);
    if constexpr (P::quadric == QuadricMethod::stable) {
        const V disc = quadric_difference_of_products(e.b, e.b, e.a, e.c);
        const simd::mask_t<V> real = disc >= V(0.0f);  // NaN compares false
        // No lane with a real root (a packet that misses, or a scalar miss): nothing else to do.
        if (simd::none(real)) return {real, inf};
        // Packets let disc < 0 lanes take sqrt's NaN: t0 is then NaN there and fails the finite
        // test, so packets need neither the select nor `real`. Scalar code keeps both (a negative
        // sqrt would take libm's errno path, and `real &&` short-circuits a miss's division). ok0
        // is the same either way, and so is t0 wherever ok0 holds: the results are identical.
        V radicand = disc;
        if constexpr (!simd::is_simd_v<V>) radicand = simd::select(real, disc, V(0.0f));
        const V qh = simd::neg(e.b + simd::copysign(simd::sqrt(radicand), e.b));
        const V t0 = e.c / qh;
        simd::mask_t<V> ok0;
        if constexpr (simd::is_simd_v<V>) {
            ok0 = simd::is_finite(t0) && (t0 >= ray.t_min);
        } else {
            ok0 = real && simd::is_finite(t0) && (t0 >= ray.t_min);
        }
        ClipRay<V, ClipRows> c;
        if constexpr (Clipped) {
            c = clip_ray<ClipRows>(*clip, f, ray.dir);
            ok0 = ok0 && clip_contains(c, t0);
        }
        const simd::mask_t<V> first0 = ok0 && (qh * e.a > V(0.0f));
        const V t_first0 = simd::select(ok0, t0, inf);
        if ((simd::bits(real) & ~simd::bits(first0)) == 0u) return {ok0, t_first0};  // no lane needs t1
        const V t1 = qh / e.a;  // +-Inf or NaN where a == 0: the linear case keeps t0 only
        simd::mask_t<V> ok1 = real && simd::is_finite(t1) && (t1 >= ray.t_min);
        if constexpr (Clipped) ok1 = ok1 && clip_contains(c, t1);
        return {ok0 || ok1, simd::select(first0, t0, simd::min(t_first0, simd::select(ok1, t1, inf)))};
    } else {
        const RootCandidates<V> r = quadratic_candidates<P::quadric>(e);
        simd::mask_t<V> ok0 = r.ok0 && (r.t0 >= ray.t_min);
        simd::mask_t<V> ok1 = r.ok1 && (r.t1 >= ray.t_min);
        if constexpr (Clipped) {
            const ClipRay<V, ClipRows> c = clip_ray<ClipRows>(*clip, f, ray.dir);
            ok0 = ok0 && clip_contains(c, r.t0);
            ok1 = ok1 && clip_contains(c, r.t1);
        }
        return {ok0 || ok1, simd::min(simd::select(ok0, r.t0, inf), simd::select(ok1, r.t1, inf))};
    }
}

// Both candidate distances, ordered, each narrowed to t >= t_min (and the clip box): near_ok / far_ok
// say which of t_near / t_far is usable (the kernel-level accuracy report reads these).
template <bool Clipped, class V, class P = DefaultAccuracy>
inline QuadraticRoots<V> quadric_candidates(const RayPacket<V>& ray, const Vec3<V>& center, const QuadricCoeffs<V>& q,
                                            const ClipBox<V>* clip) noexcept {
    const Vec3<V> f = ray.org - center;
    QuadraticRoots<V> r = solve_quadratic<P::quadric>(quadric_ray_quadratic(q, f, ray.dir));
    r.near_ok = r.near_ok && (r.t_near >= ray.t_min);
    r.far_ok = r.far_ok && (r.t_far >= ray.t_min);
    if constexpr (Clipped) {
        const ClipRay<V> c = clip_ray(*clip, f, ray.dir);
        r.near_ok = r.near_ok && clip_contains(c, r.t_near);
        r.far_ok = r.far_ok && clip_contains(c, r.t_far);
    }
    return r;
}

// P: the accuracy policy (src/geometry/accuracy.hpp); P::quadric picks the quadratic solver.
template <bool Clipped, class V, class P = DefaultAccuracy, int ClipRows = 3>
inline void intersect_quadric(const RayPacket<V>& ray, const Vec3<V>& center, const QuadricCoeffs<V>& q,
                              const ClipBox<V>* clip, const simd::index_t<V>& prim, std::int32_t kind,
                              HitPacket<V>& hit) noexcept {
    const QuadricFirst<V> r = quadric_first_root<Clipped, V, P, ClipRows>(ray, center, q, clip);
    const simd::mask_t<V> accept = r.found && closer_than(hit, r.t, prim, kind);
    blend_hit_if_any(hit, accept, r.t, V(0.0f), V(0.0f), prim, kind);
}

template <bool Clipped, class V, class P = DefaultAccuracy, int ClipRows = 3>
inline simd::mask_t<V> occluded_quadric(const RayPacket<V>& ray, const Vec3<V>& center, const QuadricCoeffs<V>& q,
                                        const ClipBox<V>* clip) noexcept {
    const QuadricFirst<V> r = quadric_first_root<Clipped, V, P, ClipRows>(ray, center, q, clip);
    return r.found && (r.t <= ray.t_max);
}

// The solid {Q <= 0} along the whole line, for CSG, where it is one bounded interval: that is when
// a > 0 (the inside lies between the roots, e.g. every line through an ellipsoid). Where a <= 0
// the inside along the line is unbounded (two half-lines or one) and valid is false. The clip
// box is not applied (a clipped surface is open: it does not bound a solid).
template <class V>
inline SolidInterval<V> quadric_interval(const RayPacket<V>& ray, const Vec3<V>& center,
                                         const QuadricCoeffs<V>& q) noexcept {
    const RayQuadratic<V> e = quadric_ray_quadratic(q, ray.org - center, ray.dir);
    const QuadraticRoots<V> r = solve_quadratic_stable(e);
    return {r.far_ok && (e.a > V(0.0f)), r.t_near, r.t_far};
}

// Outward unit normal at local point p (= world point - center).
template <class V>
inline Vec3<V> quadric_normal(const QuadricCoeffs<V>& q, const Vec3<V>& p) noexcept {
    return normalize(quadric_gradient(q, p));
}

struct QuadricKind {
    using Table = QuadricSoA;
    static constexpr const char* name = "quadric";
    static constexpr bool bounded = false;
    static constexpr unsigned accuracy_knobs = kKnobQuadric;

    template <class V>
    static Vec3<V> center(const QuadricSoA& s, std::size_t i) noexcept {
        return quadric_center_at<V>(s, i);
    }
    template <class V, class P = DefaultAccuracy>
    static void intersect(const QuadricSoA& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        intersect_quadric<false, V, P>(ray, center<V>(s, i), quadric_coeffs_at<V>(s, i),
                                       static_cast<ClipBox<V>*>(nullptr),
                                       simd::index_of<V>(static_cast<std::int32_t>(i)), kind, hit);
    }
    template <class V, class P = DefaultAccuracy>
    static simd::mask_t<V> occluded(const QuadricSoA& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return occluded_quadric<false, V, P>(ray, center<V>(s, i), quadric_coeffs_at<V>(s, i),
                                             static_cast<ClipBox<V>*>(nullptr));
    }
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>& p, const V&, const V&) noexcept {
        return quadric_normal(quadric_coeffs_gather<V>(s, prim), p - quadric_center_gather<V>(s, prim));
    }
};

struct EllipsoidKind {
    using Table = ClosedQuadricSoA;
    static constexpr const char* name = "closed_quadric";
    static constexpr bool bounded = true;
    static constexpr unsigned accuracy_knobs = kKnobQuadric;

    template <class V, class P = DefaultAccuracy>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        QuadricKind::intersect<V, P>(s, i, kind, ray, hit);
    }
    template <class V, class P = DefaultAccuracy>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return QuadricKind::occluded<V, P>(s, i, ray);
    }
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>& p, const V& u,
                          const V& v) noexcept {
        return QuadricKind::normal<V>(s, prim, p, u, v);
    }
    // The entry/exit interval of the solid (CSG).
    template <class V>
    static SolidInterval<V> interval(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return quadric_interval(ray, QuadricKind::center<V>(s, i), quadric_coeffs_at<V>(s, i));
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept { return stored_bounds(s, i); }
};

// The clipped kinds: the kernel instantiated for Rows clip rows (the first Rows of the box).
template <int Rows>
struct ClippedQuadricKindOf {
    using Table = ClippedQuadricSoA;
    static constexpr bool bounded = true;
    static constexpr unsigned accuracy_knobs = kKnobQuadric;

    template <class V, class P = DefaultAccuracy>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        const ClipBox<V> clip = clip_box_at<V>(s, i);
        intersect_quadric<true, V, P, Rows>(ray, QuadricKind::center<V>(s, i), quadric_coeffs_at<V>(s, i), &clip,
                                            simd::index_of<V>(static_cast<std::int32_t>(i)), kind, hit);
    }
    template <class V, class P = DefaultAccuracy>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        const ClipBox<V> clip = clip_box_at<V>(s, i);
        return occluded_quadric<true, V, P, Rows>(ray, QuadricKind::center<V>(s, i), quadric_coeffs_at<V>(s, i), &clip);
    }
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>& p, const V& u,
                          const V& v) noexcept {
        return QuadricKind::normal<V>(s, prim, p, u, v);
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept { return EllipsoidKind::bounds(s, i); }
};
// Any clipped quadric (three rows; a primitive with two keeps a zero row).
struct ClippedQuadricKind : ClippedQuadricKindOf<3> {
    static constexpr const char* name = "clipped_quadric";
};
// A clipped quadric left with one clip row (clip_rows == 1): a cylinder or an ellipsoid cut by
// one slab. Its table is a ClippedQuadricSoA like the other's (rows 2 and 3 zero, never read).
struct SlabClippedQuadricKind : ClippedQuadricKindOf<1> {
    static constexpr const char* name = "slab_clipped_quadric";
};

// ---- construction (double, scene compile time) -------------------------------------------------

// Coefficients in SoA order: xx, yy, zz, xy, xz, yz, x, y, z, k.
using QuadricForm = std::array<double, 10>;

enum class QuadricShape {
    ellipsoid,              // x^2/a^2 + y^2/b^2 + z^2/c^2 = 1
    cylinder,               // x^2/a^2 + z^2/c^2 = 1                 (axis y, b unused)
    cone,                   // x^2/a^2 + z^2/c^2 = y^2/b^2           (axis y, apex at 0)
    paraboloid,             // x^2/a^2 + z^2/c^2 = y/b               (elliptic, opens to +y)
    hyperbolic_paraboloid,  // x^2/a^2 - z^2/c^2 = y/b               (saddle)
    hyperboloid,            // x^2/a^2 + z^2/c^2 - y^2/b^2 = 1       (one sheet, axis y)
    hyperboloid2,           // y^2/b^2 - x^2/a^2 - z^2/c^2 = 1       (two sheets, axis y)
    raw,                    // the 10 coefficients as given
};

// Named surface with semi-axes (a, b, c) = radii, inside negative.
inline QuadricForm quadric_form(QuadricShape shape, const Vec3<double>& radii) noexcept {
    const double ia = 1.0 / (radii.x * radii.x), ib = 1.0 / (radii.y * radii.y), ic = 1.0 / (radii.z * radii.z);
    switch (shape) {
        case QuadricShape::ellipsoid: return {ia, ib, ic, 0, 0, 0, 0, 0, 0, -1};
        case QuadricShape::cylinder: return {ia, 0, ic, 0, 0, 0, 0, 0, 0, -1};
        case QuadricShape::cone: return {ia, -ib, ic, 0, 0, 0, 0, 0, 0, 0};
        case QuadricShape::paraboloid: return {ia, 0, ic, 0, 0, 0, 0, -1.0 / radii.y, 0, 0};
        case QuadricShape::hyperbolic_paraboloid: return {ia, 0, -ic, 0, 0, 0, 0, -1.0 / radii.y, 0, 0};
        case QuadricShape::hyperboloid: return {ia, -ib, ic, 0, 0, 0, 0, 0, 0, -1};
        case QuadricShape::hyperboloid2: return {ia, -ib, ic, 0, 0, 0, 0, 0, 0, 1};
        case QuadricShape::raw: break;
    }
    return {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
}

using Matrix4 = std::array<std::array<double, 4>, 4>;

inline Matrix4 quadric_matrix(const QuadricForm& q) noexcept {
    return {{{q[0], q[3] / 2, q[4] / 2, q[6] / 2},
             {q[3] / 2, q[1], q[5] / 2, q[7] / 2},
             {q[4] / 2, q[5] / 2, q[2], q[8] / 2},
             {q[6] / 2, q[7] / 2, q[8] / 2, q[9]}}};
}
inline QuadricForm quadric_from_matrix(const Matrix4& s) noexcept {
    return {s[0][0], s[1][1], s[2][2], s[0][1] + s[1][0], s[0][2] + s[2][0], s[1][2] + s[2][1],
            s[0][3] + s[3][0], s[1][3] + s[3][1], s[2][3] + s[3][2], s[3][3]};
}

// Q'(w) = Q(inv(w)): S' = A^T S A with A the homogeneous matrix of `inv` (the world-to-object map).
inline QuadricForm transform_quadric(const QuadricForm& q, const Affine3& inv) noexcept {
    const Matrix4 s = quadric_matrix(q);
    Matrix4 a{};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) a[r][c] = inv.m[r][c];
    a[3] = {0, 0, 0, 1};
    Matrix4 sa{}, out{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) sa[i][j] += s[i][k] * a[k][j];
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) out[i][j] += a[k][i] * sa[k][j];
    return quadric_from_matrix(out);
}

// A quadric ready for a QuadricSoA / ClippedQuadricSoA row.
struct QuadricPrimitive {
    Vec3<double> center{0, 0, 0};
    QuadricForm form{};
    bool closed = false;            // an ellipsoid, no clip: EllipsoidKind
    bool clipped = false;           // ClippedQuadricKind, or SlabClippedQuadricKind if clip_rows == 1
    std::array<double, 12> clip{};  // rows (x, y, z, w) over local (world - center) points: the box
    // The rows the kernels test, first the clip_rows rows the surface does not imply, then zeros
    // (what store_clipped_quadric stores).
    std::array<double, 12> clip_tested{};
    int clip_rows = 3;
    Bounds3f bounds;                // world bounds (closed or clipped only)
};

// The optional object-space clip box.
struct QuadricClip {
    bool enabled = false;
    Vec3<double> lo{0, 0, 0}, hi{0, 0, 0};
};

// Builds a quadric from its object-space form and object-to-world transform. Throws
// std::invalid_argument (the scene compiler adds file and line) on a singular or non-finite
// transform, non-finite or all-zero coefficients, a bad clip box, or radii <= 0 for a named shape.
inline QuadricPrimitive make_quadric(QuadricShape shape, const Vec3<double>& radii, const QuadricForm& raw,
                                     const Affine3& object_to_world, QuadricClip clip = {}) {
    if (!object_to_world.invertible())
        throw std::invalid_argument("transform is singular or not finite");
    QuadricForm form = raw;
    if (shape != QuadricShape::raw) {
        if (!(radii.x > 0 && radii.y > 0 && radii.z > 0) || !std::isfinite(radii.x) || !std::isfinite(radii.y) ||
            !std::isfinite(radii.z))
            throw std::invalid_argument("quadric radii must be finite and > 0");
        form = quadric_form(shape, radii);
    }
    double biggest = 0;
    for (double c : form) {
        if (!std::isfinite(c)) throw std::invalid_argument("quadric coefficients must be finite");
        biggest = std::max(biggest, std::fabs(c));
    }
    if (biggest == 0) throw std::invalid_argument("quadric coefficients are all zero");

    QuadricPrimitive out;
    out.center = object_to_world.translation();
    Affine3 linear = object_to_world;
    linear.m[0][3] = linear.m[1][3] = linear.m[2][3] = 0;
    const Affine3 inv_linear = linear.inverse();
    out.form = transform_quadric(form, inv_linear);
    biggest = 0;
    for (double c : out.form) biggest = std::max(biggest, std::fabs(c));
    for (double& c : out.form) c /= biggest;

    // Ellipsoids are closed: bounded by their own box (below) and never clip-tested.
    const bool ellipsoid = shape == QuadricShape::ellipsoid;
    if (ellipsoid && !clip.enabled) {
        out.closed = true;
        clip.lo = radii * -1.001;  // only for the bounds: 0.1% slack against rounding
        clip.hi = radii * 1.001;
    }
    if (!clip.enabled && !ellipsoid) return out;
    if (clip.enabled && (!(clip.lo.x < clip.hi.x && clip.lo.y < clip.hi.y && clip.lo.z < clip.hi.z) ||
                         !std::isfinite(clip.lo.x + clip.lo.y + clip.lo.z + clip.hi.x + clip.hi.y + clip.hi.z)))
        throw std::invalid_argument("clip box must be finite with lo < hi on every axis");
    out.clipped = clip.enabled;
    const Vec3<double> mid = (clip.lo + clip.hi) * 0.5, half = (clip.hi - clip.lo) * 0.5;
    const double mids[3] = {mid.x, mid.y, mid.z}, halves[3] = {half.x, half.y, half.z};
    // Object axis `axis` needs no row when the surface's own extent along it, [-r, r] for an
    // ellipsoid (every axis) or an elliptic cylinder (x and z; its axis is y), lies in the box's
    // slab: no surface point can fail that row.
    const double radius[3] = {radii.x, radii.y, radii.z};
    const double box_lo[3] = {clip.lo.x, clip.lo.y, clip.lo.z}, box_hi[3] = {clip.hi.x, clip.hi.y, clip.hi.z};
    const auto implied = [&](int axis) {
        const bool bounded = shape == QuadricShape::ellipsoid || (shape == QuadricShape::cylinder && axis != 1);
        return out.clipped && bounded && box_lo[axis] <= -radius[axis] && box_hi[axis] >= radius[axis];
    };
    int row = 0;  // out.clip_tested: the rows not implied come first, the rest stays zero
    for (int axis = 0; axis < 3; ++axis) {
        for (int c = 0; c < 3; ++c) out.clip[static_cast<std::size_t>(4 * axis + c)] = inv_linear.m[axis][c] / halves[axis];
        out.clip[static_cast<std::size_t>(4 * axis + 3)] = -mids[axis] / halves[axis];
        if (implied(axis)) continue;
        for (int c = 0; c < 4; ++c)
            out.clip_tested[static_cast<std::size_t>(4 * row + c)] = out.clip[static_cast<std::size_t>(4 * axis + c)];
        ++row;
    }
    // A box that implies nothing new (every row dropped: an ellipsoid inside its box) keeps one
    // zero row: the kernels test at least one.
    out.clip_rows = std::max(row, 1);
    // World bounds: the transformed clip box's corners, intersected with the ellipsoid's own box.
    Vec3<double> lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    Vec3<double> hi = lo * -1.0;
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3<double> p{(corner & 1) ? clip.hi.x : clip.lo.x, (corner & 2) ? clip.hi.y : clip.lo.y,
                             (corner & 4) ? clip.hi.z : clip.lo.z};
        const Vec3<double> w = linear.point(p);
        lo = {std::min(lo.x, w.x), std::min(lo.y, w.y), std::min(lo.z, w.z)};
        hi = {std::max(hi.x, w.x), std::max(hi.y, w.y), std::max(hi.z, w.z)};
    }
    if (ellipsoid) {
        // Half extent along world axis i of L * (ellipsoid with radii r): |row_i(L) * r|.
        for (int i = 0; i < 3; ++i) {
            const double h = std::sqrt(std::pow(linear.m[i][0] * radii.x, 2) + std::pow(linear.m[i][1] * radii.y, 2) +
                                       std::pow(linear.m[i][2] * radii.z, 2)) *
                             1.001;
            double& l = i == 0 ? lo.x : (i == 1 ? lo.y : lo.z);
            double& u = i == 0 ? hi.x : (i == 1 ? hi.y : hi.z);
            l = std::max(l, -h);
            u = std::min(u, h);
        }
    }
    // Round outwards to float (a conservative box).
    const auto down = [](double v) {
        const float f = static_cast<float>(v);
        return double(f) > v ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
    };
    const auto up = [](double v) {
        const float f = static_cast<float>(v);
        return double(f) < v ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
    };
    const Vec3<double> c = out.center;
    out.bounds.extend(Vec3<float>{down(c.x + lo.x), down(c.y + lo.y), down(c.z + lo.z)});
    out.bounds.extend(Vec3<float>{up(c.x + hi.x), up(c.y + hi.y), up(c.z + hi.z)});
    return out;
}

inline void store_quadric(QuadricSoA& t, std::size_t i, const QuadricPrimitive& q, std::int32_t material) noexcept {
    float f[10];
    for (std::size_t k = 0; k < 10; ++k) f[k] = static_cast<float>(q.form[k]);
    t.set(i, Vec3<float>{float(q.center.x), float(q.center.y), float(q.center.z)}, f, material);
}
inline void store_closed_quadric(ClosedQuadricSoA& t, std::size_t i, const QuadricPrimitive& q,
                                 std::int32_t material) noexcept {
    store_quadric(t, i, q, material);
    t.set_bounds(i, q.bounds.lo, q.bounds.hi);
}
inline void store_clipped_quadric(ClippedQuadricSoA& t, std::size_t i, const QuadricPrimitive& q,
                                  std::int32_t material) noexcept {
    store_closed_quadric(t, i, q, material);
    float m[12];
    for (std::size_t k = 0; k < 12; ++k) m[k] = static_cast<float>(q.clip_tested[k]);
    t.set_clip(i, m);
}

}  // namespace lanecast
