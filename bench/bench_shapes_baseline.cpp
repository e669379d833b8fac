// bench/bench_shapes_baseline.cpp — bench_shapes cases for the frozen pre-optimisation quadric,
// torus and quartic kernels (bench/baseline/, copies of src/geometry/ at commit b7b9c3a in
// namespace lanecast::baseline), entries tagged "before", so every run measures before/after side
// by side on the same (shared, loaded) machine.
#include "bench/baseline/quadric.hpp"
#include "bench/baseline/torus.hpp"

namespace K = lanecast::baseline;
#include "bench/bench_shapes_cases.hpp"

namespace {
const int kRegistered = register_shapes("before");
}
