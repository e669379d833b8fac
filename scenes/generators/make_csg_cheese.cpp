// SPDX-License-Identifier: Apache-2.0
// scenes/generators/make_csg_cheese.cpp — writes the generated CSG scene: a cube with 1,000
// spheres subtracted (one difference of 1,001 leaves) and a ball intersected with the inverse of
// a union of 400 small spheres.
//
// Usage: make_csg_cheese OUTPUT.json
// The spheres lie on jittered grids from a fixed 64-bit linear congruential sequence, so the
// file is the same on every machine. The holes show their own material (per-child materials).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

namespace {

// Knuth's MMIX LCG; the top 53 bits as a double in [0, 1).
struct Sequence {
    std::uint64_t state;
    double next() {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(state >> 11) * 0x1p-53;
    }
};

std::string sphere(double x, double y, double z, double r) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "{\"type\": \"sphere\", \"center\": [%.6f, %.6f, %.6f], \"radius\": %.6f}", x, y, z, r);
    return buf;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_csg_cheese OUTPUT.json\n");
        return 2;
    }
    Sequence seq{20261225};
    std::string cheese, beads;
    const int per_axis = 10;
    const double step = 2.0 / per_axis;
    for (int i = 0; i < per_axis; ++i)
        for (int j = 0; j < per_axis; ++j)
            for (int k = 0; k < per_axis; ++k) {
                const double x = -1 + step * (i + 0.25 + 0.5 * seq.next()), y = -1 + step * (j + 0.25 + 0.5 * seq.next()),
                             z = -1 + step * (k + 0.25 + 0.5 * seq.next());
                cheese += ",\n         " + sphere(x, y, z, step * (0.3 + 0.25 * seq.next()));
            }
    // Beads on a sphere of radius 1 (a golden-angle spiral), each cutting a dimple.
    const int n_beads = 400;
    for (int b = 0; b < n_beads; ++b) {
        const double y = 1 - 2 * (b + 0.5) / n_beads, ring = std::sqrt(1 - y * y), phi = 2.399963229728653 * b;
        beads += std::string(b ? ",\n           " : "") + sphere(ring * std::cos(phi), y, ring * std::sin(phi), 0.07 + 0.03 * seq.next());
    }
    std::ofstream out(argv[1]);
    out << "{\n"
           "  \"lanecast\": 1,\n"
           "  \"image\": {\"width\": 800, \"height\": 450},\n"
           "  \"camera\": {\"eye\": [0, 3.2, -7.5], \"target\": [0, 0.8, 0], \"fov\": 40},\n"
           "  \"background\": [0.04, 0.05, 0.08],\n"
           "  \"ambient\": [0.12, 0.12, 0.13],\n"
           "  \"materials\": {\n"
           "    \"cheese\": {\"color\": [0.95, 0.78, 0.3], \"ks\": 0.2, \"shininess\": 20},\n"
           "    \"hole\": {\"color\": [0.8, 0.55, 0.15], \"ks\": 0.1, \"shininess\": 10},\n"
           "    \"teal\": {\"color\": [0.15, 0.5, 0.55], \"ks\": 0.6, \"shininess\": 80},\n"
           "    \"dimple\": {\"color\": [0.85, 0.85, 0.8], \"ks\": 0.5, \"shininess\": 60},\n"
           "    \"floor\": {\"color\": [0.55, 0.55, 0.52], \"ka\": 0.2, \"kd\": 0.8}\n"
           "  },\n"
           "  \"lights\": [\n"
           "    {\"type\": \"point\", \"position\": [-5, 9, -7], \"intensity\": 0.9},\n"
           "    {\"type\": \"directional\", \"direction\": [1, -1, 0.8], \"intensity\": 0.3, \"shadows\": false}\n"
           "  ],\n"
           "  \"objects\": [\n"
           "    {\"type\": \"plane\", \"point\": [0, 0, 0], \"normal\": [0, 1, 0], \"material\": \"floor\"},\n"
           "    {\"type\": \"csg\", \"operation\": \"difference\", \"material\": \"cheese\",\n"
           "     \"transform\": [{\"rotate\": [0, 35, 0]}, {\"translate\": [-1.5, 1, 0]}],\n"
           "     \"children\": [\n"
           "       {\"type\": \"box\", \"min\": [-1, -1, -1], \"max\": [1, 1, 1]},\n"
           "       {\"type\": \"csg\", \"operation\": \"union\", \"material\": \"hole\", \"children\": [\n         "
        << cheese.substr(11)
        << "]}]},\n"
           "    {\"type\": \"csg\", \"operation\": \"intersection\", \"material\": \"teal\",\n"
           "     \"transform\": [{\"translate\": [1.6, 1, 0]}],\n"
           "     \"children\": [\n"
           "       {\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1},\n"
           "       {\"type\": \"csg\", \"operation\": \"union\", \"inverse\": true, \"material\": \"dimple\", \"children\": [\n           "
        << beads << "]}]}\n  ]\n}\n";
    return out ? 0 : 1;
}
