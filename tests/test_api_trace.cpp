// SPDX-License-Identifier: Apache-2.0
// tests/test_api_trace.cpp — camera_rays() (lanecast/render.hpp), SceneInfo's light table and
// per-object primitive counts, and `lanecast trace` on the public API (src/cli/trace_rays.hpp).
//
// What must stay true: camera_rays() writes bit for bit the rays the renderer casts (row order:
// generate_primary_rays, which the integrator's centre stream uses; packet order: the pixels of
// for_each_tile_pixel, as trace_workload orders them), also with a camera given per call; and
// the public-API trace gives exactly trace_workload's hits, sum t, sum prim and occluded on the
// same committed scene, at any thread count.
#include "lanecast/query.hpp"
#include "lanecast/render.hpp"
#include "lanecast/scene.hpp"
#include "lanecast/scene_json.hpp"

#include "src/api/scene_data.hpp"
#include "src/cli/trace_rays.hpp"
#include "src/render/camera.hpp"
#include "src/render/tile_order.hpp"
#include "src/render/trace_workload.hpp"
#include "tests/isa.hpp"

#include <doctest/doctest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

using namespace lanecast;

namespace {

Scene committed(const std::string& path, int width = 0, int height = 0) {
    LoadOptions o;
    o.width = width;
    o.height = height;
    Scene s = load_file(path, o);
    s.commit();
    return s;
}

// A tile's rays from camera_rays, at element stride `stride`.
struct TileRays {
    std::size_t stride;
    std::vector<float> org_x, org_y, org_z, dir_x, dir_y, dir_z, t_min, t_max;
    std::vector<std::uint32_t> pixel;
    TileRays(std::size_t n, std::size_t s) : stride(s) {
        for (auto* c : {&org_x, &org_y, &org_z, &dir_x, &dir_y, &dir_z, &t_min, &t_max}) c->assign(n * s, -7.0f);
        pixel.assign(n * s, 0xDEADBEEFu);
    }
    RayOutView view() {
        return {org_x.data(), org_y.data(), org_z.data(), dir_x.data(), dir_y.data(), dir_z.data(),
                t_min.data(), t_max.data(), pixel.data(), stride};
    }
};

bool same(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

// Checks ray k of `got` against the renderer's ray of pixel (x, y).
void check_ray(const TileRays& got, std::size_t k, const CameraBasis& cam, int x, int y, int width) {
    const std::size_t at = k * got.stride;
    const Vec3<float> o = camera_origin(cam);
    const Vec3<float> d = primary_direction(cam, x, y);
    INFO("ray " << k << " pixel " << x << ", " << y);
    CHECK(same(got.org_x[at], o.x));
    CHECK(same(got.org_y[at], o.y));
    CHECK(same(got.org_z[at], o.z));
    CHECK(same(got.dir_x[at], d.x));
    CHECK(same(got.dir_y[at], d.y));
    CHECK(same(got.dir_z[at], d.z));
    CHECK(got.t_min[at] == 0.0f);
    CHECK(got.t_max[at] == std::numeric_limits<float>::infinity());
    CHECK(got.pixel[at] == static_cast<std::uint32_t>(y * width + x));
}

const std::string kSource = LANECAST_SOURCE_DIR;

}  // namespace

TEST_CASE("api trace: camera_rays in row order are the renderer's primary rays, bit for bit") {
    const Scene scene = committed(kSource + "/scenes/showcase.json", 37, 21);
    const CompiledScene& c = scene.data().compiled;
    const CameraBasis cam = make_camera(c.camera, c.width, c.height);
    for (const Tile& tile : {Tile{0, 0, 37, 21}, Tile{8, 16, 8, 5}, Tile{35, 3, 2, 7}}) {
        const std::size_t n = static_cast<std::size_t>(tile.width) * static_cast<std::size_t>(tile.height);
        for (std::size_t stride : {std::size_t{1}, std::size_t{3}}) {
            TileRays got(n, stride);
            REQUIRE(camera_rays(scene, tile, got.view()) == Status::ok);
            RaySoA want;  // what the integrator's centre stream traces
            generate_primary_rays(cam, tile.x0, tile.y0, tile.width, tile.height, want);
            for (std::size_t k = 0; k < n; ++k) {
                const int x = tile.x0 + static_cast<int>(k % static_cast<std::size_t>(tile.width));
                const int y = tile.y0 + static_cast<int>(k / static_cast<std::size_t>(tile.width));
                check_ray(got, k, cam, x, y, c.width);
                CHECK(same(got.dir_x[k * stride], want.dir_x[k]));
                CHECK(same(got.dir_y[k * stride], want.dir_y[k]));
                CHECK(same(got.dir_z[k * stride], want.dir_z[k]));
                CHECK(same(got.org_x[k * stride], want.org_x[k]));
            }
            if (stride > 1) CHECK(got.dir_x[1] == -7.0f);  // between rays: not written
        }
    }
}

TEST_CASE("api trace: camera_rays in packet order follow for_each_tile_pixel; a per-call camera") {
    const Scene scene = committed(kSource + "/scenes/showcase.json", 30, 20);
    const CompiledScene& c = scene.data().compiled;
    Camera other;
    other.eye = {1, 2, -9};
    other.target = {0.5, 0, 0};
    other.up = {0.1, 1, 0};
    other.fov_y_degrees = 60;
    const CameraSpec other_spec{{1, 2, -9}, {0.5, 0, 0}, {0.1, 1, 0}, 60};
    for (const bool override_camera : {false, true}) {
        const CameraBasis cam = make_camera(override_camera ? other_spec : c.camera, c.width, c.height);
        for (const Tile& tile : {Tile{8, 8, 8, 8}, Tile{24, 16, 6, 4}, Tile{3, 1, 7, 3}}) {
            const std::size_t n = static_cast<std::size_t>(tile.width) * static_cast<std::size_t>(tile.height);
            TileRays got(n, 1);
            CameraRayOptions o;
            o.order = RayOrder::packets;
            if (override_camera) o.camera = other;
            REQUIRE(camera_rays(scene, tile, got.view(), o) == Status::ok);
            std::size_t k = 0;
            for_each_tile_pixel(tile.width, tile.height,
                                [&](int dx, int dy) { check_ray(got, k++, cam, tile.x0 + dx, tile.y0 + dy, c.width); });
            CHECK(k == n);
        }
    }
}

TEST_CASE("api trace: camera_rays refuses what it cannot write") {
    Scene uncommitted = load_file(kSource + "/scenes/showcase.json");
    TileRays r(64, 1);
    CHECK(camera_rays(uncommitted, {0, 0, 8, 8}, r.view()) == Status::not_committed);
    const Scene scene = committed(kSource + "/scenes/showcase.json", 16, 16);
    CHECK(camera_rays(scene, {12, 0, 8, 8}, r.view()) == Status::invalid_argument);  // past the right edge
    CHECK(camera_rays(scene, {0, 0, 0, 8}, r.view()) == Status::invalid_argument);
    RayOutView no_dir = r.view();
    no_dir.dir_y = nullptr;
    CHECK(camera_rays(scene, {0, 0, 8, 8}, no_dir) == Status::invalid_argument);
    RayOutView zero_stride = r.view();
    zero_stride.stride = 0;
    CHECK(camera_rays(scene, {0, 0, 8, 8}, zero_stride) == Status::invalid_argument);
    CameraRayOptions bad;
    bad.camera = Camera{{0, 0, 0}, {0, 0, 0}, {0, 1, 0}, 45};  // eye == target
    CHECK(camera_rays(scene, {0, 0, 8, 8}, r.view(), bad) == Status::invalid_argument);
    RayOutView bare = r.view();  // optional columns null: still fine
    bare.t_min = bare.t_max = nullptr;
    bare.pixel = nullptr;
    CHECK(camera_rays(scene, {8, 8, 8, 8}, bare) == Status::ok);
}

TEST_CASE("api trace: SceneInfo lists every light and each object's primitive count") {
    Scene s("counts");
    const std::vector<float> centers = {0, 0, 0, 3, 0, 0, 6, 0, 0};
    CHECK(s.add_spheres({{centers.data(), 3}, {}, 0.5f}) == 0);
    const std::vector<float> v = {0, 0, 2, 1, 0, 2, 0, 1, 2, 1, 1, 2};
    const std::vector<std::uint32_t> idx = {0, 1, 2, 1, 3, 2};
    MeshView mesh;
    mesh.vertices = {v.data(), 4};
    mesh.indices = idx.data();
    mesh.triangle_count = 2;
    CHECK(s.add_mesh(mesh) == 1);
    CHECK(s.add(Sphere{{0, 5, 0}, 1.0}) == 2);
    CHECK(s.add(Plane{{0, -3, 0}, {0, 1, 0}}) == 3);
    PointLight p;
    p.position = {1, 2, 3};
    DirectionalLight d;
    d.direction = {0, -1, 0};
    d.shadows = false;
    s.add_light(d);
    s.add_light(p);
    s.commit();
    const SceneInfo info = s.info();
    REQUIRE(info.object_primitives.size() == 4);
    CHECK(info.object_primitives[0] == 3);
    CHECK(info.object_primitives[1] == 2);
    CHECK(info.object_primitives[2] == 1);
    CHECK(info.object_primitives[3] == 1);
    REQUIRE(info.light_table.size() == 2);
    CHECK(info.light_table[0].kind == "directional");
    CHECK_FALSE(info.light_table[0].shadows);
    CHECK(info.light_table[0].direction.y < 0);
    CHECK(info.light_table[1].kind == "point");
    CHECK(info.light_table[1].position.x == 1.0);
    CHECK(info.light_table[1].position.y == 2.0);
    CHECK(info.light_table[1].position.z == 3.0);
    CHECK(info.light_table[1].shadows);
}

namespace {

void compare_with_trace_workload(const std::string& path, bool exact_prim) {
    INFO(path);
    const Scene scene = committed(path);
    test::for_each_isa([&](platform::Isa) {
    for (const bool shadow : {false, true})
        for (const int threads : {1, 3}) {
            INFO("shadow " << shadow << " threads " << threads);
            TraceOptions wo;
            wo.rays = shadow ? TraceRays::shadow : TraceRays::primary;
            wo.threads = threads;
            wo.repeat = 1;
            const TraceResult want = trace_workload(scene.data().compiled, wo);
            cli::TraceRunOptions o;
            o.shadow = shadow;
            o.threads = threads;
            o.repeat = 2;
            const cli::TraceRun got = cli::trace_rays(scene, o);
            CHECK(got.rays == want.rays);
            CHECK(got.hits == want.hits);
            CHECK(std::bit_cast<std::uint64_t>(got.sum_t) == std::bit_cast<std::uint64_t>(want.sum_t));
            if (exact_prim) CHECK(got.sum_prim == want.sum_prim);
            CHECK(got.occluded == want.occluded);
            CHECK(got.shadow_eps == want.shadow_eps);
            CHECK(got.seconds.size() == 2);
        }
    });
}

}  // namespace

TEST_CASE("api trace: the public-API trace gives trace_workload's W1 checksums exactly") {
    compare_with_trace_workload(kSource + "/scenes/bench/w1-sphere-grid.json", true);
    cli::TraceRunOptions o;
    o.repeat = 1;
    o.backend = Backend::scalar;
    const cli::TraceRun scalar = cli::trace_rays(committed(kSource + "/scenes/bench/w1-sphere-grid.json"), o);
    CHECK(scalar.hits == 1123680u);
    CHECK(scalar.sum_prim == 570955566u);  // docs/workloads.md's primID = k, sphere k = object k
}

TEST_CASE("api trace: the public-API trace gives trace_workload's W2 checksums exactly") {
    compare_with_trace_workload(std::string(LANECAST_WORKLOAD_DIR) + "/w2-random-spheres-64k.json", true);
}

TEST_CASE("api trace: a scene of mixed kinds traces as trace_workload (sum prim numbers objects)") {
    // showcase.json mixes planes, spheres and meshes: trace_workload's sum prim adds table rows
    // per kind, the public one numbers primitives across objects, so only it differs.
    compare_with_trace_workload(kSource + "/scenes/showcase.json", false);
}

TEST_CASE("api trace: a shadow trace without a point-like light is refused") {
    Scene s("no lights");
    s.add(Sphere{});
    DirectionalLight d;
    s.add_light(d);
    s.commit();
    cli::TraceRunOptions o;
    o.shadow = true;
    CHECK_THROWS_AS(cli::trace_rays(s, o), std::invalid_argument);
    o.shadow = false;
    CHECK(cli::trace_rays(s, o).rays == 640u * 480u);
}
