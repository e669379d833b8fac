// SPDX-License-Identifier: Apache-2.0
// src/geometry/heightfield.hpp — rays against a height field walked on its own grid, over the
// lane type V, and the grid's construction (heightfield_build.cpp).
//
// POV-Ray's height_field: a grid of samples over the unit square, each cell two triangles split
// along the diagonal from (i, j) to (i + 1, j + 1), as the mesh path (tessellate.hpp) builds
// them, intersected without a mesh. The ray is taken into the lattice frame (soa/heightfield.hpp:
// X, Z in cells, Y in sample units) and walked cell by cell, a 2-D DDA (Amanatides & Woo 1987,
// "A fast voxel traversal algorithm for ray tracing"), over the min-max hierarchy of the
// samples (Tevs, Ihrke & Seidel 2008, "Maximum mipmaps for fast, accurate, and scalable dynamic
// height field rendering"): each lane holds its own level and cell; a node whose [min, max]
// the ray passes wholly above or below is stepped over in one step, otherwise the lane descends;
// after a step that leaves the parent node it climbs one level.
//
// Watertight by construction: within a cell the ray's height over the surface, f(t) = y(t) -
// h(x(t), z(t)), is linear on each triangle's part of the segment (split where the ray crosses
// the diagonal), and a lane carries the sign of f from the end of one part to the start of the
// next, cell to cell. A hit is a change of that sign, found in the part where it happens, so a
// ray crossing the surface exactly on a cell edge, a diagonal or a corner is never lost between
// two triangles, whatever the rounding of either's plane. The sign is only re-read from a plane
// where the walk has no surface behind it (the entry into the field, after a node under water).
// Cells whose four samples are all below water_level are holes: f is followed through them, but
// a change of sign there is not a hit.
//
// Every lane runs the same loop, masked: no per-lane branch; packet-level skips (no lane at a
// node, no lane at a cell) change no lane's bits, so SIMD and scalar agree bit for bit. The
// loop is bounded by a step count no walk reaches (each step moves a lane one node forward or
// one level down), so a kernel never hangs on any input.
//
// Hits record the lattice (X, Z) of the hit point in u, v; the normal is recomputed from the
// cell there: the hit triangle's plane, or (smooth) the vertex normals of the mesh path (the sum
// of the unnormalised normals of the up to six triangles around each vertex, holes left out),
// interpolated barycentrically, all read from the samples, so no normals are stored.
#pragma once

#include "soa/bounds.hpp"
#include "soa/heightfield.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "soa/transform.hpp"
#include "src/geometry/own_frame.hpp"
#include "src/geometry/quartic.hpp"
#include "src/internal_api.hpp"

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace lanecast {

// ---- kernels ----------------------------------------------------------------------------------

// floor(x), exact, for float lanes.
template <class V>
inline V floor_lanes(const V& x) noexcept {
    const V r = simd::round_even(x);
    return simd::select(r > x, r - V(1), r);
}
// +1 where f >= 0 (above the surface, or on it), -1 below (and for NaN, which never occurs
// on a live lane).
template <class V>
inline V side_of(const V& f) noexcept {
    return simd::select(f >= V(0), V(1), V(-1));
}
// A root of a part clamped to the part [lo, hi]; NaN (a part parallel to its plane) gives lo.
template <class V>
inline V root_in(const V& root, const V& lo, const V& hi) noexcept {
    return simd::min(simd::select(root >= lo, root, lo), hi);
}

template <class V>
inline HitCandidate<V> height_field_candidate(const RayPacket<V>& ray, const HeightFieldSoA& s, std::size_t i,
                                              const V& t_limit) noexcept {
    const HeightGrid& g = *s.grids[i];
    const V inf = lit<V>(std::numeric_limits<double>::infinity());
    const ObjectFrame<V> fr = object_frame_at<V>(s, i);
    const Vec3<V> o = apply_rows(fr, ray.org - fr.center);
    const Vec3<V> d = apply_rows(fr, ray.dir);
    const V cells_x(static_cast<float>(g.width - 1)), cells_z(static_cast<float>(g.depth - 1));
    const V last_x = cells_x - V(1), last_z = cells_z - V(1);
    const V top(static_cast<float>(g.top_level)), water(g.water);
    // The field's box, one sample unit taller each way than its samples (rounding of the ray's
    // height never cuts a grazing hit at the top or bottom).
    V t = ray.t_min, t_end = t_limit;
    clip_to_box(o, d, Vec3<V>{V(0), V(float(g.q_min) - 1.0f), V(0)}, Vec3<V>{cells_x, V(float(g.q_max) + 1.0f), cells_z}, t,
                t_end);
    simd::mask_t<V> active = (t <= t_end) && simd::is_finite(t_end) && simd::is_finite(o.x) && simd::is_finite(o.y) &&
                             simd::is_finite(o.z) && simd::is_finite(d.x) && simd::is_finite(d.y) &&
                             simd::is_finite(d.z);
    HitCandidate<V> c{simd::mask_of<V>(false), V(0), V(0), V(0)};
    if (simd::none(active)) return c;
    const simd::mask_t<V> pos_x = d.x > V(0), neg_x = d.x < V(0), pos_z = d.z > V(0), neg_z = d.z < V(0);
    const V inv_dx = V(1) / d.x, inv_dz = V(1) / d.z;
    // The cell at the start, its level the top, the sign unknown (0).
    V cx = simd::min(simd::max(floor_lanes(simd::fma(t, d.x, o.x)), V(0)), last_x);
    V cz = simd::min(simd::max(floor_lanes(simd::fma(t, d.z, o.z)), V(0)), last_z);
    cx = simd::select(active, cx, V(0)), cz = simd::select(active, cz, V(0));
    V level = top, sign = V(0);
    const std::uint16_t* samples = g.samples.data();
    const std::uint16_t* mip = g.mip.data();
    const simd::index_t<V> width = simd::index_of<V>(g.width);
    // Each step moves a lane out of its node or one level down: at most (levels + 1) steps per
    // node crossed, and a walk crosses fewer than 2 (width + depth) nodes at any level.
    const long long step_cap = 2LL * (g.width + g.depth + 2) * (g.top_level + 2) + 64;
    for (long long step = 0; step < step_cap && simd::any(active); ++step) {
        const V size = simd::pow2_int(level), inv_size = simd::pow2_int(simd::neg(level));
        const V node_x = floor_lanes(cx * inv_size) * size, node_z = floor_lanes(cz * inv_size) * size;
        const V end_x = simd::min(node_x + size, cells_x), end_z = simd::min(node_z + size, cells_z);
        const V tx = simd::select(pos_x, (end_x - o.x) * inv_dx, simd::select(neg_x, (node_x - o.x) * inv_dx, inf));
        const V tz = simd::select(pos_z, (end_z - o.z) * inv_dz, simd::select(neg_z, (node_z - o.z) * inv_dz, inf));
        const V t_axis = simd::min(tx, tz);
        const V t_exit = simd::max(simd::min(t_axis, t_end), t);
        simd::mask_t<V> move = simd::mask_of<V>(false);
        const simd::mask_t<V> at_node = active && (level > V(0));
        const simd::mask_t<V> at_cell = active && (level == V(0));
        if (simd::any(at_node)) {
            // The node's (min, max); lanes not at a node read node 0 of level 0's (zero) entry.
            const simd::index_t<V> k = simd::index_from_float(simd::select(at_node, level, V(0)));
            const simd::index_t<V> node =
                simd::gather_index<V>(g.level_begin.data(), k) +
                simd::index_from_float(simd::select(at_node, node_z * inv_size, V(0))) *
                    simd::gather_index<V>(g.level_row.data(), k) +
                simd::index_from_float(simd::select(at_node, node_x * inv_size, V(0)));
            V lo, hi;
            simd::gather_u16_pair<V>(mip, node + node, lo, hi);
            const V y0 = simd::fma(t, d.y, o.y), y1 = simd::fma(t_exit, d.y, o.y);
            const simd::mask_t<V> above = (simd::min(y0, y1) > hi) && (sign >= V(0));
            const simd::mask_t<V> below = (simd::max(y0, y1) < lo) && (sign <= V(0));
            const simd::mask_t<V> drowned = hi < water;
            const simd::mask_t<V> skip = at_node && (above || below || drowned);
            sign = simd::select(skip, simd::select(above, V(1), simd::select(below, V(-1), V(0))), sign);
            level = simd::select(at_node && simd::mask_not(skip), level - V(1), level);
            move = skip;
        }
        if (simd::any(at_cell)) {
            const simd::index_t<V> corner = simd::index_from_float(simd::select(at_cell, cz, V(0))) * width +
                                            simd::index_from_float(simd::select(at_cell, cx, V(0)));
            V h00, h10, h01, h11;
            simd::gather_u16_pair<V>(samples, corner, h00, h10);
            simd::gather_u16_pair<V>(samples, corner + width, h01, h11);
            // The origin relative to the cell's corner; the diagonal a = b at t_diag.
            const V ax = o.x - cx, bz = o.z - cz;
            const V e0 = ax - bz, e1 = d.x - d.z;
            const V t_diag = simd::neg(e0) / e1;
            const V t_mid = simd::select(t_diag > t, simd::min(t_diag, t_exit), t);
            // Each part's triangle by the side of the diagonal at its midpoint: A (a >= b) is
            // (0,0) (1,0) (1,1), B is (0,0) (1,1) (0,1); slopes along x (s) and z (r).
            const simd::mask_t<V> first_a = simd::fma(V(0.5f) * (t + t_mid), e1, e0) >= V(0);
            const simd::mask_t<V> second_a = simd::fma(V(0.5f) * (t_mid + t_exit), e1, e0) >= V(0);
            const V sa = h10 - h00, ra = h11 - h10, sb = h11 - h01, rb = h01 - h00;
            const V s1 = simd::select(first_a, sa, sb), r1 = simd::select(first_a, ra, rb);
            const V s2 = simd::select(second_a, sa, sb), r2 = simd::select(second_a, ra, rb);
            // f(t) = c0 + c1 t on each part.
            const V c0_1 = (o.y - h00) - simd::fma(s1, ax, r1 * bz), c1_1 = d.y - simd::fma(s1, d.x, r1 * d.z);
            const V c0_2 = (o.y - h00) - simd::fma(s2, ax, r2 * bz), c1_2 = d.y - simd::fma(s2, d.x, r2 * d.z);
            const V side_start = simd::select(sign == V(0), side_of(simd::fma(c1_1, t, c0_1)), sign);
            const V side_mid = side_of(simd::fma(c1_1, t_mid, c0_1));
            const V side_end = side_of(simd::fma(c1_2, t_exit, c0_2));
            const simd::mask_t<V> cross_first = side_mid != side_start;
            const simd::mask_t<V> cross_second = simd::mask_not(cross_first) && (side_end != side_mid);
            const simd::mask_t<V> land = simd::max(simd::max(h00, h10), simd::max(h01, h11)) >= water;
            const simd::mask_t<V> hit = at_cell && land && (cross_first || cross_second);
            const V t_hit = simd::select(cross_first, root_in(simd::neg(c0_1) / c1_1, t, t_mid),
                                         root_in(simd::neg(c0_2) / c1_2, t_mid, t_exit));
            c.found = c.found || hit;
            c.t = simd::select(hit, t_hit, c.t);
            c.u = simd::select(hit, simd::fma(t_hit, d.x, o.x), c.u);
            c.v = simd::select(hit, simd::fma(t_hit, d.z, o.z), c.v);
            active = active && simd::mask_not(hit);
            sign = simd::select(at_cell, side_end, sign);
            move = move || (at_cell && simd::mask_not(hit));
        }
        // Lanes leaving their node: done where the segment ends inside it; else into the next
        // cell along the exit axis, the other axis at the exit point (never behind the current
        // cell, inside the node), and one level up when that cell has another parent.
        const simd::mask_t<V> done = move && (t_end <= t_axis);
        const simd::mask_t<V> go = move && simd::mask_not(done);
        const simd::mask_t<V> via_x = tx <= tz;
        const V px = floor_lanes(simd::fma(t_exit, d.x, o.x)), pz = floor_lanes(simd::fma(t_exit, d.z, o.z));
        const V side_x = simd::min(simd::max(simd::select(pos_x, simd::max(px, cx), simd::select(neg_x, simd::min(px, cx), cx)),
                                             node_x),
                                   end_x - V(1));
        const V side_z = simd::min(simd::max(simd::select(pos_z, simd::max(pz, cz), simd::select(neg_z, simd::min(pz, cz), cz)),
                                             node_z),
                                   end_z - V(1));
        const V next_x = simd::select(via_x, simd::select(pos_x, end_x, node_x - V(1)), side_x);
        const V next_z = simd::select(via_x, side_z, simd::select(pos_z, end_z, node_z - V(1)));
        const simd::mask_t<V> out = (next_x < V(0)) || (next_x > last_x) || (next_z < V(0)) || (next_z > last_z);
        const V parent_inv = inv_size * V(0.5f);
        const simd::mask_t<V> new_parent = (floor_lanes(next_x * parent_inv) != floor_lanes(cx * parent_inv)) ||
                                           (floor_lanes(next_z * parent_inv) != floor_lanes(cz * parent_inv));
        const simd::mask_t<V> stay = go && simd::mask_not(out);
        cx = simd::select(stay, next_x, cx);
        cz = simd::select(stay, next_z, cz);
        t = simd::select(stay, t_exit, t);
        level = simd::select(stay && new_parent && (level < top), level + V(1), level);
        active = active && simd::mask_not(done) && simd::mask_not(go && out);
    }
    c.t = simd::select(c.found, c.t, V(0));
    return c;
}

// Unit world-space normal of lanes `mine` from grid g: the hit cell from the lattice (u, v), the
// triangle's plane or (smooth) the interpolated vertex normals; L^T back to world space.
template <class V>
inline Vec3<V> height_field_normal(const HeightGrid& g, const ObjectFrame<V>& fr, const simd::mask_t<V>& mine, const V& u,
                                   const V& v) noexcept {
    const V last_x(static_cast<float>(g.width - 2)), last_z(static_cast<float>(g.depth - 2));
    const V uu = simd::select(mine && (u >= V(0)), u, V(0)), vv = simd::select(mine && (v >= V(0)), v, V(0));
    const V cx = simd::min(floor_lanes(uu), last_x), cz = simd::min(floor_lanes(vv), last_z);
    const V a = simd::min(simd::max(uu - cx, V(0)), V(1)), b = simd::min(simd::max(vv - cz, V(0)), V(1));
    const simd::mask_t<V> tri_a = a >= b;
    const auto to_world = [&](const Vec3<V>& n) { return normalize(fr.l0 * n.x + fr.l1 * n.y + fr.l2 * n.z); };
    const simd::index_t<V> width = simd::index_of<V>(g.width);
    const std::uint16_t* samples = g.samples.data();
    if (!g.smooth) {
        const simd::index_t<V> corner = simd::index_from_float(cz) * width + simd::index_from_float(cx);
        V h00, h10, h01, h11;
        simd::gather_u16_pair<V>(samples, corner, h00, h10);
        simd::gather_u16_pair<V>(samples, corner + width, h01, h11);
        return to_world({simd::neg(simd::select(tri_a, h10 - h00, h11 - h01)), V(1),
                         simd::neg(simd::select(tri_a, h11 - h10, h01 - h00))});
    }
    // The 4 x 4 samples around the cell, H[r][c] at (cx - 1 + c, cz - 1 + r), clamped to the grid
    // (the cells that would read outside are left out below).
    const V max_x(static_cast<float>(g.width - 1)), max_z(static_cast<float>(g.depth - 1));
    V h[4][4];
    for (int r = 0; r < 4; ++r) {
        const V z = simd::min(simd::max(cz + V(float(r - 1)), V(0)), max_z);
        for (int col = 0; col < 4; ++col) {
            const V x = simd::min(simd::max(cx + V(float(col - 1)), V(0)), max_x);
            V second;
            simd::gather_u16_pair<V>(samples, simd::index_from_float(z) * width + simd::index_from_float(x), h[r][col], second);
        }
    }
    // The 3 x 3 cells around it: present (inside the grid, not a hole), and their triangles'
    // unnormalised lattice normals (-s, 1, -r).
    const V water(g.water);
    simd::mask_t<V> present[3][3];
    Vec3<V> na[3][3], nb[3][3];
    for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col) {
            const V x = cx + V(float(col - 1)), z = cz + V(float(r - 1));
            const V& c00 = h[r][col];
            const V& c10 = h[r][col + 1];
            const V& c01 = h[r + 1][col];
            const V& c11 = h[r + 1][col + 1];
            present[r][col] = (x >= V(0)) && (x <= last_x) && (z >= V(0)) && (z <= last_z) &&
                              (simd::max(simd::max(c00, c10), simd::max(c01, c11)) >= water);
            na[r][col] = {simd::neg(c10 - c00), V(1), simd::neg(c11 - c10)};
            nb[r][col] = {simd::neg(c11 - c01), V(1), simd::neg(c01 - c00)};
        }
    const Vec3<V> zero{V(0), V(0), V(0)};
    const auto vertex = [&](int vi, int vj) {
        // Cells [vj][vi] and [vj+1][vi+1] touch it with both triangles, [vj+1][vi] with A only,
        // [vj][vi+1] with B only.
        const auto take = [&](const simd::mask_t<V>& m, const Vec3<V>& n) {
            return Vec3<V>{simd::select(m, n.x, V(0)), simd::select(m, n.y, V(0)), simd::select(m, n.z, V(0))};
        };
        Vec3<V> n = zero;
        n = n + take(present[vj][vi], na[vj][vi] + nb[vj][vi]);
        n = n + take(present[vj + 1][vi + 1], na[vj + 1][vi + 1] + nb[vj + 1][vi + 1]);
        n = n + take(present[vj + 1][vi], na[vj + 1][vi]);
        n = n + take(present[vj][vi + 1], nb[vj][vi + 1]);
        return to_world(n);
    };
    const Vec3<V> n00 = vertex(0, 0), n10 = vertex(1, 0), n11 = vertex(1, 1), n01 = vertex(0, 1);
    // A: (1 - a) n00 + (a - b) n10 + b n11; B: (1 - b) n00 + a n11 + (b - a) n01.
    const V w0 = simd::select(tri_a, V(1) - a, V(1) - b);
    const V w_mid = simd::select(tri_a, a - b, b - a);
    const V w_diag = simd::select(tri_a, b, a);
    const Vec3<V> n_mid{simd::select(tri_a, n10.x, n01.x), simd::select(tri_a, n10.y, n01.y),
                        simd::select(tri_a, n10.z, n01.z)};
    return normalize(n00 * w0 + n_mid * w_mid + n11 * w_diag);
}

struct HeightFieldKind {
    using Table = HeightFieldSoA;
    static constexpr const char* name = "height_field";
    static constexpr bool bounded = true;

    template <class V>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        accept_candidate(hit, height_field_candidate(ray, s, i, hit.t), i, kind);
    }
    template <class V>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return height_field_candidate(ray, s, i, ray.t_max).found;
    }
    // Lanes of each field in turn (a scene has few height fields; each has its own samples).
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>&, const V& u, const V& v) noexcept {
        const ObjectFrame<V> fr = object_frame_rows_gather<V>(s, simd::select(simd::to_float_mask(prim < simd::index_of<V>(
                                                                                  static_cast<std::int32_t>(s.count))),
                                                                              prim, simd::index_of<V>(0)));
        Vec3<V> n{V(0), V(1), V(0)};
        for (std::size_t k = 0; k < s.count; ++k) {
            const simd::mask_t<V> mine = simd::to_float_mask(prim == simd::index_of<V>(static_cast<std::int32_t>(k)));
            if (simd::none(mine)) continue;
            const Vec3<V> nk = height_field_normal<V>(*s.grids[k], fr, mine, u, v);
            n = {simd::select(mine, nk.x, n.x), simd::select(mine, nk.y, n.y), simd::select(mine, nk.z, n.z)};
        }
        return n;
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept { return stored_bounds(s, i); }
};

// ---- construction (scene compile time; heightfield_build.cpp) ----------------------------------

// The grid of a width x depth field of heights (row-major, row 0 at z = 0, any finite values):
// quantised to 16 bits, exactly where every height is a multiple of 1/65535 in [0, 1] (8- and
// 16-bit maps), otherwise over the heights' own range; cells whose four heights are all below
// water_level (-inf: none) are holes. Throws std::invalid_argument unless 2 <= width, depth <=
// kMaxHeightGridSide and every height is finite; std::bad_alloc when memory runs out.
inline constexpr int kMaxHeightGridSide = 32768;
LANECAST_INTERNAL_API std::shared_ptr<const HeightGrid> make_height_grid(const std::vector<float>& heights, int width,
                                                                         int depth, double water_level, bool smooth);
LANECAST_INTERNAL_API std::shared_ptr<const HeightGrid> make_height_grid(const std::vector<double>& heights, int width,
                                                                         int depth, double water_level, bool smooth);

// The grid's object-space height of sample q.
inline double grid_height(const HeightGrid& g, double q) noexcept { return g.y_lo + g.y_scale * q; }

// The table row of grid g placed by object_to_world (the field fills x, z in [0, 1], y its
// heights). Throws std::invalid_argument unless the transform is invertible.
LANECAST_INTERNAL_API HeightFieldSoA::Row height_field_row(const std::shared_ptr<const HeightGrid>& g, const Affine3& object_to_world);

// Bytes of a width x depth grid and its hierarchy (the memory budget's figure).
LANECAST_INTERNAL_API double height_grid_bytes(double width, double depth) noexcept;

}  // namespace lanecast
