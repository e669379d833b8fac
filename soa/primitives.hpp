// SPDX-License-Identifier: Apache-2.0
// soa/primitives.hpp — one SoA table per primitive kind, one column per field.
//
// Tables are plain columns, padded to the lane width like every SoA column, except the quadrics'
// kernel fields, which are blocked (soa/blocks.hpp: columns inside blocks of 16). Kernels take one
// primitive broadcast to all lanes (rays varying) or width_v<V> consecutive primitives loaded as
// lanes (ray uniform, in BVH leaves); both read these columns. Padding entries are degenerate
// copies of entry 0's layout with zero size and are never tested: loops run to `count`, and
// leaf blocks carry their own validity. `material` indexes the scene's MaterialSoA.
#pragma once

#include "soa/aligned.hpp"
#include "soa/blocks.hpp"
#include "soa/bounds.hpp"
#include "soa/vec3.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace lanecast {

// Resize every column of a table to padded_size(n), zero-filled.
template <class... Columns>
inline void resize_columns(std::size_t n, Columns&... columns) {
    (columns.assign(padded_size(n), typename Columns::value_type{}), ...);
}

struct SphereSoA {
    AlignedVector<float> center_x, center_y, center_z, radius;
    AlignedVector<std::int32_t> material;
    std::size_t count = 0;

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, center_x, center_y, center_z, radius, material);
    }
    void set(std::size_t i, const Vec3<float>& c, float r, std::int32_t mat) noexcept {
        center_x[i] = c.x, center_y[i] = c.y, center_z[i] = c.z, radius[i] = r, material[i] = mat;
    }
};

// Infinite plane {p : dot(normal, p) = offset}, normal of unit length.
struct PlaneSoA {
    AlignedVector<float> normal_x, normal_y, normal_z, offset;
    AlignedVector<std::int32_t> material;
    std::size_t count = 0;

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, normal_x, normal_y, normal_z, offset, material);
    }
    void set(std::size_t i, const Vec3<float>& n, float d, std::int32_t mat) noexcept {
        normal_x[i] = n.x, normal_y[i] = n.y, normal_z[i] = n.z, offset[i] = d, material[i] = mat;
    }
};

// Triangles by their three vertices; the geometric normal cross(v1 - v0, v2 - v0) is "outside".
// Optional shading normals (smooth meshes, height fields, bicubic patches): one per corner, in
// world space, interpolated with the hit's barycentrics (TriangleKind::normal). The nk_* columns
// are empty unless some triangle of the scene is smooth (enable_shading_normals); a triangle
// with all three stored as 0 is flat. The intersection kernels never read them, and the BVH's
// leaf-order copy leaves them out: shading reads them by original primitive index.
struct TriangleSoA {
    AlignedVector<float> v0_x, v0_y, v0_z, v1_x, v1_y, v1_z, v2_x, v2_y, v2_z;
    AlignedVector<float> n0_x, n0_y, n0_z, n1_x, n1_y, n1_z, n2_x, n2_y, n2_z;
    AlignedVector<std::int32_t> material;
    std::size_t count = 0;
    // Memory per triangle (the scene's memory estimate, src/scene/budget.cpp): the 9 vertex
    // columns and the material, and the 9 shading-normal columns when they are enabled.
    static constexpr std::size_t kBytesPerTriangle = 9 * sizeof(float) + sizeof(std::int32_t);
    static constexpr std::size_t kShadingNormalBytesPerTriangle = 9 * sizeof(float);

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, v0_x, v0_y, v0_z, v1_x, v1_y, v1_z, v2_x, v2_y, v2_z, material);
        if (has_shading_normals()) enable_shading_normals();
    }
    bool has_shading_normals() const noexcept { return !n0_x.empty(); }
    // Allocates the shading-normal columns, every triangle flat (zero normals) until set.
    void enable_shading_normals() {
        resize_columns(count, n0_x, n0_y, n0_z, n1_x, n1_y, n1_z, n2_x, n2_y, n2_z);
    }
    void set_shading_normals(std::size_t i, const Vec3<float>& a, const Vec3<float>& b, const Vec3<float>& c) noexcept {
        n0_x[i] = a.x, n0_y[i] = a.y, n0_z[i] = a.z;
        n1_x[i] = b.x, n1_y[i] = b.y, n1_z[i] = b.z;
        n2_x[i] = c.x, n2_y[i] = c.y, n2_z[i] = c.z;
    }
    void set(std::size_t i, const Vec3<float>& a, const Vec3<float>& b, const Vec3<float>& c,
             std::int32_t mat) noexcept {
        v0_x[i] = a.x, v0_y[i] = a.y, v0_z[i] = a.z;
        v1_x[i] = b.x, v1_y[i] = b.y, v1_z[i] = b.z;
        v2_x[i] = c.x, v2_y[i] = c.y, v2_z[i] = c.z;
        material[i] = mat;
    }
};

// The world bounds a bounded kind stores in its bound_lo_* / bound_hi_* columns (closed and
// clipped quadrics, tori, polygons, prisms, lathes).
template <class Table>
inline Bounds3f stored_bounds(const Table& s, std::size_t i) noexcept {
    Bounds3f b;
    b.extend(Vec3<float>{s.bound_lo_x[i], s.bound_lo_y[i], s.bound_lo_z[i]});
    b.extend(Vec3<float>{s.bound_hi_x[i], s.bound_hi_y[i], s.bound_hi_z[i]});
    return b;
}

template <class Table>
inline void set_stored_bounds(Table& s, std::size_t i, const Bounds3f& b) noexcept {
    s.bound_lo_x[i] = b.lo.x, s.bound_lo_y[i] = b.lo.y, s.bound_lo_z[i] = b.lo.z;
    s.bound_hi_x[i] = b.hi.x, s.bound_hi_y[i] = b.hi.y, s.bound_hi_z[i] = b.hi.z;
}

// Load field columns at primitive index i as lanes: broadcast (uniform) for a scalar index,
// consecutive entries for a packet index that is a multiple of the lane width.
template <class V>
inline V column_broadcast(const AlignedVector<float>& column, std::size_t i) noexcept {
    if constexpr (simd::is_simd_v<V>) {
        return V(column[i]);
    } else {
        return column[i];
    }
}
template <class V>
inline V column_consecutive(const AlignedVector<float>& column, std::size_t i) noexcept {
    return simd::load<V>(&column[i]);
}

// General quadric surface {w : Q(w - center) = 0}, with
//   Q(p) = xx px^2 + yy py^2 + zz pz^2 + xy px py + xz px pz + yz py pz + x px + y py + z pz + k
// (POV-Ray's A..J in this order). The coefficients are relative to `center` (a transformed
// object's origin), so translating a quadric never touches them and the ray origin is moved to
// the centre before Q is evaluated (no cancellation between large linear terms and k).
// Q < 0 is the inside; the unit normal is grad Q / |grad Q|. Unclipped quadrics are unbounded.
// The centre and coefficients are blocked fields (soa/blocks.hpp): the kernels broadcast one
// quadric's thirteen values through one pointer.
enum class QuadricField : std::uint8_t { center_x, center_y, center_z, xx, yy, zz, xy, xz, yz, x, y, z, k, count };
struct QuadricSoA {
    FieldBlocks<QuadricField> fields;
    AlignedVector<std::int32_t> material;
    std::size_t count = 0;

    void resize(std::size_t n) {
        count = n;
        fields.resize(n);
        resize_columns(n, material);
    }
    // coeffs: xx, yy, zz, xy, xz, yz, x, y, z, k.
    void set(std::size_t i, const Vec3<float>& c, const float (&q)[10], std::int32_t mat) noexcept {
        using F = QuadricField;
        fields.at(F::center_x, i) = c.x, fields.at(F::center_y, i) = c.y, fields.at(F::center_z, i) = c.z;
        for (std::size_t k = 0; k < 10; ++k) fields.at(static_cast<F>(std::size_t(F::xx) + k), i) = q[k];
        material[i] = mat;
    }
    Vec3<float> center(std::size_t i) const noexcept {
        using F = QuadricField;
        return {fields.at(F::center_x, i), fields.at(F::center_y, i), fields.at(F::center_z, i)};
    }
    // coeffs in set's order.
    std::array<float, 10> coefficients(std::size_t i) const noexcept {
        std::array<float, 10> q{};
        for (std::size_t k = 0; k < 10; ++k) q[k] = fields.at(static_cast<QuadricField>(std::size_t(QuadricField::xx) + k), i);
        return q;
    }
};

// A closed quadric (an ellipsoid, transformed spheres included): the whole surface is bounded,
// `bound_*` is its world-space box.
struct ClosedQuadricSoA : QuadricSoA {
    AlignedVector<float> bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z;

    void resize(std::size_t n) {
        QuadricSoA::resize(n);
        resize_columns(n, bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z);
    }
    void set_bounds(std::size_t i, const Vec3<float>& lo, const Vec3<float>& hi) noexcept {
        bound_lo_x[i] = lo.x, bound_lo_y[i] = lo.y, bound_lo_z[i] = lo.z;
        bound_hi_x[i] = hi.x, bound_hi_y[i] = hi.y, bound_hi_z[i] = hi.z;
    }
};

// A quadric clipped by a (possibly transformed) box: only the surface points p with
// |clip_r(p - center)| <= 1 for the three rows r remain, clip_r(v) = r.x v.x + r.y v.y + r.z v.z + r.w
// (the box mapped to [-1, 1]^3). Bounded: `bound_*` is a world-space box around what remains.
enum class ClipField : std::uint8_t { r0x, r0y, r0z, r0w, r1x, r1y, r1z, r1w, r2x, r2y, r2z, r2w, count };
struct ClippedQuadricSoA : ClosedQuadricSoA {
    FieldBlocks<ClipField> clip;

    void resize(std::size_t n) {
        ClosedQuadricSoA::resize(n);
        clip.resize(n);
    }
    // clip: three rows of (x, y, z, w). Rows a quadric's surface implies are stored as zeros, after
    // the tested ones (src/geometry/quadric.hpp: SlabClippedQuadricKind reads the first only).
    void set_clip(std::size_t i, const float (&m)[12]) noexcept {
        for (std::size_t k = 0; k < 12; ++k) clip.at(static_cast<ClipField>(k), i) = m[k];
    }
};

// Tori, each in its own frame: the object-space point is x = L (w - center), where L (rows l0, l1,
// l2) is the world-to-object linear map with the major radius divided out, so every torus is the
// unit-major-radius torus (sqrt(x^2 + z^2) - 1)^2 + y^2 = rho^2 about the y axis, rho = r / R.
// A translated-only torus has L = I / R. `bound_*` is the world-space box of the torus.
struct TorusSoA {
    AlignedVector<float> center_x, center_y, center_z;
    AlignedVector<float> l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z;
    AlignedVector<float> rho;
    AlignedVector<float> bound_y_scale;  // sqrt((1 + rho) / rho): the bounding ellipsoid's y stretch
    AlignedVector<float> bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z;
    AlignedVector<std::int32_t> material;
    std::size_t count = 0;

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, center_x, center_y, center_z, l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z, rho, bound_y_scale,
                       bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z, material);
    }
    // l: rows of L (9 values); lo, hi: world bounds.
    void set(std::size_t i, const Vec3<float>& c, const float (&l)[9], float rho_, float y_scale,
             const Vec3<float>& lo, const Vec3<float>& hi, std::int32_t mat) noexcept {
        center_x[i] = c.x, center_y[i] = c.y, center_z[i] = c.z;
        l0x[i] = l[0], l0y[i] = l[1], l0z[i] = l[2], l1x[i] = l[3], l1y[i] = l[4], l1z[i] = l[5];
        l2x[i] = l[6], l2y[i] = l[7], l2z[i] = l[8];
        rho[i] = rho_;
        bound_y_scale[i] = y_scale;
        bound_lo_x[i] = lo.x, bound_lo_y[i] = lo.y, bound_lo_z[i] = lo.z;
        bound_hi_x[i] = hi.x, bound_hi_y[i] = hi.y, bound_hi_z[i] = hi.z;
        material[i] = mat;
    }
};

// Planar polygons (src/geometry/polygon.hpp), any number of closed loops filled by the even-odd
// rule: the plane n.p = offset, an in-plane frame (origin, unit axes u and v) that gives every
// point of the plane 2-D coordinates, the loops' 2-D bounding rectangle in that frame, world
// bounds, and the range [edge_begin, edge_begin + edge_count) of the edge columns. The edge
// columns (edge_total entries) hold each edge in that frame as (x0, y0, y1, slope = (x1 - x0) /
// (y1 - y0), 0 where y0 == y1), what the crossing test reads.
struct PolygonSoA {
    AlignedVector<float> normal_x, normal_y, normal_z, offset;
    AlignedVector<float> origin_x, origin_y, origin_z, u_x, u_y, u_z, v_x, v_y, v_z;
    AlignedVector<float> rect_lo_a, rect_lo_b, rect_hi_a, rect_hi_b;
    AlignedVector<float> bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z;
    AlignedVector<std::int32_t> edge_begin, edge_count, material;
    AlignedVector<float> edge_x0, edge_y0, edge_y1, edge_slope;
    std::size_t count = 0, edge_total = 0;

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, normal_x, normal_y, normal_z, offset, origin_x, origin_y, origin_z, u_x, u_y, u_z, v_x, v_y,
                       v_z, rect_lo_a, rect_lo_b, rect_hi_a, rect_hi_b, bound_lo_x, bound_lo_y, bound_lo_z,
                       bound_hi_x, bound_hi_y, bound_hi_z, edge_begin, edge_count, material);
    }
    void resize_edges(std::size_t n) {
        edge_total = n;
        resize_columns(n, edge_x0, edge_y0, edge_y1, edge_slope);
    }
};

// Prisms (src/geometry/prism.hpp): a profile of closed loops in the object's xz plane, filled by
// the even-odd rule and swept along y from y_lo to y_hi (a closed solid: walls and two caps).
// Like a torus, a prism keeps its own frame: x = L (w - center) maps world to object space (L's
// rows l0, l1, l2). Its edge columns (edge_total entries, edge_begin/edge_count per prism) hold
// each profile edge (x0, z0) -> (x1, z1), the slope (x1 - x0) / (z1 - z0) (0 where z0 == z1) for
// the caps' crossing test, and the wall's outward unit normal (nx, nz) in object space.
struct PrismSoA {
    AlignedVector<float> center_x, center_y, center_z;
    AlignedVector<float> l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z;
    AlignedVector<float> y_lo, y_hi;
    AlignedVector<float> rect_lo_x, rect_lo_z, rect_hi_x, rect_hi_z;  // the profile's bounding rectangle
    AlignedVector<float> bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z;
    AlignedVector<std::int32_t> edge_begin, edge_count, material;
    AlignedVector<std::int32_t> open;  // 1: no caps (POV-Ray's open prism, not a solid)
    AlignedVector<float> edge_x0, edge_z0, edge_x1, edge_z1, edge_slope, edge_nx, edge_nz;
    std::size_t count = 0, edge_total = 0;

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, center_x, center_y, center_z, l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z, y_lo, y_hi,
                       rect_lo_x, rect_lo_z, rect_hi_x, rect_hi_z, bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x,
                       bound_hi_y, bound_hi_z, edge_begin, edge_count, material, open);
    }
    void resize_edges(std::size_t n) {
        edge_total = n;
        resize_columns(n, edge_x0, edge_z0, edge_x1, edge_z1, edge_slope, edge_nx, edge_nz);
    }
};

// Lathes (src/geometry/lathe.hpp): a surface of revolution about the object's y axis, the sweep
// of a profile of (r, y) points (a polyline, or POV-Ray's sor curve). Own frame as tori and
// prisms (x = L (w - center)). Segment columns (segment_total entries, segment_begin/segment_count
// per lathe) hold each profile segment as its y range [y_min, y_max] and its type: a frustum, the
// radius line r(y) = r_at0 + slope y with its unit meridian normal (n_radial, n_axial); an
// annulus (a flat segment, y0 == y1) of radii [r_min, r_max] in the plane y = y_min, its normal
// (0, n_axial); or a cubic, r^2 as a cubic in y - y_min (coefficients c0..c3), r_max its largest
// radius on the range.
inline constexpr std::int32_t kLatheFrustum = 0, kLatheAnnulus = 1, kLatheCubic = 2, kLatheSpline = 3;
struct LatheSoA {
    AlignedVector<float> center_x, center_y, center_z;
    AlignedVector<float> l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z;
    AlignedVector<float> y_lo, y_hi, r_max;  // the profile's y range and largest radius
    AlignedVector<float> bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z;
    AlignedVector<std::int32_t> segment_begin, segment_count, material;
    AlignedVector<float> seg_y_min, seg_y_max, seg_r_at0, seg_slope, seg_r_min, seg_r_max, seg_n_radial, seg_n_axial;
    // kLatheCubic segments: r^2 = c0 + c1 s + c2 s^2 + c3 s^3, s = y - seg_y_min (POV-Ray's sor).
    AlignedVector<float> seg_c0, seg_c1, seg_c2, seg_c3;
    // kLatheSpline segments: the cubic Bézier (r(s), y(s)), s in [0, 1], by its 4 control points
    // (POV-Ray's lathe splines; src/geometry/lathe_spline.hpp). seg_y_min/max and seg_r_min/max
    // hold the controls' ranges.
    AlignedVector<float> seg_ctrl_r[4], seg_ctrl_y[4];
    AlignedVector<std::int32_t> seg_type;  // kLatheFrustum, kLatheAnnulus, kLatheCubic or kLatheSpline
    std::size_t count = 0, segment_total = 0;

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, center_x, center_y, center_z, l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z, y_lo, y_hi,
                       r_max, bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z,
                       segment_begin, segment_count, material);
    }
    void resize_segments(std::size_t n) {
        segment_total = n;
        resize_columns(n, seg_y_min, seg_y_max, seg_r_at0, seg_slope, seg_r_min, seg_r_max, seg_n_radial, seg_n_axial,
                       seg_c0, seg_c1, seg_c2, seg_c3, seg_ctrl_r[0], seg_ctrl_r[1], seg_ctrl_r[2], seg_ctrl_r[3],
                       seg_ctrl_y[0], seg_ctrl_y[1], seg_ctrl_y[2], seg_ctrl_y[3], seg_type);
    }
};

// CSG solids (src/geometry/csg.hpp): each object is a Boolean expression over leaf solids, by
// leaf_solid: kCsgQuadric, a general quadric solid {Q <= 0} (spheres, the named quadrics and
// half-spaces all are; QuadricSoA's coefficient layout, relative to the leaf's centre);
// kCsgBox, a box {|u_a| <= 1 for a = 0, 1, 2} with u = R (w - centre), R's rows frame_r0*,
// frame_r1*, frame_r2* (the box's own frame scaled to [-1, 1]^3); kCsgTorus, a solid torus in its
// unit frame x = R (w - centre) (torus.hpp's TorusFrame: tube radius torus_rho, bound stretch
// torus_y_scale); kCsgCapped, a capped cylinder or cone in its canonical frame x = R (w - centre)
// (src/geometry/capped.hpp: x^2 + z^2 <= (1 + capped_slope y)^2, 0 <= y <= 1). Columns a kind
// does not use are zero. crossings[i] is 4 for an object with a torus leaf (a torus has up to
// four crossings along a line), else 2. leaf_material: the material a leaf's surface shows (its
// own child's, or the object's). Leaves of object i are leaves[leaf_begin[i] .. + leaf_count[i]).
//
// Its expression is a binary tree of nodes[node_begin[i] .. + node_count[i]), children before
// parents, the root last. node_op: kCsgNodeLeaf (node_a: the global leaf index), kCsgNodeUnion,
// kCsgNodeIntersection, kCsgNodeDifference (node_a minus node_b, global node indices) or
// kCsgNodeComplement (of node_a). Every node has a box (node_lo_*, node_hi_*, grown outward)
// outside which its value is node_outside (1: inside, the complement of a bounded solid; 0:
// outside); node_bounded is 0 where the box is the whole space, 2 where it is empty, else 1. The kernel prunes, per packet,
// every node whose box the ray segment misses.
inline constexpr std::int32_t kCsgNodeLeaf = 0, kCsgNodeUnion = 1, kCsgNodeIntersection = 2, kCsgNodeDifference = 3,
                              kCsgNodeComplement = 4;
inline constexpr std::int32_t kCsgQuadric = 0, kCsgBox = 1, kCsgTorus = 2, kCsgCapped = 3;
struct CsgSoA {
    AlignedVector<std::int32_t> leaf_begin, leaf_count, node_begin, node_count, crossings, material;
    AlignedVector<float> bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z;
    QuadricSoA leaves;  // material unused; the centre of every leaf kind
    AlignedVector<std::int32_t> leaf_solid, leaf_material;
    AlignedVector<float> frame_r0x, frame_r0y, frame_r0z, frame_r1x, frame_r1y, frame_r1z, frame_r2x, frame_r2y,
        frame_r2z, torus_rho, torus_y_scale, capped_slope;
    // Each leaf's reach: its node's box met with every ancestor's (leaf_reach: 0 the whole
    // space, 1 the box, 2 empty); the kernel holds the leaf outside beyond it.
    AlignedVector<std::int32_t> leaf_reach;
    AlignedVector<float> leaf_reach_lo_x, leaf_reach_lo_y, leaf_reach_lo_z, leaf_reach_hi_x, leaf_reach_hi_y, leaf_reach_hi_z;
    // Read as uniform values per node, never per lane.
    std::vector<std::int32_t> node_op, node_a, node_b, node_outside, node_bounded;
    std::vector<float> node_lo_x, node_lo_y, node_lo_z, node_hi_x, node_hi_y, node_hi_z;
    // An object of few leaves (whole_slots[i] >= 0) runs its whole tree's program: whole_program
    // [whole_program_begin[i] .. + whole_length[i]) over slots whole_leaf[whole_leaf_begin[i] ..
    // + whole_slots[i]) (each a global leaf index).
    AlignedVector<std::int32_t> whole_slots, whole_length, whole_leaf_begin, whole_program_begin;
    std::vector<std::int32_t> whole_leaf, whole_program;
    std::size_t count = 0;

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, leaf_begin, leaf_count, node_begin, node_count, crossings, material, bound_lo_x,
                       bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z, whole_slots, whole_length,
                       whole_leaf_begin, whole_program_begin);
    }
    void resize_leaves(std::size_t n) {
        leaves.resize(n);
        resize_columns(n, leaf_solid, leaf_material, frame_r0x, frame_r0y, frame_r0z, frame_r1x, frame_r1y, frame_r1z, frame_r2x,
                       frame_r2y, frame_r2z, torus_rho, torus_y_scale, capped_slope, leaf_reach, leaf_reach_lo_x,
                       leaf_reach_lo_y, leaf_reach_lo_z, leaf_reach_hi_x, leaf_reach_hi_y, leaf_reach_hi_z);
    }
};

// Blobs (src/geometry/blob.hpp): the surface where the summed field of a blob's components
// reaches `threshold`. A blob is stored as cells (rows): each row is one box of the blob's own
// frame (x = L (w - center), as tori) with the components whose support reaches it, so a ray
// costs the components of the cells it crosses. Row i: frame, threshold, field (0: POV-Ray's
// polynomial s (1 - q)^2, 1: Blinn's exponential s (e^-q - floor)), the cell box cell_lo/hi_*,
// world bounds, and components comp_*[comp_begin[i] .. + comp_count[i]). A component is the
// segment from (comp_x, comp_y, comp_z) along (comp_ax, comp_ay, comp_az) (zero for a sphere),
// comp_inv_len2 = 1 / |axis|^2 (0 for a sphere), comp_inv_r2 = 1 / radius^2, strength, and
// comp_floor (the exponential field's cut-off, 0 for the polynomial one); q = distance^2 to the
// segment / radius^2; comp_reach: the q at and beyond which the field is 0 (1, or -ln floor
// rounded up). slack: the rounding allowance of the row's field bounds. max_components
// is the largest comp_count (normals loop to it).
struct BlobSoA {
    AlignedVector<float> center_x, center_y, center_z;
    AlignedVector<float> l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z;
    AlignedVector<float> threshold, slack;
    AlignedVector<float> cell_lo_x, cell_lo_y, cell_lo_z, cell_hi_x, cell_hi_y, cell_hi_z;
    AlignedVector<float> bound_lo_x, bound_lo_y, bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z;
    AlignedVector<std::int32_t> field, comp_begin, comp_count, material;
    AlignedVector<float> comp_x, comp_y, comp_z, comp_ax, comp_ay, comp_az, comp_inv_len2, comp_inv_r2, comp_strength,
        comp_floor, comp_reach;
    std::size_t count = 0, component_total = 0;
    std::int32_t max_components = 0;

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, center_x, center_y, center_z, l0x, l0y, l0z, l1x, l1y, l1z, l2x, l2y, l2z, threshold, slack,
                       cell_lo_x, cell_lo_y, cell_lo_z, cell_hi_x, cell_hi_y, cell_hi_z, bound_lo_x, bound_lo_y,
                       bound_lo_z, bound_hi_x, bound_hi_y, bound_hi_z, field, comp_begin, comp_count, material);
    }
    void resize_components(std::size_t n) {
        component_total = n;
        resize_columns(n, comp_x, comp_y, comp_z, comp_ax, comp_ay, comp_az, comp_inv_len2, comp_inv_r2, comp_strength,
                       comp_floor, comp_reach);
    }
};

}  // namespace lanecast
