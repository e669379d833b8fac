// SPDX-License-Identifier: Apache-2.0
// src/geometry/patch.hpp — bicubic Bezier patches intersected directly, over the lane type V, and
// their construction (src/geometry/patch_build.cpp).
//
// The ray is written as the meeting of two planes (Kajiya, "Ray tracing parametric patches",
// SIGGRAPH 1982): unit normals N1, N2 orthogonal to the unit direction D. Projecting the patch's
// 16 control points onto them gives two scalar bicubic Bezier functions a(u, v) = N1 . (S - O),
// b(u, v) = N2 . (S - O), and the hits are the roots of (a, b) = 0 in [0, 1]^2, solved by Newton
// iteration on the 2 x 2 system (Toth, "On ray tracing parametric surfaces", SIGGRAPH 1985); the
// third projection c(u, v) = D . (S - O) gives the distance. Each row of PatchSoA is a flat
// sub-patch of its patch (flatness-driven de Casteljau subdivision at build time), placed in the
// scene BVH by the box of its control points.
//
// Newton alone can miss a root or find a farther one. The guarantee is Bezier subdivision with
// two certificates, on a quadtree of pieces over the row's domain that every lane of a packet
// walks in the same order (Whitted's and Lane-Carpenter's subdivision, with Toth's Newton at
// each piece):
//  - no root in a piece: the origin lies outside its projected control net's convex hull, tested
//    by the net's box in (a, b) and by the two lines through the origin along the net's u and v
//    edges (the first step of Bezier clipping, Nishita, Sederberg and Kakimoto, SIGGRAPH 1990);
//  - at most one surface point in a piece: the tangent cones of its u- and v-hodographs are
//    disjoint in the projection (every cross product of a u-hodograph control vector with a
//    v-hodograph one has the same sign; Sederberg and Meyers 1988's cone test), so the map
//    (u, v) -> (a, b) is one-to-one there: a - a' = du A + dv B along any segment, with A, B in
//    the two cones and cross(A, B) != 0. For a row the build's 3D normal cone gives the same
//    certificate with one dot product: |N . D| > sin of its half-angle.
// A lane leaves a piece when it is excluded, or certified and Newton has converged inside it
// (that root is the only one there); otherwise it descends to the four halves, down to
// kPatchPieceDepth levels, where a converged Newton root is taken uncertified. Every converged
// root is a true point of the surface, so keeping the nearest is safe whatever the order.
// Subdivision rather than Bezier clipping: clipping gives each lane its own shrinking interval,
// while halving a shared quadtree keeps the lanes in lockstep (uniform pieces, their control
// points split once per packet) and the scalar instantiation visits, per lane, the same pieces.
// Newton always runs on the row's own polynomial from the piece's centre, so adjacent pieces
// agree on the surface and no crack opens between them.
// A hit's (u, v) are the patch's parameters. Normals: S_u x S_v there, from the partial
// derivatives (the tessellated mesh's winding too); where it vanishes (a collapsed edge), the
// row's cone axis.
#pragma once

#include "soa/bounds.hpp"
#include "soa/patch.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "soa/transform.hpp"
#include "src/geometry/own_frame.hpp"
#include "src/internal_api.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace lanecast {

// Newton steps per piece; a lane stops early when its step falls below kPatchStepTolerance (of
// the row's parameter range), which keeps the hit within 2^-18 of the row's size.
inline constexpr int kPatchNewtonSteps = 12;
inline constexpr float kPatchStepTolerance = 0x1p-18f;
// Levels of the quadtree below a row: the finest piece spans 2^-6 of the row along u and v.
inline constexpr int kPatchPieceDepth = 6;
// Pieces a lane visits in one row at most: a silhouette takes a few per level; a ray whose
// projection rounding blurs beyond the tests' slack (coordinates far beyond the row's size) would
// otherwise visit every piece, and keeps what it found by then.
inline constexpr int kPatchPieceBudget = 64;
// A root is kept up to this far (in the row's parameters) outside the row: rows share edges.
inline constexpr float kPatchRowMargin = 0x1p-16f;
// Slack of the exclusion tests, in units of the row's size: the control points are rounded to
// float and projected in float.
inline constexpr float kPatchHullSlack = 0x1p-16f;
// The cone test's cross products must exceed this fraction of their terms' magnitude.
inline constexpr float kPatchCrossMargin = 0x1p-12f;

template <class V>
struct PatchHit {
    simd::mask_t<V> found;
    V t, s, r;  // distance, and the row's own (s, r) of the hit
};

namespace detail {

// The cubic Bernstein basis at x and its derivative.
template <class V>
[[gnu::always_inline]] inline void patch_basis(const V& x, V (&b)[4], V (&db)[4]) noexcept {
    const V y = V(1.0f) - x;
    const V xx = x * x, yy = y * y, xy = x * y;
    b[0] = yy * y;
    b[1] = V(3.0f) * (xy * y);
    b[2] = V(3.0f) * (xy * x);
    b[3] = xx * x;
    db[0] = V(-3.0f) * yy;
    db[1] = V(3.0f) * (yy - V(2.0f) * xy);
    db[2] = V(3.0f) * (V(2.0f) * xy - xx);
    db[3] = V(3.0f) * xx;
}

// f = sum_ij Bu_i Bv_j q[4 j + i] and its partials.
template <class V>
[[gnu::always_inline]] inline void patch_eval(const V (&q)[16], const V (&bu)[4], const V (&dbu)[4], const V (&bv)[4],
                                              const V (&dbv)[4], V& f, V& fu, V& fv) noexcept {
    f = V(0.0f), fu = V(0.0f), fv = V(0.0f);
    for (int j = 0; j < 4; ++j) {
        V r = bu[0] * q[4 * j], ru = dbu[0] * q[4 * j];
        for (int i = 1; i < 4; ++i) {
            r = simd::fma(bu[i], q[4 * j + i], r);
            ru = simd::fma(dbu[i], q[4 * j + i], ru);
        }
        f = simd::fma(bv[j], r, f);
        fu = simd::fma(bv[j], ru, fu);
        fv = simd::fma(dbv[j], r, fv);
    }
}
template <class V>
[[gnu::always_inline]] inline V patch_value(const V (&q)[16], const V (&bu)[4], const V (&bv)[4]) noexcept {
    V f = V(0.0f);
    for (int j = 0; j < 4; ++j) {
        V r = bu[0] * q[4 * j];
        for (int i = 1; i < 4; ++i) r = simd::fma(bu[i], q[4 * j + i], r);
        f = simd::fma(bv[j], r, f);
    }
    return f;
}

// The ray as two planes and a depth axis, about a point O on the ray near the row: a, b and c of
// a point x are N1 . (x - O), N2 . (x - O), D . (x - O); the ray's t of depth c is tc + c / len.
template <class V>
struct PatchRayFrame {
    Vec3<V> origin, n1, n2, dir;
    V tc, len;
};
template <class V>
inline PatchRayFrame<V> patch_ray_frame(const Vec3<V>& o, const Vec3<V>& d, const Vec3<V>& center) noexcept {
    PatchRayFrame<V> f;
    // d scaled by its largest component first, so that tiny or huge directions neither underflow
    // nor overflow in d . d; len = |d| (+Inf past the float range: then every depth is t = tc).
    const V big = simd::max(simd::max(simd::abs(d.x), simd::abs(d.y)), simd::abs(d.z));
    const Vec3<V> e = d * (V(1.0f) / big);
    const V ee = dot_fma(e, e);
    const V len_e = simd::sqrt(ee);
    f.len = big * len_e;
    f.tc = dot_fma(center - o, e) / (ee * big);
    f.origin = {simd::fma(f.tc, d.x, o.x), simd::fma(f.tc, d.y, o.y), simd::fma(f.tc, d.z, o.z)};
    f.dir = e * (V(1.0f) / len_e);
    // N1 orthogonal to D from its two larger components; N2 = D x N1.
    const Vec3<V>& u = f.dir;
    const simd::mask_t<V> x_major = simd::abs(u.x) > simd::abs(u.z);
    const Vec3<V> n = select(x_major, Vec3<V>{u.y, simd::neg(u.x), V(0.0f)}, Vec3<V>{V(0.0f), u.z, simd::neg(u.y)});
    f.n1 = n * (V(1.0f) / simd::sqrt(dot_fma(n, n)));
    f.n2 = cross(f.dir, f.n1);
    return f;
}

// The 16 control points (x y z triples of float) projected onto the frame.
template <class V>
struct PatchNet {
    V a[16], b[16], c[16];
};
template <class V>
[[gnu::always_inline]] inline void patch_project(const float* points, const PatchRayFrame<V>& f, PatchNet<V>& net) noexcept {
    for (int k = 0; k < 16; ++k) {
        const Vec3<V> q{V(points[3 * k]) - f.origin.x, V(points[3 * k + 1]) - f.origin.y,
                        V(points[3 * k + 2]) - f.origin.z};
        net.a[k] = dot_fma(f.n1, q);
        net.b[k] = dot_fma(f.n2, q);
        net.c[k] = dot_fma(f.dir, q);
    }
}

// Lanes where the origin of the (a, b) plane is outside the net's convex hull (box test, then the
// lines through the origin along the net's u and v edges), or the net's depths all lie outside
// [c_lo, c_hi]; `slack` widens every test.
template <class V>
inline simd::mask_t<V> patch_net_excludes(const PatchNet<V>& net, const V& c_lo, const V& c_hi, const V& slack) noexcept {
    V amin = net.a[0], amax = net.a[0], bmin = net.b[0], bmax = net.b[0], cmin = net.c[0], cmax = net.c[0];
    for (int k = 1; k < 16; ++k) {
        amin = simd::min(amin, net.a[k]), amax = simd::max(amax, net.a[k]);
        bmin = simd::min(bmin, net.b[k]), bmax = simd::max(bmax, net.b[k]);
        cmin = simd::min(cmin, net.c[k]), cmax = simd::max(cmax, net.c[k]);
    }
    simd::mask_t<V> out = (amin > slack) || (amax < simd::neg(slack)) || (bmin > slack) || (bmax < simd::neg(slack)) ||
                          (cmin > c_hi + slack) || (cmax < c_lo - slack);
    // Lines through the origin along the u edges (P00 -> P30, P03 -> P33) and the v edges.
    const auto line_separates = [&](const V& lx, const V& ly) {
        V lo = lx * net.b[0] - ly * net.a[0], hi = lo;
        for (int k = 1; k < 16; ++k) {
            const V dist = lx * net.b[k] - ly * net.a[k];
            lo = simd::min(lo, dist), hi = simd::max(hi, dist);
        }
        const V s = slack * (simd::abs(lx) + simd::abs(ly));
        return (lo > s) || (hi < simd::neg(s));
    };
    out = out || line_separates((net.a[3] - net.a[0]) + (net.a[15] - net.a[12]), (net.b[3] - net.b[0]) + (net.b[15] - net.b[12]));
    out = out || line_separates((net.a[12] - net.a[0]) + (net.a[15] - net.a[3]), (net.b[12] - net.b[0]) + (net.b[15] - net.b[3]));
    return out;
}

// cross(p, q) beyond the margin of its terms, in the sign asked for.
template <class V>
[[gnu::always_inline]] inline simd::mask_t<V> patch_cross_sign(const V& px, const V& py, const V& qx, const V& qy,
                                                               bool positive) noexcept {
    const V l = px * qy, r = py * qx;
    const V margin = V(kPatchCrossMargin) * (simd::abs(l) + simd::abs(r));
    return positive ? (l - r > margin) : (r - l > margin);
}

// The cone certificate in the projection: lanes where every u-hodograph vector of the net is
// within a half-plane and every v-hodograph vector lies strictly on one side of all of them
// (zero vectors, from a collapsed edge, map a whole edge to one point and are skipped).
template <class V>
inline simd::mask_t<V> patch_net_one_to_one(const PatchNet<V>& net) noexcept {
    using M = simd::mask_t<V>;
    V eux = V(0.0f), euy = V(0.0f), evx = V(0.0f), evy = V(0.0f);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 3; ++i) {
            eux = eux + (net.a[4 * j + i + 1] - net.a[4 * j + i]);
            euy = euy + (net.b[4 * j + i + 1] - net.b[4 * j + i]);
        }
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i) {
            evx = evx + (net.a[4 * (j + 1) + i] - net.a[4 * j + i]);
            evy = evy + (net.b[4 * (j + 1) + i] - net.b[4 * j + i]);
        }
    M ok = (eux * eux + euy * euy > V(0.0f)) && (evx * evx + evy * evy > V(0.0f));
    // The u cone's extreme vectors, clockwise-most and counter-clockwise-most.
    V minx = eux, miny = euy, maxx = eux, maxy = euy;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 3; ++i) {
            const V hx = net.a[4 * j + i + 1] - net.a[4 * j + i], hy = net.b[4 * j + i + 1] - net.b[4 * j + i];
            const M zero = (hx == V(0.0f)) && (hy == V(0.0f));
            ok = ok && (zero || (eux * hx + euy * hy > V(0.0f)));
            const M ccw = maxx * hy - maxy * hx > V(0.0f);
            const M cw = minx * hy - miny * hx < V(0.0f);
            maxx = simd::select(ccw, hx, maxx), maxy = simd::select(ccw, hy, maxy);
            minx = simd::select(cw, hx, minx), miny = simd::select(cw, hy, miny);
        }
    M left = simd::mask_of<V>(true), right = simd::mask_of<V>(true);
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i) {
            const V hx = net.a[4 * (j + 1) + i] - net.a[4 * j + i], hy = net.b[4 * (j + 1) + i] - net.b[4 * j + i];
            const M zero = (hx == V(0.0f)) && (hy == V(0.0f));
            left = left && (zero || (patch_cross_sign(minx, miny, hx, hy, true) && patch_cross_sign(maxx, maxy, hx, hy, true)));
            right = right &&
                    (zero || (patch_cross_sign(minx, miny, hx, hy, false) && patch_cross_sign(maxx, maxy, hx, hy, false)));
        }
    return ok && (left || right);
}

// Newton on (a, b) = 0 of the row's net from (s, r), in the lanes of `live`: converged where the
// last step was below kPatchStepTolerance; a lane whose Jacobian vanishes or that leaves
// [-1/4, 5/4]^2 stops unconverged.
template <class V>
inline simd::mask_t<V> patch_newton(const PatchNet<V>& row, V& s, V& r, const simd::mask_t<V>& live) noexcept {
    using M = simd::mask_t<V>;
    M running = live, converged = simd::mask_of<V>(false);
    for (int step = 0; step < kPatchNewtonSteps && simd::any(running); ++step) {
        V bu[4], dbu[4], bv[4], dbv[4];
        patch_basis(s, bu, dbu);
        patch_basis(r, bv, dbv);
        V a, au, av, b, bu_, bv_;
        patch_eval(row.a, bu, dbu, bv, dbv, a, au, av);
        patch_eval(row.b, bu, dbu, bv, dbv, b, bu_, bv_);
        const V det = au * bv_ - av * bu_;
        const V ds = (av * b - bv_ * a) / det;
        const V dr = (bu_ * a - au * b) / det;
        const V ns = s + ds, nr = r + dr;
        const M sane = simd::is_finite(ns) && simd::is_finite(nr) && (ns >= V(-0.25f)) && (ns <= V(1.25f)) &&
                       (nr >= V(-0.25f)) && (nr <= V(1.25f));
        s = simd::select(running && sane, ns, s);
        r = simd::select(running && sane, nr, r);
        const M done = sane && (simd::abs(ds) + simd::abs(dr) <= V(kPatchStepTolerance));
        converged = converged || (running && done);
        running = running && sane && simd::mask_not(done);
    }
    return converged;
}

// One piece of a row's quadtree: its control points (uniform over the packet) and place.
struct PatchPiece {
    float points[kPatchRowFloats];
    float s0, r0, side;
    int level;
};

// The two halves of a cubic's four coefficients at stride `stride` (de Casteljau at 1/2).
inline void patch_halve(const float* p, std::size_t stride, float* lo, float* hi) noexcept {
    const float p0 = p[0], p1 = p[stride], p2 = p[2 * stride], p3 = p[3 * stride];
    const float p01 = 0.5f * (p0 + p1), p12 = 0.5f * (p1 + p2), p23 = 0.5f * (p2 + p3);
    const float p012 = 0.5f * (p01 + p12), p123 = 0.5f * (p12 + p23);
    const float mid = 0.5f * (p012 + p123);
    lo[0] = p0, lo[stride] = p01, lo[2 * stride] = p012, lo[3 * stride] = mid;
    hi[0] = mid, hi[stride] = p123, hi[2 * stride] = p23, hi[3 * stride] = p3;
}

// The four quarters of a piece: children[2 * half_r + half_s].
inline void patch_quarter(const PatchPiece& p, PatchPiece (&children)[4]) noexcept {
    float left[kPatchRowFloats], right[kPatchRowFloats];
    for (int j = 0; j < 4; ++j)  // along u (i) in each row j
        for (int axis = 0; axis < 3; ++axis) {
            const std::size_t at = static_cast<std::size_t>(12 * j + axis);
            patch_halve(p.points + at, 3, left + at, right + at);
        }
    const float half = 0.5f * p.side;
    for (int hs = 0; hs < 2; ++hs) {
        const float* src = hs == 0 ? left : right;
        PatchPiece& lo = children[hs];
        PatchPiece& hi = children[2 + hs];
        for (int i = 0; i < 4; ++i)  // along v (j) in each column i
            for (int axis = 0; axis < 3; ++axis) {
                const std::size_t at = static_cast<std::size_t>(3 * i + axis);
                patch_halve(src + at, 12, lo.points + at, hi.points + at);
            }
        lo.s0 = hi.s0 = p.s0 + static_cast<float>(hs) * half;
        lo.r0 = p.r0;
        hi.r0 = p.r0 + half;
        lo.side = hi.side = half;
        lo.level = hi.level = p.level + 1;
    }
}

}  // namespace detail

// The first hit of row i in [t_min, t_max], with the row's (s, r) of it.
template <class V>
inline PatchHit<V> patch_first_hit(const PatchSoA& s, std::size_t i, const RayPacket<V>& ray, const V& t_max) noexcept {
    using M = simd::mask_t<V>;
    const Vec3<V> box_lo{V(s.bound_lo_x[i]), V(s.bound_lo_y[i]), V(s.bound_lo_z[i])};
    const Vec3<V> box_hi{V(s.bound_hi_x[i]), V(s.bound_hi_y[i]), V(s.bound_hi_z[i])};
    V lo = ray.t_min, hi = t_max;
    clip_to_box(ray.org, ray.dir, box_lo, box_hi, lo, hi);
    // A ray with a NaN or infinite component has no place in the projection: no hit.
    const M finite_ray = simd::is_finite(ray.org.x) && simd::is_finite(ray.org.y) && simd::is_finite(ray.org.z) &&
                         simd::is_finite(ray.dir.x) && simd::is_finite(ray.dir.y) && simd::is_finite(ray.dir.z);
    const M live = finite_ray && (lo <= hi) && simd::is_finite(lo);
    PatchHit<V> out{simd::mask_of<V>(false), t_max, V(0.0f), V(0.0f)};
    if (simd::none(live)) return out;

    const Vec3<V> center = (box_lo + box_hi) * V(0.5f);
    const detail::PatchRayFrame<V> frame = detail::patch_ray_frame(ray.org, ray.dir, center);
    const float* points = s.points.data() + kPatchRowFloats * i;
    detail::PatchNet<V> row;
    detail::patch_project(points, frame, row);
    const V slack = V(kPatchHullSlack * s.scale[i]);
    const V c_lo = (lo - frame.tc) * frame.len;  // the box's segment, in depth units
    V best = t_max;                              // the nearest root kept so far
    const M certified_row = simd::abs(frame.dir.x * V(s.cone_x[i]) + frame.dir.y * V(s.cone_y[i]) +
                                      frame.dir.z * V(s.cone_z[i])) > V(s.cone_sin[i]);

    // One piece for the lanes that need it: the lanes that must descend to its quarters.
    V visits(0.0f);
    const auto visit = [&](const detail::PatchNet<V>& net, const detail::PatchPiece& piece, const M& need) {
        const V c_hi = (best - frame.tc) * frame.len;
        const M m = need && (visits < V(float(kPatchPieceBudget))) &&
                    simd::mask_not(detail::patch_net_excludes(net, c_lo, c_hi, slack));
        if (simd::none(m)) return m;
        visits = visits + simd::select(m, V(1.0f), V(0.0f));
        M one_to_one = piece.level == 0 ? certified_row : simd::mask_of<V>(false);
        if (simd::any(m && simd::mask_not(one_to_one))) one_to_one = one_to_one || detail::patch_net_one_to_one(net);

        const V side = V(piece.side);
        const V s0 = V(piece.s0), r0 = V(piece.r0);
        V u = s0 + V(0.5f) * side, w = r0 + V(0.5f) * side;
        const M converged = detail::patch_newton(row, u, w, m);
        V bu[4], dbu[4], bv[4], dbv[4];
        detail::patch_basis(u, bu, dbu);
        detail::patch_basis(w, bv, dbv);
        const V t = frame.tc + detail::patch_value(row.c, bu, bv) / frame.len;
        const V margin = V(kPatchRowMargin);
        const M in_row = (u >= simd::neg(margin)) && (u <= V(1.0f) + margin) && (w >= simd::neg(margin)) &&
                         (w <= V(1.0f) + margin);
        const M accept = m && converged && in_row && (t >= ray.t_min) && (t < best) && simd::is_finite(t);
        best = simd::select(accept, t, best);
        out.s = simd::select(accept, u, out.s);
        out.r = simd::select(accept, w, out.r);
        out.found = out.found || accept;
        const M in_piece = (u >= s0) && (u <= s0 + side) && (w >= r0) && (w <= r0 + side);
        return M(m && simd::mask_not(one_to_one && converged && in_piece));
    };

    // Depth-first over the quadtree: each stacked piece lists the lanes that need it.
    constexpr int kStack = 3 * kPatchPieceDepth + 4;
    detail::PatchPiece stack[kStack];
    M needs[kStack];
    int top = 0;
    const auto push_quarters = [&](const detail::PatchPiece& piece, const M& descend) {
        if (piece.level >= kPatchPieceDepth || simd::none(descend)) return;
        detail::PatchPiece children[4];
        detail::patch_quarter(piece, children);
        for (int c = 3; c >= 0; --c) {  // popped in the order 0, 1, 2, 3
            stack[top] = children[c];
            needs[top] = descend;
            ++top;
        }
    };
    detail::PatchPiece root;
    for (std::size_t k = 0; k < kPatchRowFloats; ++k) root.points[k] = points[k];
    root.s0 = root.r0 = 0.0f, root.side = 1.0f, root.level = 0;
    push_quarters(root, visit(row, root, live));
    while (top > 0) {
        --top;
        const detail::PatchPiece piece = stack[top];
        detail::PatchNet<V> local;
        detail::patch_project(piece.points, frame, local);
        push_quarters(piece, visit(local, piece, needs[top]));
    }
    out.t = best;
    return out;
}

// The unit normal S_u x S_v at each lane's row and patch (u, v).
template <class V>
inline Vec3<V> patch_normal(const PatchSoA& s, const simd::index_t<V>& prim, const V& u, const V& v) noexcept {
    const V row_s = (u - simd::gather<V>(s.u0.data(), prim)) / simd::gather<V>(s.du.data(), prim);
    const V row_r = (v - simd::gather<V>(s.v0.data(), prim)) / simd::gather<V>(s.dv.data(), prim);
    V bu[4], dbu[4], bv[4], dbv[4];
    detail::patch_basis(row_s, bu, dbu);
    detail::patch_basis(row_r, bv, dbv);
    const simd::index_t<V> base = prim * simd::index_of<V>(static_cast<std::int32_t>(kPatchRowFloats));
    V su[3], sv[3];
    for (int axis = 0; axis < 3; ++axis) {
        V q[16];
        for (int k = 0; k < 16; ++k) q[k] = simd::gather<V>(s.points.data(), base + simd::index_of<V>(3 * k + axis));
        V f;
        detail::patch_eval(q, bu, dbu, bv, dbv, f, su[axis], sv[axis]);
    }
    const Vec3<V> n = cross(Vec3<V>{su[0], su[1], su[2]}, Vec3<V>{sv[0], sv[1], sv[2]});
    const V len2 = dot(n, n);
    const simd::mask_t<V> degenerate = simd::mask_not(simd::is_finite(len2) && (len2 > V(0.0f)));
    const Vec3<V> axis{simd::gather<V>(s.cone_x.data(), prim), simd::gather<V>(s.cone_y.data(), prim),
                       simd::gather<V>(s.cone_z.data(), prim)};
    return normalize(select(degenerate, axis, n));
}

struct PatchKind {
    using Table = PatchSoA;
    static constexpr const char* name = "bicubic patch";
    static constexpr bool bounded = true;
    static constexpr unsigned accuracy_knobs = 0;

    template <class V>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        const PatchHit<V> h = patch_first_hit(s, i, ray, hit.t);
        const simd::index_t<V> prim = simd::index_of<V>(static_cast<std::int32_t>(i));
        // The hit's (u, v) are the patch's own: the row's (s, r) placed in its patch.
        const V u = simd::fma(V(s.du[i]), h.s, V(s.u0[i])), v = simd::fma(V(s.dv[i]), h.r, V(s.v0[i]));
        blend_hit_if_any(hit, h.found && closer_than(hit, h.t, prim, kind), h.t, u, v, prim, kind);
    }
    template <class V>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return patch_first_hit(s, i, ray, ray.t_max).found;
    }
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>&, const V& u, const V& v) noexcept {
        return patch_normal(s, prim, u, v);
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept { return stored_bounds(s, i); }
};

// ---- construction (double, scene compile time: src/geometry/patch_build.cpp) --------------------

// A patch's control points, points[4 j + i] = P[i][j] (as tessellate.hpp's PatchPoints).
using PatchControlPoints = std::array<Vec3<double>, 16>;

// Rows stop subdividing when their control points lie within kPatchFlatness of their size from
// the bilinear interpolant of their corners and their normal cone's half-angle has a sine of at
// most kPatchConeSine (rays within 60 degrees of the normal are certified by the cone alone), or
// after kPatchBuildSplits halvings (at most 2^12 rows a patch).
inline constexpr double kPatchFlatness = 1.0 / 16;
inline constexpr double kPatchConeSine = 0.5;
inline constexpr int kPatchBuildSplits = 12;

// The diagonal of the control points' bounding box (0: they all coincide).
LANECAST_INTERNAL_API double patch_points_diagonal(const PatchControlPoints& points) noexcept;

// The rows of a patch placed by object_to_world (control points mapped: Bezier patches are
// affinely invariant). Throws std::invalid_argument on a non-finite point or transform, or a
// patch whose points all coincide.
LANECAST_INTERNAL_API std::vector<PatchSoA::Row> patch_rows(const PatchControlPoints& points,
                                                           const Affine3& object_to_world);

}  // namespace lanecast
