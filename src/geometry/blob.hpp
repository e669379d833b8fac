// SPDX-License-Identifier: Apache-2.0
// src/geometry/blob.hpp — blobs: the surface where the summed field of spherical and cylindrical
// components reaches a threshold, as one kernel over the lane type V.
//
// Fields. A component is a segment (a point for a sphere) with radius r and strength s (s < 0
// subtracts); q = dist(x, segment)^2 / r^2, so a cylinder's field has hemispherical ends, as
// POV-Ray's blob cylinder. Two fields, each a decreasing function of q times s:
//  - polynomial (POV-Ray's blob; G. Wyvill, C. McPheeters, B. Wyvill, "Data structure for soft
//    objects", The Visual Computer 2(4), 1986, with POV-Ray's quartic falloff):
//    s (1 - q)^2 for q < 1, 0 beyond; support radius r;
//  - exponential (J. F. Blinn, "A Generalization of Algebraic Surface Drawing", ACM TOG 1(3),
//    1982): s (e^-q - floor) for e^-q > floor, 0 beyond, floor = kBlobCutoff threshold / |s|.
//    Blinn's field s e^-q has no support; lowering each component by kBlobCutoff threshold
//    keeps the field continuous (no surface appears where a component ends) and gives the
//    support radius r sqrt(ln(|s| / (kBlobCutoff threshold))). Against Blinn's untruncated field
//    the summed field differs by at most kBlobCutoff threshold per component reaching a point.
// The blob is {x : F(x) = sum of fields - threshold > 0}.
//
// Cells. split_blob() cuts the blob's box into cells (halving across the side that separates its
// components best) until a cell holds few components: each cell is a row of the scene BVH with its box and
// the components whose support reaches it, so a ray through a blob of 10,000 components costs
// the components near it, not all of them. Any surface point lies in a cell that lists every
// component whose support holds it, so each cell finds the surface inside it exactly.
//
// Intersection: a certified search on the ray's segment inside the cell box. Along the ray, q of
// a component is a convex function of t (the squared distance from a line's point to a convex
// set over r^2), so each field term is unimodal: over [a, b] it lies between its values at a
// and b and its value at the clamp to [a, b] of the component's closest approach t*; and its
// derivative -|field'(q)| dq/dt lies between the products of |field'| at the peak and at the
// ends with dq/dt at the ends (dq/dt increases with t). Summing these per-term bounds (positive
// and negative terms on their own sides) bounds F and dF/dt on [a, b] (interval arithmetic on
// the monotone field functions, with kBlobRoundingSlack for rounding). The search starts with
// the whole segment and in every lane, each step:
//  - F changes sign between a and b and dF/dt keeps its sign: one root, bracketed in [a, b];
//  - no sign change, and the bounds exclude 0 or dF/dt keeps its sign: no root; a = b, and the
//    step doubles;
//  - else the step halves (down to kBlobMinStep of the segment, where a sign change is taken
//    as the bracket and none as no root: features thinner than that may be missed).
// So the first root is the one bracketed (a sign change alone could hide three roots), and no
// part of the surface wider than the minimum step is skipped, however thin a neck is, as long
// as its field rises above the threshold; the bracket is then refined by regula falsi
// (Illinois) with a bisection every third step, kBlobRefineSteps at most.
// Lane invariants: every lane runs the same steps (a packet leaves a loop early only when no
// lane needs more); component data is uniform (the same in every lane); NaN or Inf in the ray
// gives no segment and no hit.
// Normal: -grad F = sum over components of (-dfield/dq) 2 (x - nearest point of the segment) /
// r^2, mapped to world space by L^T ((T^-1)^T rule).
#pragma once

#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "src/geometry/accuracy.hpp"
#include "src/geometry/exp.hpp"
#include "src/geometry/own_frame.hpp"
#include "src/internal_api.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace lanecast {

enum class BlobFieldKind : std::int32_t { polynomial = 0, exponential = 1 };

inline constexpr std::size_t kMaxBlobComponents = std::size_t{1} << 20;  // per blob
inline constexpr double kBlobCutoff = 1e-4;        // the exponential field's floor, in thresholds
inline constexpr std::size_t kBlobCellTarget = 12;  // cells with more components are split
inline constexpr int kBlobCellDepth = 24;           // at most this many halvings of the blob's box
inline constexpr int kBlobSearchSteps = 256;        // per cell and ray
inline constexpr int kBlobRefineSteps = 30;
inline constexpr float kBlobMinStep = 0x1p-20f;     // of the segment's length (and 4 ulps of t)
// Rounding allowance of the field bounds, times (sum of |strength| + threshold): each term's
// q carries a few roundings, amplified at most ~10x by the field functions (|q| <= ln(1/floor)),
// the exp up to kExpRelativeError; 2^-16 covers that with room.
inline constexpr float kBlobRoundingSlack = 0x1p-16f;

// One component, as the kernel reads it (uniform across lanes).
struct BlobComponentRow {
    float x, y, z, ax, ay, az, inv_len2, inv_r2, strength, floor, reach;
};
inline BlobComponentRow blob_component(const BlobSoA& s, std::size_t c) noexcept {
    return {s.comp_x[c],  s.comp_y[c],         s.comp_z[c],      s.comp_ax[c],       s.comp_ay[c],    s.comp_az[c],
            s.comp_inv_len2[c], s.comp_inv_r2[c], s.comp_strength[c], s.comp_floor[c], s.comp_reach[c]};
}

// q at p (the squared distance from p to the component's segment over r^2) and, along d, its
// derivative dq/dt = 2 (p - nearest point) . d / r^2.
template <class V>
struct BlobSample {
    V q, dq;
};
template <class V>
inline Vec3<V> blob_offset(const BlobComponentRow& k, const Vec3<V>& p) noexcept {
    Vec3<V> f{p.x - V(k.x), p.y - V(k.y), p.z - V(k.z)};
    if (k.inv_len2 != 0.0f) {  // a cylinder (uniform)
        const Vec3<V> a{V(k.ax), V(k.ay), V(k.az)};
        const V along = simd::min(simd::max(dot_fma(f, a) * V(k.inv_len2), V(0.0f)), V(1.0f));
        f = {simd::fma(simd::neg(along), a.x, f.x), simd::fma(simd::neg(along), a.y, f.y),
             simd::fma(simd::neg(along), a.z, f.z)};
    }
    return f;
}
template <class V>
inline V blob_q(const BlobComponentRow& k, const Vec3<V>& p) noexcept {
    const Vec3<V> f = blob_offset(k, p);
    return dot_fma(f, f) * V(k.inv_r2);
}
template <class V>
inline BlobSample<V> blob_sample(const BlobComponentRow& k, const Vec3<V>& p, const Vec3<V>& d) noexcept {
    const Vec3<V> f = blob_offset(k, p);
    return {dot_fma(f, f) * V(k.inv_r2), V(2.0f * k.inv_r2) * dot_fma(f, d)};
}

// The field of a unit-strength component at q (decreasing in q, 0 outside the support), and
// the magnitude of its derivative in q in `slope`.
template <bool Exponential, class V>
inline V blob_unit_field(const V& q, float floor, V& slope) noexcept {
    if constexpr (Exponential) {
        const V e = exp_nonpositive(simd::neg(q));
        const simd::mask_t<V> inside = e > V(floor);
        slope = simd::select(inside, e, V(0.0f));
        return simd::select(inside, e - V(floor), V(0.0f));
    } else {
        const V u = simd::max(V(1.0f) - q, V(0.0f));
        slope = u + u;
        return u * u;
    }
}
template <bool Exponential, class V>
inline V blob_unit_field(const V& q, float floor) noexcept {
    V slope;
    return blob_unit_field<Exponential>(q, floor, slope);
}

// The t of the ray's point o + t d closest to the component's segment (any t; dd = d . d).
template <class V>
inline V blob_closest_t(const BlobComponentRow& k, const Vec3<V>& o, const Vec3<V>& d, const V& inv_dd) noexcept {
    const Vec3<V> w{o.x - V(k.x), o.y - V(k.y), o.z - V(k.z)};
    const V dw = dot_fma(d, w);
    if (k.inv_len2 == 0.0f) return simd::neg(dw) * inv_dd;
    // min over t and s in [0, 1] of |w + t d - s a|^2: s of the two lines, clamped, then t for it.
    const Vec3<V> a{V(k.ax), V(k.ay), V(k.az)};
    const V da = dot_fma(d, a), aw = dot_fma(a, w);
    const V dd = V(1.0f) / inv_dd, aa = V(1.0f / k.inv_len2);
    const V denom = simd::fma(dd, aa, simd::neg(da * da));
    const V s_lines = simd::fma(dd, aw, simd::neg(da * dw)) / denom;  // parallel: NaN or Inf
    const V s = simd::min(simd::max(simd::select(simd::is_finite(s_lines), s_lines, V(0.0f)), V(0.0f)), V(1.0f));
    return simd::fma(s, da, simd::neg(dw)) * inv_dd;
}

template <class V>
struct BlobHit {
    simd::mask_t<V> found;
    V t;
};

namespace detail {

// The search and refinement on [lo, end] (object space o, d) in the lanes of `live`.
template <bool Exponential, class V>
inline BlobHit<V> blob_search(const BlobSoA& s, std::size_t i, const Vec3<V>& o, const Vec3<V>& d, const V& lo,
                              const V& end, simd::mask_t<V> live) noexcept {
    using M = simd::mask_t<V>;
    const std::size_t base = static_cast<std::size_t>(s.comp_begin[i]);
    const std::size_t n = static_cast<std::size_t>(s.comp_count[i]);
    const V threshold = V(s.threshold[i]), slack = V(s.slack[i]);
    const V inv_dd = V(1.0f) / dot_fma(d, d);
    const auto at = [&](const V& t) { return Vec3<V>{simd::fma(t, d.x, o.x), simd::fma(t, d.y, o.y), simd::fma(t, d.z, o.z)}; };
    const auto value = [&](const V& t) {
        const Vec3<V> p = at(t);
        V f = simd::neg(threshold);
        for (std::size_t c = base; c < base + n; ++c) {
            const BlobComponentRow k = blob_component(s, c);
            const V q = blob_q(k, p);
            if (simd::none(q < V(k.reach))) continue;  // 0 in every lane
            f = simd::fma(V(k.strength), blob_unit_field<Exponential>(q, k.floor), f);
        }
        return f;
    };

    // 1. The search: per lane a, F(a), the step h; bracket [xl, xh] once found.
    const V len = end - lo;
    V a = lo, fa = value(lo), h = len;
    V xl = lo, xh = end, fl = fa, fh = fa;
    M searching = live, found = simd::mask_of<V>(false);
    for (int step = 0; step < kBlobSearchSteps && simd::any(searching); ++step) {
        const V b = simd::min(a + h, end);
        const Vec3<V> pa = at(a), pb = at(b);
        // Bounds of F and of dF/dt on [a, b]; dF_scale: the size of the terms of dF/dt.
        V fb = simd::neg(threshold), f_hi = fb, f_lo = fb;
        V df_lo = V(0.0f), df_hi = V(0.0f), df_scale = V(0.0f);
        for (std::size_t c = base; c < base + n; ++c) {
            const BlobComponentRow k = blob_component(s, c);
            const V tm = simd::min(simd::max(blob_closest_t(k, o, d, inv_dd), a), b);
            const V qm = blob_q(k, at(tm));
            // The term's largest value on [a, b] is at tm: beyond reach there, it is 0 on all of
            // [a, b], and so is its slope, in every lane.
            if (simd::none(qm < V(k.reach))) continue;
            const BlobSample<V> sa = blob_sample(k, pa, d), sb = blob_sample(k, pb, d);
            V slope_a, slope_b, slope_m;
            const V ga = blob_unit_field<Exponential>(sa.q, k.floor, slope_a);
            const V gb = blob_unit_field<Exponential>(sb.q, k.floor, slope_b);
            const V gm = blob_unit_field<Exponential>(qm, k.floor, slope_m);
            // The term's range: its ends' values, and its peak at the closest approach (q convex).
            const V least = simd::min(ga, gb), most = simd::max(gm, simd::max(ga, gb));
            // Its derivative -|field'(q)| dq/dt: |field'| is largest at the smallest q (the
            // peak) and smallest at the largest q (an end); dq/dt increases along the ray
            // (q convex), so it lies between its values at the ends.
            const V slope_min = simd::min(slope_a, slope_b), slope_max = simd::max(slope_m, simd::max(slope_a, slope_b));
            const V dq_lo = simd::min(sa.dq, sb.dq), dq_hi = simd::max(sa.dq, sb.dq);
            const V p1 = slope_max * dq_lo, p2 = slope_max * dq_hi, p3 = slope_min * dq_lo, p4 = slope_min * dq_hi;
            const V g_lo = simd::neg(simd::max(simd::max(p1, p2), simd::max(p3, p4)));
            const V g_hi = simd::neg(simd::min(simd::min(p1, p2), simd::min(p3, p4)));
            const V str = V(k.strength);
            fb = simd::fma(str, gb, fb);
            if (k.strength > 0.0f) {  // uniform
                f_hi = simd::fma(str, most, f_hi), f_lo = simd::fma(str, least, f_lo);
                df_lo = simd::fma(str, g_lo, df_lo), df_hi = simd::fma(str, g_hi, df_hi);
            } else {
                f_hi = simd::fma(str, least, f_hi), f_lo = simd::fma(str, most, f_lo);
                df_lo = simd::fma(str, g_hi, df_lo), df_hi = simd::fma(str, g_lo, df_hi);
            }
            df_scale = simd::fma(V(std::fabs(k.strength)), slope_max * simd::max(simd::abs(dq_lo), simd::abs(dq_hi)), df_scale);
        }
        const V df_slack = df_scale * V(kBlobRoundingSlack);
        // F has no root on [a, b] (its bounds exclude 0), or at most one (dF/dt keeps its sign).
        const M clear = (f_hi + slack < V(0.0f)) || (f_lo - slack > V(0.0f));
        const M monotone = (df_lo > df_slack) || (df_hi < simd::neg(df_slack));
        const M cross = (fb > V(0.0f)) != (fa > V(0.0f));
        const V min_step = simd::max(len * V(kBlobMinStep), simd::abs(a) * V(0x1p-21f));
        const M small = h <= min_step;
        // A sign change with at most one root (or at the smallest step): the bracket. No sign
        // change and no root or one at most (so none): the interval is passed.
        const M bracket = searching && cross && (monotone || small);
        const M pass = searching && simd::mask_not(cross) && (clear || monotone || small);
        const M halve = searching && simd::mask_not(bracket) && simd::mask_not(pass);
        found = found || bracket;
        xl = simd::select(bracket, a, xl), xh = simd::select(bracket, b, xh);
        fl = simd::select(bracket, fa, fl), fh = simd::select(bracket, fb, fh);
        a = simd::select(pass, b, a), fa = simd::select(pass, fb, fa);
        h = simd::select(pass, h + h, simd::select(halve, h * V(0.5f), h));
        searching = searching && simd::mask_not(bracket) && simd::mask_not(pass && (b >= end));
    }

    // 2. Regula falsi with the Illinois rule (the end kept twice in a row has its value halved),
    // a bisection every third step; the hit is the bracket's midpoint.
    M refining = found, moved_low = simd::mask_of<V>(false), moved_high = simd::mask_of<V>(false);
    for (int step = 0; step < kBlobRefineSteps && simd::any(refining); ++step) {
        const V mid = simd::fma(xh - xl, V(0.5f), xl);
        const V secant = xh - fh * ((xh - xl) / (fh - fl));
        V c = (step % 3 == 2) ? mid : secant;
        c = simd::select((c > xl) && (c < xh), c, mid);  // NaN or outside: the midpoint
        const V fc = value(c);
        const M low = refining && simd::mask_not((fc > V(0.0f)) != (fl > V(0.0f)));
        const M high = refining && simd::mask_not(low);
        fh = simd::select(low && moved_low, fh * V(0.5f), fh);
        fl = simd::select(high && moved_high, fl * V(0.5f), fl);
        xl = simd::select(low, c, xl), fl = simd::select(low, fc, fl);
        xh = simd::select(high, c, xh), fh = simd::select(high, fc, fh);
        moved_low = low || (moved_low && simd::mask_not(refining));
        moved_high = high || (moved_high && simd::mask_not(refining));
        const V tol = simd::max(simd::abs(xl), simd::abs(xh)) * V(0x1p-22f);
        const M exact = refining && (fc == V(0.0f));  // on the surface: the bracket closes on c
        xl = simd::select(exact, c, xl), xh = simd::select(exact, c, xh);
        refining = refining && (xh - xl > tol) && simd::mask_not(exact);
    }
    return {found, simd::fma(xh - xl, V(0.5f), xl)};
}

}  // namespace detail

template <class V>
inline BlobHit<V> blob_first_hit(const BlobSoA& s, std::size_t i, const RayPacket<V>& ray, const V& t_max) noexcept {
    using M = simd::mask_t<V>;
    const ObjectFrame<V> fr = object_frame_at<V>(s, i);
    const Vec3<V> o = apply_rows(fr, ray.org - fr.center);
    const Vec3<V> d = apply_rows(fr, ray.dir);
    // The cell box's slabs.
    V lo = ray.t_min, hi = t_max;
    clip_to_box(o, d, Vec3<V>{V(s.cell_lo_x[i]), V(s.cell_lo_y[i]), V(s.cell_lo_z[i])},
                Vec3<V>{V(s.cell_hi_x[i]), V(s.cell_hi_y[i]), V(s.cell_hi_z[i])}, lo, hi);
    const M live = (lo <= hi) && simd::is_finite(lo) && simd::is_finite(hi) && simd::is_finite(dot_fma(d, d));
    if (simd::none(live)) return {live, t_max};
    const V seg_lo = simd::select(live, lo, V(0.0f)), seg_hi = simd::select(live, hi, V(0.0f));
    const Vec3<V> od = select(live, o, Vec3<V>{V(0.0f), V(0.0f), V(0.0f)});
    const Vec3<V> dd = select(live, d, Vec3<V>{V(1.0f), V(0.0f), V(0.0f)});
    if (s.field[i] == static_cast<std::int32_t>(BlobFieldKind::exponential))
        return detail::blob_search<true>(s, i, od, dd, seg_lo, seg_hi, live);
    return detail::blob_search<false>(s, i, od, dd, seg_lo, seg_hi, live);
}

template <class V>
inline Vec3<V> blob_normal(const BlobSoA& s, const simd::index_t<V>& prim, const Vec3<V>& p) noexcept {
    const ObjectFrame<V> rows = object_frame_rows_gather<V>(s, prim);
    const Vec3<V> center{simd::gather<V>(s.center_x.data(), prim), simd::gather<V>(s.center_y.data(), prim),
                         simd::gather<V>(s.center_z.data(), prim)};
    const Vec3<V> x = apply_rows(rows, p - center);
    const simd::index_t<V> begin = simd::gather_index<V>(s.comp_begin.data(), prim);
    const simd::index_t<V> count = simd::gather_index<V>(s.comp_count.data(), prim);
    const simd::mask_t<V> exponential =
        simd::to_float_mask(simd::gather_index<V>(s.field.data(), prim) == simd::index_of<V>(1));
    Vec3<V> n{V(0.0f), V(0.0f), V(0.0f)};
    for (std::int32_t k = 0; k < s.max_components; ++k) {
        const simd::mask_t<V> mine = simd::to_float_mask(simd::index_of<V>(k) < count);
        const simd::index_t<V> c = simd::select(mine, begin + simd::index_of<V>(k), simd::index_of<V>(0));
        const auto col = [&](const AlignedVector<float>& v) { return simd::gather<V>(v.data(), c); };
        Vec3<V> f = x - Vec3<V>{col(s.comp_x), col(s.comp_y), col(s.comp_z)};
        const Vec3<V> a{col(s.comp_ax), col(s.comp_ay), col(s.comp_az)};
        const V along = simd::min(simd::max(dot_fma(f, a) * col(s.comp_inv_len2), V(0.0f)), V(1.0f));
        f = {simd::fma(simd::neg(along), a.x, f.x), simd::fma(simd::neg(along), a.y, f.y), simd::fma(simd::neg(along), a.z, f.z)};
        const V inv_r2 = col(s.comp_inv_r2);
        const V q = dot_fma(f, f) * inv_r2;
        // -dfield/dq: 2 (1 - q) inside the support (polynomial), e^-q above the floor (exponential).
        const V e = exp_nonpositive(simd::neg(q));
        const V slope = simd::select(exponential, simd::select(e > col(s.comp_floor), e, V(0.0f)),
                                     V(2.0f) * simd::max(V(1.0f) - q, V(0.0f)));
        const V weight = simd::select(mine, col(s.comp_strength) * slope * inv_r2, V(0.0f));
        n = n + f * weight;
    }
    const Vec3<V> w = rows.l0 * n.x + rows.l1 * n.y + rows.l2 * n.z;
    // A point where the gradient vanishes (a saddle of the field exactly on the surface): +y.
    const simd::mask_t<V> zero = dot(w, w) == V(0.0f);
    return normalize(select(zero, Vec3<V>{V(0.0f), V(1.0f), V(0.0f)}, w));
}

struct BlobKind {
    using Table = BlobSoA;
    static constexpr const char* name = "blob";
    static constexpr bool bounded = true;
    static constexpr unsigned accuracy_knobs = 0;

    template <class V, class P = DefaultAccuracy>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        const BlobHit<V> h = blob_first_hit(s, i, ray, hit.t);
        const simd::index_t<V> prim = simd::index_of<V>(static_cast<std::int32_t>(i));
        blend_hit_if_any(hit, h.found && closer_than(hit, h.t, prim, kind), h.t, V(0.0f), V(0.0f), prim, kind);
    }
    template <class V, class P = DefaultAccuracy>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return blob_first_hit(s, i, ray, ray.t_max).found;
    }
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>& p, const V&, const V&) noexcept {
        return blob_normal(s, prim, p);
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept { return stored_bounds(s, i); }
};

// ---- construction (double, scene compile time: src/geometry/blob_build.cpp) ---------------------

// A sphere (cylinder = false: centre, radius) or a cylinder with hemispherical ends (from
// `center` to `end`), and its strength.
struct BlobComponent {
    Vec3<double> center{0, 0, 0};
    double radius = 1, strength = 1;
    bool cylinder = false;
    Vec3<double> end{0, 0, 0};
};

// A blob, or one cell of it (split_blob): the components reaching the object-space box
// [box_lo, box_hi], in the blob's own frame.
struct BlobPrimitive {
    Vec3<double> center{0, 0, 0};
    Affine3 to_object;  // world-to-object linear map (translation unused)
    Affine3 to_world;   // the blob's transform (cells' bounds)
    double threshold = 0.5;
    BlobFieldKind field = BlobFieldKind::polynomial;
    std::vector<BlobComponent> components;
    Vec3<double> box_lo{0, 0, 0}, box_hi{0, 0, 0};
    Bounds3f bounds;
};

// The radius within which a component's field is not 0.
LANECAST_INTERNAL_API double blob_support_radius(const BlobComponent& c, BlobFieldKind field, double threshold) noexcept;

// Throws std::invalid_argument unless 1..kMaxBlobComponents components with finite centres (and
// ends), radius > 0, a cylinder's ends apart, strength != 0 (for the exponential field |strength|
// > kBlobCutoff threshold, or the component has no support), at least one strength > 0,
// threshold > 0, and an invertible transform. The result is one cell holding every component
// (split_blob cuts it).
LANECAST_INTERNAL_API BlobPrimitive make_blob(double threshold, const std::vector<BlobComponent>& components,
                                              const Affine3& object_to_world,
                                              BlobFieldKind field = BlobFieldKind::polynomial);

// The cells of a blob (make_blob's one cell): while a cell lists more than kBlobCellTarget
// components, it is halved across the side (one wider than twice their mean support radius)
// whose halves list the fewest components in all, if any halving lists fewer in one half; each
// cell lists the components whose (padded) support box meets it, and is shrunk to the box of its
// positive components' supports (the surface lies inside them); cells without one are dropped.
LANECAST_INTERNAL_API std::vector<BlobPrimitive> split_blob(const BlobPrimitive& blob);

// The table of cells (one row each), with their materials.
LANECAST_INTERNAL_API BlobSoA blob_table(const std::vector<BlobPrimitive>& cells, const std::vector<std::int32_t>& materials);

}  // namespace lanecast
