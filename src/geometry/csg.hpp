// SPDX-License-Identifier: Apache-2.0
// src/geometry/csg.hpp — constructive solid geometry: union, intersection, difference and
// complement of quadric solids, boxes, tori and capped cylinders and cones, as one kernel over the
// lane type V, and the compile-time construction.
//
// A CSG object is a Boolean expression over leaf solids (CsgSoA): general quadrics {Q <= 0} (a
// sphere or any named quadric, or a half-space), boxes (any affine image of a cube), solid tori
// and capped cylinders and cones (capped.hpp's convex frustum in its own frame). The kernel is
// the classic ray-classification method (S. D. Roth, "Ray casting for modeling solids", CGIP 18,
// 1982) in its event form, written for packets: along the ray every leaf has at most two
// boundary crossings (a quadric's roots of a t^2 + 2 b t + c, quadric.hpp's stable citardauq
// form, the linear root where a == 0; a box's slab entry and exit; a capped cylinder's or cone's
// entry and exit, capped.hpp's span) or four (a torus: torus.hpp's bound, origin move and
// isolating solver, all roots); the kernel knows each leaf's inside state just after the segment
// start, steps through the crossings in increasing t (the smallest remaining crossing over all
// leaves, every leaf crossing at exactly that t flipped together), and evaluates the expression
// (a postfix program over per-leaf inside masks) after each step. The first step at which the
// expression's value changes is the hit: the surface of the composite, entered or left (a ray
// starting inside, such as a refraction ray, finds the exit). Internal boundaries — one
// operand's surface inside another of a union, a subtracted solid's surface outside the first
// operand — never change the value and are never hits, so a union is also POV-Ray's "merge".
// The segment is first cut to the object's bounds (a slab test on the stored box): crossings
// outside it cannot be hits, and the leaf states are computed where the cut segment starts, so
// they are skipped (an infinite cylinder's far crossings, say). Lane invariants: every lane runs
// the same steps; a lane stops changing once it has its hit or no crossing is left; NaN or Inf
// in the ray gives no crossing and no hit. A double root (t0 == t1, a tangent ray) touches a
// quadric at one point: it is no crossing.
//
// The expression is a tree with a box on every node, a bounding-volume hierarchy over the leaves
// (make_csg balances every n-ary union and intersection by the median of its operands' boxes).
// Per packet, CsgPruner drops the nodes whose boxes the ray segment misses, each a constant
// there, and emits the program over the leaves left, so a packet costs O(m^2) in the m leaves it
// meets (2 steps per leaf, each visiting the m leaves and the program), not in the object's.
// More than kCsgPieceLeaves met: the segment runs in pieces (csg_first_crossing_n).
//
// The hit records the global leaf index (exact as a float) in u and the normal's sign in v: the
// composite's outward normal is the leaf's outward normal where the leaf changed the same way as
// the composite (both entered or both left), and its negation where they changed oppositely
// (leaving a subtracted solid enters the difference). A box leaf's normal is its face's, the face
// of the largest |u_a| at the hit; a capped leaf's is its wall's or cap's, whichever the hit
// point lies nearer to in the leaf's frame. Boxes are one leaf, not six half-spaces: the six would
// bring twelve crossings into every step.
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
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lanecast {

// Per object: its leaves. Per piece of a ray segment: the leaves the kernel keeps state for.
// The expression tree's depth (nodes on its longest path) after make_csg's balancing.
inline constexpr int kMaxCsgLeaves = 16384;
inline constexpr int kCsgPieceLeaves = 64;
inline constexpr int kCsgMaxDepth = 48;
// Objects of at most this many leaves skip the walk and run their whole program.
inline constexpr int kCsgWalkFrom = 8;
// A piece's program (postfix): a value k >= 0 pushes "inside slot k"; kCsgComplement negates the
// top; the others pop two and push the result.
inline constexpr std::int32_t kCsgUnion = -1, kCsgIntersection = -2, kCsgDifference = -3, kCsgComplement = -4;

// The value of program `prog` for per-slot inside masks. The stack never holds more than the
// tree's depth plus one values.
template <class V>
inline simd::mask_t<V> csg_evaluate(const std::int32_t* prog, std::int32_t n, const simd::mask_t<V>* inside) noexcept {
    simd::mask_t<V> stack[kCsgMaxDepth + 2];
    stack[0] = simd::mask_of<V>(false);  // an empty program (never run) reads as outside
    int top = 0;
    for (std::int32_t k = 0; k < n; ++k) {
        const std::int32_t op = prog[k];
        if (op >= 0) {
            stack[top++] = inside[op];
            continue;
        }
        if (op == kCsgComplement) {
            stack[top - 1] = simd::mask_not(stack[top - 1]);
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

// Where the segment [t_lo, t_hi] of the ray meets the box lo..hi (lanes that miss get
// t_lo > t_hi). inv: 1 / the direction; a zero component gives +-Inf, which the min/max handle.
template <class V>
inline void csg_clip_to_box(const Vec3<V>& org, const Vec3<V>& inv, const float* lo, const float* hi, V& t_lo, V& t_hi) noexcept {
    const auto slab = [&](const V& o, const V& d_inv, float l, float h) {
        const V ta = (V(l) - o) * d_inv, tb = (V(h) - o) * d_inv;
        t_lo = simd::max(t_lo, simd::min(ta, tb));
        t_hi = simd::min(t_hi, simd::max(ta, tb));
    };
    slab(org.x, inv.x, lo[0], hi[0]);
    slab(org.y, inv.y, lo[1], hi[1]);
    slab(org.z, inv.z, lo[2], hi[2]);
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

// One leaf's inside intervals along the ray as its solver finds them: [lo[j], hi[j]) for j < 2
// (empty: inf, inf; only tori and indefinite quadrics, cones and hyperboloids, have two). A
// torus's come from its roots on [tl, t_end] and its state at tl.
template <int Crossings, class V>
inline void csg_leaf_solver_intervals(const CsgSoA& s, std::size_t leaf, const RayPacket<V>& ray, const V& tl, const V& t_end,
                                      V (&lo)[2], V (&hi)[2]) noexcept {
    using M = simd::mask_t<V>;
    const V inf = V(std::numeric_limits<float>::infinity()), minus_inf = simd::neg(inf);
    lo[0] = hi[0] = lo[1] = hi[1] = inf;
    const Vec3<V> f = ray.org - QuadricKind::center<V>(s.leaves, leaf);
    const std::int32_t leaf_solid = s.leaf_solid[leaf];  // uniform: the same leaf in every lane
    if (leaf_solid == kCsgBox) {
        const TorusFrame<V> fr = csg_leaf_frame<V>(s, leaf);
        V enter = minus_inf, exit = inf;
        for (const Vec3<V>* r : {&fr.l0, &fr.l1, &fr.l2}) {
            const V o = simd::fma(r->x, f.x, simd::fma(r->y, f.y, r->z * f.z));
            const V d = simd::fma(r->x, ray.dir.x, simd::fma(r->y, ray.dir.y, r->z * ray.dir.z));
            const V inv = V(1.0f) / d;
            const V ta = (V(-1.0f) - o) * inv, tb = (V(1.0f) - o) * inv;
            enter = simd::max(enter, simd::min(ta, tb));
            exit = simd::min(exit, simd::max(ta, tb));
        }
        const M box = enter < exit;  // an empty or NaN span: never inside
        lo[0] = simd::select(box, enter, inf);
        hi[0] = simd::select(box, exit, inf);
        return;
    }
    if (leaf_solid == kCsgCapped) {
        // capped.hpp's span: the convex frustum's entry and exit (a cylinder is slope 0).
        const TorusFrame<V> tf = csg_leaf_frame<V>(s, leaf);
        const CappedSpan<V> sp =
            capped_span<true>(ObjectFrame<V>{tf.center, tf.l0, tf.l1, tf.l2}, column_broadcast<V>(s.capped_slope, leaf), ray);
        const V enter = sp.shift + sp.lo, exit = sp.shift + sp.hi;
        const M span = sp.valid && simd::is_finite(enter) && simd::is_finite(exit) && (enter < exit);
        lo[0] = simd::select(span, enter, inf);
        hi[0] = simd::select(span, exit, inf);
        return;
    }
    if (leaf_solid == kCsgTorus) {
        if constexpr (Crossings == 4) {
            // The torus kernel's bound, origin move and isolating solver (torus.hpp) on the cut
            // segment: up to four roots, in order, and the state at tl from the distance-like g.
            RayPacket<V> seg = ray;
            seg.t_min = tl;
            const TorusSetup<V> u = torus_setup<true>(seg, csg_leaf_frame<V>(s, leaf), t_end);
            if (simd::none(u.live)) return;
            const auto g = [&](const V& sv, V& step) { return torus_g(u.P, u.D, u.rho2, sv, step); };
            const FirstRoots<V, 4> r = first_roots_isolated<4>(u.f, u.s_min, u.s_end, g);
            V step;
            V x[4];
            for (int j = 0; j < 4; ++j) x[j] = simd::select(u.live && r.found[j], u.shift + r.x[j] * u.inv_len, inf);
            const M in = u.live && (u.lo <= tl) && simd::mask_not(g(u.s_min, step) > V(0.0f));
            // From inside: [tl, x0) and [x1, x2) (a line meets a torus four times, one before tl).
            lo[0] = simd::select(in, tl, x[0]);
            hi[0] = simd::select(in, x[0], x[1]);
            lo[1] = simd::select(in, x[1], x[2]);
            hi[1] = simd::select(in, x[2], x[3]);
        }
        return;  // Crossings == 2: not reached, make_csg gives objects with a torus 4 crossings
    }
    const RayQuadratic<V> e = quadric_ray_quadratic(quadric_coeffs_at<V>(s.leaves, leaf), f, ray.dir);
    // The quadric kernel's stable roots: tc = c / q, tq = q / a (not finite where a == 0, the
    // linear case, where tc is -c / (2 b)).
    const RootCandidates<V> roots = quadratic_candidates_stable(e);
    const V tc = roots.t0, tq = roots.t1;
    const M quadratic = roots.ok0 && roots.ok1 && (tc != tq) && (e.a != V(0.0f));
    const M linear = (e.a == V(0.0f)) && (e.b != V(0.0f)) && roots.ok0;
    const V r0 = simd::min(tc, tq), r1 = simd::max(tc, tq);
    // Inside between the roots (a > 0) or outside them (a < 0); on the negative side of the
    // linear root; where Q keeps a sign <= 0 without a crossing, everywhere.
    const M a_pos = e.a > V(0.0f), b_pos = e.b > V(0.0f), a_zero = e.a == V(0.0f);
    const M everywhere = simd::mask_not(quadratic) && simd::mask_not(linear) &&
                         ((a_zero && (e.b == V(0.0f)) && (e.c <= V(0.0f))) || (e.a < V(0.0f)));
    const M outside_roots = quadratic && simd::mask_not(a_pos);
    lo[0] = simd::select(quadratic, simd::select(a_pos, r0, minus_inf),
                         simd::select(linear, simd::select(b_pos, minus_inf, tc), simd::select(everywhere, minus_inf, inf)));
    hi[0] = simd::select(quadratic, simd::select(a_pos, r1, r0), simd::select(linear && b_pos, tc, inf));
    lo[1] = simd::select(outside_roots, r1, inf);
    hi[1] = inf;
}

// A leaf's crossings as the kernel uses them: the ends of its solver's inside intervals, each met
// with the leaf's reach (its box met with every ancestor's, CsgSoA's leaf_reach_*), so along
// every lane the leaf is inside only within the part of the ray in its reach, whatever its
// solver returns beyond (a grazing ray, a direction of 1e-25). So every node is exactly its
// outside value beyond its box: pruning a node, or cutting the segment into pieces, changes no
// lane's hit, and scalar and SIMD agree bit for bit. Intervals that touch are merged (a crossing
// flips a state once); with Crossings == 2 a second interval (an indefinite quadric's, in an
// object make_csg found none in, from rounding) joins the first. Returns the state just after tl.
template <int Crossings, class V>
inline simd::mask_t<V> csg_leaf_crossings(const CsgSoA& s, std::size_t leaf, const RayPacket<V>& ray, const Vec3<V>& inv,
                                          const V& tl, const V& t_end, V (&x)[Crossings]) noexcept {
    using M = simd::mask_t<V>;
    const V inf = V(std::numeric_limits<float>::infinity());
    for (int j = 0; j < Crossings; ++j) x[j] = inf;
    if (s.leaf_reach[leaf] != 1) return simd::mask_of<V>(false);  // an empty reach: never inside
    V lo[2], hi[2];
    csg_leaf_solver_intervals<Crossings>(s, leaf, ray, tl, t_end, lo, hi);
    const float box_lo[3] = {s.leaf_reach_lo_x[leaf], s.leaf_reach_lo_y[leaf], s.leaf_reach_lo_z[leaf]};
    const float box_hi[3] = {s.leaf_reach_hi_x[leaf], s.leaf_reach_hi_y[leaf], s.leaf_reach_hi_z[leaf]};
    V enter = simd::neg(inf), exit = inf;
    csg_clip_to_box(ray.org, inv, box_lo, box_hi, enter, exit);
    M valid[2];
    for (int j = 0; j < 2; ++j) {
        lo[j] = simd::max(lo[j], enter);
        hi[j] = simd::min(hi[j], exit);
        valid[j] = lo[j] < hi[j];  // NaN: false
    }
    const M both = valid[0] && valid[1];
    if constexpr (Crossings == 2) {
        lo[0] = simd::select(valid[0], lo[0], lo[1]);
        hi[0] = simd::select(valid[1], hi[1], hi[0]);
        valid[0] = valid[0] || valid[1];
    } else {
        const M touch = both && (hi[0] >= lo[1]);
        hi[0] = simd::select(touch, simd::max(hi[0], hi[1]), hi[0]);
        valid[1] = valid[1] && simd::mask_not(touch);
    }
    M inside = simd::mask_of<V>(false);
    for (int j = 0; j < Crossings / 2; ++j) {
        x[2 * j] = simd::select(valid[j], lo[j], inf);
        x[2 * j + 1] = simd::select(valid[j], hi[j], inf);
        inside = inside || (valid[j] && (lo[j] <= tl) && (tl < hi[j]));
    }
    (void)t_end;
    return inside;
}

// The leaves one piece of the segment keeps state for (slot -> global leaf index) and the
// expression over them, every other leaf folded to its constant value there.
struct CsgPieceProgram {
    std::int32_t leaf[kCsgPieceLeaves];
    std::int32_t program[4 * kCsgPieceLeaves];  // leaves + binary operations + complements
    std::int32_t slots = 0, length = 0;
    bool overflow = false;  // more leaves met than slots: the piece must be cut shorter
};

// Prunes the expression tree to the nodes whose boxes the pieces [lo, hi] of the lanes in `lanes`
// meet: a node missed by all of them has its outside value along every piece (a bounded solid
// is not entered where its box is not), and constants fold upward (a union with an inside
// operand is inside, a difference from an outside one outside, ...). The walk visits the nodes
// met and their children only, so a packet's cost follows the leaves its rays meet.
template <class V>
struct CsgPruner {
    static constexpr int kOutside = 0, kInside = 1, kLive = 2;
    const CsgSoA& s;
    const Vec3<V>& org;
    const Vec3<V>& inv;
    const V& lo;
    const V& hi;
    const simd::mask_t<V>& lanes;
    CsgPieceProgram& out;
    bool prune = true;  // false: every node with a box is met (the whole tree's program)

    bool meets(std::size_t n) const noexcept {
        if (s.node_bounded[n] != 1) return s.node_bounded[n] == 0;  // 0: the whole space; 2: empty
        if (!prune) return true;
        const float box_lo[3] = {s.node_lo_x[n], s.node_lo_y[n], s.node_lo_z[n]};
        const float box_hi[3] = {s.node_hi_x[n], s.node_hi_y[n], s.node_hi_z[n]};
        V a = lo, b = hi;
        csg_clip_to_box(org, inv, box_lo, box_hi, a, b);
        return simd::any(lanes && (a <= b));
    }
    void push(std::int32_t v) noexcept {
        if (out.length == static_cast<std::int32_t>(std::size(out.program))) {
            out.overflow = true;
            return;
        }
        out.program[out.length++] = v;
    }
    // kOutside or kInside: the node's constant value on the pieces; kLive: its program was pushed.
    int emit(std::int32_t node) noexcept {
        const std::size_t n = static_cast<std::size_t>(node);
        if (!meets(n)) return s.node_outside[n];
        const std::int32_t op = s.node_op[n];
        if (op == kCsgNodeLeaf) {
            if (out.slots == kCsgPieceLeaves) {
                out.overflow = true;
                return kLive;
            }
            out.leaf[out.slots] = s.node_a[n];
            push(out.slots++);
            return kLive;
        }
        const auto negated = [&](int v) {
            if (v == kLive) push(kCsgComplement);
            return v == kLive ? kLive : 1 - v;
        };
        const std::int32_t mark_slots = out.slots, mark_length = out.length;
        const int a = emit(s.node_a[n]);
        if (op == kCsgNodeComplement) return negated(a);
        if (a != kLive) {  // a constant first operand
            if (op == kCsgNodeUnion) return a == kInside ? kInside : emit(s.node_b[n]);
            if (op == kCsgNodeIntersection) return a == kInside ? emit(s.node_b[n]) : kOutside;
            return a == kInside ? negated(emit(s.node_b[n])) : kOutside;
        }
        const int b = emit(s.node_b[n]);
        if (b == kLive) {
            push(op == kCsgNodeUnion ? kCsgUnion : op == kCsgNodeIntersection ? kCsgIntersection : kCsgDifference);
            return kLive;
        }
        // A constant second operand: the first alone, or a constant (its program dropped).
        const bool keeps_first = op == kCsgNodeIntersection ? b == kInside : b == kOutside;
        if (keeps_first) return kLive;
        out.slots = mark_slots;
        out.length = mark_length;
        return op == kCsgNodeUnion ? kInside : kOutside;
    }
};

// The first lane of m alone (m itself when it has none).
template <class V>
inline simd::mask_t<V> csg_first_lane(const simd::mask_t<V>& m) noexcept {
    static constexpr float kLane[32] = {0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 13, 14, 15,
                                        16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31};
    static_assert(simd::width_v<V> <= 32);
    const V lane = simd::load_unaligned<V>(kLane);
    for (std::size_t j = 0; j < simd::width_v<V>; ++j) {
        const simd::mask_t<V> one = m && (lane == V(static_cast<float>(j)));
        if (simd::any(one)) return one;
    }
    return m;
}

// Runs one piece (piece_lo, piece_hi] for the lanes of `group`: the slots' states just after
// piece_lo (their states at tl moved over the crossings up to piece_lo, each distinct crossing
// flipping once, as the event loop does), then the events in increasing t. Lanes whose
// composite changes value get their hit in h and are set in `found`.
template <int Crossings, class V>
inline void csg_run_piece(const CsgSoA& s, const std::int32_t* slot_leaf, std::int32_t n, const std::int32_t* program,
                          std::int32_t length, const RayPacket<V>& ray, const Vec3<V>& inv, const V& tl, const V& t_end,
                          const V& piece_lo, const V& piece_hi, bool starts_at_tl, const simd::mask_t<V>& group,
                          CsgHit<V>& h, simd::mask_t<V>& found) noexcept {
    using M = simd::mask_t<V>;
    const V inf = V(std::numeric_limits<float>::infinity());
    V cross[Crossings][kCsgPieceLeaves];  // each slot's crossings after the current t (inf: none)
    M inside[kCsgPieceLeaves];            // each slot's state just after the current t
    for (std::int32_t k = 0; k < n; ++k) {
        V x[Crossings];
        inside[k] = csg_leaf_crossings<Crossings>(s, static_cast<std::size_t>(slot_leaf[k]), ray, inv, tl, t_end, x);
        if (!starts_at_tl) {
            // x holds interval ends (x[2j], x[2j + 1]): the state at piece_lo is containment.
            M in = simd::mask_of<V>(false);
            for (int j = 0; j < Crossings; j += 2) in = in || ((x[j] <= piece_lo) && (piece_lo < x[j + 1]));
            inside[k] = in;
        }
        const V from = starts_at_tl ? tl : piece_lo;
        for (int j = 0; j < Crossings; ++j) cross[j][k] = simd::select(x[j] > from, x[j], inf);
    }
    M state = csg_evaluate<V>(program, length, inside);
    M active = group;
    V t_cur = piece_lo;
    for (std::int32_t step = 0; step < Crossings * n; ++step) {
        V t_next = inf;
        for (std::int32_t k = 0; k < n; ++k)
            for (int j = 0; j < Crossings; ++j) t_next = simd::min(t_next, simd::select(cross[j][k] > t_cur, cross[j][k], inf));
        const M go = active && (t_next <= piece_hi) && simd::is_finite(t_next);
        if (simd::none(go)) break;
        V leaf = V(0.0f);
        M leaf_in = simd::mask_of<V>(false);
        for (std::int32_t k = n - 1; k >= 0; --k) {
            M at = cross[0][k] == t_next;
            for (int j = 1; j < Crossings; ++j) at = at || (cross[j][k] == t_next);
            const M flip = go && at;
            inside[k] = (inside[k] && simd::mask_not(flip)) || (simd::mask_not(inside[k]) && flip);
            leaf = simd::select(flip, V(static_cast<float>(slot_leaf[k])), leaf);  // the first flipped slot's leaf
            leaf_in = (flip && inside[k]) || (simd::mask_not(flip) && leaf_in);
        }
        const M value = csg_evaluate<V>(program, length, inside);
        const M changed = go && ((value && simd::mask_not(state)) || (simd::mask_not(value) && state));
        found = found || changed;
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
}

// Crossings: the most any leaf of the object has (2, or 4 with a torus leaf); the arrays and the
// step count follow it, so objects without a torus pay nothing for tori.
//
// The segment is run in pieces, each with at most kCsgPieceLeaves leaves met: one piece, the
// whole cut segment, unless the packet meets more; then the piece is halved, and past
// kCsgPieceHalvings halvings the lanes go one at a time, each piece halved until it fits.
// make_csg refuses objects where more than kCsgPieceLeaves leaves' boxes can hold one point, so
// one lane's short enough piece always fits.
// Pieces partition the segment and every piece sees the same crossings (csg_leaf_crossings), so
// the hits are those of one pass over all leaves, bit for bit, however the segment was cut.
inline constexpr int kCsgPieceHalvings = 12;  // a packet's piece; then one lane at a time
inline constexpr int kCsgLaneHalvings = 160;   // one lane's: down to a float step of any t
inline constexpr int kCsgMaxRounds = 1 << 14;  // a bound for termination only
template <int Crossings, class V>
inline CsgHit<V> csg_first_crossing_n(const CsgSoA& s, std::size_t i, const RayPacket<V>& ray, const V& t_max) noexcept {
    using M = simd::mask_t<V>;
    const V inf = V(std::numeric_limits<float>::infinity());
    const Vec3<V> inv{V(1.0f) / ray.dir.x, V(1.0f) / ray.dir.y, V(1.0f) / ray.dir.z};
    V tl = ray.t_min, t_end = t_max;
    {
        const float lo[3] = {s.bound_lo_x[i], s.bound_lo_y[i], s.bound_lo_z[i]};
        const float hi[3] = {s.bound_hi_x[i], s.bound_hi_y[i], s.bound_hi_z[i]};
        csg_clip_to_box(ray.org, inv, lo, hi, tl, t_end);
    }
    M todo = tl <= t_end;  // NaN: false
    CsgHit<V> h{simd::mask_of<V>(false), inf, V(0.0f), V(1.0f)};
    if (simd::none(todo)) return h;
    tl = simd::select(todo, tl, ray.t_min);
    if (s.whole_slots[i] >= 0) {
        // Few leaves: the whole tree's program, stored, with no walk (pruning is exact, so the
        // hits are the pruned ones).
        M found = simd::mask_of<V>(false);
        csg_run_piece<Crossings>(s, s.whole_leaf.data() + s.whole_leaf_begin[i], s.whole_slots[i],
                                 s.whole_program.data() + s.whole_program_begin[i], s.whole_length[i], ray, inv, tl, t_end, tl,
                                 t_end, true, todo, h, found);
        return h;
    }
    const std::int32_t root = s.node_begin[i] + s.node_count[i] - 1;
    V piece_lo = tl, piece_hi = t_end;
    M group = todo;
    bool at_start = true;  // every lane's piece starts at tl
    int halvings = 0;
    for (int round = 0; round < kCsgMaxRounds && simd::any(todo); ++round) {
        CsgPieceProgram pc;
        CsgPruner<V> pruner{s, ray.org, inv, piece_lo, piece_hi, group, pc};
        const int value = pruner.emit(root);
        if (pc.overflow) {
            const M first = csg_first_lane<V>(group);
            const bool one_lane = simd::none(group && simd::mask_not(first));
            if (halvings < (one_lane ? kCsgLaneHalvings : kCsgPieceHalvings)) {
                piece_hi = simd::select(group, piece_lo + (piece_hi - piece_lo) * V(0.5f), piece_hi);
                ++halvings;
                continue;
            }
            if (!one_lane) {
                group = first;
                halvings = 0;
                continue;
            }
            // Reached only with more than kCsgPieceLeaves leaves' boxes within one float step of
            // the ray (make_csg's overlap bound): that lane ends without a hit.
            todo = todo && simd::mask_not(group);
            group = todo;
            halvings = 0;
            continue;
        }
        M found = simd::mask_of<V>(false);
        if (value == CsgPruner<V>::kLive)
            csg_run_piece<Crossings>(s, pc.leaf, pc.slots, pc.program, pc.length, ray, inv, tl, t_end, piece_lo, piece_hi, at_start,
                                     group, h, found);
        // A constant value along the piece: no boundary in it.
        const M moved = group && simd::mask_not(found);
        todo = todo && simd::mask_not(group && found) && simd::mask_not(moved && (piece_hi >= t_end));
        piece_lo = simd::select(moved, piece_hi, piece_lo);
        piece_hi = simd::select(moved, t_end, piece_hi);
        group = todo;
        halvings = 0;
        at_start = false;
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
    enum class Op { leaf, union_, intersection, difference, complement };  // complement: of its one child
    Op op = Op::leaf;
    CsgLeaf leaf;            // Op::leaf
    CsgBounds leaf_bounds;   // Op::leaf: the solid's bounds (ellipsoids, boxes, tori), nullopt if unbounded
    std::optional<CsgAxis> leaf_axis;  // Op::leaf: a quadric cylinder's axis
    std::vector<CsgNode> children;
};

// A node of an object's expression tree (CsgSoA's node columns, in double): op kCsgNodeLeaf
// (a: the leaf's index in CsgPrimitive::leaves) or an operation over nodes a (and b); its box,
// nullopt for the whole space, outside which its value is `outside`.
struct CsgTreeNode {
    std::int32_t op = kCsgNodeLeaf;
    std::int32_t a = -1, b = -1;
    CsgBounds box;
    bool outside = false;
};

struct CsgPrimitive {
    std::vector<CsgLeaf> leaves;
    std::vector<CsgTreeNode> nodes;  // children before parents, the root last
    Bounds3f bounds;                 // the root's box in float, grown (csg_float_box)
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

inline CsgBounds csg_unite(const CsgBounds& a, const CsgBounds& b) {
    if (!a || !b) return std::nullopt;
    return std::make_pair(Vec3<double>{std::min(a->first.x, b->first.x), std::min(a->first.y, b->first.y), std::min(a->first.z, b->first.z)},
                          Vec3<double>{std::max(a->second.x, b->second.x), std::max(a->second.y, b->second.y),
                                       std::max(a->second.z, b->second.z)});
}
inline CsgBounds csg_meet(const CsgBounds& a, const CsgBounds& b) {
    if (!a) return b;
    if (!b) return a;
    return std::make_pair(Vec3<double>{std::max(a->first.x, b->first.x), std::max(a->first.y, b->first.y), std::max(a->first.z, b->first.z)},
                          Vec3<double>{std::min(a->second.x, b->second.x), std::min(a->second.y, b->second.y),
                                       std::min(a->second.z, b->second.z)});
}
inline bool csg_box_empty(const CsgBounds& b) {
    return b && !(b->first.x <= b->second.x && b->first.y <= b->second.y && b->first.z <= b->second.z);
}

// A built subtree: its node, its box (nullopt: the whole space), the value outside the box, and
// its depth (nodes on its longest path).
struct CsgBuilt {
    std::int32_t node;
    CsgBounds box;
    bool outside;
    int depth;
};

// Builds CsgPrimitive::nodes from a CsgNode expression: nested operations of one kind are
// flattened, then every n-ary union or intersection becomes a balanced binary tree, its
// operands split at the median of their boxes' centres along the axis where those spread most
// (a bounding-volume hierarchy over the operands, whose boxes the kernel prunes by), and
// a - b - c becomes a - (b u c).
class CsgTreeBuilder {
public:
    explicit CsgTreeBuilder(CsgPrimitive& out) : out_(out) {}

    CsgBuilt build(const CsgNode& node) {
        switch (node.op) {
            case CsgNode::Op::leaf: return leaf(node);
            case CsgNode::Op::complement: {
                if (node.children.size() != 1) throw std::invalid_argument("a csg complement needs exactly one operand");
                const CsgNode& only = node.children.front();
                if (only.op == CsgNode::Op::complement && only.children.size() == 1) return build(only.children.front());
                return complement(build(only));
            }
            case CsgNode::Op::union_:
            case CsgNode::Op::intersection: {
                std::vector<const CsgNode*> operands;
                flatten(node, node.op, operands);
                std::vector<CsgBuilt> built;
                for (const CsgNode* c : operands) built.push_back(build(*c));
                CsgBuilt top = balanced(node.op, built);
                if (node.op == CsgNode::Op::intersection && !top.outside) {
                    // Infinite cylinders whose axes cross bound their intersection.
                    CsgBounds crossed = top.box;
                    for (std::size_t i = 0; i < operands.size(); ++i)
                        for (std::size_t j = i + 1; j < operands.size(); ++j)
                            if (operands[i]->leaf_axis && operands[j]->leaf_axis)
                                if (CsgBounds x = csg_crossed_axes_bounds(*operands[i]->leaf_axis, *operands[j]->leaf_axis))
                                    crossed = csg_meet(crossed, x);
                    top.box = crossed;
                    out_.nodes[static_cast<std::size_t>(top.node)].box = crossed;
                }
                return top;
            }
            case CsgNode::Op::difference: {
                if (node.children.empty()) throw std::invalid_argument("a csg operation needs at least one operand");
                const CsgBuilt first = build(node.children.front());
                if (node.children.size() == 1) return first;
                std::vector<const CsgNode*> operands;
                for (std::size_t c = 1; c < node.children.size(); ++c) flatten(node.children[c], CsgNode::Op::union_, operands);
                std::vector<CsgBuilt> built;
                for (const CsgNode* c : operands) built.push_back(build(*c));
                return combine(kCsgNodeDifference, first, balanced(CsgNode::Op::union_, built));
            }
        }
        throw std::invalid_argument("unknown csg operation");
    }

private:
    static void flatten(const CsgNode& node, CsgNode::Op op, std::vector<const CsgNode*>& out) {
        if (node.op != op) {
            out.push_back(&node);
            return;
        }
        if (node.children.empty()) throw std::invalid_argument("a csg operation needs at least one operand");
        for (const CsgNode& c : node.children) flatten(c, op, out);
    }

    std::int32_t add(const CsgTreeNode& n) {
        out_.nodes.push_back(n);
        return static_cast<std::int32_t>(out_.nodes.size() - 1);
    }

    CsgBuilt leaf(const CsgNode& node) {
        if (out_.leaves.size() >= std::size_t{kMaxCsgLeaves})
            throw std::invalid_argument("a csg object may have at most " + std::to_string(kMaxCsgLeaves) + " leaf solids");
        CsgTreeNode n;
        n.op = kCsgNodeLeaf;
        n.a = static_cast<std::int32_t>(out_.leaves.size());
        n.box = node.leaf_bounds;
        out_.leaves.push_back(node.leaf);
        return {add(n), n.box, false, 1};
    }

    CsgBuilt complement(const CsgBuilt& a) {
        CsgTreeNode n;
        n.op = kCsgNodeComplement;
        n.a = a.node;
        n.box = a.box;
        n.outside = !a.outside;
        return {add(n), n.box, n.outside, a.depth + 1};
    }

    // The box outside which the result is constant, and that constant (see CsgSoA).
    CsgBuilt combine(std::int32_t op, const CsgBuilt& a, const CsgBuilt& b_in) {
        CsgBuilt b = b_in;
        if (op == kCsgNodeDifference) b.outside = !b.outside;  // a - b = a n (not b)
        CsgTreeNode n;
        n.op = op;
        n.a = a.node;
        n.b = b_in.node;
        if (op == kCsgNodeUnion) {
            n.outside = a.outside || b.outside;
            n.box = !a.outside && !b.outside ? csg_unite(a.box, b.box)
                    : a.outside && b.outside ? csg_meet(a.box, b.box)
                    : a.outside              ? a.box
                                             : b.box;
        } else {
            n.outside = a.outside && b.outside;
            n.box = !a.outside && !b.outside ? csg_meet(a.box, b.box)
                    : a.outside && b.outside ? csg_unite(a.box, b.box)
                    : a.outside              ? b.box
                                             : a.box;
        }
        return {add(n), n.box, n.outside, 1 + std::max(a.depth, b_in.depth)};
    }

    // Operands with boxes grouped by the median split; those spanning the whole space joined
    // above them, where no box prunes.
    CsgBuilt balanced(CsgNode::Op op, std::vector<CsgBuilt> items) {
        const std::int32_t code = op == CsgNode::Op::union_ ? kCsgNodeUnion : kCsgNodeIntersection;
        std::vector<CsgBuilt> boxed, whole;
        for (const CsgBuilt& b : items) (b.box && !csg_box_empty(b.box) ? boxed : whole).push_back(b);
        std::optional<CsgBuilt> top;
        if (!boxed.empty()) top = split(code, boxed, 0, boxed.size());
        for (const CsgBuilt& w : whole) top = top ? combine(code, *top, w) : w;
        return *top;
    }
    CsgBuilt split(std::int32_t code, std::vector<CsgBuilt>& v, std::size_t begin, std::size_t end) {
        if (end - begin == 1) return v[begin];
        const auto centre = [](const CsgBuilt& b, int axis) {
            const Vec3<double> c = (b.box->first + b.box->second) * 0.5;
            return axis == 0 ? c.x : axis == 1 ? c.y : c.z;
        };
        int axis = 0;
        double spread = -1;
        for (int a = 0; a < 3; ++a) {
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (std::size_t k = begin; k < end; ++k) lo = std::min(lo, centre(v[k], a)), hi = std::max(hi, centre(v[k], a));
            if (hi - lo > spread) spread = hi - lo, axis = a;
        }
        const std::size_t mid = begin + (end - begin) / 2;
        std::nth_element(v.begin() + static_cast<std::ptrdiff_t>(begin), v.begin() + static_cast<std::ptrdiff_t>(mid),
                         v.begin() + static_cast<std::ptrdiff_t>(end),
                         [&](const CsgBuilt& x, const CsgBuilt& y) { return centre(x, axis) < centre(y, axis); });
        const CsgBuilt left = split(code, v, begin, mid);
        const CsgBuilt right = split(code, v, mid, end);
        return combine(code, left, right);
    }

    CsgPrimitive& out_;
};

// A box in float, rounded outward and grown by 1e-6 of its largest coordinate, then by
// clip_margin: it holds the solid however the kernel's slab tests round.
inline Bounds3f csg_float_box(const std::pair<Vec3<double>, Vec3<double>>& b) {
    const double pad = 1e-6 * std::max({std::abs(b.first.x), std::abs(b.first.y), std::abs(b.first.z), std::abs(b.second.x),
                                        std::abs(b.second.y), std::abs(b.second.z), 1e-30});
    const auto down = [](double v) { return std::nextafter(static_cast<float>(v), -std::numeric_limits<float>::infinity()); };
    const auto up = [](double v) { return std::nextafter(static_cast<float>(v), std::numeric_limits<float>::infinity()); };
    Bounds3f f;
    f.extend(Vec3<float>{down(b.first.x - pad), down(b.first.y - pad), down(b.first.z - pad)});
    f.extend(Vec3<float>{up(b.second.x + pad), up(b.second.y + pad), up(b.second.z + pad)});
    return clip_margin(f);
}

// The most leaves a piece may have to keep state for at one point of a ray: the leaves whose
// boxes (each met with its ancestors', where the kernel can reach it) hold the point. Of those,
// the one with the smallest box overlaps all the others, so this counts, for every leaf, the
// leaves at least as large whose boxes overlap its own, plus the leaves no box confines.
inline std::size_t csg_most_overlapping(const CsgPrimitive& p) {
    std::vector<CsgBounds> reach(p.nodes.size());
    std::vector<bool> empty(p.nodes.size(), false);
    std::vector<Bounds3f> leaf_box;
    std::size_t unconfined = 0;
    for (std::size_t k = p.nodes.size(); k-- > 0;) {  // parents after children: walk down from the root
        const CsgTreeNode& n = p.nodes[k];
        if (k + 1 == p.nodes.size()) reach[k] = n.box;
        const CsgBounds here = csg_meet(reach[k], n.box);
        const bool gone = empty[k] || csg_box_empty(here);
        if (n.op == kCsgNodeLeaf) {
            if (gone) continue;
            if (here) leaf_box.push_back(csg_float_box(*here));
            else ++unconfined;
            continue;
        }
        for (std::int32_t c : {n.a, n.b})
            if (c >= 0) reach[static_cast<std::size_t>(c)] = here, empty[static_cast<std::size_t>(c)] = gone;
    }
    const auto volume = [](const Bounds3f& b) {
        return double(b.hi.x - b.lo.x) * double(b.hi.y - b.lo.y) * double(b.hi.z - b.lo.z);
    };
    std::vector<std::size_t> order(leaf_box.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return leaf_box[a].lo.x < leaf_box[b].lo.x; });
    std::vector<std::size_t> larger(leaf_box.size(), 0);
    for (std::size_t x = 0; x < order.size(); ++x) {
        const Bounds3f& a = leaf_box[order[x]];
        for (std::size_t y = x + 1; y < order.size() && leaf_box[order[y]].lo.x <= a.hi.x; ++y) {
            const Bounds3f& b = leaf_box[order[y]];
            if (b.lo.y > a.hi.y || a.lo.y > b.hi.y || b.lo.z > a.hi.z || a.lo.z > b.hi.z) continue;
            const double va = volume(a), vb = volume(b);
            ++larger[va < vb || (va == vb && order[x] < order[y]) ? order[x] : order[y]];
        }
    }
    std::size_t most = 0;
    for (std::size_t k = 0; k < larger.size(); ++k) most = std::max(most, larger[k] + 1);
    return most + unconfined;
}

}  // namespace detail

// The tree and bounds of an expression. Throws std::invalid_argument when the solid is
// unbounded (a union with an unbounded operand, an intersection of unbounded ones, a difference
// whose first operand is unbounded, a complement of a bounded one), provably empty (an
// intersection whose operands' bounds are disjoint), has more than kMaxCsgLeaves leaves, nests
// deeper than kCsgMaxDepth once balanced, or has more than kCsgPieceLeaves leaves whose boxes
// can share a point.
inline CsgPrimitive make_csg(const CsgNode& root) {
    CsgPrimitive out;
    detail::CsgTreeBuilder builder(out);
    const detail::CsgBuilt top = builder.build(root);
    const CsgBounds& b = top.box;
    if (!b || top.outside)
        throw std::invalid_argument(
            "the csg solid is unbounded: a union needs every operand bounded, an intersection at least one, a "
            "difference its first (planes and quadric cylinders, cones, paraboloids and hyperboloids are unbounded, "
            "and so is the inverse of any bounded solid)");
    if (detail::csg_box_empty(b)) throw std::invalid_argument("the csg intersection is empty: its operands' bounds do not overlap");
    if (top.depth > kCsgMaxDepth)
        throw std::invalid_argument("the csg expression nests " + std::to_string(top.depth) + " operations deep; at most " +
                                    std::to_string(kCsgMaxDepth) + " are supported");
    const std::size_t overlapping = detail::csg_most_overlapping(out);
    if (overlapping > std::size_t{kCsgPieceLeaves})
        throw std::invalid_argument("up to " + std::to_string(overlapping) + " of the csg object's leaf solids overlap at one place (their "
                                    "bounding boxes do); at most " + std::to_string(kCsgPieceLeaves) + " may");
    out.bounds = detail::csg_float_box(*b);
    return out;
}

// True where a quadric's quadratic part (c: QuadricSoA's xx, yy, zz, xy, xz, yz first) is
// positive semidefinite, so a line meets its solid {Q <= 0} in one interval at most: every
// principal minor >= 0, within rounding of the stored floats. Cones and hyperboloids are not.
inline bool csg_semidefinite(const std::array<float, 10>& c) {
    const double a = c[0], b = c[1], d = c[2], ab = c[3] / 2, ad = c[4] / 2, bd = c[5] / 2;
    const double scale = std::max({std::abs(a), std::abs(b), std::abs(d), std::abs(ab), std::abs(ad), std::abs(bd), 1e-300});
    const double e1 = 1e-6 * scale, e2 = e1 * scale, e3 = e2 * scale;
    return a >= -e1 && b >= -e1 && d >= -e1 && a * b - ab * ab >= -e2 && a * d - ad * ad >= -e2 && b * d - bd * bd >= -e2 &&
           a * (b * d - bd * bd) - ab * (ab * d - bd * ad) + ad * (ab * bd - b * ad) >= -e3;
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
        const std::int32_t leaf_base = static_cast<std::int32_t>(next);
        const std::int32_t node_base = static_cast<std::int32_t>(s.node_op.size());
        s.leaf_begin[i] = leaf_base;
        s.leaf_count[i] = static_cast<std::int32_t>(o.leaves.size());
        s.node_begin[i] = node_base;
        s.node_count[i] = static_cast<std::int32_t>(o.nodes.size());
        for (const CsgTreeNode& n : o.nodes) {
            s.node_op.push_back(n.op);
            s.node_a.push_back(n.op == kCsgNodeLeaf ? leaf_base + n.a : node_base + n.a);
            s.node_b.push_back(n.b >= 0 ? node_base + n.b : -1);
            s.node_outside.push_back(n.outside ? 1 : 0);
            // An empty box is never met: the node is its outside value everywhere.
            const bool empty = detail::csg_box_empty(n.box);
            const Bounds3f f = !n.box || empty ? Bounds3f{} : detail::csg_float_box(*n.box);
            s.node_bounded.push_back(!n.box ? 0 : empty ? 2 : 1);
            s.node_lo_x.push_back(f.lo.x), s.node_lo_y.push_back(f.lo.y), s.node_lo_z.push_back(f.lo.z);
            s.node_hi_x.push_back(f.hi.x), s.node_hi_y.push_back(f.hi.y), s.node_hi_z.push_back(f.hi.z);
        }
        // Each leaf's reach: its box met with every ancestor's, walking down from the root.
        std::vector<Bounds3f> reach(o.nodes.size());
        std::vector<std::int32_t> reach_kind(o.nodes.size(), 0);  // 0: whole space, 1: box, 2: empty
        for (std::size_t k = o.nodes.size(); k-- > 0;) {
            const std::size_t g = static_cast<std::size_t>(node_base) + k;
            if (k + 1 == o.nodes.size()) reach_kind[k] = 0;
            std::int32_t kind = reach_kind[k];
            Bounds3f box = reach[k];
            if (kind != 2 && s.node_bounded[g] == 2) kind = 2;
            if (kind != 2 && s.node_bounded[g] == 1) {
                const Bounds3f own{{s.node_lo_x[g], s.node_lo_y[g], s.node_lo_z[g]}, {s.node_hi_x[g], s.node_hi_y[g], s.node_hi_z[g]}};
                box = kind == 0 ? own
                                : Bounds3f{{std::max(box.lo.x, own.lo.x), std::max(box.lo.y, own.lo.y), std::max(box.lo.z, own.lo.z)},
                                           {std::min(box.hi.x, own.hi.x), std::min(box.hi.y, own.hi.y), std::min(box.hi.z, own.hi.z)}};
                kind = box.empty() ? 2 : 1;
            }
            const CsgTreeNode& n = o.nodes[k];
            if (n.op == kCsgNodeLeaf) {
                const std::size_t leaf = static_cast<std::size_t>(leaf_base + n.a);
                s.leaf_reach[leaf] = kind;
                s.leaf_reach_lo_x[leaf] = box.lo.x, s.leaf_reach_lo_y[leaf] = box.lo.y, s.leaf_reach_lo_z[leaf] = box.lo.z;
                s.leaf_reach_hi_x[leaf] = box.hi.x, s.leaf_reach_hi_y[leaf] = box.hi.y, s.leaf_reach_hi_z[leaf] = box.hi.z;
                continue;
            }
            for (std::int32_t c : {n.a, n.b})
                if (c >= 0) reach[static_cast<std::size_t>(c)] = box, reach_kind[static_cast<std::size_t>(c)] = kind;
        }
        // Objects of few leaves run their whole program, without the walk.
        s.whole_slots[i] = -1;
        if (o.leaves.size() <= std::size_t{kCsgWalkFrom}) {
            CsgPieceProgram pc;
            const Vec3<float> none{0, 0, 0};
            const float zero = 0;
            const bool lane = true;
            CsgPruner<float> all{s, none, none, zero, zero, lane, pc, false};
            const int value = all.emit(node_base + static_cast<std::int32_t>(o.nodes.size()) - 1);
            // A constant (every leaf's reach empty): no leaf and an empty program, never a hit.
            s.whole_leaf_begin[i] = static_cast<std::int32_t>(s.whole_leaf.size());
            s.whole_program_begin[i] = static_cast<std::int32_t>(s.whole_program.size());
            s.whole_slots[i] = value == CsgPruner<float>::kLive ? pc.slots : 0;
            s.whole_length[i] = value == CsgPruner<float>::kLive ? pc.length : 0;
            s.whole_leaf.insert(s.whole_leaf.end(), pc.leaf, pc.leaf + s.whole_slots[i]);
            s.whole_program.insert(s.whole_program.end(), pc.program, pc.program + s.whole_length[i]);
        }
        s.material[i] = materials[i];
        set_stored_bounds(s, i, o.bounds);
        s.crossings[i] = 2;
        for (const CsgLeaf& leaf : o.leaves) {
            AlignedVector<float>* rows[9] = {&s.frame_r0x, &s.frame_r0y, &s.frame_r0z, &s.frame_r1x, &s.frame_r1y,
                                             &s.frame_r1z, &s.frame_r2x, &s.frame_r2y, &s.frame_r2z};
            s.leaf_solid[next] = leaf.solid;
            s.leaf_material[next] = leaf.material >= 0 ? leaf.material : materials[i];
            if (leaf.solid == kCsgQuadric) {
                store_quadric(s.leaves, next, leaf.quadric, 0);
                if (!csg_semidefinite(s.leaves.coefficients(next))) s.crossings[i] = 4;  // two intervals along a line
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
