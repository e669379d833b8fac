// SPDX-License-Identifier: Apache-2.0
// src/io/mesh_import.hpp — triangle meshes from files (OBJ, PLY, STL, glTF/GLB, ...) via assimp.
//
// One flat triangle list in world space: the scene graph is walked from the root, depth first,
// children in order (for glTF: the default scene's root nodes, as docs/workloads.md's W4 defines);
// each node's world matrix is parent world x node matrix, multiplied in double; each mesh of a
// node appends its vertices transformed to world space (double, rounded to float once) and its
// faces with indices offset by the vertices already appended, and its vertex normals (if the
// file has them) by the inverse transpose. Instanced meshes are duplicated.
// No post-processing that reorders, welds or drops anything (aiProcess flags 0 apart from
// triangulating polygons, which leaves triangles untouched, and assimp's validation, which only
// checks): primitive ids follow the file.
//
// Bad files are refused, never trusted: a PLY or OFF header's element counts are checked against
// the file size before assimp allocates for them (inspect_mesh_file, which import_mesh calls too), assimp validates its scene
// (aiProcess_ValidateDataStructure: a truncated file's garbage face indices are an error, not a
// crash), and every face index is checked against the vertex count after the import.
#pragma once

#include "src/internal_api.hpp"
#include "soa/vec3.hpp"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace lanecast {

struct TriangleMesh {
    std::vector<Vec3<float>> vertices;
    std::vector<std::array<std::int32_t, 3>> faces;  // counter-clockwise = cross(v1-v0, v2-v0) outside
    std::size_t skipped_faces = 0;                   // points and lines in the file (not triangles)
    // The file's vertex normals mapped to world space by each node's (M^-1)^T and normalised,
    // one per vertex; empty unless every mesh of the file has them.
    std::vector<Vec3<float>> normals;
};

struct MeshImportError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// What a mesh file declares before it is read: its size, and for PLY and OFF the vertex and face
// counts of its header (0 for other formats, whose counts assimp only knows after reading).
struct MeshFileInfo {
    std::uint64_t file_bytes = 0;
    bool counts_known = false;
    std::uint64_t vertices = 0, faces = 0;
};
// Throws MeshImportError when the file is missing or not a regular file, or when a PLY or OFF
// header's counts need more data than the file holds (PLY binary: count x row size bytes; ASCII:
// at least 2 bytes per value; OFF: 6 bytes per vertex, 2 per face).
LANECAST_INTERNAL_API MeshFileInfo inspect_mesh_file(const std::string& path);

// Reads the mesh file at `path`. Throws MeshImportError with assimp's reason when the file is
// missing, unreadable, or holds no triangles, and naming the face when a face index is not below
// the vertex count.
LANECAST_INTERNAL_API TriangleMesh import_mesh(const std::string& path);

}  // namespace lanecast
