// SPDX-License-Identifier: Apache-2.0
// src/render/trace_workload.cpp — the timed primary/shadow ray casting of `lanecast trace`: the
// scalar backend here, the SIMD one through the process's render kernels (render_kernels.hpp).
#include "src/render/trace_workload.hpp"

#include "src/render/render_kernels.hpp"
#include "src/render/trace_workload_lanes.hpp"

#include <algorithm>
#include <vector>

namespace lanecast {

double TraceResult::median_seconds() const {
    if (seconds.empty()) return 0.0;
    std::vector<double> s = seconds;
    std::sort(s.begin(), s.end());
    const std::size_t m = s.size() / 2;
    return s.size() % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]);
}

TraceResult trace_workload(const CompiledScene& scene, const TraceOptions& options) {
    const RenderKernels* simd = options.backend == Backend::simd ? simd_render_kernels() : nullptr;
    return simd ? simd->trace_workload(scene, options) : workload::trace_lanes<float>(scene, options);
}

}  // namespace lanecast
