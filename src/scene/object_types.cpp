// SPDX-License-Identifier: Apache-2.0
// src/scene/object_types.cpp — the loader's object type tables from the shape list (object_types.hpp).
#include "src/scene/object_types.hpp"

#include "src/scene/json_walker.hpp"
#include "src/shapes/shape_list.hpp"

#include <algorithm>
#include <string>

namespace lanecast::scene {

namespace {

// Rows for every scene-format type of every binding; `child`: the keys a CSG child accepts.
std::vector<ObjectParser> make_parsers(bool child) {
    std::vector<ObjectParser> out;
    ShapeList::for_each([&](auto binding) {
        using Binding = typename decltype(binding)::type;
        using Desc = typename Binding::Description;
        for (const ObjectType<Desc>& type : Binding::object_types()) {
            std::vector<std::string_view> keys = {"type", "material"};  // a CSG child's is optional
            const auto& own = child && !type.child_keys.empty() ? type.child_keys : type.keys;
            keys.insert(keys.end(), own.begin(), own.end());
            keys.push_back("transform");
            if (child) keys.push_back("inverse");
            if (!child) keys.push_back("no_shadow");
            out.push_back({type.name, std::move(keys), [parse = type.parse](const Fields& f) { return Shape(parse(f)); }});
        }
    });
    return out;
}

}  // namespace

const std::vector<ObjectParser>& object_parsers() {
    static const std::vector<ObjectParser> parsers = make_parsers(false);
    return parsers;
}

const std::vector<ObjectParser>& csg_child_parsers() {
    static const std::vector<ObjectParser> parsers = [] {
        const std::vector<ObjectParser> all = make_parsers(true);
        std::vector<ObjectParser> out;
        for (std::string_view name : kCsgChildTypes)
            out.push_back(*std::find_if(all.begin(), all.end(), [&](const ObjectParser& p) { return p.name == name; }));
        return out;
    }();
    return parsers;
}

}  // namespace lanecast::scene
