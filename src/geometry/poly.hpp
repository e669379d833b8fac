// SPDX-License-Identifier: Apache-2.0
// src/geometry/poly.hpp — polynomial implicit surfaces (POV-Ray's `poly`), degree 2 to 8, over
// the lane type V, and their construction.
//
// The surface is f(x, y, z) = sum c_ijk x^i y^j z^k = 0 in the object's own frame x = L (w - c)
// (own_frame.hpp), clipped to an object-space box (PolyKind) or unbounded (UnboundedPolyKind);
// inside is f < 0, as POV-Ray's. Following the
// classic ray-casting treatment of implicit surfaces (the ray substituted into f gives a
// univariate polynomial whose least positive root is the hit, as for the sphere; Hanrahan, "Ray
// tracing algebraic surfaces", SIGGRAPH 1983), the kernel:
//  1. cuts the ray to the clip box (slabs) and to [t_min, t_max];
//  2. moves the origin to the point of that segment closest to the box centre (the object's
//     origin when unbounded), P = o + t0 d, and normalises the direction, D = d / |d|, so
//     x = P + s D with |P| no larger than the box and s in object units: the coefficients stay
//     O(box size^degree) however far the ray starts;
//  3. forms F(s) = f(P + s D) exactly as a polynomial in s (up to rounding) by nested Horner in
//     x, y and z over linear polynomials: G_ij = sum_k c_ijk Z^k, H_i = sum_j Y^j G_ij, F = sum_i
//     X^i H_i with X = Px + s Dx etc., POV-Ray's coefficient order being the Horner order;
//  4. finds F's first root in the segment by recursive derivative isolation (polynomial.hpp),
//     which also reports double roots, where |F| at a critical point is within the rounding
//     error of evaluating f there (kPolyTouchUlps: 16 n u sum |c_ijk| |x|^i |y|^j |z|^k);
//  normal: grad f, by Horner with derivatives, mapped to world space by L^T.
// Float lanes run steps 1-4 and the normal in double (poly_first_hit, poly_normal_of: why there).
// Lanes run the same steps (polynomial.hpp's invariants), so SIMD equals scalar bit for bit.
#pragma once

#include "soa/bounds.hpp"
#include "soa/poly.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "soa/transform.hpp"
#include "src/geometry/own_frame.hpp"
#include "src/geometry/polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace lanecast {

// p <- p * (a + b s), p of degree `deg` (entries above it are unused and overwritten).
template <int Cap, class V>
[[gnu::always_inline]] inline void poly_times_linear(V (&p)[Cap], int deg, const V& a, const V& b) noexcept {
    p[deg + 1] = p[deg] * b;
    for (int e = deg; e >= 1; --e) p[e] = simd::fma(p[e - 1], b, p[e] * a);
    p[0] = p[0] * a;
}

// F(s) = f(P + s D) for the degree-N surface whose coefficients (POV-Ray's order) start at coef.
template <int N, class V>
[[gnu::always_inline]] inline void poly_along_ray(const float* coef, const Vec3<V>& P, const Vec3<V>& D,
                                                  V (&F)[N + 1]) noexcept {
    int idx = 0;
    int fdeg = 0;
    for (int i = N; i >= 0; --i) {
        V H[N + 1];
        int hdeg = 0;
        for (int j = N - i; j >= 0; --j) {
            V G[N + 1];
            G[0] = V(coef[idx++]);
            for (int k = N - i - j - 1; k >= 0; --k) {
                poly_times_linear(G, N - i - j - 1 - k, P.z, D.z);
                G[0] = G[0] + V(coef[idx++]);
            }
            const int gdeg = N - i - j;
            if (j == N - i) {
                for (int e = 0; e <= gdeg; ++e) H[e] = G[e];
                hdeg = gdeg;
            } else {
                poly_times_linear(H, hdeg, P.y, D.y);
                ++hdeg;
                for (int e = 0; e <= gdeg; ++e) H[e] = H[e] + G[e];
            }
        }
        if (i == N) {
            for (int e = 0; e <= hdeg; ++e) F[e] = H[e];
            fdeg = hdeg;
        } else {
            poly_times_linear(F, fdeg, P.x, D.x);
            ++fdeg;
            for (int e = 0; e <= hdeg; ++e) F[e] = F[e] + H[e];
        }
    }
}

// sum |c_ijk| |x|^i |y|^j |z|^k at the point (ax, ay, az) = (|x|, |y|, |z|): the scale of f's
// terms there, which bounds the rounding error of f's value.
template <int N, class V>
[[gnu::always_inline]] inline V poly_terms_magnitude(const float* coef, const V& ax, const V& ay, const V& az) noexcept {
    int idx = 0;
    V f = V(0);
    for (int i = N; i >= 0; --i) {
        V h = V(0);
        for (int j = N - i; j >= 0; --j) {
            V g = V(std::fabs(coef[idx++]));
            for (int k = N - i - j - 1; k >= 0; --k) g = simd::fma(g, az, V(std::fabs(coef[idx++])));
            h = simd::fma(h, ay, g);
        }
        f = simd::fma(f, ax, h);
    }
    return f;
}

// grad f at x, by Horner with derivatives (value and partials carried through each level).
template <int N, class V>
[[gnu::always_inline]] inline Vec3<V> poly_gradient(const float* coef, const Vec3<V>& x) noexcept {
    int idx = 0;
    V f = V(0), fx = V(0), fy = V(0), fz = V(0);
    for (int i = N; i >= 0; --i) {
        V h = V(0), hy = V(0), hz = V(0);
        for (int j = N - i; j >= 0; --j) {
            V g = V(coef[idx++]), gz = V(0);
            for (int k = N - i - j - 1; k >= 0; --k) {
                gz = simd::fma(gz, x.z, g);
                g = simd::fma(g, x.z, V(coef[idx++]));
            }
            hy = simd::fma(hy, x.y, h);
            hz = simd::fma(hz, x.y, gz);
            h = simd::fma(h, x.y, g);
        }
        fx = simd::fma(fx, x.x, f);
        fy = simd::fma(fy, x.x, hy);
        fz = simd::fma(fz, x.x, hz);
        f = simd::fma(f, x.x, h);
    }
    return {fx, fy, fz};
}

// The rounding bound of step 4, in units of the terms' magnitude: 16 n unit roundoffs.
template <int N, class V>
inline constexpr double kPolyTouchUlps = 16.0 * N * (sizeof(simd::scalar_t<V>) == 8 ? 0x1p-53 : 0x1p-24);

template <class V>
struct PolyHit {
    simd::mask_t<V> found;
    V t;
};

template <class V>
struct PolyFrame {
    ObjectFrame<V> frame;
    Vec3<V> box_lo, box_hi;
};
template <class V>
inline PolyFrame<V> poly_frame_at(const PolySoA& s, std::size_t i) noexcept {
    return {object_frame_at<V>(s, i),
            {column_broadcast<V>(s.box_lo_x, i), column_broadcast<V>(s.box_lo_y, i), column_broadcast<V>(s.box_lo_z, i)},
            {column_broadcast<V>(s.box_hi_x, i), column_broadcast<V>(s.box_hi_y, i), column_broadcast<V>(s.box_hi_z, i)}};
}

template <int N, bool Bounded, class V>
inline PolyHit<V> poly_solve_segment(const PolySoA& s, std::size_t i, const RayPacket<V>& ray, const V& t_max,
                                     const Vec3<V>& o, const Vec3<V>& d, const V& lo, const V& hi,
                                     const simd::mask_t<V>& live, const Vec3<V>& center) noexcept;

// Hits of an unbounded surface (no clip box) farther than this from the object's origin, in
// object units, are not reported: the root search needs a finite interval, and Cauchy's bound on
// the roots grows without limit where the ray's leading coefficient vanishes (a ray along a
// paraboloid's axis direction).
inline constexpr double kPolyFarLimit = 1e6;

// Steps 1-4 for surface i of degree N in the lanes' own precision V: the first hit in [t_min,
// t_max]. Bounded: clipped to the row's box; otherwise (UnboundedPolyKind) the whole ray, the
// origin moved to the point closest to the object's origin, the segment cut to Cauchy's bound on
// F's roots and to kPolyFarLimit.
template <int N, bool Bounded = true, class V>
inline PolyHit<V> poly_first_hit_in(const PolySoA& s, std::size_t i, const RayPacket<V>& ray, const V& t_max) noexcept {
    using M = simd::mask_t<V>;
    const PolyFrame<V> pf = poly_frame_at<V>(s, i);
    const Vec3<V> o = apply_rows(pf.frame, ray.org - pf.frame.center);
    const Vec3<V> d = apply_rows(pf.frame, ray.dir);
    V lo = ray.t_min, hi = t_max;
    if constexpr (!Bounded) {
        const M live = (lo <= hi) && simd::is_finite(lo);  // NaN: false; t_max may be +Inf
        if (simd::none(live)) return {live, t_max};
        return poly_solve_segment<N, false>(s, i, ray, t_max, o, d, simd::select(live, lo, V(0)),
                                            simd::select(live, hi, V(-1)), live, Vec3<V>{V(0), V(0), V(0)});
    } else {
        // 1. The clip box's slabs.
        clip_to_box(o, d, pf.box_lo, pf.box_hi, lo, hi);
        const M live = (lo <= hi) && simd::is_finite(lo) && simd::is_finite(hi);  // NaN: false
        if (simd::none(live)) return {live, t_max};
        return poly_solve_segment<N, true>(s, i, ray, t_max, o, d, simd::select(live, lo, V(0)), simd::select(live, hi, V(0)),
                                           live, (pf.box_lo + pf.box_hi) * lit<V>(0.5));
    }
}

// Steps 2-4 on the segment [lo, hi] of the ray in object space (o, d), in the lanes of `live`
// (elsewhere lo and hi are finite and unused); `center` is the point the origin moves closest to.
template <int N, bool Bounded, class V>
inline PolyHit<V> poly_solve_segment(const PolySoA& s, std::size_t i, const RayPacket<V>& ray, const V& t_max,
                                     const Vec3<V>& o, const Vec3<V>& d, const V& lo, const V& hi,
                                     const simd::mask_t<V>& live, const Vec3<V>& center) noexcept {
    using M = simd::mask_t<V>;
    // 2. The origin moved to the segment's point closest to the centre.
    const V dd = dot_fma(d, d);
    const V tc = dot_fma(center - o, d) / dd;
    const V shift = simd::min(simd::max(simd::select(simd::is_finite(tc), tc, lo), lo), hi);
    const Vec3<V> P{simd::fma(shift, d.x, o.x), simd::fma(shift, d.y, o.y), simd::fma(shift, d.z, o.z)};
    const V len = simd::select(live, simd::sqrt(dd), V(1));
    const V inv_len = V(1) / len;
    const Vec3<V> D = d * inv_len;
    V s_lo = (lo - shift) * len, s_hi = (hi - shift) * len;
    // 3. F(s).
    const float* coef = s.coef.data() + s.coef_begin[i];
    V F[N + 1];
    poly_along_ray<N>(coef, P, D, F);
    if constexpr (!Bounded) {
        // Cauchy: every root has |s| <= 1 + max_{j < n} |c_j| / |c_n|, n the highest non-zero term.
        V prefix = simd::abs(F[0]), bound = lit<V>(kPolyFarLimit);
        for (int k = 1; k <= N; ++k) {
            const V ak = simd::abs(F[k]);
            bound = simd::select(ak > V(0), V(1) + prefix / ak, bound);
            prefix = simd::max(prefix, ak);
        }
        bound = simd::select(bound < lit<V>(kPolyFarLimit), bound, lit<V>(kPolyFarLimit));  // NaN: the limit
        s_lo = simd::max(s_lo, simd::neg(bound));
        s_hi = simd::min(s_hi, bound);
    }
    // 4. Its first root, double roots included.
    const V touch_scale = lit<V>(kPolyTouchUlps<N, V>);
    const auto touch_error = [&](const V& x, const V&) {
        return touch_scale * poly_terms_magnitude<N>(coef, simd::abs(simd::fma(x, D.x, P.x)),
                                                     simd::abs(simd::fma(x, D.y, P.y)), simd::abs(simd::fma(x, D.z, P.z)));
    };
    const PolyRoot<V> r = polynomial_first_root<N>(F, simd::select(live, s_lo, V(1)), simd::select(live, s_hi, V(0)),
                                                   touch_error);
    const V t = simd::fma(r.x, inv_len, shift);
    const M found = r.found && live && (t >= ray.t_min) && (t <= t_max) && simd::is_finite(t);
    return {found, t};
}

// The same in double precision for float lanes (soa/lanes/widen.hpp): the ray widened, steps 1-4
// in double, t rounded back to float. Float alone is too short for these surfaces: where the
// ray polynomial has a triple root (Taubin's heart meets every ray through its equator so: there
// f = g^3 - z^3 h), its root is good to about the cube root of the evaluation's relative error,
// 1e-2 of the surface's size in float (visible as a seam of self-shadowed points) and 1e-5 in
// double. The float variant, poly_first_hit_in on float lanes, is what the accuracy report and
// ctest -L hard compare with.
template <int N, bool Bounded = true, class V>
inline PolyHit<V> poly_first_hit(const PolySoA& s, std::size_t i, const RayPacket<V>& ray, const V& t_max) noexcept {
    using D = simd::double_part_t<V>;
    constexpr int kParts = simd::kDoubleParts<V>;
    D t[kParts];
    simd::mask_t<D> found[kParts];
    [&]<int... Part>(std::integer_sequence<int, Part...>) {
        const auto part = [&]<int P>(std::integral_constant<int, P>) {
            using simd::widen;
            const RayPacket<D> r{{widen<P>(ray.org.x), widen<P>(ray.org.y), widen<P>(ray.org.z)},
                                 {widen<P>(ray.dir.x), widen<P>(ray.dir.y), widen<P>(ray.dir.z)},
                                 widen<P>(ray.t_min), widen<P>(t_max)};
            const PolyHit<D> h = poly_first_hit_in<N, Bounded>(s, i, r, r.t_max);
            t[P] = simd::select(h.found, h.t, D(0));
            found[P] = h.found;
        };
        (part(std::integral_constant<int, Part>{}), ...);
    }(std::make_integer_sequence<int, kParts>{});
    const V tf = simd::narrow<V>(t);
    const simd::mask_t<V> hit = simd::narrow_mask<V>(found) && (tf >= ray.t_min) && (tf <= t_max);
    return {hit, simd::select(hit, tf, t_max)};
}

template <bool Bounded, class V>
inline PolyHit<V> poly_first_hit_any_degree(const PolySoA& s, std::size_t i, const RayPacket<V>& ray,
                                            const V& t_max) noexcept {
    switch (s.degree[i]) {
        case 2: return poly_first_hit<2, Bounded>(s, i, ray, t_max);
        case 3: return poly_first_hit<3, Bounded>(s, i, ray, t_max);
        case 4: return poly_first_hit<4, Bounded>(s, i, ray, t_max);
        case 5: return poly_first_hit<5, Bounded>(s, i, ray, t_max);
        case 6: return poly_first_hit<6, Bounded>(s, i, ray, t_max);
        case 7: return poly_first_hit<7, Bounded>(s, i, ray, t_max);
        default: return poly_first_hit<8, Bounded>(s, i, ray, t_max);
    }
}

// The unit world normal of surface i at world point p (every lane the same surface), computed in
// double for float lanes as the hit is (near a singular curve the gradient is tiny, and float
// gives its direction no digits), normalised there and rounded.
template <int N, class W>
inline Vec3<W> poly_normal_in(const PolySoA& s, std::size_t i, const Vec3<W>& p) noexcept {
    const ObjectFrame<W> fr = object_frame_at<W>(s, i);
    const Vec3<W> g = poly_gradient<N>(s.coef.data() + s.coef_begin[i], apply_rows(fr, p - fr.center));
    const Vec3<W> w = fr.l0 * g.x + fr.l1 * g.y + fr.l2 * g.z;
    // A point where the gradient vanishes (a singular point, or a surface f = g^2): +y.
    const W len2 = dot(w, w);
    const simd::mask_t<W> degenerate = simd::mask_not(simd::is_finite(len2) && (len2 > W(0)));
    return normalize(select(degenerate, Vec3<W>{W(0), W(1), W(0)}, w));
}
template <int N, class V>
inline Vec3<V> poly_normal_of(const PolySoA& s, std::size_t i, const Vec3<V>& p) noexcept {
    using D = simd::double_part_t<V>;
    constexpr int kParts = simd::kDoubleParts<V>;
    D nx[kParts], ny[kParts], nz[kParts];
    [&]<int... Part>(std::integer_sequence<int, Part...>) {
        const auto part = [&]<int P>(std::integral_constant<int, P>) {
            using simd::widen;
            const Vec3<D> n = poly_normal_in<N>(s, i, Vec3<D>{widen<P>(p.x), widen<P>(p.y), widen<P>(p.z)});
            nx[P] = n.x, ny[P] = n.y, nz[P] = n.z;
        };
        (part(std::integral_constant<int, Part>{}), ...);
    }(std::make_integer_sequence<int, kParts>{});
    return {simd::narrow<V>(nx), simd::narrow<V>(ny), simd::narrow<V>(nz)};
}
template <class V>
inline Vec3<V> poly_normal_any_degree(const PolySoA& s, std::size_t i, const Vec3<V>& p) noexcept {
    switch (s.degree[i]) {
        case 2: return poly_normal_of<2>(s, i, p);
        case 3: return poly_normal_of<3>(s, i, p);
        case 4: return poly_normal_of<4>(s, i, p);
        case 5: return poly_normal_of<5>(s, i, p);
        case 6: return poly_normal_of<6>(s, i, p);
        case 7: return poly_normal_of<7>(s, i, p);
        default: return poly_normal_of<8>(s, i, p);
    }
}

// The kernels of both kinds: Bounded, a clipped surface in the BVH; otherwise an unbounded one,
// tested against every ray (as planes are).
template <bool Bounded>
struct PolyKernels {
    using Table = PolySoA;
    static constexpr unsigned accuracy_knobs = 0;

    template <class V>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        const PolyHit<V> h = poly_first_hit_any_degree<Bounded>(s, i, ray, hit.t);
        const simd::index_t<V> prim = simd::index_of<V>(static_cast<std::int32_t>(i));
        blend_hit_if_any(hit, h.found && closer_than(hit, h.t, prim, kind), h.t, V(0), V(0), prim, kind);
    }
    template <class V>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return poly_first_hit_any_degree<Bounded>(s, i, ray, ray.t_max).found;
    }
    // Lanes may hit different surfaces (of different degrees): one uniform pass per distinct
    // surface in the packet, each lane taking its own surface's pass, so every lane computes
    // exactly what the scalar kernel does for it.
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>& p, const V&, const V&) noexcept {
        if constexpr (!simd::is_simd_v<V>) {
            return poly_normal_any_degree(s, static_cast<std::size_t>(prim), p);
        } else {
            const V id = simd::gather<V>(s.index.data(), prim);
            const V inf = V(std::numeric_limits<float>::infinity());
            simd::mask_t<V> remaining = simd::mask_of<V>(true);
            Vec3<V> w{V(0), V(0), V(0)};
            while (simd::any(remaining)) {
                const float first = simd::reduce_min(simd::select(remaining, id, inf));
                const simd::mask_t<V> mine = remaining && (id == V(first));
                w = select(mine, poly_normal_any_degree(s, static_cast<std::size_t>(first), p), w);
                remaining = remaining && simd::mask_not(mine);
            }
            return w;
        }
    }
};

struct PolyKind : PolyKernels<true> {
    static constexpr const char* name = "poly";
    static constexpr bool bounded = true;
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept { return stored_bounds(s, i); }
};
struct UnboundedPolyKind : PolyKernels<false> {
    static constexpr const char* name = "poly (unbounded)";
    static constexpr bool bounded = false;
};

// ---- construction (double, scene compile time) -------------------------------------------------

// Surface f = sum c_ijk x^i y^j z^k = 0 of the given degree (coefficients in POV-Ray's order),
// clipped to the object-space box [box_lo, box_hi] (unless !clipped: a row of UnboundedPolyKind,
// the box ignored), placed by object_to_world. Throws
// std::invalid_argument on a degree outside 2..8, a coefficient count other than
// poly_term_count(degree), a non-finite coefficient, all coefficients zero, an empty or
// non-finite box, or a singular transform.
inline PolySoA::Row make_poly(int degree, const std::vector<double>& coefficients, const Vec3<double>& box_lo,
                              const Vec3<double>& box_hi, const Affine3& object_to_world, bool clipped = true) {
    if (!object_to_world.invertible()) throw std::invalid_argument("transform is singular or not finite");
    if (degree < 2 || degree > kMaxPolyDegree)
        throw std::invalid_argument("a poly's degree must be 2 to " + std::to_string(kMaxPolyDegree));
    if (coefficients.size() != static_cast<std::size_t>(poly_term_count(degree)))
        throw std::invalid_argument("a poly of degree " + std::to_string(degree) + " needs " +
                                    std::to_string(poly_term_count(degree)) + " coefficients, got " +
                                    std::to_string(coefficients.size()));
    bool nonzero = false;
    for (double c : coefficients) {
        if (!std::isfinite(c) || std::fabs(c) > 1e30) throw std::invalid_argument("poly coefficients must be finite (|c| <= 1e30)");
        nonzero = nonzero || c != 0;
    }
    if (!nonzero) throw std::invalid_argument("a poly needs a non-zero coefficient");
    for (double v : {box_lo.x, box_lo.y, box_lo.z, box_hi.x, box_hi.y, box_hi.z})
        if (clipped && (!std::isfinite(v) || std::fabs(v) > 1e15)) throw std::invalid_argument("a poly's bounds must be finite");
    if (clipped && !(box_lo.x < box_hi.x && box_lo.y < box_hi.y && box_lo.z < box_hi.z))
        throw std::invalid_argument("a poly's bounds need lo < hi on every axis");
    PolySoA::Row r;
    const Vec3<double> c = object_to_world.translation();
    r.center = {float(c.x), float(c.y), float(c.z)};
    const Affine3 to_object = inverse_linear_part(object_to_world);
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) r.rows[3 * a + b] = float(to_object.m[a][b]);
    // The box is applied to L (w - center) in float: widened by a few float ulps so the rounded
    // frame never clips a point the double box holds; the world bounds contain the widened box.
    const auto down = [](double v) { return std::nextafter(std::nextafter(float(v), -INFINITY), -INFINITY); };
    const auto up = [](double v) { return std::nextafter(std::nextafter(float(v), INFINITY), INFINITY); };
    r.box_lo = {down(box_lo.x), down(box_lo.y), down(box_lo.z)};
    r.box_hi = {up(box_hi.x), up(box_hi.y), up(box_hi.z)};
    r.degree = degree;
    r.coefficients.assign(coefficients.begin(), coefficients.end());  // rounded to float
    if (clipped) {
        r.bounds = placed_box_bounds(object_to_world, {r.box_lo.x, r.box_lo.y, r.box_lo.z}, {r.box_hi.x, r.box_hi.y, r.box_hi.z});
    } else {  // UnboundedPolyKind: no box, no bounds
        r.box_lo = {-INFINITY, -INFINITY, -INFINITY};
        r.box_hi = {INFINITY, INFINITY, INFINITY};
    }
    return r;
}

}  // namespace lanecast
