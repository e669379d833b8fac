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

#include "src/api/hit_normals.hpp"
#include "src/api/scene_data.hpp"
#include "src/platform/cpu.hpp"
#include "src/render/trace.hpp"
#include "src/render/trace_stream.hpp"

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

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// Lanes [i, i + width) of a caller's column: one unaligned load where the packet is whole and
// the stride 1, else lane by lane (lanes past `count` read nothing and hold 0).
template <class V>
V load_column(const float* c, std::size_t i, std::size_t count, std::size_t stride) noexcept {
    constexpr std::size_t w = simd::width_v<V>;
    if (stride == 1 && i + w <= count) return simd::load_unaligned<V>(c + i);
    alignas(64) float lane[w];
    for (std::size_t l = 0; l < w; ++l) lane[l] = i + l < count ? c[(i + l) * stride] : 0.0f;
    return simd::load<V>(lane);
}

// The caller's rays as a stream source (src/render/trace_stream.hpp). A packet is loaded from
// the columns as given, then every lane that is inactive by the contract (or past the last ray)
// becomes the empty segment (soa/rays.hpp): org 0, dir (0, 0, 1), t_min 1, t_max 0.
template <class V>
struct ViewSource {
    const RayView& v;
    std::size_t lanes() const noexcept {
        constexpr std::size_t w = simd::width_v<V>;
        return (v.count + w - 1) / w * w;
    }
    RayPacket<V> load(std::size_t i) const noexcept {
        constexpr std::size_t w = simd::width_v<V>;
        const std::size_t n = v.count, s = v.stride;
        RayPacket<V> r{{load_column<V>(v.org_x, i, n, s), load_column<V>(v.org_y, i, n, s), load_column<V>(v.org_z, i, n, s)},
                       {load_column<V>(v.dir_x, i, n, s), load_column<V>(v.dir_y, i, n, s), load_column<V>(v.dir_z, i, n, s)},
                       v.t_min ? load_column<V>(v.t_min, i, n, s) : V(0.0f),
                       v.t_max ? load_column<V>(v.t_max, i, n, s) : V(kInfinity)};
        const V inf(kInfinity), zero(0.0f);
        const auto finite = [&](const V& x) { return simd::abs(x) < inf; };
        // NaN bounds fail t_min <= t_max, so they are inactive too.
        simd::mask_t<V> active = finite(r.org.x) && finite(r.org.y) && finite(r.org.z) && finite(r.dir.x) &&
                                 finite(r.dir.y) && finite(r.dir.z) &&
                                 (r.dir.x != zero || r.dir.y != zero || r.dir.z != zero) && r.t_min <= r.t_max;
        if (i + w > n) active = active && simd::lane_sequence<V>() < V(static_cast<float>(n - i));
        if (simd::none(simd::mask_not(active))) return r;
        r.org = select(active, r.org, Vec3<V>(zero, zero, zero));
        r.dir = select(active, r.dir, Vec3<V>(zero, zero, V(1.0f)));
        r.t_min = simd::select(active, r.t_min, V(1.0f));
        r.t_max = simd::select(active, r.t_max, zero);
        return r;
    }
};

// Writes a packet's closest hits into the caller's columns (src/render/trace_stream.hpp sink).
template <class V>
struct ViewHits {
    const SceneData& scene;
    const RayView& rv;
    const HitView& hv;

    void operator()(std::size_t i, const RayPacket<V>& ray, const HitPacket<V>& hit) noexcept {
        constexpr std::size_t w = simd::width_v<V>;
        const std::size_t n = rv.count;
        // Where a ray missed, t is its t_max: the packet's own for active rays, the caller's
        // for the inactive ones (traced as empty segments).
        V t = hit.t;
        const simd::mask_t<V> active = active_lanes(ray);
        if (!simd::none(simd::mask_not(active)))
            t = simd::select(active, t, rv.t_max ? load_column<V>(rv.t_max, i, n, rv.stride) : V(kInfinity));
        Vec3<V> ng(V(0.0f), V(0.0f), V(0.0f));
        const bool normals = hv.ng_x || hv.ng_y || hv.ng_z;
        if (normals) ng = geometric_normals<V>(scene.compiled.tables, ray, hit);
        const std::size_t s = hv.stride;
        if (s == 1 && i + w <= n) {
            const auto put = [&](float* c, const V& x) {
                if (c) simd::store_unaligned<V>(c + i, x);
            };
            put(hv.t, t), put(hv.u, hit.u), put(hv.v, hit.v);
            put(hv.ng_x, ng.x), put(hv.ng_y, ng.y), put(hv.ng_z, ng.z);
        } else {
            alignas(64) float lane[6][w];
            simd::store<V>(lane[0], t), simd::store<V>(lane[1], hit.u), simd::store<V>(lane[2], hit.v);
            simd::store<V>(lane[3], ng.x), simd::store<V>(lane[4], ng.y), simd::store<V>(lane[5], ng.z);
            float* const column[6] = {hv.t, hv.u, hv.v, hv.ng_x, hv.ng_y, hv.ng_z};
            const std::size_t live = std::min(w, n - i);
            for (std::size_t c = 0; c < 6; ++c)
                if (column[c])
                    for (std::size_t l = 0; l < live; ++l) column[c][(i + l) * s] = lane[c][l];
        }
        if (hv.object || hv.primitive) {
            // By arithmetic for affine kinds and the miss (kind -1, row 0: kNoObject), else entry
            // name_offset[kind + 1] + row of the flat name columns.
            alignas(64) std::int32_t kind[w], row[w];
            simd::store_index<V>(kind, hit.kind);
            simd::store_index<V>(row, hit.prim);
            const std::size_t live = std::min(w, n - i);
            const std::int32_t* offset = scene.name_offset.data() + 1;
            const SceneData::RowNames* names = scene.row_names.data() + 1;
            for (std::size_t l = 0; l < live; ++l) {
                const SceneData::RowNames& rn = names[kind[l]];
                const auto r = static_cast<std::uint32_t>(row[l]);
                ObjectId object;
                std::uint32_t primitive;
                if (rn.affine) {
                    object = rn.object0 + r * rn.object_step;
                    primitive = rn.primitive0 + r * rn.primitive_step;
                } else {
                    const auto e = static_cast<std::size_t>(offset[kind[l]] + row[l]);
                    object = scene.name_object[e];
                    primitive = scene.name_primitive[e];
                }
                const std::size_t at = (i + l) * s;
                if (hv.object) hv.object[at] = object;
                if (hv.primitive) hv.primitive[at] = primitive;
            }
        }
    }
};

// Writes a packet's occlusion flags into the caller's column.
template <class V>
struct ViewFlags {
    const RayView& rv;
    const OcclusionView& ov;
    void operator()(std::size_t i, unsigned bits) noexcept {
        const std::size_t live = std::min(simd::width_v<V>, rv.count - i);
        for (std::size_t l = 0; l < live; ++l) ov.flags[(i + l) * ov.stride] = static_cast<std::uint8_t>((bits >> l) & 1u);
    }
};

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

template <class V>
void intersect_stream(const SceneData& data, const RayView& rv, const HitView& hv) noexcept {
    ViewHits<V> sink{data, rv, hv};
    stream::trace_closest<V>(data.compiled, ViewSource<V>{rv}, sink, kClosestTraversal);
}

template <class V>
void occluded_stream(const SceneData& data, const RayView& rv, const OcclusionView& ov) noexcept {
    ViewFlags<V> sink{rv, ov};
    stream::trace_occluded<V>(data.compiled, ViewSource<V>{rv}, sink, kOccludedTraversal);
}

}  // namespace

Status intersect(const Scene& scene, const RayView& rays, const HitView& hits, const QueryOptions& options) noexcept {
    const Status st = prepare(scene, rays, hits.stride != 0, options);
    if (st != Status::ok || rays.count == 0) return st;
    if (options.backend == Backend::simd)
        intersect_stream<simd::floatv>(scene.data(), rays, hits);
    else
        intersect_stream<float>(scene.data(), rays, hits);
    return Status::ok;
}

Status occluded(const Scene& scene, const RayView& rays, const OcclusionView& out, const QueryOptions& options) noexcept {
    const Status st = prepare(scene, rays, out.stride != 0 && (out.flags || rays.count == 0), options);
    if (st != Status::ok || rays.count == 0) return st;
    if (options.backend == Backend::simd)
        occluded_stream<simd::floatv>(scene.data(), rays, out);
    else
        occluded_stream<float>(scene.data(), rays, out);
    return Status::ok;
}

}  // namespace lanecast
