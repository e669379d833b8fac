// SPDX-License-Identifier: Apache-2.0
// src/shapes/blob.cpp — BlobBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (blob_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/blob.hpp"

#include "src/scene/checker.hpp"
#include "src/shapes/row_sink.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace lanecast::scene {

void BlobBinding::check(const Checker& c, const std::string& p, const BlobDesc& b) {
    c.at_least(key_path(p, "threshold"), b.threshold, 0.0, false, "threshold");
    const std::string at = key_path(p, "components");
    if (b.components.empty() || b.components.size() > kMaxBlobComponents)
        c.fail(at, "a blob needs 1 to " + std::to_string(kMaxBlobComponents) + " components, got " +
                       std::to_string(b.components.size()));
    bool positive = false;
    for (std::size_t k = 0; k < b.components.size(); ++k) {
        const BlobComponent& e = b.components[k];
        const std::string cp = index_path(at, k);
        c.vec3(key_path(cp, e.cylinder ? "from" : "center"), e.center);
        if (e.cylinder) {
            c.vec3(key_path(cp, "to"), e.end);
            if (!(length(e.end - e.center) > 1e-6 * e.radius))
                c.fail(key_path(cp, "to"), "a cylinder's ends must lie apart (a sphere has a \"center\")");
        }
        c.at_least(key_path(cp, "radius"), e.radius, 0.0, false, "radius");
        c.number(key_path(cp, "strength"), e.strength);
        if (e.strength == 0) c.fail(key_path(cp, "strength"), "a component's strength must not be 0");
        if (b.field == BlobFieldKind::exponential && !(std::abs(e.strength) > kBlobCutoff * b.threshold))
            c.fail(key_path(cp, "strength"),
                   "an exponential component's |strength| must exceed 1e-4 x threshold (below it, it has no support)");
        positive = positive || e.strength > 0;
    }
    if (!positive) c.fail(at, "a blob needs at least one component with strength > 0 (the others only subtract)");
}

void BlobBinding::compile(const ObjectDesc& o, const BlobDesc& b, RowSink& sink) {
    for (BlobPrimitive& cell : split_blob(make_blob(b.threshold, b.components, o.transform, b.field)))
        sink.add<BlobKind>(std::move(cell));
}

void BlobBinding::estimate(const BlobDesc& b, PrimitiveEstimate& e) {
    // A component takes 44 bytes in each cell its support box meets: cells are at least about as
    // wide as the supports, so at most ~27 of them; 4 primitives' allowance per component is
    // over 2 KB, beside the build's own copies (description, support boxes, cell lists).
    e.others += 1 + 4 * static_cast<double>(b.components.size());
}

}  // namespace lanecast::scene
