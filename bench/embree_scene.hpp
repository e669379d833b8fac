// SPDX-License-Identifier: Apache-2.0
// bench/embree_scene.hpp — a compiled scene's spheres and triangles as an Embree scene.
//
// The layout docs/workloads.md times Embree with: one RTC_GEOMETRY_TYPE_SPHERE_POINT geometry of all
// spheres (primID = sphere row) and one triangle geometry of all triangles (primID = row), so
// Embree's hits name the same primitives as lanecast's tables. The scene is returned
// uncommitted: callers commit it (bench_embree times the commit as Embree's build). Used by
// bench_embree and bench_stream.
#pragma once

#include "src/scene/compiled_scene.hpp"

#include <embree3/rtcore.h>

namespace lanecast::bench {

inline RTCScene embree_scene(RTCDevice device, const CompiledScene& scene) {
    RTCScene s = rtcNewScene(device);
    const SphereSoA& spheres = table_of<SphereKind>(scene.tables);
    const TriangleSoA& tris = table_of<TriangleKind>(scene.tables);
    if (spheres.count) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                              4 * sizeof(float), spheres.count));
        for (std::size_t i = 0; i < spheres.count; ++i) {
            v[4 * i] = spheres.center_x[i], v[4 * i + 1] = spheres.center_y[i], v[4 * i + 2] = spheres.center_z[i];
            v[4 * i + 3] = spheres.radius[i];
        }
        rtcCommitGeometry(g);
        rtcAttachGeometry(s, g);
        rtcReleaseGeometry(g);
    }
    if (tris.count) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                              3 * sizeof(float), 3 * tris.count));
        auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(unsigned), tris.count));
        for (std::size_t i = 0; i < tris.count; ++i) {
            const float w[9] = {tris.v0_x[i], tris.v0_y[i], tris.v0_z[i], tris.v1_x[i], tris.v1_y[i],
                                tris.v1_z[i], tris.v2_x[i], tris.v2_y[i], tris.v2_z[i]};
            std::memcpy(v + 9 * i, w, sizeof w);
            idx[3 * i] = unsigned(3 * i), idx[3 * i + 1] = unsigned(3 * i + 1), idx[3 * i + 2] = unsigned(3 * i + 2);
        }
        rtcCommitGeometry(g);
        rtcAttachGeometry(s, g);
        rtcReleaseGeometry(g);
    }
    return s;
}

}  // namespace lanecast::bench
