// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_heightfield.cpp — the height field's hard case (src/geometry/heightfield.hpp):
// rays exactly along cell edges and diagonals, and rays crossing the surface on an edge or at a
// lattice point.
//
// A field placed so that its lattice is world space (x = X, z = Z in cells), rough terrain heights.
// Along: rays that stay exactly on a cell edge X = i or Z = j, or exactly on a diagonal X - Z = k,
// from above the field to below it inside its square. Across: steep rays through points of the
// surface on an edge, a diagonal or at a lattice point (where six triangles meet). Every one of
// them crosses the surface, so every one must hit, at the surface's height. Testing each triangle
// on its own (its plane's t, then its barycentric coordinates from that t, each rounded on its
// own) lets a ray slip between triangles that share an edge or a vertex where all of them round
// outward; the kernel carries the sign of the ray's height over the surface from part to part,
// so it cannot. The case has teeth: the per-triangle test on the same rays, in the same float
// arithmetic, misses some of the crossing rays (the rays along lines stay exact in the lattice,
// so both pass those), and the kernel none. In simd::floatv packets, as the renderer runs them.
#include "scenes/generators/terrain.hpp"
#include "src/geometry/heightfield.hpp"
#include "src/geometry/registry.hpp"
#include "tests/hard/hard_common.hpp"
#include "tests/rng.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace lanecast;
using namespace lanecast::hard;

namespace {

constexpr int kSide = 65, kCells = kSide - 1;

struct Field {
    std::shared_ptr<const HeightGrid> grid;
    HeightFieldSoA table;
    // Height in world units of lattice point (i, j).
    float h(int i, int j) const { return float(grid_height(*grid, grid->samples[std::size_t(j * kSide + i)])); }
};

Field lattice_field() {
    const std::vector<std::uint16_t> q = generators::terrain_heights(kSide);
    std::vector<double> heights(q.size());
    for (std::size_t k = 0; k < q.size(); ++k) heights[k] = q[k] / 65535.0;
    Field f;
    f.grid = make_height_grid(heights, kSide, kSide, -1.0 / 0.0, false);
    f.table.resize(1);
    f.table.set(0, height_field_row(f.grid, Affine3::scale({kCells, 1, kCells})), 0);
    return f;
}

// The per-triangle test in float over every cell of the field: each triangle's
// plane hit, then its barycentric (a, b) from that hit, tested 0 <= b <= a <= 1 (A) or
// 0 <= a <= b <= 1 (B). Lattice = world here, heights in world units.
bool per_triangle_hits(const Field& f, const Vec3<float>& o, const Vec3<float>& d) {
    for (int cz = 0; cz < kCells; ++cz)
        for (int cx = 0; cx < kCells; ++cx) {
            const float h00 = f.h(cx, cz), h10 = f.h(cx + 1, cz), h01 = f.h(cx, cz + 1), h11 = f.h(cx + 1, cz + 1);
            for (int tri = 0; tri < 2; ++tri) {
                const float s = tri == 0 ? h10 - h00 : h11 - h01, r = tri == 0 ? h11 - h10 : h01 - h00;
                const float ax = o.x - float(cx), bz = o.z - float(cz);
                const float t = (h00 + s * ax + r * bz - o.y) / (d.y - s * d.x - r * d.z);
                if (!(t >= 0) || !std::isfinite(t)) continue;
                const float a = ax + t * d.x, b = bz + t * d.z;
                if (tri == 0 ? (b >= 0 && b <= a && a <= 1) : (a >= 0 && a <= b && b <= 1)) return true;
            }
        }
    return false;
}

// The surface's height at lattice (x, z), in double, from the samples (two triangles per cell).
double surface_height(const Field& f, double x, double z) {
    const int cx = std::min(int(std::floor(x)), kCells - 1), cz = std::min(int(std::floor(z)), kCells - 1);
    const double a = x - cx, b = z - cz;
    const double h00 = f.h(cx, cz), h10 = f.h(cx + 1, cz), h01 = f.h(cx, cz + 1), h11 = f.h(cx + 1, cz + 1);
    return a >= b ? h00 + (h10 - h00) * a + (h11 - h10) * b : h00 + (h11 - h01) * a + (h01 - h00) * b;
}

struct Counts {
    std::size_t rays = 0, kernel_missed = 0, per_triangle_missed = 0;
    double worst_height = 0;
};

// The rays of one family, traced in simd::floatv packets.
void trace_family(const Field& f, const std::vector<Vec3<float>>& org, const std::vector<Vec3<float>>& dir, Counts& c) {
    for (std::size_t i = 0; i + kW <= org.size(); i += kW) {
        alignas(32) float ox[kW], oy[kW], oz[kW], dx[kW], dy[kW], dz[kW];
        for (std::size_t l = 0; l < kW; ++l) {
            ox[l] = org[i + l].x, oy[l] = org[i + l].y, oz[l] = org[i + l].z;
            dx[l] = dir[i + l].x, dy[l] = dir[i + l].y, dz[l] = dir[i + l].z;
        }
        const RayPacket<V> ray{{V::load_aligned(ox), V::load_aligned(oy), V::load_aligned(oz)},
                               {V::load_aligned(dx), V::load_aligned(dy), V::load_aligned(dz)}, V(0.0f), V(1e30f)};
        HitPacket<V> hit = no_hit(ray);
        HeightFieldKind::intersect(f.table, 0, kind_id<HeightFieldKind>, ray, hit);
        alignas(32) float t[kW];
        hit.t.store_aligned(t);
        for (std::size_t l = 0; l < kW; ++l) {
            ++c.rays;
            const bool hits = simd::get(hit_lanes(hit), l);
            c.kernel_missed += !hits;
            c.per_triangle_missed += !per_triangle_hits(f, org[i + l], dir[i + l]);
            if (hits) {
                const Vec3<double> p{double(ox[l]) + double(t[l]) * dx[l], double(oy[l]) + double(t[l]) * dy[l],
                                     double(oz[l]) + double(t[l]) * dz[l]};
                c.worst_height = std::max(c.worst_height, std::fabs(p.y - surface_height(f, std::clamp(p.x, 0.0, 64.0),
                                                                                         std::clamp(p.z, 0.0, 64.0))));
            }
        }
    }
}

}  // namespace

TEST_CASE("T-HF1: rays along cell edges and diagonals, and across them and lattice points, all hit; per-triangle tests miss some") {
    const Field f = lattice_field();
    test::Rng rng(2024);
    // Edges: from y = 2 before the field to y = -0.5 past it, exactly on X = i (or Z = j), either way.
    std::vector<Vec3<float>> org, dir;
    Counts edges, diagonals;
    for (int axis = 0; axis < 2; ++axis) {
        org.clear(), dir.clear();
        for (int line = 1; line < kCells; ++line)
            for (int k = 0; k < 128; ++k) {
                const float start = -rng.uniform(0.5f, 4.0f), end = kCells + rng.uniform(0.5f, 4.0f);
                const bool back = rng.coin();
                const float a = back ? end : start, b = back ? start : end;
                const Vec3<float> o = axis == 0 ? Vec3<float>{float(line), 2.0f, a} : Vec3<float>{a, 2.0f, float(line)};
                const Vec3<float> e = axis == 0 ? Vec3<float>{float(line), -0.5f, b} : Vec3<float>{b, -0.5f, float(line)};
                org.push_back(o), dir.push_back(e - o);
            }
        trace_family(f, org, dir, edges);
    }
    // Diagonals X - Z = k: the line crosses the square from X = max(0, k) to min(64, 64 + k), at
    // least 2 cells. The ray starts at y = 2 up to one cell before it (above every height where it
    // enters, as y there >= 1.05) and reaches y = -0.5 where it leaves (below every height).
    // Quarter-cell steps: origins and ends exact in float, the line exact in the lattice.
    org.clear(), dir.clear();
    for (int line = -(kCells - 2); line <= kCells - 2; ++line)
        for (int k = 0; k < 64; ++k) {
            const float enter = float(std::max(0, line)), leave = float(std::min(kCells, kCells + line));
            const float before = 0.25f * float(1 + rng.below(4));
            const bool back = rng.coin();
            const float a = back ? leave + before : enter - before, b = back ? enter : leave;
            const Vec3<float> o{a, 2.0f, a - float(line)}, e{b, -0.5f, b - float(line)};
            org.push_back(o), dir.push_back(e - o);
        }
    trace_family(f, org, dir, diagonals);
    // Across: steep rays through points of the surface on an edge X = i, an edge Z = j, a diagonal,
    // or a lattice point (rounded to float, so within rounding of the surface), from y = 2 down to
    // y = 0 within half a cell: each starts above every height and ends below the surface.
    Counts across;
    org.clear(), dir.clear();
    for (int k = 0; k < 65536; ++k) {
        const int i = 8 + int(rng.below(49)), j = 8 + int(rng.below(49));
        const float s = rng.uniform(0.0f, 1.0f);
        const int where = std::min(3, int(rng.below(6)));  // lattice points half the time
        const double x = where == 0 ? i : where == 1 ? i + s : where == 2 ? i + s : i;
        const double z = where == 0 ? j + s : where == 1 ? j : where == 2 ? j + s : j;
        const Vec3<float> p{float(x), float(surface_height(f, x, z)), float(z)};
        const Vec3<float> d{rng.uniform(-0.25f, 0.25f), -1.0f, rng.uniform(-0.25f, 0.25f)};
        org.push_back(p - d * (2.0f - p.y)), dir.push_back(d);
    }
    trace_family(f, org, dir, across);
    INFO("edges: " << edges.rays << " rays, kernel missed " << edges.kernel_missed << ", per-triangle missed "
                   << edges.per_triangle_missed << ", worst height error " << edges.worst_height);
    INFO("diagonals: " << diagonals.rays << " rays, kernel missed " << diagonals.kernel_missed << ", per-triangle missed "
                       << diagonals.per_triangle_missed << ", worst height error " << diagonals.worst_height);
    CHECK(edges.rays == 2u * 63u * 128u);
    CHECK(edges.kernel_missed == 0);
    CHECK(diagonals.kernel_missed == 0);
    INFO("across: " << across.rays << " rays, kernel missed " << across.kernel_missed << ", per-triangle missed "
                    << across.per_triangle_missed << ", worst height error " << across.worst_height);
    CHECK(across.kernel_missed == 0);
    CHECK(across.per_triangle_missed >= 20);  // the teeth
    CHECK(edges.worst_height <= 1e-5);
    CHECK(diagonals.worst_height <= 1e-5);
    CHECK(across.worst_height <= 1e-5);
}
