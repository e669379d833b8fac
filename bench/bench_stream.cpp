// SPDX-License-Identifier: Apache-2.0
// bench/bench_stream.cpp — the public ray-stream queries against the internal tracers and Embree.
//
// On docs/workloads.md's W1-W4, for the primary rays of the whole 1920 x 1080 image (in the
// renderer's packet order over 8 x 8 tiles) and one shadow ray per primary hit, each method
// traces the whole stream on this thread in batches of B rays (64, 256, 4096, or the whole
// stream in one call) and stores t, primitive and geometric normal (primary) or the occlusion
// flag (shadow) into packed caller columns (and the hit's name: object and primitive, kind and
// row, or geomID and primID):
//   public   - lanecast::intersect / occluded (lanecast/query.hpp) with a warmed QueryScratch;
//   internal - the tracers as the renderer and trace_workload call them: per batch a RaySoA
//              filled from the columns, trace_closest / trace_occluded (src/render/trace.hpp),
//              the same normals (src/api/hit_normals.hpp), results copied out (the public call
//              traces packed columns in place, checks every ray and names every hit instead);
//   embree   - (where Embree 3 is found) rtcIntersect1M / rtcOccluded1M on an RTCRayHit / RTCRay
//              array filled from the same columns, coherent context, the same outputs.
// One iteration = the whole stream; Google Benchmark's items/s is rays/s. After the run a table
// gives per workload, ray kind and batch the overhead public / internal and public / Embree
// (CPU-time ratios: above 1 is slower), from each benchmark's median when repetitions are asked for.
// Run pinned with few repetitions, e.g.
//   taskset -c 1 build/bench_stream --benchmark_repetitions=3 --benchmark_min_time=0.3
// Checksums of each method's outputs are compared once per workload before timing (they must
// agree: all three trace the same float rays against the same float geometry).
#include "lanecast/query.hpp"
#include "lanecast/scene.hpp"
#include "lanecast/scene_json.hpp"

#include "src/api/hit_normals.hpp"
#include "src/api/scene_data.hpp"
#include "src/render/camera.hpp"
#include "src/render/render_tile.hpp"
#include "src/render/tile_order.hpp"
#include "src/render/trace.hpp"

#include <benchmark/benchmark.h>
#if LANECAST_HAVE_EMBREE
#include "bench/embree_scene.hpp"

#include <embree3/rtcore.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

namespace {

using namespace lanecast;
constexpr float kInf = std::numeric_limits<float>::infinity();

struct Columns {
    std::vector<float> ox, oy, oz, dx, dy, dz, t0, t1;
    std::size_t size() const { return ox.size(); }
    void push(Vec3<float> o, Vec3<float> d, float tmin, float tmax) {
        ox.push_back(o.x), oy.push_back(o.y), oz.push_back(o.z);
        dx.push_back(d.x), dy.push_back(d.y), dz.push_back(d.z);
        t0.push_back(tmin), t1.push_back(tmax);
    }
    RayView view(std::size_t first, std::size_t n) const {
        return {ox.data() + first, oy.data() + first, oz.data() + first, dx.data() + first, dy.data() + first,
                dz.data() + first, t0.data() + first, t1.data() + first, n, 1};
    }
};

struct Out {
    std::vector<float> t, nx, ny, nz;
    std::vector<std::uint32_t> object, prim;  // internal: kind and table row
    std::vector<std::uint8_t> occluded;
    explicit Out(std::size_t n) : t(n), nx(n), ny(n), nz(n), object(n), prim(n), occluded(n) {}
};

struct Workload {
    const char* id;
    std::string path;
    Scene scene;
    Columns primary, shadow;
#if LANECAST_HAVE_EMBREE
    RTCDevice device = nullptr;
    RTCScene embree = nullptr;
#endif
};

// ---- the rays ------------------------------------------------------------------------------------

Columns primary_rays(const CompiledScene& s) {
    const CameraBasis cam = make_camera(s.camera, s.width, s.height);
    const Vec3<float> org = camera_origin(cam);
    Columns c;
    for (int ty = 0; ty < s.height; ty += kTileSize)
        for (int tx = 0; tx < s.width; tx += kTileSize)
            for_each_tile_pixel(std::min(kTileSize, s.width - tx), std::min(kTileSize, s.height - ty), [&](int x, int y) {
                c.push(org, primary_direction(cam, tx + x, ty + y), 0.0f, kInf);
            });
    return c;
}

// docs/workloads.md's shadow rays: from each primary hit toward the first light.
Columns shadow_rays(const CompiledScene& s, const Columns& p, const std::vector<float>& t, const std::vector<ObjectId>& hit) {
    const Vec3<float> l = s.lights.lights.at(0).position;
    const float eps = static_cast<float>(1e-4 * s.bounds.diagonal());
    Columns c;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (hit[i] == kNoObject) continue;
        const double ti = t[i];
        const Vec3<float> o{static_cast<float>(double(p.ox[i]) + ti * double(p.dx[i])),
                            static_cast<float>(double(p.oy[i]) + ti * double(p.dy[i])),
                            static_cast<float>(double(p.oz[i]) + ti * double(p.dz[i]))};
        const double x = double(l.x) - o.x, y = double(l.y) - o.y, z = double(l.z) - o.z;
        const double dist = std::sqrt(x * x + y * y + z * z), inv = 1.0 / dist;
        c.push(o, {float(x * inv), float(y * inv), float(z * inv)}, eps, float(dist));
    }
    return c;
}

// ---- the methods ---------------------------------------------------------------------------------

void public_primary(const Workload& w, std::size_t batch, QueryScratch& scratch, Out& out) {
    const Columns& c = w.primary;
    QueryOptions o;
    o.scratch = &scratch;
    for (std::size_t first = 0; first < c.size(); first += batch) {
        const std::size_t n = std::min(batch, c.size() - first);
        HitView hv;
        hv.t = out.t.data() + first;
        hv.object = out.object.data() + first;
        hv.primitive = out.prim.data() + first;
        hv.ng_x = out.nx.data() + first, hv.ng_y = out.ny.data() + first, hv.ng_z = out.nz.data() + first;
        intersect(w.scene, c.view(first, n), hv, o);
    }
}

void public_shadow(const Workload& w, std::size_t batch, QueryScratch& scratch, Out& out) {
    const Columns& c = w.shadow;
    QueryOptions o;
    o.scratch = &scratch;
    for (std::size_t first = 0; first < c.size(); first += batch) {
        const std::size_t n = std::min(batch, c.size() - first);
        occluded(w.scene, c.view(first, n), {out.occluded.data() + first, 1}, o);
    }
}

struct InternalScratch {
    RaySoA rays;
    HitSoA hits;
    AlignedVector<std::int32_t> flags;
};

// The leanest fill: columns resized (no refill of live lanes), rays copied, padding lanes made
// empty segments (soa/rays.hpp), no checks.
void fill(const Columns& c, std::size_t first, std::size_t n, RaySoA& r) {
    const std::size_t p = padded_size(n);
    for (auto* col : {&r.org_x, &r.org_y, &r.org_z, &r.dir_x, &r.dir_y, &r.dir_z, &r.t_min, &r.t_max}) col->resize(p);
    r.count = n;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = first + i;
        r.set(i, {c.ox[k], c.oy[k], c.oz[k]}, {c.dx[k], c.dy[k], c.dz[k]}, c.t0[k], c.t1[k]);
    }
    for (std::size_t i = n; i < p; ++i) r.set(i, {0, 0, 0}, {0, 0, 1}, 1.0f, 0.0f);
}
void size_hits(std::size_t padded, std::size_t n, HitSoA& h) {
    for (auto* col : {&h.t, &h.u, &h.v}) col->resize(padded);
    h.prim.resize(padded);
    h.kind.resize(padded);
    h.count = n;
}

void internal_primary(const Workload& w, std::size_t batch, InternalScratch& s, Out& out) {
    using V = simd::floatv;
    const CompiledScene& scene = w.scene.data().compiled;
    const Columns& c = w.primary;
    for (std::size_t first = 0; first < c.size(); first += batch) {
        const std::size_t n = std::min(batch, c.size() - first);
        fill(c, first, n, s.rays);
        size_hits(s.rays.padded(), n, s.hits);
        trace_closest<V>(scene, s.rays, s.hits);
        for (std::size_t i = 0; i < n; ++i) {
            out.t[first + i] = s.hits.t[i];
            out.object[first + i] = static_cast<std::uint32_t>(s.hits.kind[i]);
            out.prim[first + i] = static_cast<std::uint32_t>(s.hits.prim[i]);
        }
        constexpr std::size_t lanes = simd::width_v<V>;
        for (std::size_t i = 0; i < n; i += lanes) {
            const Vec3<V> ng = geometric_normals<V>(scene.tables, s.rays, s.hits, i);
            for (std::size_t l = 0; l < lanes && i + l < n; ++l) {
                out.nx[first + i + l] = simd::get(ng.x, l);
                out.ny[first + i + l] = simd::get(ng.y, l);
                out.nz[first + i + l] = simd::get(ng.z, l);
            }
        }
    }
}

void internal_shadow(const Workload& w, std::size_t batch, InternalScratch& s, Out& out) {
    const CompiledScene& scene = w.scene.data().compiled;
    const Columns& c = w.shadow;
    for (std::size_t first = 0; first < c.size(); first += batch) {
        const std::size_t n = std::min(batch, c.size() - first);
        fill(c, first, n, s.rays);
        s.flags.resize(s.rays.padded());
        trace_occluded<simd::floatv>(scene, s.rays, s.flags);
        for (std::size_t i = 0; i < n; ++i) out.occluded[first + i] = static_cast<std::uint8_t>(s.flags[i]);
    }
}

#if LANECAST_HAVE_EMBREE
using bench::embree_scene;

struct EmbreeScratch {
    std::vector<RTCRayHit> hits;
    std::vector<RTCRay> rays;
};

void embree_primary(const Workload& w, std::size_t batch, EmbreeScratch& s, Out& out) {
    const Columns& c = w.primary;
    s.hits.resize(std::min(batch, c.size()));
    RTCIntersectContext ctx;
    for (std::size_t first = 0; first < c.size(); first += batch) {
        const std::size_t n = std::min(batch, c.size() - first);
        for (std::size_t i = 0; i < n; ++i) {
            RTCRayHit& rh = s.hits[i];
            const std::size_t k = first + i;
            rh.ray.org_x = c.ox[k], rh.ray.org_y = c.oy[k], rh.ray.org_z = c.oz[k];
            rh.ray.dir_x = c.dx[k], rh.ray.dir_y = c.dy[k], rh.ray.dir_z = c.dz[k];
            rh.ray.tnear = c.t0[k], rh.ray.tfar = c.t1[k], rh.ray.mask = 0xFFFFFFFFu, rh.ray.time = 0, rh.ray.flags = 0;
            rh.ray.id = 0;
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcInitIntersectContext(&ctx);
        ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        rtcIntersect1M(w.embree, &ctx, s.hits.data(), static_cast<unsigned>(n), sizeof(RTCRayHit));
        for (std::size_t i = 0; i < n; ++i) {
            const RTCRayHit& rh = s.hits[i];
            const bool hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
            out.t[first + i] = rh.ray.tfar;
            out.object[first + i] = rh.hit.geomID;
            out.prim[first + i] = hit ? rh.hit.primID : kNoObject;
            out.nx[first + i] = rh.hit.Ng_x, out.ny[first + i] = rh.hit.Ng_y, out.nz[first + i] = rh.hit.Ng_z;
        }
    }
}

void embree_shadow(const Workload& w, std::size_t batch, EmbreeScratch& s, Out& out) {
    const Columns& c = w.shadow;
    s.rays.resize(std::min(batch, c.size()));
    RTCIntersectContext ctx;
    for (std::size_t first = 0; first < c.size(); first += batch) {
        const std::size_t n = std::min(batch, c.size() - first);
        for (std::size_t i = 0; i < n; ++i) {
            RTCRay& r = s.rays[i];
            const std::size_t k = first + i;
            r.org_x = c.ox[k], r.org_y = c.oy[k], r.org_z = c.oz[k];
            r.dir_x = c.dx[k], r.dir_y = c.dy[k], r.dir_z = c.dz[k];
            r.tnear = c.t0[k], r.tfar = c.t1[k], r.mask = 0xFFFFFFFFu, r.time = 0, r.flags = 0, r.id = 0;
        }
        rtcInitIntersectContext(&ctx);
        ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        rtcOccluded1M(w.embree, &ctx, s.rays.data(), static_cast<unsigned>(n), sizeof(RTCRay));
        for (std::size_t i = 0; i < n; ++i) out.occluded[first + i] = s.rays[i].tfar < 0 ? 1 : 0;
    }
}
#endif

// ---- set-up and checks ---------------------------------------------------------------------------

std::vector<std::unique_ptr<Workload>> g_workloads;

Workload& load(const char* id, const std::string& path) {
    auto w = std::make_unique<Workload>(Workload{id, path, load_file(path), {}, {}});
    w->scene.commit();
    const CompiledScene& cs = w->scene.data().compiled;
    w->primary = primary_rays(cs);
    std::vector<float> t(w->primary.size());
    std::vector<ObjectId> object(w->primary.size());
    HitView hv;
    hv.t = t.data();
    hv.object = object.data();
    intersect(w->scene, w->primary.view(0, w->primary.size()), hv);
    w->shadow = shadow_rays(cs, w->primary, t, object);
#if LANECAST_HAVE_EMBREE
    w->device = rtcNewDevice(nullptr);
    w->embree = embree_scene(w->device, cs);
    rtcCommitScene(w->embree);
#endif
    g_workloads.push_back(std::move(w));
    return *g_workloads.back();
}

struct Sums {
    std::size_t hits = 0, occluded = 0;
    double sum_t = 0;
};
Sums sums(const Out& o, std::size_t primary, std::size_t shadow) {
    Sums s;
    for (std::size_t i = 0; i < primary; ++i)
        if (o.t[i] < kInf) ++s.hits, s.sum_t += o.t[i];
    for (std::size_t i = 0; i < shadow; ++i) s.occluded += o.occluded[i];
    return s;
}

void check(const Workload& w) {
    const std::size_t np = w.primary.size(), ns = w.shadow.size();
    Out pub(std::max(np, ns)), in(std::max(np, ns));
    QueryScratch qs;
    InternalScratch is;
    public_primary(w, 256, qs, pub), public_shadow(w, 256, qs, pub);
    internal_primary(w, 256, is, in), internal_shadow(w, 256, is, in);
    // Names differ by design (object and primitive vs kind and row); t, normals and flags must not.
    const bool same = pub.t == in.t && pub.nx == in.nx && pub.ny == in.ny && pub.nz == in.nz && pub.occluded == in.occluded;
    const Sums a = sums(pub, np, ns), b = sums(in, np, ns);
    std::printf("%s: %zu primary rays, %zu hits, sum t %.9g, %zu shadow rays, %zu occluded; internal %s\n", w.id, np,
                a.hits, a.sum_t, ns, a.occluded, same ? "identical" : "DIFFERENT");
    (void)b;
#if LANECAST_HAVE_EMBREE
    Out em(std::max(np, ns));
    EmbreeScratch es;
    embree_primary(w, 256, es, em), embree_shadow(w, 256, es, em);
    const Sums e = sums(em, np, ns);
    std::printf("%s: embree %zu hits, sum t %.9g, %zu occluded\n", w.id, e.hits, e.sum_t, e.occluded);
#endif
}

// ---- registration and the summary ----------------------------------------------------------------

const char* kMethods[] = {"public", "internal", "embree"};

void register_workload(Workload& w) {
    const std::size_t batches[] = {64, 256, 4096, 0};
    for (const char* kind : {"primary", "shadow"})
        for (std::size_t b : batches)
            for (const char* method : kMethods) {
                const bool primary = std::string(kind) == "primary";
                const std::size_t n = primary ? w.primary.size() : w.shadow.size();
                const std::size_t batch = b ? b : n;
                const std::string m = method;
#if !LANECAST_HAVE_EMBREE
                if (m == "embree") continue;
#endif
                const std::string name = std::string(w.id) + "/" + kind + "/" + (b ? std::to_string(b) : "all") + "/" + m;
                benchmark::RegisterBenchmark(name.c_str(), [&w, primary, batch, m, n](benchmark::State& state) {
                    Out out(std::max(w.primary.size(), w.shadow.size()));
                    QueryScratch qs;
                    InternalScratch is;
#if LANECAST_HAVE_EMBREE
                    EmbreeScratch es;
#endif
                    const auto once = [&] {
                        if (m == "public") primary ? public_primary(w, batch, qs, out) : public_shadow(w, batch, qs, out);
                        if (m == "internal")
                            primary ? internal_primary(w, batch, is, out) : internal_shadow(w, batch, is, out);
#if LANECAST_HAVE_EMBREE
                        if (m == "embree") primary ? embree_primary(w, batch, es, out) : embree_shadow(w, batch, es, out);
#endif
                    };
                    once();  // warm the scratch and the caches
                    for (auto _ : state) {
                        once();
                        benchmark::ClobberMemory();
                    }
                    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n));
                })->Unit(benchmark::kMillisecond);
            }
}

// Keeps each benchmark's time (the median aggregate when there are repetitions) for the table.
class Summary : public benchmark::ConsoleReporter {
public:
    std::map<std::string, double> median, single;
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& r : runs) {
            const std::string name = r.run_name.function_name;
            if (r.run_type == Run::RT_Aggregate) {
                if (r.aggregate_name == "median") median[name] = r.GetAdjustedCPUTime();
            } else if (!r.error_occurred) {
                single[name] = r.GetAdjustedCPUTime();
            }
        }
        ConsoleReporter::ReportRuns(runs);
    }
    double time(const std::string& name) const {
        if (auto it = median.find(name); it != median.end()) return it->second;
        if (auto it = single.find(name); it != single.end()) return it->second;
        return 0;
    }
};

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    const std::string src = LANECAST_SOURCE_DIR, gen = LANECAST_WORKLOAD_DIR;
    const std::vector<std::pair<const char*, std::string>> files{{"W1", src + "/scenes/bench/w1-sphere-grid.json"},
                                                                 {"W2", gen + "/w2-random-spheres-64k.json"},
                                                                 {"W3", gen + "/w3-icosphere-1.3M.json"},
                                                                 {"W4", src + "/scenes/bench/w4-2cylinder-engine.json"}};
    std::string only;  // --only=W1,W4
    for (int i = 1; i < argc; ++i)
        if (std::strncmp(argv[i], "--only=", 7) == 0) only = argv[i] + 7;
    for (const auto& [id, path] : files) {
        const std::string name = id;
        if (!only.empty() && only.find(name) == std::string::npos) continue;
        Workload& w = load(id, path);
        check(w);
        register_workload(w);
    }
    Summary summary;
    benchmark::RunSpecifiedBenchmarks(&summary);
    std::printf("\n%-4s %-8s %-6s %10s %10s %10s %16s %16s\n", "", "rays", "batch", "public", "internal", "embree",
                "public/internal", "public/embree");
    for (const auto& w : g_workloads)
        for (const char* kind : {"primary", "shadow"})
            for (const char* batch : {"64", "256", "4096", "all"}) {
                const std::string base = std::string(w->id) + "/" + kind + "/" + batch + "/";
                const double p = summary.time(base + "public"), i = summary.time(base + "internal"),
                             e = summary.time(base + "embree");
                if (p == 0) continue;
                std::printf("%-4s %-8s %-6s %8.2fms %8.2fms %8.2fms %16.4f %16.4f\n", w->id, kind, batch, p, i, e,
                            i > 0 ? p / i : 0.0, e > 0 ? p / e : 0.0);
            }
    benchmark::Shutdown();
#if LANECAST_HAVE_EMBREE
    for (const auto& w : g_workloads) {
        rtcReleaseScene(w->embree);
        rtcReleaseDevice(w->device);
    }
#endif
    return 0;
}
