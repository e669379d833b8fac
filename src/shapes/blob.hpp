// SPDX-License-Identifier: Apache-2.0
// src/shapes/blob.hpp — the "blob" shape: description, parser, checks, compile step.
//
// A blob in object space: its cells (split_blob), rows of BlobKind.
// The binding contract: src/shapes/binding.hpp; the parser: blob_format.cpp; checks and compile
// step: blob.cpp.
#pragma once

#include "src/shapes/binding.hpp"
#include "src/geometry/blob.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace lanecast::scene {

// A blob (src/geometry/blob.hpp): threshold > 0, its field, and 1..kMaxBlobComponents spheres
// or cylinders (radius > 0, strength != 0, at least one strength > 0), in object space.
struct BlobDesc {
    double threshold = 0.5;
    BlobFieldKind field = BlobFieldKind::polynomial;
    std::vector<BlobComponent> components;
};

struct BlobBinding {
    using Description = BlobDesc;
    using Primitives = KindList<BlobKind>;
    static constexpr std::string_view format_name = "blob";
    static std::vector<ObjectType<BlobDesc>> object_types();
    static void check(const Checker& c, const std::string& path, const BlobDesc& shape);
    static void compile(const ObjectDesc& o, const BlobDesc& shape, RowSink& sink);
    // Its cells' rows and the components they list (each in a few cells), counted as primitives.
    static void estimate(const BlobDesc& shape, PrimitiveEstimate& e);
};

}  // namespace lanecast::scene
