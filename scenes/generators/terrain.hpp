// SPDX-License-Identifier: Apache-2.0
// scenes/generators/terrain.hpp — the height map of scenes/heightfield.json, computed.
//
// An island: fractal value noise (6 octaves of a hashed integer lattice at kTerrainSide, one more
// per doubling of the side beyond it; smoothstep
// interpolation, gain 0.5), 0.6 of it plain and 0.4 folded into ridges (1 - |2 n - 1|), under a
// radial falloff and raised to the power 1.8 (flat lowlands, sharp peaks), as 16-bit heights. Integer hashing and double
// arithmetic only, so the map is the same on every machine; scenes/terrain.pgm is this map, and
// tests/test_tessellate.cpp checks that the committed file still equals it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lanecast::generators {

// side x side heights in 0..65535, row-major, row 0 = the picture's top row.
std::vector<std::uint16_t> terrain_heights(int side);

// The map as a binary 16-bit PGM (P5, maxval 65535, big-endian samples).
std::string terrain_pgm(int side);

inline constexpr int kTerrainSide = 257;

}  // namespace lanecast::generators
