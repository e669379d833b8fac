// SPDX-License-Identifier: Apache-2.0
// src/shading/phong.hpp — the Phong reflection model over SoA packets of shading points.
//
// Phong, "Illumination for Computer Generated Pictures", CACM 18(6), 1975:
//   I = Ia ka color + sum over lights m of Im [ kd color max(N.L, 0) + ks specular max(R.V, 0)^q ]
// with R = 2 (N.L) N - L the mirror of L about N, V the unit direction to the viewer and q the
// (real) shininess, raised with power.hpp so every SIMD lane equals the scalar float instantiation
// bit for bit. The kernel is split so the caller composes lights, shadows and effects:
//   gather_material()  one MaterialPacket per packet, gathered by each lane's material index;
//   phong_ambient()    Ia ka color;
//   phong_light()      the factor of one light, to be multiplied by LightSample::radiance (Im,
//                      spot factor) and the shadow mask by the caller.
// Lane invariants: shading points vary per lane (material index, N, L, V all varying); N is unit
// and already faces the viewer (the caller flips it); L and V are unit. A light behind the
// surface (N.L <= 0) contributes nothing at all, specular included. Branch-free.
#pragma once

#include "soa/materials.hpp"
#include "src/shading/power.hpp"

namespace lanecast {

template <class V>
struct MaterialPacket {
    Vec3<V> color;     // diffuse and ambient colour
    Vec3<V> specular;  // specular colour
    V ka, kd, ks, shininess;
};

// Lane i takes material index[i]; every lane's index must be valid (inactive lanes use 0).
template <class V>
inline MaterialPacket<V> gather_material(const MaterialSoA& m, const simd::index_t<V>& index) noexcept {
    // float columns: gathered for float lanes (scalar or SIMD), widened for the double oracle.
    // One TableGather serves the ten columns (registers, not vgatherdps, for up to 16 materials).
    const auto g = [&, table = simd::TableGather<V>(index, m.count)](const AlignedVector<float>& column) {
        if constexpr (std::is_same_v<simd::scalar_t<V>, float>) {
            return table(column.data());
        } else {
            static_assert(!simd::is_simd_v<V>, "materials are gathered for float, floatv and double lanes");
            return V(column[static_cast<std::size_t>(index)]);
        }
    };
    return {{g(m.color_r), g(m.color_g), g(m.color_b)},
            {g(m.specular_r), g(m.specular_g), g(m.specular_b)},
            g(m.ka),
            g(m.kd),
            g(m.ks),
            g(m.shininess)};
}

// Ia ka color (Ia uniform: the scene's ambient light).
template <class V>
inline Vec3<V> phong_ambient(const Vec3<float>& ambient, const MaterialPacket<V>& m) noexcept {
    using S = simd::scalar_t<V>;
    const Vec3<V> ia(V(S(ambient.x)), V(S(ambient.y)), V(S(ambient.z)));
    return mul(ia, m.color * m.ka);
}

// kd color max(N.L, 0) + ks specular max(R.V, 0)^q, and 0 where N.L <= 0.
// Specular = false leaves the highlight out (for scenes where every ks is 0: the same bits,
// since the highlight would add +0, without the cost of power()).
template <bool Specular = true, class V>
inline Vec3<V> phong_light(const Vec3<V>& normal, const Vec3<V>& to_light, const Vec3<V>& to_viewer,
                           const MaterialPacket<V>& m) noexcept {
    using S = simd::scalar_t<V>;
    const V n_dot_l = dot(normal, to_light);
    const simd::mask_t<V> lit = n_dot_l > V(S(0));  // NaN compares false: unlit
    const Vec3<V> zero(V(S(0)), V(S(0)), V(S(0)));
    if constexpr (!Specular) {
        return lanecast::select(lit, m.color * (m.kd * n_dot_l), zero);
    }
    const Vec3<V> reflected = (V(S(2)) * n_dot_l) * normal - to_light;
    // Clamped to power's domain [0, 1]; R.V may exceed 1 by rounding.
    const V r_dot_v = simd::min(simd::max(dot(reflected, to_viewer), V(S(0))), V(S(1)));
    const V highlight = m.ks * power(r_dot_v, m.shininess);
    const V diffuse = m.kd * n_dot_l;
    const Vec3<V> f = m.color * diffuse + m.specular * highlight;
    return lanecast::select(lit, f, zero);
}

// The highlight alone, ks S (R.V)^q, for a light in direction to_light (0 where N.L <= 0): an
// area light whose highlight comes from its centre adds this for the centre's direction to the
// diffuse term of each sample (phong_light<false>).
template <class V>
inline Vec3<V> phong_highlight(const Vec3<V>& normal, const Vec3<V>& to_light, const Vec3<V>& to_viewer,
                               const MaterialPacket<V>& m) noexcept {
    using S = simd::scalar_t<V>;
    const V n_dot_l = dot(normal, to_light);
    const simd::mask_t<V> lit = n_dot_l > V(S(0));
    const Vec3<V> reflected = (V(S(2)) * n_dot_l) * normal - to_light;
    const V r_dot_v = simd::min(simd::max(dot(reflected, to_viewer), V(S(0))), V(S(1)));
    const Vec3<V> zero(V(S(0)), V(S(0)), V(S(0)));
    return lanecast::select(lit, m.specular * (m.ks * power(r_dot_v, m.shininess)), zero);
}

}  // namespace lanecast
