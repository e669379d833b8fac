// SPDX-License-Identifier: Apache-2.0
// lanecast/query.hpp — ray-stream queries on caller-owned memory: closest hit and occlusion.
//
// The caller's rays and hits are structure-of-arrays views: one pointer per component, any
// count (not only multiples of the lane width), and an element stride shared by every column
// of a view (1: packed columns; k: the component of ray i at pointer[i * k], e.g. rays inside
// an array of structs of floats). lanecast traces them in packets of its lane width behind the
// BVH, as the renderer does: coherent groups of rays are traced together, incoherent ones lane
// by lane.
//
// Contract of intersect() and occluded():
//  * the scene must be committed; it is read only, so any number of threads may query one scene
//    at once, each with its own QueryScratch;
//  * they never throw, never start a thread, and never allocate: the caller's columns are
//    traced in place (a QueryScratch is accepted, and one that has served a call before will
//    never make a later call allocate);
//  * the CPU is checked once per process: on a CPU without the library's baseline instruction
//    set (x86-64-v3, AVX2 + FMA; simd_isa() names the one in use), both backends
//    return Status::cpu_unsupported, as do the render calls, and Scene::commit() throws, so a
//    caller never reaches the library's vector code there (simd_supported() asks up front);
//  * Backend::simd and Backend::scalar return bit-identical hits.
// A ray is the segment {org + t dir : t_min <= t <= t_max} (inclusive, as Embree); a ray with
// t_min > t_max, a NaN bound, a NaN or infinite origin or direction component, or a zero
// direction is inactive and never hits. Directions need not be unit.
#pragma once

#include "lanecast/export.hpp"
#include "lanecast/scene.hpp"
#include "lanecast/types.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>

namespace lanecast {

struct RayView {
    const float* org_x = nullptr;
    const float* org_y = nullptr;
    const float* org_z = nullptr;
    const float* dir_x = nullptr;
    const float* dir_y = nullptr;
    const float* dir_z = nullptr;
    const float* t_min = nullptr;  // null: 0 for every ray
    const float* t_max = nullptr;  // null: +infinity for every ray
    std::size_t count = 0;
    std::size_t stride = 1;        // elements between consecutive rays in every column
};

// Where intersect() writes. Any column may be null: it is not written (and, for the normal,
// not computed). For ray i: t = the closest hit's distance (t_max where it missed),
// object = the ObjectId (kNoObject where it missed), primitive = the index within the object
// (sphere i of add_spheres, triangle k of add_mesh; 0 for single shapes; kNoObject where it
// missed), u, v = barycentrics
// of the vertices 1 and 2 for triangles, a bicubic patch's (u, v), a height field's grid
// coordinates (x and z in cells); for other kinds what the kind keeps to compute its normal
// (unspecified; 0 for kinds that keep nothing), ng = the unit geometric normal as the primitive defines it (outward for solids,
// cross(b - a, c - a) for triangles), not turned to face the ray; 0 where it missed.
struct HitView {
    float* t = nullptr;
    ObjectId* object = nullptr;
    std::uint32_t* primitive = nullptr;
    float* u = nullptr;
    float* v = nullptr;
    float* ng_x = nullptr;
    float* ng_y = nullptr;
    float* ng_z = nullptr;
    std::size_t stride = 1;
};

// occluded(): flags[i * stride] = 1 where something blocks ray i within [t_min, t_max], else 0.
struct OcclusionView {
    std::uint8_t* flags = nullptr;
    std::size_t stride = 1;
};

struct QueryScratchData;  // private
// Working memory for queries, reused from call to call. One per thread: a scratch object must
// not be used by two calls at once. intersect() and occluded() trace the caller's columns in
// place and need none, so passing one is optional; it is part of the calls so that a backend
// that needs memory can take it without an API change. Cheap to create (one small allocation).
// A moved-from scratch may only be destroyed or assigned to.
class LANECAST_API QueryScratch {
public:
    QueryScratch();
    ~QueryScratch();
    QueryScratch(QueryScratch&&) noexcept;
    QueryScratch& operator=(QueryScratch&&) noexcept;
    QueryScratch(const QueryScratch&) = delete;
    QueryScratch& operator=(const QueryScratch&) = delete;
    QueryScratchData& data() noexcept { return *data_; }

private:
    std::unique_ptr<QueryScratchData> data_;
};

struct QueryOptions {
    Backend backend = Backend::simd;
    QueryScratch* scratch = nullptr;  // optional (see QueryScratch)
};

// Closest hit of every ray. Status::invalid_argument when an origin or direction column is
// null (with count > 0) or stride is 0.
LANECAST_API Status intersect(const Scene& scene, const RayView& rays, const HitView& hits, const QueryOptions& options = {}) noexcept;

// Any hit of every ray (shadow rays): stops at the first blocker.
LANECAST_API Status occluded(const Scene& scene, const RayView& rays, const OcclusionView& out,
                const QueryOptions& options = {}) noexcept;

// True where this CPU has the library's baseline instruction set, AVX2 + FMA (checked once per
// process); where it is false every query and render returns Status::cpu_unsupported.
LANECAST_API bool simd_supported() noexcept;
// The instruction set Backend::simd runs in this process: "avx512" (16 lanes) where the CPU has
// AVX-512 F/BW/DQ/VL, else "avx2" (8 lanes); "scalar" if selected; "none" where
// simd_supported() is false. The first call of any query, render or of this function picks it:
// $LANECAST_ISA (auto, avx512, avx2 or scalar) where this CPU runs it, else the widest.
// Every choice gives bit-identical hits and images.
LANECAST_API const char* simd_isa() noexcept;
// Selects the instruction set of Backend::simd for the process: "auto", "avx512", "avx2" or
// "scalar". Status::invalid_argument for another name, Status::cpu_unsupported where this CPU
// (or this build, configured with LANECAST_AVX512=OFF) cannot run it; the choice is unchanged then.
// A render already running takes the new choice from its next tile on; the bits are the same.
LANECAST_API Status select_simd_isa(const char* name) noexcept;

}  // namespace lanecast
