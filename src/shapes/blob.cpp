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
    if (b.components.empty() || b.components.size() > std::size_t{kMaxBlobComponents})
        c.fail(at, "a blob needs 1 to " + std::to_string(kMaxBlobComponents) + " components, got " +
                       std::to_string(b.components.size()));
    bool positive = false;
    for (std::size_t k = 0; k < b.components.size(); ++k) {
        const BlobComponent& e = b.components[k];
        const std::string cp = index_path(at, k);
        c.vec3(key_path(cp, "center"), e.center);
        c.at_least(key_path(cp, "radius"), e.radius, 0.0, false, "radius");
        c.number(key_path(cp, "strength"), e.strength);
        if (e.strength == 0) c.fail(key_path(cp, "strength"), "a component's strength must not be 0");
        positive = positive || e.strength > 0;
    }
    if (!positive) c.fail(at, "a blob needs at least one component with strength > 0 (the others only subtract)");
}

void BlobBinding::compile(const ObjectDesc& o, const BlobDesc& b, RowSink& sink) {
    sink.add<BlobKind>(make_blob(b.threshold, b.components, o.transform));
}

}  // namespace lanecast::scene
