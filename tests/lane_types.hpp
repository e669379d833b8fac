// SPDX-License-Identifier: Apache-2.0
// tests/lane_types.hpp — the lane types the kernel tests instantiate: the scalar oracle types
// (float, double) and every packet type of this build (floatv and its Lockstep floatv_pair, plus
// floatv16 and floatv16_pair compiled for x86-64-v4, lanecast_tests_avx512), as lists for doctest's
// TEST_CASE_TEMPLATE.
#pragma once

#include "soa/lanes.hpp"

#include <type_traits>

#if LANECAST_HAS_LANES16
#define LANECAST_TEST_PACKET_TYPES simd::floatv, simd::floatv_pair, simd::floatv16, simd::floatv16_pair
#else
#define LANECAST_TEST_PACKET_TYPES simd::floatv, simd::floatv_pair
#endif
#define LANECAST_TEST_LANE_TYPES float, double, LANECAST_TEST_PACKET_TYPES

namespace lanecast::test {

// fn(std::type_identity<P>{}) for every packet lane type P of this build.
template <class Fn>
inline void for_each_packet_type(Fn&& fn) {
    fn(std::type_identity<simd::floatv>{});
    fn(std::type_identity<simd::floatv_pair>{});
#if LANECAST_HAS_LANES16
    fn(std::type_identity<simd::floatv16>{});
    fn(std::type_identity<simd::floatv16_pair>{});
#endif
}

}  // namespace lanecast::test
