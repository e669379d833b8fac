// SPDX-License-Identifier: Apache-2.0
// src/cli/statistics.hpp — what a render or a trace run reports (--stats, --stats-json).
//
// Field names of the JSON are a stable interface (docs/design.md, "Errors and outputs"): add, never rename. Every ray
// kind the renderer traces has its own counter, so a scene's statistics prove which effects were
// simulated (a scene without shadow-casting lights shows "shadow": 0).
#pragma once

#include "src/scene/acceleration.hpp"

#include "lanecast/types.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace lanecast {

// RayCounts: lanecast/types.hpp.

struct Seconds {
    double load = 0, build = 0, render = 0, write = 0, total = 0;
};

struct RunStats {
    std::string mode = "render";   // "render" or "trace"
    std::string scene;
    std::string backend;           // "simd" or "scalar"
    std::string isa;               // the SIMD architecture name
    std::string accuracy = "default";  // the accuracy mode and knob overrides in force
    int threads = 1;
    int width = 0, height = 0;
    int samples_per_pixel = 1;
    std::vector<std::string> effects;
    RayCounts rays;
    std::uint64_t primary_hits = 0;
    double primary_sum_t = 0;
    // trace mode only
    std::string ray_kind;          // "primary" or "shadow"
    int repeat = 0;
    std::uint64_t sum_prim = 0;
    std::uint64_t occluded = 0;
    std::vector<double> repeat_seconds;
    Seconds seconds;
    double mrays_per_second = 0;
    AccelStats accel;
    std::string output;            // image path, if one was written
};

// The statistics as one JSON object (pretty-printed).
std::string stats_to_json(const RunStats& s);
// A human-readable summary (--stats).
std::string stats_to_text(const RunStats& s);

}  // namespace lanecast
