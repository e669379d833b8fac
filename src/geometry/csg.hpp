// SPDX-License-Identifier: Apache-2.0
// src/geometry/csg.hpp — constructive solid geometry: union, intersection and difference of
// quadric solids and boxes, as one kernel over the lane type V, and the compile-time construction.
//
// A CSG object is a Boolean expression over leaf solids (CsgSoA): general quadrics {Q <= 0} (a
// sphere or any named quadric, or a half-space), boxes (any affine image of a cube), solid tori
// and capped cylinders and cones (capped.hpp's convex frustum in its own frame). The kernel is the classic ray-classification method (S. D. Roth, "Ray casting for
// modeling solids", CGIP 18, 1982) in its event form, written for packets: along the ray every
// leaf has at most two boundary crossings (a quadric's roots of a t^2 + 2 b t + c, quadric.hpp's
// stable citardauq form, the linear root where a == 0; a box's slab entry and exit; a capped
// cylinder's or cone's entry and exit, capped.hpp's span) or four (a
// torus: torus.hpp's bound, origin move and isolating solver, all roots); the kernel knows
// each leaf's inside state just after the segment start, steps through the crossings in
// increasing t (the smallest remaining crossing over all leaves, every leaf crossing at exactly
// that t flipped together), and evaluates the expression (a postfix program over per-leaf inside
// masks) after each step. The first step at which the expression's value changes is the hit: the
// surface of the composite, entered or left (a ray starting inside, such as a refraction ray,
// finds the exit). Internal boundaries — one operand's surface inside another of a union, a
// subtracted solid's surface outside the first operand — never change the value and are never
// hits, so a union is also POV-Ray's "merge". The segment is first cut to the object's bounds
// (a slab test on the stored box): crossings outside it cannot be hits, and the leaf states are
// computed where the cut segment starts, so they are skipped (an infinite cylinder's far
// crossings, say). Lane invariants: every lane runs the same number of steps (2 per leaf, 4 in
// objects with a torus, or fewer when no lane has a crossing left); a lane stops changing once it
// has its hit or no crossing is left; NaN or Inf in the ray gives no crossing and no hit. A
// double root (t0 == t1, a tangent ray) touches a quadric at one point: it is no crossing.
//
// The hit records the global leaf index (exact as a float) in u and the normal's sign in v: the
// composite's outward normal is the leaf's outward normal where the leaf changed the same way as
// the composite (both entered or both left), and its negation where they changed oppositely
// (leaving a subtracted solid enters the difference). A box leaf's normal is its face's, the face
// of the largest |u_a| at the hit; a capped leaf's is its wall's or cap's, whichever the hit
// point lies nearer to in the leaf's frame. Cost: O(leaves^2) per ray (2 steps per leaf, each visiting
// every leaf and the program); objects are limited to kMaxCsgLeaves leaves. Boxes are one leaf,
// not six half-spaces, for that reason: the six would bring twelve crossings into every step.
#pragma once

#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "src/geometry/capped.hpp"
#include "src/geometry/quadric.hpp"
#include "src/geometry/torus.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lanecast {

inline constexpr int kMaxCsgLeaves = 32;

// The value of object `prog` (postfix, see CsgSoA) for per-leaf inside masks.
template <class V>
inline simd::mask_t<V> csg_evaluate(const std::int32_t* prog, std::int32_t n, const simd::mask_t<V>* inside) noexcept {
    simd::mask_t<V> stack[kMaxCsgLeaves];
    stack[0] = simd::mask_of<V>(false);  // an empty program (never built) reads as outside
    int top = 0;
    for (std::int32_t k = 0; k < n; ++k) {
        const std::int32_t op = prog[k];
        if (op >= 0) {
            stack[top++] = inside[op];
            continue;
        }
        const simd::mask_t<V> b = stack[--top];
        const simd::mask_t<V> a = stack[top - 1];
        stack[top - 1] = op == kCsgUnion ? (a || b) : op == kCsgIntersection ? (a && b) : (a && simd::mask_not(b));
    }
    return stack[0];
}

template <class V>
struct CsgHit {
    simd::mask_t<V> found;
    V t, leaf, sign;  // leaf: global leaf index (a float); sign: +1 or -1 on the leaf's outward normal
};

// Where the segment [t_lo, t_hi] of the ray meets the box lo..hi (padded bounds; lanes that miss
// get t_lo > t_hi). Division by a zero component gives +-Inf, which the min/max handle.
template <class V>
inline void csg_clip_to_bounds(const CsgSoA& s, std::size_t i, const RayPacket<V>& ray, V& t_lo, V& t_hi) noexcept {
    const auto slab = [&](const V& o, const V& d, float lo, float hi) {
        const V inv = V(1.0f) / d;
        const V ta = (V(lo) - o) * inv, tb = (V(hi) - o) * inv;
        t_lo = simd::max(t_lo, simd::min(ta, tb));
        t_hi = simd::min(t_hi, simd::max(ta, tb));
    };
    slab(ray.org.x, ray.dir.x, s.bound_lo_x[i], s.bound_hi_x[i]);
    slab(ray.org.y, ray.dir.y, s.bound_lo_y[i], s.bound_hi_y[i]);
    slab(ray.org.z, ray.dir.z, s.bound_lo_z[i], s.bound_hi_z[i]);
}

// A leaf's frame rows R (boxes and tori) broadcast, and the torus frame of a torus leaf.
template <class V>
inline TorusFrame<V> csg_leaf_frame(const CsgSoA& s, std::size_t leaf) noexcept {
    return {QuadricKind::center<V>(s.leaves, leaf),
            {column_broadcast<V>(s.frame_r0x, leaf), column_broadcast<V>(s.frame_r0y, leaf), column_broadcast<V>(s.frame_r0z, leaf)},
            {column_broadcast<V>(s.frame_r1x, leaf), column_broadcast<V>(s.frame_r1y, leaf), column_broadcast<V>(s.frame_r1z, leaf)},
            {column_broadcast<V>(s.frame_r2x, leaf), column_broadcast<V>(s.frame_r2y, leaf), column_broadcast<V>(s.frame_r2z, leaf)},
            column_broadcast<V>(s.torus_rho, leaf), column_broadcast<V>(s.torus_y_scale, leaf)};
}

// Crossings: the most any leaf of the object has (2, or 4 with a torus leaf); the arrays and the
// step count follow it, so objects without a torus pay nothing for tori.
template <int Crossings, class V>
inline CsgHit<V> csg_first_crossing_n(const CsgSoA& s, std::size_t i, const RayPacket<V>& ray, const V& t_max) noexcept {
    using M = simd::mask_t<V>;
    const V inf = V(std::numeric_limits<float>::infinity());
    V tl = ray.t_min, t_end = t_max;
    csg_clip_to_bounds(s, i, ray, tl, t_end);
    M active = tl <= t_end;  // NaN: false
    CsgHit<V> h{simd::mask_of<V>(false), inf, V(0.0f), V(1.0f)};
    if (simd::none(active)) return h;
    tl = simd::select(active, tl, ray.t_min);
    const std::int32_t base = s.leaf_begin[i], n = s.leaf_count[i];
    const std::int32_t* prog = s.program.data() + s.program_begin[i];
    const std::int32_t prog_n = s.program_count[i];
    V cross[Crossings][kMaxCsgLeaves];  // each leaf's crossings after tl, increasing (inf: none)
    M inside[kMaxCsgLeaves];            // each leaf's state just after the current t
    for (std::int32_t k = 0; k < n; ++k) {
        const std::size_t leaf = static_cast<std::size_t>(base + k);
        const Vec3<V> f = ray.org - QuadricKind::center<V>(s.leaves, leaf);
        V x[Crossings];
        for (int j = 0; j < Crossings; ++j) x[j] = inf;
        const std::int32_t leaf_solid = s.leaf_solid[leaf];  // uniform: the same leaf in every lane
        if (leaf_solid == kCsgBox) {
            const TorusFrame<V> fr = csg_leaf_frame<V>(s, leaf);
            V lo = simd::neg(inf), hi = inf;
            for (const Vec3<V>* r : {&fr.l0, &fr.l1, &fr.l2}) {
                const V o = simd::fma(r->x, f.x, simd::fma(r->y, f.y, r->z * f.z));
                const V d = simd::fma(r->x, ray.dir.x, simd::fma(r->y, ray.dir.y, r->z * ray.dir.z));
                const V inv = V(1.0f) / d;
                const V ta = (V(-1.0f) - o) * inv, tb = (V(1.0f) - o) * inv;
                lo = simd::max(lo, simd::min(ta, tb));
                hi = simd::min(hi, simd::max(ta, tb));
            }
            const M box = lo < hi;  // an empty or NaN span: no crossing
            inside[k] = box && (lo <= tl) && (tl < hi);
            x[0] = simd::select(box, lo, inf);
            x[1] = simd::select(box, hi, inf);
        } else if (leaf_solid == kCsgCapped) {
            // capped.hpp's span: the convex frustum's entry and exit (a cylinder is slope 0).
            const TorusFrame<V> tf = csg_leaf_frame<V>(s, leaf);
            const CappedSpan<V> sp =
                capped_span<true>(ObjectFrame<V>{tf.center, tf.l0, tf.l1, tf.l2}, column_broadcast<V>(s.capped_slope, leaf), ray);
            const V lo = sp.shift + sp.lo, hi = sp.shift + sp.hi;
            const M span = sp.valid && simd::is_finite(lo) && simd::is_finite(hi) && (lo < hi);
            inside[k] = span && (lo <= tl) && (tl < hi);
            x[0] = simd::select(span, lo, inf);
            x[1] = simd::select(span, hi, inf);
        } else if (leaf_solid == kCsgTorus) {
            if constexpr (Crossings == 4) {
                // The torus kernel's bound, origin move and isolating solver (torus.hpp) on the cut
                // segment: up to four roots, and the state at tl from the distance-like g there.
                RayPacket<V> seg = ray;
                seg.t_min = tl;
                const TorusSetup<V> u = torus_setup<true>(seg, csg_leaf_frame<V>(s, leaf), t_end);
                inside[k] = simd::mask_of<V>(false);
                if (simd::any(u.live)) {
                    const auto g = [&](const V& sv, V& step) { return torus_g(u.P, u.D, u.rho2, sv, step); };
                    const FirstRoots<V, 4> r = first_roots_isolated<4>(u.f, u.s_min, u.s_end, g);
                    V step;
                    inside[k] = u.live && (u.lo <= tl) && simd::mask_not(g(u.s_min, step) > V(0.0f));
                    for (int j = 0; j < 4; ++j) x[j] = simd::select(u.live && r.found[j], u.shift + r.x[j] * u.inv_len, inf);
                }
            } else {
                inside[k] = simd::mask_of<V>(false);  // not reached: make_csg gives such objects 4 crossings
            }
        } else {
            const RayQuadratic<V> e = quadric_ray_quadratic(quadric_coeffs_at<V>(s.leaves, leaf), f, ray.dir);
            // The quadric kernel's stable roots: tc = c / q, tq = q / a (not finite where a == 0,
            // the linear case, where tc is -c / (2 b)).
            const RootCandidates<V> roots = quadratic_candidates_stable(e);
            const V tc = roots.t0, tq = roots.t1;
            const M quadratic = roots.ok0 && roots.ok1 && (tc != tq) && (e.a != V(0.0f));
            const M linear = (e.a == V(0.0f)) && (e.b != V(0.0f)) && roots.ok0;
            const V lo = simd::min(tc, tq), hi = simd::max(tc, tq);
            // Inside just after tl: between the roots (a > 0) or outside them (a < 0); on the
            // negative side of the linear root; Q's constant sign without a crossing.
            const M a_pos = e.a > V(0.0f), b_pos = e.b > V(0.0f), a_zero = e.a == V(0.0f);
            const M in_quadratic = (a_pos && (lo <= tl) && (tl < hi)) || (simd::mask_not(a_pos) && ((tl < lo) || (tl >= hi)));
            const M in_linear = (b_pos && (tl < tc)) || (simd::mask_not(b_pos) && (tl >= tc));
            const M no_crossing_inside = (a_zero && (e.b == V(0.0f)) && (e.c <= V(0.0f))) || (e.a < V(0.0f));
            inside[k] = (quadratic && in_quadratic) || (linear && in_linear) || (simd::mask_not(quadratic) && simd::mask_not(linear) && no_crossing_inside);
            x[0] = simd::select(quadratic, lo, simd::select(linear, tc, inf));
            x[1] = simd::select(quadratic, hi, inf);
        }
        for (int j = 0; j < Crossings; ++j) cross[j][k] = simd::select(x[j] > tl, x[j], inf);
    }
    M state = csg_evaluate<V>(prog, prog_n, inside);
    V t_cur = tl;
    for (std::int32_t step = 0; step < Crossings * n; ++step) {
        V t_next = inf;
        for (std::int32_t k = 0; k < n; ++k)
            for (int j = 0; j < Crossings; ++j) t_next = simd::min(t_next, simd::select(cross[j][k] > t_cur, cross[j][k], inf));
        const M go = active && (t_next <= t_end) && simd::is_finite(t_next);
        if (simd::none(go)) break;
        V leaf = V(0.0f);
        M leaf_in = simd::mask_of<V>(false);
        for (std::int32_t k = n - 1; k >= 0; --k) {
            M at = cross[0][k] == t_next;
            for (int j = 1; j < Crossings; ++j) at = at || (cross[j][k] == t_next);
            const M flip = go && at;
            inside[k] = (inside[k] && simd::mask_not(flip)) || (simd::mask_not(inside[k]) && flip);
            leaf = simd::select(flip, V(static_cast<float>(base + k)), leaf);  // the lowest flipped leaf
            leaf_in = (flip && inside[k]) || (simd::mask_not(flip) && leaf_in);
        }
        const M value = csg_evaluate<V>(prog, prog_n, inside);
        const M changed = go && ((value && simd::mask_not(state)) || (simd::mask_not(value) && state));
        h.found = h.found || changed;
        h.t = simd::select(changed, t_next, h.t);
        h.leaf = simd::select(changed, leaf, h.leaf);
        // Same direction (both entered or both left): the leaf's outward normal; else its negation.
        const M same = (leaf_in && value) || (simd::mask_not(leaf_in) && simd::mask_not(value));
        h.sign = simd::select(changed, simd::select(same, V(1.0f), V(-1.0f)), h.sign);
        state = value;
        active = go && simd::mask_not(changed);
        t_cur = simd::select(go, t_next, t_cur);
    }
    return h;
}

template <class V>
inline CsgHit<V> csg_first_crossing(const CsgSoA& s, std::size_t i, const RayPacket<V>& ray, const V& t_max) noexcept {
    return s.crossings[i] == 4 ? csg_first_crossing_n<4>(s, i, ray, t_max) : csg_first_crossing_n<2>(s, i, ray, t_max);
}

template <class V>
inline void intersect_csg(const CsgSoA& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
    const CsgHit<V> h = csg_first_crossing(s, i, ray, hit.t);
    const simd::index_t<V> prim = simd::index_of<V>(static_cast<std::int32_t>(i));
    const simd::mask_t<V> accept = h.found && closer_than(hit, h.t, prim, kind);
    blend_hit_if_any(hit, accept, h.t, h.leaf, h.sign, prim, kind);
}

struct CsgKind {
    using Table = CsgSoA;
    static constexpr const char* name = "csg";
    static constexpr bool bounded = true;
    static constexpr unsigned accuracy_knobs = 0;  // the stable quadric roots only
    // Two packets in lockstep at BVH leaves (src/accel/leaf_kernels.hpp): faster than one for the
    // CSG kernels (docs/performance.md, Kernels).
    static constexpr bool lockstep_pairs = true;

    template <class V, class P = DefaultAccuracy>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        intersect_csg(s, i, kind, ray, hit);
    }
    template <class V, class P = DefaultAccuracy>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return csg_first_crossing(s, i, ray, ray.t_max).found;
    }
    // u: the global leaf index; v: the sign on its outward normal (csg_first_crossing).
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>&, const Vec3<V>& p, const V& u, const V& v) noexcept {
        const simd::index_t<V> leaf = simd::index_from_float(u);
        const auto g = [&](const AlignedVector<float>& c) { return simd::gather<V>(c.data(), leaf); };
        const TorusFrame<V> fr{quadric_center_gather<V>(s.leaves, leaf),
                               {g(s.frame_r0x), g(s.frame_r0y), g(s.frame_r0z)},
                               {g(s.frame_r1x), g(s.frame_r1y), g(s.frame_r1z)},
                               {g(s.frame_r2x), g(s.frame_r2y), g(s.frame_r2z)},
                               g(s.torus_rho), g(s.torus_y_scale)};
        const Vec3<V> f = p - fr.center;
        const Vec3<V> n_quadric = quadric_normal(quadric_coeffs_gather<V>(s.leaves, leaf), f);
        // Box: the row of the largest |u_a| (the face the point is on), with u_a's sign.
        const V u0 = dot(fr.l0, f), u1 = dot(fr.l1, f), u2 = dot(fr.l2, f);
        const V a0 = simd::abs(u0), a1 = simd::abs(u1), a2 = simd::abs(u2);
        const simd::mask_t<V> pick0 = (a0 >= a1) && (a0 >= a2), pick1 = simd::mask_not(pick0) && (a1 >= a2);
        const Vec3<V> row = select(pick0, fr.l0, select(pick1, fr.l1, fr.l2));
        const V along = simd::select(pick0, u0, simd::select(pick1, u1, u2));
        const Vec3<V> n_box = normalize(row * simd::copysign(V(1.0f), along));
        const Vec3<V> n_torus = torus_normal(fr, p);
        // Capped cylinder or cone: the part the point is nearest to in the canonical frame (u0, u1,
        // u2) = (x, y, z), wall or cap, as capped.hpp's hit record would mark it.
        const V slope = g(s.capped_slope);
        const V wall_gap = simd::abs(simd::sqrt(simd::fma(u0, u0, u2 * u2)) - simd::fma(slope, u1, V(1.0f)));
        const simd::mask_t<V> top = u1 > V(0.5f);
        const V cap_gap = simd::select(top, simd::abs(u1 - V(1.0f)), simd::abs(u1));
        const simd::mask_t<V> on_cap = cap_gap < wall_gap;
        const Vec3<V> n_capped =
            capped_normal<true>(ObjectFrame<V>{fr.center, fr.l0, fr.l1, fr.l2}, slope, simd::select(on_cap, V(0.0f), u0),
                                simd::select(on_cap, simd::select(top, V(4.0f), V(-4.0f)), u2));
        const simd::index_t<V> solid = simd::gather_index<V>(s.leaf_solid.data(), leaf);
        const simd::mask_t<V> box = simd::to_float_mask(solid == simd::index_of<V>(kCsgBox));
        const simd::mask_t<V> torus = simd::to_float_mask(solid == simd::index_of<V>(kCsgTorus));
        const simd::mask_t<V> capped = simd::to_float_mask(solid == simd::index_of<V>(kCsgCapped));
        return select(box, n_box, select(torus, n_torus, select(capped, n_capped, n_quadric))) * v;
    }
    // The material of the leaf whose surface was hit (u: its global index; 0 in lanes of other
    // kinds, surface.hpp), not the object's: each child shows its own.
    template <class V>
    static simd::index_t<V> material(const Table& s, const simd::index_t<V>&, const V& u, const V&) noexcept {
        return simd::gather_index<V>(s.leaf_material.data(), simd::index_from_float(u));
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept { return stored_bounds(s, i); }
};

// ---- construction (double, scene compile time) -------------------------------------------------

// The bounds the kernel cuts the ray to, grown by 2^-16 of their largest extent or coordinate
// on every side. The leaves' states are taken where the cut segment starts, so the cut must
// start strictly before any surface: a box leaf's faces lie on its own bounds, and the slab test
// of the bounds and the leaf's crossing round differently, so an unpadded cut can start an ulp
// past the entry face and the ray meets the exit face instead.
inline Bounds3f clip_margin(const Bounds3f& b) noexcept {
    const float scale = std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z, std::abs(b.lo.x), std::abs(b.lo.y),
                                  std::abs(b.lo.z), std::abs(b.hi.x), std::abs(b.hi.y), std::abs(b.hi.z)});
    const float m = scale * 0x1p-16f;
    if (!(m < std::numeric_limits<float>::infinity())) return b;  // unbounded (or empty) stays so
    return {{b.lo.x - m, b.lo.y - m, b.lo.z - m}, {b.hi.x + m, b.hi.y + m, b.hi.z + m}};
}

// World-space axis-aligned bounds in double; nullopt: unbounded.
using CsgBounds = std::optional<std::pair<Vec3<double>, Vec3<double>>>;

// One leaf solid: a quadric {Q <= 0}, a box (u = rows (w - center) in [-1, 1]^3) or a torus.
struct CsgLeaf {
    std::int32_t solid = kCsgQuadric;
    QuadricPrimitive quadric;                 // kCsgQuadric
    Vec3<double> center{0, 0, 0};             // kCsgBox
    std::array<double, 9> rows{};             // kCsgBox: row-major 3 x 3
    TorusPrimitive torus;                     // kCsgTorus
    CappedPrimitive capped;                   // kCsgCapped
    std::int32_t material = -1;               // its surface's material; -1: the object's
};

// An infinite cylinder leaf's axis (a unit direction through a point) and a radius no point of
// the solid lies farther from it: two such leaves whose axes cross bound their intersection.
struct CsgAxis {
    Vec3<double> point, direction;
    double radius;
};

// A node of the expression: a leaf or an operation over children (n-ary: union and intersection
// of all, difference = the first minus all the others).
struct CsgNode {
    enum class Op { leaf, union_, intersection, difference };
    Op op = Op::leaf;
    CsgLeaf leaf;            // Op::leaf
    CsgBounds leaf_bounds;   // Op::leaf: the solid's bounds (ellipsoids, boxes, tori), nullopt if unbounded
    std::optional<CsgAxis> leaf_axis;  // Op::leaf: a quadric cylinder's axis
    std::vector<CsgNode> children;
};

struct CsgPrimitive {
    std::vector<CsgLeaf> leaves;
    std::vector<std::int32_t> program;
    Bounds3f bounds;
};

// Leaf builders. A solid quadric {Q <= 0}: one of the named shapes (radii) or the raw form, placed
// by object_to_world. Throws std::invalid_argument on bad radii or a singular transform.
inline CsgNode csg_quadric(QuadricShape shape, const Vec3<double>& radii, const QuadricForm& raw,
                           const Affine3& object_to_world) {
    CsgNode n;
    n.leaf.quadric = make_quadric(shape, radii, raw, object_to_world);
    if (n.leaf.quadric.closed) {
        const Bounds3f& b = n.leaf.quadric.bounds;
        n.leaf_bounds = std::make_pair(Vec3<double>{b.lo.x, b.lo.y, b.lo.z}, Vec3<double>{b.hi.x, b.hi.y, b.hi.z});
    }
    if (shape == QuadricShape::cylinder) {
        // The object's y axis placed; a cross-section's point (a cos f, 0, c sin f) maps to
        // cos f u + sin f w from it (u = M (a, 0, 0), w = M (0, 0, c)), at most sqrt of the largest
        // eigenvalue of the Gram matrix of u and w away.
        const Vec3<double> up = object_to_world.vector({0, 1, 0});
        const Vec3<double> u = object_to_world.vector({radii.x, 0, 0}), w = object_to_world.vector({0, 0, radii.z});
        const double uu = dot(u, u), ww = dot(w, w), uw = dot(u, w);
        const double largest = 0.5 * (uu + ww + std::sqrt((uu - ww) * (uu - ww) + 4 * uw * uw));
        n.leaf_axis = CsgAxis{object_to_world.translation(), up * (1.0 / length(up)), std::sqrt(largest) * (1 + 1e-9)};
    }
    return n;
}

// The box of the points within a.radius of axis a and within b.radius of axis b: for axes at an
// angle theta, the points of a's axis within a.radius + b.radius of b's lie within
// (a.radius + b.radius) / sin theta of its point nearest b's axis, so the box is that segment's,
// grown by a.radius. nullopt for (nearly) parallel axes, whose intersection may be unbounded.
inline CsgBounds csg_crossed_axes_bounds(const CsgAxis& a, const CsgAxis& b) noexcept {
    const Vec3<double> w = a.point - b.point;
    const double cos_ab = dot(a.direction, b.direction), sin2 = 1 - cos_ab * cos_ab;
    if (!(sin2 > 1e-12)) return std::nullopt;
    const double s_near = (cos_ab * dot(b.direction, w) - dot(a.direction, w)) / sin2;
    const double reach = (a.radius + b.radius) / std::sqrt(sin2);
    const Vec3<double> p0 = a.point + a.direction * (s_near - reach), p1 = a.point + a.direction * (s_near + reach);
    const double g = a.radius * (1 + 1e-9);
    return std::make_pair(Vec3<double>{std::min(p0.x, p1.x) - g, std::min(p0.y, p1.y) - g, std::min(p0.z, p1.z) - g},
                          Vec3<double>{std::max(p0.x, p1.x) + g, std::max(p0.y, p1.y) + g, std::max(p0.z, p1.z) + g});
}
// The half-space behind a plane {p : normal . (p - point) <= 0} (normal != 0).
inline CsgNode csg_half_space(const Vec3<double>& point, const Vec3<double>& normal, const Affine3& object_to_world) {
    const QuadricForm f{0, 0, 0, 0, 0, 0, normal.x, normal.y, normal.z, -dot(normal, point)};
    return csg_quadric(QuadricShape::raw, {1, 1, 1}, f, object_to_world);
}
// The box lo <= p <= hi (lo < hi) placed by object_to_world, bounded by its transformed corners.
inline CsgNode csg_box(const Vec3<double>& lo, const Vec3<double>& hi, const Affine3& object_to_world) {
    if (!object_to_world.invertible()) throw std::invalid_argument("transform is singular or not finite");
    if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) throw std::invalid_argument("a box needs min < max on every axis");
    CsgNode n;
    n.leaf.solid = kCsgBox;
    const Vec3<double> mid = (lo + hi) * 0.5, half = (hi - lo) * 0.5;
    n.leaf.center = object_to_world.point(mid);
    const Affine3 inv = object_to_world.inverse();
    const double halves[3] = {half.x, half.y, half.z};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const double v = inv.m[r][c] / halves[r];
            if (!(std::fabs(v) < 1e30)) throw std::invalid_argument("the box is too thin for float precision");
            n.leaf.rows[static_cast<std::size_t>(3 * r + c)] = v;
        }
    Vec3<double> blo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity()};
    Vec3<double> bhi = blo * -1.0;
    for (int c = 0; c < 8; ++c) {
        const Vec3<double> w = object_to_world.point({(c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z});
        blo = {std::min(blo.x, w.x), std::min(blo.y, w.y), std::min(blo.z, w.z)};
        bhi = {std::max(bhi.x, w.x), std::max(bhi.y, w.y), std::max(bhi.z, w.z)};
    }
    n.leaf_bounds = std::make_pair(blo, bhi);
    return n;
}

// The solid torus of major radius R and minor radius r about the object's y axis (make_torus).
inline CsgNode csg_torus(double major, double minor, const Affine3& object_to_world) {
    CsgNode n;
    n.leaf.solid = kCsgTorus;
    n.leaf.torus = make_torus(major, minor, object_to_world);
    const Bounds3f& b = n.leaf.torus.bounds;
    n.leaf_bounds = std::make_pair(Vec3<double>{b.lo.x, b.lo.y, b.lo.z}, Vec3<double>{b.hi.x, b.hi.y, b.hi.z});
    return n;
}

// A closed capped cylinder or cone (make_capped) as a solid.
inline CsgNode csg_capped(const CappedPrimitive& p) {
    CsgNode n;
    n.leaf.solid = kCsgCapped;
    n.leaf.capped = p;
    const Bounds3f& b = p.bounds;
    n.leaf_bounds = std::make_pair(Vec3<double>{b.lo.x, b.lo.y, b.lo.z}, Vec3<double>{b.hi.x, b.hi.y, b.hi.z});
    return n;
}

namespace detail {
inline CsgBounds csg_emit(const CsgNode& node, CsgPrimitive& out) {
    if (node.op == CsgNode::Op::leaf) {
        if (out.leaves.size() >= std::size_t{kMaxCsgLeaves})
            throw std::invalid_argument("a csg object may have at most " + std::to_string(kMaxCsgLeaves) +
                                        " leaf solids");
        out.program.push_back(static_cast<std::int32_t>(out.leaves.size()));
        out.leaves.push_back(node.leaf);
        return node.leaf_bounds;
    }
    if (node.children.empty()) throw std::invalid_argument("a csg operation needs at least one operand");
    const std::int32_t op = node.op == CsgNode::Op::union_ ? kCsgUnion
                            : node.op == CsgNode::Op::intersection ? kCsgIntersection : kCsgDifference;
    CsgBounds b;
    bool all_bounded = true, any_bounded = false;
    // An intersection of infinite cylinders whose axes cross is bounded by any crossing pair.
    std::vector<CsgBounds> crossed;
    if (node.op == CsgNode::Op::intersection)
        for (std::size_t i = 0; i < node.children.size(); ++i)
            for (std::size_t j = i + 1; j < node.children.size(); ++j)
                if (node.children[i].leaf_axis && node.children[j].leaf_axis)
                    if (CsgBounds x = csg_crossed_axes_bounds(*node.children[i].leaf_axis, *node.children[j].leaf_axis)) crossed.push_back(x);
    for (std::size_t c = 0; c < node.children.size() + crossed.size(); ++c) {
        if (c >= node.children.size()) {  // the crossing pairs' boxes, after the operands
            const CsgBounds& cb = crossed[c - node.children.size()];
            b = !any_bounded ? cb : std::make_pair(Vec3<double>{std::max(b->first.x, cb->first.x), std::max(b->first.y, cb->first.y),
                                                                std::max(b->first.z, cb->first.z)},
                                                   Vec3<double>{std::min(b->second.x, cb->second.x), std::min(b->second.y, cb->second.y),
                                                                std::min(b->second.z, cb->second.z)});
            any_bounded = true;
            continue;
        }
        const CsgBounds cb = csg_emit(node.children[c], out);
        // Difference: a - b - c = a - (b u c) as a chain of binary differences.
        if (c > 0) out.program.push_back(op);
        all_bounded = all_bounded && cb.has_value();
        if (node.op == CsgNode::Op::union_) {
            if (cb && (c == 0 || b)) {
                b = c == 0 ? cb : std::make_pair(Vec3<double>{std::min(b->first.x, cb->first.x), std::min(b->first.y, cb->first.y),
                                                              std::min(b->first.z, cb->first.z)},
                                                 Vec3<double>{std::max(b->second.x, cb->second.x), std::max(b->second.y, cb->second.y),
                                                              std::max(b->second.z, cb->second.z)});
            } else {
                b.reset();
            }
        } else if (node.op == CsgNode::Op::intersection) {
            if (cb) {
                b = !any_bounded ? cb : std::make_pair(Vec3<double>{std::max(b->first.x, cb->first.x), std::max(b->first.y, cb->first.y),
                                                                    std::max(b->first.z, cb->first.z)},
                                                       Vec3<double>{std::min(b->second.x, cb->second.x), std::min(b->second.y, cb->second.y),
                                                                    std::min(b->second.z, cb->second.z)});
                any_bounded = true;
            }
        } else if (c == 0) {
            b = cb;
        }
    }
    if (node.op == CsgNode::Op::union_ && !all_bounded) b.reset();
    return b;
}
}  // namespace detail

// The program and bounds of an expression. Throws std::invalid_argument when the solid is
// unbounded (a union with an unbounded operand, an intersection of unbounded ones, a difference
// whose first operand is unbounded), provably empty (an intersection whose operands' bounds are
// disjoint), or has more than kMaxCsgLeaves leaves.
inline CsgPrimitive make_csg(const CsgNode& root) {
    CsgPrimitive out;
    const CsgBounds b = detail::csg_emit(root, out);
    if (!b)
        throw std::invalid_argument(
            "the csg solid is unbounded: a union needs every operand bounded, an intersection at least one, a "
            "difference its first (planes and quadric cylinders, cones, paraboloids and hyperboloids are unbounded)");
    if (!(b->first.x <= b->second.x && b->first.y <= b->second.y && b->first.z <= b->second.z))
        throw std::invalid_argument("the csg intersection is empty: its operands' bounds do not overlap");
    const double pad = 1e-6 * std::max({std::abs(b->first.x), std::abs(b->first.y), std::abs(b->first.z),
                                        std::abs(b->second.x), std::abs(b->second.y), std::abs(b->second.z), 1e-30});
    const auto down = [](double v) { return std::nextafter(static_cast<float>(v), -std::numeric_limits<float>::infinity()); };
    const auto up = [](double v) { return std::nextafter(static_cast<float>(v), std::numeric_limits<float>::infinity()); };
    out.bounds.extend(Vec3<float>{down(b->first.x - pad), down(b->first.y - pad), down(b->first.z - pad)});
    out.bounds.extend(Vec3<float>{up(b->second.x + pad), up(b->second.y + pad), up(b->second.z + pad)});
    return out;
}

// Appends the objects to a CsgSoA laid out by csg_table.
inline CsgSoA csg_table(const std::vector<CsgPrimitive>& objects, const std::vector<std::int32_t>& materials) {
    CsgSoA s;
    s.resize(objects.size());
    std::size_t leaves = 0;
    for (const CsgPrimitive& o : objects) leaves += o.leaves.size();
    s.resize_leaves(leaves);
    std::size_t next = 0;
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const CsgPrimitive& o = objects[i];
        s.leaf_begin[i] = static_cast<std::int32_t>(next);
        s.leaf_count[i] = static_cast<std::int32_t>(o.leaves.size());
        s.program_begin[i] = static_cast<std::int32_t>(s.program.size());
        s.program_count[i] = static_cast<std::int32_t>(o.program.size());
        s.program.insert(s.program.end(), o.program.begin(), o.program.end());
        s.material[i] = materials[i];
        set_stored_bounds(s, i, clip_margin(o.bounds));
        s.crossings[i] = 2;
        for (const CsgLeaf& leaf : o.leaves) {
            AlignedVector<float>* rows[9] = {&s.frame_r0x, &s.frame_r0y, &s.frame_r0z, &s.frame_r1x, &s.frame_r1y,
                                             &s.frame_r1z, &s.frame_r2x, &s.frame_r2y, &s.frame_r2z};
            s.leaf_solid[next] = leaf.solid;
            s.leaf_material[next] = leaf.material >= 0 ? leaf.material : materials[i];
            if (leaf.solid == kCsgQuadric) {
                store_quadric(s.leaves, next, leaf.quadric, 0);
            } else {
                QuadricPrimitive centre_only;  // zero coefficients: only the centre is used
                centre_only.center = leaf.solid == kCsgBox ? leaf.center
                                     : leaf.solid == kCsgCapped ? leaf.capped.center : leaf.torus.center;
                store_quadric(s.leaves, next, centre_only, 0);
                for (std::size_t k = 0; k < 9; ++k)
                    (*rows[k])[next] = static_cast<float>(leaf.solid == kCsgBox      ? leaf.rows[k]
                                                          : leaf.solid == kCsgCapped ? leaf.capped.to_object.m[k / 3][k % 3]
                                                                                     : leaf.torus.to_unit.m[k / 3][k % 3]);
            }
            if (leaf.solid == kCsgCapped) s.capped_slope[next] = static_cast<float>(leaf.capped.slope);
            if (leaf.solid == kCsgTorus) {
                s.torus_rho[next] = static_cast<float>(leaf.torus.rho);
                s.torus_y_scale[next] = static_cast<float>(torus_bound_y_scale(leaf.torus.rho));
                s.crossings[i] = 4;
            }
            ++next;
        }
    }
    return s;
}

}  // namespace lanecast
