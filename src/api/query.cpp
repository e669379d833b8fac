// SPDX-License-Identifier: Apache-2.0
// src/api/query.cpp — the public ray-stream queries (lanecast/query.hpp) over the internal tracers.
//
// The caller's columns are traced in place: src/render/trace_stream.hpp's loops (those of
// trace_closest / trace_occluded) run on a source that loads packets straight from the caller's
// rays and a sink that writes each packet's results straight into the caller's hit columns, so
// consecutive rays stay consecutive (the tracers' 8x8 tiles see the caller's coherence) and no
// ray or hit is copied through an intermediate stream. What must stay true:
//  * a packet holds the caller's rays unchanged, and the rays the contract calls inactive (a NaN
//    or infinite origin or direction component, a zero direction, a NaN bound, t_min > t_max),
//    as well as the lanes past the last ray, hold the RaySoA's empty segment, which no kernel can
//    hit: exactly the packet trace_closest would load from a RaySoA filled with the same rays,
//    so hits are the internal tracer's, bit for bit;
//  * only lanes of real rays are written; hits are named per packet through SceneData's flat
//    name columns, and normals come from src/api/hit_normals.hpp (for triangles the geometric
//    normal, never the shading one);
//  * nothing allocates and nothing throws: the working state is a few packets on the stack.
// map_rows_to_objects (src/api/scene_data.hpp) lives here too: it builds the naming columns.
#include "lanecast/query.hpp"

#include "src/api/query_kernels.hpp"
#include "src/api/query_streams.hpp"
#include "src/api/scene_data.hpp"
#include "src/platform/cpu.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace lanecast {

// Queries trace the caller's columns in place and need no working memory of their own; the
// scratch object stays in the API so that a future query needing memory can keep its promise
// (no allocation once a scratch has served a call).
struct QueryScratchData {};

QueryScratch::QueryScratch() : data_(std::make_unique<QueryScratchData>()) {}
QueryScratch::~QueryScratch() = default;
QueryScratch::QueryScratch(QueryScratch&&) noexcept = default;
QueryScratch& QueryScratch::operator=(QueryScratch&&) noexcept = default;

bool simd_supported() noexcept {
    static const bool supported = platform::cpu_supported();
    return supported;
}

const char* simd_isa() noexcept {
    if (!simd_supported()) return "none";
    return platform::isa_name(platform::active_isa());
}

Status select_simd_isa(const char* name) noexcept {
    if (!name) return Status::invalid_argument;
    switch (platform::select_isa(name)) {
        case platform::IsaChoice::ok: return Status::ok;
        case platform::IsaChoice::unknown: return Status::invalid_argument;
        case platform::IsaChoice::unsupported: return Status::cpu_unsupported;
    }
    return Status::invalid_argument;
}

const QueryKernels& query_kernels_for(platform::Isa isa) noexcept {
#if defined(LANECAST_AVX512_TARGET)
    if (isa == platform::Isa::avx512) return avx512::query_kernels();
#endif
    (void)isa;
    return avx2::query_kernels();
}

void map_rows_to_objects(SceneData& data) {
    for_each_kind(data.compiled.tables, [&](auto kind, const auto& table) {
        constexpr std::size_t k = kind_id<decltype(kind)>;
        const std::vector<std::uint32_t>& owner = data.compiled.row_owner[k];
        std::vector<ObjectId>& object = data.row_object[k];
        std::vector<std::uint32_t>& primitive = data.row_primitive[k];
        // One entry per table row, so a hit's row always indexes in range; a row compile left
        // without an owner (none should be) names no object.
        object.assign(table.count, kNoObject);
        primitive.assign(table.count, 0);
        // The rows one description object makes are consecutive in its kind's table (compile
        // fills each kind in object order), so a primitive's number within its description
        // object is its row less the first row of that run.
        const std::size_t rows = std::min(owner.size(), table.count);
        std::size_t run_start = 0;
        for (std::size_t r = 0; r < rows; ++r) {
            const std::uint32_t desc = owner[r];
            if (r == 0 || owner[r - 1] != desc) run_start = r;
            const auto offset = static_cast<std::uint32_t>(r - run_start);
            // A description object without a public mapping (object_of shorter) names itself:
            // object i is ObjectId i, as in a JSON scene.
            object[r] = desc < data.object_of.size() ? data.object_of[desc] : static_cast<ObjectId>(desc);
            primitive[r] = (desc < data.first_primitive_of.size() ? data.first_primitive_of[desc] : 0u) + offset;
        }
    });
    // The flat columns: entry 0 names a miss, then each kind's rows in kind order.
    std::size_t total = 1;
    for (std::size_t k = 0; k < PrimitiveKinds::size; ++k) {
        data.name_offset[k + 1] = static_cast<std::int32_t>(total);
        total += data.row_object[k].size();
    }
    data.name_offset[0] = 0;
    data.name_object.assign(1, kNoObject);
    data.name_primitive.assign(1, kNoObject);
    data.name_object.reserve(total);
    data.name_primitive.reserve(total);
    for (std::size_t k = 0; k < PrimitiveKinds::size; ++k) {
        data.name_object.insert(data.name_object.end(), data.row_object[k].begin(), data.row_object[k].end());
        data.name_primitive.insert(data.name_primitive.end(), data.row_primitive[k].begin(), data.row_primitive[k].end());
    }
    data.row_names[0] = {true, kNoObject, 0, kNoObject, 0};
    for (std::size_t k = 0; k < PrimitiveKinds::size; ++k) {
        const std::vector<ObjectId>& object = data.row_object[k];
        const std::vector<std::uint32_t>& primitive = data.row_primitive[k];
        SceneData::RowNames& names = data.row_names[k + 1];
        names = {};
        if (object.empty()) continue;
        // Unsigned arithmetic wraps, so the steps and the check are exact for any values.
        names.object0 = object[0], names.primitive0 = primitive[0];
        names.object_step = object.size() > 1 ? object[1] - object[0] : 0u;
        names.primitive_step = primitive.size() > 1 ? primitive[1] - primitive[0] : 0u;
        names.affine = true;
        for (std::size_t r = 0; r < object.size() && names.affine; ++r) {
            const auto row = static_cast<std::uint32_t>(r);
            names.affine = object[r] == names.object0 + row * names.object_step &&
                           primitive[r] == names.primitive0 + row * names.primitive_step;
        }
    }
}

namespace {

// The checks both queries share. Status::ok or why not.
Status prepare(const Scene& scene, const RayView& rays, bool out_ok, const QueryOptions& options) noexcept {
    if (rays.stride == 0 || !out_ok) return Status::invalid_argument;
    if (rays.count > 0 && (!rays.org_x || !rays.org_y || !rays.org_z || !rays.dir_x || !rays.dir_y || !rays.dir_z))
        return Status::invalid_argument;
    if (options.backend != Backend::simd && options.backend != Backend::scalar) return Status::invalid_argument;
    if (!scene.data().committed) return Status::not_committed;
    // Both backends: the scalar instantiation is compiled for the same instruction set.
    if (!simd_supported()) return Status::cpu_unsupported;
    return Status::ok;
}

}  // namespace

Status intersect(const Scene& scene, const RayView& rays, const HitView& hits, const QueryOptions& options) noexcept {
    const Status st = prepare(scene, rays, hits.stride != 0, options);
    if (st != Status::ok || rays.count == 0) return st;
    if (const QueryKernels* simd = options.backend == Backend::simd ? simd_query_kernels() : nullptr)
        simd->intersect(scene.data(), rays, hits);
    else
        query_streams::intersect_stream<float>(scene.data(), rays, hits);
    return Status::ok;
}

Status occluded(const Scene& scene, const RayView& rays, const OcclusionView& out, const QueryOptions& options) noexcept {
    const Status st = prepare(scene, rays, out.stride != 0 && (out.flags || rays.count == 0), options);
    if (st != Status::ok || rays.count == 0) return st;
    if (const QueryKernels* simd = options.backend == Backend::simd ? simd_query_kernels() : nullptr)
        simd->occluded(scene.data(), rays, out);
    else
        query_streams::occluded_stream<float>(scene.data(), rays, out);
    return Status::ok;
}

}  // namespace lanecast
