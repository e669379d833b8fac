// src/accel/acceleration.cpp — the build phase. Until the BVH lands, every ray is tested against
// every primitive (src/accel/brute_force.hpp) and there is nothing to build or report.
#include "src/accel/acceleration.hpp"

#include "src/scene/compiled_scene.hpp"

namespace lanecast {

void prepare_for_rendering(CompiledScene&) {}

AccelStats accel_stats(const CompiledScene&) { return {}; }

}  // namespace lanecast
