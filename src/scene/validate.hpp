// SPDX-License-Identifier: Apache-2.0
// src/scene/validate.hpp — the JSON loader's value checks, on a Description built in code.
//
// lanecast::Scene::commit() runs it before compile: a scene built in code must satisfy every
// invariant description.hpp states, as one loaded by load_scene does.
#pragma once

#include "src/scene/description.hpp"

namespace lanecast::scene {

// Throws SceneError(d.name, SceneErrorKind::invalid, where, message) for the first value that
// breaks an invariant; where.line = 0 and where.path is the JSON path the value would have in
// the scene format ("objects[3].radius").
void validate(const Description& d);

}  // namespace lanecast::scene
