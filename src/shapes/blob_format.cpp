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

// {"type": "blob", "threshold": T, "components": [{"center": [..], "radius": r, "strength": s}, ...]}
BlobDesc parse_blob(const Fields& f) {
    const Walker& w = f.walker();
    BlobDesc b;
    b.threshold = w.at_least(f.get("threshold"), 0.0, false, "threshold");
    const Node list = f.get("components");
    const std::vector<Node> comps = w.array(list);
    if (comps.empty() || comps.size() > std::size_t{kMaxBlobComponents})
        w.fail(list, "a blob needs 1 to " + std::to_string(kMaxBlobComponents) + " components, got " +
                         std::to_string(comps.size()));
    bool positive = false;
    for (const Node& c : comps) {
        const Fields cf(w, c, {"center", "radius", "strength"}, "a blob component");
        BlobComponent k;
        k.center = w.vec3(cf.get("center"));
        k.radius = w.at_least(cf.get("radius"), 0.0, false, "radius");
        if (auto s = cf.find("strength")) {
            k.strength = w.number(*s);
            if (k.strength == 0) w.fail(*s, "a component's strength must not be 0");
        }
        positive = positive || k.strength > 0;
        b.components.push_back(k);
    }
    if (!positive) w.fail(list, "a blob needs at least one component with strength > 0 (the others only subtract)");
    return b;
}

}  // namespace

std::vector<ObjectType<BlobDesc>> BlobBinding::object_types() {
    return {{"blob", {"threshold", "components"}, parse_blob}};
}

}  // namespace lanecast::scene
