// SPDX-License-Identifier: Apache-2.0
// src/geometry/torus.hpp — ray/torus intersection over the lane type V, and torus construction.
//
// Each torus lives in its own unit frame (TorusSoA): x = L (w - center), where the torus is
// (sqrt(x^2 + z^2) - 1)^2 + y^2 = rho^2 (major radius 1, axis y, rho = r/R < 1). Any affine
// transform (and the 1/R rescale of t) is folded into L at compile
// time; the ray direction is not normalised, so t is the caller's ray parameter throughout.
// Rays are varying and the torus uniform (or one ray against width_v<V> tori).
//
// The kernel follows POV-Ray's torus.cpp structure (bound, then move the origin close, then
// solve) with lanecast's own choices:
//  1. Bounding-volume rejection: the ray's segment inside the bounding ellipsoid
//     x^2 + z^2 + k^2 y^2 <= (1 + rho)^2 with k^2 = (1 + rho) / rho (Ray Tracing Gems ch. 7 sphere
//     form on the y-stretched ray, fma perpendicular) and the slab |y| <= rho, both padded by
//     about 16 ulp of the stretched origin's magnitude so rounding never rejects a real hit.
//     That ellipsoid is the tightest one about the torus's equator: at tube angle theta its slack
//     is rho (1 - cos theta)^2 >= 0, and it is tighter than the sphere |x| <= 1 + rho away from the
//     equator (a y semi-axis of sqrt(rho (1 + rho)), not 1 + rho). A segment that then lies
//     entirely in the hole, sqrt(x^2 + z^2) < 1 - rho at both ends (x^2 + z^2 is convex along a
//     line, so at every point between), cannot reach the tube either. Lanes outside are dead; if
//     every lane is dead the kernel returns (the solver has its own packet-level skips,
//     quartic.hpp). The ellipsoid and the hole remove packets without a hit that passed the
//     sphere and the slab.
//  2. The origin is moved to the segment's entry (POV-Ray's "Closer"), P = o + t_entry d with one
//     rounding per component (fma): after the move |P| <= 1 + rho (the ellipsoid lies in that
//     sphere), so the quartic's coefficients are O(1) however far the torus is (the D/R = 1e4
//     case of T-Q2), and the direction is normalised there (s = |d| (t - t_entry)).
//  3. The quartic in s (POV-Ray's coefficients with R = 1):
//       k1 = P.P - 1 - rho^2, k2 = P.D,  s^4 + 4 k2 s^3 + 2 (k1 + 2 (k2^2 + Dy^2)) s^2
//       + 4 (k1 k2 + 2 Py Dy) s + k1^2 + 4 (Py^2 - rho^2) = 0,
//     solved on [0, s_max] by one of two solvers (QuarticSolver):
//       * isolate (default): derivative root isolation + safeguarded Halley (quartic.hpp). Sign
//         tests and the Newton polish use g(x) = (sqrt(x^2 + z^2) - 1)^2 + y^2 - rho^2, which has
//         the sign of the quartic (the quartic is g times (sqrt(x^2+z^2) + 1)^2 + y^2 - rho^2 > 0)
//         but no cancellation for thin tubes (g ~ 2 rho * distance, not R^2 r^2 out of R^4).
//       * ferrari: the closed form, each real root polished by 2 Newton steps on g and kept only
//         if inside [0, s_max] with a small residual |g| (rejects the spurious roots near the
//         axis). Fails some hard cases (tests document which), and is not faster: the
//         isolating solver skips work per packet, this one cannot (docs/performance.md, Kernels).
//  Normal: grad g at the hit (no cancellation), mapped to world space by L^T ((T^-1)^T rule).
#pragma once

#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "soa/transform.hpp"
#include "src/geometry/accuracy.hpp"
#include "src/geometry/own_frame.hpp"
#include "src/geometry/quartic.hpp"
#include "src/geometry/sphere.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lanecast {

enum class QuarticSolver { isolate, ferrari };
inline constexpr QuarticSolver kDefaultQuarticSolver = QuarticSolver::isolate;
// The accuracy knob torus = isolate | ferrari (src/geometry/accuracy.hpp) picks the solver.
template <class P>
inline constexpr QuarticSolver kSolverOf = P::torus == TorusMethod::ferrari ? QuarticSolver::ferrari : QuarticSolver::isolate;

// An ObjectFrame (own_frame.hpp) plus the tube radius and the bound's stretch.
template <class V>
struct TorusFrame {
    Vec3<V> center;
    Vec3<V> l0, l1, l2;  // rows of the world-to-unit-frame linear map
    V rho;
    V bound_y_scale;  // k = sqrt((1 + rho) / rho), the bounding ellipsoid's y stretch (step 1)
};

// k of step 1, at scene compile time.
inline double torus_bound_y_scale(double rho) noexcept { return std::sqrt((1 + rho) / rho); }


// g at x = P + s D, and its Newton step along the unit direction D, step = g / g' with
// g' = 2 (y Dy + (q - 1) radial / q), written as g q / (2 (q y Dy + (q - 1) radial)): one division
// instead of two. On the axis (q = 0) the step is 0 / 0 (NaN): callers keep only finite steps.
template <class V>
inline V torus_g(const Vec3<V>& P, const Vec3<V>& D, const V& rho2, const V& s, V& step) noexcept {
    const Vec3<V> x{simd::fma(s, D.x, P.x), simd::fma(s, D.y, P.y), simd::fma(s, D.z, P.z)};
    const V q = simd::sqrt(simd::fma(x.x, x.x, x.z * x.z));
    const V qm = q - V(1);
    const V radial = simd::fma(x.x, D.x, x.z * D.z);
    const V g = simd::fma(qm, qm, simd::fma(x.y, x.y, simd::neg(rho2)));
    step = (g * q) / (V(2) * simd::fma(q * x.y, D.y, qm * radial));
    return g;
}

// The first surface distance t in [t_min, t_max] (found lanes), for any accepted ray range.
template <class V>
struct TorusHit {
    simd::mask_t<V> found;
    V t;
};

// Steps 1-3 for one packet: the bounded segment, the moved origin and the quartic. Lane
// invariant: outside `live` every value is finite and unused.
template <class V>
struct TorusSetup {
    simd::mask_t<V> live;
    V lo, hi, shift, len, inv_len, s_min, s_max, s_end, rho2;
    Vec3<V> P, D;
    Quartic<V> f;
};

// MoveOrigin = false is the naive variant kept for the tests (solve about the ray origin itself).
// Returns with live all false (and nothing else computed) when no lane meets the bound.
template <bool MoveOrigin, class V>
[[gnu::always_inline]] inline TorusSetup<V> torus_setup(const RayPacket<V>& ray, const TorusFrame<V>& fr, const V& t_max) noexcept {
    const V inf = lit<V>(std::numeric_limits<double>::infinity());
    const Vec3<V> o = apply_rows(fr, ray.org - fr.center);
    const Vec3<V> d = apply_rows(fr, ray.dir);
    const V rho = fr.rho;
    // 1. Bounding ellipsoid: the sphere test on the ray stretched by k in y (t is unchanged).
    const Vec3<V> oe{o.x, o.y * fr.bound_y_scale, o.z};
    const Vec3<V> de{d.x, d.y * fr.bound_y_scale, d.z};
    const V pad = lit<V>(1e-6) * (max_abs_component(oe) + V(2));
    const V rb = V(1) + rho + pad;
    const V ae = dot_fma(de, de);
    const V be = dot_fma(oe, de);
    const V inv_a = V(1) / ae;
    const V tc = be * inv_a;
    // Entry and exit tc -+ h from the perpendicular l (no cancellation in h^2, RTG ch. 7); the
    // subtraction tc - h loses nothing either: both are accurate, and an error of an ulp of tc
    // only moves the entry along the ray (the origin move below uses the same value).
    const Vec3<V> l{simd::fma(simd::neg(tc), de.x, oe.x), simd::fma(simd::neg(tc), de.y, oe.y), simd::fma(simd::neg(tc), de.z, oe.z)};
    const V h2 = inv_a * simd::fma(simd::neg(l.x), l.x, simd::fma(simd::neg(l.y), l.y, simd::fma(simd::neg(l.z), l.z, rb * rb)));
    const simd::mask_t<V> in_sphere = h2 >= V(0);
    TorusSetup<V> u;
    // Packets that miss the ellipsoid leave before the square root, the slab and the hole.
    if (simd::none(in_sphere)) {
        u.live = in_sphere;
        return u;
    }
    const V h = simd::sqrt(simd::select(in_sphere, h2, V(0)));
    const V s0 = simd::neg(tc + h), s1 = h - tc;
    // ... and the slab |y| <= rho (padded).
    const V ys = rho + pad;
    const simd::mask_t<V> flat = d.y == V(0);
    const simd::mask_t<V> in_slab = simd::abs(o.y) <= ys;
    const V inv_dy = V(1) / d.y;  // +-Inf where flat (those lanes take the `flat` selects)
    const V ya = (simd::neg(ys) - o.y) * inv_dy, yb = (ys - o.y) * inv_dy;
    const V slab_lo = simd::select(flat, simd::select(in_slab, simd::neg(inf), inf), simd::min(ya, yb));
    const V slab_hi = simd::select(flat, simd::select(in_slab, inf, simd::neg(inf)), simd::max(ya, yb));
    u.lo = simd::max(simd::max(s0, slab_lo), ray.t_min);
    const V exit = simd::min(s1, slab_hi);  // the bound's exit, whatever t_max is
    u.hi = simd::min(exit, t_max);
    // ... and the hole: both ends of [lo, exit] inside the cylinder of radius 1 - rho - pad.
    const V hole = V(1) - rho - pad;
    const V xl = simd::fma(u.lo, d.x, o.x), zl = simd::fma(u.lo, d.z, o.z);
    const V xe = simd::fma(exit, d.x, o.x), ze = simd::fma(exit, d.z, o.z);
    const V hole2 = hole * hole;
    const simd::mask_t<V> in_hole = (hole > V(0)) && (simd::fma(xl, xl, zl * zl) < hole2) &&
                                    (simd::fma(xe, xe, ze * ze) < hole2);
    u.live = in_sphere && (u.lo <= u.hi) && (ray.t_min <= t_max) && simd::mask_not(in_hole);  // NaN: false
    if (simd::none(u.live)) return u;
    u.lo = simd::select(u.live, u.lo, V(0));
    u.hi = simd::select(u.live, u.hi, V(0));
    const V end = simd::select(u.live, exit, V(0));
    // 2. Move the origin to the segment entry; unit direction there.
    u.shift = MoveOrigin ? u.lo : V(0);
    u.P = {simd::fma(u.shift, d.x, o.x), simd::fma(u.shift, d.y, o.y), simd::fma(u.shift, d.z, o.z)};
    u.len = simd::select(u.live, simd::sqrt(dot_fma(d, d)), V(1));
    u.inv_len = V(1) / u.len;
    u.D = d * u.inv_len;
    u.s_min = (u.lo - u.shift) * u.len;  // 0 when the origin moved
    u.s_max = (u.hi - u.shift) * u.len;
    u.s_end = (end - u.shift) * u.len;  // >= s_max
    // 3. The quartic.
    u.rho2 = rho * rho;
    // In fma, so the coefficients are ready sooner (they start the solver's latency chain) and
    // round less: k1 = P.P - (1 + rho^2), c2 = 2 k1 + 4 (k2^2 + Dy^2), c1 = 4 (k1 k2 + 2 Py Dy),
    // c0 = k1^2 + 4 (Py^2 - rho^2) (the factors 2 and 4 are exact).
    const V k1 = simd::fma(u.P.x, u.P.x, simd::fma(u.P.y, u.P.y, simd::fma(u.P.z, u.P.z, simd::neg(V(1) + u.rho2))));
    const V k2 = dot_fma(u.P, u.D);
    u.f = {V(4) * k2, simd::fma(V(4), simd::fma(k2, k2, u.D.y * u.D.y), k1 + k1),
           V(4) * simd::fma(k1, k2, (u.P.y + u.P.y) * u.D.y), simd::fma(k1, k1, V(4) * simd::fma(u.P.y, u.P.y, simd::neg(u.rho2)))};
    return u;
}

template <QuarticSolver Solver, bool MoveOrigin, class V>
[[gnu::always_inline]] inline TorusHit<V> torus_first_hit_body(const RayPacket<V>& ray, const TorusFrame<V>& fr,
                                                               const V& t_max) noexcept {
    // The roots are searched on the whole bounded segment [s_min, s_end], not cut at t_max, and
    // t_max is applied to the result: the same first root, but the solver's long dependency chain
    // no longer waits for the previous primitive's hit.t (closest-hit loops overlap consecutive
    // primitives). t_max still gates the early-out (a branch, not a data dependency).
    const TorusSetup<V> u = torus_setup<MoveOrigin>(ray, fr, t_max);
    if (simd::none(u.live)) return {u.live, t_max};
    const V inf = lit<V>(std::numeric_limits<double>::infinity());
    const auto g = [&](const V& s, V& step) { return torus_g(u.P, u.D, u.rho2, s, step); };
    simd::mask_t<V> found;
    V s;
    if constexpr (Solver == QuarticSolver::isolate) {
        const FirstRoot<V> r = first_root_isolated(u.f, u.s_min, u.s_end, g);
        found = r.found;
        s = r.x;
    } else {
        const QuarticRoots<V> r = solve_quartic_ferrari(u.f.c3, u.f.c2, u.f.c1, u.f.c0);
        // Residual band: |g| <= 2 rho * (1e-4 rho + 1e-6), a point within ~1e-4 r (+ 1e-6 R) of the tube.
        const V tol = V(2) * fr.rho * (lit<V>(1e-4) * fr.rho + lit<V>(1e-6));
        found = simd::mask_of<V>(false);
        s = inf;
        for (int k = 0; k < 4; ++k) {
            V x = r.x[k];
            for (int it = 0; it < 2; ++it) {
                V step;
                g(x, step);
                const V xn = x - step;
                x = simd::select(simd::is_finite(xn), xn, x);
            }
            V step;
            const simd::mask_t<V> ok =
                r.real[k] && (x >= u.s_min) && (x <= u.s_end) && (simd::abs(g(x, step)) <= tol);
            s = simd::select(ok && (x < s), x, s);
            found = found || ok;
        }
    }
    const V t = u.shift + s * u.inv_len;
    found = found && u.live && (t >= ray.t_min) && (t <= t_max) && simd::is_finite(t);
    return {found, t};
}

// The first span of the solid torus along the segment [t_min, t_max], for CSG: [t_enter, t_exit]
// with t_enter = the segment start (t_min) when it starts inside the tube and t_exit = the segment's end
// (bound exit or t_max) when it ends inside. A segment can cross the solid twice; later spans are
// not reported (a CSG walker asks again from t_exit). Isolating solver only (two roots at once).
template <class V>
[[gnu::always_inline]] inline SolidInterval<V> torus_first_interval_body(const RayPacket<V>& ray,
                                                                         const TorusFrame<V>& fr) noexcept {
    const TorusSetup<V> u = torus_setup<true>(ray, fr, ray.t_max);
    if (simd::none(u.live)) return {u.live, ray.t_min, ray.t_min};
    const auto g = [&](const V& s, V& step) { return torus_g(u.P, u.D, u.rho2, s, step); };
    const FirstRoots<V, 2> r = first_roots_isolated<2>(u.f, u.s_min, u.s_max, g);
    V step;
    const simd::mask_t<V> inside_start = simd::mask_not(g(u.s_min, step) > V(0));
    const V s_enter = simd::select(inside_start, u.s_min, r.x[0]);
    const simd::mask_t<V> exit_found = (inside_start && r.found[0]) || (simd::mask_not(inside_start) && r.found[1]);
    const V s_exit = simd::select(exit_found, simd::select(inside_start, r.x[0], r.x[1]), u.s_max);
    const V t_enter = simd::select(inside_start, u.lo, u.shift + s_enter * u.inv_len);
    const V t_exit = u.shift + s_exit * u.inv_len;
    const simd::mask_t<V> valid = u.live && (inside_start || r.found[0]) && simd::is_finite(t_exit);
    return {valid, simd::select(valid, t_enter, ray.t_min), simd::select(valid, t_exit, ray.t_min)};
}

// Torus i of s as the frame every lane tests (a broadcast of its columns).
template <class V>
inline TorusFrame<V> torus_frame_at(const TorusSoA& s, std::size_t i) noexcept {
    return {{column_broadcast<V>(s.center_x, i), column_broadcast<V>(s.center_y, i), column_broadcast<V>(s.center_z, i)},
            {column_broadcast<V>(s.l0x, i), column_broadcast<V>(s.l0y, i), column_broadcast<V>(s.l0z, i)},
            {column_broadcast<V>(s.l1x, i), column_broadcast<V>(s.l1y, i), column_broadcast<V>(s.l1z, i)},
            {column_broadcast<V>(s.l2x, i), column_broadcast<V>(s.l2y, i), column_broadcast<V>(s.l2z, i)},
            column_broadcast<V>(s.rho, i), column_broadcast<V>(s.bound_y_scale, i)};
}

// The kernels out of line, once per lane type, against torus i of a TorusSoA. For the build's
// lane types the instantiations are compiled in one translation unit,
// src/geometry/torus_kernels.cpp, with GCC's register-pressure aware scheduling before allocation
// (-fschedule-insns -fsched-pressure; CMakeLists.txt): the kernel's live values exceed the 16 ymm
// registers, and the default order spills values this order keeps in registers. The flags stay
// out of the other translation units, whose traversals they slow down (docs/performance.md, Kernels).
// The kernels take the table and the index rather than a TorusFrame: they broadcast the columns
// themselves, so a lockstep pair's two halves share one register per field, where a frame passed
// in would be two copies on the stack.
template <class V>
struct TorusKernels {
    [[gnu::noinline]] static TorusHit<V> first_hit_isolate(const RayPacket<V>& ray, const TorusSoA& s, std::size_t i,
                                                           const V& t_max) noexcept {
        return torus_first_hit_body<QuarticSolver::isolate, true>(ray, torus_frame_at<V>(s, i), t_max);
    }
    [[gnu::noinline]] static TorusHit<V> first_hit_ferrari(const RayPacket<V>& ray, const TorusSoA& s, std::size_t i,
                                                           const V& t_max) noexcept {
        return torus_first_hit_body<QuarticSolver::ferrari, true>(ray, torus_frame_at<V>(s, i), t_max);
    }
    [[gnu::noinline]] static SolidInterval<V> first_interval(const RayPacket<V>& ray, const TorusSoA& s,
                                                             std::size_t i) noexcept {
        return torus_first_interval_body(ray, torus_frame_at<V>(s, i));
    }
};
extern template struct TorusKernels<float>;
extern template struct TorusKernels<simd::floatv>;
extern template struct TorusKernels<simd::floatv_pair>;
#if LANECAST_HAS_LANES16
extern template struct TorusKernels<simd::floatv16>;
extern template struct TorusKernels<simd::floatv16_pair>;
#endif

// The first hit of torus i of s in [t_min, t_max] (MoveOrigin = false: the naive variant the
// tests compare with, inline).
template <QuarticSolver Solver, bool MoveOrigin = true, class V>
inline TorusHit<V> torus_first_hit(const RayPacket<V>& ray, const TorusSoA& s, std::size_t i, const V& t_max) noexcept {
    if constexpr (!MoveOrigin)
        return torus_first_hit_body<Solver, false>(ray, torus_frame_at<V>(s, i), t_max);
    else if constexpr (Solver == QuarticSolver::isolate)
        return TorusKernels<V>::first_hit_isolate(ray, s, i, t_max);
    else
        return TorusKernels<V>::first_hit_ferrari(ray, s, i, t_max);
}
template <class V>
inline SolidInterval<V> torus_first_interval(const RayPacket<V>& ray, const TorusSoA& s, std::size_t i) noexcept {
    return TorusKernels<V>::first_interval(ray, s, i);
}

template <QuarticSolver Solver = kDefaultQuarticSolver, class V>
inline void intersect_torus(const RayPacket<V>& ray, const TorusSoA& s, std::size_t i, std::int32_t kind,
                            HitPacket<V>& hit) noexcept {
    const TorusHit<V> h = torus_first_hit<Solver>(ray, s, i, hit.t);
    const simd::index_t<V> prim = simd::index_of<V>(static_cast<std::int32_t>(i));
    const simd::mask_t<V> accept = h.found && closer_than(hit, h.t, prim, kind);
    blend_hit_if_any(hit, accept, h.t, V(0), V(0), prim, kind);
}

template <QuarticSolver Solver = kDefaultQuarticSolver, class V>
inline simd::mask_t<V> occluded_torus(const RayPacket<V>& ray, const TorusSoA& s, std::size_t i) noexcept {
    return torus_first_hit<Solver>(ray, s, i, ray.t_max).found;
}

// Unit world-space normal at world point p: L^T grad g(L (p - center)).
template <class V>
inline Vec3<V> torus_normal(const TorusFrame<V>& fr, const Vec3<V>& p) noexcept {
    const Vec3<V> x = apply_rows(fr, p - fr.center);
    const V q = simd::sqrt(x.x * x.x + x.z * x.z);
    const V k = simd::select(q > V(0), (q - V(1)) / q, V(0));
    const Vec3<V> n{k * x.x, x.y, k * x.z};
    const Vec3<V> w = fr.l0 * n.x + fr.l1 * n.y + fr.l2 * n.z;
    return normalize(w);
}

struct TorusKind {
    using Table = TorusSoA;
    static constexpr const char* name = "torus";
    static constexpr bool bounded = true;
    static constexpr unsigned accuracy_knobs = kKnobTorus;
    // Two packets in lockstep at BVH leaves (src/accel/leaf_kernels.hpp): the solver is a chain of
    // dependent Halley steps, which two independent chains overlap.
    static constexpr bool lockstep_pairs = true;

    template <class V, class P = DefaultAccuracy>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        intersect_torus<kSolverOf<P>>(ray, s, i, kind, hit);
    }
    template <class V, class P = DefaultAccuracy>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return occluded_torus<kSolverOf<P>>(ray, s, i);
    }
    // The first entry/exit span of the solid along the ray segment (CSG).
    template <class V>
    static SolidInterval<V> interval(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return torus_first_interval(ray, s, i);
    }
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>& p, const V&, const V&) noexcept {
        using simd::gather;
        const TorusFrame<V> fr{{gather<V>(s.center_x.data(), prim), gather<V>(s.center_y.data(), prim),
                                gather<V>(s.center_z.data(), prim)},
                               {gather<V>(s.l0x.data(), prim), gather<V>(s.l0y.data(), prim), gather<V>(s.l0z.data(), prim)},
                               {gather<V>(s.l1x.data(), prim), gather<V>(s.l1y.data(), prim), gather<V>(s.l1z.data(), prim)},
                               {gather<V>(s.l2x.data(), prim), gather<V>(s.l2y.data(), prim), gather<V>(s.l2z.data(), prim)},
                               gather<V>(s.rho.data(), prim), gather<V>(s.bound_y_scale.data(), prim)};
        return torus_normal(fr, p);
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept { return stored_bounds(s, i); }
};

// ---- construction (double, scene compile time) -------------------------------------------------

struct TorusPrimitive {
    Vec3<double> center{0, 0, 0};
    Affine3 to_unit;  // world-to-unit-frame linear map (translation unused)
    double rho = 0;
    Bounds3f bounds;
};

// A torus of major radius R and minor radius r about the object's y axis, placed by
// object_to_world. Throws std::invalid_argument on a singular or non-finite transform, or unless
// 0 < r < R (spindle and horn tori, r >= R, are not supported).
inline TorusPrimitive make_torus(double major, double minor, const Affine3& object_to_world) {
    if (!object_to_world.invertible()) throw std::invalid_argument("transform is singular or not finite");
    if (!(std::isfinite(major) && std::isfinite(minor) && minor > 0 && major > minor))
        throw std::invalid_argument("torus radii must be finite with 0 < minor < major");
    TorusPrimitive t;
    t.center = object_to_world.translation();
    Affine3 linear = object_to_world;
    linear.m[0][3] = linear.m[1][3] = linear.m[2][3] = 0;
    t.to_unit = then(linear.inverse(), Affine3::scale({1 / major, 1 / major, 1 / major}));
    t.rho = minor / major;
    const double e = major + minor;
    Vec3<double> lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    Vec3<double> hi = lo * -1.0;
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3<double> p{(corner & 1) ? e : -e, (corner & 2) ? minor : -minor, (corner & 4) ? e : -e};
        const Vec3<double> w = linear.point(p);
        lo = {std::min(lo.x, w.x), std::min(lo.y, w.y), std::min(lo.z, w.z)};
        hi = {std::max(hi.x, w.x), std::max(hi.y, w.y), std::max(hi.z, w.z)};
    }
    const double pad = 1e-6 * e;
    const auto down = [](double v) { return std::nextafter(static_cast<float>(v), -std::numeric_limits<float>::infinity()); };
    const auto up = [](double v) { return std::nextafter(static_cast<float>(v), std::numeric_limits<float>::infinity()); };
    const Vec3<double> c = t.center;
    t.bounds.extend(Vec3<float>{down(c.x + lo.x - pad), down(c.y + lo.y - pad), down(c.z + lo.z - pad)});
    t.bounds.extend(Vec3<float>{up(c.x + hi.x + pad), up(c.y + hi.y + pad), up(c.z + hi.z + pad)});
    return t;
}

inline void store_torus(TorusSoA& s, std::size_t i, const TorusPrimitive& t, std::int32_t material) noexcept {
    float l[9];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) l[3 * r + c] = static_cast<float>(t.to_unit.m[r][c]);
    s.set(i, Vec3<float>{float(t.center.x), float(t.center.y), float(t.center.z)}, l, float(t.rho),
          float(torus_bound_y_scale(t.rho)), t.bounds.lo, t.bounds.hi, material);
}

}  // namespace lanecast
