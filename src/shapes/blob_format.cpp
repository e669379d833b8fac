// SPDX-License-Identifier: Apache-2.0
// src/shapes/blob_format.cpp — BlobBinding's scene-format types: accepted keys and parsers.
//
// Part of the JSON component (lanecast_scene_json); the loader (src/scene/load_scene.cpp) reads
// every registered type through object_types() (src/scene/object_types.hpp). Each parser sees
// its object's keys already checked (Fields) and fails at the offending value.
#include "src/shapes/blob.hpp"

#include "src/scene/json_walker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace lanecast::scene {

namespace {

// {"type": "blob", "threshold": T, "field": "polynomial" | "exponential" (default polynomial),
//  "components": [{"center": [..], "radius": r, "strength": s} (a sphere) or
//                 {"from": [..], "to": [..], "radius": r, "strength": s} (a cylinder), ...]}
BlobDesc parse_blob(const Fields& f) {
    const Walker& w = f.walker();
    BlobDesc b;
    b.threshold = w.at_least(f.get("threshold"), 0.0, false, "threshold");
    if (auto field = f.find("field")) {
        const std::string name = w.string(*field);
        if (name == "exponential") b.field = BlobFieldKind::exponential;
        else if (name != "polynomial") w.fail(*field, "a blob's field is \"polynomial\" or \"exponential\", not \"" + name + "\"");
    }
    const Node list = f.get("components");
    const std::vector<Node> comps = w.array(list);
    if (comps.empty() || comps.size() > kMaxBlobComponents)
        w.fail(list, "a blob needs 1 to " + std::to_string(kMaxBlobComponents) + " components, got " +
                         std::to_string(comps.size()));
    bool positive = false;
    for (const Node& c : comps) {
        const Fields cf(w, c, {"center", "from", "to", "radius", "strength"}, "a blob component");
        BlobComponent k;
        const auto center = cf.find("center"), from = cf.find("from"), to = cf.find("to");
        if (center && (from || to)) w.fail(from ? *from : *to, "a blob component is a sphere (\"center\") or a cylinder (\"from\", \"to\"), not both");
        if (!center && !(from && to)) w.fail(c, "a blob component needs a \"center\" (a sphere) or \"from\" and \"to\" (a cylinder)");
        k.radius = w.at_least(cf.get("radius"), 0.0, false, "radius");
        if (center) {
            k.center = w.vec3(*center);
        } else {
            k.cylinder = true;
            k.center = w.vec3(*from);
            k.end = w.vec3(*to);
            if (!(length(k.end - k.center) > 1e-6 * k.radius)) w.fail(*to, "a cylinder's ends must lie apart (a sphere has a \"center\")");
        }
        if (auto s = cf.find("strength")) {
            k.strength = w.number(*s);
            if (k.strength == 0) w.fail(*s, "a component's strength must not be 0");
            if (b.field == BlobFieldKind::exponential && !(std::abs(k.strength) > kBlobCutoff * b.threshold))
                w.fail(*s, "an exponential component's |strength| must exceed 1e-4 x threshold (below it, it has no support)");
        }
        positive = positive || k.strength > 0;
        b.components.push_back(k);
    }
    if (!positive) w.fail(list, "a blob needs at least one component with strength > 0 (the others only subtract)");
    return b;
}

}  // namespace

std::vector<ObjectType<BlobDesc>> BlobBinding::object_types() {
    return {{"blob", {"threshold", "field", "components"}, parse_blob}};
}

}  // namespace lanecast::scene
