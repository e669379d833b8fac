// SPDX-License-Identifier: Apache-2.0
// src/scene/validate.cpp — scene::validate: the references compile relies on.
#include "src/scene/validate.hpp"

#include <cstdint>
#include <limits>
#include <string>

namespace lanecast::scene {

namespace {
[[noreturn]] void fail(const Description& d, const std::string& path, const std::string& message) {
    throw SceneError(d.name, SceneErrorKind::invalid, {0, 0, path}, message);
}
}  // namespace

void validate(const Description& d) {
    for (const ObjectDesc& o : d.objects) {
        if (o.material < 0 || static_cast<std::size_t>(o.material) >= d.materials.size())
            fail(d, o.where.path + ".material",
                 "unknown material " + std::to_string(o.material) + " (the scene has " +
                     std::to_string(d.materials.size()) + ")");
        if (const auto* m = std::get_if<MeshDesc>(&o.shape)) {
            const std::size_t n = m->vertex_count();
            if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
                fail(d, o.where.path + ".vertices", "a mesh has at most 2^31 - 1 vertices");
            for (std::size_t k = 0; k < m->face_count(); ++k) {
                const auto f = m->buffers ? m->buffers->index(k) : std::array<std::uint32_t, 3>{};
                for (std::uint32_t i : f)
                    if (m->buffers && i >= n)
                        fail(d, o.where.path + ".faces[" + std::to_string(k) + "]",
                             "face index " + std::to_string(i) + " is out of range (the mesh has " + std::to_string(n) +
                                 " vertices)");
            }
        }
    }
}

}  // namespace lanecast::scene
