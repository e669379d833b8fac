// SPDX-License-Identifier: Apache-2.0
// src/shapes/csg_format.cpp — CsgBinding's scene-format types: accepted keys and parsers.
//
// Part of the JSON component (lanecast_scene_json); the loader (src/scene/load_scene.cpp) reads
// every registered type through object_types() (src/scene/object_types.hpp). Each parser sees
// its object's keys already checked (Fields) and fails at the offending value.
#include "src/shapes/csg.hpp"

#include "src/geometry/csg.hpp"
#include "src/scene/json_walker.hpp"
#include "src/scene/object_types.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace lanecast::scene {

namespace {

// {"type": "csg", "operation": "union" | "merge" | "intersection" | "difference", "children": [...]}
CsgDesc parse_csg(const Fields& f) {
    const Walker& w = f.walker();
    const Node opn = f.get("operation");
    const std::string op = w.string(opn);
    static const std::pair<std::string_view, CsgOp> kOps[] = {{"union", CsgOp::union_},
                                                              {"merge", CsgOp::union_},
                                                              {"intersection", CsgOp::intersection},
                                                              {"difference", CsgOp::difference}};
    const auto it = std::find_if(std::begin(kOps), std::end(kOps), [&](const auto& e) { return e.first == op; });
    if (it == std::end(kOps)) {
        std::vector<std::string_view> names;
        for (const auto& e : kOps) names.push_back(e.first);
        w.fail(opn, "unknown csg operation '" + shortened(op) + "'" + suggestion(op, names) +
                        " (known: 'union', 'merge', 'intersection', 'difference')");
    }
    CsgDesc c;
    c.op = it->second;
    const Node list = f.get("children");
    const std::vector<Node> children = w.array(list);
    const std::size_t least = c.op == CsgOp::difference ? 2 : 1;
    if (children.size() < least)
        w.fail(list, "a csg " + op + " needs at least " + std::to_string(least) + " children, got " +
                         std::to_string(children.size()));
    for (const Node& child : children) {
        const ObjectParser& type = lookup_type(w, child, csg_child_parsers(), "csg child");
        const Fields cf(w, child, type.keys, "a csg child");
        ObjectDesc o;
        o.where = w.source().at(static_cast<std::size_t>(child->getOffsetStart()), child.path);
        // A child's own material (its surfaces, and those of its children that name none);
        // without one it has its parent's.
        o.has_material = false;
        if (auto m = cf.find("material")) o.material = w.material_index(*m, o.material_name), o.has_material = true;
        o.shape = type.parse(cf);
        if (auto inv = cf.find("inverse")) o.inverse = w.boolean(*inv);
        if (auto t = cf.find("transform")) {
            o.transform = parse_transform(w, *t);
            o.transformed = true;
        }
        c.children.push_back(std::move(o));
    }
    return c;
}

}  // namespace

std::vector<ObjectType<CsgDesc>> CsgBinding::object_types() {
    return {{"csg", {"operation", "children"}, parse_csg}};
}

}  // namespace lanecast::scene
