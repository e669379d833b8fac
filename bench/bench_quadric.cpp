// bench/bench_quadric.cpp — the bench_shapes program: quadric and torus kernels, scalar float vs
// 8-wide SIMD, and each quartic solver. items/s = ray-primitive tests per second, so
// 1e9 / (items/s) is the ns per test to compare with POV-Ray's micro-benchmarks
// (reference/POVRAY.md §4: quadric ~19 ns, torus ~84 ns per ray-object pair, one thread).
//
// Set-up mirrors POV-Ray's: rays aimed into the object's bounding box (bench_shapes_common.hpp:
// a scattered set and a camera-image set, hit_rate counter), K copies of the object, every ray
// against every copy (no BVH), closest-hit bookkeeping included. Entries are tagged "now"; to
// compare with an older kernel, build this file at that commit into the same run's binary list
// (the kernels are included through the namespace alias K of bench_shapes_cases.hpp).
#include "src/geometry/quadric.hpp"
#include "src/geometry/torus.hpp"

namespace K = lanecast;
#include "bench/bench_shapes_cases.hpp"

namespace {
const int kRegistered = register_shapes("now");
}

BENCHMARK_MAIN();
