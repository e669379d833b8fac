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

namespace {

double points_diagonal(const PatchControlPoints& p) {
    Vec3d lo = p[0], hi = p[0];
    for (const Vec3d& q : p) {
        lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
        hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
    }
    return length(hi - lo);
}

}  // namespace

void PatchBinding::check(const Checker& c, const std::string& p, const PatchDesc& d) {
    const std::string at = key_path(p, "points");
    for (std::size_t k = 0; k < 16; ++k) c.vec3(index_path(at, k), d.points[k]);
    if (!(points_diagonal(d.points) > 0)) c.fail(at, "the 16 control points are all the same point");
    if (!d.direct) MeshBinding::check(c, p, d.mesh);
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
