// SPDX-License-Identifier: Apache-2.0
// tests/test_tessellate.cpp — height fields, bicubic patches and smooth shading normals
// (src/geometry/tessellate.hpp, TriangleKind::normal): known answers on planar fields and
// patches, POV-Ray's image orientation, the Filip et al. error bound checked against the true
// patch (and a too-coarse grid shown to break it), interpolated normals closer to the true
// surface than flat ones, the (T^-1)^T rule for shading normals, and SIMD == scalar shading.
#include "scenes/generators/terrain.hpp"
#include "src/accel/brute_force.hpp"
#include "src/geometry/heightfield.hpp"
#include "src/geometry/tessellate.hpp"
#include "src/render/surface.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

using namespace lanecast;

namespace {

Vec3<double> unit(const Vec3<double>& v) { return v * (1.0 / std::sqrt(dot(v, v))); }

// A scene of one object given as JSON text (its "type" and fields), lit by one light.
CompiledScene scene_of(const std::string& object, const std::string& name = "test.json") {
    const std::string text = R"({"lanecast": 1, "camera": {"eye": [0.5, 3, -2], "target": [0.5, 0, 0.5]},
        "materials": {"m": {"color": [0.5, 0.5, 0.5]}}, "lights": [{"type": "point", "position": [0, 5, 0]}],
        "objects": [)" + object + "]}";
    return scene::compile(scene::parse_scene(text, name));
}

struct Traced {
    bool hit = false;
    Vec3<double> point, normal;
};
// One scalar ray through every primitive of s (brute force), with the shading normal there.
Traced trace(const CompiledScene& s, const Vec3<float>& o, const Vec3<float>& d) {
    const RayPacket<float> ray{o, d, 0.0f, 1e30f};
    HitPacket<float> h = no_hit(ray);
    closest_brute_force(s.tables, ray, h, [](auto) { return true; });
    Traced t;
    if (h.kind == kMissKind) return t;
    t.hit = true;
    const SurfacePacket<float> surf = surface_at(s.tables, ray, h);
    t.point = {surf.position.x, surf.position.y, surf.position.z};
    t.normal = {surf.normal.x, surf.normal.y, surf.normal.z};
    return t;
}

std::string heights_json(int width, int depth, double (*h)(double, double)) {
    std::string rows = "[";
    for (int j = 0; j < depth; ++j) {
        rows += j ? ", [" : "[";
        for (int i = 0; i < width; ++i) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%s%.17g", i ? ", " : "", h(double(i) / (width - 1), double(j) / (depth - 1)));
            rows += buf;
        }
        rows += "]";
    }
    return rows + "]";
}

// A plane whose heights on the 9 x 7 and 5 x 5 grids below are exact 16-bit codes k / 65535, so
// the grid path (soa/heightfield.hpp) holds them exactly and both paths trace the same plane.
constexpr double kRampX = 19664.0 / 65535.0, kRampZ = 6552.0 / 65535.0;
double ramp(double x, double z) { return (13107.0 + 19664.0 * x + 6552.0 * z) / 65535.0; }
constexpr const char* kMethods[] = {"grid", "mesh"};
// The rows a field compiled to: triangles (the mesh) or one HeightFieldKind row (the grid).
std::size_t field_rows(const CompiledScene& s, const std::string& method) {
    return method == "mesh" ? table_of<TriangleKind>(s.tables).count : table_of<HeightFieldKind>(s.tables).count;
}
double spherical_cap(double x, double z) { return std::sqrt(1 - (x - 0.5) * (x - 0.5) - (z - 0.5) * (z - 0.5)) - 0.5; }

// A bulging, twisted patch: no two rows alike, so every second partial is non-zero.
PatchPoints curved_patch() {
    PatchPoints p;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const double u = i / 3.0, v = j / 3.0;
            p[4 * j + i] = {u * 2 + 0.3 * v * v, std::sin(3 * u) * std::cos(2 * v) + (i == 1 && j == 2 ? 0.8 : 0.0),
                            v * 2 - 0.4 * u * v};
        }
    return p;
}

}  // namespace

TEST_CASE("height_field: a planar field is hit on its plane, with the plane's normal, flat or smooth, grid or mesh") {
    const Vec3<double> n = unit({-kRampX, 1, -kRampZ});
    for (const std::string method : kMethods)
    for (const std::string smooth : {"false", "true"}) {
        INFO("smooth ", smooth, ", method ", method);
        const CompiledScene s = scene_of(R"({"type": "height_field", "material": "m", "smooth": )" + smooth +
                                         R"(, "method": ")" + method + R"(", "heights": )" + heights_json(9, 7, ramp) + "}");
        CHECK(field_rows(s, method) == (method == "mesh" ? 2 * 8 * 6 : 1));
        std::mt19937 rng(41);
        std::uniform_real_distribution<float> u(0.001f, 0.9f);  // the slanted rays stay over the field
        for (int k = 0; k < 2000; ++k) {
            const float x = u(rng), z = u(rng);
            const Traced t = trace(s, {x, 2.0f, z}, {0.05f, -1.0f, 0.02f});
            REQUIRE(t.hit);
            CHECK(std::fabs(t.point.y - ramp(t.point.x, t.point.z)) <= 2e-6);
            CHECK(dot(t.normal, n) >= 1 - 1e-6);
        }
    }
}

TEST_CASE("height_field: water_level drops the cells lying wholly below it, grid or mesh") {
    // ramp is below 0.35 only near x = 0, z = 0: count the cells whose highest corner is below.
    int kept = 0;
    std::vector<bool> land;  // per cell, row-major
    for (int j = 0; j + 1 < 7; ++j)
        for (int i = 0; i + 1 < 9; ++i) {
            land.push_back(ramp((i + 1) / 8.0, (j + 1) / 6.0) >= 0.35);
            kept += land.back();
        }
    REQUIRE(kept < 48);
    REQUIRE(kept > 24);
    for (const std::string method : kMethods) {
        INFO("method ", method);
        const CompiledScene s = scene_of(R"({"type": "height_field", "material": "m", "water_level": 0.35, "method": ")" +
                                         method + R"(", "heights": )" + heights_json(9, 7, ramp) + "}");
        if (method == "mesh") CHECK(table_of<TriangleKind>(s.tables).count == std::size_t(2 * kept));
        // Straight down through every cell's centre: a hit exactly where the cell is land.
        for (int j = 0; j + 1 < 7; ++j)
            for (int i = 0; i + 1 < 9; ++i)
                CHECK(trace(s, {(i + 0.5f) / 8, 2.0f, (j + 0.5f) / 6}, {0, -1, 0}).hit == land[std::size_t(j * 8 + i)]);
    }
}

TEST_CASE("height_field: image rows run down the picture, the bottom row at z = 0 (POV-Ray)") {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lanecast_test_height_field";
    std::filesystem::create_directories(dir);
    {
        std::ofstream pgm(dir / "map.pgm");  // 3 x 2, top row bright
        pgm << "P2\n3 2\n255\n255 255 255\n0 51 102\n";
    }
    std::ofstream(dir / "scene.json") << R"({"lanecast": 1, "camera": {"eye": [0.5, 3, -2], "target": [0.5, 0, 0.5]},
        "materials": {"m": {"color": [1, 1, 1]}}, "lights": [{"type": "point", "position": [0, 5, 0]}],
        "objects": [{"type": "height_field", "image": "map.pgm", "material": "m"}]})";
    const CompiledScene s = scene::compile(scene::load_scene((dir / "scene.json").string()));
    // Straight down just inside the corners: z = 1 is the picture's top row (height 1).
    CHECK(trace(s, {0.001f, 2, 0.999f}, {0, -1, 0}).point.y == doctest::Approx(1.0).epsilon(1e-2));
    CHECK(trace(s, {0.001f, 2, 0.001f}, {0, -1, 0}).point.y == doctest::Approx(0.0).epsilon(1e-2));
    CHECK(trace(s, {0.999f, 2, 0.001f}, {0, -1, 0}).point.y == doctest::Approx(0.4).epsilon(1e-2));
    std::filesystem::remove_all(dir);
}

TEST_CASE("smooth normals: interpolated normals follow a spherical cap closer than flat ones") {
    // A cap of the unit sphere centred at (0.5, -0.5, 0.5) on a 12 x 12 grid.
    double (*const h)(double, double) = spherical_cap;
    double worst[2] = {0, 0}, mean[2] = {0, 0};
    int count = 0;
    for (int smooth = 0; smooth < 2; ++smooth) {
        const CompiledScene s = scene_of(R"({"type": "height_field", "material": "m", "smooth": )" +
                                         std::string(smooth ? "true" : "false") + R"(, "heights": )" + heights_json(12, 12, h) + "}");
        std::mt19937 rng(42);
        std::uniform_real_distribution<float> u(0.05f, 0.95f);
        count = 0;
        for (int k = 0; k < 3000; ++k) {
            const Traced t = trace(s, {u(rng), 2.0f, u(rng)}, {0, -1, 0});
            REQUIRE(t.hit);
            const Vec3<double> truth = unit(t.point - Vec3<double>{0.5, -0.5, 0.5});
            const double err = std::acos(std::min(1.0, dot(t.normal, truth)));
            worst[smooth] = std::max(worst[smooth], err);
            mean[smooth] += err;
            ++count;
        }
        mean[smooth] /= count;
    }
    INFO("flat mean ", mean[0], " worst ", worst[0], "; smooth mean ", mean[1], " worst ", worst[1]);
    CHECK(mean[1] < mean[0] / 4);
    CHECK(worst[1] < worst[0] / 2);
    CHECK(worst[1] < 0.04);  // radians
}

TEST_CASE("smooth normals: a non-uniformly scaled smooth field keeps them perpendicular ((T^-1)^T rule)") {
  for (const std::string method : kMethods) {
    INFO("method ", method);
    const std::string field = R"({"type": "height_field", "material": "m", "smooth": true, "method": ")" + method +
                              R"(", "heights": )" + heights_json(5, 5, ramp) +
                              R"(, "transform": [{"scale": [1, 3, 0.5]}, {"rotate": [0, 30, 0]}]})";
    const CompiledScene s = scene_of(field);
    // The transformed plane's tangents: T applied to the object tangents (1, sx, 0) and (0, sz, 1).
    const Affine3 m = then(Affine3::scale({1, 3, 0.5}), Affine3::rotate({0, 1, 0}, 30));
    const Vec3<double> t1 = unit(m.vector({1, kRampX, 0})), t2 = unit(m.vector({0, kRampZ, 1}));
    const Vec3<double> naive = unit(m.vector(unit({-kRampX, 1, -kRampZ})));
    CHECK(std::max(std::fabs(dot(naive, t1)), std::fabs(dot(naive, t2))) > 0.1);  // what T n would give
    int hits = 0;
    for (float a = 0.1f; a < 0.9f; a += 0.05f) {
        const Vec3<double> c = m.point({a, ramp(a, 0.5), 0.5});
        const Traced t = trace(s, {float(c.x), 5.0f, float(c.z)}, {0, -1, 0});
        if (!t.hit) continue;
        ++hits;
        CHECK(std::fabs(dot(t.normal, t1)) <= 1e-5);
        CHECK(std::fabs(dot(t.normal, t2)) <= 1e-5);
    }
    CHECK(hits > 10);
  }
}

TEST_CASE("bicubic_patch: points and partials of the Bernstein form") {
    const PatchPoints p = curved_patch();
    // Corners are interpolated; the partials match central differences.
    CHECK(dot(bezier_patch_point(p, 0, 0) - p[0], bezier_patch_point(p, 0, 0) - p[0]) == 0);
    CHECK(dot(bezier_patch_point(p, 1, 1) - p[15], bezier_patch_point(p, 1, 1) - p[15]) < 1e-28);
    const double u = 0.37, v = 0.61, e = 1e-6;
    Vec3<double> su, sv;
    bezier_patch_partials(p, u, v, su, sv);
    const Vec3<double> du = (bezier_patch_point(p, u + e, v) - bezier_patch_point(p, u - e, v)) * (0.5 / e);
    const Vec3<double> dv = (bezier_patch_point(p, u, v + e) - bezier_patch_point(p, u, v - e)) * (0.5 / e);
    CHECK(std::sqrt(dot(su - du, su - du)) < 1e-8);
    CHECK(std::sqrt(dot(sv - dv, sv - dv)) < 1e-8);
}

TEST_CASE("bicubic_patch: the triangles stay within the Filip et al. bound of the true patch; a coarse grid does not") {
    const PatchPoints p = curved_patch();
    const double tolerance = 2e-3;
    const std::array<int, 2> grid = bezier_patch_grid(p, tolerance, 1024);
    CHECK(bezier_patch_error_bound(p, grid[0], grid[1]) <= tolerance);
    // Points of the triangles at random barycentrics, against the patch at the same (u, v).
    const auto worst_error = [&](int nu, int nv) {
        const TessellatedMesh m = bezier_patch_mesh(p, nu, nv, false);
        std::mt19937 rng(43);
        std::uniform_real_distribution<double> r(0, 1);
        double worst = 0;
        for (const Face& f : m.faces)
            for (int k = 0; k < 20; ++k) {
                double b1 = r(rng), b2 = r(rng);
                if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
                const double b0 = 1 - b1 - b2;
                const auto uv = [&](std::int32_t id, int axis) {
                    return axis == 0 ? double(id % (nu + 1)) / nu : double(id / (nu + 1)) / nv;
                };
                const double u = b0 * uv(f[0], 0) + b1 * uv(f[1], 0) + b2 * uv(f[2], 0);
                const double v = b0 * uv(f[0], 1) + b1 * uv(f[1], 1) + b2 * uv(f[2], 1);
                const Vec3<double> on_triangle = m.vertices[f[0]] * b0 + m.vertices[f[1]] * b1 + m.vertices[f[2]] * b2;
                const Vec3<double> d = on_triangle - bezier_patch_point(p, u, v);
                worst = std::max(worst, std::sqrt(dot(d, d)));
            }
        return worst;
    };
    const double fine = worst_error(grid[0], grid[1]);
    INFO("grid ", grid[0], " x ", grid[1], ": worst ", fine);
    CHECK(fine <= tolerance);
    CHECK(fine > tolerance / 100);  // the bound is not wildly loose
    // The naive single cell breaks the tolerance (and so would any fixed small grid on this patch).
    CHECK(worst_error(1, 1) > 10 * tolerance);
    CHECK(bezier_patch_error_bound(p, 1, 1) >= worst_error(1, 1));
    CHECK_THROWS_AS(bezier_patch_grid(p, 1e-9, 1024), std::invalid_argument);
}

TEST_CASE("bicubic_patch: a planar patch is hit on its plane with the plane's normal; curved hits lie on the patch") {
    // Control points on the plane y = 0.5 x + 0.25 z + 1, unevenly spaced.
    std::string pts;
    PatchPoints planar;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const double x = i + 0.2 * j * j, z = j + 0.1 * i * i;
            planar[4 * j + i] = {x, 0.5 * x + 0.25 * z + 1, z};
            char buf[96];
            std::snprintf(buf, sizeof buf, "%s[%.17g, %.17g, %.17g]", pts.empty() ? "" : ", ", x, 0.5 * x + 0.25 * z + 1, z);
            pts += buf;
        }
    const CompiledScene s = scene_of(R"({"type": "bicubic_patch", "material": "m", "subdivisions": [5, 3], "points": [)" + pts + "]}");
    CHECK(table_of<TriangleKind>(s.tables).count == 2 * 5 * 3);
    const Vec3<double> n = unit({-0.5, 1, -0.25});
    int hits = 0;
    for (double x = 0.5; x < 3; x += 0.25)
        for (double z = 0.5; z < 3; z += 0.25) {
            const Traced t = trace(s, {float(x), 10.0f, float(z)}, {0, -1, 0});
            if (!t.hit) continue;
            ++hits;
            CHECK(std::fabs(t.point.y - (0.5 * t.point.x + 0.25 * t.point.z + 1)) <= 1e-5);
            CHECK(std::fabs(dot(t.normal, n)) >= 1 - 1e-6);
        }
    CHECK(hits > 50);
}

TEST_CASE("smooth shading normals: the SIMD surface pass equals the scalar one bit for bit") {
    const CompiledScene s = scene_of(R"({"type": "bicubic_patch", "material": "m", "tolerance": 0.01, "points": [
        [0,0,0],[1,0,0],[2,0,0],[3,0,0], [0,1,1],[1,2,1],[2,2,1],[3,1,1], [0,1,2],[1,2,2],[2,2,2],[3,1,2],
        [0,0,3],[1,0,3],[2,0,3],[3,0,3]]})");
    REQUIRE(table_of<TriangleKind>(s.tables).has_shading_normals());
    std::mt19937 rng(44);
    std::uniform_real_distribution<float> u(-0.2f, 3.2f);
    RaySoA rays;
    rays.resize(4096);
    for (std::size_t i = 0; i < rays.count; ++i) rays.set(i, {u(rng), 4.0f, u(rng)}, normalize(Vec3<float>{u(rng) * 0.1f, -1, u(rng) * 0.1f}), 0, 1e30f);
    int hits = 0, mismatches = 0;
    for (std::size_t i = 0; i < rays.count; i += simd::kWidth) {
        const RayPacket<simd::floatv> rv = load_rays<simd::floatv>(rays, i);
        HitPacket<simd::floatv> hv = no_hit(rv);
        closest_brute_force(s.tables, rv, hv, [](auto) { return true; });
        const SurfacePacket<simd::floatv> sv = surface_at(s.tables, rv, hv);
        alignas(32) float nx[8], ny[8], nz[8];
        sv.normal.x.store_aligned(nx), sv.normal.y.store_aligned(ny), sv.normal.z.store_aligned(nz);
        for (std::size_t l = 0; l < simd::kWidth; ++l) {
            const RayPacket<float> r = load_rays<float>(rays, i + l);
            HitPacket<float> h = no_hit(r);
            closest_brute_force(s.tables, r, h, [](auto) { return true; });
            if (h.kind == kMissKind) continue;
            ++hits;
            const SurfacePacket<float> sf = surface_at(s.tables, r, h);
            mismatches += std::memcmp(&sf.normal.x, &nx[l], 4) != 0 || std::memcmp(&sf.normal.y, &ny[l], 4) != 0 ||
                          std::memcmp(&sf.normal.z, &nz[l], 4) != 0;
        }
    }
    CHECK(hits > 2000);
    CHECK(mismatches == 0);
}

TEST_CASE("scenes/terrain.pgm is the map make_terrain writes") {
    std::ifstream in(std::string(LANECAST_SOURCE_DIR) + "/scenes/terrain.pgm", std::ios::binary);
    REQUIRE(in);
    const std::string committed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(committed == generators::terrain_pgm(generators::kTerrainSide));
}

TEST_CASE("triangles: explicit vertex normals are interpolated with the hit's barycentrics; smooth computes them") {
    // One triangle in z = 1 with three different corner normals.
    const CompiledScene s = scene_of(R"({"type": "triangles", "material": "m",
        "vertices": [[0, 0, 1], [2, 0, 1], [0, 2, 1]], "faces": [[0, 1, 2]],
        "normals": [[0, 0, -1], [1, 0, -1], [0, 1, -1]]})");
    const Vec3<double> n0 = unit({0, 0, -1}), n1 = unit({1, 0, -1}), n2 = unit({0, 1, -1});
    for (const auto& [x, y] : {std::pair{0.2, 0.3}, std::pair{1.0, 0.5}, std::pair{0.1, 1.7}}) {
        const Traced t = trace(s, {float(x), float(y), -3.0f}, {0, 0, 1});
        REQUIRE(t.hit);
        const double u = x / 2, v = y / 2;  // barycentric weights of v1 and v2
        const Vec3<double> want = unit(n0 * (1 - u - v) + n1 * u + n2 * v);
        CHECK(dot(t.normal, want) >= 1 - 1e-6);
    }
    // "smooth": a square of two triangles folded along its diagonal: at the shared vertices the
    // normal is the area-weighted mean of both faces, so a hit near the fold sees neither face's.
    const CompiledScene folded = scene_of(R"({"type": "triangles", "material": "m", "smooth": true,
        "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0.5], [0, 1, 0]], "faces": [[0, 1, 2], [0, 2, 3]]})");
    const Traced f = trace(folded, {0.52f, 0.5f, -3.0f}, {0, 0, 1});
    REQUIRE(f.hit);
    const Vec3<double> face0 = unit(cross(Vec3<double>{1, 0, 0}, Vec3<double>{1, 1, 0.5}));
    const Vec3<double> face1 = unit(cross(Vec3<double>{1, 1, 0.5}, Vec3<double>{0, 1, 0}));
    CHECK(std::fabs(dot(f.normal, face0)) < 1 - 1e-3);
    CHECK(std::fabs(dot(f.normal, face1)) < 1 - 1e-3);
    CHECK(std::fabs(dot(f.normal, unit(face0 + face1))) > 1 - 1e-2);
}

TEST_CASE("mesh: smooth uses the file's vertex normals when it has them, and computes them when not") {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lanecast_test_smooth_mesh";
    std::filesystem::create_directories(dir);
    // One triangle in z = 1 whose file normals all lean to +x (not the face normal -z).
    std::ofstream(dir / "with.obj") << "v 0 0 1\nv 2 0 1\nv 0 2 1\nvn 1 0 -1\nvn 1 0 -1\nvn 1 0 -1\nf 1//1 2//2 3//3\n";
    std::ofstream(dir / "without.obj") << "v 0 0 1\nv 2 0 1\nv 0 2 1\nf 1 2 3\n";
    const auto normal_of = [&](const char* file) {
        std::ofstream(dir / "scene.json") << R"({"lanecast": 1, "camera": {"eye": [0, 0, -3], "target": [0, 0, 0]},
            "materials": {"m": {"color": [1, 1, 1]}}, "lights": [{"type": "point", "position": [0, 5, 0]}],
            "objects": [{"type": "mesh", "file": ")" + std::string(file) + R"(", "smooth": true, "material": "m",
                         "transform": [{"scale": [2, 1, 1]}]}]})";
        const CompiledScene s = scene::compile(scene::load_scene((dir / "scene.json").string()));
        const Traced t = trace(s, {0.8f, 0.4f, -3.0f}, {0, 0, 1});
        REQUIRE(t.hit);
        return t.normal;
    };
    // The file's (1, 0, -1) under scale (2, 1, 1) becomes (1/2, 0, -1) by (T^-1)^T.
    CHECK(dot(normal_of("with.obj"), unit({0.5, 0, -1})) >= 1 - 1e-6);
    CHECK(dot(normal_of("without.obj"), Vec3<double>{0, 0, -1}) >= 1 - 1e-6);
    std::filesystem::remove_all(dir);
}
