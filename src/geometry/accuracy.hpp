// SPDX-License-Identifier: Apache-2.0
// src/geometry/accuracy.hpp — the accuracy knobs: compile-time policy tags for the kernels and the
// run-time AccuracyConfig a scene or the command line selects.
//
// Mechanism. Every kernel with alternatives takes a policy tag P as its LAST template parameter,
// defaulting to DefaultAccuracy (the default kernels), so calls without a tag run the defaults. The variant is chosen with `if constexpr` inside the kernel: no run-time branch per
// primitive or per lane. The tracers (src/render/trace.cpp) look at the scene's AccuracyConfig
// once per stream: when every kernel knob has its default value they run the very same
// instantiation (DefaultAccuracy all the way down: same code, same speed, same bits);
// otherwise they run the traversal once more instantiated with RuntimeAccuracy, which at each
// leaf (a block of up to 8 primitives of one kind) and each brute-force table picks the kernel
// instantiation for that kind from the config (src/accel/accuracy_dispatch.hpp). That branch is uniform
// for the whole frame, so it is perfectly predicted, and it only multiplies the code by the
// variants of the knobs each kind declares relevant (Kind::accuracy_knobs), not by the product of
// all knobs.
//
// Knobs and their variants (docs/accuracy/README.md):
//   sphere    textbook (b^2 - ac, (-b +- sqrt)/a) | stable (Hearn-Baker perpendicular + Press
//             "citardauq", plain multiply/subtract) | stable_fma (the same with fma perpendicular
//             and discriminant: the default) | compensated (stable_fma plus c = |f|^2 - r^2 by a
//             compensated dot product, Ogita, Rump & Oishi 2005 "Dot2": accurate near roots for
//             huge spheres seen from just above the surface, docs/testing.md T-S2)
//   triangle  moller_trumbore | watertight (Woop, Benthin & Wald 2013: the default)
//   division  exact (the default) | newton (hardware reciprocal estimate + one Newton step, Embree's
//             rcp) | estimate (the raw ~12-bit estimate) | reciprocal (one exactly rounded 1/x
//             shared by the quotients, then multiplies: <= 1.5 ulp per quotient, bitwise scalar ==
//             SIMD). Applies to the primitive kernels' divisions (sphere, triangle); BVH slab tests
//             keep the exact per-ray reciprocal.
//             The scalar instantiation emulates no hardware table (simd::rcp_estimate is exact
//             there), so modes with newton/estimate are NOT bitwise scalar == SIMD: they are
//             tested with tolerances.
//   offset    fixed (shadow-ray origin p + 1e-4 n, POV-Ray-style epsilon) | relative (the default,
//             src/render/spawn.hpp). Read by the integrator, not by kernels.
//   interfaces nearest (a ray meets whichever of two touching surfaces rounding puts first) |
//             merged (the default: the rule of src/render/interfaces.hpp for coincident faces of
//             transparent solids). Read by the integrator, not by kernels.
//   quadric   textbook | stable (the default) — see src/geometry/quadric.hpp
//   torus     isolate (the default) | ferrari — see src/geometry/torus.hpp
// Lane precision (float lanes, double lanes, the scalar double oracle) is measured at kernel level
// by `lanecast accuracy` (tools/accuracy_report/report.cpp); the tracers always run float lanes.
//
// Named modes: fast (textbook, moller_trumbore, estimate, fixed, nearest, ferrari, textbook),
// default, robust (compensated, watertight, exact, relative, merged, isolate, stable).
#pragma once

#include "soa/lanes.hpp"
#include "src/internal_api.hpp"

#include <cstdint>
#include <string>

namespace lanecast {

enum class SphereMethod : std::uint8_t { textbook, stable, stable_fma, compensated };
enum class TriangleMethod : std::uint8_t { moller_trumbore, watertight };
enum class DivisionMethod : std::uint8_t { exact, newton, estimate, reciprocal };
enum class OffsetMethod : std::uint8_t { fixed, relative };
enum class InterfaceMethod : std::uint8_t { nearest, merged };
enum class QuadricMethod : std::uint8_t { textbook, stable };
enum class TorusMethod : std::uint8_t { isolate, ferrari };

// Number of values of each knob (for the dispatcher and the report).
template <class E>
inline constexpr int kKnobValues = 0;
template <>
inline constexpr int kKnobValues<SphereMethod> = 4;
template <>
inline constexpr int kKnobValues<TriangleMethod> = 2;
template <>
inline constexpr int kKnobValues<DivisionMethod> = 4;
template <>
inline constexpr int kKnobValues<OffsetMethod> = 2;
template <>
inline constexpr int kKnobValues<InterfaceMethod> = 2;
template <>
inline constexpr int kKnobValues<QuadricMethod> = 2;
template <>
inline constexpr int kKnobValues<TorusMethod> = 2;

// Bits for Kind::accuracy_knobs: which knobs change a kind's kernels.
inline constexpr unsigned kKnobSphere = 1u << 0;
inline constexpr unsigned kKnobTriangle = 1u << 1;
inline constexpr unsigned kKnobDivision = 1u << 2;
inline constexpr unsigned kKnobQuadric = 1u << 3;
inline constexpr unsigned kKnobTorus = 1u << 4;

// The compile-time policy tag of a kernel instantiation.
template <SphereMethod S = SphereMethod::stable_fma, TriangleMethod T = TriangleMethod::watertight,
          DivisionMethod D = DivisionMethod::exact, QuadricMethod Q = QuadricMethod::stable,
          TorusMethod R = TorusMethod::isolate>
struct Accuracy {
    static constexpr SphereMethod sphere = S;
    static constexpr TriangleMethod triangle = T;
    static constexpr DivisionMethod division = D;
    static constexpr QuadricMethod quadric = Q;
    static constexpr TorusMethod torus = R;
};
using DefaultAccuracy = Accuracy<>;

// The run-time selection (scene "render": {"accuracy": ...}, command line --accuracy).
struct AccuracyConfig {
    SphereMethod sphere = DefaultAccuracy::sphere;
    TriangleMethod triangle = DefaultAccuracy::triangle;
    DivisionMethod division = DefaultAccuracy::division;
    OffsetMethod offset = OffsetMethod::relative;
    InterfaceMethod interfaces = InterfaceMethod::merged;
    QuadricMethod quadric = DefaultAccuracy::quadric;
    TorusMethod torus = DefaultAccuracy::torus;

    // True when every kernel knob is at its default (offset and interfaces are not kernel knobs).
    bool kernels_default() const noexcept {
        return sphere == DefaultAccuracy::sphere && triangle == DefaultAccuracy::triangle &&
               division == DefaultAccuracy::division && quadric == DefaultAccuracy::quadric &&
               torus == DefaultAccuracy::torus;
    }
    // True when some kernel uses a hardware estimate (results then differ scalar vs SIMD).
    bool uses_estimates() const noexcept {
        return division == DivisionMethod::newton || division == DivisionMethod::estimate;
    }
    friend bool operator==(const AccuracyConfig&, const AccuracyConfig&) = default;
};

// A tag for the tracers: pick the kernel instantiation per kind from `config` (dispatch.hpp).
struct RuntimeAccuracy {
    AccuracyConfig config;
};

// Parses "MODE[,knob=value...]" or "knob=value[,...]" (base mode: default). Modes: fast, default,
// robust. Throws std::invalid_argument with a message naming the bad token and the valid choices.
// With `base`, a spec of only knob=value items applies on top of base (command-line overrides of
// the scene's setting); a spec starting with a mode name ignores base.
LANECAST_INTERNAL_API AccuracyConfig parse_accuracy(const std::string& spec);
AccuracyConfig parse_accuracy(const std::string& spec, const AccuracyConfig& base);
// The canonical spelling "sphere=...,triangle=...,division=...,offset=...,quadric=...,torus=...".
std::string format_accuracy(const AccuracyConfig& c);
// The mode's name when c equals a named mode, else "custom".
std::string accuracy_mode_name(const AccuracyConfig& c);
// A spelling parse_accuracy() reads back to c: the mode's name, or format_accuracy(c).
std::string accuracy_spec(const AccuracyConfig& c);
AccuracyConfig accuracy_mode(const std::string& name);  // throws std::invalid_argument

const char* knob_value_name(SphereMethod m) noexcept;
const char* knob_value_name(TriangleMethod m) noexcept;
const char* knob_value_name(DivisionMethod m) noexcept;
const char* knob_value_name(OffsetMethod m) noexcept;
const char* knob_value_name(InterfaceMethod m) noexcept;
const char* knob_value_name(QuadricMethod m) noexcept;
const char* knob_value_name(TorusMethod m) noexcept;

// ---- division variants (used by the kernels) -------------------------------------------------

// 1 / b: exact (exact and reciprocal); estimate + one Newton-Raphson step r' = r + r (1 - b r) (two fma, ~full float
// precision; b = 0 or +-inf give NaN instead of +-inf / 0, which every kernel rejects as a miss);
// or the raw estimate (relative error <= 1.5 * 2^-12 on AVX).
template <DivisionMethod D, class V>
inline V reciprocal(const V& b) noexcept {
    if constexpr (D == DivisionMethod::exact || D == DivisionMethod::reciprocal) {
        return V(1) / b;
    } else if constexpr (D == DivisionMethod::newton) {
        const V r = simd::rcp_estimate(b);
        return simd::fma(r, simd::fma(simd::neg(b), r, V(1)), r);
    } else {
        return simd::rcp_estimate(b);
    }
}

// a / b: the exact quotient, or a times the chosen reciprocal.
template <DivisionMethod D, class V>
inline V quotient(const V& a, const V& b) noexcept {
    if constexpr (D == DivisionMethod::exact) {
        return a / b;
    } else {
        return a * reciprocal<D>(b);
    }
}

}  // namespace lanecast
