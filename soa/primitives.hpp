// soa/primitives.hpp — one SoA table per primitive kind, one column per field.
//
// Tables are plain columns, padded to the lane width like every SoA column. Kernels take one
// primitive broadcast to all lanes (rays varying) or width_v<V> consecutive primitives loaded as
// lanes (ray uniform, in BVH leaves); both read these columns. Padding entries are degenerate
// copies of entry 0's layout with zero size and are never tested: loops run to `count`, and
// leaf blocks carry their own validity. `material` indexes the scene's MaterialSoA.
#pragma once

#include "soa/aligned.hpp"
#include "soa/vec3.hpp"

#include <cstdint>

namespace lanecast {

// Resize every column of a table to padded_size(n), zero-filled.
template <class... Columns>
inline void resize_columns(std::size_t n, Columns&... columns) {
    (columns.assign(padded_size(n), typename Columns::value_type{}), ...);
}

struct SphereSoA {
    AlignedVector<float> center_x, center_y, center_z, radius;
    AlignedVector<std::int32_t> material;
    std::size_t count = 0;

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, center_x, center_y, center_z, radius, material);
    }
    void set(std::size_t i, const Vec3<float>& c, float r, std::int32_t mat) noexcept {
        center_x[i] = c.x, center_y[i] = c.y, center_z[i] = c.z, radius[i] = r, material[i] = mat;
    }
};

// Infinite plane {p : dot(normal, p) = offset}, normal of unit length.
struct PlaneSoA {
    AlignedVector<float> normal_x, normal_y, normal_z, offset;
    AlignedVector<std::int32_t> material;
    std::size_t count = 0;

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, normal_x, normal_y, normal_z, offset, material);
    }
    void set(std::size_t i, const Vec3<float>& n, float d, std::int32_t mat) noexcept {
        normal_x[i] = n.x, normal_y[i] = n.y, normal_z[i] = n.z, offset[i] = d, material[i] = mat;
    }
};

// Triangles by their three vertices; the geometric normal cross(v1 - v0, v2 - v0) is "outside".
struct TriangleSoA {
    AlignedVector<float> v0_x, v0_y, v0_z, v1_x, v1_y, v1_z, v2_x, v2_y, v2_z;
    AlignedVector<std::int32_t> material;
    std::size_t count = 0;

    void resize(std::size_t n) {
        count = n;
        resize_columns(n, v0_x, v0_y, v0_z, v1_x, v1_y, v1_z, v2_x, v2_y, v2_z, material);
    }
    void set(std::size_t i, const Vec3<float>& a, const Vec3<float>& b, const Vec3<float>& c,
             std::int32_t mat) noexcept {
        v0_x[i] = a.x, v0_y[i] = a.y, v0_z[i] = a.z;
        v1_x[i] = b.x, v1_y[i] = b.y, v1_z[i] = b.z;
        v2_x[i] = c.x, v2_y[i] = c.y, v2_z[i] = c.z;
        material[i] = mat;
    }
};

// Load field columns at primitive index i as lanes: broadcast (uniform) for a scalar index,
// consecutive entries for a packet index that is a multiple of the lane width.
template <class V>
inline V column_at(const AlignedVector<float>& column, std::size_t i) noexcept {
    if constexpr (simd::is_simd_v<V>) {
        return V(column[i]);
    } else {
        return column[i];
    }
}
template <class V>
inline V column_lanes(const AlignedVector<float>& column, std::size_t i) noexcept {
    return simd::load<V>(&column[i]);
}

}  // namespace lanecast
