// SPDX-License-Identifier: Apache-2.0
// src/api/scene_data.hpp — what a lanecast::Scene holds behind its pimpl.
//
// Before commit: the scene::Description being built (the same structure the JSON loader
// fills, so both paths meet at validate + compile) and which public object each description
// object belongs to. After commit: the CompiledScene with its BVH, and per primitive kind two
// columns mapping a table row to (ObjectId, primitive within the object), which the queries
// use to name hits. Only the library's own sources include this header.
#pragma once

#include "lanecast/scene.hpp"
#include "src/internal_api.hpp"
#include "src/scene/compiled_scene.hpp"
#include "src/scene/description.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace lanecast {

struct SceneData {
    std::string name;
    scene::Description description;  // emptied by commit
    // Per description object: the public object it belongs to and the primitive number (within
    // that object) of its first primitive. add_spheres adds one description object per sphere,
    // all of one ObjectId; a JSON scene maps object i to ObjectId i.
    std::vector<ObjectId> object_of;
    std::vector<std::uint32_t> first_primitive_of;
    std::size_t objects = 0;

    bool committed = false;
    CompiledScene compiled;
    double build_seconds = 0;
    std::vector<std::string> disabled_effects;  // RenderSettings::disable_effects as given
    // row_object[k][r], row_primitive[k][r]: the public object and primitive of row r of kind k's
    // table (k = kind_id<Kind>).
    std::array<std::vector<ObjectId>, PrimitiveKinds::size> row_object;
    std::array<std::vector<std::uint32_t>, PrimitiveKinds::size> row_primitive;
    // The same names as flat columns, for the queries' per-lane lookup: row r of kind k is entry
    // name_offset[k + 1] + r of name_object / name_primitive; entry 0 (name_offset[0] = 0, the
    // miss kind kMissKind = -1 with row 0) is kNoObject in both, so a miss needs no branch.
    std::array<std::int32_t, PrimitiveKinds::size + 1> name_offset{};
    std::vector<ObjectId> name_object;
    std::vector<std::uint32_t> name_primitive;
    // A kind whose names are affine in the row (one object per row, or one object whose
    // primitives are consecutive rows: the usual layouts) is named by arithmetic, without
    // touching the columns above: object = object0 + row * object_step, primitive likewise.
    // Entry k + 1 is kind k's; entry 0, the miss, is affine with kNoObject and steps 0.
    struct RowNames {
        bool affine = false;
        std::uint32_t object0 = 0, object_step = 0, primitive0 = 0, primitive_step = 0;
    };
    std::array<RowNames, PrimitiveKinds::size + 1> row_names{};
};

// Fills row_object, row_primitive and the flat name columns from compiled.row_owner (commit calls it after compile).
void map_rows_to_objects(SceneData& data);

// A Scene whose description was filled elsewhere (the JSON loader): object i is ObjectId i.
LANECAST_INTERNAL_API Scene scene_from_description(scene::Description description);

}  // namespace lanecast
