// SPDX-License-Identifier: Apache-2.0
// soa/rays.hpp — rays and hits as structure-of-arrays columns, and their in-register packets.
//
// RaySoA holds one column per component (Embree's RTCRay8 naming: org_x ... t_max), padded to
// the lane width. RayPacket<V> is width_v<V> consecutive rays in registers: varying across lanes
// in the packet kernels, or one ray broadcast to all lanes when a kernel runs 8 primitives
// (varying) against one ray (uniform) inside BVH leaves.
//
// Lane invariants:
//  * a ray is the segment {org + t dir : t_min <= t <= t_max} (inclusive, as Embree);
//  * padding and inactive rays hold org 0, dir (0, 0, 1), t_min 1, t_max 0: an empty segment
//    of finite values, so no kernel can report a hit and no NaN is created;
//  * a hit packet's kind is kMissKind (-1) in lanes without a hit, and t there is the ray's t_max.
#pragma once

#include "soa/aligned.hpp"
#include "soa/vec3.hpp"

#include <cstdint>

namespace lanecast {

inline constexpr std::int32_t kMissKind = -1;

struct RaySoA {
    AlignedVector<float> org_x, org_y, org_z;
    AlignedVector<float> dir_x, dir_y, dir_z;
    AlignedVector<float> t_min, t_max;
    std::size_t count = 0;  // live rays; every column holds padded_size(count)

    // Resize to n live rays; every lane (live and padding) starts as an empty, inactive ray.
    void resize(std::size_t n) {
        count = n;
        const std::size_t p = padded_size(n);
        for (auto* c : {&org_x, &org_y, &org_z, &dir_x, &dir_y}) c->assign(p, 0.0f);
        dir_z.assign(p, 1.0f);
        t_min.assign(p, 1.0f);
        t_max.assign(p, 0.0f);
    }
    void set(std::size_t i, const Vec3<float>& org, const Vec3<float>& dir, float tmin, float tmax) noexcept {
        org_x[i] = org.x, org_y[i] = org.y, org_z[i] = org.z;
        dir_x[i] = dir.x, dir_y[i] = dir.y, dir_z[i] = dir.z;
        t_min[i] = tmin, t_max[i] = tmax;
    }
    // Make ray i an empty segment (it can never hit; its origin and direction are kept).
    void deactivate(std::size_t i) noexcept {
        t_min[i] = 1.0f;
        t_max[i] = 0.0f;
    }
    std::size_t padded() const noexcept { return org_x.size(); }
};

template <class V>
struct RayPacket {
    Vec3<V> org, dir;
    V t_min, t_max;
};

template <class V>
inline RayPacket<V> load_rays(const RaySoA& r, std::size_t i) noexcept {
    using simd::load;
    return {{load<V>(&r.org_x[i]), load<V>(&r.org_y[i]), load<V>(&r.org_z[i])},
            {load<V>(&r.dir_x[i]), load<V>(&r.dir_y[i]), load<V>(&r.dir_z[i])},
            load<V>(&r.t_min[i]),
            load<V>(&r.t_max[i])};
}

// One scalar ray broadcast to every lane (ray uniform, primitives varying).
template <class V>
inline RayPacket<V> broadcast_ray(const RayPacket<float>& r) noexcept {
    return {Vec3<V>(V(r.org.x), V(r.org.y), V(r.org.z)), Vec3<V>(V(r.dir.x), V(r.dir.y), V(r.dir.z)),
            V(r.t_min), V(r.t_max)};
}

// Two packets as one simd::Lockstep packet (a's lanes first, then b's), for kernels that run two
// packets in lockstep (src/accel/traverse_tile.hpp); no lane changes.
template <class V>
inline RayPacket<simd::Lockstep<V>> pair_packets(const RayPacket<V>& a, const RayPacket<V>& b) noexcept {
    using T = simd::Lockstep<V>;
    return {{T(a.org.x, b.org.x), T(a.org.y, b.org.y), T(a.org.z, b.org.z)},
            {T(a.dir.x, b.dir.x), T(a.dir.y, b.dir.y), T(a.dir.z, b.dir.z)},
            T(a.t_min, b.t_min),
            T(a.t_max, b.t_max)};
}

// True in lanes whose segment is not empty (t_min <= t_max): the rays still worth tracing.
template <class V>
inline simd::mask_t<V> active_lanes(const RayPacket<V>& r) noexcept {
    return r.t_min <= r.t_max;
}

// Closest-hit records. u, v are what the kind's normal() needs besides the hit point, per kind:
//   triangle        barycentrics: u the weight of vertex 1, v of vertex 2 (src/geometry/triangle.hpp)
//   polygon         the hit point's 2-D coordinates in the polygon's own (u, v) frame
//   prism           the object-space wall normal (nx, nz); a cap is (0, -2) bottom, (0, 2) top
//   lathe           the meridian normal: u its radial, v its axial component
//   csg             u the hit leaf's global index (an integral float), v the sign (+1, -1) on its
//                   outward normal
//   sphere, plane, quadric, torus, blob: 0, 0 (the normal comes from the hit point alone)
struct HitSoA {
    AlignedVector<float> t, u, v;
    AlignedVector<std::int32_t> prim, kind;
    std::size_t count = 0;

    void resize(std::size_t n) {
        count = n;
        const std::size_t p = padded_size(n);
        t.assign(p, 0.0f);
        u.assign(p, 0.0f);
        v.assign(p, 0.0f);
        prim.assign(p, 0);
        kind.assign(p, kMissKind);
    }
    bool is_hit(std::size_t i) const noexcept { return kind[i] != kMissKind; }
};

template <class V>
struct HitPacket {
    V t;                     // closest accepted distance; ray.t_max where nothing was hit
    V u, v;                  // the hit kind's normal data (HitSoA above; 0 where missed)
    simd::index_t<V> prim;   // primitive index within its kind's table (0 where missed)
    simd::index_t<V> kind;   // primitive kind id, kMissKind where missed
};

// A fresh hit packet for a ray packet: nothing hit yet, t = t_max.
template <class V>
inline HitPacket<V> no_hit(const RayPacket<V>& ray) noexcept {
    return {ray.t_max, V(0), V(0), simd::index_of<V>(0), simd::index_of<V>(kMissKind)};
}

template <class V>
inline simd::mask_t<V> hit_lanes(const HitPacket<V>& h) noexcept {
    return simd::to_float_mask(h.kind != simd::index_of<V>(kMissKind));
}

template <class V>
inline HitPacket<simd::Lockstep<V>> pair_packets(const HitPacket<V>& a, const HitPacket<V>& b) noexcept {
    return {{a.t, b.t}, {a.u, b.u}, {a.v, b.v}, {a.prim, b.prim}, {a.kind, b.kind}};
}
// The two halves of a paired hit packet, back into a and b.
template <class V>
inline void split_packets(const HitPacket<simd::Lockstep<V>>& h, HitPacket<V>& a, HitPacket<V>& b) noexcept {
    a = {h.t.lo, h.u.lo, h.v.lo, h.prim.lo, h.kind.lo};
    b = {h.t.hi, h.u.hi, h.v.hi, h.prim.hi, h.kind.hi};
}

// True where a candidate at distance t from primitive (kind, prim) beats the closest hit so far.
// Hits are ordered totally by (t, kind, prim): at equal t the smaller (kind, prim) wins, and any
// candidate beats "no hit" at t == t_max (the segment is inclusive). The closest hit is therefore
// independent of the order primitives are visited in, so brute force, packet and single-ray BVH
// traversal (and the scalar and SIMD backends) agree bit for bit even on exact ties (shared edges).
// Candidates must already be tested against t_min. NaN t compares false: never closer.
template <class V>
inline simd::mask_t<V> closer_than(const HitPacket<V>& h, const V& t, const simd::index_t<V>& prim,
                                   std::int32_t kind) noexcept {
    using I = simd::index_t<V>;
    const simd::mask_t<V> nearer = t < h.t;
    const simd::mask_t<V> tie = t == h.t;
    // Exact ties (shared edges, coincident primitives) are rare: in packets the integer tie-break
    // runs only when some lane has one (same result, a third of the work in the common case).
    // Scalar lanes get the same effect from the short-circuit && below without a branch here.
    if constexpr (simd::is_simd_v<V>) {
        if (simd::none(tie)) return nearer;
    }
    const auto tie_wins = (h.kind == simd::index_of<V>(kMissKind)) || (I(kind) < h.kind) ||
                          ((I(kind) == h.kind) && (prim < h.prim));
    return nearer || (tie && simd::to_float_mask(tie_wins));
}

// Accept a candidate (t, u, v) from primitive `prim` of kind `kind` in the lanes of `accept`:
// five blends, always. Callers have already narrowed accept to t_min <= t and closer_than(...).
template <class V>
inline void blend_hit(HitPacket<V>& h, const simd::mask_t<V>& accept, const V& t, const V& u,
                      const V& v, const simd::index_t<V>& prim, std::int32_t kind) noexcept {
    h.t = simd::select(accept, t, h.t);
    h.u = simd::select(accept, u, h.u);
    h.v = simd::select(accept, v, h.v);
    h.prim = simd::select(accept, prim, h.prim);
    h.kind = simd::select(accept, simd::index_of<V>(kind), h.kind);
}
// The same, except that a packet in which no lane accepts leaves at once (the blends would leave
// the record as it is too): most tests in a closest-hit loop improve no lane. Triangles call
// blend_hit, as their leaves have few active lanes per packet and the branch costs more than it
// saves (docs/performance.md, Kernels).
template <class V>
inline void blend_hit_if_any(HitPacket<V>& h, const simd::mask_t<V>& accept, const V& t, const V& u,
                             const V& v, const simd::index_t<V>& prim, std::int32_t kind) noexcept {
    if constexpr (simd::is_simd_v<V>) {
        if (simd::none(accept)) return;
    }
    blend_hit(h, accept, t, u, v, prim, kind);
}

// A kernel's candidate hit before the closest-hit test: lanes `found` have a finite t in
// [t_min, t_limit], and (u, v) are the kind's normal data for the hit record (HitSoA, per kind).
template <class V>
struct HitCandidate {
    simd::mask_t<V> found;
    V t, u, v;
};
// Record candidate c of primitive i of kind `kind` where it is closer than the current hit.
template <class V>
inline void accept_candidate(HitPacket<V>& h, const HitCandidate<V>& c, std::size_t i, std::int32_t kind) noexcept {
    const simd::index_t<V> prim = simd::index_of<V>(static_cast<std::int32_t>(i));
    blend_hit_if_any(h, c.found && closer_than(h, c.t, prim, kind), c.t, c.u, c.v, prim, kind);
}

template <class V>
inline HitPacket<V> load_hits(const HitSoA& h, std::size_t i) noexcept {
    return {simd::load<V>(&h.t[i]), simd::load<V>(&h.u[i]), simd::load<V>(&h.v[i]),
            simd::load_index<V>(&h.prim[i]), simd::load_index<V>(&h.kind[i])};
}
template <class V>
inline void store_hits(HitSoA& h, std::size_t i, const HitPacket<V>& p) noexcept {
    simd::store<V>(&h.t[i], p.t);
    simd::store<V>(&h.u[i], p.u);
    simd::store<V>(&h.v[i], p.v);
    simd::store_index<V>(&h.prim[i], p.prim);
    simd::store_index<V>(&h.kind[i], p.kind);
}

}  // namespace lanecast
