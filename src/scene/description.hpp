// SPDX-License-Identifier: Apache-2.0
// src/scene/description.hpp — scene::Description: a validated scene file as plain structs.
//
// The first stage of the data flow (DESIGN.md §2): scene file -> Description -> compile ->
// CompiledScene. Values are kept as written (double precision, directions not yet normalised,
// materials by name and index) together with the SourceLocation of every object, light and
// material, so later stages can still point at the file. load_scene() guarantees every
// invariant stated in the comments below; docs/scene-format.md is the user-facing definition.
//
// Adding an object type: a struct here, an entry in Shape, a parser in load_scene.cpp's type
// table and a case in compile.cpp (the std::visit there fails to compile until it is added).
#pragma once

#include "soa/transform.hpp"
#include "soa/vec3.hpp"
#include "src/geometry/accuracy.hpp"
#include "src/scene/scene_error.hpp"
#include "src/geometry/blob.hpp"
#include "src/geometry/lathe.hpp"
#include "src/geometry/polygon.hpp"
#include "src/geometry/prism.hpp"
#include "src/geometry/quadric.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace lanecast::scene {

using Vec3d = Vec3<double>;

inline constexpr int kFormatVersion = 1;   // the "lanecast" field this code reads
inline constexpr int kMaxImageSize = 16384;

struct ImageDesc {
    int width = 640, height = 480;   // 1..kMaxImageSize
};

// Pinhole camera (WORKLOADS.md): eye != target, up not parallel to target - eye, 0 < fov < 180.
struct CameraDesc {
    Vec3d eye{0, 0, -5};
    Vec3d target{0, 0, 0};
    Vec3d up{0, 1, 0};
    double fov_y_degrees = 45.0;     // vertical field of view
    SourceLocation where;
};

// Phong material: colour components, ka, kd, ks and shininess all >= 0.
struct MaterialDesc {
    std::string name;
    Vec3d color{1, 1, 1};            // diffuse and ambient colour
    Vec3d specular_color{1, 1, 1};
    double ka = 0.1, kd = 0.9, ks = 0.0, shininess = 32.0;
    Vec3d emission{0, 0, 0};         // >= 0: light the surface emits (seen lit by itself)
    double reflectivity = 0.0;       // 0..1: Whitted mirror coefficient kr
    double transparency = 0.0;       // 0..1: Whitted transmission coefficient kt
    double ior = 1.0;                // > 0: index of refraction (inside / outside)
    SourceLocation where;
};

enum class LightType { point, directional, spot, headlight, rect, disc };

// How an area light (rect, disc) is simulated: `samples` points (soft shadows), or the classic
// cheap approximation, one point light at its centre (hard shadows, same total intensity).
enum class AreaSampling { area, center };

// One light; which fields are meaningful depends on type (see docs/scene-format.md).
// direction is non-zero (not normalised); spot lights given a "target" have it resolved to
// target - position here. 0 < cone_angle_degrees <= 90, falloff >= 0, intensity >= 0.
struct LightDesc {
    LightType type = LightType::point;
    Vec3d position{0, 0, 0};         // point, spot
    Vec3d direction{0, 0, 1};        // directional (the way light travels), spot
    Vec3d color{1, 1, 1};
    double intensity = 1.0;
    double cone_angle_degrees = 90;  // spot, headlight: half-angle of the cone
    double falloff = 0.0;            // spot, headlight: cos^falloff inside the cone
    double soft_edge_degrees = 0.0;  // spot, headlight: 0 <= soft_edge <= cone_angle
    bool shadows = true;
    Vec3d attenuation{1, 0, 0};      // all but directional: 1 / (c + l d + q d^2); >= 0, not all 0
    Vec3d edge_u{0, 0, 0}, edge_v{0, 0, 0};  // rect: full edge vectors, non-zero, not parallel
    double radius = 0.0;             // disc: > 0 (direction is its normal)
    int samples = 16;                // rect, disc: 1..4096
    AreaSampling sampling = AreaSampling::area;
    bool visible = false;            // rect, disc: rays see the glowing emitter
    SourceLocation where;
};

struct SphereDesc {
    Vec3d center{0, 0, 0};
    double radius = 1.0;             // > 0
};
struct PlaneDesc {
    Vec3d point{0, 0, 0};
    Vec3d normal{0, 1, 0};           // non-zero, not normalised
};
struct TriangleDesc {
    std::array<Vec3d, 3> vertices;
};
// An indexed triangle mesh (inline "triangles", a "mesh" file, or a tessellated "height_field" or
// "bicubic_patch", src/geometry/tessellate.hpp); every face index is in [0, vertices.size()).
// normals: empty (flat shading) or one object-space shading normal per vertex (unit, or zero for
// a vertex without one); compile maps them with the (T^-1)^T rule.
// A mesh built in code (lanecast::Scene::add_mesh) instead holds `buffers`: the caller's float
// vertex, index and normal buffers (or its own copy of them, Sharing::copy), read by compile
// straight into the triangle table; vertices, faces and normals then stay empty.
struct MeshBuffers;
struct MeshDesc {
    std::vector<Vec3d> vertices;
    std::vector<std::array<std::int32_t, 3>> faces;
    std::vector<Vec3d> normals;
    std::shared_ptr<const MeshBuffers> buffers;

    std::size_t vertex_count() const noexcept;
    std::size_t face_count() const noexcept;
    bool has_normals() const noexcept;
    Vec3d vertex(std::size_t i) const noexcept;
    std::array<std::int32_t, 3> face(std::size_t k) const noexcept;
    Vec3d normal(std::size_t i) const noexcept;
};
// Strided float buffers (strides in bytes). Indices are unsigned 32-bit in the caller's buffer;
// validate() checks each against vertex_count before compile reads through them.
struct MeshBuffers {
    const float* vertices = nullptr;
    std::size_t vertex_count = 0, vertex_stride = 12;
    const std::uint32_t* indices = nullptr;
    std::size_t triangle_count = 0, index_stride = 12;
    const float* normals = nullptr;  // null: flat; else one per vertex
    std::size_t normal_stride = 12;
    // Sharing::copy: the storage the pointers above point into.
    std::vector<float> own_vertices, own_normals;
    std::vector<std::uint32_t> own_indices;

    Vec3d vertex(std::size_t i) const noexcept {
        const auto* p = reinterpret_cast<const float*>(reinterpret_cast<const char*>(vertices) + i * vertex_stride);
        return {double(p[0]), double(p[1]), double(p[2])};
    }
    Vec3d normal(std::size_t i) const noexcept {
        const auto* p = reinterpret_cast<const float*>(reinterpret_cast<const char*>(normals) + i * normal_stride);
        return {double(p[0]), double(p[1]), double(p[2])};
    }
    std::array<std::uint32_t, 3> index(std::size_t k) const noexcept {
        const auto* p = reinterpret_cast<const std::uint32_t*>(reinterpret_cast<const char*>(indices) + k * index_stride);
        return {p[0], p[1], p[2]};
    }
};
inline std::size_t MeshDesc::vertex_count() const noexcept { return buffers ? buffers->vertex_count : vertices.size(); }
inline std::size_t MeshDesc::face_count() const noexcept { return buffers ? buffers->triangle_count : faces.size(); }
inline bool MeshDesc::has_normals() const noexcept { return buffers ? buffers->normals != nullptr : !normals.empty(); }
inline Vec3d MeshDesc::vertex(std::size_t i) const noexcept { return buffers ? buffers->vertex(i) : vertices[i]; }
inline Vec3d MeshDesc::normal(std::size_t i) const noexcept { return buffers ? buffers->normal(i) : normals[i]; }
// Only after validation: every index of `buffers` is below vertex_count (< 2^31).
inline std::array<std::int32_t, 3> MeshDesc::face(std::size_t k) const noexcept {
    if (!buffers) return faces[k];
    const auto f = buffers->index(k);
    return {static_cast<std::int32_t>(f[0]), static_cast<std::int32_t>(f[1]), static_cast<std::int32_t>(f[2])};
}

// A quadric surface (src/geometry/quadric.hpp): a named shape with semi-axes `radii` (all > 0),
// or shape raw with the 10 `coefficients` (xx, yy, zz, xy, xz, yz, x, y, z, k; not all 0).
// clipped: only the part inside the object-space box clip_min < clip_max stays.
struct QuadricDesc {
    QuadricShape shape = QuadricShape::ellipsoid;
    Vec3d radii{1, 1, 1};
    std::array<double, 10> coefficients{};
    bool clipped = false;
    Vec3d clip_min{0, 0, 0}, clip_max{0, 0, 0};
};
// A torus about the object's y axis through its origin: 0 < minor < major.
struct TorusDesc {
    double major = 1.0, minor = 0.25;
};

// A planar polygon (src/geometry/polygon.hpp): closed loops of coplanar vertices (each at least
// 3), filled by the even-odd rule; the first loop sets the plane and the front.
struct PolygonDesc {
    std::vector<std::vector<Vec3d>> loops;
};

// A prism (src/geometry/prism.hpp): profile loops of (x, z) pairs in the object's xz plane (each
// at least 3; the first with an area), filled by the even-odd rule, swept along y over
// [y_lo, y_hi] (y_lo < y_hi).
struct PrismDesc {
    std::vector<std::vector<std::pair<double, double>>> loops;
    double y_lo = 0, y_hi = 1;
};

// A lathe (src/geometry/lathe.hpp): a polyline profile of (r, y) points (r >= 0, at least 2)
// turned about the object's y axis.
struct LatheDesc {
    std::vector<std::pair<double, double>> profile;
};

// A blob (src/geometry/blob.hpp): threshold > 0 and 1..32 components (radius > 0, strength != 0,
// at least one strength > 0), in object space.
struct BlobDesc {
    double threshold = 0.5;
    std::vector<BlobComponent> components;
};

// An axis-aligned box min < max (object space); compiled as a CSG solid (src/geometry/csg.hpp).
struct BoxDesc {
    Vec3d min{-1, -1, -1}, max{1, 1, 1};
};

// A CSG solid (src/geometry/csg.hpp): the operation over its children, which are spheres,
// quadrics without a clip box, planes (the half-space behind them), boxes, tori or CSG solids, each with
// its own transform (applied before the parent's) and the parent's material. union: >= 1 child
// (POV-Ray's merge is the same here); intersection: >= 1; difference: >= 2 (the first minus all
// the others).
struct ObjectDesc;
enum class CsgOp { union_, intersection, difference };
struct CsgDesc {
    CsgOp op = CsgOp::union_;
    std::vector<ObjectDesc> children;
};

using Shape = std::variant<SphereDesc, PlaneDesc, TriangleDesc, MeshDesc, QuadricDesc, TorusDesc, PolygonDesc, PrismDesc,
                           LatheDesc, BoxDesc, CsgDesc, BlobDesc>;

struct ObjectDesc {
    Shape shape;
    Affine3 transform;               // object to world ("transform" steps composed in order); invertible
    bool transformed = false;        // a "transform" key was given
    std::string material_name;
    std::int32_t material = 0;       // index into Description::materials
    SourceLocation where;
};

struct RenderDesc {
    double shadow_offset = 1.0e-5;   // >= 0; see CompiledScene::shadow_offset
    AccuracyConfig accuracy;         // "accuracy": "MODE[,knob=value...]" (src/geometry/accuracy.hpp)
    int max_depth = 5;               // 0..16: reflection/refraction bounces
    int samples_per_pixel = 1;       // 1..256: stratified jittered samples per pixel
    double adaptive_threshold = -1;  // >= 0: supersample only where neighbours differ; < 0 off
    std::vector<std::string> disable_effects;  // effect names (src/shading/effects.hpp) switched off
    SourceLocation where;            // the "render" object (line 0 when the scene has none)
};

struct Description {
    std::string name;                // the file name given to load_scene / parse_scene
    ImageDesc image;
    CameraDesc camera;
    Vec3d background{0, 0, 0};
    Vec3d ambient{0, 0, 0};          // Ia
    std::vector<MaterialDesc> materials;   // in file order; names unique
    std::vector<LightDesc> lights;
    std::vector<ObjectDesc> objects;
    RenderDesc render;
};

}  // namespace lanecast::scene
