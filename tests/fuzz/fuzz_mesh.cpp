// SPDX-License-Identifier: Apache-2.0
// tests/fuzz/fuzz_mesh.cpp — libFuzzer harness: bytes -> a mesh file -> lanecast::import_mesh.
//
// The first byte picks the extension (assimp chooses its importer by it), the rest is the file.
// MeshImportError is the documented outcome for a bad file; a crash, a sanitizer report, any
// other exception or a face index outside the vertex array is a finding.
#include "src/io/mesh_import.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

#include <exception>

namespace {
const char* const kExtensions[] = {"ply", "obj", "stl", "off", "glb", "gltf"};
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const char* extension = kExtensions[data[0] % std::size(kExtensions)];
    const std::string path = lanecast::fuzz::write_input(data + 1, size - 1, extension);
    try {
        const lanecast::TriangleMesh mesh = lanecast::import_mesh(path);
        for (const auto& face : mesh.faces)
            for (const std::int32_t index : face)
                if (index < 0 || static_cast<std::size_t>(index) >= mesh.vertices.size())
                    lanecast::fuzz::unexpected_exception("fuzz_mesh", "face index outside the vertices");
        if (!mesh.normals.empty() && mesh.normals.size() != mesh.vertices.size())
            lanecast::fuzz::unexpected_exception("fuzz_mesh", "normals and vertices differ in count");
    } catch (const lanecast::MeshImportError&) {
    } catch (const std::exception& e) {
        lanecast::fuzz::unexpected_exception("fuzz_mesh", e.what());
    }
    return 0;
}
