// SPDX-License-Identifier: Apache-2.0
// tests/consumer/main.cpp — an embedder's program, built against an installed lanecast.
//
// Uses only <lanecast/...> headers. Builds a scene in code (a thousand spheres from its own
// arrays, a mesh from its own vertex and index buffers, a torus), commits it, and casts a
// million seeded random rays from four threads of its own at once, each with its own
// QueryScratch. The hits must be bit-identical to the scalar backend's and to those of the same
// scene written as JSON text and loaded with load_json (object ids mapped: the JSON scene has
// one object per sphere). Then it renders a tile into its own buffer (the same pixels from both
// scenes). lanecast must start no thread the program did not ask for: the thread count of the
// process (/proc/self/task) is the same after commit, queries and render as at the start.
// Exits 1 with a message per mismatch; docs/embedding.md walks through the same calls.
#include <lanecast/lanecast.hpp>
#include <lanecast/scene_json.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

int failures = 0;

void fail(const std::string& message) {
    std::fprintf(stderr, "consumer: FAIL: %s\n", message.c_str());
    ++failures;
}

// Threads of this process now.
std::size_t thread_count() {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator("/proc/self/task")) ++n;
    return n;
}

void expect_threads(std::size_t expected, const char* after) {
    const std::size_t now = thread_count();
    if (now != expected)
        fail(std::string("after ") + after + ": " + std::to_string(now) + " threads, expected " +
             std::to_string(expected) + " (lanecast started threads nobody asked for)");
}

// The geometry, in the program's own arrays.
struct Geometry {
    std::vector<float> centers, radii;     // 1000 spheres
    std::vector<float> vertices;           // a 17 x 17 grid of vertices: a wavy floor
    std::vector<std::uint32_t> indices;    // 2 triangles per cell
    std::size_t vertex_count = 0, triangle_count = 0;
};

Geometry make_geometry() {
    Geometry g;
    std::mt19937 rng(2021);
    std::uniform_real_distribution<float> pos(-10.0f, 10.0f), rad(0.2f, 0.7f);
    for (int i = 0; i < 1000; ++i) {
        for (int k = 0; k < 3; ++k) g.centers.push_back(pos(rng));
        g.radii.push_back(rad(rng));
    }
    const int n = 16;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float x = -12.0f + 24.0f * static_cast<float>(i) / n;
            const float z = -12.0f + 24.0f * static_cast<float>(j) / n;
            g.vertices.insert(g.vertices.end(), {x, -11.0f + 0.5f * std::sin(x) * std::cos(z), z});
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::uint32_t a = static_cast<std::uint32_t>(j * (n + 1) + i), b = a + 1,
                                c = a + static_cast<std::uint32_t>(n + 1), d = c + 1;
            g.indices.insert(g.indices.end(), {a, c, b, b, c, d});
        }
    g.vertex_count = g.vertices.size() / 3;
    g.triangle_count = g.indices.size() / 3;
    return g;
}

void set_common(lanecast::Scene& scene) {
    lanecast::Camera camera;
    camera.eye = {0, 4, -30};
    camera.target = {0, 0, 0};
    camera.fov_y_degrees = 45;
    scene.set_camera(camera);
    lanecast::RenderSettings settings;
    settings.width = 64;
    settings.height = 48;
    scene.set_render_settings(settings);
    lanecast::PointLight light;
    light.position = {20, 20, -20};
    scene.add_light(light);
}

lanecast::Scene build_in_code(const Geometry& g) {
    lanecast::Scene scene("consumer");
    set_common(scene);
    lanecast::Material m;
    m.name = "m";
    m.color = {0.8, 0.7, 0.6};
    lanecast::ObjectOptions o;
    o.material = scene.add_material(m);

    lanecast::SpheresView spheres;
    spheres.centers = {g.centers.data(), g.radii.size(), 3 * sizeof(float)};
    spheres.radii = {g.radii.data(), g.radii.size(), sizeof(float)};
    if (scene.add_spheres(spheres, o) != 0) fail("add_spheres did not return object 0");

    lanecast::MeshView mesh;
    mesh.vertices = {g.vertices.data(), g.vertex_count, 3 * sizeof(float)};
    mesh.indices = g.indices.data();
    mesh.triangle_count = g.triangle_count;
    if (scene.add_mesh(mesh, o) != 1) fail("add_mesh did not return object 1");

    lanecast::ObjectOptions torus_options = o;
    torus_options.transform = lanecast::Transform::rotate_x(30).then(lanecast::Transform::translate({0, 2, 0}));
    if (scene.add(lanecast::Torus{4.0, 1.0}, torus_options) != 2) fail("add(Torus) did not return object 2");
    return scene;
}

// %.17g of a float's double value reads back as exactly that float.
std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string as_json(const Geometry& g) {
    std::string s = "{\"lanecast\": 1, \"image\": {\"width\": 64, \"height\": 48},\n"
                    " \"camera\": {\"eye\": [0, 4, -30], \"target\": [0, 0, 0], \"fov\": 45},\n"
                    " \"materials\": {\"m\": {\"color\": [0.8, 0.7, 0.6]}},\n"
                    " \"lights\": [{\"type\": \"point\", \"position\": [20, 20, -20]}],\n"
                    " \"objects\": [\n";
    for (std::size_t i = 0; i < g.radii.size(); ++i)
        s += "  {\"type\": \"sphere\", \"center\": [" + num(g.centers[3 * i]) + ", " + num(g.centers[3 * i + 1]) + ", " +
             num(g.centers[3 * i + 2]) + "], \"radius\": " + num(g.radii[i]) + ", \"material\": \"m\"},\n";
    s += "  {\"type\": \"triangles\", \"material\": \"m\", \"vertices\": [";
    for (std::size_t i = 0; i < g.vertex_count; ++i)
        s += std::string(i ? ", " : "") + "[" + num(g.vertices[3 * i]) + ", " + num(g.vertices[3 * i + 1]) + ", " +
             num(g.vertices[3 * i + 2]) + "]";
    s += "],\n   \"faces\": [";
    for (std::size_t k = 0; k < g.triangle_count; ++k)
        s += std::string(k ? ", " : "") + "[" + std::to_string(g.indices[3 * k]) + ", " +
             std::to_string(g.indices[3 * k + 1]) + ", " + std::to_string(g.indices[3 * k + 2]) + "]";
    s += "]},\n  {\"type\": \"torus\", \"major\": 4, \"minor\": 1, \"material\": \"m\",\n"
         "   \"transform\": [{\"rotate\": [30, 0, 0]}, {\"translate\": [0, 2, 0]}]}\n ]}\n";
    return s;
}

// A stream of rays (SoA) and the columns of its hits.
struct Rays {
    std::vector<float> ox, oy, oz, dx, dy, dz;
    lanecast::RayView view(std::size_t first, std::size_t count) const {
        lanecast::RayView r;
        r.org_x = ox.data() + first;
        r.org_y = oy.data() + first;
        r.org_z = oz.data() + first;
        r.dir_x = dx.data() + first;
        r.dir_y = dy.data() + first;
        r.dir_z = dz.data() + first;
        r.count = count;
        return r;
    }
};

Rays make_rays(std::size_t n) {
    Rays r;
    std::mt19937 rng(21);
    std::uniform_real_distribution<float> from(-25.0f, 25.0f), to(-9.0f, 9.0f);
    for (auto* v : {&r.ox, &r.oy, &r.oz, &r.dx, &r.dy, &r.dz}) v->resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        r.ox[i] = from(rng), r.oy[i] = from(rng), r.oz[i] = from(rng);
        // Aimed at the middle of the scene, so most rays hit something.
        r.dx[i] = to(rng) - r.ox[i], r.dy[i] = to(rng) - r.oy[i], r.dz[i] = to(rng) - r.oz[i];
    }
    return r;
}

struct Hits {
    std::vector<float> t, u, v, nx, ny, nz;
    std::vector<lanecast::ObjectId> object;
    std::vector<std::uint32_t> primitive;
    explicit Hits(std::size_t n) : t(n), u(n), v(n), nx(n), ny(n), nz(n), object(n), primitive(n) {}
    lanecast::HitView view(std::size_t first) {
        lanecast::HitView h;
        h.t = t.data() + first;
        h.object = object.data() + first;
        h.primitive = primitive.data() + first;
        h.u = u.data() + first;
        h.v = v.data() + first;
        h.ng_x = nx.data() + first;
        h.ng_y = ny.data() + first;
        h.ng_z = nz.data() + first;
        return h;
    }
};

bool same_bits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

// Hits `b` against the reference `a`; map_object turns a's (object, primitive) into b's.
template <class Map>
void compare(const char* what, const Hits& a, const Hits& b, Map map_object) {
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < a.t.size(); ++i) {
        auto [object, primitive] = map_object(a.object[i], a.primitive[i]);
        const bool same = same_bits(a.t[i], b.t[i]) && same_bits(a.u[i], b.u[i]) && same_bits(a.v[i], b.v[i]) &&
                          same_bits(a.nx[i], b.nx[i]) && same_bits(a.ny[i], b.ny[i]) && same_bits(a.nz[i], b.nz[i]) &&
                          object == b.object[i] && primitive == b.primitive[i];
        if (!same && mismatches++ < 5) {
            char buf[256];
            std::snprintf(buf, sizeof buf, "%s: ray %zu: t %.9g object %u primitive %u u %.9g v %.9g, expected t %.9g object %u primitive %u u %.9g v %.9g",
                          what, i, b.t[i], b.object[i], b.primitive[i], b.u[i], b.v[i], a.t[i], object, primitive, a.u[i], a.v[i]);
            fail(buf);
        }
    }
    if (mismatches) fail(std::string(what) + ": " + std::to_string(mismatches) + " rays differ");
}

lanecast::Status check(lanecast::Status s, const char* what) {
    if (s != lanecast::Status::ok) fail(std::string(what) + ": " + lanecast::status_name(s));
    return s;
}

int run() {
    const std::size_t threads_at_start = thread_count();
    std::printf("consumer: lanecast %s (headers %s), SIMD: %s\n", lanecast::version(), LANECAST_VERSION_STRING,
                lanecast::simd_isa());
    if (std::string(lanecast::version()) != LANECAST_VERSION_STRING) fail("library and header versions differ");
    const lanecast::Backend fast = lanecast::simd_supported() ? lanecast::Backend::simd : lanecast::Backend::scalar;

    const Geometry g = make_geometry();
    lanecast::Scene scene = build_in_code(g);
    scene.commit();
    expect_threads(threads_at_start, "commit");
    if (scene.object_count() != 3) fail("object_count " + std::to_string(scene.object_count()) + ", expected 3");

    // A million rays from four threads at once, each with its own scratch.
    const std::size_t n = 1000000, parts = 4;
    const Rays rays = make_rays(n);
    Hits hits(n);
    {
        std::vector<std::thread> workers;
        std::vector<lanecast::Status> status(parts, lanecast::Status::ok);
        for (std::size_t p = 0; p < parts; ++p)
            workers.emplace_back([&, p] {
                lanecast::QueryScratch scratch;
                lanecast::QueryOptions options;
                options.backend = fast;
                options.scratch = &scratch;
                const std::size_t first = p * n / parts, last = (p + 1) * n / parts;
                status[p] = lanecast::intersect(scene, rays.view(first, last - first), hits.view(first), options);
            });
        for (auto& w : workers) w.join();
        for (auto s : status) check(s, "intersect from four threads");
    }
    expect_threads(threads_at_start, "the four query threads joined");
    std::size_t hit_count = 0, sphere_hits = 0, mesh_hits = 0, torus_hits = 0;
    for (std::size_t i = 0; i < n; ++i) {
        hit_count += hits.object[i] != lanecast::kNoObject;
        sphere_hits += hits.object[i] == 0;
        mesh_hits += hits.object[i] == 1;
        torus_hits += hits.object[i] == 2;
    }
    std::printf("consumer: %zu of %zu rays hit (spheres %zu, mesh %zu, torus %zu)\n", hit_count, n, sphere_hits,
                mesh_hits, torus_hits);
    if (sphere_hits < n / 10 || mesh_hits < n / 100 || torus_hits < n / 1000)
        fail("too few hits on some object: the rays do not test it");

    // The scalar backend on the caller's thread, without a scratch: the same bits.
    Hits scalar(n);
    lanecast::QueryOptions scalar_options;
    scalar_options.backend = lanecast::Backend::scalar;
    check(lanecast::intersect(scene, rays.view(0, n), scalar.view(0), scalar_options), "intersect (scalar)");
    compare("scalar backend", hits, scalar, [](lanecast::ObjectId o, std::uint32_t p) { return std::pair{o, p}; });

    // The same scene as JSON text: sphere i is object i there, the mesh 1000, the torus 1001.
    lanecast::Scene from_json = lanecast::load_json(as_json(g), "consumer.json");
    from_json.commit();
    expect_threads(threads_at_start, "load_json and commit");
    Hits json_hits(n);
    lanecast::QueryOptions json_options;
    json_options.backend = fast;
    check(lanecast::intersect(from_json, rays.view(0, n), json_hits.view(0), json_options), "intersect (JSON scene)");
    const auto spheres = static_cast<lanecast::ObjectId>(g.radii.size());
    compare("scene loaded from JSON", hits, json_hits, [spheres](lanecast::ObjectId o, std::uint32_t p) {
        if (o == 0) return std::pair{static_cast<lanecast::ObjectId>(p), std::uint32_t{0}};
        if (o == lanecast::kNoObject) return std::pair{o, p};
        return std::pair{spheres + o - 1, p};
    });

    // A tile into the program's own buffer, from both scenes: the same pixels, not all black.
    const lanecast::Tile tile{8, 8, 40, 30};
    std::vector<float> pixels(tile.width * tile.height * 3, -1.0f), json_pixels(pixels.size(), -1.0f);
    lanecast::RenderScratch render_scratch;
    for (auto [target, s] : {std::pair{&pixels, &scene}, std::pair{&json_pixels, &from_json}}) {
        lanecast::ImageView out;
        out.data = target->data();
        out.row_stride = tile.width * lanecast::bytes_per_pixel(lanecast::PixelFormat::rgb_f32);
        out.format = lanecast::PixelFormat::rgb_f32;
        out.origin_x = tile.x0;
        out.origin_y = tile.y0;
        lanecast::TileOptions options;
        options.backend = fast;
        check(lanecast::render_tile(*s, tile, out, render_scratch, options), "render_tile");
    }
    expect_threads(threads_at_start, "render_tile");
    std::size_t lit = 0, unwritten = 0;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        lit += pixels[i] > 0.0f;
        unwritten += pixels[i] < 0.0f;
        if (!same_bits(pixels[i], json_pixels[i])) {
            fail("tile pixel component " + std::to_string(i) + " differs between the scene built in code and from JSON");
            break;
        }
    }
    if (unwritten) fail("render_tile left " + std::to_string(unwritten) + " pixel components unwritten");
    if (lit < pixels.size() / 10) fail("the tile is nearly black: " + std::to_string(lit) + " lit components");

    if (failures) {
        std::fprintf(stderr, "consumer: %d check(s) failed\n", failures);
        return 1;
    }
    std::printf("consumer: all checks passed\n");
    return 0;
}

}  // namespace

int main() {
    try {
        return run();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "consumer: FAIL: exception: %s\n", e.what());
        return 1;
    }
}
