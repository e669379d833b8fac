// SPDX-License-Identifier: Apache-2.0
// src/geometry/prism.hpp — ray/prism intersection over the lane type V, and prism construction.
//
// A prism is the linear sweep (extrusion) of a profile: closed loops in the object's xz plane,
// filled by the even-odd rule as polygon.hpp's polygons (holes, islands, concave and
// self-intersecting loops), swept along y from y_lo to y_hi: a closed solid bounded by one wall
// per profile edge and two caps, or only the walls when open (POV-Ray's `open`: a tube, not a
// solid). POV-Ray's `prism` with `linear_spline` and `linear_sweep`.
// Like a torus (torus.hpp), a prism keeps its own frame: the ray is taken into object space by
// x = L (w - center) (any affine transform folded into L at compile time; t is unchanged, since
// the direction is mapped but not normalised), and normals go back by L^T n ((T^-1)^T rule).
//
// Kernel (one prism broadcast, rays varying; every loop over the prism's edges, the same count
// for every lane, no per-lane branch):
//  1. The slab y_lo <= y <= y_hi: its interval [t0, t1] along the ray (rays with d.y = 0 inside
//     the slab: the whole line), cut to [t_min, t_limit] (t_limit: the current hit's t, or t_max
//     for shadow rays); lanes whose cut segment is empty, or whose xz box misses the profile's
//     bounding rectangle, are dead, and a packet without a live lane returns.
//  2. Walls: edge P0 -> P1 (E = P1 - P0, W = P0 - o) against the ray's xz projection, Cramer's
//     rule: denom = d.x E.z - d.z E.x, t = (W.x E.z - W.z E.x) / denom, and the edge parameter
//     s = (W.x d.z - W.z d.x) / denom tested as 0 <= s denom <= denom (sign-aware, no second
//     division), with the hit's y inside the slab. One division per edge.
//  3. Caps: the points where the ray meets y = y_lo and y = y_hi, tested inside the profile by
//     polygon.hpp's crossing test (half-open straddle rule, precomputed slope), both caps in the
//     same edge loop as the walls.
//  The nearest accepted wall or cap wins (walls in edge order on exact ties, then the caps).
// The hit record's u, v carry the object-space normal of the surface hit: (nx, nz) of a wall's
// outward normal (nx, 0, nz), or (0, -2) / (0, 2) for the bottom / top cap (|v| > 1 marks a cap).
//
// Construction (double): the profile's first loop must enclose an area, every loop needs 3
// vertices, y_lo < y_hi; each wall's outward normal is the side of the edge that is outside the
// filled profile (tested at the edge's midpoint by the even-odd rule in double: quadratic in the
// edge count, acceptable where every ray test reads every edge anyway).
#pragma once

#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "soa/transform.hpp"
#include "src/geometry/own_frame.hpp"
#include "src/geometry/quartic.hpp"
#include "src/geometry/torus.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace lanecast {

// ---- kernels ----------------------------------------------------------------------------------

template <class V>
inline HitCandidate<V> prism_candidate(const RayPacket<V>& ray, const PrismSoA& s, std::size_t i,
                                       const V& t_limit) noexcept {
    const V inf = lit<V>(std::numeric_limits<double>::infinity());
    const ObjectFrame<V> fr = object_frame_at<V>(s, i);
    const Vec3<V> o = apply_rows(fr, ray.org - fr.center);
    const Vec3<V> d = apply_rows(fr, ray.dir);
    const V y_lo = column_broadcast<V>(s.y_lo, i), y_hi = column_broadcast<V>(s.y_hi, i);
    // 1. The slab.
    const YSlab<V> slab = y_slab(o, d, y_lo, y_hi);
    const V t_bottom = slab.t_lo, t_top = slab.t_hi, t0 = slab.t0, t1 = slab.t1;
    const V ta = simd::max(t0, ray.t_min), tb = simd::min(t1, t_limit);
    HitCandidate<V> c{(ta <= tb) && simd::is_finite(d.x) && simd::is_finite(d.z) && simd::is_finite(o.x) &&
                            simd::is_finite(o.z),
                        inf, V(0), V(0)};
    if (simd::none(c.found)) return c;
    // ... and the segment [ta, tb]'s xz box against the profile's rectangle. An infinite end gives
    // +-Inf where the coordinate moves (the box is then unbounded that way) and NaN (0 Inf) where
    // it does not: simd::min / max (std:: semantics) then keep the other end, the constant itself,
    // or return the NaN, which fails every comparison (no rejection). Either way it is conservative.
    {
        const V x_a = simd::fma(ta, d.x, o.x), z_a = simd::fma(ta, d.z, o.z);
        const V x_b = simd::fma(tb, d.x, o.x), z_b = simd::fma(tb, d.z, o.z);
        const simd::mask_t<V> outside =
            (simd::max(x_a, x_b) < column_broadcast<V>(s.rect_lo_x, i)) || (simd::min(x_a, x_b) > column_broadcast<V>(s.rect_hi_x, i)) ||
            (simd::max(z_a, z_b) < column_broadcast<V>(s.rect_lo_z, i)) || (simd::min(z_a, z_b) > column_broadcast<V>(s.rect_hi_z, i));
        c.found = c.found && simd::mask_not(outside);
        if (simd::none(c.found)) return c;
    }
    // The caps' points (x, z) at y_lo and y_hi.
    const V xb = simd::fma(t_bottom, d.x, o.x), zb = simd::fma(t_bottom, d.z, o.z);
    const V xt = simd::fma(t_top, d.x, o.x), zt = simd::fma(t_top, d.z, o.z);
    simd::mask_t<V> odd_bottom = simd::mask_of<V>(false), odd_top = simd::mask_of<V>(false);
    V best = inf, nx = V(0), nz = V(0);
    const auto first = static_cast<std::size_t>(s.edge_begin[i]);
    const std::size_t last = first + static_cast<std::size_t>(s.edge_count[i]);
    for (std::size_t e = first; e < last; ++e) {
        const V x0(s.edge_x0[e]), z0(s.edge_z0[e]), x1(s.edge_x1[e]), z1(s.edge_z1[e]), slope(s.edge_slope[e]);
        // 3. Caps: crossings along +x, half-open in z.
        odd_bottom = odd_bottom != (((z0 > zb) != (z1 > zb)) && (xb < simd::fma(zb - z0, slope, x0)));
        odd_top = odd_top != (((z0 > zt) != (z1 > zt)) && (xt < simd::fma(zt - z0, slope, x0)));
        // 2. The wall.
        const V ex = x1 - x0, ez = z1 - z0, wx = x0 - o.x, wz = z0 - o.z;
        const V denom = d.x * ez - d.z * ex;
        const V t = (wx * ez - wz * ex) / denom;  // NaN or +-Inf where the ray is parallel to the wall
        const V sd = wx * d.z - wz * d.x;         // s * denom
        const simd::mask_t<V> on_edge = ((denom > V(0)) && (sd >= V(0)) && (sd <= denom)) ||
                                        ((denom < V(0)) && (sd <= V(0)) && (sd >= denom));
        const V y = simd::fma(t, d.y, o.y);
        const simd::mask_t<V> wall = on_edge && simd::is_finite(t) && (t >= ray.t_min) && (t < best) && (y >= y_lo) &&
                                     (y <= y_hi);
        best = simd::select(wall, t, best);
        nx = simd::select(wall, V(s.edge_nx[e]), nx);
        nz = simd::select(wall, V(s.edge_nz[e]), nz);
    }
    const simd::mask_t<V> capped = simd::mask_of<V>(s.open[i] == 0);  // uniform: the prism's own
    const simd::mask_t<V> bottom =
        capped && odd_bottom && simd::is_finite(t_bottom) && (t_bottom >= ray.t_min) && (t_bottom < best);
    best = simd::select(bottom, t_bottom, best);
    nx = simd::select(bottom, V(0), nx);
    nz = simd::select(bottom, V(-2), nz);
    const simd::mask_t<V> top = capped && odd_top && simd::is_finite(t_top) && (t_top >= ray.t_min) && (t_top < best);
    best = simd::select(top, t_top, best);
    nx = simd::select(top, V(0), nx);
    nz = simd::select(top, V(2), nz);
    c.found = c.found && simd::is_finite(best) && (best <= t_limit);  // inf: nothing accepted
    c.t = simd::select(c.found, best, V(0));
    c.u = nx;
    c.v = nz;
    return c;
}

template <class V>
inline void intersect_prism(const PrismSoA& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                            HitPacket<V>& hit) noexcept {
    accept_candidate(hit, prism_candidate(ray, s, i, hit.t), i, kind);
}

template <class V>
inline simd::mask_t<V> occluded_prism(const PrismSoA& s, std::size_t i, const RayPacket<V>& ray) noexcept {
    return prism_candidate(ray, s, i, ray.t_max).found;
}

// Unit world-space normal from the hit record's (u, v) = the object-space (nx, nz) or a cap mark.
template <class V>
inline Vec3<V> prism_normal(const ObjectFrame<V>& fr, const V& u, const V& v) noexcept {
    const simd::mask_t<V> cap = simd::abs(v) > lit<V>(1.5);
    const Vec3<V> n{simd::select(cap, V(0), u), simd::select(cap, simd::select(v > V(0), V(1), V(-1)), V(0)),
                    simd::select(cap, V(0), v)};
    return normalize(fr.l0 * n.x + fr.l1 * n.y + fr.l2 * n.z);
}

struct PrismKind {
    using Table = PrismSoA;
    static constexpr const char* name = "prism";
    static constexpr bool bounded = true;

    template <class V>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        intersect_prism(s, i, kind, ray, hit);
    }
    template <class V>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return occluded_prism(s, i, ray);
    }
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>&, const V& u, const V& v) noexcept {
        return prism_normal(object_frame_rows_gather<V>(s, prim), u, v);
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept { return stored_bounds(s, i); }
};

// ---- construction (double, scene compile time) -------------------------------------------------

struct PrismEdge {
    double x0, z0, x1, z1, slope, nx, nz;
};

struct PrismPrimitive {
    Vec3<double> center{0, 0, 0};
    Affine3 to_object;  // world-to-object linear map (translation unused)
    double y_lo = 0, y_hi = 1;
    double rect_lo_x = 0, rect_lo_z = 0, rect_hi_x = 0, rect_hi_z = 0;
    std::vector<PrismEdge> edges;       // the profile loops' edges, loop after loop
    std::vector<std::size_t> loop_sizes;  // edges (= vertices) per loop
    Bounds3f bounds;
    bool open = false;  // no caps
};

// The even-odd rule on profile loops, in double (the construction's outward test).
inline bool profile_contains(const std::vector<std::vector<std::pair<double, double>>>& loops, double x, double z) noexcept {
    bool odd = false;
    for (const auto& loop : loops)
        for (std::size_t k = 0; k < loop.size(); ++k) {
            const auto [x0, z0] = loop[k];
            const auto [x1, z1] = loop[(k + 1) % loop.size()];
            if (((z0 > z) != (z1 > z)) && x < x0 + (z - z0) * (x1 - x0) / (z1 - z0)) odd = !odd;
        }
    return odd;
}

// A prism of the profile `loops` ((x, z) pairs) swept from y_lo to y_hi, placed by
// object_to_world. Throws std::invalid_argument unless y_lo < y_hi (finite), every loop has at
// least 3 vertices (finite), the first loop encloses an area, and the transform is invertible.
inline PrismPrimitive make_prism(const std::vector<std::vector<std::pair<double, double>>>& loops, double y_lo, double y_hi,
                                 const Affine3& object_to_world) {
    if (!object_to_world.invertible()) throw std::invalid_argument("transform is singular or not finite");
    if (!(std::isfinite(y_lo) && std::isfinite(y_hi) && y_lo < y_hi))
        throw std::invalid_argument("a prism needs finite heights with y_lo < y_hi");
    if (loops.empty()) throw std::invalid_argument("a prism profile needs at least one loop");
    double extent = 0;
    for (const auto& loop : loops) {
        if (loop.size() < 3)
            throw std::invalid_argument("a prism profile loop needs at least 3 vertices, got " + std::to_string(loop.size()));
        for (const auto& [x, z] : loop) {
            if (!(std::isfinite(x) && std::isfinite(z))) throw std::invalid_argument("prism profile vertices must be finite");
            extent = std::max({extent, std::fabs(x), std::fabs(z)});
        }
    }
    double area2 = 0;  // twice the first loop's signed area (shoelace)
    const auto& outer = loops[0];
    for (std::size_t k = 0; k < outer.size(); ++k) {
        const auto [x0, z0] = outer[k];
        const auto [x1, z1] = outer[(k + 1) % outer.size()];
        area2 += x0 * z1 - x1 * z0;
    }
    if (!(std::fabs(area2) > 1e-12 * extent * extent))
        throw std::invalid_argument("the prism profile's first loop encloses no area (its vertices are collinear or coincide)");
    PrismPrimitive p;
    p.center = object_to_world.translation();
    p.to_object = inverse_linear_part(object_to_world);
    p.y_lo = y_lo, p.y_hi = y_hi;
    const auto to_f = [](double x) { return static_cast<double>(static_cast<float>(x)); };
    double lo_x = std::numeric_limits<double>::infinity(), lo_z = lo_x, hi_x = -lo_x, hi_z = -lo_x;
    for (const auto& loop : loops) {
        p.loop_sizes.push_back(loop.size());
        for (std::size_t k = 0; k < loop.size(); ++k) {
            const double x0 = to_f(loop[k].first), z0 = to_f(loop[k].second);
            const double x1 = to_f(loop[(k + 1) % loop.size()].first), z1 = to_f(loop[(k + 1) % loop.size()].second);
            // Outward: the perpendicular (ez, -ex) unless the point just beyond the midpoint on
            // that side is inside the profile.
            const double ex = x1 - x0, ez = z1 - z0, len = std::hypot(ex, ez);
            double nx = len > 0 ? ez / len : 0, nz = len > 0 ? -ex / len : 0;
            const double probe = 1e-6 * std::max(extent, 1e-30);
            if (profile_contains(loops, 0.5 * (x0 + x1) + nx * probe, 0.5 * (z0 + z1) + nz * probe)) nx = -nx, nz = -nz;
            p.edges.push_back({x0, z0, x1, z1, z1 != z0 ? (x1 - x0) / (z1 - z0) : 0.0, nx, nz});
            lo_x = std::min(lo_x, x0), hi_x = std::max(hi_x, x0), lo_z = std::min(lo_z, z0), hi_z = std::max(hi_z, z0);
        }
    }
    p.rect_lo_x = lo_x, p.rect_lo_z = lo_z, p.rect_hi_x = hi_x, p.rect_hi_z = hi_z;
    p.bounds = placed_box_bounds(object_to_world, {lo_x, y_lo, lo_z}, {hi_x, y_hi, hi_z});
    return p;
}

// A table of the given prisms (tests, benchmarks, the scene compiler).
inline PrismSoA prism_table(const std::vector<PrismPrimitive>& prisms, const std::vector<std::int32_t>& materials) {
    PrismSoA s;
    s.resize(prisms.size());
    std::size_t edges = 0;
    for (const PrismPrimitive& p : prisms) edges += p.edges.size();
    s.resize_edges(edges);
    std::size_t next = 0;
    for (std::size_t i = 0; i < prisms.size(); ++i) {
        const PrismPrimitive& p = prisms[i];
        store_object_frame(s, i, p.center, p.to_object);
        s.y_lo[i] = float(p.y_lo), s.y_hi[i] = float(p.y_hi);
        s.rect_lo_x[i] = float(p.rect_lo_x), s.rect_lo_z[i] = float(p.rect_lo_z);
        s.rect_hi_x[i] = float(p.rect_hi_x), s.rect_hi_z[i] = float(p.rect_hi_z);
        s.bound_lo_x[i] = p.bounds.lo.x, s.bound_lo_y[i] = p.bounds.lo.y, s.bound_lo_z[i] = p.bounds.lo.z;
        s.bound_hi_x[i] = p.bounds.hi.x, s.bound_hi_y[i] = p.bounds.hi.y, s.bound_hi_z[i] = p.bounds.hi.z;
        s.edge_begin[i] = static_cast<std::int32_t>(next);
        s.edge_count[i] = static_cast<std::int32_t>(p.edges.size());
        s.material[i] = i < materials.size() ? materials[i] : 0;
        s.open[i] = p.open ? 1 : 0;
        for (const PrismEdge& e : p.edges) {
            s.edge_x0[next] = float(e.x0), s.edge_z0[next] = float(e.z0), s.edge_x1[next] = float(e.x1);
            s.edge_z1[next] = float(e.z1), s.edge_slope[next] = float(e.slope);
            s.edge_nx[next] = float(e.nx), s.edge_nz[next] = float(e.nz);
            ++next;
        }
    }
    return s;
}

}  // namespace lanecast
