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
#include "src/io/image_input.hpp"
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

MeshDesc mesh_of(TessellatedMesh&& t) {
    MeshDesc m;
    m.vertices = std::move(t.vertices);
    m.faces = std::move(t.faces);
    m.normals = std::move(t.normals);
    return m;
}

// {"type": "height_field", "image": FILE | "heights": [[row], ...], "smooth": bool,
//  "water_level": h}: the unit-box height field of tessellate.hpp. Image row 0 is the top of the
// picture and lies at z = 1 (POV-Ray: the picture's lower left corner at the origin); inline
// rows run from z = 0 upward.
inline constexpr int kMaxHeightFieldSide = 2048;
// " (W x D NOUN)" for messages.
std::string grid_of(long long a, long long b, const char* noun) {
    return " (" + std::to_string(a) + " x " + std::to_string(b) + " " + noun + ")";
}
// Memory of a W x D height field's mesh (two triangles per cell; budget.cpp), and its share of
// the compiled tables and BVH.
double height_field_bytes(int width, int depth, bool smooth) {
    return tessellated_mesh_bytes(double(width) * depth, 2.0 * (width - 1) * (depth - 1), smooth);
}
double height_field_compiled_bytes(int width, int depth, bool smooth) {
    return mesh_compiled_bytes(2.0 * (width - 1) * (depth - 1), smooth);
}
MeshDesc parse_height_field(const Fields& f) {
    const Walker& w = f.walker();
    const bool smooth = smooth_option(f);
    const auto image = f.find("image");
    const auto rows = f.find("heights");
    if (image && rows) w.fail(*rows, "give either \"image\" or \"heights\", not both");
    if (!image && !rows) w.fail(f.node(), "a height_field needs \"image\" (a file) or \"heights\" (rows of numbers)");
    std::vector<double> heights;
    int width = 0, depth = 0;
    if (image) {
        const std::string name = w.string(*image);
        if (name.empty()) w.fail(*image, "the image file name is empty");
        std::filesystem::path path(name);
        if (path.is_relative()) path = std::filesystem::path(w.source_name()).parent_path() / path;
        HeightImage img;
        try {
            const ImageSize size = read_image_size(path.string());
            if (size.width <= kMaxHeightFieldSide && size.height <= kMaxHeightFieldSide) {
                const double cells = double(size.width) * double(size.height);
                const double compiled = height_field_compiled_bytes(size.width, size.height, smooth);
                const std::string why = charge_memory(
                    height_image_bytes(cells, size.channels) + height_field_bytes(size.width, size.height, smooth) + compiled,
                    "this height field" + grid_of(size.width, size.height, "heights"), compiled);
                if (!why.empty()) w.fail(f.node(), why);
            }
            img = read_height_image(path.string(), kMaxHeightFieldSide);
        } catch (const ImageInputError& e) {
            w.fail(*image, "cannot load height map '" + name + "': " + e.what());
        } catch (const std::bad_alloc&) {
            w.fail(f.node(), "out of memory while reading height map '" + name + "'");
        }
        width = img.width, depth = img.height;
        if (width < 2 || depth < 2)
            w.fail(*image, "a height map needs at least 2 x 2 pixels, got " + std::to_string(width) + " x " + std::to_string(depth));
        // Bottom picture row first (z grows up the picture): the rows reversed in place.
        heights = std::move(img.values);
        for (int j = 0; j < depth / 2; ++j)
            std::swap_ranges(heights.begin() + static_cast<std::ptrdiff_t>(j) * width,
                             heights.begin() + static_cast<std::ptrdiff_t>(j + 1) * width,
                             heights.begin() + static_cast<std::ptrdiff_t>(depth - 1 - j) * width);
        for (std::size_t k = 0; k < heights.size(); ++k)
            if (!std::isfinite(heights[k]))
                w.fail(*image, "height map '" + name + "' has a pixel that is not finite (NaN or Inf)");
    } else {
        const std::vector<Node> r = w.array(*rows);
        if (r.size() < 2) w.fail(*rows, "\"heights\" needs at least 2 rows, got " + std::to_string(r.size()));
        if (r.size() > std::size_t{kMaxHeightFieldSide})
            w.fail(*rows, "\"heights\" may have at most " + std::to_string(kMaxHeightFieldSide) + " rows");
        depth = static_cast<int>(r.size());
        for (const Node& row : r) {
            const std::vector<Node> e = w.array(row);
            if (width == 0) {
                if (e.size() < 2) w.fail(row, "a row of \"heights\" needs at least 2 numbers, got " + std::to_string(e.size()));
                if (e.size() > std::size_t{kMaxHeightFieldSide})
                    w.fail(row, "a row of \"heights\" may have at most " + std::to_string(kMaxHeightFieldSide) + " numbers");
                width = static_cast<int>(e.size());
            } else if (e.size() != static_cast<std::size_t>(width)) {
                w.fail(row, "every row of \"heights\" needs " + std::to_string(width) + " numbers (as the first), got " +
                                std::to_string(e.size()));
            }
            for (const Node& h : e) heights.push_back(w.number(h));
        }
    }
    double water_level = -std::numeric_limits<double>::infinity();
    if (auto n = f.find("water_level")) water_level = w.number(*n);
    if (!image) {  // an image's grid was charged before it was read
        const double compiled = height_field_compiled_bytes(width, depth, smooth);
        const std::string why = charge_memory(height_field_bytes(width, depth, smooth) + compiled,
                                              "this height field" + grid_of(width, depth, "heights"), compiled);
        if (!why.empty()) w.fail(f.node(), why);
    }
    TessellatedMesh t;
    try {
        t = height_field_mesh(heights, width, depth, water_level, smooth);
    } catch (const std::bad_alloc&) {
        w.fail(f.node(), "out of memory while tessellating this height field" + grid_of(width, depth, "heights"));
    }
    if (t.faces.empty()) w.fail(f.find("water_level").value_or(f.node()), "the whole height field lies below water_level");
    return mesh_of(std::move(t));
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
        {"height_field", {"image", "heights", "smooth", "water_level"}, parse_height_field},
    };
}

}  // namespace lanecast::scene
