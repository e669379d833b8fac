// SPDX-License-Identifier: Apache-2.0
// src/scene/compiled_scene.hpp — what scene::compile produces and the renderer consumes.
//
// Plain SoA tables (one per primitive kind), materials, lights, the camera and the EffectSet.
// Nothing here refers back to the scene description: the data flow runs one way
// (docs/design.md, "Data in structure-of-arrays": Description -> compile -> CompiledScene -> render_tile -> framebuffer).
#pragma once

#include "soa/bounds.hpp"
#include "soa/lights.hpp"
#include "soa/materials.hpp"
#include "src/geometry/accuracy.hpp"
#include "src/geometry/registry.hpp"
#include "src/shading/effects.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lanecast {

struct Bvh;  // src/accel/bvh.hpp

// Pinhole camera, docs/workloads.md's definition: eye, target, up, vertical field of view.
struct CameraSpec {
    Vec3<double> eye{0, 0, -5};
    Vec3<double> target{0, 0, 0};
    Vec3<double> up{0, 1, 0};
    double fov_y_degrees = 45.0;
};

struct CompiledScene {
    std::string name;           // the scene file's name
    int width = 640, height = 480;
    CameraSpec camera;
    Vec3<float> background{0, 0, 0};
    PrimitiveTables tables;     // one SoA table per registered kind
    MaterialSoA materials;
    std::vector<std::string> material_names;
    LightTable lights;
    EffectSet effects;
    Bounds3f bounds;            // of the bounded primitives
    // Shadow rays start at the hit point moved off the surface along the normal by
    // shadow_offset * (max |p_i| + scale), a distance relative to the coordinates' magnitude
    // (their rounding error), not a fixed epsilon; see src/render/spawn.hpp.
    float shadow_offset = 1.0e-5f;
    // Render settings: reflection/refraction bounces, pixel samples (stratified jitter)
    // and the adaptive threshold (>= 0: supersample only pixels whose neighbours differ more).
    int max_depth = 5;
    // Adaptive depth (POV-Ray's adc_bailout): a reflected or refracted ray whose throughput's
    // largest component is below min_weight is not traced, and light through transparent
    // surfaces below it counts as blocked. 0 traces every branch to max_depth.
    float min_weight = 1.0f / 255.0f;
    int samples_per_pixel = 1;
    float adaptive_threshold = -1.0f;
    // Which kernel variants the tracers run and how shadow rays are offset
    // (src/geometry/accuracy.hpp): the scene's "render": {"accuracy": ...}, or the command line's --accuracy.
    AccuracyConfig accuracy;
    // The BVH over the bounded primitives, built by build_bvh_into()
    // (src/scene/acceleration.hpp); null until then, and the tracers fall back to brute force.
    std::shared_ptr<const Bvh> bvh;
    // When some object casts no shadow (its "no_shadow"): the scene of the objects that do, with
    // its own tables and BVH, which shadow rays trace instead (src/render/integrator.hpp). Null
    // when every object casts shadows. Shared by copies of the scene; never null inside it.
    std::shared_ptr<CompiledScene> shadow_casters;
    // row_owner[kind_id<Kind>][r]: the index in Description::objects of the object that made row
    // r of Kind's table (the public API names hits by it).
    std::array<std::vector<std::uint32_t>, PrimitiveKinds::size> row_owner;
};

}  // namespace lanecast
