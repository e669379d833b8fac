// SPDX-License-Identifier: Apache-2.0
// src/shapes/mesh.cpp — MeshBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (mesh_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/mesh.hpp"

#include "src/geometry/tessellate.hpp"
#include "src/geometry/triangle.hpp"
#include "src/scene/checker.hpp"
#include "src/shapes/row_sink.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace lanecast::scene {

namespace {

std::string out_of_range(long long index, std::size_t vertices) {
    return "face index " + std::to_string(index) + " is out of range: the mesh has " + std::to_string(vertices) + " vertices";
}

// A mesh held in the caller's float buffers: float coordinates are within the float range
// whenever they are finite.
void check_mesh_buffers(const Checker& c, const std::string& p, const MeshBuffers& b) {
    const std::string vp = key_path(p, "vertices"), fp = key_path(p, "faces"), np = key_path(p, "normals");
    constexpr auto kMaxVertices = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
    if (b.vertex_count > kMaxVertices)
        c.fail(vp, "a mesh may have at most " + std::to_string(kMaxVertices) + " vertices, got " + std::to_string(b.vertex_count));
    // Strides in bytes between consecutive triples: whole floats (or indices), not overlapping.
    const auto stride_ok = [](std::size_t s) { return s >= 3 * sizeof(float) && s % sizeof(float) == 0; };
    if (b.vertex_count > 0 && b.vertices == nullptr)
        c.fail(vp, "the vertex buffer is null but holds " + std::to_string(b.vertex_count) + " vertices");
    if (!stride_ok(b.vertex_stride))
        c.fail(vp, "the vertex stride must be a multiple of 4 bytes and at least 12, got " + std::to_string(b.vertex_stride));
    if (b.triangle_count > 0 && b.indices == nullptr)
        c.fail(fp, "the index buffer is null but holds " + std::to_string(b.triangle_count) + " triangles");
    if (!stride_ok(b.index_stride))
        c.fail(fp, "the index stride must be a multiple of 4 bytes and at least 12, got " + std::to_string(b.index_stride));
    if (b.normals != nullptr && !stride_ok(b.normal_stride))
        c.fail(np, "the normal stride must be a multiple of 4 bytes and at least 12, got " + std::to_string(b.normal_stride));
    for (std::size_t i = 0; i < b.vertex_count; ++i) {
        const Vec3d v = b.vertex(i);
        if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))) c.vec3(index_path(vp, i), v);
    }
    for (std::size_t k = 0; k < b.triangle_count; ++k) {
        const auto f = b.index(k);
        for (std::size_t j = 0; j < 3; ++j)
            if (f[j] >= b.vertex_count) c.fail(index_path(index_path(fp, k), j), out_of_range(f[j], b.vertex_count));
    }
    if (b.normals != nullptr)
        for (std::size_t i = 0; i < b.vertex_count; ++i) {
            const Vec3d n = b.normal(i);
            if (!(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z))) c.vec3(index_path(np, i), n);
        }
}

}  // namespace

void MeshBinding::check(const Checker& c, const std::string& p, const MeshDesc& m) {
    if (m.buffers) {
        check_mesh_buffers(c, p, *m.buffers);
        return;
    }
    const std::string vp = key_path(p, "vertices"), fp = key_path(p, "faces"), np = key_path(p, "normals");
    for (std::size_t i = 0; i < m.vertices.size(); ++i) c.vec3(index_path(vp, i), m.vertices[i]);
    for (std::size_t k = 0; k < m.faces.size(); ++k)
        for (std::size_t j = 0; j < 3; ++j) {
            const std::int32_t i = m.faces[k][j];
            const std::string at = index_path(index_path(fp, k), j);
            if (i < 0) c.fail(at, "face indices must be >= 0, got " + std::to_string(i));
            if (static_cast<std::size_t>(i) >= m.vertices.size()) c.fail(at, out_of_range(i, m.vertices.size()));
        }
    if (!m.normals.empty()) {
        if (m.normals.size() != m.vertices.size())
            c.fail(np, "\"normals\" needs one normal per vertex (" + std::to_string(m.vertices.size()) + "), got " +
                           std::to_string(m.normals.size()));
        // Unit, or zero for a vertex without one (smooth normals of a vertex no face uses).
        for (std::size_t i = 0; i < m.normals.size(); ++i) c.vec3(index_path(np, i), m.normals[i]);
    }
}

// The invariants the compile step relies on for meshes built in code (validate() is not
// required before compile()): normals one per vertex, buffers present, every index in range.
void MeshBinding::reserve(const ObjectDesc& o, const MeshDesc& m, RowSink& sink) {
    // Caller buffers hold one normal per vertex by construction; their indices are unsigned,
    // and one of 2^31 or more reads as negative through face() and is refused.
    if (!m.buffers && !m.normals.empty() && m.normals.size() != m.vertices.size())
        throw std::out_of_range("scene::compile: object " + o.where.path + " has " + std::to_string(m.normals.size()) +
                                " normals for " + std::to_string(m.vertices.size()) + " vertices");
    if (m.buffers && m.face_count() > 0 && (!m.buffers->indices || !m.buffers->vertices))
        throw std::out_of_range("scene::compile: object " + o.where.path + " has a null vertex or index buffer");
    const std::size_t vertices = m.vertex_count(), faces = m.face_count();
    for (std::size_t k = 0; k < faces; ++k)
        for (std::int32_t i : m.face(k))
            if (i < 0 || static_cast<std::size_t>(i) >= vertices)
                throw std::out_of_range("scene::compile: face index " +
                                        (m.buffers ? std::to_string(static_cast<std::uint32_t>(i)) : std::to_string(i)) +
                                        " out of range in object " + o.where.path);
    sink.rows<TriangleKind>().expect(faces, m.has_normals());
}

// Read through MeshDesc's accessors, so a mesh of caller buffers (float) compiles exactly as a
// JSON mesh whose vertices are the same float values. Shading normals by (T^-1)^T,
// renormalised (zero normals stay zero: flat).
void MeshBinding::compile(const ObjectDesc& o, const MeshDesc& shape, RowSink& sink) {
    const Affine3 inverse = o.transformed ? o.transform.inverse() : Affine3{};
    const auto placed_normal = [&](std::int32_t k) {
        const Vec3d given = shape.normal(static_cast<std::size_t>(k));
        const Vec3d n = o.transformed ? inverse.transposed_vector(given) : given;
        const double len = std::sqrt(dot(n, n));
        return to_float(len > 0 ? n * (1 / len) : n);
    };
    const auto placed_vertex = [&](std::int32_t k) {
        return to_float(placed_point(o, shape.vertex(static_cast<std::size_t>(k))));
    };
    KindRows<TriangleKind>& rows = sink.rows<TriangleKind>();
    const bool normals = shape.has_normals();
    const std::size_t faces = shape.face_count();
    for (std::size_t k = 0; k < faces; ++k) {  // indices checked by reserve()
        const std::array<std::int32_t, 3> f = shape.face(k);
        if (normals) rows.set_next_shading_normals(placed_normal(f[0]), placed_normal(f[1]), placed_normal(f[2]));
        rows.add(placed_vertex(f[0]), placed_vertex(f[1]), placed_vertex(f[2]), sink.material(), sink.owner());
    }
}

MeshDesc mesh_of(TessellatedMesh&& t) {
    MeshDesc m;
    m.vertices = std::move(t.vertices);
    m.faces = std::move(t.faces);
    m.normals = std::move(t.normals);
    return m;
}

void MeshBinding::estimate(const MeshDesc& m, PrimitiveEstimate& e) {
    e.triangles += static_cast<double>(m.face_count());
    e.shading_normals = e.shading_normals || m.has_normals();
}

}  // namespace lanecast::scene
