// SPDX-License-Identifier: Apache-2.0
// src/api/query.cpp — the public ray-stream queries (lanecast/query.hpp) over the internal tracers.
//
// The caller's rays are copied, kChunkRays at a time, into the scratch's RaySoA (consecutive rays
// stay consecutive, so the tracers' 8x8 tiles see the caller's coherence), traced with
// trace_closest<V> / trace_occluded<V> (src/render/trace.hpp) and written back to the caller's
// columns: hits are named through SceneData::row_object / row_primitive, and normals come from
// src/api/hit_normals.hpp (for triangles the geometric normal, never the shading one). What must
// stay true:
//  * a chunk's hits are the internal tracer's hits on the same rays, bit for bit: the chunk
//    holds the rays unchanged; rays the contract calls inactive (a NaN or infinite origin or
//    direction component, a zero direction, a NaN bound, t_min > t_max) are stored as the
//    RaySoA's empty segment, which no kernel can hit;
//  * no allocation once a scratch has been warmed: columns are resized within the capacity
//    reserved for kChunkRays, and padding lanes are rewritten as empty segments each chunk;
//  * no exception leaves a query: the only allocation (warming) is caught as out_of_memory.
// map_rows_to_objects (src/api/scene_data.hpp) lives here too: it builds the naming columns.
#include "lanecast/query.hpp"

#include "src/api/hit_normals.hpp"
#include "src/api/scene_data.hpp"
#include "src/render/trace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <vector>

namespace lanecast {

namespace {

// Rays per chunk: a multiple of the tracers' tile (8 packets of 8 lanes), large enough that the
// per-chunk work (padding, dispatch) is small against tracing, small enough to stay in L1/L2.
constexpr std::size_t kChunkRays = 256;

}  // namespace

struct QueryScratchData {
    RaySoA rays;
    HitSoA hits;
    AlignedVector<std::int32_t> occluded;
    bool warm = false;

    // Reserves every column for a full chunk (the only allocation; throws std::bad_alloc).
    void warm_up() {
        if (warm) return;
        const std::size_t p = padded_size(kChunkRays);
        for (auto* c : {&rays.org_x, &rays.org_y, &rays.org_z, &rays.dir_x, &rays.dir_y, &rays.dir_z, &rays.t_min,
                        &rays.t_max, &hits.t, &hits.u, &hits.v})
            c->reserve(p);
        hits.prim.reserve(p);
        hits.kind.reserve(p);
        occluded.reserve(p);
        warm = true;
    }
};

QueryScratch::QueryScratch() : data_(std::make_unique<QueryScratchData>()) {}
QueryScratch::~QueryScratch() = default;
QueryScratch::QueryScratch(QueryScratch&&) noexcept = default;
QueryScratch& QueryScratch::operator=(QueryScratch&&) noexcept = default;

bool simd_supported() noexcept {
    static const bool supported = simd::cpu_supported();
    return supported;
}

const char* simd_isa() noexcept {
    if (!simd_supported()) return "none";
#if LANECAST_HAS_LANES16
    return "avx512";
#else
    return "avx2";
#endif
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
}

namespace {

bool finite3(float x, float y, float z) noexcept { return std::isfinite(x) && std::isfinite(y) && std::isfinite(z); }

// The ray SoA's empty segment (soa/rays.hpp's lane invariant for padding and inactive rays).
void store_inactive(RaySoA& r, std::size_t i) noexcept { r.set(i, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, 1.0f, 0.0f); }

template <class T>
void resize_column(AlignedVector<T>& c, std::size_t n) noexcept {
    c.resize(n);  // within the capacity warm_up reserved: never allocates, never throws
}

// Copies the caller's rays [first, first + n) into the chunk; padding lanes become empty
// segments.
void fill_chunk(const RayView& v, std::size_t first, std::size_t n, RaySoA& r) noexcept {
    const std::size_t p = padded_size(n);
    for (auto* c : {&r.org_x, &r.org_y, &r.org_z, &r.dir_x, &r.dir_y, &r.dir_z, &r.t_min, &r.t_max}) resize_column(*c, p);
    r.count = n;
    const std::size_t s = v.stride;
    constexpr float kInfinity = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t at = (first + i) * s;
        const float ox = v.org_x[at], oy = v.org_y[at], oz = v.org_z[at];
        const float dx = v.dir_x[at], dy = v.dir_y[at], dz = v.dir_z[at];
        const float t0 = v.t_min ? v.t_min[at] : 0.0f;
        const float t1 = v.t_max ? v.t_max[at] : kInfinity;
        // NaN bounds fail t0 <= t1, so they are inactive too.
        const bool active = finite3(ox, oy, oz) && finite3(dx, dy, dz) && (dx != 0.0f || dy != 0.0f || dz != 0.0f) &&
                            t0 <= t1;
        if (active)
            r.set(i, {ox, oy, oz}, {dx, dy, dz}, t0, t1);
        else
            store_inactive(r, i);
    }
    for (std::size_t i = n; i < p; ++i) store_inactive(r, i);
}

// The caller's t_max of ray i (what t reads where nothing was hit).
float caller_t_max(const RayView& v, std::size_t i) noexcept {
    return v.t_max ? v.t_max[i * v.stride] : std::numeric_limits<float>::infinity();
}

template <class V>
void write_hits(const SceneData& scene, const RayView& rv, const HitView& hv, std::size_t first, const RaySoA& rays,
                const HitSoA& hits) noexcept {
    const std::size_t n = rays.count;
    const std::size_t s = hv.stride;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t at = (first + i) * s;
        const std::int32_t kind = hits.kind[i];
        const bool hit = kind != kMissKind;
        // Inactive rays were traced as empty segments: report the caller's own t_max.
        if (hv.t) hv.t[at] = hit ? hits.t[i] : caller_t_max(rv, first + i);
        if (hv.object || hv.primitive) {
            const auto k = static_cast<std::size_t>(kind);
            const auto row = static_cast<std::size_t>(hits.prim[i]);
            if (hv.object) hv.object[at] = hit ? scene.row_object[k][row] : kNoObject;
            if (hv.primitive) hv.primitive[at] = hit ? scene.row_primitive[k][row] : kNoObject;
        }
        if (hv.u) hv.u[at] = hits.u[i];
        if (hv.v) hv.v[at] = hits.v[i];
    }
    if (!hv.ng_x && !hv.ng_y && !hv.ng_z) return;
    constexpr std::size_t w = simd::width_v<V>;
    for (std::size_t i = 0; i < n; i += w) {
        const Vec3<V> ng = geometric_normals<V>(scene.compiled.tables, rays, hits, i);
        for (std::size_t lane = 0; lane < w && i + lane < n; ++lane) {
            const std::size_t at = (first + i + lane) * s;
            if (hv.ng_x) hv.ng_x[at] = simd::get(ng.x, lane);
            if (hv.ng_y) hv.ng_y[at] = simd::get(ng.y, lane);
            if (hv.ng_z) hv.ng_z[at] = simd::get(ng.z, lane);
        }
    }
}

template <class V>
void intersect_chunks(const SceneData& scene, const RayView& rv, const HitView& hv, QueryScratchData& sd) noexcept {
    for (std::size_t first = 0; first < rv.count; first += kChunkRays) {
        const std::size_t n = std::min(kChunkRays, rv.count - first);
        fill_chunk(rv, first, n, sd.rays);
        const std::size_t p = sd.rays.padded();
        for (auto* c : {&sd.hits.t, &sd.hits.u, &sd.hits.v}) resize_column(*c, p);
        resize_column(sd.hits.prim, p);
        resize_column(sd.hits.kind, p);
        sd.hits.count = n;
        trace_closest<V>(scene.compiled, sd.rays, sd.hits);
        write_hits<V>(scene, rv, hv, first, sd.rays, sd.hits);
    }
}

template <class V>
void occluded_chunks(const SceneData& scene, const RayView& rv, const OcclusionView& ov, QueryScratchData& sd) noexcept {
    for (std::size_t first = 0; first < rv.count; first += kChunkRays) {
        const std::size_t n = std::min(kChunkRays, rv.count - first);
        fill_chunk(rv, first, n, sd.rays);
        resize_column(sd.occluded, sd.rays.padded());
        trace_occluded<V>(scene.compiled, sd.rays, sd.occluded);
        for (std::size_t i = 0; i < n; ++i) ov.flags[(first + i) * ov.stride] = static_cast<std::uint8_t>(sd.occluded[i] != 0);
    }
}

// The checks both queries share, then the scratch to use (warmed). Status::ok or why not.
Status prepare(const Scene& scene, const RayView& rays, bool out_ok, const QueryOptions& options,
               QueryScratchData*& scratch) noexcept {
    if (rays.stride == 0 || !out_ok) return Status::invalid_argument;
    if (rays.count > 0 && (!rays.org_x || !rays.org_y || !rays.org_z || !rays.dir_x || !rays.dir_y || !rays.dir_z))
        return Status::invalid_argument;
    if (options.backend != Backend::simd && options.backend != Backend::scalar) return Status::invalid_argument;
    if (!scene.data().committed) return Status::not_committed;
    if (options.backend == Backend::simd && !simd_supported()) return Status::cpu_unsupported;
    if (rays.count == 0) {
        scratch = nullptr;
        return Status::ok;
    }
    try {
        if (options.scratch) {
            scratch = &options.scratch->data();
        } else {
            thread_local QueryScratchData local;
            scratch = &local;
        }
        scratch->warm_up();
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    }
    return Status::ok;
}

}  // namespace

Status intersect(const Scene& scene, const RayView& rays, const HitView& hits, const QueryOptions& options) noexcept {
    QueryScratchData* sd = nullptr;
    const Status st = prepare(scene, rays, hits.stride != 0, options, sd);
    if (st != Status::ok || !sd) return st;
    const SceneData& data = scene.data();
    if (options.backend == Backend::simd)
        intersect_chunks<simd::floatv>(data, rays, hits, *sd);
    else
        intersect_chunks<float>(data, rays, hits, *sd);
    return Status::ok;
}

Status occluded(const Scene& scene, const RayView& rays, const OcclusionView& out, const QueryOptions& options) noexcept {
    QueryScratchData* sd = nullptr;
    const Status st = prepare(scene, rays, out.stride != 0 && (out.flags || rays.count == 0), options, sd);
    if (st != Status::ok || !sd) return st;
    const SceneData& data = scene.data();
    if (options.backend == Backend::simd)
        occluded_chunks<simd::floatv>(data, rays, out, *sd);
    else
        occluded_chunks<float>(data, rays, out, *sd);
    return Status::ok;
}

}  // namespace lanecast
