// src/io/mesh_import.hpp — triangle meshes from files (OBJ, PLY, STL, glTF/GLB, ...) via assimp.
//
// One flat triangle list in world space: the scene graph is walked from the root, depth first,
// children in order (for glTF: the default scene's root nodes, as WORKLOADS.md's W4 defines);
// each node's world matrix is parent world x node matrix, multiplied in double; each mesh of a
// node appends its vertices transformed to world space (double, rounded to float once) and its
// faces with indices offset by the vertices already appended, and its vertex normals (if the
// file has them) by the inverse transpose. Instanced meshes are duplicated.
// No post-processing that reorders, welds or drops anything (aiProcess flags 0 apart from
// triangulating polygons, which leaves triangles untouched): primitive ids follow the file.
#pragma once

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

// Reads the mesh file at `path`. Throws MeshImportError with assimp's reason when the file is
// missing, unreadable, or holds no triangles.
TriangleMesh import_mesh(const std::string& path);

}  // namespace lanecast
