// SPDX-License-Identifier: Apache-2.0
// src/geometry/blob.hpp — blobs (POV-Ray's `blob`, Wyvill's soft objects): the surface where the
// summed field of spherical components reaches a threshold, as one kernel over the lane type V.
//
// Component k (centre c_k, radius r_k, strength s_k; s_k < 0 subtracts) has the field
// s_k (1 - |x - c_k|^2 / r_k^2)^2 inside its sphere and 0 outside — POV-Ray's formula (G. Wyvill,
// C. McPheeters, B. Wyvill, "Data structure for soft objects", The Visual Computer 2(4), 1986,
// with POV-Ray's quartic falloff) — and the blob is {x : F(x) = sum of fields - threshold > 0}.
// Along a ray each field is a quartic in t between its sphere's entry and exit and 0 elsewhere,
// so F is a piecewise quartic, C1 at the joins (each field and its slope vanish at its sphere).
// The kernel (in the blob's own frame, x = L (w - center), t unchanged) steps through the
// spheres' entries and exits in increasing t, as the CSG kernel steps through crossings
// (csg.hpp): on each piece [t_a, t_b] the active components (those whose sphere contains the
// piece) are summed into one quartic in sigma = (t - t_a) / (t_b - t_a) in [0, 1], built about
// the piece's start point (no cancellation from a far ray origin), and the first root in [0, 1]
// is found by the torus's robust solver (quartic.hpp: derivative isolation, safeguarded Halley,
// the same fixed iteration counts in every lane). The first piece with a root gives the hit.
// The segment is first cut to the span of the positive components' spheres: outside them F <=
// -threshold < 0. A piece is solved only where F can reach 0 in some lane: F <= sum over the
// active positive components of s u_max^2 - threshold, u_max the largest value on the piece of
// the component's concave 1 - d^2 / r^2 (so rays through the spheres' outer shells, most of the
// rays that miss, skip the solver); the loop ends once no lane is left.
// Lane invariants: every lane runs the same steps and solver iterations (a packet leaves early
// only when no lane needs more); NaN or Inf in the ray gives no piece and no hit.
// Normal: -grad F = sum over the components containing x of 4 s_k (1 - d^2/r^2) (x - c_k) / r_k^2,
// mapped to world space by L^T ((T^-1)^T rule).
#pragma once

#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "src/geometry/own_frame.hpp"
#include "src/geometry/quartic.hpp"
#include "src/geometry/sphere.hpp"

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace lanecast {

inline constexpr int kMaxBlobComponents = 32;

template <class V>
struct BlobHit {
    simd::mask_t<V> found;
    V t;
};

template <class V>
inline BlobHit<V> blob_first_hit(const BlobSoA& s, std::size_t i, const RayPacket<V>& ray, const V& t_max) noexcept {
    using M = simd::mask_t<V>;
    const V inf = V(std::numeric_limits<float>::infinity());
    const ObjectFrame<V> fr = object_frame_at<V>(s, i);
    const Vec3<V> o = apply_rows(fr, ray.org - fr.center);
    const Vec3<V> d = apply_rows(fr, ray.dir);
    const std::int32_t base = s.comp_begin[i], n = s.comp_count[i];
    const V threshold = column_broadcast<V>(s.threshold, i);
    V enter[kMaxBlobComponents], leave[kMaxBlobComponents];
    V seg_lo = inf, seg_hi = simd::neg(inf);  // the span of the positive components' spheres
    const RayPacket<V> local{o, d, ray.t_min, t_max};
    for (std::int32_t k = 0; k < n; ++k) {
        const std::size_t c = static_cast<std::size_t>(base + k);
        // The component's sphere by the sphere kernel's roots (a tangent gives an empty span).
        const SolidInterval<V> span = sphere_roots<V>(
            local, Vec3<V>{column_broadcast<V>(s.comp_x, c), column_broadcast<V>(s.comp_y, c), column_broadcast<V>(s.comp_z, c)},
            column_broadcast<V>(s.comp_radius, c));
        const M ok = span.valid && simd::is_finite(span.t_enter) && simd::is_finite(span.t_exit);
        enter[k] = simd::select(ok, span.t_enter, inf);
        leave[k] = simd::select(ok, span.t_exit, inf);
        if (s.comp_strength[c] > 0.0f) {  // uniform: the same component in every lane
            seg_lo = simd::select(ok, simd::min(seg_lo, enter[k]), seg_lo);
            seg_hi = simd::select(ok, simd::max(seg_hi, leave[k]), seg_hi);
        }
    }
    V t_cur = simd::max(seg_lo, ray.t_min);
    const V t_end = simd::min(seg_hi, t_max);
    M active = t_cur < t_end;  // NaN: false
    BlobHit<V> h{simd::mask_of<V>(false), inf};
    // F at the end of the previous piece: where the next piece's F(0) has the other sign (they
    // agree but for rounding, F being continuous), the root is at the join itself.
    V prev_end = V(0.0f);
    M has_prev = simd::mask_of<V>(false);
    for (std::int32_t piece = 0; piece < 2 * n && simd::any(active); ++piece) {
        V t_next = t_end;
        for (std::int32_t k = 0; k < n; ++k)
            t_next = simd::min(t_next, simd::min(simd::select(enter[k] > t_cur, enter[k], inf),
                                                 simd::select(leave[k] > t_cur, leave[k], inf)));
        // The piece [t_cur, t_next] about its start point p0, direction D = (t_next - t_cur) d.
        const V len = simd::select(active, t_next - t_cur, V(0.0f));
        const Vec3<V> p0{simd::fma(t_cur, d.x, o.x), simd::fma(t_cur, d.y, o.y), simd::fma(t_cur, d.z, o.z)};
        const Vec3<V> D = d * len;
        const V dd = dot_fma(D, D);
        V c4 = V(0.0f), c3 = V(0.0f), c2 = V(0.0f), c1 = V(0.0f), c0 = simd::neg(threshold);
        V reach = V(0.0f);  // sum of s u_max^2 over active s > 0: F <= reach - threshold on the piece
        for (std::int32_t k = 0; k < n; ++k) {
            const std::size_t c = static_cast<std::size_t>(base + k);
            const M on = active && (enter[k] <= t_cur) && (t_cur < leave[k]);
            const V strength = simd::select(on, V(s.comp_strength[c]), V(0.0f));
            const V inv_r2 = V(1.0f / (s.comp_radius[c] * s.comp_radius[c]));
            const Vec3<V> f = p0 - Vec3<V>{column_broadcast<V>(s.comp_x, c), column_broadcast<V>(s.comp_y, c), column_broadcast<V>(s.comp_z, c)};
            // u(sigma) = 1 - |f + sigma D|^2 / r^2 = al sigma^2 + be sigma + ga; the field is s u^2.
            const V al = simd::neg(dd) * inv_r2, be = V(-2.0f) * dot_fma(f, D) * inv_r2;
            const V ga = simd::fma(simd::neg(dot_fma(f, f)), inv_r2, V(1.0f));
            c4 = simd::fma(strength, al * al, c4);
            c3 = simd::fma(strength, V(2.0f) * al * be, c3);
            c2 = simd::fma(strength, simd::fma(be, be, V(2.0f) * al * ga), c2);
            c1 = simd::fma(strength, V(2.0f) * be * ga, c1);
            c0 = simd::fma(strength, ga * ga, c0);
            // u is concave (al <= 0): its largest value on [0, 1] is at an end or at the vertex.
            const V vertex = simd::min(simd::max(be / (V(-2.0f) * al), V(0.0f)), V(1.0f));  // al == 0: +-Inf, clamped
            const V u_max = simd::max(simd::max(ga, al + be + ga), simd::fma(simd::fma(al, vertex, be), vertex, ga));
            reach = simd::fma(simd::max(strength, V(0.0f)), u_max * u_max, reach);
        }
        const M start_pos = c0 > V(0.0f), prev_pos = prev_end > V(0.0f);
        const M join = active && has_prev && ((start_pos && simd::mask_not(prev_pos)) || (simd::mask_not(start_pos) && prev_pos)) &&
                       (t_cur >= ray.t_min) && (t_cur <= t_max);
        h.found = h.found || join;
        h.t = simd::select(join, t_cur, h.t);
        active = active && simd::mask_not(join);
        prev_end = c4 + c3 + c2 + c1 + c0;
        has_prev = active;
        const M solve = active && (reach > threshold) && (len > V(0.0f)) && (c4 != V(0.0f));
        if (simd::any(solve)) {
            const V inv4 = V(1.0f) / simd::select(solve, c4, V(1.0f));
            const Quartic<V> f{c3 * inv4, c2 * inv4, c1 * inv4, c0 * inv4};
            const auto sign_fn = [&](const V& x, V& step) {
                const V value = f.value(x);
                step = value / f.d1(x);
                return value;
            };
            const FirstRoot<V> r = first_root_isolated(f, V(0.0f), V(1.0f), sign_fn);
            const V t = simd::fma(r.x, len, t_cur);
            const M hit = solve && r.found && simd::is_finite(t) && (t >= ray.t_min) && (t <= t_max);
            h.found = h.found || hit;
            h.t = simd::select(hit, t, h.t);
            active = active && simd::mask_not(hit);
        }
        active = active && (t_next < t_end);
        t_cur = simd::select(active, t_next, t_cur);
    }
    return h;
}

template <class V>
inline Vec3<V> blob_normal(const BlobSoA& s, const simd::index_t<V>& prim, const Vec3<V>& p) noexcept {
    const ObjectFrame<V> rows = object_frame_rows_gather<V>(s, prim);
    const Vec3<V> center{simd::gather<V>(s.center_x.data(), prim), simd::gather<V>(s.center_y.data(), prim),
                         simd::gather<V>(s.center_z.data(), prim)};
    const Vec3<V> x = apply_rows(rows, p - center);
    const simd::index_t<V> begin = simd::gather_index<V>(s.comp_begin.data(), prim);
    const simd::index_t<V> count = simd::gather_index<V>(s.comp_count.data(), prim);
    Vec3<V> n{V(0.0f), V(0.0f), V(0.0f)};
    for (std::int32_t k = 0; k < s.max_components; ++k) {
        const simd::mask_t<V> mine = simd::to_float_mask(simd::index_of<V>(k) < count);
        const simd::index_t<V> c = simd::select(mine, begin + simd::index_of<V>(k), simd::index_of<V>(0));
        const Vec3<V> f = x - Vec3<V>{simd::gather<V>(s.comp_x.data(), c), simd::gather<V>(s.comp_y.data(), c),
                                      simd::gather<V>(s.comp_z.data(), c)};
        const V r = simd::gather<V>(s.comp_radius.data(), c);
        const V inv_r2 = V(1.0f) / (r * r);
        const V u = simd::fma(simd::neg(dot_fma(f, f)), inv_r2, V(1.0f));
        const V weight = simd::select(mine && (u > V(0.0f)), simd::gather<V>(s.comp_strength.data(), c) * u * inv_r2, V(0.0f));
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

// ---- construction (double, scene compile time) -------------------------------------------------

struct BlobComponent {
    Vec3<double> center{0, 0, 0};
    double radius = 1, strength = 1;
};

struct BlobPrimitive {
    Vec3<double> center{0, 0, 0};
    Affine3 to_object;  // world-to-object linear map (translation unused)
    double threshold = 0.5;
    std::vector<BlobComponent> components;
    Bounds3f bounds;
};

// Throws std::invalid_argument unless 1..kMaxBlobComponents components with finite centres,
// radius > 0 and strength != 0, at least one strength > 0, threshold > 0, and an invertible
// transform.
inline BlobPrimitive make_blob(double threshold, const std::vector<BlobComponent>& components,
                               const Affine3& object_to_world) {
    if (!object_to_world.invertible()) throw std::invalid_argument("transform is singular or not finite");
    if (!(threshold > 0) || !std::isfinite(threshold)) throw std::invalid_argument("blob threshold must be > 0");
    if (components.empty() || components.size() > std::size_t{kMaxBlobComponents})
        throw std::invalid_argument("a blob needs 1 to " + std::to_string(kMaxBlobComponents) + " components, got " +
                                    std::to_string(components.size()));
    BlobPrimitive b;
    b.center = object_to_world.translation();
    b.to_object = inverse_linear_part(object_to_world);
    b.threshold = threshold;
    b.components = components;
    constexpr double inf = std::numeric_limits<double>::infinity();
    Vec3<double> lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    for (const BlobComponent& c : components) {
        if (!(c.radius > 0) || !std::isfinite(c.radius) || !(c.strength != 0) || !std::isfinite(c.strength) ||
            !std::isfinite(c.center.x + c.center.y + c.center.z))
            throw std::invalid_argument("blob components need a finite centre, radius > 0 and strength != 0");
        // radius^2 is stored in float, and the kernel divides by it.
        if (!(c.radius * c.radius >= 1e-30 && c.radius * c.radius <= 1e30))
            throw std::invalid_argument("a blob component's radius must lie between 1e-15 and 1e15");
        if (c.strength < 0) continue;  // the surface lies inside the positive components' spheres
        lo = {std::min(lo.x, c.center.x - c.radius), std::min(lo.y, c.center.y - c.radius), std::min(lo.z, c.center.z - c.radius)};
        hi = {std::max(hi.x, c.center.x + c.radius), std::max(hi.y, c.center.y + c.radius), std::max(hi.z, c.center.z + c.radius)};
    }
    if (!(lo.x <= hi.x)) throw std::invalid_argument("a blob needs at least one component with strength > 0");
    b.bounds = placed_box_bounds(object_to_world, lo, hi);
    return b;
}

inline BlobSoA blob_table(const std::vector<BlobPrimitive>& blobs, const std::vector<std::int32_t>& materials) {
    BlobSoA s;
    s.resize(blobs.size());
    std::size_t total = 0;
    for (const BlobPrimitive& b : blobs) total += b.components.size();
    s.resize_components(total);
    std::size_t next = 0;
    for (std::size_t i = 0; i < blobs.size(); ++i) {
        const BlobPrimitive& b = blobs[i];
        store_object_frame(s, i, b.center, b.to_object);
        s.threshold[i] = static_cast<float>(b.threshold);
        set_stored_bounds(s, i, b.bounds);
        s.comp_begin[i] = static_cast<std::int32_t>(next);
        s.comp_count[i] = static_cast<std::int32_t>(b.components.size());
        s.material[i] = materials[i];
        s.max_components = std::max(s.max_components, s.comp_count[i]);
        for (const BlobComponent& c : b.components) {
            s.comp_x[next] = static_cast<float>(c.center.x);
            s.comp_y[next] = static_cast<float>(c.center.y);
            s.comp_z[next] = static_cast<float>(c.center.z);
            s.comp_radius[next] = static_cast<float>(c.radius);
            s.comp_strength[next] = static_cast<float>(c.strength);
            ++next;
        }
    }
    return s;
}

}  // namespace lanecast
