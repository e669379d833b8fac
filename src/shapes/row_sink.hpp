// SPDX-License-Identifier: Apache-2.0
// src/shapes/row_sink.hpp — RowSink: the rows compile() collects, per primitive kind, in object order.
//
// compile() (src/scene/compile.cpp) walks the objects in order and hands each to its binding's
// compile step (src/shapes/binding.hpp), which adds rows to the kinds it emits. Rows of one kind
// keep object order whichever binding made them (a transformed sphere's ellipsoid row sits among
// the quadrics' ones as its object does), so tables, BVH builds and images do not depend on how
// the bindings are split. KindRows<Kind> says how a kind's rows are kept and laid into its
// table; each records the object that made every row (CompiledScene::row_owner).
//   - the default: a kind whose table has `Row`, resize(n) and set(i, row, material) (new kinds);
//   - built rows: the kind's primitive (make_* of its kernel header) laid out by its *_table();
//   - triangles: counted in the binding's reserve pass, then written in place (a mesh's rows
//     are never copied).
#pragma once

#include "src/geometry/registry.hpp"
#include "src/scene/compiled_scene.hpp"
#include "src/scene/description.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

namespace lanecast::scene {

inline Vec3<float> to_float(const Vec3d& v) noexcept {
    return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

// Unit vector along a non-zero d: divided by its largest |component| first, so tiny or huge
// vectors neither underflow nor overflow, then normalised (in double).
inline Vec3d unit_vector(const Vec3d& d) noexcept {
    const double m = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    return normalize(d * (1.0 / m));
}

// A point of the object placed by its transform.
inline Vec3d placed_point(const ObjectDesc& o, const Vec3d& v) noexcept {
    return o.transformed ? o.transform.point(v) : v;
}

// Rows of one kind and the objects that made them, in object order.
template <class Row>
struct CollectedRows {
    std::vector<Row> rows;
    std::vector<std::int32_t> materials;
    std::vector<std::uint32_t> owners;

    void add(Row row, std::int32_t material, std::uint32_t owner) {
        rows.push_back(std::move(row));
        materials.push_back(material);
        owners.push_back(owner);
    }
    template <class Table>
    void begin(Table&) {}
};

// The default: the kind's table defines `Row` and set(i, row, material).
template <class Kind>
struct KindRows : CollectedRows<typename Kind::Table::Row> {
    void lay_out(typename Kind::Table& t) const {
        t.resize(this->rows.size());
        for (std::size_t i = 0; i < this->rows.size(); ++i) t.set(i, this->rows[i], this->materials[i]);
    }
};

struct SphereRow {
    Vec3<float> center;
    float radius;
};
template <>
struct KindRows<SphereKind> : CollectedRows<SphereRow> {
    void lay_out(SphereSoA& t) const {
        t.resize(rows.size());
        for (std::size_t i = 0; i < rows.size(); ++i) t.set(i, rows[i].center, rows[i].radius, materials[i]);
    }
};

struct PlaneRow {
    Vec3<float> normal;
    float offset;
};
template <>
struct KindRows<PlaneKind> : CollectedRows<PlaneRow> {
    void lay_out(PlaneSoA& t) const {
        t.resize(rows.size());
        for (std::size_t i = 0; i < rows.size(); ++i) t.set(i, rows[i].normal, rows[i].offset, materials[i]);
    }
};

// Triangles: the reserve pass counts them (expect) and says whether any carries shading
// normals; begin() sizes the table, and add() writes each row in place.
template <>
struct KindRows<TriangleKind> {
    std::size_t expected = 0, next = 0;
    bool shading_normals = false;
    TriangleSoA* table = nullptr;
    std::vector<std::uint32_t> owners;

    void expect(std::size_t n, bool with_normals) {
        expected += n;
        shading_normals = shading_normals || with_normals;
    }
    void begin(TriangleSoA& t) {
        table = &t;
        t.resize(expected);
        if (shading_normals) t.enable_shading_normals();
        owners.resize(expected);
    }
    // Only after begin(), at most `expected` rows in all.
    void add(const Vec3<float>& a, const Vec3<float>& b, const Vec3<float>& c, std::int32_t material,
             std::uint32_t owner) noexcept {
        owners[next] = owner;
        table->set(next++, a, b, c, material);
    }
    // The shading normals of the row the next add() writes.
    void set_next_shading_normals(const Vec3<float>& a, const Vec3<float>& b, const Vec3<float>& c) noexcept {
        table->set_shading_normals(next, a, b, c);
    }
    void lay_out(TriangleSoA&) const {}
};

// Quadric kinds, rows stored by the kernel header's store function.
template <class Table, void (*Store)(Table&, std::size_t, const QuadricPrimitive&, std::int32_t)>
struct StoredQuadricRows : CollectedRows<QuadricPrimitive> {
    void lay_out(Table& t) const {
        t.resize(rows.size());
        for (std::size_t i = 0; i < rows.size(); ++i) Store(t, i, rows[i], materials[i]);
    }
};
inline void store_open_quadric_row(QuadricSoA& t, std::size_t i, const QuadricPrimitive& q, std::int32_t m) {
    store_quadric(t, i, q, m);
}
inline void store_closed_quadric_row(ClosedQuadricSoA& t, std::size_t i, const QuadricPrimitive& q, std::int32_t m) {
    store_closed_quadric(t, i, q, m);
}
inline void store_clipped_quadric_row(ClippedQuadricSoA& t, std::size_t i, const QuadricPrimitive& q, std::int32_t m) {
    store_clipped_quadric(t, i, q, m);
}
template <>
struct KindRows<QuadricKind> : StoredQuadricRows<QuadricSoA, store_open_quadric_row> {};
template <>
struct KindRows<EllipsoidKind> : StoredQuadricRows<ClosedQuadricSoA, store_closed_quadric_row> {};
template <>
struct KindRows<ClippedQuadricKind> : StoredQuadricRows<ClippedQuadricSoA, store_clipped_quadric_row> {};
template <>
struct KindRows<SlabClippedQuadricKind> : StoredQuadricRows<ClippedQuadricSoA, store_clipped_quadric_row> {};

template <>
struct KindRows<TorusKind> : CollectedRows<TorusPrimitive> {
    void lay_out(TorusSoA& t) const {
        t.resize(rows.size());
        for (std::size_t i = 0; i < rows.size(); ++i) store_torus(t, i, rows[i], materials[i]);
    }
};

// Kinds whose kernel header lays out a whole table from the primitives (*_table()).
template <class Primitive, class Table, Table (*Make)(const std::vector<Primitive>&, const std::vector<std::int32_t>&)>
struct BuiltRows : CollectedRows<Primitive> {
    void lay_out(Table& t) const { t = Make(this->rows, this->materials); }
};
template <>
struct KindRows<PolygonKind> : BuiltRows<PolygonPrimitive, PolygonSoA, polygon_table> {};
template <>
struct KindRows<PrismKind> : BuiltRows<PrismPrimitive, PrismSoA, prism_table> {};
template <>
struct KindRows<LatheKind> : BuiltRows<LathePrimitive, LatheSoA, lathe_table> {};
template <>
struct KindRows<CsgKind> : BuiltRows<CsgPrimitive, CsgSoA, csg_table> {};
template <>
struct KindRows<BlobKind> : BuiltRows<BlobPrimitive, BlobSoA, blob_table> {};

// The rows of every registered kind, and the object being compiled.
class RowSink {
public:
    RowSink(const Description& d, CompiledScene& s) : description_(d), scene_(s) {}

    template <class Kind>
    KindRows<Kind>& rows() noexcept {
        return std::get<kind_id<Kind>>(rows_);
    }
    // A row of Kind for the current object, with its material.
    template <class Kind, class Row>
    void add(Row&& row) {
        rows<Kind>().add(std::forward<Row>(row), material_, owner_);
    }

    const Description& description() const noexcept { return description_; }
    std::int32_t material() const noexcept { return material_; }
    std::uint32_t owner() const noexcept { return owner_; }
    // The object the bindings' steps are called for next (index in Description::objects).
    void set_object(std::size_t index) noexcept {
        owner_ = static_cast<std::uint32_t>(index);
        material_ = description_.objects[index].material;
    }

    // Between the reserve pass and the compile pass.
    void begin() {
        for_each_kind(scene_.tables, [&](auto kind, auto& table) { rows<decltype(kind)>().begin(table); });
    }
    // After the compile pass: every table laid out, and row_owner filled.
    void finish() {
        for_each_kind(scene_.tables, [&](auto kind, auto& table) {
            using Kind = decltype(kind);
            rows<Kind>().lay_out(table);
            scene_.row_owner[kind_id<Kind>] = std::move(rows<Kind>().owners);
        });
    }

private:
    template <class List>
    struct RowsOf;
    template <class... Kinds>
    struct RowsOf<KindList<Kinds...>> {
        using type = std::tuple<KindRows<Kinds>...>;
    };

    const Description& description_;
    CompiledScene& scene_;
    typename RowsOf<PrimitiveKinds>::type rows_;
    std::int32_t material_ = 0;
    std::uint32_t owner_ = 0;
};

}  // namespace lanecast::scene
