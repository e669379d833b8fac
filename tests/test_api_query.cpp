// SPDX-License-Identifier: Apache-2.0
// tests/test_api_query.cpp — the public ray-stream queries (lanecast/query.hpp) and the row
// bookkeeping they name hits by (CompiledScene::row_owner, map_rows_to_objects).
//
// The public intersect()/occluded() must return the internal tracers' hits (trace_closest,
// trace_occluded on the same rays) bit for bit, on both backends, at any stride and count; rays
// the contract calls inactive must miss; hits must carry the object and primitive the caller
// added; and a warmed scratch must not allocate (counted by this file's operator new, which
// counts only on the thread and while a test has switched counting on).
#include "lanecast/query.hpp"
#include "lanecast/scene.hpp"
#include "lanecast/scene_json.hpp"

#include "src/api/scene_data.hpp"
#include "src/platform/cpu.hpp"
#include "src/render/camera.hpp"
#include "src/render/render_tile.hpp"
#include "src/render/tile_order.hpp"
#include "src/render/trace.hpp"
#include "src/scene/compile.hpp"
#include "tests/isa.hpp"

#include <doctest/doctest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <vector>

// ---- allocation counting ----------------------------------------------------------------------
namespace {
thread_local bool g_counting = false;
thread_local std::size_t g_allocations = 0;
void* counted_alloc(std::size_t n, std::size_t align) {
    if (g_counting) ++g_allocations;
    if (n == 0) n = 1;
    void* p = align > alignof(std::max_align_t) ? std::aligned_alloc(align, (n + align - 1) / align * align) : std::malloc(n);
    if (!p) throw std::bad_alloc();
    return p;
}
}  // namespace

void* operator new(std::size_t n) { return counted_alloc(n, 0); }
void* operator new[](std::size_t n) { return counted_alloc(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) { return counted_alloc(n, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted_alloc(n, static_cast<std::size_t>(a)); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace lanecast;

namespace {

const std::string kSource = LANECAST_SOURCE_DIR;
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }

// A ray stream in packed columns.
struct Rays {
    std::vector<float> ox, oy, oz, dx, dy, dz, t0, t1;
    std::size_t size() const { return ox.size(); }
    void push(Vec3<float> o, Vec3<float> d, float tmin, float tmax) {
        ox.push_back(o.x), oy.push_back(o.y), oz.push_back(o.z);
        dx.push_back(d.x), dy.push_back(d.y), dz.push_back(d.z);
        t0.push_back(tmin), t1.push_back(tmax);
    }
    RayView view(std::size_t n) const {
        return {ox.data(), oy.data(), oz.data(), dx.data(), dy.data(), dz.data(), t0.data(), t1.data(), n, 1};
    }
};

// What intersect() wrote, packed.
struct Hits {
    std::vector<float> t, u, v, nx, ny, nz;
    std::vector<ObjectId> object;
    std::vector<std::uint32_t> primitive;
    explicit Hits(std::size_t n)
        : t(n, -1.0f), u(n, -1.0f), v(n, -1.0f), nx(n, -1.0f), ny(n, -1.0f), nz(n, -1.0f), object(n, 12345u),
          primitive(n, 12345u) {}
    HitView view() { return {t.data(), object.data(), primitive.data(), u.data(), v.data(), nx.data(), ny.data(), nz.data(), 1}; }
};

// The scene's primary rays (docs/workloads.md: eye, per-pixel directions, [0, inf)) on every
// `step`-th pixel in x and y, in the renderer's packet order over 8 x 8 tiles of that grid.
Rays primary_rays(const CompiledScene& scene, int step) {
    const CameraBasis cam = make_camera(scene.camera, scene.width, scene.height);
    const Vec3<float> org = camera_origin(cam);
    const int w = scene.width / step, h = scene.height / step;
    Rays r;
    for (int ty = 0; ty < h; ty += kTileSize)
        for (int tx = 0; tx < w; tx += kTileSize)
            for_each_tile_pixel(std::min(kTileSize, w - tx), std::min(kTileSize, h - ty), [&](int x, int y) {
                r.push(org, primary_direction(cam, (tx + x) * step, (ty + y) * step), 0.0f, kInf);
            });
    return r;
}

RaySoA to_soa(const Rays& r, std::size_t n) {
    RaySoA s;
    s.resize(n);
    for (std::size_t i = 0; i < n; ++i) s.set(i, {r.ox[i], r.oy[i], r.oz[i]}, {r.dx[i], r.dy[i], r.dz[i]}, r.t0[i], r.t1[i]);
    return s;
}

template <class V>
HitSoA internal_closest(const CompiledScene& scene, const Rays& r, std::size_t n) {
    const RaySoA soa = to_soa(r, n);
    HitSoA hits;
    hits.resize(n);
    trace_closest<V>(scene, soa, hits);
    return hits;
}

template <class V>
std::vector<std::int32_t> internal_occluded(const CompiledScene& scene, const Rays& r) {
    const RaySoA soa = to_soa(r, r.size());
    AlignedVector<std::int32_t> occ(soa.padded(), 0);
    trace_occluded<V>(scene, soa, occ);
    return {occ.begin(), occ.begin() + static_cast<std::ptrdiff_t>(r.size())};
}

// One shadow ray per primary hit toward the scene's first light (docs/workloads.md's construction).
Rays shadow_rays(const CompiledScene& scene, const Rays& primary, const HitSoA& hits) {
    const Vec3<float> l = scene.lights.lights.at(0).position;
    const float eps = static_cast<float>(1e-4 * scene.bounds.diagonal());
    Rays s;
    for (std::size_t i = 0; i < primary.size(); ++i) {
        if (!hits.is_hit(i)) continue;
        const double t = hits.t[i];
        const Vec3<float> p{static_cast<float>(double(primary.ox[i]) + t * double(primary.dx[i])),
                            static_cast<float>(double(primary.oy[i]) + t * double(primary.dy[i])),
                            static_cast<float>(double(primary.oz[i]) + t * double(primary.dz[i]))};
        const double x = double(l.x) - p.x, y = double(l.y) - p.y, z = double(l.z) - p.z;
        const double dist = std::sqrt(x * x + y * y + z * z), inv = 1.0 / dist;
        s.push(p, {float(x * inv), float(y * inv), float(z * inv)}, eps, float(dist));
    }
    return s;
}

Status run(const Scene& scene, const Rays& r, std::size_t n, Hits& out, Backend b, QueryScratch* scratch = nullptr) {
    QueryOptions o;
    o.backend = b;
    o.scratch = scratch;
    return intersect(scene, r.view(n), out.view(), o);
}

// Public hits vs the internal tracer's: t, u, v bit for bit, the names from `expect`.
template <class Expect>
void check_against_internal(const Hits& pub, const HitSoA& ref, std::size_t n, Expect&& expect) {
    std::size_t bad_t = 0, bad_uv = 0, bad_name = 0, hits = 0;
    for (std::size_t i = 0; i < n; ++i) {
        bad_t += bits(pub.t[i]) != bits(ref.t[i]);
        bad_uv += bits(pub.u[i]) != bits(ref.u[i]) || bits(pub.v[i]) != bits(ref.v[i]);
        ObjectId object = kNoObject;
        std::uint32_t primitive = kNoObject;
        if (ref.is_hit(i)) {
            ++hits;
            expect(ref.kind[i], ref.prim[i], object, primitive);
        }
        bad_name += pub.object[i] != object || pub.primitive[i] != primitive;
    }
    INFO("rays " << n << " hits " << hits);
    CHECK(bad_t == 0);
    CHECK(bad_uv == 0);
    CHECK(bad_name == 0);
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}
void check_same(const Hits& a, const Hits& b) {
    CHECK(same_bits(a.t, b.t));
    CHECK(same_bits(a.u, b.u));
    CHECK(same_bits(a.v, b.v));
    CHECK(same_bits(a.nx, b.nx));
    CHECK(same_bits(a.ny, b.ny));
    CHECK(same_bits(a.nz, b.nz));
    CHECK(a.object == b.object);
    CHECK(a.primitive == b.primitive);
}

struct Workload {
    const char* id;
    std::string path;
    int step;  // every step-th pixel of the 1920 x 1080 image
};

Scene committed_workload(const Workload& w) {
    Scene s = load_file(w.path);
    s.commit();
    return s;
}

void workload_closest(const Workload& w, bool spheres_are_objects) {
    const std::string id = w.id;
    INFO(id);
    const Scene scene = committed_workload(w);
    const CompiledScene& cs = scene.data().compiled;
    const Rays rays = primary_rays(cs, w.step);
    const std::size_t n = rays.size();
    // W1: 1024 sphere objects (sphere k is object k, primitive 0); W4: one mesh (object 0, its
    // triangle k is primitive k).
    const auto expect = [&](std::int32_t kind, std::int32_t prim, ObjectId& object, std::uint32_t& primitive) {
        if (spheres_are_objects) {
            object = kind == kind_id<SphereKind> ? static_cast<ObjectId>(prim) : kNoObject - 1;
            primitive = 0;
        } else {
            object = kind == kind_id<TriangleKind> ? 0u : kNoObject - 1;
            primitive = static_cast<std::uint32_t>(prim);
        }
    };
    const HitSoA ref_simd = internal_closest<simd::floatv>(cs, rays, n);
    const HitSoA ref_scalar = internal_closest<float>(cs, rays, n);
    Hits simd_hits(n), scalar_hits(n);
    REQUIRE(run(scene, rays, n, simd_hits, Backend::simd) == Status::ok);
    REQUIRE(run(scene, rays, n, scalar_hits, Backend::scalar) == Status::ok);
    check_against_internal(simd_hits, ref_simd, n, expect);
    check_against_internal(scalar_hits, ref_scalar, n, expect);
    check_same(simd_hits, scalar_hits);
    // Every ISA's copy of the query kernels (8 and 16 lanes) gives the scalar hits bit for bit.
    test::for_each_isa([&](platform::Isa) {
        Hits isa_hits(n);
        REQUIRE(run(scene, rays, n, isa_hits, Backend::simd) == Status::ok);
        check_same(isa_hits, scalar_hits);
    });

    // Geometric normals: unit, and for triangles exactly triangle_normal of the table's vertices.
    std::size_t hit_count = 0, bad_normal = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!ref_simd.is_hit(i)) {
            bad_normal += simd_hits.nx[i] != 0 || simd_hits.ny[i] != 0 || simd_hits.nz[i] != 0;
            continue;
        }
        ++hit_count;
        const Vec3<float> ng{simd_hits.nx[i], simd_hits.ny[i], simd_hits.nz[i]};
        bad_normal += !(std::abs(dot(ng, ng) - 1.0f) < 1e-3f);
        if (ref_simd.kind[i] == kind_id<TriangleKind>) {
            const TriangleSoA& t = table_of<TriangleKind>(cs.tables);
            const auto k = static_cast<std::size_t>(ref_simd.prim[i]);
            const Vec3<float> g = triangle_normal(Vec3<float>{t.v0_x[k], t.v0_y[k], t.v0_z[k]},
                                                  Vec3<float>{t.v1_x[k], t.v1_y[k], t.v1_z[k]},
                                                  Vec3<float>{t.v2_x[k], t.v2_y[k], t.v2_z[k]});
            bad_normal += bits(g.x) != bits(ng.x) || bits(g.y) != bits(ng.y) || bits(g.z) != bits(ng.z);
        }
    }
    INFO("hits " << hit_count);
    CHECK(hit_count > n / 8);
    CHECK(bad_normal == 0);

    // Counts that are not multiples of the lane width or the chunk: prefixes of the stream.
    for (std::size_t count : {std::size_t(0), std::size_t(1), std::size_t(7), std::size_t(1001)}) {
        INFO("count " << count);
        Hits prefix(n);
        REQUIRE(run(scene, rays, count, prefix, Backend::simd) == Status::ok);
        check_against_internal(prefix, ref_simd, count, expect);
        CHECK(prefix.object[count] == 12345u);  // nothing past count is written
        CHECK(prefix.t[count] == -1.0f);
    }

    // Stride 3: every column interleaved with two foreign values the queries must not touch.
    {
        const std::size_t m = std::min<std::size_t>(n, 3000);
        constexpr float kJunk = 777.0f;
        std::vector<float> ox(3 * m, kJunk), oy(3 * m, kJunk), oz(3 * m, kJunk), dx(3 * m, kJunk), dy(3 * m, kJunk),
            dz(3 * m, kJunk), t0(3 * m, kJunk), t1(3 * m, kJunk);
        for (std::size_t i = 0; i < m; ++i) {
            ox[3 * i] = rays.ox[i], oy[3 * i] = rays.oy[i], oz[3 * i] = rays.oz[i];
            dx[3 * i] = rays.dx[i], dy[3 * i] = rays.dy[i], dz[3 * i] = rays.dz[i];
            t0[3 * i] = rays.t0[i], t1[3 * i] = rays.t1[i];
        }
        const RayView rv{ox.data(), oy.data(), oz.data(), dx.data(), dy.data(), dz.data(), t0.data(), t1.data(), m, 3};
        for (Backend b : {Backend::simd, Backend::scalar}) {
            std::vector<float> t(3 * m, kJunk), u(3 * m, kJunk), v(3 * m, kJunk), nx(3 * m, kJunk), ny(3 * m, kJunk),
                nz(3 * m, kJunk);
            std::vector<ObjectId> object(3 * m, 99u);
            std::vector<std::uint32_t> primitive(3 * m, 99u);
            const HitView hv{t.data(), object.data(), primitive.data(), u.data(), v.data(), nx.data(), ny.data(), nz.data(), 3};
            QueryOptions o;
            o.backend = b;
            REQUIRE(intersect(scene, rv, hv, o) == Status::ok);
            const Hits& packed = b == Backend::simd ? simd_hits : scalar_hits;
            std::size_t bad = 0, touched = 0;
            for (std::size_t i = 0; i < m; ++i) {
                bad += bits(t[3 * i]) != bits(packed.t[i]) || bits(u[3 * i]) != bits(packed.u[i]) ||
                       bits(v[3 * i]) != bits(packed.v[i]) || bits(nx[3 * i]) != bits(packed.nx[i]) ||
                       bits(ny[3 * i]) != bits(packed.ny[i]) || bits(nz[3 * i]) != bits(packed.nz[i]) ||
                       object[3 * i] != packed.object[i] || primitive[3 * i] != packed.primitive[i];
                for (std::size_t j = 1; j < 3; ++j)
                    touched += t[3 * i + j] != kJunk || nz[3 * i + j] != kJunk || object[3 * i + j] != 99u;
            }
            CHECK(bad == 0);
            CHECK(touched == 0);
        }
    }

    // Shadow rays: occluded() vs trace_occluded, both backends, strides 1 and 2.
    const Rays shadow = shadow_rays(cs, rays, ref_simd);
    const std::vector<std::int32_t> occ_ref = internal_occluded<simd::floatv>(cs, shadow);
    CHECK(internal_occluded<float>(cs, shadow) == occ_ref);
    std::size_t blocked = 0;
    for (std::int32_t f : occ_ref) blocked += f != 0;
    INFO("shadow rays " << shadow.size() << " blocked " << blocked);
    CHECK(blocked > 0);
    CHECK(blocked < shadow.size());
    for (Backend b : {Backend::simd, Backend::scalar})
        for (std::size_t stride : {std::size_t(1), std::size_t(2)}) {
            std::vector<std::uint8_t> flags(shadow.size() * stride, 7);
            QueryOptions o;
            o.backend = b;
            REQUIRE(occluded(scene, shadow.view(shadow.size()), {flags.data(), stride}, o) == Status::ok);
            std::size_t bad = 0;
            for (std::size_t i = 0; i < shadow.size(); ++i) {
                bad += flags[i * stride] != static_cast<std::uint8_t>(occ_ref[i]);
                if (stride == 2) bad += flags[i * stride + 1] != 7;
            }
            CHECK(bad == 0);
        }
}

}  // namespace

TEST_CASE("query: W1 intersect and occluded equal the internal tracers bit for bit") {
    workload_closest({"W1", kSource + "/scenes/bench/w1-sphere-grid.json", 4}, true);
}

TEST_CASE("query: W4 intersect and occluded equal the internal tracers bit for bit") {
    workload_closest({"W4", kSource + "/scenes/bench/w4-2cylinder-engine.json", 4}, false);
}

TEST_CASE("query: inactive rays miss, the others are unaffected") {
    const Scene scene = committed_workload({"W1", kSource + "/scenes/bench/w1-sphere-grid.json", 8});
    const CompiledScene& cs = scene.data().compiled;
    // 1001 rays from the middle of the image, where most hit.
    const Rays all = primary_rays(cs, 8);
    Rays rays;
    for (std::size_t i = all.size() / 2; i < all.size() / 2 + 1001; ++i)
        rays.push({all.ox[i], all.oy[i], all.oz[i]}, {all.dx[i], all.dy[i], all.dz[i]}, all.t0[i], all.t1[i]);
    const std::size_t n = rays.size();
    const HitSoA ref = internal_closest<simd::floatv>(cs, rays, n);
    // Ray i is spoiled by case i % 8 (7: left alone).
    for (std::size_t i = 0; i < n; ++i) {
        switch (i % 8) {
            case 0: rays.ox[i] = kNaN; break;
            case 1: rays.dy[i] = kInf; break;
            case 2: rays.dx[i] = rays.dy[i] = rays.dz[i] = 0.0f; break;
            case 3: rays.t0[i] = 2.0f, rays.t1[i] = 1.0f; break;
            case 4: rays.t1[i] = kNaN; break;
            case 5: rays.oz[i] = -kInf; break;
            case 6: rays.t0[i] = kNaN; break;
            default: break;
        }
    }
    for (Backend b : {Backend::simd, Backend::scalar}) {
        Hits h(n);
        REQUIRE(run(scene, rays, n, h, b) == Status::ok);
        std::size_t bad_spoiled = 0, bad_kept = 0, kept_hits = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (i % 8 != 7) {
                bad_spoiled += h.object[i] != kNoObject || h.primitive[i] != kNoObject || h.nx[i] != 0 || h.nz[i] != 0 ||
                               bits(h.t[i]) != bits(rays.t1[i]);
            } else {
                kept_hits += ref.is_hit(i);
                bad_kept += bits(h.t[i]) != bits(ref.t[i]) ||
                            h.object[i] != (ref.is_hit(i) ? static_cast<ObjectId>(ref.prim[i]) : kNoObject);
            }
        }
        CHECK(bad_spoiled == 0);
        CHECK(bad_kept == 0);
        CHECK(kept_hits > 10);
        std::vector<std::uint8_t> flags(n, 9);
        // Bounded to [0, 1e6], a kept ray is blocked exactly where it hit; a spoiled one never is.
        Rays up = rays;
        for (std::size_t i = 0; i < n; ++i)
            if (i % 8 == 7) up.t1[i] = 1e6f;
        QueryOptions o;
        o.backend = b;
        REQUIRE(occluded(scene, up.view(n), {flags.data(), 1}, o) == Status::ok);
        std::size_t spoiled_blocked = 0, kept_blocked = 0;
        for (std::size_t i = 0; i < n; ++i) (i % 8 != 7 ? spoiled_blocked : kept_blocked) += flags[i];
        CHECK(spoiled_blocked == 0);
        CHECK(kept_blocked == kept_hits);
    }
}

TEST_CASE("query: hits name the object and the primitive within it") {
    Scene scene("ids");
    Material m;
    m.name = "m";
    const MaterialId mat = scene.add_material(m);
    ObjectOptions o;
    o.material = mat;
    const ObjectId single = scene.add(Sphere{{0, 0, 0}, 1.0}, o);
    const std::array<float, 15> centers{10, 0, 0, 13, 0, 0, 16, 0, 0, 19, 0, 0, 22, 0, 0};
    const std::array<float, 5> radii{1, 1, 1, 1, 1};
    SpheresView sv;
    sv.centers = {centers.data(), 5, 12};
    sv.radii = {radii.data(), 5, 4};
    const ObjectId group = scene.add_spheres(sv, o);
    // A quad in z = 0 over x in [30, 40], y in [-5, 5]: triangles (0, 1, 2) and (0, 2, 3), with
    // shading normals tilted away from the geometric normal (0, 0, 1).
    const std::array<float, 12> quad{30, -5, 0, 40, -5, 0, 40, 5, 0, 30, 5, 0};
    const std::array<float, 12> tilted{0.6f, 0, -0.8f, 0.6f, 0, -0.8f, 0.6f, 0, -0.8f, 0.6f, 0, -0.8f};
    const std::array<std::uint32_t, 6> faces{0, 1, 2, 0, 2, 3};
    MeshView mv;
    mv.vertices = {quad.data(), 4, 12};
    mv.indices = faces.data();
    mv.triangle_count = 2;
    mv.normals = {tilted.data(), 4, 12};
    const ObjectId mesh = scene.add_mesh(mv, o);
    // The same quad at x + 20, from strided buffers: 4 floats per vertex, 4 indices per triangle.
    const std::array<float, 16> quad4{50, -5, 0, -1, 60, -5, 0, -1, 60, 5, 0, -1, 50, 5, 0, -1};
    const std::array<std::uint32_t, 8> faces4{0, 1, 2, 99, 0, 2, 3, 99};
    MeshView mv4;
    mv4.vertices = {quad4.data(), 4, 16};
    mv4.indices = faces4.data();
    mv4.triangle_count = 2;
    mv4.index_stride = 16;
    const ObjectId mesh4 = scene.add_mesh(mv4, o, Sharing::shared);
    CHECK(single == 0);
    CHECK(group == 1);
    CHECK(mesh == 2);
    CHECK(mesh4 == 3);
    Rays rays;
    Hits early(1);
    CHECK(run(scene, rays, 0, early, Backend::simd) == Status::not_committed);
    scene.commit();

    struct Target {
        float x, y;
        ObjectId object;
        std::uint32_t primitive;
    };
    const std::vector<Target> targets{{0, 0, single, 0},  {10, 0, group, 0},  {13, 0, group, 1}, {16, 0.5f, group, 2},
                                      {19, 0, group, 3},  {22, 0, group, 4},  {38, -4, mesh, 0}, {32, 4, mesh, 1},
                                      {58, -4, mesh4, 0}, {52, 4, mesh4, 1}, {25, 0, kNoObject, kNoObject}};
    for (const Target& t : targets) rays.push({t.x, t.y, -10}, {0, 0, 1}, 0, kInf);
    for (Backend b : {Backend::simd, Backend::scalar}) {
        Hits h(rays.size());
        REQUIRE(run(scene, rays, rays.size(), h, b) == Status::ok);
        for (std::size_t i = 0; i < targets.size(); ++i) {
            const ObjectId obj = h.object[i];
            const std::uint32_t prim = h.primitive[i];
            INFO("target " << i << " object " << obj << " primitive " << prim);
            CHECK(obj == targets[i].object);
            CHECK(prim == targets[i].primitive);
        }
        // Sphere hits at t = 9 with the outward normal (0, 0, -1).
        CHECK(h.t[0] == doctest::Approx(9.0f));
        CHECK(h.nz[0] == doctest::Approx(-1.0f));
        // The quad: t = 10, the geometric normal (0, 0, 1) exactly (not the tilted shading normal),
        // barycentrics of (38, -4) in (a, b, c): p = a + u (b - a) + v (c - a), u = 0.7, v = 0.1.
        CHECK(h.t[6] == doctest::Approx(10.0f));
        CHECK(h.nx[6] == doctest::Approx(0.0f));
        CHECK(h.ny[6] == doctest::Approx(0.0f));
        CHECK(h.nz[6] == doctest::Approx(1.0f));
        CHECK(h.u[6] == doctest::Approx(0.7f));
        CHECK(h.v[6] == doctest::Approx(0.1f));
        CHECK(h.nz[8] == doctest::Approx(1.0f));
        CHECK(h.t[10] == kInf);
    }
}

TEST_CASE("query: arguments and status") {
    const Scene scene = committed_workload({"W1", kSource + "/scenes/bench/w1-sphere-grid.json", 8});
    Rays rays = primary_rays(scene.data().compiled, 64);
    Hits h(rays.size());
    RayView rv = rays.view(rays.size());
    CHECK(intersect(scene, rv, h.view()) == Status::ok);
    RayView no_dir = rv;
    no_dir.dir_y = nullptr;
    CHECK(intersect(scene, no_dir, h.view()) == Status::invalid_argument);
    no_dir.count = 0;
    CHECK(intersect(scene, no_dir, h.view()) == Status::ok);  // nothing to read
    RayView zero_stride = rv;
    zero_stride.stride = 0;
    CHECK(intersect(scene, zero_stride, h.view()) == Status::invalid_argument);
    HitView hv = h.view();
    hv.stride = 0;
    CHECK(intersect(scene, rv, hv) == Status::invalid_argument);
    CHECK(occluded(scene, rv, {nullptr, 1}) == Status::invalid_argument);
    // Null bounds are [0, +inf); null output columns are skipped.
    RayView unbounded = rv;
    unbounded.t_min = unbounded.t_max = nullptr;
    Hits h2(rays.size());
    CHECK(intersect(scene, unbounded, h2.view()) == Status::ok);
    CHECK(same_bits(h.t, h2.t));
    HitView only_object{};
    only_object.object = h2.object.data();
    CHECK(intersect(scene, rv, only_object) == Status::ok);
    CHECK(h2.object == h.object);
    CHECK(simd_supported() == platform::cpu_supported());
    CHECK(std::string(simd_isa()) != "none");
}

TEST_CASE("query: select_simd_isa picks the instruction set simd_isa() names, and refuses what cannot run") {
    const std::string before = simd_isa();
    CHECK(select_simd_isa("avx1024") == Status::invalid_argument);
    CHECK(select_simd_isa(nullptr) == Status::invalid_argument);
    CHECK(simd_isa() == before);
    CHECK(select_simd_isa("avx2") == Status::ok);
    CHECK(std::string(simd_isa()) == "avx2");
    CHECK(select_simd_isa("scalar") == Status::ok);
    CHECK(std::string(simd_isa()) == "scalar");
    CHECK(select_simd_isa("avx512") == (platform::isa_runs(platform::Isa::avx512) ? Status::ok : Status::cpu_unsupported));
    CHECK(select_simd_isa("auto") == Status::ok);
    CHECK(std::string(simd_isa()) == platform::isa_name(platform::best_isa()));
}

TEST_CASE("query: a warmed scratch, and the thread-local one, never allocate") {
    const Scene scene = committed_workload({"W4", kSource + "/scenes/bench/w4-2cylinder-engine.json", 16});
    const Rays rays = primary_rays(scene.data().compiled, 16);
    Hits h(rays.size());
    std::vector<std::uint8_t> flags(rays.size());
    for (Backend b : {Backend::simd, Backend::scalar}) {
        QueryScratch scratch;
        REQUIRE(run(scene, rays, 1001, h, b, &scratch) == Status::ok);  // warms the scratch
        REQUIRE(run(scene, rays, 5, h, b) == Status::ok);                // warms the thread-local one
        QueryOptions with_scratch, thread_local_scratch;
        with_scratch.backend = thread_local_scratch.backend = b;
        with_scratch.scratch = &scratch;
        g_allocations = 0;
        g_counting = true;
        const Status s1 = run(scene, rays, rays.size(), h, b, &scratch);
        const Status s2 = run(scene, rays, rays.size(), h, b);
        const Status s3 = occluded(scene, rays.view(rays.size()), {flags.data(), 1}, with_scratch);
        const Status s4 = occluded(scene, rays.view(7), {flags.data(), 1}, thread_local_scratch);
        g_counting = false;
        CHECK(s1 == Status::ok);
        CHECK(s2 == Status::ok);
        CHECK(s3 == Status::ok);
        CHECK(s4 == Status::ok);
        CHECK(g_allocations == 0);
    }
    // The counter does count: creating a scratch allocates (its private part).
    g_allocations = 0;
    g_counting = true;
    auto fresh = std::make_unique<QueryScratch>();
    g_counting = false;
    CHECK(fresh != nullptr);
    CHECK(g_allocations > 0);
}

// ---- compile's bookkeeping ---------------------------------------------------------------------

TEST_CASE("compile: row_owner names the object of every row of every kind") {
    using namespace lanecast::scene;
    Description d;
    d.name = "owners";
    d.materials.push_back(MaterialDesc{});
    const auto add = [&](Shape shape, const Affine3* t = nullptr) {
        ObjectDesc o;
        o.shape = std::move(shape);
        if (t) o.transform = *t, o.transformed = true;
        d.objects.push_back(std::move(o));
    };
    const Affine3 stretch = Affine3::scale({1, 2, 1});
    add(SphereDesc{{0, 0, 0}, 1});                                            // 0: sphere row 0
    add(PlaneDesc{{0, -5, 0}, {0, 1, 0}});                                    // 1: plane row 0
    add(MeshDesc{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {{0, 1, 2}, {1, 3, 2}}, {}, {}});  // 2: triangles 0, 1
    add(SphereDesc{{5, 0, 0}, 1}, &stretch);                                  // 3: closed quadric row 0
    add(TorusDesc{1.0, 0.25});                                                // 4: torus row 0
    add(TriangleDesc{{Vec3d{0, 0, 1}, Vec3d{1, 0, 1}, Vec3d{0, 1, 1}}});       // 5: triangle 2
    add(BoxDesc{{-1, -1, -1}, {1, 1, 1}});                                    // 6: csg row 0
    QuadricDesc q;
    q.shape = QuadricShape::cylinder;
    add(q);                                                                   // 7: open quadric row 0
    add(PolygonDesc{{{{0, 0, 3}, {1, 0, 3}, {0, 1, 3}}}});                    // 8: polygon row 0
    add(SphereDesc{{9, 0, 0}, 1});                                            // 9: sphere row 1
    const CompiledScene s = compile(d);
    for_each_kind(s.tables, [&](auto kind, const auto& table) {
        const std::size_t k = kind_id<decltype(kind)>;
        INFO(decltype(kind)::name);
        CHECK(s.row_owner[k].size() == table.count);
    });
    using V = std::vector<std::uint32_t>;
    CHECK(s.row_owner[kind_id<SphereKind>] == V{0, 9});
    CHECK(s.row_owner[kind_id<PlaneKind>] == V{1});
    CHECK(s.row_owner[kind_id<TriangleKind>] == V{2, 2, 5});
    CHECK(s.row_owner[kind_id<EllipsoidKind>] == V{3});
    CHECK(s.row_owner[kind_id<TorusKind>] == V{4});
    CHECK(s.row_owner[kind_id<CsgKind>] == V{6});
    CHECK(s.row_owner[kind_id<QuadricKind>] == V{7});
    CHECK(s.row_owner[kind_id<PolygonKind>] == V{8});

    // map_rows_to_objects: descriptions 0 and 9 as primitives 0 and 1 of one object, the mesh's
    // triangles numbered from its own first.
    SceneData data;
    data.compiled = s;
    data.object_of = {0, 1, 2, 3, 4, 5, 6, 7, 8, 0};
    data.first_primitive_of = {0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
    map_rows_to_objects(data);
    CHECK(data.row_object[kind_id<SphereKind>] == std::vector<ObjectId>{0, 0});
    CHECK(data.row_primitive[kind_id<SphereKind>] == V{0, 1});
    CHECK(data.row_object[kind_id<TriangleKind>] == std::vector<ObjectId>{2, 2, 5});
    CHECK(data.row_primitive[kind_id<TriangleKind>] == V{0, 1, 0});
    CHECK(data.row_object[kind_id<CsgKind>] == std::vector<ObjectId>{6});
    // The queries' arithmetic naming: spheres (0, 0), (0, 1) and the one CSG row are affine in
    // the row, the triangles (2, 0), (2, 1), (5, 0) are not (they are looked up); the miss entry
    // names nothing.
    const SceneData::RowNames& spheres = data.row_names[kind_id<SphereKind> + 1];
    CHECK(spheres.affine);
    CHECK(spheres.object0 == 0u);
    CHECK(spheres.object_step == 0u);
    CHECK(spheres.primitive_step == 1u);
    CHECK(data.row_names[kind_id<CsgKind> + 1].affine);
    CHECK_FALSE(data.row_names[kind_id<TriangleKind> + 1].affine);
    CHECK(data.row_names[0].affine);
    CHECK(data.row_names[0].object0 == kNoObject);
    CHECK(data.row_names[0].primitive0 == kNoObject);
    CHECK(data.name_offset[0] == 0);
    CHECK(data.name_object.at(static_cast<std::size_t>(data.name_offset[kind_id<TriangleKind> + 1]) + 2) == 5u);
}

TEST_CASE("compile: a mesh of caller buffers compiles as the same mesh in a Description") {
    using namespace lanecast::scene;
    const std::vector<float> xyz{0.1f, 0.2f, 0.3f, 1.7f, -0.25f, 0.5f, 0.33f, 1.9f, -0.1f, 1.1f, 1.3f, 0.7f};
    const std::vector<float> nrm{0, 0, 1, 0.6f, 0, 0.8f, 0, 0.6f, 0.8f, 0, 0, 1};
    const std::vector<std::uint32_t> idx{0, 1, 2, 1, 3, 2};
    const Affine3 place = then(Affine3::rotate({1, 1, 0}, 30), Affine3::translate({3, -2, 5}));
    const auto build = [&](bool buffers) {
        Description d;
        d.materials.push_back(MaterialDesc{});
        ObjectDesc o;
        o.transform = place;
        o.transformed = true;
        MeshDesc m;
        if (buffers) {
            auto b = std::make_shared<MeshBuffers>();
            b->vertices = xyz.data(), b->vertex_count = 4;
            b->indices = idx.data(), b->triangle_count = 2;
            b->normals = nrm.data();
            m.buffers = b;
        } else {
            for (std::size_t i = 0; i < 4; ++i) {
                m.vertices.push_back({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
                m.normals.push_back({nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]});
            }
            m.faces = {{0, 1, 2}, {1, 3, 2}};
        }
        o.shape = m;
        d.objects.push_back(o);
        return compile(d);
    };
    const CompiledScene a = build(false), b = build(true);
    const TriangleSoA& ta = table_of<TriangleKind>(a.tables);
    const TriangleSoA& tb = table_of<TriangleKind>(b.tables);
    REQUIRE(ta.count == 2);
    REQUIRE(tb.count == 2);
    REQUIRE(tb.has_shading_normals());
    const auto same = [](const AlignedVector<float>& x, const AlignedVector<float>& y) {
        return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(float)) == 0;
    };
    CHECK(same(ta.v0_x, tb.v0_x));
    CHECK(same(ta.v1_y, tb.v1_y));
    CHECK(same(ta.v2_z, tb.v2_z));
    CHECK(same(ta.n0_x, tb.n0_x));
    CHECK(same(ta.n1_z, tb.n1_z));
    CHECK(same(ta.n2_y, tb.n2_y));
    CHECK(a.row_owner == b.row_owner);
    CHECK(ta.v1_x[0] != 0.0f);

    // An index past the buffer's vertices is refused, as for a JSON mesh.
    Description bad;
    bad.materials.push_back(MaterialDesc{});
    const std::vector<std::uint32_t> wrong{0, 1, 4};
    auto buf = std::make_shared<MeshBuffers>();
    buf->vertices = xyz.data(), buf->vertex_count = 4;
    buf->indices = wrong.data(), buf->triangle_count = 1;
    MeshDesc m;
    m.buffers = buf;
    ObjectDesc o;
    o.shape = m;
    bad.objects.push_back(o);
    CHECK_THROWS_AS(compile(bad), std::out_of_range);
}
