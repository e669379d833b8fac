// SPDX-License-Identifier: Apache-2.0
// src/api/scene_json.cpp — lanecast::load_file and load_json: the JSON loader into a Scene.
//
// The loader (src/scene/load_scene.cpp) reads, validates and budgets the file into a
// scene::Description; the Scene takes it over uncommitted, object i of the file as ObjectId i.
#include "lanecast/scene_json.hpp"

#include "src/api/scene_data.hpp"
#include "src/scene/budget.hpp"
#include "src/scene/load_scene.hpp"

namespace lanecast {

namespace {
scene::Limits limits_of(const LoadOptions& o) {
    scene::Limits l = scene::default_limits();
    if (o.max_memory != 0) l.max_memory = o.max_memory;
    if (o.max_rays != 0) l.max_rays = o.max_rays;
    l.width = o.width;
    l.height = o.height;
    return l;
}
}  // namespace

Scene load_file(const std::string& path, const LoadOptions& options) {
    return scene_from_description(scene::load_scene(path, limits_of(options)));
}

Scene load_json(std::string_view text, const std::string& name, const LoadOptions& options) {
    return scene_from_description(scene::parse_scene(text, name, limits_of(options)));
}

}  // namespace lanecast
