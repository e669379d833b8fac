// SPDX-License-Identifier: Apache-2.0
// src/io/mesh_import.cpp — assimp scene graph -> one world-space triangle list (see the header).
#include "src/io/mesh_import.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

namespace lanecast {
namespace {

// Row-major 3x4 affine matrix in double (assimp's aiMatrix4x4 is row-major: a1..a4 is row 0).
using Matrix = std::array<std::array<double, 4>, 3>;

Matrix identity() {
    return {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};
}

Matrix to_matrix(const aiMatrix4x4& m) {
    return {{{m.a1, m.a2, m.a3, m.a4}, {m.b1, m.b2, m.b3, m.b4}, {m.c1, m.c2, m.c3, m.c4}}};
}

// a x b for affine matrices (bottom row 0 0 0 1), sums left to right.
Matrix multiply(const Matrix& a, const Matrix& b) {
    Matrix r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
            if (j == 3) s += a[i][3];
            r[i][j] = s;
        }
    return r;
}

Vec3<float> transform(const Matrix& m, const aiVector3D& p) {
    const double x = p.x, y = p.y, z = p.z;
    return {static_cast<float>(m[0][0] * x + m[0][1] * y + m[0][2] * z + m[0][3]),
            static_cast<float>(m[1][0] * x + m[1][1] * y + m[1][2] * z + m[1][3]),
            static_cast<float>(m[2][0] * x + m[2][1] * y + m[2][2] * z + m[2][3])};
}

// (M^-1)^T n up to a positive factor: the cofactor matrix of M's linear part times n, negated
// when det M < 0 (cof(M) = det(M) (M^-1)^T), normalised; a zero normal stays zero.
Vec3<float> transform_normal(const Matrix& m, const aiVector3D& n) {
    const auto c = [&](int r0, int r1, int c0, int c1) { return m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]; };
    const double cof[3][3] = {{c(1, 2, 1, 2), -c(1, 2, 0, 2), c(1, 2, 0, 1)},
                              {-c(0, 2, 1, 2), c(0, 2, 0, 2), -c(0, 2, 0, 1)},
                              {c(0, 1, 1, 2), -c(0, 1, 0, 2), c(0, 1, 0, 1)}};
    const double det = m[0][0] * cof[0][0] + m[0][1] * cof[0][1] + m[0][2] * cof[0][2];
    const double sign = det < 0 ? -1 : 1;
    const double x = sign * (cof[0][0] * n.x + cof[0][1] * n.y + cof[0][2] * n.z);
    const double y = sign * (cof[1][0] * n.x + cof[1][1] * n.y + cof[1][2] * n.z);
    const double z = sign * (cof[2][0] * n.x + cof[2][1] * n.y + cof[2][2] * n.z);
    const double len = std::sqrt(x * x + y * y + z * z);
    if (!(len > 0) || !std::isfinite(len)) return {0, 0, 0};
    return {static_cast<float>(x / len), static_cast<float>(y / len), static_cast<float>(z / len)};
}

void append_node(const aiScene& scene, const aiNode& node, const Matrix& parent, TriangleMesh& out, bool& all_normals) {
    const Matrix world = multiply(parent, to_matrix(node.mTransformation));
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
        const auto base = static_cast<std::int32_t>(out.vertices.size());
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) out.vertices.push_back(transform(world, mesh.mVertices[v]));
        all_normals = all_normals && mesh.HasNormals();
        if (all_normals)
            for (unsigned v = 0; v < mesh.mNumVertices; ++v) out.normals.push_back(transform_normal(world, mesh.mNormals[v]));
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) {
                ++out.skipped_faces;
                continue;
            }
            // Indices are per mesh: each must name one of this mesh's vertices.
            for (unsigned c = 0; c < 3; ++c)
                if (face.mIndices[c] >= mesh.mNumVertices)
                    throw MeshImportError("face " + std::to_string(out.faces.size()) + " has vertex index " +
                                          std::to_string(face.mIndices[c]) + ", but its mesh has " +
                                          std::to_string(mesh.mNumVertices) + " vertices");
            out.faces.push_back({base + static_cast<std::int32_t>(face.mIndices[0]),
                                 base + static_cast<std::int32_t>(face.mIndices[1]),
                                 base + static_cast<std::int32_t>(face.mIndices[2])});
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) append_node(scene, *node.mChildren[c], world, out, all_normals);
}

// Bytes of one PLY scalar type, 0 for an unknown name.
std::uint64_t ply_type_size(std::string_view type) {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" || type == "float32")
        return 4;
    if (type == "double" || type == "float64") return 8;
    return 0;
}

// The header of a PLY file (`ply`, `format ...`, `element NAME COUNT`, `property ...`, ...,
// `end_header`): checks the declared elements against the bytes after the header. Every
// element row needs, in binary, the sizes of its scalar properties plus each list's count
// (lists may be empty), and in ASCII at least 2 bytes (a digit and a separator) per scalar and
// per list count. A header that is malformed (a line that is not format, element, property,
// comment or obj_info, a property of an unknown type, no end_header within 1 MiB) is refused
// here too: assimp's PLY parser can loop without end on such a header.
void check_ply_header(const std::string& path, std::uint64_t file_bytes, MeshFileInfo& info) {
    std::ifstream in(path, std::ios::binary);
    std::string line;
    if (!std::getline(in, line) || (line != "ply" && line != "ply\r")) return;
    bool binary = false, format_seen = false;
    struct Element {
        std::string name;
        std::uint64_t count = 0, row_bytes = 0;
    };
    std::vector<Element> elements;
    std::uint64_t header_bytes = line.size() + 1;
    int line_number = 1;
    const auto malformed = [&](const std::string& why) {
        throw MeshImportError("malformed PLY header, line " + std::to_string(line_number) + ": " + why);
    };
    while (std::getline(in, line)) {
        ++line_number;
        header_bytes += line.size() + 1;
        if (header_bytes > (1u << 20)) malformed("no end_header within 1 MiB");
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (keyword == "end_header") {
            if (!format_seen) malformed("end_header before any format line");
            const std::uint64_t data = file_bytes - std::min(file_bytes, header_bytes);
            double needed = 0;
            for (const Element& e : elements) needed += double(e.count) * double(e.row_bytes);
            if (needed > double(data)) {
                std::string what;
                for (const Element& e : elements)
                    what += (what.empty() ? "element '" : ", '") + e.name + "' with " + std::to_string(e.count) + " rows";
                throw MeshImportError("the PLY header declares " + what + ", which need at least " +
                                      std::to_string(static_cast<unsigned long long>(needed)) +
                                      " bytes of data, but the file has " + std::to_string(data) +
                                      " bytes after its header (a truncated or corrupt file)");
            }
            for (const Element& e : elements) {
                if (e.name == "vertex") info.vertices = e.count;
                if (e.name == "face") info.faces = e.count;
            }
            info.counts_known = true;
            return;
        }
        if (keyword == "format") {
            std::string kind;
            words >> kind;
            format_seen = true;
            binary = kind != "ascii";
        } else if (keyword == "element") {
            Element e;
            words >> e.name >> e.count;
            if (!words) malformed("an element needs a name and a count");
            elements.push_back(e);
        } else if (keyword == "property" && !elements.empty()) {
            std::string type;
            words >> type;
            if (type == "list") {
                std::string count_type;
                words >> count_type;
                std::string item_type;
                words >> item_type;
                const std::uint64_t size = ply_type_size(count_type);
                if (size == 0 || ply_type_size(item_type) == 0) malformed("a list property of unknown type");
                elements.back().row_bytes += binary ? size : 2;
            } else {
                const std::uint64_t size = ply_type_size(type);
                if (size == 0) malformed("a property of unknown type '" + type + "'");
                elements.back().row_bytes += binary ? size : 2;
            }
        } else if (keyword == "property") {
            malformed("a property before any element");
        } else if (!keyword.empty() && keyword != "comment" && keyword != "obj_info") {
            malformed("unknown keyword '" + keyword.substr(0, 32) + "'");
        }
    }
    malformed("the file ends before end_header");
}

// The header of an OFF file (`OFF` or a variant such as `COFF`/`NOFF`, comments, then
// `VERTICES FACES EDGES`): assimp reserves for the declared counts before reading them, so they
// are checked against the bytes that follow. Every vertex line needs at least 6 bytes (three
// numbers and their separators) and every face line at least 2. Anything unexpected is left for
// assimp to judge.
void check_off_header(const std::string& path, std::uint64_t file_bytes, MeshFileInfo& info) {
    std::ifstream in(path, std::ios::binary);
    std::string keyword;
    if (!(in >> keyword) || keyword.size() < 3 || keyword.size() > 8 || !keyword.ends_with("OFF")) return;
    const auto skip_comments = [&] {
        for (;;) {
            in >> std::ws;
            if (in.peek() != '#') return;
            std::string comment;
            std::getline(in, comment);
        }
    };
    skip_comments();
    std::uint64_t vertices = 0, faces = 0;
    if (!(in >> vertices)) return;
    skip_comments();
    if (!(in >> faces)) return;
    const auto at = in.tellg();
    if (at < 0) return;
    const std::uint64_t data = file_bytes - std::min<std::uint64_t>(file_bytes, static_cast<std::uint64_t>(at));
    const double needed = 6.0 * double(vertices) + 2.0 * double(faces);
    if (needed > double(data))
        throw MeshImportError("the OFF header declares " + std::to_string(vertices) + " vertices and " +
                              std::to_string(faces) + " faces, which need at least " +
                              std::to_string(static_cast<unsigned long long>(needed)) + " bytes, but the file has " +
                              std::to_string(data) + " bytes after its header (a truncated or corrupt file)");
    info.vertices = vertices;
    info.faces = faces;
    info.counts_known = true;
}

}  // namespace

MeshFileInfo inspect_mesh_file(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw MeshImportError("no such mesh file");
    MeshFileInfo info;
    info.file_bytes = std::filesystem::file_size(path, ec);
    if (ec) throw MeshImportError("cannot read mesh: " + ec.message());
    check_ply_header(path, info.file_bytes, info);
    if (!info.counts_known) check_off_header(path, info.file_bytes, info);
    return info;
}

TriangleMesh import_mesh(const std::string& path) {
    inspect_mesh_file(path);  // the declared counts are checked before assimp allocates for them
    Assimp::Importer importer;
    // Only polygons are split into triangles (fans, in order); triangles pass unchanged, nothing is
    // welded, sorted or removed, so primitive ids follow the file.
    // Validation checks that every face index is below its mesh's vertex count (among much
    // else) before triangulation reads them: a truncated file is an error, not a crash.
    const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate);
    if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
        throw MeshImportError(std::string("cannot read mesh: ") + importer.GetErrorString());
    }
    TriangleMesh mesh;
    bool all_normals = true;
    append_node(*scene, *scene->mRootNode, identity(), mesh, all_normals);
    if (mesh.faces.empty()) throw MeshImportError("the mesh file holds no triangles");
    if (!all_normals || mesh.normals.size() != mesh.vertices.size()) mesh.normals.clear();
    return mesh;
}

}  // namespace lanecast
