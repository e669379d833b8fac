// SPDX-License-Identifier: Apache-2.0
// tests/hard/hard_common.hpp — shared pieces of the hard-case suite (ctest -L hard): policy tags
// for the naive and the default variants, 8-wide drivers that run a kernel exactly as the
// renderer does (simd::floatv packets), and extended-precision oracles on the same float inputs.
//
// Every hard case runs twice: with the naive variant, where the test asserts that the failure is
// really there (so the case has teeth and keeps the knob honest), and with the default (or, where
// the default is documented not to fix it, the robust variant), which must pass.
#pragma once

#include "soa/rays.hpp"
#include "src/geometry/accuracy.hpp"
#include "tests/oracle.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lanecast::hard {

using Textbook = Accuracy<SphereMethod::textbook>;
using StablePlain = Accuracy<SphereMethod::stable>;
using Compensated = Accuracy<SphereMethod::compensated>;
using MollerTrumbore = Accuracy<SphereMethod::stable_fma, TriangleMethod::moller_trumbore>;
using Fast = Accuracy<SphereMethod::textbook, TriangleMethod::moller_trumbore, DivisionMethod::estimate,
                      QuadricMethod::textbook, TorusMethod::ferrari>;

using V = simd::floatv;
inline constexpr std::size_t kW = simd::width_v<V>;
inline constexpr double kU = 0x1p-24;  // unit roundoff of float

// A packet of rays from float columns starting at i (all of them active).
struct RayColumns {
    std::vector<float> ox, oy, oz, dx, dy, dz;
    void push(const Vec3<float>& o, const Vec3<float>& d) {
        ox.push_back(o.x), oy.push_back(o.y), oz.push_back(o.z);
        dx.push_back(d.x), dy.push_back(d.y), dz.push_back(d.z);
    }
    // Pads to a multiple of kW by repeating the last ray.
    void pad() {
        while (ox.size() % kW != 0) push({ox.back(), oy.back(), oz.back()}, {dx.back(), dy.back(), dz.back()});
    }
    std::size_t size() const noexcept { return ox.size(); }
    RayPacket<V> packet(std::size_t i, float t_min = 0.0f, float t_max = test::kInf) const noexcept {
        return {{V::load_unaligned(&ox[i]), V::load_unaligned(&oy[i]), V::load_unaligned(&oz[i])},
                {V::load_unaligned(&dx[i]), V::load_unaligned(&dy[i]), V::load_unaligned(&dz[i])},
                V(t_min),
                V(t_max)};
    }
};

// Exact-input oracle of a ray/sphere intersection in long double (64-bit significand): the
// discriminant, both roots and the perpendicular distance of the line from the centre.
struct SphereOracle {
    bool hit;
    long double t0, t1, rho;
};
inline SphereOracle sphere_oracle(const Vec3<float>& o, const Vec3<float>& d, const Vec3<float>& c, float r) {
    const long double fx = (long double)o.x - c.x, fy = (long double)o.y - c.y, fz = (long double)o.z - c.z;
    const long double dx = d.x, dy = d.y, dz = d.z, rr = r;
    const long double a = dx * dx + dy * dy + dz * dz;
    const long double b = fx * dx + fy * dy + fz * dz;
    const long double cc = fx * fx + fy * fy + fz * fz - rr * rr;
    const long double px = fx - b / a * dx, py = fy - b / a * dy, pz = fz - b / a * dz;
    const long double rho = std::sqrt(px * px + py * py + pz * pz);
    const long double disc = b * b - a * cc;
    if (!(disc >= 0)) return {false, 0, 0, rho};
    const long double q = -(b + std::copysign(std::sqrt(disc), b));
    const long double t0 = cc / q, t1 = q / a;
    return {true, std::fmin(t0, t1), std::fmax(t0, t1), rho};
}

}  // namespace lanecast::hard
