// SPDX-License-Identifier: Apache-2.0
// bench/bench_embree.cpp — lanecast and Intel Embree 3 side by side on docs/workloads.md's W1-W4.
//
// For each workload: the same scene (loaded by lanecast, handed to Embree as one sphere-point or
// triangle geometry), the same precomputed float primary rays, and the same shadow rays (made once
// from lanecast's primary hits by docs/workloads.md's formula). Each method traces the whole image on
// this one thread; methods are interleaved round by round and each one's median is reported.
// Timed region (docs/workloads.md): filling the method's ray structures from the precomputed
// directions, the trace call, and storing t, primID and Ng (primary) or the occlusion flag
// (shadow) per pixel. Embree layouts: rtcIntersect1 / rtcOccluded1 per ray in scanline order;
// rtcIntersect8 / rtcOccluded8 per 4x2 tile; rtcIntersectNp per 8x8 tile (coherent context), its
// 64 rays given both as 8 rows and as 8 blocks of 4x2 (the stream packs consecutive rays).
// lanecast: per 8x8 tile a RaySoA in packet order (src/render/tile_order.hpp: 4x2 blocks)
// through trace_closest / trace_occluded with each traversal. lanecast's primary loop and
// Embree's stream loop move data the same way: every field of every ray is written per tile,
// directions and results are copied as runs of consecutive pixels (8 per row or 4 per block).
//
// Each method runs at two instruction-set levels, interleaved in the same rounds: "auto" (lanecast
// at its run-time choice, src/platform/cpu.hpp; Embree at its own, rtcNewDevice(nullptr)) and
// "avx2" (lanecast's avx2 kernels; Embree's device with "isa=avx2"). lanecast traces through the
// level's RenderKernels table, as the renderer does; its ray fill and result stores are the
// benchmark's own 8-lane code at both levels, as Embree's are.
//
// Usage: bench_embree [--reps N] [--only W1,W3] [--levels auto,avx2] [--json FILE]
//   --levels: the levels to run (default both; on a CPU without AVX-512 they are the same).
//   --json: also write the results to FILE for bench/report.sh: per workload its rays and build
//   times, per method its level, median Mrays/s, checksum (hits or occluded) and seconds per round.
// Prints a checksum line per method (they must agree) and the table of Mrays/s with the ratio
// lanecast-best / Embree-best per workload, ray kind and level.
#include "src/accel/bvh.hpp"
#include "src/platform/cpu.hpp"
#include "src/render/camera.hpp"
#include "src/render/render_kernels.hpp"
#include "src/render/surface.hpp"
#include "src/render/tile_order.hpp"
#include "src/render/trace.hpp"
#include "src/scene/acceleration.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"

#include "bench/embree_scene.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace lanecast;
using Clock = std::chrono::steady_clock;

struct Workload {
    const char* id;
    std::string path;
};

struct Image {
    int width = 0, height = 0;
    Vec3<float> org;
    std::vector<float> dx, dy, dz;
    std::size_t pixels() const { return dx.size(); }
};

struct PrimaryOut {
    std::vector<float> t, nx, ny, nz;
    std::vector<std::int32_t> prim;
    explicit PrimaryOut(std::size_t n) : t(n), nx(n), ny(n), nz(n), prim(n) {}
};

struct ShadowIn {
    std::vector<std::uint32_t> pixel_of;  // compacted: the hit pixels
    std::vector<std::uint8_t> has;        // per pixel: 1 if a shadow ray starts there
    std::vector<float> ox, oy, oz, dx, dy, dz, tmax;  // per pixel
    float eps = 0;
};

constexpr float kInf = std::numeric_limits<float>::infinity();

struct Checksum {
    std::uint64_t hits = 0, occluded = 0;
    double sum_t = 0;
    std::uint64_t sum_prim = 0;
};
Checksum primary_checksum(const PrimaryOut& o) {
    Checksum c;
    for (std::size_t p = 0; p < o.t.size(); ++p) {
        if (o.prim[p] < 0) continue;
        ++c.hits;
        c.sum_t += o.t[p];
        c.sum_prim += static_cast<std::uint64_t>(o.prim[p]);
    }
    return c;
}

// Pixel offsets of the 64 lanes of an 8x8 tile: lanecast's packet order (src/render/tile_order.hpp,
// 8 packets of 4x2) or plain rows (8 packets of 8x1).
// (Packet k / 8 starts at lane k with the block's top-left pixel: lanes 0-3 one row, 4-7 the next.)
struct TileLanes {
    int x[64], y[64];
    int run;  // lanes k .. k + run - 1 (k a multiple of run) are consecutive pixels of one row
    explicit TileLanes(bool blocks) : run(blocks ? 4 : 8) {
        int k = 0;
        if (blocks) {
            for_each_tile_pixel(8, 8, [&](int dx, int dy) { x[k] = dx, y[k] = dy, ++k; });
        } else {
            for (; k < 64; ++k) x[k] = k % 8, y[k] = k / 8;
        }
    }
};
const TileLanes kBlockLanes(true), kRowLanes(false);

// ---- lanecast ----------------------------------------------------------------------------------

double lanecast_primary(const CompiledScene& scene, const RenderKernels& kernels, const Image& img, PrimaryOut& out,
                        Traversal mode) {
    static_assert(kPacketBlockWidth == 4 && kPacketBlockHeight == 2 && simd::kWidth == 8);
    RaySoA rays;
    HitSoA hits;
    rays.resize(64);
    hits.resize(64);
    using V = simd::floatv;
    const auto t0 = Clock::now();
    for (int ty = 0; ty < img.height; ty += 8)
        for (int tx = 0; tx < img.width; tx += 8) {
            // Every field of every ray, as Embree's fill does; directions as two runs of 4 pixels per
            // 4x2 packet (see the result stores below).
            for (int i = 0; i < 64; i += 8) {
                const std::size_t p0 = std::size_t(ty + kBlockLanes.y[i]) * std::size_t(img.width) + std::size_t(tx + kBlockLanes.x[i]);
                const std::size_t p1 = p0 + std::size_t(img.width);
                const auto get = [&](float* column, const std::vector<float>& d) {
                    std::memcpy(column + i, d.data() + p0, 4 * sizeof(float));
                    std::memcpy(column + i + 4, d.data() + p1, 4 * sizeof(float));
                };
                get(rays.dir_x.data(), img.dx), get(rays.dir_y.data(), img.dy), get(rays.dir_z.data(), img.dz);
                for (int k = i; k < i + 8; ++k) {
                    rays.org_x[std::size_t(k)] = img.org.x, rays.org_y[std::size_t(k)] = img.org.y;
                    rays.org_z[std::size_t(k)] = img.org.z, rays.t_min[std::size_t(k)] = 0.0f, rays.t_max[std::size_t(k)] = kInf;
                }
            }
            kernels.trace_closest(scene, rays, hits, mode);
            // Packet i is a 4x2 block: lanes 0-3 are 4 consecutive pixels of one row, lanes 4-7
            // of the next, so each result column is stored as two runs of 4 floats.
            for (int i = 0; i < 64; i += 8) {
                const HitPacket<V> hit = load_hits<V>(hits, std::size_t(i));
                const simd::mask_t<V> hit_mask = hit_lanes(hit);
                alignas(32) float t[8], nx[8] = {}, ny[8] = {}, nz[8] = {};
                alignas(32) std::int32_t prim[8];
                simd::store<V>(t, hit.t);
                simd::store_index<V>(prim, simd::select(hit_mask, hit.prim, simd::index_of<V>(-1)));
                if (simd::any(hit_mask)) {  // normals only for packets with a hit
                    const SurfacePacket<V> s = surface_at(scene.tables, load_rays<V>(rays, std::size_t(i)), hit);
                    simd::store<V>(nx, s.normal.x), simd::store<V>(ny, s.normal.y), simd::store<V>(nz, s.normal.z);
                }
                const std::size_t p0 = std::size_t(ty + kBlockLanes.y[i]) * std::size_t(img.width) + std::size_t(tx + kBlockLanes.x[i]);
                const std::size_t p1 = p0 + std::size_t(img.width);
                const auto put = [&](auto* column, const auto* lanes) {
                    std::memcpy(column + p0, lanes, 4 * sizeof(*lanes));
                    std::memcpy(column + p1, lanes + 4, 4 * sizeof(*lanes));
                };
                put(out.t.data(), t), put(out.prim.data(), prim);
                put(out.nx.data(), nx), put(out.ny.data(), ny), put(out.nz.data(), nz);
            }
        }
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

double lanecast_shadow(const CompiledScene& scene, const RenderKernels& kernels, const Image& img, const ShadowIn& sh,
                       std::vector<std::uint8_t>& occ, Traversal mode) {
    RaySoA rays;
    AlignedVector<std::int32_t> flags(64);
    std::size_t lane_pixel[64];
    const auto t0 = Clock::now();
    for (int ty = 0; ty < img.height; ty += 8)
        for (int tx = 0; tx < img.width; tx += 8) {
            std::size_t n = 0;
            for (int k = 0; k < 64; ++k) {
                const std::size_t p = std::size_t(ty + kBlockLanes.y[k]) * std::size_t(img.width) + std::size_t(tx + kBlockLanes.x[k]);
                if (sh.has[p]) lane_pixel[n++] = p;
            }
            if (n == 0) continue;
            rays.resize(n);
            for (std::size_t k = 0; k < n; ++k) {
                const std::size_t p = lane_pixel[k];
                rays.set(k, {sh.ox[p], sh.oy[p], sh.oz[p]}, {sh.dx[p], sh.dy[p], sh.dz[p]}, sh.eps, sh.tmax[p]);
            }
            kernels.trace_occluded(scene, rays, flags, mode);
            for (std::size_t k = 0; k < n; ++k) occ[lane_pixel[k]] = static_cast<std::uint8_t>(flags[k]);
        }
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ---- Embree ------------------------------------------------------------------------------------

using bench::embree_scene;

void init_ray1(RTCRayHit& rh, const Vec3<float>& o, float dx, float dy, float dz) {
    rh.ray.org_x = o.x, rh.ray.org_y = o.y, rh.ray.org_z = o.z;
    rh.ray.dir_x = dx, rh.ray.dir_y = dy, rh.ray.dir_z = dz;
    rh.ray.tnear = 0, rh.ray.tfar = kInf, rh.ray.mask = 0xFFFFFFFFu, rh.ray.time = 0, rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

double embree_i1(RTCScene s, const Image& img, PrimaryOut& out) {
    RTCIntersectContext ctx;
    const auto t0 = Clock::now();
    for (std::size_t p = 0; p < img.pixels(); ++p) {
        rtcInitIntersectContext(&ctx);
        RTCRayHit rh;
        init_ray1(rh, img.org, img.dx[p], img.dy[p], img.dz[p]);
        rtcIntersect1(s, &ctx, &rh);
        const bool hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        out.t[p] = rh.ray.tfar;
        out.prim[p] = hit ? std::int32_t(rh.hit.primID) : -1;
        out.nx[p] = rh.hit.Ng_x, out.ny[p] = rh.hit.Ng_y, out.nz[p] = rh.hit.Ng_z;
    }
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

double embree_i8(RTCScene s, const Image& img, PrimaryOut& out) {
    RTCIntersectContext ctx;
    alignas(32) int valid[8];
    std::fill(valid, valid + 8, -1);
    const auto t0 = Clock::now();
    for (int ty = 0; ty < img.height; ty += 2)
        for (int tx = 0; tx < img.width; tx += 4) {
            rtcInitIntersectContext(&ctx);
            alignas(32) RTCRayHit8 rh;
            std::size_t pix[8];
            for (int k = 0; k < 8; ++k) {
                const std::size_t p = std::size_t(ty + k / 4) * std::size_t(img.width) + std::size_t(tx + k % 4);
                pix[k] = p;
                rh.ray.org_x[k] = img.org.x, rh.ray.org_y[k] = img.org.y, rh.ray.org_z[k] = img.org.z;
                rh.ray.dir_x[k] = img.dx[p], rh.ray.dir_y[k] = img.dy[p], rh.ray.dir_z[k] = img.dz[p];
                rh.ray.tnear[k] = 0, rh.ray.tfar[k] = kInf, rh.ray.mask[k] = 0xFFFFFFFFu, rh.ray.time[k] = 0;
                rh.ray.flags[k] = 0;
                rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
                rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
            }
            rtcIntersect8(valid, s, &ctx, &rh);
            for (int k = 0; k < 8; ++k) {
                const std::size_t p = pix[k];
                const bool hit = rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
                out.t[p] = rh.ray.tfar[k];
                out.prim[p] = hit ? std::int32_t(rh.hit.primID[k]) : -1;
                out.nx[p] = rh.hit.Ng_x[k], out.ny[p] = rh.hit.Ng_y[k], out.nz[p] = rh.hit.Ng_z[k];
            }
        }
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// SoA columns for one 8x8 stream.
struct Stream64 {
    alignas(64) float ox[64], oy[64], oz[64], dx[64], dy[64], dz[64], tnear[64], tfar[64], time[64];
    alignas(64) unsigned mask[64], id[64], flags[64];
    alignas(64) float ngx[64], ngy[64], ngz[64], u[64], v[64];
    alignas(64) unsigned prim[64], geom[64], inst[64];
    RTCRayHitNp np() {
        RTCRayHitNp r;
        r.ray.org_x = ox, r.ray.org_y = oy, r.ray.org_z = oz, r.ray.dir_x = dx, r.ray.dir_y = dy, r.ray.dir_z = dz;
        r.ray.tnear = tnear, r.ray.tfar = tfar, r.ray.time = time, r.ray.mask = mask, r.ray.id = id;
        r.ray.flags = flags;
        r.hit.Ng_x = ngx, r.hit.Ng_y = ngy, r.hit.Ng_z = ngz, r.hit.u = u, r.hit.v = v, r.hit.primID = prim;
        r.hit.geomID = geom, r.hit.instID[0] = inst;
        return r;
    }
};

double embree_np(RTCScene s, const Image& img, PrimaryOut& out, const TileLanes& lanes) {
    RTCIntersectContext ctx;
    Stream64 st;
    RTCRayHitNp np = st.np();
    const auto t0 = Clock::now();
    for (int ty = 0; ty < img.height; ty += 8)
        for (int tx = 0; tx < img.width; tx += 8) {
            rtcInitIntersectContext(&ctx);
            ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
            // The same data movement as lanecast_primary: every field of every ray, directions and
            // results copied as runs of consecutive pixels (8 per row, or 4 per 4x2 block).
            const int run = lanes.run;
            for (int k0 = 0; k0 < 64; k0 += run) {
                const std::size_t p = std::size_t(ty + lanes.y[k0]) * std::size_t(img.width) + std::size_t(tx + lanes.x[k0]);
                std::memcpy(st.dx + k0, img.dx.data() + p, std::size_t(run) * sizeof(float));
                std::memcpy(st.dy + k0, img.dy.data() + p, std::size_t(run) * sizeof(float));
                std::memcpy(st.dz + k0, img.dz.data() + p, std::size_t(run) * sizeof(float));
            }
            for (int k = 0; k < 64; ++k) {
                st.ox[k] = img.org.x, st.oy[k] = img.org.y, st.oz[k] = img.org.z;
                st.tnear[k] = 0, st.tfar[k] = kInf, st.time[k] = 0, st.mask[k] = 0xFFFFFFFFu, st.id[k] = unsigned(k);
                st.flags[k] = 0, st.geom[k] = RTC_INVALID_GEOMETRY_ID, st.inst[k] = RTC_INVALID_GEOMETRY_ID;
            }
            rtcIntersectNp(s, &ctx, &np, 64);
            for (int k0 = 0; k0 < 64; k0 += run) {
                const std::size_t p = std::size_t(ty + lanes.y[k0]) * std::size_t(img.width) + std::size_t(tx + lanes.x[k0]);
                std::memcpy(out.t.data() + p, st.tfar + k0, std::size_t(run) * sizeof(float));
                for (int k = k0; k < k0 + run; ++k)
                    out.prim[p + std::size_t(k - k0)] = st.geom[k] != RTC_INVALID_GEOMETRY_ID ? std::int32_t(st.prim[k]) : -1;
                std::memcpy(out.nx.data() + p, st.ngx + k0, std::size_t(run) * sizeof(float));
                std::memcpy(out.ny.data() + p, st.ngy + k0, std::size_t(run) * sizeof(float));
                std::memcpy(out.nz.data() + p, st.ngz + k0, std::size_t(run) * sizeof(float));
            }
        }
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

double embree_o1(RTCScene s, const ShadowIn& sh, std::vector<std::uint8_t>& occ) {
    RTCIntersectContext ctx;
    const auto t0 = Clock::now();
    for (const std::uint32_t p : sh.pixel_of) {
        rtcInitIntersectContext(&ctx);
        RTCRay r;
        r.org_x = sh.ox[p], r.org_y = sh.oy[p], r.org_z = sh.oz[p];
        r.dir_x = sh.dx[p], r.dir_y = sh.dy[p], r.dir_z = sh.dz[p];
        r.tnear = sh.eps, r.tfar = sh.tmax[p], r.mask = 0xFFFFFFFFu, r.time = 0, r.flags = 0;
        rtcOccluded1(s, &ctx, &r);
        occ[p] = r.tfar < 0 ? 1 : 0;
    }
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

double embree_o8(RTCScene s, const Image& img, const ShadowIn& sh, std::vector<std::uint8_t>& occ) {
    RTCIntersectContext ctx;
    const auto t0 = Clock::now();
    for (int ty = 0; ty < img.height; ty += 2)
        for (int tx = 0; tx < img.width; tx += 4) {
            alignas(32) int valid[8];
            alignas(32) RTCRay8 r;
            std::size_t pix[8];
            bool any = false;
            for (int k = 0; k < 8; ++k) {
                const std::size_t p = std::size_t(ty + k / 4) * std::size_t(img.width) + std::size_t(tx + k % 4);
                pix[k] = p;
                valid[k] = sh.has[p] ? -1 : 0;
                any = any || sh.has[p];
                r.org_x[k] = sh.ox[p], r.org_y[k] = sh.oy[p], r.org_z[k] = sh.oz[p];
                r.dir_x[k] = sh.dx[p], r.dir_y[k] = sh.dy[p], r.dir_z[k] = sh.dz[p];
                r.tnear[k] = sh.eps, r.tfar[k] = sh.tmax[p], r.mask[k] = 0xFFFFFFFFu, r.time[k] = 0, r.flags[k] = 0;
            }
            if (!any) continue;
            rtcInitIntersectContext(&ctx);
            rtcOccluded8(valid, s, &ctx, &r);
            for (int k = 0; k < 8; ++k)
                if (valid[k]) occ[pix[k]] = r.tfar[k] < 0 ? 1 : 0;
        }
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ---- driver ------------------------------------------------------------------------------------

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct Method {
    std::string name;
    std::string level;
    bool lanecast;
    bool shadow;
    int out;  // index into the primary (pout) or shadow (sout) results
    std::function<double()> run;
    std::vector<double> seconds;
};

}  // namespace

// One instruction-set level: lanecast's kernels and Embree's device.
struct Level {
    std::string name;           // "auto" or "avx2"
    platform::Isa isa;          // lanecast's
    std::string embree_config;  // rtcNewDevice's
    RTCDevice device = nullptr;
};

int main(int argc, char** argv) {
    int reps = 5;
    std::string only, json_path, levels_arg = "auto,avx2";
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--reps" && i + 1 < argc) reps = std::max(1, std::atoi(argv[++i]));
        else if (a == "--only" && i + 1 < argc) only = argv[++i];
        else if (a == "--levels" && i + 1 < argc) levels_arg = argv[++i];
        else if (a == "--json" && i + 1 < argc) json_path = argv[++i];
        else {
            std::fprintf(stderr, "usage: bench_embree [--reps N] [--only W1,W2,W3,W4] [--levels auto,avx2] [--json FILE]\n");
            return 2;
        }
    }
    if (!platform::cpu_supported()) {
        std::fprintf(stderr, "bench_embree: this CPU lacks %s\n", platform::required_isa());
        return 1;
    }
    std::vector<Level> levels;
    if (levels_arg.find("auto") != std::string::npos) levels.push_back({"auto", platform::best_isa(), ""});
    if (levels_arg.find("avx2") != std::string::npos) levels.push_back({"avx2", platform::Isa::avx2, "isa=avx2"});
    if (levels.empty()) {
        std::fprintf(stderr, "bench_embree: --levels takes auto, avx2 or both\n");
        return 2;
    }
    for (Level& l : levels) {
        l.device = rtcNewDevice(l.embree_config.empty() ? nullptr : l.embree_config.c_str());
        if (l.device == nullptr) {
            std::fprintf(stderr, "bench_embree: Embree rejected the device configuration \"%s\"\n", l.embree_config.c_str());
            return 2;
        }
    }
    const std::vector<Workload> workloads = {
        {"W1", std::string(LANECAST_SOURCE_DIR) + "/scenes/bench/w1-sphere-grid.json"},
        {"W2", std::string(LANECAST_WORKLOAD_DIR) + "/w2-random-spheres-64k.json"},
        {"W3", std::string(LANECAST_WORKLOAD_DIR) + "/w3-icosphere-1.3M.json"},
        {"W4", std::string(LANECAST_SOURCE_DIR) + "/scenes/bench/w4-2cylinder-engine.json"},
    };
    struct Row {
        std::string text;
    };
    std::vector<std::string> table;
    std::string levels_json;
    for (const Level& l : levels)
        levels_json += std::string(levels_json.empty() ? "" : ", ") + "{\"name\": \"" + l.name + "\", \"lanecast_isa\": \"" +
                       platform::isa_name(l.isa) + "\", \"embree_config\": \"" + l.embree_config + "\"}";
    std::string json = "{\n  \"reps\": " + std::to_string(reps) + ",\n  \"levels\": [" + levels_json +
                       "],\n  \"embree_version\": \"" RTC_VERSION_STRING "\",\n  \"workloads\": [";
    for (const Workload& w : workloads) {
        if (!only.empty() && only.find(w.id) == std::string::npos) continue;
        CompiledScene scene = scene::compile(scene::load_scene(w.path));
        build_bvh_into(scene);
        const BvhStats& bs = scene.bvh->stats;
        std::vector<RTCScene> embree_scenes;
        double embree_build = 0;  // the first level's
        for (const Level& l : levels) {
            embree_scenes.push_back(embree_scene(l.device, scene));
            const auto e0 = Clock::now();
            rtcCommitScene(embree_scenes.back());
            if (embree_scenes.size() == 1) embree_build = std::chrono::duration<double>(Clock::now() - e0).count();
        }

        Image img;
        img.width = scene.width, img.height = scene.height;
        const CameraBasis cam = make_camera(scene.camera, scene.width, scene.height);
        img.org = camera_origin(cam);
        const std::size_t n = std::size_t(img.width) * std::size_t(img.height);
        img.dx.resize(n), img.dy.resize(n), img.dz.resize(n);
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                const Vec3<float> d = primary_direction(cam, x, y);
                const std::size_t p = std::size_t(y) * std::size_t(img.width) + std::size_t(x);
                img.dx[p] = d.x, img.dy[p] = d.y, img.dz[p] = d.z;
            }
        // Shadow rays from lanecast's primary hits, docs/workloads.md's formula.
        PrimaryOut base(n);
        lanecast_primary(scene, render_kernels_for(platform::Isa::avx2), img, base, Traversal::packet);
        ShadowIn sh;
        sh.eps = static_cast<float>(1e-4 * scene.bounds.diagonal());
        sh.has.assign(n, 0);
        for (auto* c : {&sh.ox, &sh.oy, &sh.oz, &sh.dx, &sh.dy, &sh.dz, &sh.tmax}) c->assign(n, 0.0f);
        const Light* light = nullptr;
        for (const Light& l : scene.lights.lights)
            if (l.type != LightType::directional) {
                light = &l;
                break;
            }
        for (std::size_t p = 0; p < n && light; ++p) {
            if (base.prim[p] < 0) continue;
            const double t = base.t[p];
            const float px = float(double(img.org.x) + t * double(img.dx[p]));
            const float py = float(double(img.org.y) + t * double(img.dy[p]));
            const float pz = float(double(img.org.z) + t * double(img.dz[p]));
            const double lx = double(light->position.x) - px, ly = double(light->position.y) - py,
                         lz = double(light->position.z) - pz;
            const double dist = std::sqrt(lx * lx + ly * ly + lz * lz), inv = 1.0 / dist;
            sh.has[p] = 1;
            sh.pixel_of.push_back(std::uint32_t(p));
            sh.ox[p] = px, sh.oy[p] = py, sh.oz[p] = pz;
            sh.dx[p] = float(lx * inv), sh.dy[p] = float(ly * inv), sh.dz[p] = float(lz * inv);
            sh.tmax[p] = float(dist);
        }

        const std::size_t nl = levels.size();
        std::vector<PrimaryOut> pout(7 * nl, PrimaryOut(n));
        std::vector<std::vector<std::uint8_t>> sout(5 * nl, std::vector<std::uint8_t>(n, 0));
        std::vector<Method> methods;
        for (std::size_t li = 0; li < nl; ++li) {
            const Level& l = levels[li];
            const RenderKernels& k = render_kernels_for(l.isa);
            RTCScene es = embree_scenes[li];
            const int p = int(7 * li), q = int(5 * li);
            const auto add = [&](const char* name, bool lanecast, bool shadow, int out, std::function<double()> run) {
                methods.push_back({name, l.name, lanecast, shadow, out, std::move(run), {}});
            };
            add("lanecast tile 8x8", true, false, p + 0, [&, p] { return lanecast_primary(scene, k, img, pout[p + 0], Traversal::tile); });
            add("lanecast packet", true, false, p + 1, [&, p] { return lanecast_primary(scene, k, img, pout[p + 1], Traversal::packet); });
            add("lanecast single", true, false, p + 2, [&, p] { return lanecast_primary(scene, k, img, pout[p + 2], Traversal::single); });
            add("rtcIntersect1", false, false, p + 3, [&, p, es] { return embree_i1(es, img, pout[p + 3]); });
            add("rtcIntersect8 (4x2)", false, false, p + 4, [&, p, es] { return embree_i8(es, img, pout[p + 4]); });
            add("rtcIntersectNp (8x8 rows)", false, false, p + 5, [&, p, es] { return embree_np(es, img, pout[p + 5], kRowLanes); });
            add("rtcIntersectNp (8x8 4x2)", false, false, p + 6, [&, p, es] { return embree_np(es, img, pout[p + 6], kBlockLanes); });
            add("lanecast occluded tile 8x8", true, true, q + 0, [&, q] { return lanecast_shadow(scene, k, img, sh, sout[q + 0], Traversal::tile); });
            add("lanecast occluded single", true, true, q + 1, [&, q] { return lanecast_shadow(scene, k, img, sh, sout[q + 1], Traversal::single); });
            add("lanecast occluded packet", true, true, q + 2, [&, q] { return lanecast_shadow(scene, k, img, sh, sout[q + 2], Traversal::packet); });
            add("rtcOccluded1", false, true, q + 3, [&, q, es] { return embree_o1(es, sh, sout[q + 3]); });
            add("rtcOccluded8 (4x2)", false, true, q + 4, [&, q, es] { return embree_o8(es, img, sh, sout[q + 4]); });
        }
        for (int r = 0; r < reps; ++r)
            for (Method& m : methods) m.seconds.push_back(m.run());

        std::printf("%s %s: %zu primitives; build lanecast %.1f ms (%zu nodes, %zu leaves, %.1f MiB, %.1f B/prim), "
                    "Embree %.1f ms\n",
                    w.id, w.path.c_str(), bs.primitives, bs.build_seconds * 1e3, bs.nodes, bs.leaves,
                    double(bs.memory_bytes) / (1 << 20), bs.bytes_per_primitive(), embree_build * 1e3);
        char head[512];
        std::snprintf(head, sizeof head,
                      "%s\n    {\"id\": \"%s\", \"primitives\": %zu, \"primary_rays\": %zu, \"shadow_rays\": %zu, "
                      "\"lanecast_build_ms\": %.3f, \"embree_build_ms\": %.3f, \"methods\": [",
                      json.back() == '[' ? "" : ",", w.id, bs.primitives, n, sh.pixel_of.size(), bs.build_seconds * 1e3,
                      embree_build * 1e3);
        json += head;
        for (std::size_t k = 0; k < methods.size(); ++k) {
            const Method& m = methods[k];
            std::uint64_t hits = 0, occ = 0;
            if (!m.shadow) {
                const Checksum c = primary_checksum(pout[std::size_t(m.out)]);
                hits = c.hits;
                std::printf("  %-26s [%s] hits %llu sum t %.9f sum prim %llu\n", m.name.c_str(), m.level.c_str(),
                            static_cast<unsigned long long>(c.hits), c.sum_t, static_cast<unsigned long long>(c.sum_prim));
            } else {
                for (std::uint8_t flag : sout[std::size_t(m.out)]) occ += flag;
                std::printf("  %-26s [%s] shadow rays %zu occluded %llu\n", m.name.c_str(), m.level.c_str(), sh.pixel_of.size(),
                            static_cast<unsigned long long>(occ));
            }
            const double rays = m.shadow ? double(sh.pixel_of.size()) : double(n);
            std::string secs;
            for (double s : m.seconds) secs += (secs.empty() ? "" : ", ") + std::to_string(s);
            char row[512];
            std::snprintf(row, sizeof row,
                          "%s\n      {\"name\": \"%s\", \"level\": \"%s\", \"lanecast\": %s, \"shadow\": %s, "
                          "\"mrays_per_s\": %.4f, \"hits\": %llu, \"occluded\": %llu, \"seconds\": [",
                          k == 0 ? "" : ",", m.name.c_str(), m.level.c_str(), m.lanecast ? "true" : "false", m.shadow ? "true" : "false",
                          rays / median(m.seconds) / 1e6, static_cast<unsigned long long>(hits),
                          static_cast<unsigned long long>(occ));
            json += row + secs + "]}";
        }
        json += "]}";
        for (const Level& l : levels)
            for (int shadow = 0; shadow < 2; ++shadow) {
                const double rays = shadow ? double(sh.pixel_of.size()) : double(n);
                double best_lc = 0, best_em = 0;
                std::string best_lc_name, best_em_name;
                for (const Method& m : methods) {
                    if (m.shadow != bool(shadow) || m.level != l.name) continue;
                    const double mrays = rays / median(m.seconds) / 1e6;
                    table.push_back(std::string(w.id) + " | " + (shadow ? "shadow " : "primary") + " | " + l.name + " | " +
                                    m.name + " | " + std::to_string(mrays).substr(0, std::to_string(mrays).find('.') + 3));
                    if (m.lanecast && mrays > best_lc) best_lc = mrays, best_lc_name = m.name;
                    if (!m.lanecast && mrays > best_em) best_em = mrays, best_em_name = m.name;
                }
                char buf[320];
                std::snprintf(buf, sizeof buf, "%s | %s | %s | ratio lanecast best (%s, %s) / Embree best (%s) | %.2fx", w.id,
                              shadow ? "shadow " : "primary", l.name.c_str(), platform::isa_name(l.isa),
                              best_lc_name.c_str(), best_em_name.c_str(), best_lc / best_em);
                table.push_back(buf);
            }
        for (RTCScene es : embree_scenes) rtcReleaseScene(es);
    }
    std::printf("\none thread, median of %d interleaved runs, Mrays/s (timed: fill rays + trace + store)\n", reps);
    std::printf("workload | rays | level | method | Mrays/s\n--- | --- | --- | --- | ---\n");
    for (const std::string& line : table) std::printf("%s\n", line.c_str());
    if (!json_path.empty()) {
        std::FILE* f = std::fopen(json_path.c_str(), "w");
        if (f == nullptr || std::fputs((json + "\n  ]\n}\n").c_str(), f) < 0 || std::fclose(f) != 0) {
            std::fprintf(stderr, "bench_embree: cannot write %s\n", json_path.c_str());
            return 1;
        }
    }
    for (const Level& l : levels) rtcReleaseDevice(l.device);
    return 0;
}
