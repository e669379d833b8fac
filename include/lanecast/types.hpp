// SPDX-License-Identifier: Apache-2.0
// lanecast/types.hpp — the vocabulary of the public API: vectors, transforms, ids, errors.
//
// Plain value types with no dependency beyond the standard library. Nothing here names a SIMD,
// TBB or image type, so a program that includes lanecast's headers builds for any x86-64 (or
// other) target; lanecast picks its own instruction set at run time behind these declarations.
#pragma once

#include "lanecast/export.hpp"

#include <cstddef>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>

namespace lanecast {

// A point, direction or colour in double precision, as the scene format gives them. The
// renderer stores positions in float after applying transforms in double.
struct Double3 {
    double x = 0, y = 0, z = 0;
};

// Ids handed out by Scene: objects in the order they were added (a JSON scene numbers its
// "objects" array from 0), materials likewise, lights likewise.
using ObjectId = std::uint32_t;
using MaterialId = std::uint32_t;
inline constexpr ObjectId kNoObject = 0xFFFFFFFFu;  // Hit::object of a ray that hit nothing

// An affine map object -> world: 3 rows of [linear part | translation], row-major, in double.
// Steps compose left to right: translate(t).then(scale(2)) translates, then scales.
struct LANECAST_API Transform {
    double m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};

    static Transform identity() noexcept { return {}; }
    static Transform translate(Double3 t) noexcept;
    static Transform scale(Double3 s) noexcept;
    static Transform scale(double s) noexcept { return scale(Double3{s, s, s}); }
    // Rotations by `degrees` about an axis through the origin, right-handed.
    static Transform rotate_x(double degrees) noexcept;
    static Transform rotate_y(double degrees) noexcept;
    static Transform rotate_z(double degrees) noexcept;
    static Transform rotate(Double3 axis, double degrees) noexcept;  // axis non-zero
    // This map followed by `next` (next ∘ this).
    Transform then(const Transform& next) const noexcept;
};

// Which instantiation of the kernels runs: the widest SIMD lanes this CPU supports, or the
// scalar one (one ray at a time, the same templates on float), the oracle of the SIMD one.
// Both give bit-identical hits and pixels.
enum class Backend { simd, scalar };

// What a query or render call reports instead of throwing.
enum class Status {
    ok = 0,
    not_committed,     // the scene has not been committed (Scene::commit)
    invalid_argument,  // a null column the call needs, a tile outside the image, ...
    cpu_unsupported,   // this CPU lacks the instruction set the library was built for
    out_of_memory,     // a call without a scratch object could not allocate its working memory
    cancelled,         // render_image: the cancel flag was raised; the image is incomplete
};
LANECAST_API const char* status_name(Status s) noexcept;

// Rays traced by a render, by kind.
struct RayCounts {
    std::uint64_t primary = 0;      // camera rays (every pixel sample)
    std::uint64_t shadow = 0;       // towards point-like lights (point, directional, spot, headlight)
    std::uint64_t area_shadow = 0;  // towards sample points of area lights
    std::uint64_t reflection = 0;   // mirror rays of materials with reflectivity > 0
    std::uint64_t refraction = 0;   // transmitted rays of transparent materials (total internal
                                    // reflections included: they carry the transmitted share)
    std::uint64_t transmitted_shadow = 0;  // shadow rays continued past a transparent surface
    std::uint64_t interface_probe = 0;  // short rays past glass hits: is another surface at the joint?
    std::uint64_t pruned = 0;       // secondary rays not traced: weight below min_weight (not in total)

    RayCounts& operator+=(const RayCounts& o) noexcept {
        primary += o.primary;
        shadow += o.shadow;
        area_shadow += o.area_shadow;
        reflection += o.reflection;
        refraction += o.refraction;
        transmitted_shadow += o.transmitted_shadow;
        interface_probe += o.interface_probe;
        pruned += o.pruned;
        return *this;
    }
    std::uint64_t total() const noexcept {
        return primary + shadow + area_shadow + reflection + refraction + transmitted_shadow + interface_probe;
    }
};

// A rectangle of pixels [x0, x0 + width) x [y0, y0 + height), row 0 at the top of the image.
struct Tile {
    int x0 = 0, y0 = 0, width = 0, height = 0;
};

// The one exception type of the scene-building and loading calls (queries and renders never
// throw: they return Status). A JSON file's errors carry its name, line and column; a scene
// built in code has no position (line 0) and names the value by its path, e.g.
// "objects[3].radius". what() is one printable line:
//   FILE:LINE:COLUMN: error: MESSAGE (at PATH)     (JSON)
//   SCENE: error: MESSAGE (at PATH)                (built in code; SCENE is Scene's name)
class LANECAST_API Error : public std::runtime_error {
public:
    enum class Kind {
        io,       // a file could not be read
        syntax,   // not valid JSON
        invalid,  // a value that is not a valid scene, or one over a memory or ray budget
        usage,    // a call out of order (adding to a committed scene, ...)
    };
    Error(Kind kind, std::string file, int line, int column, std::string path, std::string message,
          const std::string& what);
    Kind kind() const noexcept { return kind_; }
    const std::string& file() const noexcept { return file_; }
    int line() const noexcept { return line_; }  // 1-based; 0 when there is no position
    int column() const noexcept { return column_; }
    const std::string& path() const noexcept { return path_; }        // JSON path of the value
    const std::string& message() const noexcept { return message_; }  // without file and position

private:
    Kind kind_;
    std::string file_;
    int line_, column_;
    std::string path_, message_;
};

// What commit() throws when memory runs out (a std::bad_alloc, so existing handlers catch it):
// what() names the step, e.g. "out of memory while building the BVH (2093058 primitives)".
class LANECAST_API OutOfMemory : public std::bad_alloc {
public:
    explicit OutOfMemory(std::string what) : what_(std::move(what)) {}
    const char* what() const noexcept override { return what_.c_str(); }

private:
    std::string what_;
};

}  // namespace lanecast
