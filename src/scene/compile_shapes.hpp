// SPDX-License-Identifier: Apache-2.0
// src/scene/compile_shapes.hpp — the compile step for quadrics, tori and object transforms.
//
// Used by compile.cpp's fill_primitives. Transforms are folded into each kind's SoA data
// (src/geometry/transform.hpp says how per kind): spheres under a similarity (rotation, uniform
// scale, translation) stay spheres, other transformed spheres become ellipsoid quadrics
// (ClosedQuadricKind); planes get M p and (M^-1)^T n; triangle and mesh vertices get M v;
// quadrics are transformed as 4x4 forms and sorted into the unbounded (QuadricKind), closed
// (ellipsoid, ClosedQuadricKind) and clipped (ClippedQuadricKind, or SlabClippedQuadricKind
// when one clip row is left) kinds; tori keep their unit
// frame (TorusKind), and so do prisms and lathes (PrismKind, LatheKind); polygons get M v for their vertices
// (PolygonKind). Construction errors the loader could not see become a SceneError at the object.
// Every row set here records the object that made it in CompiledScene::row_owner.
#pragma once

#include "src/geometry/registry.hpp"
#include "src/geometry/transform.hpp"
#include "src/scene/compiled_scene.hpp"
#include "src/scene/description.hpp"
#include "src/scene/scene_error.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <variant>
#include <vector>

namespace lanecast::scene {

// A sphere whose transform is not a similarity is compiled as an ellipsoid quadric.
inline bool sphere_is_quadric(const ObjectDesc& o) noexcept {
    double scale = 1;
    return std::holds_alternative<SphereDesc>(o.shape) && o.transformed && !is_similarity(o.transform, scale);
}
inline SphereDesc placed_sphere(const ObjectDesc& o, const SphereDesc& s) noexcept {
    if (!o.transformed) return s;
    double scale = 1;
    is_similarity(o.transform, scale);
    return {o.transform.point(s.center), s.radius * scale};
}
inline PlaneDesc placed_plane(const ObjectDesc& o, const PlaneDesc& p) {
    if (!o.transformed) return p;
    const TransformedPlane t = transform_plane(p.point, p.normal, o.transform);
    return {t.point, t.normal};
}
inline Vec3d placed_point(const ObjectDesc& o, const Vec3d& v) noexcept {
    return o.transformed ? o.transform.point(v) : v;
}

// A primitive built for a table row, its material, and the index in Description::objects of the
// object that made it (CompiledScene::row_owner).
template <class Primitive>
struct OwnedRow {
    Primitive primitive;
    std::int32_t material;
    std::uint32_t owner;
};
template <class Kind, class Rows>
inline void set_owners(CompiledScene& s, const Rows& rows) {
    std::vector<std::uint32_t>& owners = s.row_owner[kind_id<Kind>];
    owners.resize(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) owners[i] = rows[i].owner;
}

// Fills the quadric and torus tables (including transformed spheres that became ellipsoids),
// with each row's owner (CompiledScene::row_owner).
inline void fill_quadrics_and_tori(const Description& d, CompiledScene& s) {
    std::vector<OwnedRow<QuadricPrimitive>> open, closed, clipped, slab;
    std::vector<OwnedRow<TorusPrimitive>> tori;
    for (std::size_t index = 0; index < d.objects.size(); ++index) {
        const ObjectDesc& o = d.objects[index];
        const auto owner = static_cast<std::uint32_t>(index);
        try {
            if (const auto* q = std::get_if<QuadricDesc>(&o.shape)) {
                const QuadricClip clip{q->clipped, q->clip_min, q->clip_max};
                QuadricPrimitive p = make_quadric(q->shape, q->radii, q->coefficients, o.transform, clip);
                // slab: clipped quadrics left with one clip row, SlabClippedQuadricKind (quadric.hpp).
                (p.clipped ? (p.clip_rows == 1 ? slab : clipped) : (p.closed ? closed : open))
                    .push_back({std::move(p), o.material, owner});
            } else if (const auto* t = std::get_if<TorusDesc>(&o.shape)) {
                tori.push_back({make_torus(t->major, t->minor, o.transform), o.material, owner});
            } else if (sphere_is_quadric(o)) {
                const auto& sp = std::get<SphereDesc>(o.shape);
                closed.push_back({sphere_as_quadric(sp.center, sp.radius, o.transform), o.material, owner});
            }
        } catch (const std::invalid_argument& e) {
            throw SceneError(d.name, SceneErrorKind::invalid, o.where, e.what());
        }
    }
    QuadricSoA& open_table = table_of<QuadricKind>(s.tables);
    ClosedQuadricSoA& closed_table = table_of<ClosedQuadricKind>(s.tables);
    ClippedQuadricSoA& clipped_table = table_of<ClippedQuadricKind>(s.tables);
    ClippedQuadricSoA& slab_table = table_of<SlabClippedQuadricKind>(s.tables);
    TorusSoA& torus_table = table_of<TorusKind>(s.tables);
    open_table.resize(open.size());
    closed_table.resize(closed.size());
    clipped_table.resize(clipped.size());
    slab_table.resize(slab.size());
    torus_table.resize(tori.size());
    for (std::size_t i = 0; i < open.size(); ++i) store_quadric(open_table, i, open[i].primitive, open[i].material);
    for (std::size_t i = 0; i < closed.size(); ++i)
        store_closed_quadric(closed_table, i, closed[i].primitive, closed[i].material);
    for (std::size_t i = 0; i < clipped.size(); ++i)
        store_clipped_quadric(clipped_table, i, clipped[i].primitive, clipped[i].material);
    for (std::size_t i = 0; i < slab.size(); ++i)
        store_clipped_quadric(slab_table, i, slab[i].primitive, slab[i].material);
    for (std::size_t i = 0; i < tori.size(); ++i) store_torus(torus_table, i, tori[i].primitive, tori[i].material);
    set_owners<QuadricKind>(s, open);
    set_owners<ClosedQuadricKind>(s, closed);
    set_owners<ClippedQuadricKind>(s, clipped);
    set_owners<SlabClippedQuadricKind>(s, slab);
    set_owners<TorusKind>(s, tori);
}

// Fills Kind's table from the objects whose shape is a Desc: build(desc, transform) makes each
// primitive (its errors become a SceneError at the object) and table(primitives, materials)
// lays them out, one row per object in object order.
template <class Kind, class Desc, class Build, class Table>
inline void fill_built_kind(const Description& d, CompiledScene& s, Build&& build, Table&& table) {
    std::vector<decltype(build(std::declval<const Desc&>(), std::declval<const Affine3&>()))> built;
    std::vector<std::int32_t> materials;
    std::vector<std::uint32_t>& owners = s.row_owner[kind_id<Kind>];
    owners.clear();
    for (std::size_t index = 0; index < d.objects.size(); ++index) {
        const ObjectDesc& o = d.objects[index];
        const auto* desc = std::get_if<Desc>(&o.shape);
        if (!desc) continue;
        try {
            built.push_back(build(*desc, o.transform));
        } catch (const std::invalid_argument& e) {
            throw SceneError(d.name, SceneErrorKind::invalid, o.where, e.what());
        }
        materials.push_back(o.material);
        owners.push_back(static_cast<std::uint32_t>(index));
    }
    table_of<Kind>(s.tables) = table(built, materials);
}

// Polygons (vertices placed by the object transform), prisms and lathes (their own frames).
inline void fill_polygons_prisms_lathes(const Description& d, CompiledScene& s) {
    fill_built_kind<PolygonKind, PolygonDesc>(
        d, s, [](const PolygonDesc& p, const Affine3& m) { return make_polygon(p.loops, m); }, polygon_table);
    fill_built_kind<PrismKind, PrismDesc>(
        d, s, [](const PrismDesc& p, const Affine3& m) { return make_prism(p.loops, p.y_lo, p.y_hi, m); }, prism_table);
    fill_built_kind<LatheKind, LatheDesc>(
        d, s, [](const LatheDesc& l, const Affine3& m) { return make_lathe(l.profile, m); }, lathe_table);
    fill_built_kind<BlobKind, BlobDesc>(
        d, s, [](const BlobDesc& b, const Affine3& m) { return make_blob(b.threshold, b.components, m); }, blob_table);
}

// The CSG expression of a CSG child or object placed by `parent` (object to world); a child's
// own transform applies first. Errors in a child (a singular transform, bad radii) are reported
// at that child.
inline CsgNode csg_node(const Description& d, const ObjectDesc& o, const Affine3& parent) {
    const Affine3 m = then(o.transform, parent);
    // The loader bounds each object's own transform; the composition with the parents' is only
    // known here, and must stay in float range both ways (the kernels run in float).
    const auto in_float_range = [](const Affine3& a) {
        for (const auto& row : a.m)
            for (double v : row)
                if (!(std::abs(v) <= double(std::numeric_limits<float>::max()))) return false;
        return true;
    };
    if (!m.invertible() || !in_float_range(m) || !in_float_range(m.inverse()))
        throw SceneError(d.name, SceneErrorKind::invalid, o.where,
                         "this CSG child's transform composed with its parents' overflows the 32-bit float range "
                         "or is singular");
    try {
        if (const auto* sp = std::get_if<SphereDesc>(&o.shape))
            return csg_quadric(QuadricShape::ellipsoid, {sp->radius, sp->radius, sp->radius}, {},
                               then(Affine3::translate(sp->center), m));
        if (const auto* q = std::get_if<QuadricDesc>(&o.shape)) return csg_quadric(q->shape, q->radii, q->coefficients, m);
        if (const auto* pl = std::get_if<PlaneDesc>(&o.shape)) return csg_half_space(pl->point, pl->normal, m);
        if (const auto* b = std::get_if<BoxDesc>(&o.shape)) return csg_box(b->min, b->max, m);
        if (const auto* t = std::get_if<TorusDesc>(&o.shape)) return csg_torus(t->major, t->minor, m);
    } catch (const std::invalid_argument& e) {
        throw SceneError(d.name, SceneErrorKind::invalid, o.where, e.what());
    }
    const CsgDesc& c = std::get<CsgDesc>(o.shape);  // load_scene admits no other child type
    CsgNode n;
    n.op = c.op == CsgOp::union_ ? CsgNode::Op::union_
           : c.op == CsgOp::intersection ? CsgNode::Op::intersection : CsgNode::Op::difference;
    for (const ObjectDesc& child : c.children) n.children.push_back(csg_node(d, child, m));
    return n;
}

// CSG objects and boxes (a box is a CSG solid of its six half-spaces), one row per object.
inline void fill_csg(const Description& d, CompiledScene& s) {
    std::vector<CsgPrimitive> built;
    std::vector<std::int32_t> materials;
    std::vector<std::uint32_t>& owners = s.row_owner[kind_id<CsgKind>];
    owners.clear();
    for (std::size_t index = 0; index < d.objects.size(); ++index) {
        const ObjectDesc& o = d.objects[index];
        if (!std::holds_alternative<CsgDesc>(o.shape) && !std::holds_alternative<BoxDesc>(o.shape)) continue;
        const CsgNode root = csg_node(d, o, Affine3::identity());
        try {
            built.push_back(make_csg(root));
        } catch (const std::invalid_argument& e) {
            throw SceneError(d.name, SceneErrorKind::invalid, o.where, e.what());
        }
        materials.push_back(o.material);
        owners.push_back(static_cast<std::uint32_t>(index));
    }
    table_of<CsgKind>(s.tables) = csg_table(built, materials);
}

}  // namespace lanecast::scene
