// SPDX-License-Identifier: Apache-2.0
// src/scene/object_types.hpp — the loader's table of object types, made from the shape list.
//
// One row per scene-format "type" of every registered binding (src/shapes/shape_list.hpp), in
// list order (the order of the "known: ..." message): its name, every key it accepts ("type",
// "material", the binding's own keys, "transform"), and its parser. Part of the JSON component.
#pragma once

#include "src/scene/description.hpp"

#include <functional>
#include <initializer_list>
#include <string_view>
#include <vector>

namespace lanecast::scene {

class Fields;  // src/scene/json_walker.hpp

struct ObjectParser {
    std::string_view name;                // the "type" value
    std::vector<std::string_view> keys;   // every key the object accepts
    std::function<Shape(const Fields&)> parse;
};

// Every registered object type, as a top-level object.
const std::vector<ObjectParser>& object_parsers();

// The types of kCsgChildTypes (src/shapes/csg.hpp) as CSG children: no "material" (the CSG
// object's is used), and the binding's child keys where it gives them.
const std::vector<ObjectParser>& csg_child_parsers();

}  // namespace lanecast::scene
