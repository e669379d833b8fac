// SPDX-License-Identifier: Apache-2.0
// src/geometry/spline_prism.hpp — rays against prisms with curved profiles or a conic sweep, over
// the lane type V, and their construction (spline_prism_build.cpp).
//
// POV-Ray's `prism` with `quadratic_spline`, `cubic_spline` or `bezier_spline`, and with
// `conic_sweep` (any spline): closed loops of cubic Bézier segments in the object's xz plane
// (soa/spline_prism.hpp), even-odd filled, swept along y (linear) or scaled by y toward the apex
// at the origin (conic), closed by caps. Straight profiles swept linearly are prism.hpp's.
//
// Both sweeps reduce to one problem in the profile plane (Kajiya 1983, "New techniques for ray
// tracing procedurally defined objects"): the ray meets the wall where a line L meets the
// profile curve, L: a X + b Z + c = 0 with
//   linear: the ray's xz projection, (a, b, c) = (-d.z, d.x, d.z o.x - d.x o.z);
//   conic:  the plane through the apex and the ray, whose normal m = o x d gives
//           (a, b, c) = (m.x, m.z, m.y) (a point (X, Y, Z) projects to (X / Y, Z / Y)).
// On segment k, f(s) = a X(s) + b Z(s) + c is a cubic whose Bernstein coefficients are L at the
// four control points. Its roots on [0, 1] are found by derivative isolation (Yuksel 2022, as
// polynomial.hpp; refine_roots, converging to the change of side even where an end value is an
// exact 0), each root where f changes side (f > 0 against f <= 0): the
// side at s = 0 and s = 1 is read from the control points themselves, the same floats on both
// sides of a joint, so every crossing of L by a closed loop is counted exactly once whatever the
// rounding inside a segment (a wrong interior sign adds or drops crossings in pairs).
//
// One line carries walls and caps: a root is a wall hit where its t is in range and its height
// in [y_lo, y_hi]; a cap point (where the ray meets y = y_lo or y_hi) lies on L, and it is inside
// the profile exactly when an odd number of roots lie beyond it along L's direction (b, -a)
// (the even-odd rule on the half-line). Where L is undefined (a vertical ray of a linear sweep, a
// ray through the apex of a conic one) the horizontal line through the ray's projection is used
// instead, for the caps only. A segment whose four coefficients lie on one side in every lane is
// skipped (the curve lies in its control points' hull), and a packet with one sign change per
// segment in every lane refines one bracket [0, 1], not three; both are packet-uniform choices
// that change no lane's bits, so SIMD equals scalar bit for bit.
//
// Hits record the 2-D outward unit normal (nx, nz) of the profile at the wall hit in u, v, or
// (0, -2) / (0, 2) for the bottom / top cap (|v| > 1 marks a cap). The surface normal is then
// (nx, 0, nz) for a linear sweep and (nx, -(X nx + Z nz) / Y, nz) for a conic one (X, Y, Z the
// object-space hit point): the cross product of the generator (X / Y, 1, Z / Y) and the tangent
// of the profile.
#pragma once

#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "soa/spline_prism.hpp"
#include "soa/transform.hpp"
#include "src/geometry/own_frame.hpp"
#include "src/geometry/polynomial.hpp"
#include "src/geometry/profile_spline.hpp"
#include "src/internal_api.hpp"

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace lanecast {

// ---- kernels ----------------------------------------------------------------------------------

// The roots on [0, 1] of the cubic with Bernstein coefficients b (f(0) = b[0], f(1) = b[3]), in
// the lanes of `active`: found[j] where piece j of [0, 1] holds a change of side of f, s[j] the
// root there (pieces in increasing s).
template <class V>
struct UnitCubicRoots {
    simd::mask_t<V> found[3];
    V s[3];
};
template <class V>
inline UnitCubicRoots<V> unit_cubic_roots(const V (&b)[4], simd::mask_t<V> active) noexcept {
    using M = simd::mask_t<V>;
    UnitCubicRoots<V> out;
    for (int j = 0; j < 3; ++j) out.found[j] = simd::mask_of<V>(false), out.s[j] = V(0);
    const M p0 = b[0] > V(0), p1 = b[1] > V(0), p2 = b[2] > V(0), p3 = b[3] > V(0);
    const M v01 = p0 != p1, v12 = p1 != p2, v23 = p2 != p3;
    active = active && (v01 || v12 || v23);
    if (simd::none(active)) return out;
    const V stop = lit<V>(kPolyRootStop<V>);
    V c[4];  // power basis
    c[0] = b[0];
    c[1] = V(3) * (b[1] - b[0]);
    c[2] = V(3) * ((b[2] - b[1]) - (b[1] - b[0]));
    c[3] = (b[3] - b[0]) + V(3) * (b[1] - b[2]);
    // One sign variation of the coefficients: exactly one root (Descartes' rule for the
    // Bernstein basis), and the ends differ in side: one bracket [0, 1]. Each lane takes this
    // path or the isolation below by its own coefficients, never by its packet's.
    const M single = active && ((v01 != v12) != v23) && simd::mask_not(v01 && v12 && v23);
    const M multiple = active && simd::mask_not(single);
    {
        V l[1] = {V(0)}, r[1] = {V(1)}, x[1];
        const V fl[1] = {b[0]}, fr[1] = {b[3]};
        const M go[1] = {single};
        refine_roots<3, 1, true>(c, l, r, fl, fr, go, stop, x);
        out.found[0] = single;
        out.s[0] = simd::select(single, x[0], V(0));
    }
    if (simd::none(multiple)) return out;
    // Critical points: f' = c1 + 2 c2 s + 3 c3 s^2 is monotone on each side of f'' = 0.
    const V d[3] = {c[1], V(2) * c[2], V(3) * c[3]};
    const V inflection = simd::neg(c[2]) / (V(3) * c[3]);
    const M inside = (inflection > V(0)) && (inflection < V(1));  // NaN, +-Inf: false
    const V m = simd::select(inside, inflection, V(0));
    const V dm = poly_value<2>(d, m), d1 = d[0] + d[1] + d[2];
    V dl[2] = {V(0), m}, dr[2] = {m, V(1)}, dx[2];
    const V dfl[2] = {d[0], dm}, dfr[2] = {dm, d1};
    const M dgo[2] = {multiple && ((d[0] > V(0)) != (dm > V(0))) && (V(0) < m),
                      multiple && ((dm > V(0)) != (d1 > V(0))) && (m < V(1))};
    refine_roots<2, 2, true>(d, dl, dr, dfl, dfr, dgo, stop, dx);
    const V pts[4] = {V(0), simd::select(dgo[0], dx[0], V(0)), simd::select(dgo[1], dx[1], m), V(1)};
    V val[4];
    for (int j = 0; j < 4; ++j)
        val[j] = simd::select(pts[j] <= V(0), b[0], simd::select(pts[j] >= V(1), b[3], poly_value<3>(c, pts[j])));
    V l[3], r[3], fl[3], fr[3], x[3];
    M go[3];
    for (int j = 0; j < 3; ++j) {
        l[j] = pts[j], r[j] = pts[j + 1], fl[j] = val[j], fr[j] = val[j + 1];
        go[j] = multiple && ((val[j] > V(0)) != (val[j + 1] > V(0))) && (pts[j] < pts[j + 1]);
    }
    refine_roots<3, 3, true>(c, l, r, fl, fr, go, stop, x);
    for (int j = 0; j < 3; ++j) {
        out.found[j] = out.found[j] || go[j];
        out.s[j] = simd::select(go[j], x[j], out.s[j]);
    }
    return out;
}

// A Bézier segment's point and tangent at s (power basis from the control points).
template <class V>
struct CurvePoint {
    V x, z, tx, tz;
};
template <class V>
inline CurvePoint<V> bezier_point(const V (&px)[4], const V (&pz)[4], const V& s) noexcept {
    const auto eval = [&](const V (&p)[4], V& slope) {
        const V c[4] = {p[0], V(3) * (p[1] - p[0]), V(3) * ((p[2] - p[1]) - (p[1] - p[0])),
                        (p[3] - p[0]) + V(3) * (p[1] - p[2])};
        return poly_value_slope<3>(c, s, slope);
    };
    CurvePoint<V> q;
    q.x = eval(px, q.tx);
    q.z = eval(pz, q.tz);
    return q;
}

template <class V, bool Conic>
inline HitCandidate<V> spline_prism_candidate_swept(const RayPacket<V>& ray, const SplinePrismSoA& s, std::size_t i,
                                                    const V& t_limit) noexcept {
    using M = simd::mask_t<V>;
    const V inf = lit<V>(std::numeric_limits<double>::infinity());
    const ObjectFrame<V> fr = object_frame_at<V>(s, i);
    const Vec3<V> o = apply_rows(fr, ray.org - fr.center);
    const Vec3<V> d = apply_rows(fr, ray.dir);
    const V y_lo = column_broadcast<V>(s.y_lo, i), y_hi = column_broadcast<V>(s.y_hi, i);
    const YSlab<V> slab = y_slab(o, d, y_lo, y_hi);
    const V ta = simd::max(slab.t0, ray.t_min), tb = simd::min(slab.t1, t_limit);
    HitCandidate<V> c{(ta <= tb) && simd::is_finite(o.x) && simd::is_finite(o.y) && simd::is_finite(o.z) &&
                          simd::is_finite(d.x) && simd::is_finite(d.y) && simd::is_finite(d.z),
                      inf, V(0), V(0)};
    if (simd::none(c.found)) return c;
    {  // the segment [ta, tb]'s xz box against the solid's rectangle (conservative, as prism.hpp)
        const V x_a = simd::fma(ta, d.x, o.x), z_a = simd::fma(ta, d.z, o.z);
        const V x_b = simd::fma(tb, d.x, o.x), z_b = simd::fma(tb, d.z, o.z);
        const M outside = (simd::max(x_a, x_b) < column_broadcast<V>(s.rect_lo_x, i)) ||
                          (simd::min(x_a, x_b) > column_broadcast<V>(s.rect_hi_x, i)) ||
                          (simd::max(z_a, z_b) < column_broadcast<V>(s.rect_lo_z, i)) ||
                          (simd::min(z_a, z_b) > column_broadcast<V>(s.rect_hi_z, i));
        c.found = c.found && simd::mask_not(outside);
        if (simd::none(c.found)) return c;
    }
    // The line L: a X + b Z + c = 0, and the replacement Z = z_p where it is undefined.
    V a, b, k;
    V z_p;
    if constexpr (Conic) {
        a = simd::fma(o.y, d.z, simd::neg(o.z * d.y));
        b = simd::fma(o.x, d.y, simd::neg(o.y * d.x));
        k = simd::fma(o.z, d.x, simd::neg(o.x * d.z));
        z_p = d.z / d.y;  // a ray through the apex projects to one point
    } else {
        a = simd::neg(d.z);
        b = d.x;
        k = simd::fma(d.z, o.x, simd::neg(d.x * o.z));
        z_p = o.z;
    }
    const M degenerate = (a == V(0)) && (b == V(0));
    c.found = c.found && (simd::mask_not(degenerate) || simd::is_finite(z_p));
    a = simd::select(degenerate, V(0), a);
    b = simd::select(degenerate, V(1), b);
    k = simd::select(degenerate, simd::neg(z_p), k);
    // The caps' points and their positions along L (scaled by the cap's height for a conic sweep,
    // whose profile plane is y = 1).
    const V xb = simd::fma(slab.t_lo, d.x, o.x), zb = simd::fma(slab.t_lo, d.z, o.z);
    const V xt = simd::fma(slab.t_hi, d.x, o.x), zt = simd::fma(slab.t_hi, d.z, o.z);
    const V along_b = simd::fma(b, xb, simd::neg(a * zb)), along_t = simd::fma(b, xt, simd::neg(a * zt));
    const V scale_b = Conic ? y_lo : V(1), scale_t = Conic ? y_hi : V(1);
    // Wall hits: t from the root's profile point.
    const V along_o = simd::fma(b, o.x, simd::neg(a * o.z)), len2 = simd::fma(a, a, b * b);
    M odd_bottom = simd::mask_of<V>(false), odd_top = simd::mask_of<V>(false);
    V best = inf, nx = V(0), nz = V(0);
    const auto first = static_cast<std::size_t>(s.segment_begin[i]);
    const std::size_t last = first + static_cast<std::size_t>(s.segment_count[i]);
    for (std::size_t e = first; e < last; ++e) {
        const V px[4] = {V(s.seg_x0[e]), V(s.seg_x1[e]), V(s.seg_x2[e]), V(s.seg_x3[e])};
        const V pz[4] = {V(s.seg_z0[e]), V(s.seg_z1[e]), V(s.seg_z2[e]), V(s.seg_z3[e])};
        V f[4];
        for (int j = 0; j < 4; ++j) f[j] = simd::fma(a, px[j], simd::fma(b, pz[j], k));
        const UnitCubicRoots<V> roots = unit_cubic_roots(f, c.found);
        for (int j = 0; j < 3; ++j) {
            if (simd::none(roots.found[j])) continue;  // uniform: no lane has a root in piece j
            const CurvePoint<V> q = bezier_point(px, pz, roots.s[j]);
            const V along = simd::fma(b, q.x, simd::neg(a * q.z));
            odd_bottom = odd_bottom != (roots.found[j] && (along * scale_b > along_b));
            odd_top = odd_top != (roots.found[j] && (along * scale_t > along_t));
            V t;
            if constexpr (Conic) {
                // o + t d parallel to (X, 1, Z): t = -(o x Q).(d x Q) / |d x Q|^2.
                const Vec3<V> g{q.x, V(1), q.z};
                const Vec3<V> og = cross(o, g), dg = cross(d, g);
                t = simd::neg(dot(og, dg)) / dot(dg, dg);
            } else {
                t = (along - along_o) / len2;
            }
            const V y = simd::fma(t, d.y, o.y);
            const M wall = roots.found[j] && simd::mask_not(degenerate) && simd::is_finite(t) && (t >= ray.t_min) &&
                           (t < best) && (y >= y_lo) && (y <= y_hi);
            if (simd::none(wall)) continue;
            // Outward: (tz, -tx) on the segment's side; a cusp (zero tangent) takes the chord.
            const M cusp = (q.tx == V(0)) && (q.tz == V(0));
            const V tx = simd::select(cusp, px[3] - px[0], q.tx), tz = simd::select(cusp, pz[3] - pz[0], q.tz);
            const V side = V(s.seg_side[e]) / simd::sqrt(simd::fma(tx, tx, tz * tz));
            best = simd::select(wall, t, best);
            nx = simd::select(wall, tz * side, nx);
            nz = simd::select(wall, simd::neg(tx) * side, nz);
        }
    }
    const M capped = simd::mask_of<V>(s.open[i] == 0);  // uniform: the prism's own
    const M has_bottom = capped && (Conic ? M(y_lo > V(0)) : simd::mask_of<V>(true));
    const M bottom = c.found && odd_bottom && has_bottom && simd::is_finite(slab.t_lo) && (slab.t_lo >= ray.t_min) &&
                     (slab.t_lo < best);
    best = simd::select(bottom, slab.t_lo, best);
    nx = simd::select(bottom, V(0), nx);
    nz = simd::select(bottom, V(-2), nz);
    const M top = capped && c.found && odd_top && simd::is_finite(slab.t_hi) && (slab.t_hi >= ray.t_min) && (slab.t_hi < best);
    best = simd::select(top, slab.t_hi, best);
    nx = simd::select(top, V(0), nx);
    nz = simd::select(top, V(2), nz);
    c.found = c.found && simd::is_finite(best) && (best <= t_limit);
    c.t = simd::select(c.found, best, V(0));
    c.u = simd::select(c.found, nx, V(0));
    c.v = simd::select(c.found, nz, V(0));
    return c;
}

// The sweep is per object, so the choice is uniform over the packet.
template <class V>
inline HitCandidate<V> spline_prism_candidate(const RayPacket<V>& ray, const SplinePrismSoA& s, std::size_t i,
                                              const V& t_limit) noexcept {
    return s.conic[i] != 0.0f ? spline_prism_candidate_swept<V, true>(ray, s, i, t_limit)
                              : spline_prism_candidate_swept<V, false>(ray, s, i, t_limit);
}

// Unit world-space normal at the world point p from the hit record's (u, v) (see the header).
template <class V>
inline Vec3<V> spline_prism_normal(const SplinePrismSoA& s, const simd::index_t<V>& prim, const Vec3<V>& p, const V& u,
                                   const V& v) noexcept {
    using simd::gather;
    const ObjectFrame<V> fr = object_frame_rows_gather<V>(s, prim);
    const Vec3<V> center{gather<V>(s.center_x.data(), prim), gather<V>(s.center_y.data(), prim),
                         gather<V>(s.center_z.data(), prim)};
    const Vec3<V> q = apply_rows(fr, p - center);
    const simd::mask_t<V> conic = gather<V>(s.conic.data(), prim) > lit<V>(0.5);
    const simd::mask_t<V> cap = simd::abs(v) > lit<V>(1.5);
    const V ny_conic = simd::neg(simd::fma(q.x, u, q.z * v)) / q.y;
    const V ny = simd::select(conic && simd::is_finite(ny_conic), ny_conic, V(0));
    const Vec3<V> n{simd::select(cap, V(0), u), simd::select(cap, simd::select(v > V(0), V(1), V(-1)), ny),
                    simd::select(cap, V(0), v)};
    return normalize(fr.l0 * n.x + fr.l1 * n.y + fr.l2 * n.z);
}

struct SplinePrismKind {
    using Table = SplinePrismSoA;
    static constexpr const char* name = "spline_prism";
    static constexpr bool bounded = true;

    template <class V>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        accept_candidate(hit, spline_prism_candidate(ray, s, i, hit.t), i, kind);
    }
    template <class V>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return spline_prism_candidate(ray, s, i, ray.t_max).found;
    }
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>& p, const V& u, const V& v) noexcept {
        return spline_prism_normal<V>(s, prim, p, u, v);
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept { return stored_bounds(s, i); }
};

// ---- construction (scene compile time; spline_prism_build.cpp) --------------------------------

enum class ProfileSweep { linear, conic };

// A prism of the profile `loops` ((x, z) points, each loop as POV-Ray lists one sub-shape):
//   linear:    the loop's vertices, closed implicitly (at least 3);
//   quadratic: a guide point, then on-curve points whose last repeats the first (at least 4);
//              each segment runs between consecutive on-curve points, its start tangent half
//              the difference of its neighbours;
//   cubic:     a control point, on-curve points whose last repeats the first, a control point
//              (at least 5): Catmull-Rom segments;
//   bezier:    groups of four (start, two controls, end), each group's start its predecessor's
//              end and the last end the first start (a multiple of 4).
// Swept along y over [y_lo, y_hi] (linear) or scaled by y toward the origin (conic, 0 <= y_lo),
// placed by object_to_world. Ends that must repeat may differ by 1e-9 of the profile's size;
// they are then made equal. Throws std::invalid_argument naming the first rule broken (heights,
// point counts, an unclosed loop, a first loop without area, non-finite values, a singular
// transform).
LANECAST_INTERNAL_API SplinePrismSoA::Row make_spline_prism(const std::vector<std::vector<std::pair<double, double>>>& loops,
                                                             ProfileSpline spline, ProfileSweep sweep, double y_lo,
                                                             double y_hi, const Affine3& object_to_world);

// A table of the given rows (tests, benchmarks).
inline SplinePrismSoA spline_prism_table(const std::vector<SplinePrismSoA::Row>& rows,
                                         const std::vector<std::int32_t>& materials) {
    SplinePrismSoA s;
    s.resize(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) s.set(i, rows[i], i < materials.size() ? materials[i] : 0);
    return s;
}

}  // namespace lanecast
