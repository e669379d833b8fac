// SPDX-License-Identifier: Apache-2.0
// src/scene/compile.hpp — Description -> CompiledScene (the second stage of docs/design.md, "Data in structure-of-arrays").
//
// Fills one SoA table per primitive kind (through table_of<Kind>), the material and light
// tables, the camera and image parameters, the bounds of the bounded primitives and the
// EffectSet: the effects the renderer must simulate for this scene, and no others.
#pragma once

#include "src/scene/compiled_scene.hpp"
#include "src/scene/description.hpp"

namespace lanecast::scene {

// `description` is expected to satisfy the invariants load_scene guarantees (description.hpp);
// for one built in code, out-of-range material or face indices throw std::out_of_range.
CompiledScene compile(const Description& description);

// Sets a headlight's position to `eye` and its direction to the unit view direction
// (target - eye, normalised in double, then rounded to float): compile() aims every headlight
// from the scene's camera, a render through another camera from that one, so both give the same
// bits for the same camera. eye != target.
void aim_headlight(Light& light, const Vec3d& eye, const Vec3d& target) noexcept;

}  // namespace lanecast::scene
