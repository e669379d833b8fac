// SPDX-License-Identifier: Apache-2.0
// tests/test_heightfield.cpp — height fields walked on their grid (src/geometry/heightfield.hpp,
// soa/heightfield.hpp, src/shapes/heightfield.*): the grid's quantisation and hierarchy, known
// answers (from above, from below, from inside the box, along the axes, t ranges), SIMD equals
// scalar bit for bit (hits, contract, occlusion, flat and smooth normals) on a rough sheared
// field with holes, and the grid against the mesh path on the same heights (hits, t, normals).
// The 16384 x 16384 map: test_heightfield_large.cpp.
#include "scenes/generators/terrain.hpp"
#include "src/accel/brute_force.hpp"
#include "src/geometry/heightfield.hpp"
#include "src/geometry/registry.hpp"
#include "src/render/surface.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "tests/lane_types.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace lanecast;
using namespace lanecast::test;

namespace {

constexpr std::int32_t kField = kind_id<HeightFieldKind>;

// The island terrain of make_terrain on a side x side grid, as heights k / 65535.
std::vector<double> terrain(int side) {
    const std::vector<std::uint16_t> q = generators::terrain_heights(side);
    std::vector<double> h(q.size());
    for (std::size_t k = 0; k < q.size(); ++k) h[k] = q[k] / 65535.0;
    return h;
}

HeightFieldSoA table_of(const std::shared_ptr<const HeightGrid>& g, const Affine3& m = Affine3::identity()) {
    HeightFieldSoA t;
    t.resize(1);
    t.set(0, height_field_row(g, m), 0);
    return t;
}

template <class V>
RayPacket<V> ray_of(Vec3<double> o, Vec3<double> d, double t_min = 0.0, double t_max = 1e30) {
    return {{V(float(o.x)), V(float(o.y)), V(float(o.z))}, {V(float(d.x)), V(float(d.y)), V(float(d.z))}, V(float(t_min)),
            V(float(t_max))};
}
// t of the hit of one ray (every lane the same), -1 for a miss.
template <class V>
double t_of(const HeightFieldSoA& s, const RayPacket<V>& ray) {
    HitPacket<V> h = no_hit(ray);
    HeightFieldKind::intersect(s, 0, kField, ray, h);
    return simd::all(hit_lanes(h)) ? double(simd::get(h.t, 0)) : -1.0;
}

// A sheared, scaled, rotated placement far from the origin.
Affine3 sheared() {
    return then(Affine3::from_rows({3, 0.4, 0, -1, 0.2, 0.8, 0.1, 0, 0, 0.3, 2.5, 0.5}), Affine3::translate({40, -7, 25}));
}

}  // namespace

TEST_CASE("height_field grid: 16-bit samples, exact for image codes, spread over other ranges; the hierarchy bounds its cells") {
    // Codes k / 65535 are kept exactly.
    const std::vector<double> h = terrain(33);
    const auto g = make_height_grid(h, 33, 33, -1.0 / 0.0, false);
    CHECK(g->y_lo == 0);
    for (std::size_t k = 0; k < h.size(); ++k) REQUIRE(g->samples[k] / 65535.0 == h[k]);
    CHECK(g->top_level == 5);
    // Every node's [min, max] holds the samples of its cells, edges included, and is attained.
    for (int level = 1; level <= g->top_level; ++level) {
        const int row = g->level_row[std::size_t(level)], span = 1 << level;
        for (int nz = 0; nz * span < 32; ++nz)
            for (int nx = 0; nx < row; ++nx) {
                const std::size_t node = std::size_t(g->level_begin[std::size_t(level)] + nz * row + nx);
                int lo = 65535, hi = 0;
                for (int z = nz * span; z <= std::min(nz * span + span, 32); ++z)
                    for (int x = nx * span; x <= std::min(nx * span + span, 32); ++x)
                        lo = std::min<int>(lo, g->samples[std::size_t(z * 33 + x)]), hi = std::max<int>(hi, g->samples[std::size_t(z * 33 + x)]);
                REQUIRE(g->mip[2 * node] == lo);
                REQUIRE(g->mip[2 * node + 1] == hi);
            }
    }
    // Heights outside [0, 1] are spread over their range: the lowest is code 0, the highest 65535.
    const auto wide = make_height_grid(std::vector<double>{-3, 1, 2, 7}, 2, 2, 0.5, true);
    CHECK(wide->samples[0] == 0);
    CHECK(wide->samples[3] == 65535);
    CHECK(grid_height(*wide, wide->samples[1]) == doctest::Approx(1).epsilon(1e-4));
    CHECK(wide->water == doctest::Approx((0.5 + 3) / 10 * 65535).epsilon(1e-6));
    CHECK_THROWS_AS(make_height_grid(std::vector<double>{0, 1, 2}, 3, 1, 0, false), std::invalid_argument);
    CHECK_THROWS_AS(make_height_grid(std::vector<double>{0, 1, 2, 1.0 / 0.0}, 2, 2, 0, false), std::invalid_argument);
}

TEST_CASE_TEMPLATE("height_field grid: known answers from above, below and inside, along the axes, within t ranges", V,
                   float, simd::floatv, simd::floatv_pair) {
    // The plane y = 0.2 + 0.3 x + 0.1 z on a 17 x 9 grid (codes chosen so that it is exact).
    const int w = 17, dpt = 9;
    std::vector<double> h;
    for (int j = 0; j < dpt; ++j)
        for (int i = 0; i < w; ++i) h.push_back((13107.0 + 1229.0 * i + 819.0 * j) / 65535.0);
    const auto plane = [&](double x, double z) { return (13107.0 + 1229.0 * 16 * x + 819.0 * 8 * z) / 65535.0; };
    const HeightFieldSoA s = table_of(make_height_grid(h, w, dpt, -1.0 / 0.0, false));
    const double eps = 1e-5;
    // Straight down, straight up (from below the surface), inside the box.
    CHECK(t_of(s, ray_of<V>({0.3, 2, 0.6}, {0, -1, 0})) == doctest::Approx(2 - plane(0.3, 0.6)).epsilon(eps));
    CHECK(t_of(s, ray_of<V>({0.3, -1, 0.6}, {0, 1, 0})) == doctest::Approx(1 + plane(0.3, 0.6)).epsilon(eps));
    CHECK(t_of(s, ray_of<V>({0.7, 0.6, 0.2}, {0, -1, 0})) == doctest::Approx(0.6 - plane(0.7, 0.2)).epsilon(eps));
    // Slanted, across many cells, each way along x and z.
    for (const double sx : {1.0, -1.0})
        for (const double sz : {1.0, -1.0}) {
            const Vec3<double> p{0.5, plane(0.5, 0.5), 0.5}, d{0.6 * sx, -0.05, 0.35 * sz};
            const Vec3<double> o = p - d * 0.8;
            CHECK(t_of(s, ray_of<V>(o, d)) == doctest::Approx(0.8).epsilon(1e-4));
        }
    // Along the grid's axes (d.x = 0 or d.z = 0), grazing down the slope.
    CHECK(t_of(s, ray_of<V>({0.25, 1.0, -0.5}, {0, -0.5, 1})) > 0);
    CHECK(t_of(s, ray_of<V>({-0.5, 1.0, 0.25}, {1, -0.6, 0})) > 0);
    // Parallel to the surface above it, away from it, off the field, and cut by t ranges.
    CHECK(t_of(s, ray_of<V>({-1, 2, 0.5}, {1, 0.3, 0})) == -1);
    CHECK(t_of(s, ray_of<V>({0.3, 2, 0.6}, {0, 1, 0})) == -1);
    CHECK(t_of(s, ray_of<V>({1.5, 2, 0.6}, {0, -1, 0})) == -1);
    CHECK(t_of(s, ray_of<V>({0.3, 2, 0.6}, {0, -1, 0}, 0, 1.5)) == -1);
    CHECK(t_of(s, ray_of<V>({0.3, 2, 0.6}, {0, -1, 0}, 1.7)) == -1);  // the hit is at t = 1.65
    CHECK(t_of(s, ray_of<V>({0.3, 2, 0.6}, {0, -1, 0}, 1.6)) == doctest::Approx(2 - plane(0.3, 0.6)).epsilon(eps));
    // Occlusion follows the t range.
    CHECK(simd::all(HeightFieldKind::occluded(s, 0, ray_of<V>({0.3, 2, 0.6}, {0, -1, 0}, 0, 1.7))));
    CHECK(simd::none(HeightFieldKind::occluded(s, 0, ray_of<V>({0.3, 2, 0.6}, {0, -1, 0}, 0, 1.6))));
}

namespace {

// Where rays aim at a placed grid: its box, and points exactly on its surface (a random point of
// a random cell's triangle, in double, placed).
RayTarget target_of(const std::shared_ptr<const HeightGrid>& g, const Affine3& m) {
    const HeightFieldSoA s = table_of(g, m);
    const Bounds3f b = stored_bounds(s, 0);
    return {(b.lo + b.hi) * 0.5f, 0.5f * length(b.hi - b.lo), [g, m](Rng& rng) {
                const int i = int(rng.below(std::uint32_t(g->width - 1))), j = int(rng.below(std::uint32_t(g->depth - 1)));
                double a = rng.uniform(0.0, 1.0), c = rng.uniform(0.0, 1.0);
                if (c > a) std::swap(a, c);  // triangle A (a >= b) ...
                const bool tri_b = rng.coin();
                if (tri_b) std::swap(a, c);  // ... or B (b >= a)
                const auto q = [&](int x, int z) { return grid_height(*g, g->samples[std::size_t(z * g->width + x)]); };
                const double y = tri_b ? q(i, j) + (q(i + 1, j + 1) - q(i, j + 1)) * a + (q(i, j + 1) - q(i, j)) * c
                                       : q(i, j) + (q(i + 1, j) - q(i, j)) * a + (q(i + 1, j + 1) - q(i + 1, j)) * c;
                const Vec3<double> w = m.point({(i + a) / (g->width - 1), y, (j + c) / (g->depth - 1)});
                return Vec3<float>{float(w.x), float(w.y), float(w.z)};
            }};
}

void check_simd_matches_scalar(bool smooth, std::uint64_t seed) {
    INFO("smooth " << smooth);
    const auto g = make_height_grid(terrain(65), 65, 65, 0.06, smooth);
    const Affine3 m = sheared();
    const HeightFieldSoA s = table_of(g, m);
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t) { HeightFieldKind::intersect(s, 0, kField, ray, hit); };
    const auto occluded = [&](const auto& ray, std::size_t) { return HeightFieldKind::occluded(s, 0, ray); };
    check_packets_match_scalar(target_of(g, m), {seed}, kField, kernel, occluded, 5000);
    check_occlusion_and_normals(target_of(g, m), seed + 1, kField, kernel, occluded,
                                [&](const auto& q, const auto& prim, const auto& u, const auto& v) {
                                    return HeightFieldKind::normal(s, prim, q, u, v);
                                });
}

}  // namespace

TEST_CASE("height_field grid: SIMD equals scalar bit for bit (hits, contract, occlusion, flat normals)") {
    check_simd_matches_scalar(false, 501);
}
TEST_CASE("height_field grid: SIMD equals scalar bit for bit (hits, contract, occlusion, smooth normals)") {
    check_simd_matches_scalar(true, 511);
}

namespace {

std::string heights_json(const std::vector<double>& h, int side) {
    std::string rows = "[";
    char buf[32];
    for (int j = 0; j < side; ++j) {
        rows += j ? ", [" : "[";
        for (int i = 0; i < side; ++i) {
            std::snprintf(buf, sizeof buf, "%s%.17g", i ? ", " : "", h[std::size_t(j * side + i)]);
            rows += buf;
        }
        rows += "]";
    }
    return rows + "]";
}

CompiledScene field_scene(const std::string& heights, const std::string& method, bool smooth) {
    const std::string text = R"({"lanecast": 1, "camera": {"eye": [0.5, 3, -2], "target": [0.5, 0, 0.5]},
        "materials": {"m": {"color": [0.5, 0.5, 0.5]}}, "lights": [{"type": "point", "position": [0, 5, 0]}],
        "objects": [{"type": "height_field", "material": "m", "water_level": 0.06, "method": ")" + method +
                             R"(", "smooth": )" + (smooth ? "true" : "false") + R"(, "heights": )" + heights +
                             R"(, "transform": [{"scale": [6, 1.5, 4]}, {"rotate": [10, 25, 0]}, {"translate": [3, 1, -2]}]}]})";
    return scene::compile(scene::parse_scene(text, "field.json"));
}

}  // namespace

TEST_CASE("height_field grid: the same surface as the mesh path (hits, t, flat and smooth normals)") {
    const std::vector<double> h = terrain(97);
    const std::string heights = heights_json(h, 97);
    for (const bool smooth : {false, true}) {
        INFO("smooth " << smooth);
        const CompiledScene grid = field_scene(heights, "grid", smooth), mesh = field_scene(heights, "mesh", smooth);
        REQUIRE(table_of<HeightFieldKind>(grid.tables).count == 1);
        REQUIRE(table_of<TriangleKind>(mesh.tables).count > 5000);
        const Bounds3f b = stored_bounds(table_of<HeightFieldKind>(grid.tables), 0);
        // Rays from above and around the field towards points of its box: most hit, many graze.
        const Vec3<float> c = (b.lo + b.hi) * 0.5f, half = (b.hi - b.lo) * 0.5f;
        Rng rng(61 + smooth);
        std::size_t hits = 0, disagree = 0, far_t = 0, far_n = 0;
        for (int k = 0; k < 12'000; ++k) {
            const Vec3<float> o = c + Vec3<float>{rng.uniform(-2.0f, 2.0f) * half.x, rng.uniform(0.5f, 3.0f) * half.y + half.y,
                                                  rng.uniform(-2.0f, 2.0f) * half.z};
            const Vec3<float> at = c + Vec3<float>{rng.uniform(-1.0f, 1.0f) * half.x, rng.uniform(-1.0f, 1.0f) * half.y,
                                                   rng.uniform(-1.0f, 1.0f) * half.z};
            const RayPacket<float> ray{o, at - o, 0.0f, 1e30f};
            HitPacket<float> hg = no_hit(ray), hm = no_hit(ray);
            closest_brute_force(grid.tables, ray, hg, [](auto) { return true; });
            closest_brute_force(mesh.tables, ray, hm, [](auto) { return true; });
            const bool grid_hit = hg.kind != kMissKind, mesh_hit = hm.kind != kMissKind;
            if (grid_hit != mesh_hit) {
                ++disagree;
                continue;
            }
            if (!grid_hit) continue;
            ++hits;
            far_t += std::fabs(hg.t - hm.t) > 1e-4f * std::max(1.0f, hm.t);
            const SurfacePacket<float> sg = surface_at(grid.tables, ray, hg), sm = surface_at(mesh.tables, ray, hm);
            far_n += dot(sg.normal, sm.normal) < 0.999f;
        }
        INFO("hits " << hits << ", hit/miss disagreements " << disagree << ", t apart " << far_t << ", normals apart " << far_n);
        CHECK(hits > 2500);
        CHECK(disagree <= hits / 2000);  // rays within rounding of a silhouette
        CHECK(far_t <= hits / 1000);
        CHECK(far_n <= hits / 500);
    }
}
