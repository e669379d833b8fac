// SPDX-License-Identifier: Apache-2.0
// src/geometry/tessellate.hpp — surfaces the scene format turns into triangle meshes at load
// time: height fields and bicubic (Bezier) patches, and smooth vertex normals for any mesh.
//
// Why triangles: both surfaces are then traced by the watertight triangle kernel in the BVH's
// leaf blocks (the fastest path lanecast has, src/accel/leaf_kernels.hpp), and their shading
// uses interpolated vertex normals (TriangleSoA's shading normals). This is how pbrt-v4 treats
// height fields (a "heightfield" shape is created as a triangle mesh, pbrt-v4 shapes.cpp) and how
// POV-Ray treats bicubic_patch (type 1: subdivided once into triangles, with normals from the
// patch). For patches the subdivision comes from a bound on the error, so the deviation from the
// true surface is stated, not guessed:
//   the piecewise-linear interpolant L of a C2 surface S on a uniform (h_u, h_v) grid of cells cut
//   into two triangles each satisfies |S - L| <= (h_u^2 M_uu + 2 h_u h_v M_uv + h_v^2 M_vv) / 8,
//   M the sup norms of the second partials (D. Filip, R. Magedson, R. Markot, "Surface algorithms
//   using bounds on derivatives", CAGD 3(4), 1986); for a bicubic Bezier patch the derivative
//   hodographs bound them by control-point differences: M_uu <= 6 max |P[i+2][j] - 2 P[i+1][j] +
//   P[i][j]|, M_uv <= 9 max |P[i+1][j+1] - P[i+1][j] - P[i][j+1] + P[i][j]|, M_vv likewise in j.
// All of it is double precision at scene load; the results go through compile like any mesh.
#pragma once

#include "src/internal_api.hpp"
#include "soa/vec3.hpp"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace lanecast {

using Face = std::array<std::int32_t, 3>;

// Area-weighted vertex normals (the sum of the unnormalised face normals cross(v1 - v0, v2 - v0)
// around each vertex), unit length; vertices at exactly the same position share their normal
// (meshes from STL or unwelded files repeat a vertex per face). A vertex whose faces cancel (or
// that no face uses) gets the zero vector, which the triangle kernel's shading treats as flat.
LANECAST_INTERNAL_API std::vector<Vec3<double>> smooth_vertex_normals(const std::vector<Vec3<double>>& vertices,
                                                const std::vector<Face>& faces);

// A triangle mesh with optional per-vertex normals (empty = flat).
struct TessellatedMesh {
    std::vector<Vec3<double>> vertices;
    std::vector<Face> faces;
    std::vector<Vec3<double>> normals;
};

// A height field (POV-Ray's height_field): heights[j * width + i] in [0, 1] at x = i / (width - 1),
// z = j / (depth - 1), y = the height, so the field fills the unit box with its corner (0, 0, 0)
// at grid point (0, 0). Each grid cell is two triangles (diagonal from (i, j) to (i+1, j+1)),
// wound so that cross(v1 - v0, v2 - v0) points up (+y); a cell whose four corners all lie below
// water_level is left out (POV-Ray's water_level). smooth: vertex normals (area-weighted).
// Throws std::invalid_argument unless width, depth >= 2 and every height is finite.
LANECAST_INTERNAL_API TessellatedMesh height_field_mesh(const std::vector<double>& heights, int width, int depth, double water_level,
                                  bool smooth);

// A bicubic Bezier patch: points[4 * j + i] = P[i][j], i the u index and j the v index (four
// rows of four along u). S(u, v) = sum B_i(u) B_j(v) P[i][j], Bernstein B of degree 3.
using PatchPoints = std::array<Vec3<double>, 16>;
Vec3<double> bezier_patch_point(const PatchPoints& p, double u, double v) noexcept;
// dS/du and dS/dv at (u, v).
void bezier_patch_partials(const PatchPoints& p, double u, double v, Vec3<double>& su, Vec3<double>& sv) noexcept;

// The Filip et al. bound above for an nu x nv grid of the patch.
double bezier_patch_error_bound(const PatchPoints& p, int nu, int nv) noexcept;

// The smallest grid (nu, nv), each in [1, max_cells], whose error bound is <= tolerance: each
// of the three terms gets a third. Throws std::invalid_argument if tolerance <= 0 or the grid
// would need more than max_cells along u or v.
LANECAST_INTERNAL_API std::array<int, 2> bezier_patch_grid(const PatchPoints& p, double tolerance, int max_cells);

// The patch on an nu x nv grid (vertex (a, b) at u = a / nu, v = b / nv), two triangles per
// cell wound so that cross(v1 - v0, v2 - v0) points along S_u x S_v. smooth: the vertex normals
// are the patch's own, S_u x S_v normalised (where that vanishes, at a collapsed edge or corner,
// the mesh's area-weighted normal is used instead). Degenerate triangles (a collapsed edge
// makes some) are dropped.
LANECAST_INTERNAL_API TessellatedMesh bezier_patch_mesh(const PatchPoints& p, int nu, int nv, bool smooth);

}  // namespace lanecast
