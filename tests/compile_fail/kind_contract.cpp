// SPDX-License-Identifier: Apache-2.0
// tests/compile_fail/kind_contract.cpp — a primitive kind that breaks the Kind contract must not
// register (src/geometry/kind.hpp).
//
// Built by ctest (CMakeLists.txt, kind_contract.*): with LANECAST_KIND_MISSING set to a member,
// the kind below lacks it and the build must fail with the message naming that member; without,
// it is a complete kind and the build must succeed, so the failure is the contract's and not a
// broken test.
#include "src/geometry/plane.hpp"
#include "src/geometry/registry.hpp"

namespace lanecast {

// A bounded plane: PlaneKind's kernels with a bounds() (when not left out).
struct ProbeKind {
#if LANECAST_KIND_MISSING != 1
    using Table = PlaneSoA;
#else
    using Table = void;
#endif
    static constexpr const char* name = "probe";
    static constexpr bool bounded = true;

    template <class V>
    static void intersect(const PlaneSoA& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        PlaneKind::intersect(s, i, kind, ray, hit);
    }
    template <class V>
    static simd::mask_t<V> occluded(const PlaneSoA& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return PlaneKind::occluded(s, i, ray);
    }
#if LANECAST_KIND_MISSING != 2
    template <class V>
    static Vec3<V> normal(const PlaneSoA& s, const simd::index_t<V>& prim, const Vec3<V>& p, const V& u,
                          const V& v) noexcept {
        return PlaneKind::normal(s, prim, p, u, v);
    }
#endif
#if LANECAST_KIND_MISSING != 3
    static Bounds3f bounds(const PlaneSoA&, std::size_t) noexcept { return Bounds3f{}; }
#endif
};

using ProbeKinds = KindList<PlaneKind, ProbeKind>;
static_assert(ProbeKinds::size == 2);

}  // namespace lanecast
