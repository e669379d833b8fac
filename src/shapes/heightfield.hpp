// SPDX-License-Identifier: Apache-2.0
// src/shapes/heightfield.hpp — the "height_field" shape (POV-Ray's height_field): description,
// parser, checks, compile step.
//
// A grid of heights over the unit square, walked on its own grid (rows of HeightFieldKind,
// src/geometry/heightfield.hpp: the 16-bit samples and their min-max hierarchy, shared with the
// description, never copied) or, as a knob, tessellated into two triangles per cell
// (src/geometry/tessellate.hpp) and compiled as a mesh (MeshBinding's steps).
// The binding contract: src/shapes/binding.hpp; the parser: heightfield_format.cpp; checks and
// compile step: heightfield.cpp.
#pragma once

#include "src/geometry/heightfield.hpp"
#include "src/shapes/binding.hpp"
#include "src/shapes/mesh.hpp"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace lanecast::scene {

// grid: rows of HeightFieldKind from `grid` (the parser or Scene::add makes it); otherwise
// `mesh` holds the tessellation.
struct HeightFieldDesc {
    std::shared_ptr<const HeightGrid> grid;
    MeshDesc mesh;
};

struct HeightFieldBinding {
    using Description = HeightFieldDesc;
    using Primitives = KindList<TriangleKind, HeightFieldKind>;
    static constexpr std::string_view format_name = "height_field";
    static std::vector<ObjectType<HeightFieldDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const HeightFieldDesc& shape);
    static void reserve(const ObjectDesc& o, const HeightFieldDesc& shape, RowSink& sink);
    static void compile(const ObjectDesc& o, const HeightFieldDesc& shape, RowSink& sink);
    static void estimate(const HeightFieldDesc& shape, PrimitiveEstimate& e);
};

// The largest side of a tessellated height field ("method": "mesh"); a grid takes up to
// kMaxHeightGridSide (src/geometry/heightfield.hpp).
inline constexpr int kMaxMeshHeightFieldSide = 2048;

}  // namespace lanecast::scene
