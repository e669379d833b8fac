// SPDX-License-Identifier: Apache-2.0
// src/geometry/accuracy.cpp — parsing and printing of accuracy specifications ("robust",
// "default,sphere=textbook,triangle=moller_trumbore"), shared by the scene loader and the CLI.
#include "src/geometry/accuracy.hpp"

#include <array>
#include <stdexcept>
#include <string_view>

namespace lanecast {

namespace {

template <class E>
struct KnobNames;
template <>
struct KnobNames<SphereMethod> {
    static constexpr const char* knob = "sphere";
    static constexpr std::array<const char*, 4> values{"textbook", "stable", "stable_fma", "compensated"};
};
template <>
struct KnobNames<TriangleMethod> {
    static constexpr const char* knob = "triangle";
    static constexpr std::array<const char*, 2> values{"moller_trumbore", "watertight"};
};
template <>
struct KnobNames<DivisionMethod> {
    static constexpr const char* knob = "division";
    static constexpr std::array<const char*, 4> values{"exact", "newton", "estimate", "reciprocal"};
};
template <>
struct KnobNames<OffsetMethod> {
    static constexpr const char* knob = "offset";
    static constexpr std::array<const char*, 2> values{"fixed", "relative"};
};
template <>
struct KnobNames<InterfaceMethod> {
    static constexpr const char* knob = "interfaces";
    static constexpr std::array<const char*, 2> values{"nearest", "merged"};
};
template <>
struct KnobNames<QuadricMethod> {
    static constexpr const char* knob = "quadric";
    static constexpr std::array<const char*, 2> values{"textbook", "stable"};
};
template <>
struct KnobNames<TorusMethod> {
    static constexpr const char* knob = "torus";
    static constexpr std::array<const char*, 2> values{"isolate", "ferrari"};
};

template <class E>
std::string choices() {
    std::string s;
    for (const char* v : KnobNames<E>::values) s += (s.empty() ? "" : ", ") + std::string(v);
    return s;
}

template <class E>
bool set_knob(std::string_view key, std::string_view value, E& out) {
    if (key != KnobNames<E>::knob) return false;
    for (std::size_t i = 0; i < KnobNames<E>::values.size(); ++i) {
        if (value == KnobNames<E>::values[i]) {
            out = static_cast<E>(i);
            return true;
        }
    }
    throw std::invalid_argument("unknown " + std::string(key) + " variant '" + std::string(value) +
                                "' (choose one of " + choices<E>() + ")");
}

template <class E>
const char* name_of(E e) noexcept {
    return KnobNames<E>::values[static_cast<std::size_t>(e)];
}

}  // namespace

const char* knob_value_name(SphereMethod m) noexcept { return name_of(m); }
const char* knob_value_name(TriangleMethod m) noexcept { return name_of(m); }
const char* knob_value_name(DivisionMethod m) noexcept { return name_of(m); }
const char* knob_value_name(OffsetMethod m) noexcept { return name_of(m); }
const char* knob_value_name(InterfaceMethod m) noexcept { return name_of(m); }
const char* knob_value_name(QuadricMethod m) noexcept { return name_of(m); }
const char* knob_value_name(TorusMethod m) noexcept { return name_of(m); }

AccuracyConfig accuracy_mode(const std::string& name) {
    AccuracyConfig c;
    if (name == "default") return c;
    if (name == "fast") {
        c.sphere = SphereMethod::textbook;
        c.triangle = TriangleMethod::moller_trumbore;
        c.division = DivisionMethod::estimate;
        c.offset = OffsetMethod::fixed;
        c.interfaces = InterfaceMethod::nearest;
        c.quadric = QuadricMethod::textbook;
        c.torus = TorusMethod::ferrari;
        return c;
    }
    if (name == "robust") {
        c.sphere = SphereMethod::compensated;
        return c;
    }
    throw std::invalid_argument("unknown accuracy mode '" + name + "' (choose fast, default or robust, then knob=value overrides)");
}

AccuracyConfig parse_accuracy(const std::string& spec) { return parse_accuracy(spec, AccuracyConfig{}); }

AccuracyConfig parse_accuracy(const std::string& spec, const AccuracyConfig& base) {
    AccuracyConfig c = base;
    std::size_t pos = 0;
    bool first = true;
    if (spec.empty()) throw std::invalid_argument("empty accuracy specification (e.g. 'default' or 'fast,sphere=stable')");
    while (pos <= spec.size()) {
        const std::size_t comma = spec.find(',', pos);
        const std::string token = spec.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
        pos = comma == std::string::npos ? spec.size() + 1 : comma + 1;
        const std::size_t eq = token.find('=');
        if (eq == std::string::npos) {
            if (!first) throw std::invalid_argument("the mode name '" + token + "' must come first, before knob=value overrides");
            c = accuracy_mode(token);
        } else {
            const std::string_view key(token.data(), eq);
            const std::string_view value(token.data() + eq + 1, token.size() - eq - 1);
            const bool known = set_knob(key, value, c.sphere) || set_knob(key, value, c.triangle) ||
                               set_knob(key, value, c.division) || set_knob(key, value, c.offset) ||
                               set_knob(key, value, c.interfaces) || set_knob(key, value, c.quadric) || set_knob(key, value, c.torus);
            if (!known)
                throw std::invalid_argument("unknown accuracy knob '" + std::string(key) +
                                            "' (knobs: sphere, triangle, division, offset, interfaces, quadric, torus)");
        }
        first = false;
    }
    return c;
}

std::string format_accuracy(const AccuracyConfig& c) {
    return std::string("sphere=") + name_of(c.sphere) + ",triangle=" + name_of(c.triangle) + ",division=" +
           name_of(c.division) + ",offset=" + name_of(c.offset) + ",interfaces=" + name_of(c.interfaces) + ",quadric=" + name_of(c.quadric) + ",torus=" +
           name_of(c.torus);
}

std::string accuracy_spec(const AccuracyConfig& c) {
    const std::string mode = accuracy_mode_name(c);
    return mode == "custom" ? format_accuracy(c) : mode;
}

std::string accuracy_mode_name(const AccuracyConfig& c) {
    for (const char* m : {"default", "fast", "robust"})
        if (c == accuracy_mode(m)) return m;
    return "custom";
}

}  // namespace lanecast
