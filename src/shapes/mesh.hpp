// SPDX-License-Identifier: Apache-2.0
// src/shapes/mesh.hpp — triangle meshes: "triangles", "mesh": description, parser, checks, compile step.
//
// Two scene-format types read into one MeshDesc (an inline "triangles" list, a "mesh" file read
// with assimp), the mesh of a tessellated "bicubic_patch" or "height_field" (src/shapes/patch.hpp,
// src/shapes/heightfield.hpp), or a mesh of the caller's buffers (lanecast::Scene::add_mesh);
// compiled to TriangleKind rows, vertices by M v and shading normals by (M^-1)^T n.
// The binding contract: src/shapes/binding.hpp; the parser: mesh_format.cpp; checks and compile
// step: mesh.cpp.
#pragma once

#include "src/internal_api.hpp"
#include "src/shapes/binding.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace lanecast {
struct TriangleKind;     // src/geometry/triangle.hpp
struct TessellatedMesh;  // src/geometry/tessellate.hpp
}  // namespace lanecast

namespace lanecast::scene {

// An indexed triangle mesh (inline "triangles", a "mesh" file, or a tessellated "height_field" or
// "bicubic_patch", src/geometry/tessellate.hpp); every face index is in [0, vertices.size()).
// normals: empty (flat shading) or one object-space shading normal per vertex (unit, or zero for
// a vertex without one); compile maps them with the (T^-1)^T rule.
// A mesh built in code (lanecast::Scene::add_mesh) instead holds `buffers`: the caller's float
// vertex, index and normal buffers (or its own copy of them, Sharing::copy), read by compile
// straight into the triangle table; vertices, faces and normals then stay empty.
struct MeshBuffers;
struct MeshDesc {
    std::vector<Vec3d> vertices;
    std::vector<std::array<std::int32_t, 3>> faces;
    std::vector<Vec3d> normals;
    std::shared_ptr<const MeshBuffers> buffers;

    std::size_t vertex_count() const noexcept;
    std::size_t face_count() const noexcept;
    bool has_normals() const noexcept;
    Vec3d vertex(std::size_t i) const noexcept;
    std::array<std::int32_t, 3> face(std::size_t k) const noexcept;
    Vec3d normal(std::size_t i) const noexcept;
};
// Strided float buffers (strides in bytes). Indices are unsigned 32-bit in the caller's buffer;
// validate() checks each against vertex_count before compile reads through them.
struct MeshBuffers {
    const float* vertices = nullptr;
    std::size_t vertex_count = 0, vertex_stride = 12;
    const std::uint32_t* indices = nullptr;
    std::size_t triangle_count = 0, index_stride = 12;
    const float* normals = nullptr;  // null: flat; else one per vertex
    std::size_t normal_stride = 12;
    // Sharing::copy: the storage the pointers above point into.
    std::vector<float> own_vertices, own_normals;
    std::vector<std::uint32_t> own_indices;

    Vec3d vertex(std::size_t i) const noexcept {
        const auto* p = reinterpret_cast<const float*>(reinterpret_cast<const char*>(vertices) + i * vertex_stride);
        return {double(p[0]), double(p[1]), double(p[2])};
    }
    Vec3d normal(std::size_t i) const noexcept {
        const auto* p = reinterpret_cast<const float*>(reinterpret_cast<const char*>(normals) + i * normal_stride);
        return {double(p[0]), double(p[1]), double(p[2])};
    }
    std::array<std::uint32_t, 3> index(std::size_t k) const noexcept {
        const auto* p = reinterpret_cast<const std::uint32_t*>(reinterpret_cast<const char*>(indices) + k * index_stride);
        return {p[0], p[1], p[2]};
    }
};
inline std::size_t MeshDesc::vertex_count() const noexcept { return buffers ? buffers->vertex_count : vertices.size(); }
inline std::size_t MeshDesc::face_count() const noexcept { return buffers ? buffers->triangle_count : faces.size(); }
inline bool MeshDesc::has_normals() const noexcept { return buffers ? buffers->normals != nullptr : !normals.empty(); }
inline Vec3d MeshDesc::vertex(std::size_t i) const noexcept { return buffers ? buffers->vertex(i) : vertices[i]; }
inline Vec3d MeshDesc::normal(std::size_t i) const noexcept { return buffers ? buffers->normal(i) : normals[i]; }
// Only after validation: every index of `buffers` is below vertex_count (< 2^31).
inline std::array<std::int32_t, 3> MeshDesc::face(std::size_t k) const noexcept {
    if (!buffers) return faces[k];
    const auto f = buffers->index(k);
    return {static_cast<std::int32_t>(f[0]), static_cast<std::int32_t>(f[1]), static_cast<std::int32_t>(f[2])};
}

// A tessellation's mesh (its vertices, faces and normals moved in).
LANECAST_INTERNAL_API MeshDesc mesh_of(TessellatedMesh&& t);

struct MeshBinding {
    using Description = MeshDesc;
    using Primitives = KindList<TriangleKind>;
    static constexpr std::string_view format_name = "triangles";
    static std::vector<ObjectType<MeshDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const MeshDesc& shape);
    static void compile(const ObjectDesc& o, const MeshDesc& shape, RowSink& sink);
    static void estimate(const MeshDesc& shape, PrimitiveEstimate& e);
    static void reserve(const ObjectDesc& o, const MeshDesc& m, RowSink& sink);
};

}  // namespace lanecast::scene
