// src/scene/compile.cpp — scene::Description -> CompiledScene.
//
// Counts primitives per kind, sizes each SoA table once (resize, then set by index), converts
// double-precision description values to float columns (directions normalised in double first:
// scaled by their largest component so tiny or huge vectors neither underflow nor overflow),
// and derives the EffectSet from what the scene really uses: an effect that cannot change a
// pixel is left out, so the renderer never computes it.
#include "src/scene/compile.hpp"

#include "src/scene/compile_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace lanecast::scene {

namespace {

Vec3<float> to_float(const Vec3d& v) noexcept {
    return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

// Unit vector along a non-zero d: divide by the largest |component| first, then normalise.
Vec3d unit(const Vec3d& d) noexcept {
    const double m = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    return normalize(d * (1.0 / m));
}

double cos_degrees(double degrees) noexcept { return std::cos(degrees * (std::numbers::pi / 180.0)); }

std::size_t triangle_count(const Description& d) {
    std::size_t n = 0;
    for (const ObjectDesc& o : d.objects) {
        if (std::holds_alternative<TriangleDesc>(o.shape)) n += 1;
        if (const auto* m = std::get_if<MeshDesc>(&o.shape)) n += m->faces.size();
    }
    return n;
}

void fill_materials(const Description& d, CompiledScene& s) {
    s.materials.resize(d.materials.size());
    for (std::size_t i = 0; i < d.materials.size(); ++i) {
        const MaterialDesc& m = d.materials[i];
        MaterialSoA& t = s.materials;
        t.color_r[i] = static_cast<float>(m.color.x);
        t.color_g[i] = static_cast<float>(m.color.y);
        t.color_b[i] = static_cast<float>(m.color.z);
        t.specular_r[i] = static_cast<float>(m.specular_color.x);
        t.specular_g[i] = static_cast<float>(m.specular_color.y);
        t.specular_b[i] = static_cast<float>(m.specular_color.z);
        t.ka[i] = static_cast<float>(m.ka);
        t.kd[i] = static_cast<float>(m.kd);
        t.ks[i] = static_cast<float>(m.ks);
        t.shininess[i] = static_cast<float>(m.shininess);
        s.material_names.push_back(m.name);
    }
}

void fill_lights(const Description& d, CompiledScene& s) {
    s.lights.ambient = to_float(d.ambient);
    for (const LightDesc& l : d.lights) {
        Light out;
        out.color = to_float(l.color * l.intensity);
        out.casts_shadows = l.shadows;
        switch (l.type) {
            case LightType::point:
                out.kind = LightKind::point;
                out.position = to_float(l.position);
                break;
            case LightType::directional:
                out.kind = LightKind::directional;
                out.direction = to_float(unit(l.direction));
                break;
            case LightType::spot:
                out.kind = LightKind::spot;
                out.position = to_float(l.position);
                out.direction = to_float(unit(l.direction));
                out.cos_cone = static_cast<float>(cos_degrees(l.cone_angle_degrees));
                out.falloff = static_cast<float>(l.falloff);
                break;
            case LightType::headlight:  // a spot at the eye, pointing along the view
                out.kind = LightKind::headlight;
                out.position = to_float(d.camera.eye);
                out.direction = to_float(unit(d.camera.target - d.camera.eye));
                out.cos_cone = static_cast<float>(cos_degrees(l.cone_angle_degrees));
                out.falloff = static_cast<float>(l.falloff);
                break;
        }
        s.lights.lights.push_back(out);
    }
}

void fill_primitives(const Description& d, CompiledScene& s) {
    std::size_t spheres = 0, planes = 0;
    for (const ObjectDesc& o : d.objects) {
        spheres += std::holds_alternative<SphereDesc>(o.shape) && !sphere_is_quadric(o);
        planes += std::holds_alternative<PlaneDesc>(o.shape);
    }
    SphereSoA& sphere_table = table_of<SphereKind>(s.tables);
    PlaneSoA& plane_table = table_of<PlaneKind>(s.tables);
    sphere_table.resize(spheres);
    plane_table.resize(planes);
    TriangleSoA& triangle_table = table_of<TriangleKind>(s.tables);
    triangle_table.resize(triangle_count(d));

    std::size_t next_sphere = 0, next_plane = 0, next_triangle = 0;
    for (const ObjectDesc& o : d.objects) {
        const std::int32_t mat = o.material;
        std::visit(
            [&](const auto& shape) {
                using T = std::decay_t<decltype(shape)>;
                // Transforms are applied here (placed_*: src/scene/compile_shapes.hpp).
                if constexpr (std::is_same_v<T, SphereDesc>) {
                    if (sphere_is_quadric(o)) return;  // an ellipsoid: fill_quadrics_and_tori
                    const SphereDesc sp = placed_sphere(o, shape);
                    sphere_table.set(next_sphere++, to_float(sp.center), static_cast<float>(sp.radius), mat);
                } else if constexpr (std::is_same_v<T, PlaneDesc>) {
                    // {p : n.p = offset} through the given point, offset computed in double.
                    const PlaneDesc pl = placed_plane(o, shape);
                    const Vec3d n = unit(pl.normal);
                    plane_table.set(next_plane++, to_float(n), static_cast<float>(dot(n, pl.point)), mat);
                } else if constexpr (std::is_same_v<T, TriangleDesc>) {
                    triangle_table.set(next_triangle++, to_float(placed_point(o, shape.vertices[0])),
                                       to_float(placed_point(o, shape.vertices[1])),
                                       to_float(placed_point(o, shape.vertices[2])), mat);
                } else if constexpr (std::is_same_v<T, MeshDesc>) {
                    for (const auto& f : shape.faces)  // indices validated by load_scene
                        triangle_table.set(next_triangle++, to_float(placed_point(o, shape.vertices[f[0]])),
                                           to_float(placed_point(o, shape.vertices[f[1]])),
                                           to_float(placed_point(o, shape.vertices[f[2]])), mat);
                } else {
                    static_assert(std::is_same_v<T, QuadricDesc> || std::is_same_v<T, TorusDesc>,
                                  "every Shape alternative needs a compile step");
                }
            },
            o.shape);
    }
    fill_quadrics_and_tori(d, s);
}

void fill_bounds(CompiledScene& s) {
    for_each_kind(s.tables, [&](auto kind, const auto& table) {
        using Kind = decltype(kind);
        if constexpr (Kind::bounded)
            for (std::size_t i = 0; i < table.count; ++i) s.bounds.extend(Kind::bounds(table, i));
    });
}

std::size_t primitive_count(const CompiledScene& s) {
    std::size_t n = 0;
    for_each_kind(s.tables, [&](auto, const auto& table) { n += table.count; });
    return n;
}

// Only materials some object uses count: an unused material cannot change a pixel.
EffectSet plan_effects(const Description& d, const CompiledScene& s) {
    std::vector<bool> used(d.materials.size(), false);
    for (const ObjectDesc& o : d.objects) used[static_cast<std::size_t>(o.material)] = true;
    bool any_ka = false, any_kd = false, any_ks = false;
    for (std::size_t i = 0; i < d.materials.size(); ++i) {
        if (!used[i]) continue;
        any_ka = any_ka || d.materials[i].ka > 0;
        any_kd = any_kd || d.materials[i].kd > 0;
        any_ks = any_ks || d.materials[i].ks > 0;
    }
    const bool lit = !d.lights.empty();
    const bool any_shadows = std::any_of(d.lights.begin(), d.lights.end(), [](const LightDesc& l) { return l.shadows; });
    const bool any_cone = std::any_of(d.lights.begin(), d.lights.end(), [](const LightDesc& l) {
        return l.type == LightType::spot || l.type == LightType::headlight;
    });
    const bool ambient_light = d.ambient.x > 0 || d.ambient.y > 0 || d.ambient.z > 0;

    EffectSet e;
    if (lit && any_kd) e.add(Effect::diffuse);
    if (lit && any_ks) e.add(Effect::specular);
    // Shadows only matter where a light term is computed at all.
    if (any_shadows && primitive_count(s) > 0 && (e.has(Effect::diffuse) || e.has(Effect::specular)))
        e.add(Effect::shadows);
    if (any_cone && (e.has(Effect::diffuse) || e.has(Effect::specular))) e.add(Effect::spot_cones);
    if (ambient_light && any_ka) e.add(Effect::ambient);
    return e;
}

// The invariants compile relies on, for Descriptions built in code rather than by load_scene
// (generators, benchmarks): references must be in range. Values are not re-validated.
void check_references(const Description& d) {
    for (const ObjectDesc& o : d.objects) {
        if (o.material < 0 || static_cast<std::size_t>(o.material) >= d.materials.size())
            throw std::out_of_range("scene::compile: object " + o.where.path + " has material index " +
                                    std::to_string(o.material) + " but the scene has " +
                                    std::to_string(d.materials.size()) + " materials");
        if (const auto* m = std::get_if<MeshDesc>(&o.shape))
            for (const auto& f : m->faces)
                for (std::int32_t i : f)
                    if (i < 0 || static_cast<std::size_t>(i) >= m->vertices.size())
                        throw std::out_of_range("scene::compile: face index " + std::to_string(i) +
                                                " out of range in object " + o.where.path);
    }
}

}  // namespace

CompiledScene compile(const Description& d) {
    check_references(d);
    CompiledScene s;
    s.name = d.name;
    s.width = d.image.width;
    s.height = d.image.height;
    s.camera.eye = d.camera.eye;
    s.camera.target = d.camera.target;
    s.camera.up = d.camera.up;
    s.camera.fov_y_degrees = d.camera.fov_y_degrees;
    s.background = to_float(d.background);
    s.shadow_offset = static_cast<float>(d.render.shadow_offset);
    s.accuracy = d.render.accuracy;
    fill_materials(d, s);
    fill_lights(d, s);
    fill_primitives(d, s);
    fill_bounds(s);
    s.effects = plan_effects(d, s);
    return s;
}

}  // namespace lanecast::scene
