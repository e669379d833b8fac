// SPDX-License-Identifier: Apache-2.0
// src/shapes/patch.cpp — PatchBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (patch_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would. A tessellated patch is a mesh from
// here on: MeshBinding's checks and steps.
#include "src/shapes/patch.hpp"

#include "src/scene/checker.hpp"
#include "src/shapes/row_sink.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace lanecast::scene {

void PatchBinding::check(const Checker& c, const std::string& p, const PatchDesc& d) {
    const std::string at = key_path(p, "points");
    for (std::size_t k = 0; k < 16; ++k) c.vec3(index_path(at, k), d.points[k]);
    if (!(patch_points_diagonal(d.points) > 0)) c.fail(at, "the 16 control points are all the same point");
    if (!d.direct) {
        MeshBinding::check(c, p, d.mesh);
        return;
    }
    for (std::size_t k = 0; k < 16; ++k) {
        const Vec3d& q = d.points[k];
        if (!(std::fabs(q.x) <= 1e30 && std::fabs(q.y) <= 1e30 && std::fabs(q.z) <= 1e30))
            c.fail(index_path(at, k), "a control point must lie within +-1e30");
    }
}

void PatchBinding::reserve(const ObjectDesc& o, const PatchDesc& d, RowSink& sink) {
    if (!d.direct) MeshBinding::reserve(o, d.mesh, sink);
}

void PatchBinding::compile(const ObjectDesc& o, const PatchDesc& d, RowSink& sink) {
    if (!d.direct) {
        MeshBinding::compile(o, d.mesh, sink);
        return;
    }
    for (const PatchSoA::Row& row : patch_rows(d.points, o.transform)) sink.add<PatchKind>(row);
}

void PatchBinding::estimate(const PatchDesc& d, PrimitiveEstimate& e) {
    if (!d.direct) {
        MeshBinding::estimate(d.mesh, e);
        return;
    }
    // Its rows in object space (a transform changes them little); at most 2^kPatchBuildSplits.
    double rows = double(1 << kPatchBuildSplits);
    try {
        rows = double(patch_rows(d.points, Affine3{}).size());
    } catch (const std::invalid_argument&) {
    }
    e.others += rows;
}

}  // namespace lanecast::scene
