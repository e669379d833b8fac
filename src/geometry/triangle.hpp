// SPDX-License-Identifier: Apache-2.0
// src/geometry/triangle.hpp — watertight ray/triangle intersection, written once over the lane type V.
//
// Follows Woop, Benthin & Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1):65-82, 2013:
//  * per ray (TrianglePrecalc): kz = the dominant axis of |dir|, kx = kz + 1, ky = kx + 1 (mod 3),
//    kx and ky swapped when dir[kz] < 0 (keeps the winding), shear Sx = dx/dz, Sy = dy/dz, Sz = 1/dz
//    in the permuted frame. Rays vary across lanes, so kz varies per lane: the permutation is a
//    pair of selects per component, driven by masks computed once per packet (branch-free).
//  * per triangle: vertices relative to the origin, permuted and sheared so the ray runs along +z
//    from (0,0,0); 2-D edge functions U, V, W of the sheared vertices; inside when all three
//    are >= 0 or all are <= 0 (inclusive, both windings); det = U + V + W; T = U Az + V Bz + W Cz;
//    t = T / det, barycentrics u = V / det (weight of v1), v = W / det (weight of v2).
//
// Watertightness and the bitwise contract. The paper decides the sign of U = Cx By - Cy Bx by
// comparing the two rounded products before subtracting, and falls back to double when a product
// pair ties. A double fallback exists only in a scalar path; here every lane must run the same
// exactly rounded operations so floatv lanes equal the float instantiation bit for bit. Instead the
// edge functions use Kahan's fma difference of products (difference_of_products below), whose
// relative error is at most 2 ulp (Jeannerod, Louvet & Muller, Math. Comp. 82, 2013). So, barring
// underflow of a product below 2^-126 or overflow, the SIGN of each edge function is EXACT for the
// sheared float vertices, and an edge function is 0 exactly when the ray passes exactly through
// that edge's line. A vertex is sheared by the same operations in every triangle that shares it
// (the transform depends only on the ray), so two triangles sharing an edge see exactly opposite
// exact values: every ray through the edge is accepted by at least one of them (an edge ray, with
// the inclusive test, by both) — no leaks at edges or vertices, and no fallback needed.
//
// Degenerate (zero-area) triangles, where the float cross product of the edges is the zero vector,
// never hit: their normal is undefined. NaN or Inf in ray or triangle data never hits: every
// acceptance test is written so that NaN compares false, and t and det must be finite.
//
// intersect_triangle_mt() is Möller & Trumbore, "Fast, Minimum Storage Ray-Triangle Intersection",
// JGT 2(1), 1997, with the same signature: the faster-to-set-up, not watertight alternative for the
// accuracy knob (tests show rays leaking through shared edges with it, and not with the kernel above).
//
// Accuracy variants (policy tag P, src/geometry/accuracy.hpp, default = the watertight kernel with
// exact divisions): P::triangle picks watertight or Möller-Trumbore (triangle_candidate), and
// P::division exact quotients or one reciprocal of det (estimate + Newton, or the raw estimate).
#pragma once

#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "src/geometry/accuracy.hpp"

#include <limits>

namespace lanecast {

// a*b - c*d with Kahan's fma algorithm: w = c*d, e = w - c*d (exact, fma), f = round(a*b - w),
// result round(f + e). Relative error <= 2 ulp, so the sign is exact (no underflow/overflow).
template <class V>
[[gnu::always_inline]] inline V difference_of_products(const V& a, const V& b, const V& c, const V& d) noexcept {
    const V w = c * d;
    const V e = simd::fma(simd::neg(c), d, w);
    const V f = simd::fma(a, b, simd::neg(w));
    return f + e;
}

// Per-ray setup of the watertight test. Lane invariant: (x0, x1) select component kx as
// x0 ? .x : (x1 ? .y : .z); the same for ky (y0, y1) and kz (z0, z1).
//
// When every lane has the same permutation (always for scalar lanes and for one ray broadcast
// against a block of triangles in a BVH leaf, and for most packets of coherent rays), `perm`
// names it (2 kz + flip, 0..5) and vertices are permuted by renaming components instead of
// selects; -1 means the lanes differ. Both ways pick the same floats: the bits do not change.
template <class V>
struct TrianglePrecalc {
    simd::mask_t<V> x0, x1, y0, y1, z0, z1;
    V sx, sy, sz;   // dir[kx]/dir[kz], dir[ky]/dir[kz], 1/dir[kz]
    Vec3<V> org;    // the ray origin permuted: (org[kx], org[ky], org[kz])
    int perm = -1;  // the permutation shared by all lanes, or -1
};

template <class V>
[[gnu::always_inline]] inline V pick_axis(const Vec3<V>& a, const simd::mask_t<V>& is_x, const simd::mask_t<V>& is_y) noexcept {
    return simd::select(is_x, a.x, simd::select(is_y, a.y, a.z));
}

template <class V>
[[gnu::always_inline]] inline TrianglePrecalc<V> triangle_precalc(const RayPacket<V>& ray) noexcept {
    const V ax = simd::abs(ray.dir.x), ay = simd::abs(ray.dir.y), az = simd::abs(ray.dir.z);
    // kz: x if |dx| is the largest (ties prefer x, then y); NaN directions fall through to z.
    const simd::mask_t<V> z0 = (ax >= ay) && (ax >= az);
    const simd::mask_t<V> z1 = simd::mask_not(z0) && (ay >= az);
    const simd::mask_t<V> z2 = simd::mask_not(z0 || z1);
    const V dz = pick_axis(ray.dir, z0, z1);
    // Cyclic kx = kz + 1, ky = kz + 2; swapped where dir[kz] < 0 so the winding is preserved.
    const simd::mask_t<V> flip = dz < V(0);
    const simd::mask_t<V> next_x = z2, next_y = z0;          // kz + 1 is x (kz = z) or y (kz = x)
    const simd::mask_t<V> after_x = z1, after_y = z2;        // kz + 2 is x (kz = y) or y (kz = z)
    TrianglePrecalc<V> p;
    p.x0 = (next_x && simd::mask_not(flip)) || (after_x && flip);
    p.x1 = (next_y && simd::mask_not(flip)) || (after_y && flip);
    p.y0 = (after_x && simd::mask_not(flip)) || (next_x && flip);
    p.y1 = (after_y && simd::mask_not(flip)) || (next_y && flip);
    p.z0 = z0;
    p.z1 = z1;
    // A non-finite direction component would give sz = 0 (1/Inf) and a bogus hit at t = 0:
    // such rays get sz = NaN, so every t is NaN and nothing is accepted.
    const simd::mask_t<V> finite_dir =
        simd::is_finite(ray.dir.x) && simd::is_finite(ray.dir.y) && simd::is_finite(ray.dir.z);
    p.sz = simd::select(finite_dir, V(1) / dz, V(std::numeric_limits<simd::scalar_t<V>>::quiet_NaN()));
    p.sx = pick_axis(ray.dir, p.x0, p.x1) * p.sz;
    p.sy = pick_axis(ray.dir, p.y0, p.y1) * p.sz;
    p.org = {pick_axis(ray.org, p.x0, p.x1), pick_axis(ray.org, p.y0, p.y1), pick_axis(ray.org, p.z0, p.z1)};
    const int flip_all = simd::all(flip) ? 1 : simd::none(flip) ? 0 : -1;
    const int kz_all = simd::all(z0) ? 0 : simd::all(z1) ? 1 : simd::all(z2) ? 2 : -1;
    p.perm = (flip_all < 0 || kz_all < 0) ? -1 : 2 * kz_all + flip_all;
    return p;
}

// (v[kx], v[ky], v[kz]) for the precalc's permutation.
template <class V>
[[gnu::always_inline]] inline Vec3<V> permute_axes(const TrianglePrecalc<V>& p, const Vec3<V>& v) noexcept {
    switch (p.perm) {
        case 0: return {v.y, v.z, v.x};  // kz = x
        case 1: return {v.z, v.y, v.x};  // kz = x, flipped
        case 2: return {v.z, v.x, v.y};  // kz = y
        case 3: return {v.x, v.z, v.y};  // kz = y, flipped
        case 4: return {v.x, v.y, v.z};  // kz = z
        case 5: return {v.y, v.x, v.z};  // kz = z, flipped
        default: return {pick_axis(v, p.x0, p.x1), pick_axis(v, p.y0, p.y1), pick_axis(v, p.z0, p.z1)};
    }
}

// A vertex in the ray's sheared frame: the ray starts at (0,0,0) and runs along +z.
template <class V>
struct ShearedVertex {
    V x, y, z_raw;  // z_raw = (vertex - org)[kz]; the sheared z is sz * z_raw (needed only on hits)
};

// Permuting commutes with the subtraction: (vertex - org)[k] = vertex[k] - org[k], bit for bit.
template <class V>
[[gnu::always_inline]] inline ShearedVertex<V> shear_vertex(const TrianglePrecalc<V>& p, const Vec3<V>& vertex) noexcept {
    const Vec3<V> a = permute_axes(p, vertex) - p.org;
    return {simd::fma(simd::neg(p.sx), a.z, a.x), simd::fma(simd::neg(p.sy), a.z, a.y), a.z};
}

// Woop's test in the lanes of the packet: the candidate and its acceptance mask.
template <class V>
struct TriangleCandidate {
    simd::mask_t<V> inside;  // ray passes through the (non-degenerate) triangle, t finite
    V t, u, v;
};

template <class V, class P = DefaultAccuracy>
[[gnu::always_inline]] inline TriangleCandidate<V> watertight_candidate(const TrianglePrecalc<V>& p, const RayPacket<V>& /*ray: in p*/,
                                                 const Vec3<V>& v0, const Vec3<V>& v1,
                                                 const Vec3<V>& v2) noexcept {
    const ShearedVertex<V> a = shear_vertex(p, v0);
    const ShearedVertex<V> b = shear_vertex(p, v1);
    const ShearedVertex<V> c = shear_vertex(p, v2);
    const V eu = difference_of_products(c.x, b.y, c.y, b.x);
    const V ev = difference_of_products(a.x, c.y, a.y, c.x);
    const V ew = difference_of_products(b.x, a.y, b.y, a.x);
    // Written positively so NaN edge values compare false and never pass.
    const simd::mask_t<V> same_sign = ((eu >= V(0)) && (ev >= V(0)) && (ew >= V(0))) ||
                                      ((eu <= V(0)) && (ev <= V(0)) && (ew <= V(0)));
    TriangleCandidate<V> r{same_sign, V(0), V(0), V(0)};
    if (simd::none(same_sign)) return r;  // the common miss path pays no division
    const V det = eu + ev + ew;
    const V tt = (eu * a.z_raw + ev * b.z_raw + ew * c.z_raw) * p.sz;
    constexpr DivisionMethod kDiv = P::division;
    const V inv_det = kDiv == DivisionMethod::exact ? V(0) : reciprocal<kDiv>(det);  // used when not exact
    const V t = kDiv == DivisionMethod::exact ? tt / det : tt * inv_det;
    // Zero-area triangles (float cross product of the edges exactly 0) have no normal: no hit.
    const Vec3<V> n = cross(v1 - v0, v2 - v0);
    const simd::mask_t<V> has_area = (n.x != V(0)) || (n.y != V(0)) || (n.z != V(0));
    r.inside = same_sign && has_area && (det != V(0)) && simd::is_finite(det) && simd::is_finite(t);
    r.t = t;
    r.u = kDiv == DivisionMethod::exact ? ev / det : ev * inv_det;
    r.v = kDiv == DivisionMethod::exact ? ew / det : ew * inv_det;
    return r;
}

// Möller-Trumbore: edges from v0, determinant of [-d, e1, e2] by scalar triple products, no epsilon
// (det == 0 rejects parallel rays). Not watertight: each triangle rounds its shared edges in its
// own frame. u, v as above (weights of v1 and v2).
template <class V, class P = DefaultAccuracy>
[[gnu::always_inline]] inline TriangleCandidate<V> mt_candidate(const RayPacket<V>& ray, const Vec3<V>& v0, const Vec3<V>& v1,
                                         const Vec3<V>& v2) noexcept {
    const Vec3<V> e1 = v1 - v0;
    const Vec3<V> e2 = v2 - v0;
    const Vec3<V> pvec = cross(ray.dir, e2);
    const V det = dot(e1, pvec);
    const Vec3<V> tvec = ray.org - v0;
    const V us = dot(tvec, pvec);
    const Vec3<V> qvec = cross(tvec, e1);
    const V vs = dot(ray.dir, qvec);
    const V inv = reciprocal<P::division>(det);
    const V u = us * inv;
    const V v = vs * inv;
    const V t = dot(e2, qvec) * inv;
    const simd::mask_t<V> inside = (det != V(0)) && simd::is_finite(inv) && (u >= V(0)) && (v >= V(0)) &&
                                   (u + v <= V(1)) && simd::is_finite(t);
    return {inside, t, u, v};
}

// The candidate of the policy's triangle method (the watertight precalc is ignored by MT).
template <class V, class P = DefaultAccuracy>
[[gnu::always_inline]] inline TriangleCandidate<V> triangle_candidate(const TrianglePrecalc<V>& p, const RayPacket<V>& ray,
                                               const Vec3<V>& v0, const Vec3<V>& v1, const Vec3<V>& v2) noexcept {
    if constexpr (P::triangle == TriangleMethod::moller_trumbore) {
        (void)p;
        return mt_candidate<V, P>(ray, v0, v1, v2);
    } else {
        return watertight_candidate<V, P>(p, ray, v0, v1, v2);
    }
}

// Closest hit with a precalc shared by many triangles (BVH leaves, brute-force loops).
template <class V, class P = DefaultAccuracy>
[[gnu::always_inline]] inline void intersect_triangle(const TrianglePrecalc<V>& p, const RayPacket<V>& ray, const Vec3<V>& v0,
                               const Vec3<V>& v1, const Vec3<V>& v2, const simd::index_t<V>& prim,
                               std::int32_t kind, HitPacket<V>& hit) noexcept {
    const TriangleCandidate<V> c = triangle_candidate<V, P>(p, ray, v0, v1, v2);
    if (simd::none(c.inside)) return;  // the common miss path skips the hit bookkeeping
    const simd::mask_t<V> accept = c.inside && (c.t >= ray.t_min) && closer_than(hit, c.t, prim, kind);
    blend_hit(hit, accept, c.t, c.u, c.v, prim, kind);
}

template <class V, class P = DefaultAccuracy>
[[gnu::always_inline]] inline void intersect_triangle(const RayPacket<V>& ray, const Vec3<V>& v0, const Vec3<V>& v1, const Vec3<V>& v2,
                               const simd::index_t<V>& prim, std::int32_t kind, HitPacket<V>& hit) noexcept {
    intersect_triangle<V, P>(triangle_precalc(ray), ray, v0, v1, v2, prim, kind, hit);
}

template <class V, class P = DefaultAccuracy>
[[gnu::always_inline]] inline simd::mask_t<V> occluded_triangle(const TrianglePrecalc<V>& p, const RayPacket<V>& ray, const Vec3<V>& v0,
                                         const Vec3<V>& v1, const Vec3<V>& v2) noexcept {
    const TriangleCandidate<V> c = triangle_candidate<V, P>(p, ray, v0, v1, v2);
    return c.inside && (c.t >= ray.t_min) && (c.t <= ray.t_max);
}

template <class V, class P = DefaultAccuracy>
[[gnu::always_inline]] inline simd::mask_t<V> occluded_triangle(const RayPacket<V>& ray, const Vec3<V>& v0, const Vec3<V>& v1,
                                         const Vec3<V>& v2) noexcept {
    return occluded_triangle<V, P>(triangle_precalc(ray), ray, v0, v1, v2);
}

// Closest hit by Möller-Trumbore (mt_candidate above).
template <class V, class P = DefaultAccuracy>
inline void intersect_triangle_mt(const RayPacket<V>& ray, const Vec3<V>& v0, const Vec3<V>& v1, const Vec3<V>& v2,
                                  const simd::index_t<V>& prim, std::int32_t kind, HitPacket<V>& hit) noexcept {
    const TriangleCandidate<V> c = mt_candidate<V, P>(ray, v0, v1, v2);
    if (simd::none(c.inside)) return;
    const simd::mask_t<V> accept = c.inside && (c.t >= ray.t_min) && closer_than(hit, c.t, prim, kind);
    blend_hit(hit, accept, c.t, c.u, c.v, prim, kind);
}

// Unit geometric normal normalize(cross(v1 - v0, v2 - v0)) (the "outside" of TriangleSoA).
template <class V>
inline Vec3<V> triangle_normal(const Vec3<V>& v0, const Vec3<V>& v1, const Vec3<V>& v2) noexcept {
    return normalize(cross(v1 - v0, v2 - v0));
}

struct TriangleKind {
    using Table = TriangleSoA;
    static constexpr const char* name = "triangle";
    static constexpr bool bounded = true;
    static constexpr unsigned accuracy_knobs = kKnobTriangle | kKnobDivision;

    // Vertex k (0, 1, 2) of triangle i, broadcast to every lane.
    template <class V>
    static Vec3<V> vertex(const Table& s, std::size_t i, int k) noexcept {
        switch (k) {
            case 0: return {column_broadcast<V>(s.v0_x, i), column_broadcast<V>(s.v0_y, i), column_broadcast<V>(s.v0_z, i)};
            case 1: return {column_broadcast<V>(s.v1_x, i), column_broadcast<V>(s.v1_y, i), column_broadcast<V>(s.v1_z, i)};
            default: return {column_broadcast<V>(s.v2_x, i), column_broadcast<V>(s.v2_y, i), column_broadcast<V>(s.v2_z, i)};
        }
    }
    template <class V, class P = DefaultAccuracy>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        intersect_triangle<V, P>(ray, vertex<V>(s, i, 0), vertex<V>(s, i, 1), vertex<V>(s, i, 2),
                           simd::index_of<V>(static_cast<std::int32_t>(i)), kind, hit);
    }
    template <class V, class P = DefaultAccuracy>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return occluded_triangle<V, P>(ray, vertex<V>(s, i, 0), vertex<V>(s, i, 1), vertex<V>(s, i, 2));
    }
    // Unit normal of each lane's triangle at barycentrics (u, v) (prim gathered; non-triangle lanes
    // hold prim 0): the geometric normal, or where the table has shading normals and the
    // triangle's are not all 0, their interpolation (1 - u - v) n0 + u n1 + v n2 (Phong
    // normal interpolation), normalised and turned to the geometric normal's side, so a shading
    // normal never contradicts which side of the surface the hit is on.
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>&, const V& u, const V& v) noexcept {
        const auto g = [&](const AlignedVector<float>& c) { return simd::gather<V>(c.data(), prim); };
        const Vec3<V> ng = triangle_normal(Vec3<V>{g(s.v0_x), g(s.v0_y), g(s.v0_z)},
                                           Vec3<V>{g(s.v1_x), g(s.v1_y), g(s.v1_z)},
                                           Vec3<V>{g(s.v2_x), g(s.v2_y), g(s.v2_z)});
        if (!s.has_shading_normals()) return ng;
        const V w0 = V(1) - u - v;
        const Vec3<V> n = Vec3<V>{g(s.n0_x), g(s.n0_y), g(s.n0_z)} * w0 + Vec3<V>{g(s.n1_x), g(s.n1_y), g(s.n1_z)} * u +
                          Vec3<V>{g(s.n2_x), g(s.n2_y), g(s.n2_z)} * v;
        const V len2 = dot(n, n);
        // Lanes of flat triangles (zero normals) and any interpolation that cancels keep ng.
        const simd::mask_t<V> smooth = (len2 > V(1e-12f)) && simd::is_finite(len2);
        const Vec3<V> ns = n * (V(1) / simd::sqrt(simd::select(smooth, len2, V(1))));
        const Vec3<V> oriented = select(dot(ns, ng) < V(0), -ns, ns);
        return select(smooth, oriented, ng);
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept {
        Bounds3f b;
        b.extend(Vec3<float>{s.v0_x[i], s.v0_y[i], s.v0_z[i]});
        b.extend(Vec3<float>{s.v1_x[i], s.v1_y[i], s.v1_z[i]});
        b.extend(Vec3<float>{s.v2_x[i], s.v2_y[i], s.v2_z[i]});
        return b;
    }
};

}  // namespace lanecast
