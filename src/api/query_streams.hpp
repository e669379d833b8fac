// SPDX-License-Identifier: Apache-2.0
// src/api/query_streams.hpp — the public queries' stream source and sinks over caller columns
// (query.cpp's header comment states what they must keep true), and the two stream loops over
// them, for one lane type V: the scalar backend's (query.cpp) and each target's packet
// (query_kernels.cpp).
#pragma once

#include "lanecast/query.hpp"
#include "src/api/hit_normals.hpp"
#include "src/api/scene_data.hpp"
#include "src/render/trace.hpp"
#include "src/render/trace_stream.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace lanecast::query_streams {

inline constexpr float kInfinity = std::numeric_limits<float>::infinity();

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

}  // namespace lanecast::query_streams
