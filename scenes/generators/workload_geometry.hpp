// SPDX-License-Identifier: Apache-2.0
// scenes/generators/workload_geometry.hpp — the generated geometry of docs/workloads.md's W2 and W3.
//
// W2: 65,536 spheres of radius float(0.3), centres from Knuth's MMIX LCG (seed 1), three draws
// per sphere, g(s) = float(-50 + 100 (s >> 40) / 2^24).
// W3: an icosahedron (docs/workloads.md's vertex and face order) subdivided 8 times, midpoints
// normalize(v_a + v_b) in double shared per undirected edge and level, faces replaced by
// (a, ab, ca) (ab, b, bc) (ca, bc, c) (ab, bc, ca); then every unit vertex displaced by
// r = 1 + 0.05 sin(8x) sin(8y) sin(8z) and rounded to float. All arithmetic double without
// contraction (-ffp-contract=off), rounded once.
// Used by the generator program (make_workloads.cpp), the checksum tests and the benchmarks.
#pragma once

#include "soa/vec3.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace lanecast::workloads {

inline constexpr std::size_t kW2Spheres = 65536;
inline constexpr float kW2Radius = 0.3f;
inline constexpr int kW3Levels = 8;

std::vector<Vec3<float>> w2_sphere_centers();

struct IndexedMesh {
    std::vector<Vec3<float>> vertices;
    std::vector<std::array<std::int32_t, 3>> faces;
};
IndexedMesh w3_icosphere(int levels = kW3Levels);

}  // namespace lanecast::workloads
