// SPDX-License-Identifier: Apache-2.0
// tests/test_workloads.cpp — `lanecast trace` checksums of docs/workloads.md's W1-W4.
//
// Each workload's scene file is loaded, compiled and given its BVH exactly as the CLI does, and
// the primary and shadow rays of the whole 1920 x 1080 image are traced (SIMD backend, 1 thread).
// Expected values are docs/workloads.md's (Embree 3.13.5, rtcIntersect1). Hits must match exactly.
// Sums of t: 1e-6 relative for spheres; for triangles docs/workloads.md measured up to ~3e-6 between
// Embree's default (Moller-Trumbore) and watertight kernels (a few pixels at shared edges reach a
// different surface), and lanecast's kernel is watertight (src/geometry/triangle.hpp), so the
// triangle workloads are held to 3e-6. Occluded counts: 0.01 %
// for spheres, 0.03 % for triangles (the shadow rays start from the hit points of these t).
#include "src/render/trace_workload.hpp"
#include "src/scene/acceleration.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "tests/isa.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <string>

using namespace lanecast;

namespace {

struct Expected {
    const char* id;
    std::string path;
    std::uint64_t hits;
    double sum_t;
    std::uint64_t occluded;
    double t_tolerance, occluded_tolerance;
};

void check_workload(const Expected& e) {
    INFO(e.id << " " << e.path);
    CompiledScene scene = scene::compile(scene::load_scene(e.path));
    build_bvh_into(scene);
    TraceOptions opt;
    opt.repeat = 1;
    opt.threads = 1;
    opt.rays = TraceRays::shadow;  // traces the primary rays first, then the shadow rays
    // Every ISA: the documented checksums, and exactly the same sums as each other.
    std::vector<TraceResult> results;
    test::for_each_isa([&](platform::Isa) {
        const TraceResult r = trace_workload(scene, opt);
        INFO("hits " << r.hits << " sum t " << r.sum_t << " occluded " << r.occluded);
        CHECK(r.hits == e.hits);
        CHECK(std::abs(r.sum_t - e.sum_t) <= e.t_tolerance * e.sum_t);
        CHECK(r.rays == e.hits);  // one shadow ray per primary hit
        CHECK(std::abs(double(r.occluded) - double(e.occluded)) <= e.occluded_tolerance * double(e.hits));
        results.push_back(r);
    });
    for (const TraceResult& r : results) {
        CHECK(r.hits == results.front().hits);
        CHECK(r.sum_t == results.front().sum_t);
        CHECK(r.sum_prim == results.front().sum_prim);
        CHECK(r.occluded == results.front().occluded);
    }
}

const std::string kSource = LANECAST_SOURCE_DIR;
const std::string kGenerated = LANECAST_WORKLOAD_DIR;

}  // namespace

TEST_CASE("trace_workload: W1 sphere-grid checksums") {
    check_workload({"W1", kSource + "/scenes/bench/w1-sphere-grid.json", 1123680, 26694329.220737457, 105116, 1e-6, 1e-4});
}

TEST_CASE("trace_workload: W2 random-spheres-64k checksums") {
    check_workload({"W2", kGenerated + "/w2-random-spheres-64k.json", 1210833, 125886553.073081970, 654597, 1e-6, 1e-4});
}

TEST_CASE("trace_workload: W3 icosphere-1.3M checksums") {
    check_workload({"W3", kGenerated + "/w3-icosphere-1.3M.json", 590384, 1461576.290467739, 101003, 3e-6, 3e-4});
}

TEST_CASE("trace_workload: W4 2CylinderEngine checksums") {
    check_workload({"W4", kSource + "/scenes/bench/w4-2cylinder-engine.json", 357183, 285718115.665222168, 49295,
                    3e-6, 3e-4});
}
