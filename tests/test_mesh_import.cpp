// SPDX-License-Identifier: Apache-2.0
// tests/test_mesh_import.cpp — import_mesh(): counts, order and node transforms.
//
// The W4 glTF file must give docs/workloads.md's exact triangle list (counts and the first and last
// triangles to the bit). A small glTF written here checks the scene-graph walk: parent x child
// matrices, depth-first order, instanced meshes duplicated. The W3 PLY written by the generator
// must read back as the generator's own triangles. Missing and unreadable files throw.
#include "scenes/generators/workload_geometry.hpp"
#include "src/io/mesh_import.hpp"

#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

using namespace lanecast;

namespace {

bool same(const Vec3<float>& a, float x, float y, float z) { return a.x == x && a.y == y && a.z == z; }

std::string temp_path(const char* name) {
    return (std::filesystem::temp_directory_path() / name).string();
}

}  // namespace

TEST_CASE("import_mesh: W4 2CylinderEngine.glb gives docs/workloads.md's triangle list") {
    const std::string path = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    if (!std::filesystem::exists(path)) {
        MESSAGE("assimp-testmodels not installed: skipped");
        return;
    }
    const TriangleMesh m = import_mesh(path);
    REQUIRE(m.faces.size() == 121496);
    CHECK(m.vertices.size() == 84657);
    const auto& f0 = m.faces.front();
    CHECK(f0 == std::array<std::int32_t, 3>{0, 1, 2});
    CHECK(same(m.vertices[0], -65.0000153f, 57.5164604f, 21.8123379f));
    CHECK(same(m.vertices[1], -65.0000153f, 58.2404556f, 21.854496f));
    CHECK(same(m.vertices[2], -65.0000153f, 56.7922935f, 21.8510838f));
    const auto& fl = m.faces.back();
    CHECK(fl == std::array<std::int32_t, 3>{84557, 84548, 84550});
    CHECK(same(m.vertices[84557], -210.326996f, 31.8070526f, -8.22366333f));
    CHECK(same(m.vertices[84548], -210.969208f, 28.0278072f, -5.2252636f));
    CHECK(same(m.vertices[84550], -210.969208f, 29.7125072f, -8.99923038f));
}

TEST_CASE("import_mesh: glTF node matrices compose parent x child, depth first, instances duplicated") {
    // One triangle (0,0,0) (1,0,0) (0,1,0) in a base64 buffer: 3 float3 positions + 3 uint16 indices.
    // Nodes: 0 = translate (10, 0, 0) with children [1, 2]; 1 = scale 2 with the mesh;
    // 2 = translate (0, 5, 0) with the mesh; 3 = a second root, the mesh untransformed.
    const std::string gltf = R"({
      "asset": {"version": "2.0"},
      "scene": 0,
      "scenes": [{"nodes": [0, 3]}],
      "nodes": [
        {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 10,0,0,1], "children": [1, 2]},
        {"matrix": [2,0,0,0, 0,2,0,0, 0,0,2,0, 0,0,0,1], "mesh": 0},
        {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,5,0,1], "mesh": 0},
        {"mesh": 0}
      ],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
        {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}
      ],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
      "buffers": [{"byteLength": 42, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIA"}]
    })";
    const std::string path = temp_path("lanecast_test_nodes.gltf");
    std::ofstream(path) << gltf;
    const TriangleMesh m = import_mesh(path);
    std::filesystem::remove(path);
    REQUIRE(m.faces.size() == 3);
    REQUIRE(m.vertices.size() == 9);
    CHECK(m.faces[1] == std::array<std::int32_t, 3>{3, 4, 5});
    // Depth first: node 1 (translate x scale), node 2 (translate x translate), node 3 (identity).
    CHECK(same(m.vertices[0], 10, 0, 0));
    CHECK(same(m.vertices[1], 12, 0, 0));
    CHECK(same(m.vertices[2], 10, 2, 0));
    CHECK(same(m.vertices[3], 10, 5, 0));
    CHECK(same(m.vertices[4], 11, 5, 0));
    CHECK(same(m.vertices[5], 10, 6, 0));
    CHECK(same(m.vertices[6], 0, 0, 0));
    CHECK(same(m.vertices[8], 0, 1, 0));
}

TEST_CASE("import_mesh: OBJ polygons become fans, order kept") {
    const std::string path = temp_path("lanecast_test_quad.obj");
    std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 5 5 5\nf 1 2 3 4\nf 1 2 5\n";
    const TriangleMesh m = import_mesh(path);
    std::filesystem::remove(path);
    REQUIRE(m.faces.size() == 3);
    // The three triangles cover the quad (two) and then the triangle with the vertex (5, 5, 5).
    const auto& last = m.faces[2];
    bool has_far = false;
    for (int k = 0; k < 3; ++k) has_far = has_far || same(m.vertices[std::size_t(last[std::size_t(k)])], 5, 5, 5);
    CHECK(has_far);
}

TEST_CASE("import_mesh: the W3 PLY of the generator reads back as its triangles") {
    const workloads::IndexedMesh ico = workloads::w3_icosphere(3);
    const std::string path = temp_path("lanecast_test_ico.ply");
    {
        std::ofstream out(path, std::ios::binary);
        out << "ply\nformat binary_little_endian 1.0\nelement vertex " << ico.vertices.size()
            << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << ico.faces.size()
            << "\nproperty list uchar int vertex_indices\nend_header\n";
        for (const auto& v : ico.vertices) out.write(reinterpret_cast<const char*>(&v.x), 12);
        for (const auto& f : ico.faces) {
            out.put(3);
            out.write(reinterpret_cast<const char*>(f.data()), 12);
        }
    }
    const TriangleMesh m = import_mesh(path);
    std::filesystem::remove(path);
    REQUIRE(m.faces.size() == ico.faces.size());
    std::size_t mismatches = 0;
    for (std::size_t f = 0; f < m.faces.size(); ++f)
        for (std::size_t k = 0; k < 3; ++k) {
            const Vec3<float>& a = m.vertices[std::size_t(m.faces[f][k])];
            const Vec3<float>& b = ico.vertices[std::size_t(ico.faces[f][k])];
            mismatches += !(a.x == b.x && a.y == b.y && a.z == b.z);
        }
    CHECK(mismatches == 0);
}

TEST_CASE("import_mesh: missing and unreadable files throw MeshImportError") {
    CHECK_THROWS_AS(import_mesh("/nonexistent/lanecast/mesh.ply"), MeshImportError);
    const std::string path = temp_path("lanecast_test_garbage.ply");
    std::ofstream(path) << "this is not a mesh\n";
    CHECK_THROWS_AS(import_mesh(path), MeshImportError);
    std::filesystem::remove(path);
}

TEST_CASE("w3_icosphere: docs/workloads.md's counts and verification triangles") {
    const workloads::IndexedMesh m = workloads::w3_icosphere();
    REQUIRE(m.faces.size() == 1310720);
    CHECK(m.vertices.size() == 655362);
    CHECK(m.faces.front() == std::array<std::int32_t, 3>{0, 163842, 163844});
    CHECK(same(m.vertices[163842], -0.524967313f, 0.851958811f, 0.0041160793f));
    CHECK(m.faces.back() == std::array<std::int32_t, 3>{655360, 655361, 655359});
    CHECK(same(m.vertices[655361], -0.355527043f, 0.00258503295f, -0.934964538f));
    const auto c = workloads::w2_sphere_centers();
    CHECK(same(c[0], -7.67908669f, 0.940740108f, 14.8359356f));
    CHECK(same(c[65535], 30.7087669f, -6.92050457f, -0.674295425f));
}
