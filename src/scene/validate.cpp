// SPDX-License-Identifier: Apache-2.0
// src/scene/validate.cpp — validate(): the loader's value checks on a Description (validate.hpp).
//
// Each section follows its parser in load_scene.cpp check by check, so the first bad value is
// the one the loader would report first: image, camera, background, ambient, materials, the
// ambient radiance limit, lights (and their running radiance total), objects, render. A check
// added to the loader belongs here too, with the same message; tests/test_validate.cpp compares
// the two on one case per check.
#include "src/scene/validate.hpp"

#include "src/shading/effects.hpp"
#include "src/scene/suggest.hpp"
#include "src/scene/value_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace lanecast::scene {

namespace {

std::string index_path(const std::string& parent, std::size_t i) { return parent + "[" + std::to_string(i) + "]"; }
std::string key_path(const std::string& parent, std::string_view key) { return member_path(parent, key); }

// The checks of load_scene.cpp's Walker, on values instead of JSON nodes; every failure throws
// SceneError at `path` with line 0.
class Checker {
public:
    explicit Checker(const Description& d) : d_(d) {}

    [[noreturn]] void fail(const std::string& path, const std::string& message) const {
        throw SceneError(d_.name, SceneErrorKind::invalid, SourceLocation{0, 0, path}, message);
    }

    double number(const std::string& path, double v) const {
        if (!std::isfinite(v)) fail(path, "number is not finite: " + format_number(v));
        if (std::abs(v) > kFloatMax) fail(path, "number " + format_number(v) + " is outside the 32-bit float range");
        return v;
    }
    void integer(const std::string& path, long long v, long long lo, long long hi, const char* what) const {
        if (v < lo || v > hi)
            fail(path, std::string(what) + " must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
                           std::to_string(v));
    }
    void vec3(const std::string& path, const Vec3d& v) const {
        number(index_path(path, 0), v.x), number(index_path(path, 1), v.y), number(index_path(path, 2), v.z);
    }
    void color(const std::string& path, const Vec3d& v) const {
        const double c[3] = {v.x, v.y, v.z};
        for (std::size_t k = 0; k < 3; ++k)
            if (number(index_path(path, k), c[k]) < 0)
                fail(index_path(path, k), "colour components must be >= 0, got " + format_number(c[k]));
    }
    void direction(const std::string& path, const Vec3d& v, const char* what) const {
        vec3(path, v);
        if (v.x == 0 && v.y == 0 && v.z == 0) fail(path, std::string(what) + " must not be the zero vector");
    }
    void at_least(const std::string& path, double v, double lo, bool inclusive, const char* what) const {
        number(path, v);
        if (inclusive ? !(v >= lo) : !(v > lo))
            fail(path, std::string(what) + " must be " + (inclusive ? ">= " : "> ") + format_number(lo) + ", got " +
                           format_number(v));
    }
    void in_open_range(const std::string& path, double v, double lo, double hi, bool hi_inclusive, const char* what) const {
        number(path, v);
        if (!(v > lo && (hi_inclusive ? v <= hi : v < hi)))
            fail(path, std::string(what) + " must be in (" + format_number(lo) + ", " + format_number(hi) +
                           (hi_inclusive ? "]" : ")") + ", got " + format_number(v));
    }

    const Description& description() const noexcept { return d_; }

private:
    const Description& d_;
};

double max3(const Vec3d& v) { return std::max({v.x, v.y, v.z}); }

// ---- top level: image, camera, materials ---------------------------------------------------

void check_image(const Checker& c, const ImageDesc& im) {
    c.integer("image.width", im.width, 1, kMaxImageSize, "width");
    c.integer("image.height", im.height, 1, kMaxImageSize, "height");
}

void check_camera(const Checker& c, const CameraDesc& cam) {
    c.vec3("camera.eye", cam.eye);
    c.vec3("camera.target", cam.target);
    c.direction("camera.up", cam.up, "up");
    c.in_open_range("camera.fov", cam.fov_y_degrees, 0.0, 180.0, false, "fov");
    const Vec3d view = cam.target - cam.eye;
    if (view.x == 0 && view.y == 0 && view.z == 0) c.fail("camera.target", "camera target must differ from eye");
    // The loader's basis test: sin of the angle between up and the view direction > 1e-6.
    const Vec3d side = cross(normalize(cam.up), normalize(view));
    if (!(length(side) > 1.0e-6)) c.fail("camera.up", "camera up is parallel to the view direction (target - eye)");
}

void check_material(const Checker& c, const std::vector<MaterialDesc>& all, std::size_t i) {
    const MaterialDesc& m = all[i];
    const std::string p = key_path("materials", m.name);
    if (m.name.empty()) c.fail(p, "material names must not be empty");
    for (std::size_t j = 0; j < i; ++j)
        if (all[j].name == m.name) c.fail(p, "material name '" + shortened(m.name) + "' is used twice (names must be unique)");
    c.color(key_path(p, "color"), m.color);
    c.color(key_path(p, "specular_color"), m.specular_color);
    c.at_least(key_path(p, "ka"), m.ka, 0.0, true, "ka");
    c.at_least(key_path(p, "kd"), m.kd, 0.0, true, "kd");
    c.at_least(key_path(p, "ks"), m.ks, 0.0, true, "ks");
    c.at_least(key_path(p, "shininess"), m.shininess, 0.0, true, "shininess");
    c.color(key_path(p, "emission"), m.emission);
    const auto unit_interval = [&](const char* key, double v) {
        c.number(key_path(p, key), v);
        if (!(v >= 0 && v <= 1)) c.fail(key_path(p, key), std::string(key) + " must be in [0, 1], got " + format_number(v));
    };
    unit_interval("reflectivity", m.reflectivity);
    unit_interval("transparency", m.transparency);
    c.at_least(key_path(p, "ior"), m.ior, 0.0, false, "ior");
    const double e[3] = {m.emission.x, m.emission.y, m.emission.z};
    for (std::size_t k = 0; k < 3; ++k)
        if (e[k] > kMaxRadiance)
            c.fail(index_path(key_path(p, "emission"), k),
                   "emission " + format_number(e[k]) + " is over the radiance limit of " + format_number(kMaxRadiance));
    const auto reflectance = [&](const char* key, double k, const char* colour_key, const Vec3d& colour) {
        const double most = k * max3(colour);
        if (most > kMaxReflectance)
            c.fail(key_path(p, key), std::string(key) + " * " + colour_key + " = " + format_number(most) +
                                         " is over the reflectance limit of " + format_number(kMaxReflectance));
    };
    reflectance("ka", m.ka, "color", m.color);
    reflectance("kd", m.kd, "color", m.color);
    reflectance("ks", m.ks, "specular_color", m.specular_color);
}

// ---- lights -----------------------------------------------------------------------------------

void check_cone(const Checker& c, const std::string& p, const LightDesc& l) {
    c.in_open_range(key_path(p, "cone_angle"), l.cone_angle_degrees, 0.0, 90.0, true, "cone_angle");
    c.at_least(key_path(p, "falloff"), l.falloff, 0.0, true, "falloff");
    c.at_least(key_path(p, "soft_edge"), l.soft_edge_degrees, 0.0, true, "soft_edge");
    if (l.soft_edge_degrees > l.cone_angle_degrees)
        c.fail(key_path(p, "soft_edge"), "soft_edge must be <= cone_angle (" + format_number(l.cone_angle_degrees) +
                                             "), got " + format_number(l.soft_edge_degrees));
}

void check_attenuation(const Checker& c, const std::string& p, const LightDesc& l) {
    const std::string at = key_path(p, "attenuation");
    c.vec3(at, l.attenuation);
    const double a[3] = {l.attenuation.x, l.attenuation.y, l.attenuation.z};
    for (std::size_t k = 0; k < 3; ++k)
        if (a[k] < 0) c.fail(index_path(at, k), "attenuation coefficients must be >= 0, got " + format_number(a[k]));
    if (a[0] == 0 && a[1] == 0 && a[2] == 0) c.fail(at, "attenuation [c, l, q] must not be all zero");
}

void check_area(const Checker& c, const std::string& p, const LightDesc& l) {
    c.vec3(key_path(p, "position"), l.position);
    c.integer(key_path(p, "samples"), l.samples, 1, kMaxAreaLightSamples, "samples");
    if (l.sampling != AreaSampling::area && l.sampling != AreaSampling::center)
        c.fail(key_path(p, "sampling"), "sampling must be 'area' or 'center'");
    check_attenuation(c, p, l);
}

void check_light(const Checker& c, const LightDesc& l, std::size_t i) {
    const std::string p = index_path("lights", i);
    c.color(key_path(p, "color"), l.color);
    c.at_least(key_path(p, "intensity"), l.intensity, 0.0, true, "intensity");
    switch (l.type) {
        case LightType::point:
            c.vec3(key_path(p, "position"), l.position);
            check_attenuation(c, p, l);
            break;
        case LightType::directional: c.direction(key_path(p, "direction"), l.direction, "direction"); break;
        case LightType::spot:
            c.vec3(key_path(p, "position"), l.position);
            c.direction(key_path(p, "direction"), l.direction, "direction");
            check_cone(c, p, l);
            check_attenuation(c, p, l);
            break;
        case LightType::headlight:
            check_cone(c, p, l);
            check_attenuation(c, p, l);
            break;
        case LightType::rect: {
            check_area(c, p, l);
            c.direction(key_path(p, "u"), l.edge_u, "u");
            c.direction(key_path(p, "v"), l.edge_v, "v");
            const Vec3d n = cross(normalize(l.edge_u), normalize(l.edge_v));
            if (!(length(n) > 1.0e-6)) c.fail(key_path(p, "v"), "the rect's edges u and v must not be parallel");
            break;
        }
        case LightType::disc:
            check_area(c, p, l);
            c.direction(key_path(p, "normal"), l.direction, "normal");
            c.at_least(key_path(p, "radius"), l.radius, 0.0, false, "radius");
            break;
        default: c.fail(key_path(p, "type"), "unknown light type " + std::to_string(static_cast<int>(l.type)));
    }
    const double brightest = l.intensity * max3(l.color);
    if (brightest > kMaxRadiance)
        c.fail(key_path(p, "intensity"), "color * intensity = " + format_number(brightest) +
                                             " is over the radiance limit of " + format_number(kMaxRadiance));
    const bool area = l.type == LightType::rect || l.type == LightType::disc;
    if (area && l.visible && max3(l.color) > kMaxRadiance)
        c.fail(key_path(p, "color"), "a visible area light's color is over the radiance limit of " + format_number(kMaxRadiance));
}

// ---- objects ----------------------------------------------------------------------------------

void check_transform(const Checker& c, const std::string& p, const Affine3& m) {
    const std::string at = key_path(p, "transform");
    if (!m.all_finite()) c.fail(at, "the transform has an entry that is not finite (NaN or Inf)");
    const auto within_float_range = [](const Affine3& a) {
        for (const auto& row : a.m)
            for (double v : row)
                if (!(std::abs(v) <= kFloatMax)) return false;
        return true;
    };
    const char* overflow = "the transform overflows the 32-bit float range "
                           "(an entry of its matrix or of its inverse is over 3.4e38)";
    if (!within_float_range(m)) c.fail(at, overflow);
    if (!m.invertible()) c.fail(at, "the composed transform is singular or too ill-conditioned");
    if (!within_float_range(m.inverse())) c.fail(at, overflow);
}

void check_sphere(const Checker& c, const std::string& p, const SphereDesc& s) {
    c.vec3(key_path(p, "center"), s.center);
    c.at_least(key_path(p, "radius"), s.radius, 0.0, false, "radius");
}

void check_plane(const Checker& c, const std::string& p, const PlaneDesc& s) {
    c.vec3(key_path(p, "point"), s.point);
    c.direction(key_path(p, "normal"), s.normal, "normal");
}

void check_triangle(const Checker& c, const std::string& p, const TriangleDesc& t) {
    for (std::size_t k = 0; k < 3; ++k) c.vec3(index_path(key_path(p, "vertices"), k), t.vertices[k]);
}

std::string out_of_range(long long index, std::size_t vertices) {
    return "face index " + std::to_string(index) + " is out of range: the mesh has " + std::to_string(vertices) + " vertices";
}

// A mesh held in the caller's float buffers: float coordinates are within the float range
// whenever they are finite.
void check_mesh_buffers(const Checker& c, const std::string& p, const MeshBuffers& b) {
    const std::string vp = key_path(p, "vertices"), fp = key_path(p, "faces"), np = key_path(p, "normals");
    constexpr auto kMaxVertices = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
    if (b.vertex_count > kMaxVertices)
        c.fail(vp, "a mesh may have at most " + std::to_string(kMaxVertices) + " vertices, got " + std::to_string(b.vertex_count));
    // Strides in bytes between consecutive triples: whole floats (or indices), not overlapping.
    const auto stride_ok = [](std::size_t s) { return s >= 3 * sizeof(float) && s % sizeof(float) == 0; };
    if (b.vertex_count > 0 && b.vertices == nullptr)
        c.fail(vp, "the vertex buffer is null but holds " + std::to_string(b.vertex_count) + " vertices");
    if (!stride_ok(b.vertex_stride))
        c.fail(vp, "the vertex stride must be a multiple of 4 bytes and at least 12, got " + std::to_string(b.vertex_stride));
    if (b.triangle_count > 0 && b.indices == nullptr)
        c.fail(fp, "the index buffer is null but holds " + std::to_string(b.triangle_count) + " triangles");
    if (!stride_ok(b.index_stride))
        c.fail(fp, "the index stride must be a multiple of 4 bytes and at least 12, got " + std::to_string(b.index_stride));
    if (b.normals != nullptr && !stride_ok(b.normal_stride))
        c.fail(np, "the normal stride must be a multiple of 4 bytes and at least 12, got " + std::to_string(b.normal_stride));
    for (std::size_t i = 0; i < b.vertex_count; ++i) {
        const Vec3d v = b.vertex(i);
        if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))) c.vec3(index_path(vp, i), v);
    }
    for (std::size_t k = 0; k < b.triangle_count; ++k) {
        const auto f = b.index(k);
        for (std::size_t j = 0; j < 3; ++j)
            if (f[j] >= b.vertex_count) c.fail(index_path(index_path(fp, k), j), out_of_range(f[j], b.vertex_count));
    }
    if (b.normals != nullptr)
        for (std::size_t i = 0; i < b.vertex_count; ++i) {
            const Vec3d n = b.normal(i);
            if (!(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z))) c.vec3(index_path(np, i), n);
        }
}

void check_mesh(const Checker& c, const std::string& p, const MeshDesc& m) {
    if (m.buffers) {
        check_mesh_buffers(c, p, *m.buffers);
        return;
    }
    const std::string vp = key_path(p, "vertices"), fp = key_path(p, "faces"), np = key_path(p, "normals");
    for (std::size_t i = 0; i < m.vertices.size(); ++i) c.vec3(index_path(vp, i), m.vertices[i]);
    for (std::size_t k = 0; k < m.faces.size(); ++k)
        for (std::size_t j = 0; j < 3; ++j) {
            const std::int32_t i = m.faces[k][j];
            const std::string at = index_path(index_path(fp, k), j);
            if (i < 0) c.fail(at, "face indices must be >= 0, got " + std::to_string(i));
            if (static_cast<std::size_t>(i) >= m.vertices.size()) c.fail(at, out_of_range(i, m.vertices.size()));
        }
    if (!m.normals.empty()) {
        if (m.normals.size() != m.vertices.size())
            c.fail(np, "\"normals\" needs one normal per vertex (" + std::to_string(m.vertices.size()) + "), got " +
                           std::to_string(m.normals.size()));
        // Unit, or zero for a vertex without one (smooth normals of a vertex no face uses).
        for (std::size_t i = 0; i < m.normals.size(); ++i) c.vec3(index_path(np, i), m.normals[i]);
    }
}

void check_quadric(const Checker& c, const std::string& p, const QuadricDesc& q) {
    if (q.shape == QuadricShape::raw) {
        const std::string at = key_path(p, "coefficients");
        bool all_zero = true;
        for (std::size_t i = 0; i < 10; ++i) all_zero = c.number(index_path(at, i), q.coefficients[i]) == 0 && all_zero;
        if (all_zero) c.fail(at, "quadric coefficients must not all be 0");
    } else if (q.shape >= QuadricShape::ellipsoid && q.shape < QuadricShape::raw) {
        const std::string at = key_path(p, "radii");
        c.vec3(at, q.radii);
        const double r[3] = {q.radii.x, q.radii.y, q.radii.z};
        for (std::size_t k = 0; k < 3; ++k) c.at_least(index_path(at, k), r[k], 0.0, false, "each radius");
    } else {
        c.fail(key_path(p, "shape"), "unknown quadric shape " + std::to_string(static_cast<int>(q.shape)));
    }
    if (q.clipped) {
        const std::string at = key_path(p, "clip");
        c.vec3(key_path(at, "min"), q.clip_min);
        c.vec3(key_path(at, "max"), q.clip_max);
        if (!(q.clip_min.x < q.clip_max.x && q.clip_min.y < q.clip_max.y && q.clip_min.z < q.clip_max.z))
            c.fail(at, "clip box needs min < max on every axis");
    }
}

void check_torus(const Checker& c, const std::string& p, const TorusDesc& t) {
    c.at_least(key_path(p, "major"), t.major, 0.0, false, "major radius");
    c.at_least(key_path(p, "minor"), t.minor, 0.0, false, "minor radius");
    if (!(t.minor < t.major))
        c.fail(key_path(p, "minor"),
               "minor radius must be smaller than the major radius (spindle and horn tori are not supported), got " +
                   format_number(t.minor));
}

void check_polygon(const Checker& c, const std::string& p, const PolygonDesc& g) {
    const bool one = g.loops.size() == 1;
    const std::string where = key_path(p, one ? "vertices" : "loops");
    const auto loop_path = [&](std::size_t l) { return one ? where : index_path(where, l); };
    if (g.loops.empty()) c.fail(where, "a polygon needs at least one loop");
    for (std::size_t l = 0; l < g.loops.size(); ++l)
        for (std::size_t k = 0; k < g.loops[l].size(); ++k) c.vec3(index_path(loop_path(l), k), g.loops[l][k]);
    try {
        make_polygon(g.loops, Affine3::identity());
    } catch (const PolygonError& e) {
        const std::size_t l = e.loop < g.loops.size() ? e.loop : 0;
        c.fail(e.vertex < g.loops[l].size() ? index_path(loop_path(l), e.vertex) : loop_path(l), e.what());
    }
}

void check_prism(const Checker& c, const std::string& p, const PrismDesc& g) {
    const bool one = g.loops.size() == 1;
    const std::string where = key_path(p, one ? "profile" : "loops");
    if (g.loops.empty()) c.fail(where, "a prism needs at least one profile loop");
    for (std::size_t l = 0; l < g.loops.size(); ++l) {
        const std::string lp = one ? where : index_path(where, l);
        if (g.loops[l].size() < 3)
            c.fail(lp, "a prism profile loop needs at least 3 vertices, got " + std::to_string(g.loops[l].size()));
        for (std::size_t k = 0; k < g.loops[l].size(); ++k) {
            const std::string vp = index_path(lp, k);
            c.number(index_path(vp, 0), g.loops[l][k].first);
            c.number(index_path(vp, 1), g.loops[l][k].second);
        }
    }
    const std::string hp = key_path(p, "height");
    c.number(index_path(hp, 0), g.y_lo);
    c.number(index_path(hp, 1), g.y_hi);
    if (!(g.y_lo < g.y_hi))
        c.fail(hp, "height needs y_lo < y_hi, got [" + format_number(g.y_lo) + ", " + format_number(g.y_hi) + "]");
    try {
        make_prism(g.loops, g.y_lo, g.y_hi, Affine3::identity());
    } catch (const std::invalid_argument& e) {
        c.fail(where, e.what());
    }
}

void check_lathe(const Checker& c, const std::string& p, const LatheDesc& g) {
    const std::string at = key_path(p, "profile");
    if (g.profile.size() < 2) c.fail(at, "a lathe profile needs at least 2 points, got " + std::to_string(g.profile.size()));
    for (std::size_t k = 0; k < g.profile.size(); ++k) {
        const std::string pp = index_path(at, k);
        const double r = c.number(index_path(pp, 0), g.profile[k].first);
        c.number(index_path(pp, 1), g.profile[k].second);
        if (r < 0) c.fail(index_path(pp, 0), "a lathe radius must be >= 0, got " + format_number(r));
    }
    try {
        make_lathe(g.profile, Affine3::identity());
    } catch (const std::invalid_argument& e) {
        c.fail(at, e.what());
    }
}

void check_box(const Checker& c, const std::string& p, const BoxDesc& b) {
    c.vec3(key_path(p, "min"), b.min);
    c.vec3(key_path(p, "max"), b.max);
    if (!(b.min.x < b.max.x && b.min.y < b.max.y && b.min.z < b.max.z))
        c.fail(key_path(p, "max"), "a box needs min < max on every axis");
}

void check_blob(const Checker& c, const std::string& p, const BlobDesc& b) {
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

// The "type" name the scene format gives each shape (a MeshDesc is written "triangles", or
// comes from a "mesh", "height_field" or "bicubic_patch").
const char* type_name(const Shape& s) {
    static const char* const kNames[] = {"sphere", "plane", "triangle", "triangles", "quadric", "torus",
                                         "polygon", "prism", "lathe", "box", "csg", "blob"};
    static_assert(std::size(kNames) == std::variant_size_v<Shape>);
    return kNames[s.index()];
}

void check_shape(const Checker& c, const std::string& p, const Shape& s);

void check_csg(const Checker& c, const std::string& p, const CsgDesc& g) {
    const char* op = g.op == CsgOp::union_ ? "union" : g.op == CsgOp::intersection ? "intersection"
                                                  : g.op == CsgOp::difference  ? "difference"
                                                                               : nullptr;
    if (op == nullptr) c.fail(key_path(p, "operation"), "unknown csg operation " + std::to_string(static_cast<int>(g.op)));
    const std::string at = key_path(p, "children");
    const std::size_t least = g.op == CsgOp::difference ? 2 : 1;
    if (g.children.size() < least)
        c.fail(at, "a csg " + std::string(op) + " needs at least " + std::to_string(least) + " children, got " +
                       std::to_string(g.children.size()));
    // The child types of load_scene.cpp's kCsgChildTypes, with the keys a quadric child accepts
    // (it takes no clip box).
    static constexpr std::string_view kChildTypes[] = {"sphere", "quadric", "plane", "box", "torus", "csg"};
    for (std::size_t k = 0; k < g.children.size(); ++k) {
        const ObjectDesc& child = g.children[k];
        const std::string cp = index_path(at, k);
        const std::string type = type_name(child.shape);
        if (std::find(std::begin(kChildTypes), std::end(kChildTypes), type) == std::end(kChildTypes)) {
            std::string known;
            for (std::string_view n : kChildTypes) known += (known.empty() ? "'" : ", '") + std::string(n) + "'";
            c.fail(key_path(cp, "type"), "unknown csg child type '" + type + "'" + suggestion(type, kChildTypes) +
                                             " (known: " + known + ")");
        }
        if (const auto* q = std::get_if<QuadricDesc>(&child.shape); q != nullptr && q->clipped)
            c.fail(key_path(cp, "clip"),
                   "unknown key 'clip' (accepted: 'type', 'shape', 'radii', 'coefficients', 'transform')");
        check_shape(c, cp, child.shape);
        check_transform(c, cp, child.transform);
    }
}

void check_shape(const Checker& c, const std::string& p, const Shape& s) {
    std::visit(
        [&](const auto& shape) {
            using T = std::decay_t<decltype(shape)>;
            if constexpr (std::is_same_v<T, SphereDesc>) check_sphere(c, p, shape);
            else if constexpr (std::is_same_v<T, PlaneDesc>) check_plane(c, p, shape);
            else if constexpr (std::is_same_v<T, TriangleDesc>) check_triangle(c, p, shape);
            else if constexpr (std::is_same_v<T, MeshDesc>) check_mesh(c, p, shape);
            else if constexpr (std::is_same_v<T, QuadricDesc>) check_quadric(c, p, shape);
            else if constexpr (std::is_same_v<T, TorusDesc>) check_torus(c, p, shape);
            else if constexpr (std::is_same_v<T, PolygonDesc>) check_polygon(c, p, shape);
            else if constexpr (std::is_same_v<T, PrismDesc>) check_prism(c, p, shape);
            else if constexpr (std::is_same_v<T, LatheDesc>) check_lathe(c, p, shape);
            else if constexpr (std::is_same_v<T, BoxDesc>) check_box(c, p, shape);
            else if constexpr (std::is_same_v<T, CsgDesc>) check_csg(c, p, shape);
            else if constexpr (std::is_same_v<T, BlobDesc>) check_blob(c, p, shape);
            else static_assert(sizeof(T) == 0, "validate: a shape without its checks");
        },
        s);
}

void check_object(const Checker& c, const ObjectDesc& o, std::size_t i) {
    const std::string p = index_path("objects", i);
    const std::size_t materials = c.description().materials.size();
    if (o.material < 0 || static_cast<std::size_t>(o.material) >= materials)
        c.fail(key_path(p, "material"), "material index " + std::to_string(o.material) + " is out of range: the scene has " +
                                            std::to_string(materials) + " materials");
    check_shape(c, p, o.shape);
    check_transform(c, p, o.transform);
}

// ---- render -----------------------------------------------------------------------------------

void check_render(const Checker& c, const RenderDesc& r) {
    c.at_least("render.shadow_offset", r.shadow_offset, 0.0, true, "shadow_offset");
    c.integer("render.max_depth", r.max_depth, 0, kMaxRenderDepth, "max_depth");
    c.integer("render.samples_per_pixel", r.samples_per_pixel, 1, kMaxSamplesPerPixel, "samples_per_pixel");
    c.number("render.adaptive_threshold", r.adaptive_threshold);  // < 0: off (a file writes none)
    std::vector<std::string_view> known;
    for (Effect e : kAllEffects) known.push_back(effect_name(e));
    for (std::size_t k = 0; k < r.disable_effects.size(); ++k) {
        const std::string& name = r.disable_effects[k];
        if (!effect_from_name(name))
            c.fail(index_path("render.disable_effects", k), "unknown effect '" + shortened(name) + "'" + suggestion(name, known));
    }
}

}  // namespace

void validate(const Description& d) {
    const Checker c(d);
    check_image(c, d.image);
    check_camera(c, d.camera);
    c.color("background", d.background);
    c.color("ambient", d.ambient);
    for (std::size_t i = 0; i < d.materials.size(); ++i) check_material(c, d.materials, i);
    const double ambient[3] = {d.ambient.x, d.ambient.y, d.ambient.z};
    for (std::size_t k = 0; k < 3; ++k)
        if (ambient[k] > kMaxRadiance)
            c.fail(index_path("ambient", k), "ambient " + format_number(ambient[k]) + " is over the radiance limit of " +
                                                 format_number(kMaxRadiance));
    Vec3d total = d.ambient;  // the radiance limit holds for the ambient light and all lights together
    for (std::size_t i = 0; i < d.lights.size(); ++i) {
        const LightDesc& l = d.lights[i];
        check_light(c, l, i);
        total = total + l.color * l.intensity;
        const double most = max3(total);
        if (most > kMaxRadiance)
            c.fail(key_path(index_path("lights", i), "intensity"),
                   "the ambient light and the lights up to this one add up to radiance " + format_number(most) +
                       ", over the limit of " + format_number(kMaxRadiance));
    }
    for (std::size_t i = 0; i < d.objects.size(); ++i) check_object(c, d.objects[i], i);
    check_render(c, d.render);
}

}  // namespace lanecast::scene
