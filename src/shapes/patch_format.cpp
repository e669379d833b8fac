// SPDX-License-Identifier: Apache-2.0
// src/shapes/patch_format.cpp — PatchBinding's scene-format type: accepted keys and parser.
//
// Part of the JSON component (lanecast_scene_json); the loader (src/scene/load_scene.cpp) reads
// every registered type through object_types() (src/scene/object_types.hpp). The parser sees
// its object's keys already checked (Fields) and fails at the offending value.
#include "src/shapes/patch.hpp"

#include "src/scene/json_walker.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace lanecast::scene {

namespace {

// {"type": "bicubic_patch", "points": [16 x [x, y, z]], "method": "direct" | "tessellated",
//  "subdivisions", "tolerance", "smooth" (tessellated only)}: without "method", the patch is
// intersected directly unless a tessellation key is given.
PatchDesc parse_bicubic_patch(const Fields& f) {
    const Walker& w = f.walker();
    const Node list = f.get("points");
    const std::vector<Node> pts = w.array(list);
    if (pts.size() != 16)
        w.fail(list, "a bicubic patch needs 16 control points (4 rows of 4), got " + std::to_string(pts.size()));
    PatchDesc d;
    for (std::size_t k = 0; k < 16; ++k) d.points[k] = w.vec3(pts[k]);
    std::optional<Node> tessellation_key;
    for (const char* key : {"subdivisions", "tolerance", "smooth"})
        if (!tessellation_key) tessellation_key = f.find(key);
    if (const auto method = f.find("method")) {
        const std::string m = w.string(*method);
        if (m == "direct") {
            if (tessellation_key)
                w.fail(*tessellation_key, "\"subdivisions\", \"tolerance\" and \"smooth\" apply to \"method\": \"tessellated\"");
        } else if (m != "tessellated") {
            w.fail(*method, "unknown method \"" + m + "\" (known: \"direct\", \"tessellated\")");
        }
        d.direct = m == "direct";
    } else {
        d.direct = !tessellation_key;
    }
    if (d.direct) {
        if (!(patch_points_diagonal(d.points) > 0)) w.fail(list, "the 16 control points are all the same point");
        for (std::size_t k = 0; k < 16; ++k) {
            const Vec3d& q = d.points[k];
            if (!(std::fabs(q.x) <= 1e30 && std::fabs(q.y) <= 1e30 && std::fabs(q.z) <= 1e30))
                w.fail(pts[k], "a control point must lie within +-1e30");
        }
        return d;
    }
    d.mesh = tessellated_patch(f, list, d.points);
    return d;
}

}  // namespace

std::vector<ObjectType<PatchDesc>> PatchBinding::object_types() {
    return {{"bicubic_patch", {"points", "method", "subdivisions", "tolerance", "smooth"}, parse_bicubic_patch}};
}

}  // namespace lanecast::scene
