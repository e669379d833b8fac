// SPDX-License-Identifier: Apache-2.0
// src/scene/scene_sections.hpp — the loader's parts, one concern a file (all in the JSON component).
//
// load_scene.cpp is the top level (the text, JsonCpp, the root object, objects through the
// shape bindings' object_types.hpp); json_walker.hpp the generic value walk; json_strict_scan.cpp
// the RFC 8259 pre-pass; scene_lights.cpp the lights; scene_sections.cpp the materials,
// camera, image and render sections. Each parser checks its values in the order validate.cpp
// checks them, with the same messages.
#pragma once

#include "src/scene/description.hpp"

#include <string>

namespace lanecast::scene {

class Source;
class Walker;
struct Node;

inline constexpr int kMaxJsonNesting = 64;  // arrays and objects nested deeper are refused

// What JsonCpp lets through although RFC 8259 forbids it (malformed numbers, NUL bytes, raw
// control characters in strings, nesting past kMaxJsonNesting), refused at the offending
// character with a syntax SceneError.
void strict_json_scan(const Source& src);

LightDesc parse_light(const Walker& w, const Node& node);
MaterialDesc parse_material(const Walker& w, const std::string& name, const Node& node);
CameraDesc parse_camera(const Walker& w, const Node& node);
ImageDesc parse_image(const Walker& w, const Node& node);
RenderDesc parse_render(const Walker& w, const Node& node);

}  // namespace lanecast::scene
