// SPDX-License-Identifier: Apache-2.0
// src/scene/checker.hpp — Checker: the JSON loader's value checks on values (validate.hpp).
//
// The checks of the loader's Walker (src/scene/json_walker.hpp), on values instead of JSON
// nodes, with the loader's message text; every failure throws SceneError at a JSON path with
// line and column 0. validate() (src/scene/validate.cpp) and each shape binding's check step
// (src/shapes/) use it, so a Description built in code gets the messages a file would.
#pragma once

#include "soa/transform.hpp"
#include "src/scene/description.hpp"
#include "src/scene/scene_error.hpp"
#include "src/scene/value_checks.hpp"

#include <cmath>
#include <string>
#include <string_view>

namespace lanecast::scene {

inline std::string index_path(const std::string& parent, std::size_t i) { return parent + "[" + std::to_string(i) + "]"; }
inline std::string key_path(const std::string& parent, std::string_view key) { return member_path(parent, key); }

// Every failure throws SceneError(d.name, SceneErrorKind::invalid, {0, 0, path}, message).
class Checker {
public:
    explicit Checker(const Description& d) : d_(d) {}

    [[noreturn]] void fail(const std::string& path, const std::string& message) const {
        throw SceneError(d_.name, SceneErrorKind::invalid, SourceLocation{0, 0, path}, message);
    }

    double number(const std::string& path, double v) const {
        if (!std::isfinite(v)) fail(path, "number is not finite: " + format_number(v));
        if (std::abs(v) > kFloatMax) fail(path, "number " + format_number(v) + " is outside the 32-bit float range");
        return v;
    }
    void integer(const std::string& path, long long v, long long lo, long long hi, const char* what) const {
        if (v < lo || v > hi)
            fail(path, std::string(what) + " must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
                           std::to_string(v));
    }
    void vec3(const std::string& path, const Vec3d& v) const {
        number(index_path(path, 0), v.x), number(index_path(path, 1), v.y), number(index_path(path, 2), v.z);
    }
    void color(const std::string& path, const Vec3d& v) const {
        const double c[3] = {v.x, v.y, v.z};
        for (std::size_t k = 0; k < 3; ++k)
            if (number(index_path(path, k), c[k]) < 0)
                fail(index_path(path, k), "colour components must be >= 0, got " + format_number(c[k]));
    }
    void direction(const std::string& path, const Vec3d& v, const char* what) const {
        vec3(path, v);
        if (v.x == 0 && v.y == 0 && v.z == 0) fail(path, std::string(what) + " must not be the zero vector");
    }
    void at_least(const std::string& path, double v, double lo, bool inclusive, const char* what) const {
        number(path, v);
        if (inclusive ? !(v >= lo) : !(v > lo))
            fail(path, std::string(what) + " must be " + (inclusive ? ">= " : "> ") + format_number(lo) + ", got " +
                           format_number(v));
    }
    void in_open_range(const std::string& path, double v, double lo, double hi, bool hi_inclusive, const char* what) const {
        number(path, v);
        if (!(v > lo && (hi_inclusive ? v <= hi : v < hi)))
            fail(path, std::string(what) + " must be in (" + format_number(lo) + ", " + format_number(hi) +
                           (hi_inclusive ? "]" : ")") + ", got " + format_number(v));
    }

    const Description& description() const noexcept { return d_; }

private:
    const Description& d_;
};

// An object's transform: finite, in float range both ways, invertible.
inline void check_transform(const Checker& c, const std::string& p, const Affine3& m) {
    const std::string at = key_path(p, "transform");
    if (!m.all_finite()) c.fail(at, "the transform has an entry that is not finite (NaN or Inf)");
    const auto within_float_range = [](const Affine3& a) {
        for (const auto& row : a.m)
            for (double v : row)
                if (!(std::abs(v) <= kFloatMax)) return false;
        return true;
    };
    const char* overflow = "the transform overflows the 32-bit float range "
                           "(an entry of its matrix or of its inverse is over 3.4e38)";
    if (!within_float_range(m)) c.fail(at, overflow);
    if (!m.invertible()) c.fail(at, "the composed transform is singular or too ill-conditioned");
    if (!within_float_range(m.inverse())) c.fail(at, overflow);
}

// The "type" name the scene format gives a shape (a MeshDesc is written "triangles"), and the
// checks of its binding (validate.cpp); CSG solids check their children through them.
const char* shape_format_name(const Shape& s);
void check_shape(const Checker& c, const std::string& path, const Shape& s);

}  // namespace lanecast::scene
