// SPDX-License-Identifier: Apache-2.0
// src/geometry/torus_kernels.cpp — the torus kernels' instantiations for the build's lane types,
// compiled here once with register-pressure aware scheduling (-fschedule-insns -fsched-pressure,
// set for this file alone in CMakeLists.txt; torus.hpp, TorusKernels, says why). Every other translation unit calls these through the extern template declarations.
#include "src/geometry/torus.hpp"

namespace lanecast {

// A per-target source (CMakeLists.txt): the baseline copy instantiates the scalar and 8-lane
// kernels, the avx512 copy the 16-lane ones.
#if LANECAST_HAS_LANES16
template struct TorusKernels<simd::floatv16>;
template struct TorusKernels<simd::floatv16_pair>;
#else
template struct TorusKernels<float>;
template struct TorusKernels<simd::floatv>;
template struct TorusKernels<simd::floatv_pair>;
#endif

}  // namespace lanecast
