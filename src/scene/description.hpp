// SPDX-License-Identifier: Apache-2.0
// src/scene/description.hpp — scene::Description: a validated scene file as plain structs.
//
// The first stage of the data flow (docs/design.md, "Data in structure-of-arrays"): scene file -> Description -> compile ->
// CompiledScene. Values are kept as written (double precision, directions not yet normalised,
// materials by name and index) together with the SourceLocation of every object, light and
// material, so later stages can still point at the file. load_scene() guarantees every
// invariant stated in the comments below; docs/scene-format.md is the user-facing definition.
//
// A shape's description struct, parser, checks and compile step live in its binding
// (src/shapes/<shape>.hpp, docs/adding-a-shape.md); Shape is the variant of them.
#pragma once

#include "soa/lights.hpp"
#include "soa/transform.hpp"
#include "soa/vec3.hpp"
#include "src/geometry/accuracy.hpp"
#include "src/scene/scene_error.hpp"
#include "src/shapes/shape_list.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace lanecast::scene {

inline constexpr int kFormatVersion = 1;   // the "lanecast" field this code reads
inline constexpr int kMaxImageSize = 16384;

struct ImageDesc {
    int width = 640, height = 480;   // 1..kMaxImageSize
};

// Pinhole camera (docs/workloads.md): eye != target, up not parallel to target - eye, 0 < fov < 180.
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
    double transparency = 0.0;       // 0..1: untinted transmission (POV-Ray's transmit)
    double filter = 0.0;             // 0..1: transmission tinted by color (POV-Ray's filter);
                                     // kt = transparency + filter <= 1, transmitted colour
                                     // transparency + filter * color
    double ior = 1.0;                // > 0: index of refraction (inside / outside)
    Vec3d absorption{0, 0, 0};       // >= 0 per unit length: Beer-Lambert inside the solid

    double kt() const noexcept { return transparency + filter; }
    SourceLocation where;
};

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
    bool area_cone = false;          // rect, disc: a cone (cone_angle, falloff, soft_edge) around
                                     // direction (disc: its normal; rect: given or cross(u, v))
    bool centre_highlights = false;  // rect, disc: highlights from the centre, not each sample
    bool adaptive = false;           // rect, disc: the other samples only where the first disagree
    SourceLocation where;
};

// The shapes: one alternative per registered binding (src/shapes/shape_list.hpp), each holding
// its own description struct (SphereDesc, MeshDesc, CsgDesc, ...) with the invariants it states.
using Shape = ShapeList::Variant;

struct ObjectDesc {
    Shape shape;
    Affine3 transform;               // object to world ("transform" steps composed in order); invertible
    bool transformed = false;        // a "transform" key was given
    std::string material_name;
    std::int32_t material = 0;       // index into Description::materials
    bool has_material = true;        // a CSG child: false takes its parent's material
    bool inverse = false;            // a CSG child: its complement (POV-Ray's inverse)
    bool casts_shadow = true;        // false: "no_shadow", shadow rays pass through it
    SourceLocation where;
};

// Marks in `used` every material the object's surfaces show: its own and, for a CSG object,
// those its children name (indices out of range are skipped: validate() reports them).
inline void mark_used_materials(const ObjectDesc& o, std::vector<bool>& used) {
    if (o.has_material && o.material >= 0 && static_cast<std::size_t>(o.material) < used.size())
        used[static_cast<std::size_t>(o.material)] = true;
    if (const auto* c = std::get_if<CsgDesc>(&o.shape))
        for (const ObjectDesc& child : c->children) mark_used_materials(child, used);
}

struct RenderDesc {
    double shadow_offset = 1.0e-5;   // >= 0; see CompiledScene::shadow_offset
    AccuracyConfig accuracy;         // "accuracy": "MODE[,knob=value...]" (src/geometry/accuracy.hpp)
    int max_depth = 5;               // 0..16: reflection/refraction bounces
    double min_weight = 1.0 / 255;   // 0..1: a secondary ray (or light through glass) whose weight's
                                     // largest component is below it is not traced (adaptive depth)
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
