// SPDX-License-Identifier: Apache-2.0
// scenes/generators/make_terrain.cpp — writes scenes/terrain.pgm (terrain.hpp).
//
// Usage: make_terrain OUTPUT.pgm
#include "scenes/generators/terrain.hpp"

#include <cstdio>
#include <fstream>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_terrain OUTPUT.pgm\n");
        return 2;
    }
    const std::string pgm = lanecast::generators::terrain_pgm(lanecast::generators::kTerrainSide);
    std::ofstream out(argv[1], std::ios::binary);
    out.write(pgm.data(), static_cast<std::streamsize>(pgm.size()));
    if (!out) {
        std::fprintf(stderr, "make_terrain: cannot write %s\n", argv[1]);
        return 1;
    }
    return 0;
}
