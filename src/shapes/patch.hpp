// SPDX-License-Identifier: Apache-2.0
// src/shapes/patch.hpp — the "bicubic_patch" shape (POV-Ray's bicubic_patch): description,
// parser, checks, compile step.
//
// A bicubic Bezier patch in object space, intersected directly (rows of PatchKind,
// src/geometry/patch.hpp) or, as an accuracy knob, tessellated into triangles
// (src/geometry/tessellate.hpp) and compiled as a mesh (MeshBinding's steps).
// The binding contract: src/shapes/binding.hpp; the parser: patch_format.cpp; checks and compile
// step: patch.cpp.
#pragma once

#include "src/shapes/binding.hpp"
#include "src/shapes/mesh.hpp"
#include "src/geometry/patch.hpp"  // a kind that is not pinned registers through its binding

#include <string>
#include <string_view>
#include <vector>

namespace lanecast::scene {

// points[4 j + i] = P[i][j] (four rows of four along u), object space. direct: rows of
// PatchKind; otherwise `mesh` holds the tessellation (the parser or Scene::add makes it).
struct PatchDesc {
    PatchControlPoints points{};
    bool direct = true;
    MeshDesc mesh;
};

struct PatchBinding {
    using Description = PatchDesc;
    using Primitives = KindList<TriangleKind, PatchKind>;
    static constexpr std::string_view format_name = "bicubic_patch";
    static std::vector<ObjectType<PatchDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const PatchDesc& shape);
    static void reserve(const ObjectDesc& o, const PatchDesc& shape, RowSink& sink);
    static void compile(const ObjectDesc& o, const PatchDesc& shape, RowSink& sink);
    static void estimate(const PatchDesc& shape, PrimitiveEstimate& e);
};

// The tessellated patch's mesh from its "subdivisions", "tolerance" and "smooth" (JSON
// component, mesh_format.cpp); `points` is the node of its control points, for messages.
MeshDesc tessellated_patch(const Fields& f, const Node& points, const PatchControlPoints& p);

}  // namespace lanecast::scene
