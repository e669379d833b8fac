// SPDX-License-Identifier: Apache-2.0
// src/scene/budget.hpp — the resource limits a scene is checked against before it is built.
//
// Two budgets, both checked BEFORE the work or the allocation they bound, so a hostile or
// mistaken scene is refused in milliseconds with one line naming the element, instead of being
// killed by the OOM killer or running for hours:
//  * memory: a running total of estimated bytes over the scene text, every mesh, height field
//    and patch (in every copy the pipeline makes), the compiled tables, the BVH and the
//    framebuffer. The per-element constants live next to the data structures they describe
//    (soa/primitives.hpp, src/accel/bvh.hpp, soa/framebuffer.hpp, the tessellation and
//    mesh import costs in budget.cpp); each estimate is kept within a small factor of the
//    measured peak resident memory.
//  * work: the number of rays a render traces at most (estimated_rays()).
// The defaults are the same for the CLI and for load_scene(path) without limits, so the
// bad-scene corpus sees what a user sees.
#pragma once

#include "src/internal_api.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace lanecast::scene {

struct Description;

// Default --max-rays: every scene in scenes/ and the tests needs far less (the largest,
// scenes/showcase.json, at most 1.4e9); 8 area lights x 4096 samples x 256 samples per pixel at
// 64 x 48 need 2.6e10, minutes on a fast machine and hours on a slow one.
inline constexpr std::uint64_t kDefaultMaxRays = 10'000'000'000ull;

// The largest scene file read (its parse tree costs up to ~60 bytes of memory per byte of text,
// so this is also ~4 GB; large generated meshes belong in mesh files, not in the JSON).
inline constexpr std::uint64_t kMaxSceneFileBytes = 64ull << 20;

struct Limits {
    std::uint64_t max_memory = 0;  // bytes; the scene's estimated total must stay at or below it
    std::uint64_t max_rays = 0;    // rays a render may trace at most
    int width = 0, height = 0;     // image size replacing the scene's (0: the scene's own)
};

// The environment variable LANECAST_MAX_MEMORY (a size as parse_size() reads it) when set and
// valid, otherwise half of the physical memory (sysconf(_SC_PHYS_PAGES)).
std::uint64_t default_max_memory();
// {default_max_memory(), kDefaultMaxRays, 0, 0}.
LANECAST_INTERNAL_API Limits default_limits();

// "123" (bytes), "512K", "512M", "4G", "1T" (binary multiples, optional trailing "B" or "iB",
// fractions allowed: "1.5G"); nullopt for anything else, zero or overflow.
std::optional<std::uint64_t> parse_size(std::string_view text);
// "812 bytes", "3.4 MiB", "2.1 GiB": three significant digits.
LANECAST_INTERNAL_API std::string format_bytes(double bytes);

// A running total of estimated bytes against a limit.
class LANECAST_INTERNAL_API MemoryLedger {
public:
    explicit MemoryLedger(std::uint64_t limit) noexcept : limit_(limit) {}
    // Adds `bytes` for `what` (e.g. "this height field ... (2048 x 2048 heights)"). Returns the
    // message refusing it when the total would exceed the limit (nothing is added then), else
    // an empty string.
    std::string charge(double bytes, const std::string& what);
    // What charge() calls have included of compiled_scene_bytes() already (a mesh's share of
    // the triangle tables and the BVH is charged with the mesh); counted once at the end.
    double compiled_share = 0;
    std::uint64_t used() const noexcept { return used_; }
    std::uint64_t limit() const noexcept { return limit_; }

private:
    std::uint64_t limit_;
    std::uint64_t used_ = 0;
};

// The ledger of the scene being loaded on this thread: load_scene installs one (LedgerScope)
// for the whole load, so the object parsers charge the same running total without it being
// threaded through the JSON walker. With none installed (parse_scene called directly), each
// element is checked alone against default_max_memory().
class LANECAST_INTERNAL_API LedgerScope {
public:
    explicit LedgerScope(MemoryLedger& ledger) noexcept;
    ~LedgerScope();
    LedgerScope(const LedgerScope&) = delete;
    LedgerScope& operator=(const LedgerScope&) = delete;

private:
    MemoryLedger* previous_;
};
// Charges `bytes` to the active ledger; `compiled_part` of them is the element's share of
// compiled_scene_bytes() (mesh_compiled_bytes()), remembered so the whole-scene charge at the
// end of load_scene does not count it twice.
LANECAST_INTERNAL_API std::string charge_memory(double bytes, const std::string& what, double compiled_part = 0);

// ---- estimates (bytes at peak, summed over the copies alive together) ----------------------

// A tessellated surface (height field or patch) of `vertices` grid points and `faces`
// triangles, from its parser through Description; `smooth`: with vertex normals.
LANECAST_INTERNAL_API double tessellated_mesh_bytes(double vertices, double faces, bool smooth);
// A height map image of width x height pixels with `channels` channels, while it is read.
LANECAST_INTERNAL_API double height_image_bytes(double pixels, int channels);
// A mesh file's triangles from assimp's scene through Description.
LANECAST_INTERNAL_API double imported_mesh_bytes(double vertices, double faces, bool smooth);
// A mesh's share of compiled_scene_bytes(): its triangles in the table, in the BVH's reordered
// copy and in the BVH (`normals`: with shading-normal columns).
LANECAST_INTERNAL_API double mesh_compiled_bytes(double faces, bool normals);
// What compile, the BVH build and the render add for the whole scene: triangle tables, other
// primitives, the BVH and the framebuffer of the (possibly overridden) image size.
LANECAST_INTERNAL_API double compiled_scene_bytes(const Description& d, int width, int height);

// The rays a render of `d` at width x height traces at most: camera rays x (1 + the shadow rays
// of one shading point, summed over the lights: 1 per shadowing light, `samples` per area
// light) x the ray generations of reflection/refraction (1 + b + ... + b^max_depth, b = 2 when
// some material both reflects and refracts, else 1). Effects that compile would leave out
// (render.disable_effects, unlit scenes) are left out here too.
struct RayEstimate {
    double rays = 0;
    double camera_rays = 0;       // pixels x samples per pixel (+ the centre rays of adaptive_aa)
    double shadow_per_hit = 0;    // shadow rays per shading point
    double generations = 1;       // the depth factor
};
LANECAST_INTERNAL_API RayEstimate estimated_rays(const Description& d, int width, int height);

}  // namespace lanecast::scene
