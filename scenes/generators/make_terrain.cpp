// SPDX-License-Identifier: Apache-2.0
// scenes/generators/make_terrain.cpp — writes scenes/terrain.pgm (terrain.hpp), or the same island
// at another size (bench/heightfield_side_by_side.sh writes 4096 x 4096 maps with it).
//
// Usage: make_terrain OUTPUT.pgm [SIDE]   (SIDE x SIDE samples, 2..32768; default kTerrainSide = 257)
#include "scenes/generators/terrain.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>

int main(int argc, char** argv) {
    if (argc != 2 && argc != 3) {
        std::fprintf(stderr, "usage: make_terrain OUTPUT.pgm [SIDE]\n");
        return 2;
    }
    int side = lanecast::generators::kTerrainSide;
    if (argc == 3) {
        char* end = nullptr;
        errno = 0;
        const long v = std::strtol(argv[2], &end, 10);
        if (end == argv[2] || *end != '\0' || errno != 0 || v < 2 || v > 32768) {
            std::fprintf(stderr, "make_terrain: SIDE must be an integer in 2..32768, got '%s'\n", argv[2]);
            return 2;
        }
        side = static_cast<int>(v);
    }
    const std::string pgm = lanecast::generators::terrain_pgm(side);
    std::ofstream out(argv[1], std::ios::binary);
    out.write(pgm.data(), static_cast<std::streamsize>(pgm.size()));
    out.close();
    if (!out) {
        std::fprintf(stderr, "make_terrain: cannot write %s\n", argv[1]);
        return 1;
    }
    return 0;
}
