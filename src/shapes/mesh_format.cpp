// SPDX-License-Identifier: Apache-2.0
// src/shapes/mesh_format.cpp — MeshBinding's scene-format types: accepted keys and parsers.
//
// Part of the JSON component (lanecast_scene_json); the loader (src/scene/load_scene.cpp) reads
// every registered type through object_types() (src/scene/object_types.hpp). Each parser sees
// its object's keys already checked (Fields) and fails at the offending value.
#include "src/shapes/mesh.hpp"
#include "src/shapes/patch.hpp"  // tessellated_patch

#include "src/geometry/triangle.hpp"
#include "src/scene/json_walker.hpp"
#include "src/geometry/tessellate.hpp"
#include "src/io/mesh_import.hpp"
#include "src/scene/budget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace lanecast::scene {

namespace {

// "smooth": true: shading normals interpolated from area-weighted vertex normals (tessellate.hpp).
bool smooth_option(const Fields& f) {
    const auto n = f.find("smooth");
    return n && f.walker().boolean(*n);
}

MeshDesc parse_triangles(const Fields& f) {
    const Walker& w = f.walker();
    MeshDesc m;
    for (const Node& v : w.array(f.get("vertices"))) m.vertices.push_back(w.vec3(v));
    const auto limit = static_cast<long long>(m.vertices.size());
    for (const Node& face : w.array(f.get("faces"))) {
        const std::vector<Node> idx = w.array(face);
        if (idx.size() != 3) w.fail(face, "a face needs exactly 3 vertex indices, got " + std::to_string(idx.size()));
        std::array<std::int32_t, 3> tri{};
        for (std::size_t k = 0; k < 3; ++k) {
            const long long i = w.integer(idx[k], std::numeric_limits<std::int32_t>::min(),
                                          std::numeric_limits<std::int32_t>::max(), "a face index");
            if (i < 0) w.fail(idx[k], "face indices must be >= 0, got " + std::to_string(i));
            if (i >= limit)
                w.fail(idx[k], "face index " + std::to_string(i) + " is out of range: the mesh has " +
                                   std::to_string(limit) + " vertices");
            tri[k] = static_cast<std::int32_t>(i);
        }
        m.faces.push_back(tri);
    }
    if (auto list = f.find("normals")) {
        if (auto sm = f.find("smooth")) w.fail(*sm, "give either \"normals\" or \"smooth\", not both");
        const std::vector<Node> n = w.array(*list);
        if (n.size() != m.vertices.size())
            w.fail(*list, "\"normals\" needs one normal per vertex (" + std::to_string(m.vertices.size()) + "), got " +
                              std::to_string(n.size()));
        for (const Node& e : n) m.normals.push_back(normalize(w.direction(e, "a vertex normal")));
    } else if (smooth_option(f)) {
        m.normals = smooth_vertex_normals(m.vertices, m.faces);
    }
    return m;
}

// {"type": "mesh", "file": "..."}: a triangle mesh file read with assimp (src/io/mesh_import.hpp),
// the path relative to the scene file's directory. A missing, unreadable or corrupt file, and a
// mesh over the memory budget, is reported at the "file" value.
// Memory per byte of a mesh file whose counts are unknown before reading (OBJ, STL, glTF, ...):
// an OBJ vertex or face line is at least 8 bytes, a binary glTF position 12, and each costs
// ~100-160 bytes in assimp and the copies after it (budget.cpp).
inline constexpr double kMeshBytesPerFileByte = 16;
MeshDesc parse_mesh(const Fields& f) {
    const Walker& w = f.walker();
    const Node file = f.get("file");
    const std::string name = w.string(file);
    if (name.empty()) w.fail(file, "the mesh file name is empty");
    std::filesystem::path path(name);
    if (path.is_relative()) path = std::filesystem::path(w.source_name()).parent_path() / path;
    const bool smooth = smooth_option(f);
    // Memory: before assimp reads the file, what its header declares (PLY) or what its size
    // allows (other formats: kMeshBytesPerFileByte); after, the real counts.
    MeshFileInfo info;
    try {
        info = inspect_mesh_file(path.string());
    } catch (const MeshImportError& e) {
        w.fail(file, "cannot load mesh '" + name + "': " + e.what());
    }
    // A PLY face may be a polygon that becomes several triangles; counted as one here, the rest
    // is charged after the import.
    const double before = info.counts_known ? imported_mesh_bytes(double(info.vertices), double(info.faces), smooth) +
                                                  mesh_compiled_bytes(double(info.faces), smooth)
                                            : double(info.file_bytes) * kMeshBytesPerFileByte;
    const double before_compiled = info.counts_known ? mesh_compiled_bytes(double(info.faces), smooth) : 0.0;
    const std::string counts = info.counts_known ? " (" + std::to_string(info.vertices) + " vertices, " +
                                                       std::to_string(info.faces) + " faces)"
                                                 : " (" + format_bytes(double(info.file_bytes)) + ")";
    if (const std::string why = charge_memory(before, "mesh '" + name + "'" + counts, before_compiled); !why.empty())
        w.fail(file, why);
    TriangleMesh mesh;
    try {
        mesh = import_mesh(path.string());
    } catch (const MeshImportError& e) {
        w.fail(file, "cannot load mesh '" + name + "': " + e.what());
    } catch (const std::bad_alloc&) {
        w.fail(file, "out of memory while reading mesh '" + name + "'" + counts);
    }
    const double after_compiled = mesh_compiled_bytes(double(mesh.faces.size()), smooth);
    const double after = imported_mesh_bytes(double(mesh.vertices.size()), double(mesh.faces.size()), smooth) + after_compiled;
    if (after > before) {
        const std::string why = charge_memory(after - before,
                                              "mesh '" + name + "' (" + std::to_string(mesh.vertices.size()) + " vertices, " +
                                                  std::to_string(mesh.faces.size()) + " triangles)",
                                              std::max(0.0, after_compiled - before_compiled));
        if (!why.empty()) w.fail(file, why);
    }
    MeshDesc m;
    m.vertices.reserve(mesh.vertices.size());
    for (const Vec3<float>& v : mesh.vertices) m.vertices.push_back({v.x, v.y, v.z});
    std::vector<Vec3<float>>().swap(mesh.vertices);  // the float copy is not needed past here
    m.faces = std::move(mesh.faces);
    if (smooth) {
        if (mesh.normals.empty()) {
            m.normals = smooth_vertex_normals(m.vertices, m.faces);
        } else {
            m.normals.reserve(mesh.normals.size());
            for (const Vec3<float>& n : mesh.normals) m.normals.push_back({n.x, n.y, n.z});
        }
    }
    return m;
}

// " (W x D NOUN)" for messages.
std::string grid_of(long long a, long long b, const char* noun) {
    return " (" + std::to_string(a) + " x " + std::to_string(b) + " " + noun + ")";
}

inline constexpr int kMaxPatchCells = 1024;

}  // namespace

// The tessellated "bicubic_patch" (PatchBinding's parser, patch_format.cpp, reads the points and
// the method): "subdivisions": [nu, nv] | "tolerance": e, "smooth": bool (default true); a
// Bezier patch tessellated as tessellate.hpp describes; without either option the tolerance is
// 1e-3 of the control points' bounding-box diagonal. `list` is the points' node, for messages.
MeshDesc tessellated_patch(const Fields& f, const Node& list, const PatchPoints& p) {
    const Walker& w = f.walker();
    const auto sub = f.find("subdivisions");
    const auto tol = f.find("tolerance");
    if (sub && tol) w.fail(*tol, "give either \"subdivisions\" or \"tolerance\", not both");
    std::array<int, 2> grid{};
    if (sub) {
        const std::vector<Node> e = w.array(*sub);
        if (e.size() != 2) w.fail(*sub, "\"subdivisions\" needs [nu, nv], got " + std::to_string(e.size()) + " numbers");
        for (int k = 0; k < 2; ++k) grid[k] = static_cast<int>(w.integer(e[k], 1, kMaxPatchCells, "a subdivision count"));
    } else {
        double tolerance;
        if (tol) {
            tolerance = w.at_least(*tol, 0.0, false, "tolerance");
        } else {
            Vec3d lo = p[0], hi = p[0];
            for (const Vec3d& q : p) {
                lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
                hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
            }
            const Vec3d d = hi - lo;
            tolerance = 1e-3 * std::sqrt(dot(d, d));
            if (!(tolerance > 0)) w.fail(list, "the 16 control points are all the same point");
        }
        try {
            grid = bezier_patch_grid(p, tolerance, kMaxPatchCells);
        } catch (const std::invalid_argument& e) {
            w.fail(tol ? *tol : list, e.what());
        }
    }
    bool smooth = true;
    if (auto n = f.find("smooth")) smooth = w.boolean(*n);
    const std::string cells = grid_of(grid[0], grid[1], "cells");
    const double compiled = mesh_compiled_bytes(2.0 * grid[0] * grid[1], smooth);
    const std::string why = charge_memory(
        tessellated_mesh_bytes(double(grid[0] + 1) * (grid[1] + 1), 2.0 * grid[0] * grid[1], smooth) + compiled,
        "this patch" + cells, compiled);
    if (!why.empty()) w.fail(f.node(), why);
    TessellatedMesh t;
    try {
        t = bezier_patch_mesh(p, grid[0], grid[1], smooth);
    } catch (const std::bad_alloc&) {
        w.fail(f.node(), "out of memory while tessellating this patch" + cells);
    }
    if (t.faces.empty()) w.fail(list, "the patch has no area (its control points are collinear or coincide)");
    return mesh_of(std::move(t));
}

std::vector<ObjectType<MeshDesc>> MeshBinding::object_types() {
    return {
        {"triangles", {"vertices", "faces", "normals", "smooth"}, parse_triangles},
        {"mesh", {"file", "smooth"}, parse_mesh},
    };
}

}  // namespace lanecast::scene
