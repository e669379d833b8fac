// SPDX-License-Identifier: Apache-2.0
// src/shapes/heightfield.cpp — HeightFieldBinding's checks (validate()) and compile step (compile()).
//
// A tessellated height field is a mesh from here on: MeshBinding's checks and steps. A grid was
// checked as it was made (make_height_grid throws on what it refuses).
#include "src/shapes/heightfield.hpp"

#include "src/geometry/heightfield.hpp"
#include "src/scene/checker.hpp"
#include "src/shapes/row_sink.hpp"

#include <string>

namespace lanecast::scene {

void HeightFieldBinding::check(const Checker& c, const std::string& p, const HeightFieldDesc& d) {
    if (!d.grid) {
        MeshBinding::check(c, p, d.mesh);
        return;
    }
    if (d.grid->width < 2 || d.grid->depth < 2 ||
        d.grid->samples.size() < static_cast<std::size_t>(d.grid->width) * static_cast<std::size_t>(d.grid->depth))
        c.fail(p, "a height field grid needs at least 2 x 2 samples");
}

void HeightFieldBinding::reserve(const ObjectDesc& o, const HeightFieldDesc& d, RowSink& sink) {
    if (!d.grid) MeshBinding::reserve(o, d.mesh, sink);
}

void HeightFieldBinding::compile(const ObjectDesc& o, const HeightFieldDesc& d, RowSink& sink) {
    if (!d.grid) {
        MeshBinding::compile(o, d.mesh, sink);
        return;
    }
    sink.add<HeightFieldKind>(height_field_row(d.grid, o.transform));
}

void HeightFieldBinding::estimate(const HeightFieldDesc& d, PrimitiveEstimate& e) {
    if (!d.grid) {
        MeshBinding::estimate(d.mesh, e);
        return;
    }
    e.others += 1;  // the grid itself was charged when it was read (heightfield_format.cpp)
}

}  // namespace lanecast::scene
