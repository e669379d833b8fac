// SPDX-License-Identifier: Apache-2.0
// tests/test_heightfield_large.cpp — a height field of 16384 x 16384 samples (written here, never
// kept): it loads, renders, is walked correctly far into the map (sample indices past 2^24 and
// 2^28), and takes at most twice the map's own size (16-bit samples) in the compiled scene.
#include "soa/framebuffer.hpp"
#include "src/accel/brute_force.hpp"
#include "src/accel/bvh.hpp"
#include "src/geometry/heightfield.hpp"
#include "src/geometry/registry.hpp"
#include "src/render/render_image.hpp"
#include "src/scene/acceleration.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "tests/rng.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace lanecast;
using namespace lanecast::test;

TEST_CASE("height_field grid: a 16384 x 16384 map loads, renders, and takes at most twice its own size") {
    // Written here, not kept: a 16-bit PGM of 512 MiB, smooth waves plus fine noise, so the walk
    // crosses the hierarchy at every level; sample (i, j) known to the test.
    constexpr int side = 16384;
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lanecast_test_large_height_field";
    std::filesystem::create_directories(dir);
    std::vector<double> wave_x(side), wave_z(side);
    for (int k = 0; k < side; ++k) wave_x[std::size_t(k)] = std::sin(k * 0.0007), wave_z[std::size_t(k)] = std::cos(k * 0.0011);
    const auto code = [&](int i, int j) {
        return std::uint16_t(32768 + int(24000 * wave_x[std::size_t(i)] * wave_z[std::size_t(j)]) +
                             int((std::uint32_t(i) * 2654435761u ^ std::uint32_t(j) * 40503u) >> 22));
    };
    {
        std::ofstream pgm(dir / "map.pgm", std::ios::binary);
        pgm << "P5\n" << side << " " << side << "\n65535\n";
        std::vector<unsigned char> row(2 * std::size_t(side));
        for (int r = 0; r < side; ++r) {  // picture row r is z row side - 1 - r
            for (int i = 0; i < side; ++i) {
                const std::uint16_t q = code(i, side - 1 - r);
                row[2 * std::size_t(i)] = static_cast<unsigned char>(q >> 8), row[2 * std::size_t(i) + 1] = static_cast<unsigned char>(q);
            }
            pgm.write(reinterpret_cast<const char*>(row.data()), std::streamsize(row.size()));
        }
        REQUIRE(pgm.good());
    }
    std::ofstream(dir / "scene.json") << R"({"lanecast": 1, "image": {"width": 96, "height": 64},
        "camera": {"eye": [0.5, 1.2, -0.6], "target": [0.5, 0.3, 0.6], "fov": 50},
        "materials": {"m": {"color": [0.7, 0.7, 0.6], "ks": 0.2}}, "lights": [{"type": "directional", "direction": [-1, -2, 1]}],
        "objects": [{"type": "height_field", "image": "map.pgm", "smooth": true, "material": "m"}]})";
    scene::Limits limits = scene::default_limits();
    limits.max_memory = 6ull << 30;
    CompiledScene s = scene::compile(scene::load_scene((dir / "scene.json").string(), limits));
    build_bvh_into(s);
    std::filesystem::remove_all(dir);
    const HeightFieldSoA& t = table_of<HeightFieldKind>(s.tables);
    REQUIRE(t.count == 1);
    const double map_bytes = 2.0 * side * side;
    CHECK(double(t.bytes()) <= 2 * map_bytes);
    CHECK(double(s.bvh->stats.memory_bytes) <= 2 * map_bytes);
    // Straight down onto lattice points far into the map (sample indices past 2^24 and 2^28).
    Rng rng(7);
    for (int k = 0; k < 200; ++k) {
        const int i = int(rng.below(side)), j = int(rng.below(side));
        const float x = float(i) / (side - 1), z = float(j) / (side - 1);
        const RayPacket<float> ray{{x, 2.0f, z}, {0, -1, 0}, 0.0f, 1e30f};
        HitPacket<float> h = no_hit(ray);
        closest_brute_force(s.tables, ray, h, [](auto) { return true; });
        REQUIRE(h.kind == kind_id<HeightFieldKind>);
        // x, z are within float rounding of the lattice point: the height within a few codes.
        CHECK(std::fabs((2.0 - h.t) - code(i, j) / 65535.0) <= 2e-4);
    }
    Framebuffer fb;
    const RayCounts rays = render_image(s, {}, fb);
    CHECK(rays.primary == 96u * 64u);
    std::size_t seen = 0;  // pixels whose primary ray hit the field
    for (std::size_t p = 0; p < fb.pixel_count(); ++p) seen += fb.depth[p] > 0;
    CHECK(seen > fb.pixel_count() / 2);
    CHECK(rays.shadow > 0);
}
