// SPDX-License-Identifier: Apache-2.0
// src/scene/validate.hpp — the JSON loader's value checks, run on a Description built in code.
//
// load_scene() guarantees the invariants stated in description.hpp for what it reads; a
// Description filled in code (lanecast::Scene, src/api/) has had no such check, so
// lanecast::Scene::commit() calls validate() before compile(). validate() makes every check the
// loader makes on values, in the loader's order, with the loader's message text; checks that
// concern only JSON (syntax, keys, types, "give either a or b") have nothing to check here, and
// the loader's memory and ray budgets are not values (they stay with the loader and commit).
// Numbers in messages are printed with format_number (value_checks.hpp): a value written in a
// file the way it prints gives the same message from both ("got -1", "got 1e+39").
//
// Where the format has two spellings of one thing, the path names the one a single-loop shape
// is written with: a polygon of one loop is "vertices", of several "loops"; a prism of one loop
// "profile", of several "loops". Where the loader points at another value when a key is left
// out of the file (the camera for an unwritten "up", a material's colour for a default
// coefficient, a light's colour for a default intensity), validate() always names the key
// itself, and a specular term is "ks * specular_color". Every Description that load_scene()
// returns passes.
#pragma once

#include "src/scene/description.hpp"

namespace lanecast::scene {

// Throws SceneError(d.name, SceneErrorKind::invalid, where, message) for the first value that
// breaks an invariant of description.hpp, with where.line = where.column = 0 and where.path the
// JSON path the value would have in the scene format ("objects[3].radius",
// "lights[0].cone_angle", "materials.glass.ior", "camera.up", "render.max_depth",
// "image.width"). Beyond the loader's checks it also checks what only code can get wrong:
// material names unique, object material indices in range, enum values in range, transforms
// finite, and a mesh's caller buffers (MeshBuffers: non-null where counted, strides, at most
// INT32_MAX vertices, every index below the vertex count, coordinates and normals finite).
// Reads d and the mesh buffers it points to, changes nothing; safe to call from several threads
// on one Description. Throws std::bad_alloc when memory runs out.
void validate(const Description& d);

}  // namespace lanecast::scene
