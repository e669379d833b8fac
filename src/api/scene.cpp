// SPDX-License-Identifier: Apache-2.0
// src/api/scene.cpp — lanecast::Scene: a scene built in code, and commit().
//
// Every add_* appends to the same scene::Description the JSON loader fills, with the JSON path
// the value would have in the scene format ("objects[3]"), so both paths meet at the same
// validation, compile and BVH build and give bit-identical scenes. Values are converted exactly:
// float inputs widen to double, and transforms compose with the loader's arithmetic
// (soa/transform.hpp's then()). commit() validates, compiles, builds the BVH and maps every
// table row to its (ObjectId, primitive); until then nothing is checked, so add_* are cheap.
#include "lanecast/scene.hpp"

#include "lanecast/query.hpp"

#include "src/scene/acceleration.hpp"
#include "src/api/scene_data.hpp"
#include "src/geometry/tessellate.hpp"
#include "src/platform/cpu.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/scene_error.hpp"
#include "src/scene/validate.hpp"
#include "src/version.hpp"

#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <string>

namespace lanecast {

// ---- vocabulary ------------------------------------------------------------------------------

namespace {

Vec3<double> vec(const Double3& v) noexcept { return {v.x, v.y, v.z}; }
Double3 dbl(const Vec3<double>& v) noexcept { return {v.x, v.y, v.z}; }

Affine3 affine(const Transform& t) noexcept {
    Affine3 a;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) a.m[r][c] = t.m[r][c];
    return a;
}
Transform transform_of(const Affine3& a) noexcept {
    Transform t;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) t.m[r][c] = a.m[r][c];
    return t;
}

}  // namespace

Transform Transform::translate(Double3 t) noexcept { return transform_of(Affine3::translate(vec(t))); }
Transform Transform::scale(Double3 s) noexcept { return transform_of(Affine3::scale(vec(s))); }
Transform Transform::rotate_x(double degrees) noexcept { return transform_of(Affine3::rotate({1, 0, 0}, degrees)); }
Transform Transform::rotate_y(double degrees) noexcept { return transform_of(Affine3::rotate({0, 1, 0}, degrees)); }
Transform Transform::rotate_z(double degrees) noexcept { return transform_of(Affine3::rotate({0, 0, 1}, degrees)); }
Transform Transform::rotate(Double3 axis, double degrees) noexcept {
    return transform_of(Affine3::rotate(vec(axis), degrees));
}
Transform Transform::then(const Transform& next) const noexcept {
    return transform_of(lanecast::then(affine(*this), affine(next)));
}

const char* status_name(Status s) noexcept {
    switch (s) {
        case Status::ok: return "ok";
        case Status::not_committed: return "the scene is not committed";
        case Status::invalid_argument: return "invalid argument";
        case Status::cpu_unsupported: return "this CPU lacks the instruction set of the SIMD backend";
        case Status::out_of_memory: return "out of memory";
        case Status::cancelled: return "cancelled";
    }
    return "unknown status";
}

Error::Error(Kind kind, std::string file, int line, int column, std::string path, std::string message,
             const std::string& what)
    : std::runtime_error(what),
      kind_(kind),
      file_(std::move(file)),
      line_(line),
      column_(column),
      path_(std::move(path)),
      message_(std::move(message)) {}

const char* version() noexcept { return kVersionString; }

namespace {
template <class Shape>
CsgChild csg_child(CsgChild::Kind kind, Shape CsgChild::*member, const Shape& shape, std::optional<Transform> t) {
    CsgChild c;
    c.kind = kind;
    c.*member = shape;
    c.transform = t;
    return c;
}
}  // namespace

CsgChild CsgChild::of(const Sphere& s, std::optional<Transform> t) {
    return csg_child(Kind::sphere, &CsgChild::sphere, s, t);
}
CsgChild CsgChild::of(const Quadric& q, std::optional<Transform> t) {
    return csg_child(Kind::quadric, &CsgChild::quadric, q, t);
}
CsgChild CsgChild::of(const Plane& p, std::optional<Transform> t) { return csg_child(Kind::plane, &CsgChild::plane, p, t); }
CsgChild CsgChild::of(const Box& b, std::optional<Transform> t) { return csg_child(Kind::box, &CsgChild::box, b, t); }
CsgChild CsgChild::of(const Torus& t, std::optional<Transform> tr) {
    return csg_child(Kind::torus, &CsgChild::torus, t, tr);
}
CsgChild CsgChild::of(const Cylinder& c, std::optional<Transform> t) {
    return csg_child(Kind::cylinder, &CsgChild::cylinder, c, t);
}
CsgChild CsgChild::of(const CappedCone& c, std::optional<Transform> t) { return csg_child(Kind::cone, &CsgChild::cone, c, t); }
CsgChild CsgChild::of(Csg csg, std::optional<Transform> t) {
    CsgChild c;
    c.kind = Kind::csg, c.csg = std::make_shared<Csg>(std::move(csg)), c.transform = t;
    return c;
}

// ---- shapes into descriptions ----------------------------------------------------------------

namespace {

using scene::ObjectDesc;
using scene::Shape;

scene::SphereDesc desc_of(const Sphere& s) { return {vec(s.center), s.radius}; }
scene::PlaneDesc desc_of(const Plane& p) { return {vec(p.point), vec(p.normal)}; }
scene::TriangleDesc desc_of(const Triangle& t) { return {{vec(t.a), vec(t.b), vec(t.c)}}; }
scene::QuadricDesc desc_of(const Quadric& q) {
    scene::QuadricDesc d;
    d.shape = static_cast<QuadricShape>(static_cast<int>(q.shape));
    d.radii = vec(q.radii);
    for (std::size_t i = 0; i < 10; ++i) d.coefficients[i] = q.coefficients[i];
    d.clipped = q.clipped;
    d.clip_min = vec(q.clip_min);
    d.clip_max = vec(q.clip_max);
    return d;
}
static_assert(static_cast<int>(QuadricType::raw) == static_cast<int>(QuadricShape::raw) &&
                  static_cast<int>(QuadricType::hyperboloid2) == static_cast<int>(QuadricShape::hyperboloid2) &&
                  static_cast<int>(QuadricType::ellipsoid) == static_cast<int>(QuadricShape::ellipsoid),
              "QuadricType lists the shapes in QuadricShape's order");
scene::TorusDesc desc_of(const Torus& t) { return {t.major, t.minor}; }
scene::DiscDesc desc_of(const Disc& d) { return {vec(d.center), vec(d.normal), d.radius, d.hole_radius}; }
scene::CylinderDesc desc_of(const Cylinder& c) { return {vec(c.base), vec(c.cap), c.radius, c.open}; }
scene::ConeDesc desc_of(const CappedCone& c) { return {vec(c.base), c.base_radius, vec(c.cap), c.cap_radius, c.open}; }
scene::PolyDesc desc_of(const Poly& p) { return {p.degree, p.coefficients, vec(p.clip_min), vec(p.clip_max), p.clipped}; }
scene::PolygonDesc desc_of(const Polygon& p) {
    scene::PolygonDesc d;
    for (const auto& loop : p.loops) {
        d.loops.emplace_back();
        for (const Double3& v : loop) d.loops.back().push_back(vec(v));
    }
    return d;
}
static_assert(static_cast<int>(PrismSpline::bezier) == static_cast<int>(ProfileSpline::bezier) &&
                  static_cast<int>(PrismSpline::cubic) == static_cast<int>(ProfileSpline::cubic) &&
                  static_cast<int>(PrismSweep::conic) == static_cast<int>(ProfileSweep::conic),
              "PrismSpline and PrismSweep list their values in ProfileSpline's and ProfileSweep's order");
scene::PrismDesc desc_of(const Prism& p) {
    return {p.loops, p.y_lo, p.y_hi, static_cast<ProfileSpline>(p.spline), static_cast<ProfileSweep>(p.sweep), p.open};
}
static_assert(static_cast<int>(LatheSpline::bezier) == static_cast<int>(ProfileSpline::bezier) &&
                  static_cast<int>(LatheSpline::cubic) == static_cast<int>(ProfileSpline::cubic) &&
                  static_cast<int>(LatheSpline::quadratic) == static_cast<int>(ProfileSpline::quadratic),
              "LatheSpline lists its values in ProfileSpline's order");
scene::LatheDesc desc_of(const Lathe& l) { return {l.profile, static_cast<ProfileSpline>(l.spline)}; }
scene::BoxDesc desc_of(const Box& b) { return {vec(b.min), vec(b.max)}; }
static_assert(static_cast<int>(SphereSweepSpline::cubic) == static_cast<int>(SweepSpline::cubic) &&
                  static_cast<int>(SphereSweepSpline::b_spline) == static_cast<int>(SweepSpline::b_spline),
              "SphereSweepSpline lists its values in SweepSpline's order");
scene::SphereSweepDesc desc_of(const SphereSweep& s) {
    scene::SphereSweepDesc d;
    d.spline = static_cast<SweepSpline>(s.spline);
    for (const SphereSweep::Control& c : s.spheres) d.spheres.push_back({c.center.x, c.center.y, c.center.z, c.radius});
    return d;
}
scene::BlobDesc desc_of(const Blob& b) {
    scene::BlobDesc d;
    d.threshold = b.threshold;
    d.field = b.field == BlobField::exponential ? BlobFieldKind::exponential : BlobFieldKind::polynomial;
    for (const Blob::Component& c : b.components)
        d.components.push_back({vec(c.center), c.radius, c.strength, c.cylinder, vec(c.end)});
    return d;
}

void place(ObjectDesc& o, const std::optional<Transform>& t) {
    if (t) {
        o.transform = affine(*t);
        o.transformed = true;
    }
}

scene::CsgDesc desc_of(const Csg& c, const std::string& path);

ObjectDesc child_of(const CsgChild& c, const std::string& path) {
    ObjectDesc o;
    o.where.path = path;
    place(o, c.transform);
    o.has_material = c.material.has_value();
    o.inverse = c.inverse;
    if (c.material) o.material = static_cast<std::int32_t>(std::min<MaterialId>(*c.material, 0x7FFFFFFF));
    switch (c.kind) {
        case CsgChild::Kind::sphere: o.shape = desc_of(c.sphere); break;
        case CsgChild::Kind::quadric: o.shape = desc_of(c.quadric); break;
        case CsgChild::Kind::plane: o.shape = desc_of(c.plane); break;
        case CsgChild::Kind::box: o.shape = desc_of(c.box); break;
        case CsgChild::Kind::torus: o.shape = desc_of(c.torus); break;
        case CsgChild::Kind::cylinder: o.shape = desc_of(c.cylinder); break;
        case CsgChild::Kind::cone: o.shape = desc_of(c.cone); break;
        case CsgChild::Kind::csg:
            o.shape = c.csg ? desc_of(*c.csg, path) : scene::CsgDesc{};
            break;
    }
    return o;
}

scene::CsgDesc desc_of(const Csg& c, const std::string& path) {
    scene::CsgDesc d;
    d.op = c.op == CsgOp::union_ ? scene::CsgOp::union_
           : c.op == CsgOp::intersection ? scene::CsgOp::intersection : scene::CsgOp::difference;
    for (std::size_t i = 0; i < c.children.size(); ++i)
        d.children.push_back(child_of(c.children[i], path + ".children[" + std::to_string(i) + "]"));
    return d;
}

scene::LightDesc light_base(LightType type, const LightBase& l) {
    scene::LightDesc d;
    d.type = type;
    d.color = vec(l.color);
    d.intensity = l.intensity;
    d.shadows = l.shadows;
    return d;
}
void set_cone(scene::LightDesc& d, const Cone& c) {
    d.cone_angle_degrees = c.cone_angle_degrees;
    d.falloff = c.falloff;
    d.soft_edge_degrees = c.soft_edge_degrees;
}
Vec3<double> attenuation_of(const Attenuation& a) { return {a.constant, a.linear, a.quadratic}; }
void set_area(scene::LightDesc& d, const AreaLightBase& l) {
    d.position = vec(l.position);
    d.samples = l.samples;
    d.sampling = l.sampling == AreaSampling::area ? scene::AreaSampling::area : scene::AreaSampling::center;
    d.visible = l.visible;
    d.attenuation = attenuation_of(l.attenuation);
    d.area_cone = l.spot;
    if (l.spot) set_cone(d, l.cone);
    d.centre_highlights = l.highlights == AreaHighlights::centre;
    d.adaptive = l.adaptive;
}

[[noreturn]] void usage_error(const std::string& scene_name, const std::string& message) {
    throw Error(Error::Kind::usage, scene_name, 0, 0, "", message, scene_name + ": error: " + message);
}

}  // namespace

// ---- Scene -----------------------------------------------------------------------------------

Scene::Scene(std::string name) : data_(std::make_unique<SceneData>()) {
    data_->name = name;
    data_->description.name = std::move(name);
}
Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

const std::string& Scene::name() const noexcept { return data_->name; }
bool Scene::committed() const noexcept { return data_->committed; }
std::size_t Scene::object_count() const noexcept { return data_->objects; }

namespace {

void require_open(const SceneData& d, const char* what) {
    if (d.committed) usage_error(d.name, std::string(what) + " on a committed scene (a committed scene is immutable)");
}

// Appends one description object of the next ObjectId.
ObjectId add_object(SceneData& d, Shape shape, const ObjectOptions& o) {
    require_open(d, "add");
    const auto id = static_cast<ObjectId>(d.objects);
    if (d.objects >= kNoObject) usage_error(d.name, "too many objects");
    ObjectDesc od;
    od.shape = std::move(shape);
    od.material = static_cast<std::int32_t>(std::min<MaterialId>(o.material, 0x7FFFFFFF));
    od.where.path = "objects[" + std::to_string(id) + "]";
    place(od, o.transform);
    od.casts_shadow = !o.no_shadow;
    d.description.objects.push_back(std::move(od));
    d.object_of.push_back(id);
    d.first_primitive_of.push_back(0);
    ++d.objects;
    return id;
}

}  // namespace

MaterialId Scene::add_material(const Material& m) {
    require_open(*data_, "add_material");
    scene::MaterialDesc d;
    const auto id = static_cast<MaterialId>(data_->description.materials.size());
    d.name = m.name.empty() ? "material" + std::to_string(id) : m.name;
    d.color = vec(m.color);
    d.specular_color = vec(m.specular_color);
    d.ka = m.ka, d.kd = m.kd, d.ks = m.ks, d.shininess = m.shininess;
    d.emission = vec(m.emission);
    d.reflectivity = m.reflectivity;
    d.transparency = m.transparency;
    d.filter = m.filter;
    d.ior = m.ior;
    d.absorption = vec(m.absorption);
    d.where.path = "materials." + d.name;
    data_->description.materials.push_back(std::move(d));
    return id;
}

void Scene::set_camera(const Camera& c) {
    require_open(*data_, "set_camera");
    scene::CameraDesc& d = data_->description.camera;
    d.eye = vec(c.eye), d.target = vec(c.target), d.up = vec(c.up), d.fov_y_degrees = c.fov_y_degrees;
    d.where.path = "camera";
}
Camera Scene::camera() const {
    const scene::CameraDesc& d = data_->description.camera;
    if (data_->committed) {
        const CameraSpec& c = data_->compiled.camera;
        return {dbl(c.eye), dbl(c.target), dbl(c.up), c.fov_y_degrees};
    }
    return {dbl(d.eye), dbl(d.target), dbl(d.up), d.fov_y_degrees};
}

void Scene::set_render_settings(const RenderSettings& r) {
    require_open(*data_, "set_render_settings");
    scene::Description& d = data_->description;
    d.image.width = r.width, d.image.height = r.height;
    d.background = vec(r.background);
    d.ambient = vec(r.ambient);
    d.render.shadow_offset = r.shadow_offset;
    try {
        d.render.accuracy = parse_accuracy(r.accuracy);
    } catch (const std::invalid_argument& e) {
        throw scene::SceneError(d.name, scene::SceneErrorKind::invalid, {0, 0, "render.accuracy"}, e.what());
    }
    d.render.max_depth = r.max_depth;
    d.render.min_weight = r.min_weight;
    d.render.samples_per_pixel = r.samples_per_pixel;
    d.render.adaptive_threshold = r.adaptive_threshold;
    d.render.disable_effects = r.disable_effects;
}
RenderSettings Scene::render_settings() const {
    const scene::Description& d = data_->description;
    RenderSettings r;
    if (data_->committed) {
        const CompiledScene& c = data_->compiled;
        r.width = c.width, r.height = c.height;
        r.background = {c.background.x, c.background.y, c.background.z};
        r.ambient = {c.lights.ambient.x, c.lights.ambient.y, c.lights.ambient.z};
        r.shadow_offset = c.shadow_offset;
        r.accuracy = accuracy_spec(c.accuracy);
        r.max_depth = c.max_depth;
        r.min_weight = c.min_weight;
        r.samples_per_pixel = c.samples_per_pixel;
        r.adaptive_threshold = c.adaptive_threshold;
        r.disable_effects = data_->disabled_effects;
        return r;
    }
    r.width = d.image.width, r.height = d.image.height;
    r.background = dbl(d.background);
    r.ambient = dbl(d.ambient);
    r.shadow_offset = d.render.shadow_offset;
    r.accuracy = accuracy_spec(d.render.accuracy);
    r.max_depth = d.render.max_depth;
    r.min_weight = d.render.min_weight;
    r.samples_per_pixel = d.render.samples_per_pixel;
    r.adaptive_threshold = d.render.adaptive_threshold;
    r.disable_effects = d.render.disable_effects;
    return r;
}

namespace {
std::uint32_t add_light_desc(SceneData& d, scene::LightDesc l) {
    require_open(d, "add_light");
    const auto id = static_cast<std::uint32_t>(d.description.lights.size());
    l.where.path = "lights[" + std::to_string(id) + "]";
    d.description.lights.push_back(std::move(l));
    return id;
}
}  // namespace

std::uint32_t Scene::add_light(const PointLight& l) {
    scene::LightDesc d = light_base(LightType::point, l);
    d.position = vec(l.position);
    d.attenuation = attenuation_of(l.attenuation);
    return add_light_desc(*data_, std::move(d));
}
std::uint32_t Scene::add_light(const DirectionalLight& l) {
    scene::LightDesc d = light_base(LightType::directional, l);
    d.direction = vec(l.direction);
    return add_light_desc(*data_, std::move(d));
}
std::uint32_t Scene::add_light(const SpotLight& l) {
    scene::LightDesc d = light_base(LightType::spot, l);
    d.position = vec(l.position);
    d.direction = vec(l.direction);
    set_cone(d, l.cone);
    d.attenuation = attenuation_of(l.attenuation);
    return add_light_desc(*data_, std::move(d));
}
std::uint32_t Scene::add_light(const Headlight& l) {
    scene::LightDesc d = light_base(LightType::headlight, l);
    set_cone(d, l.cone);
    d.attenuation = attenuation_of(l.attenuation);
    return add_light_desc(*data_, std::move(d));
}
std::uint32_t Scene::add_light(const RectLight& l) {
    scene::LightDesc d = light_base(LightType::rect, l);
    set_area(d, l);
    d.edge_u = vec(l.edge_u);
    d.edge_v = vec(l.edge_v);
    const bool axis_given = !(l.spot_direction.x == 0 && l.spot_direction.y == 0 && l.spot_direction.z == 0);
    d.direction = axis_given ? vec(l.spot_direction) : cross(d.edge_u, d.edge_v);
    return add_light_desc(*data_, std::move(d));
}
std::uint32_t Scene::add_light(const DiscLight& l) {
    scene::LightDesc d = light_base(LightType::disc, l);
    set_area(d, l);
    d.direction = vec(l.normal);
    d.radius = l.radius;
    return add_light_desc(*data_, std::move(d));
}

ObjectId Scene::add(const Sphere& s, const ObjectOptions& o) { return add_object(*data_, desc_of(s), o); }
ObjectId Scene::add(const Plane& p, const ObjectOptions& o) { return add_object(*data_, desc_of(p), o); }
ObjectId Scene::add(const Triangle& t, const ObjectOptions& o) { return add_object(*data_, desc_of(t), o); }
ObjectId Scene::add(const Quadric& q, const ObjectOptions& o) { return add_object(*data_, desc_of(q), o); }
ObjectId Scene::add(const Torus& t, const ObjectOptions& o) { return add_object(*data_, desc_of(t), o); }
ObjectId Scene::add(const Polygon& p, const ObjectOptions& o) { return add_object(*data_, desc_of(p), o); }
ObjectId Scene::add(const Prism& p, const ObjectOptions& o) { return add_object(*data_, desc_of(p), o); }
ObjectId Scene::add(const Lathe& l, const ObjectOptions& o) { return add_object(*data_, desc_of(l), o); }
ObjectId Scene::add(const Sor& s, const ObjectOptions& o) { return add_object(*data_, scene::SorDesc{s.points, s.open}, o); }
ObjectId Scene::add(const SphereSweep& s, const ObjectOptions& o) { return add_object(*data_, desc_of(s), o); }
ObjectId Scene::add(const Box& b, const ObjectOptions& o) { return add_object(*data_, desc_of(b), o); }
ObjectId Scene::add(const Blob& b, const ObjectOptions& o) { return add_object(*data_, desc_of(b), o); }
ObjectId Scene::add(const Disc& d, const ObjectOptions& o) { return add_object(*data_, desc_of(d), o); }
ObjectId Scene::add(const Cylinder& c, const ObjectOptions& o) { return add_object(*data_, desc_of(c), o); }
ObjectId Scene::add(const CappedCone& c, const ObjectOptions& o) { return add_object(*data_, desc_of(c), o); }
ObjectId Scene::add(const Poly& p, const ObjectOptions& o) { return add_object(*data_, desc_of(p), o); }
ObjectId Scene::add(const Csg& c, const ObjectOptions& o) {
    require_open(*data_, "add");
    return add_object(*data_, desc_of(c, "objects[" + std::to_string(data_->objects) + "]"), o);
}

// Height fields and patches are tessellated here, as the JSON loader does, with its errors
// reported at the object.
ObjectId Scene::add(const HeightField& h, const ObjectOptions& o) {
    require_open(*data_, "add");
    const std::string path = "objects[" + std::to_string(data_->objects) + "]";
    const auto fail = [&](const std::string& message) -> void {
        throw scene::SceneError(data_->name, scene::SceneErrorKind::invalid, {0, 0, path}, message);
    };
    const bool grid = h.method == HeightFieldMethod::grid;
    const int max_side = grid ? kMaxHeightGridSide : scene::kMaxMeshHeightFieldSide;  // as the JSON loader's
    if (h.width < 2 || h.depth < 2 || h.width > max_side || h.depth > max_side)
        fail("a height field needs 2.." + std::to_string(max_side) + " heights along x and z, got " +
             std::to_string(h.width) + " x " + std::to_string(h.depth));
    if (h.heights == nullptr) fail("a height field needs its heights");
    const std::size_t n = static_cast<std::size_t>(h.width) * static_cast<std::size_t>(h.depth);
    scene::HeightFieldDesc d;
    try {
        if (grid) {
            d.grid = make_height_grid(std::vector<float>(h.heights, h.heights + n), h.width, h.depth, h.water_level, h.smooth);
            if (!(d.grid->q_max >= d.grid->water)) fail("the whole height field lies below water_level");
        } else {
            TessellatedMesh t = height_field_mesh(std::vector<double>(h.heights, h.heights + n), h.width, h.depth,
                                                  h.water_level, h.smooth);
            if (t.faces.empty()) fail("the whole height field lies below water_level");
            d.mesh = scene::mesh_of(std::move(t));
        }
    } catch (const std::invalid_argument& e) {
        fail(e.what());
    }
    return add_object(*data_, std::move(d), o);
}

ObjectId Scene::add(const BicubicPatch& p, const ObjectOptions& o) {
    require_open(*data_, "add");
    const std::string path = "objects[" + std::to_string(data_->objects) + "]";
    const auto fail = [&](const std::string& message) -> void {
        throw scene::SceneError(data_->name, scene::SceneErrorKind::invalid, {0, 0, path}, message);
    };
    scene::PatchDesc d;
    for (std::size_t k = 0; k < 16; ++k) d.points[k] = vec(p.points[k]);
    d.direct = p.method == PatchMethod::direct;
    if (d.direct) {
        if (p.subdivisions_u != 0 || p.subdivisions_v != 0 || p.tolerance != 0 || !p.smooth)
            fail("subdivisions, tolerance and smooth = false apply to PatchMethod::tessellated");
        return add_object(*data_, std::move(d), o);
    }
    constexpr int kMaxPatchCells = 1024;  // as the JSON loader
    const PatchPoints& points = d.points;
    std::array<int, 2> grid{p.subdivisions_u, p.subdivisions_v};
    if (p.subdivisions_u != 0 || p.subdivisions_v != 0) {
        for (int n : grid)
            if (n < 1 || n > kMaxPatchCells)
                fail("a subdivision count must be in 1.." + std::to_string(kMaxPatchCells) + ", got " + std::to_string(n));
    } else {
        double tolerance = p.tolerance;
        if (!(tolerance > 0)) {
            Vec3<double> lo = points[0], hi = points[0];
            for (const Vec3<double>& q : points) {
                lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
                hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
            }
            const Vec3<double> diag = hi - lo;
            tolerance = 1e-3 * std::sqrt(dot(diag, diag));
            if (!(tolerance > 0)) fail("the 16 control points are all the same point");
        }
        try {
            grid = bezier_patch_grid(points, tolerance, kMaxPatchCells);
        } catch (const std::invalid_argument& e) {
            fail(e.what());
        }
    }
    TessellatedMesh t = bezier_patch_mesh(points, grid[0], grid[1], p.smooth);
    if (t.faces.empty()) fail("the patch has no area (its control points are collinear or coincide)");
    d.mesh = scene::mesh_of(std::move(t));
    return add_object(*data_, std::move(d), o);
}

ObjectId Scene::add_spheres(const SpheresView& s, const ObjectOptions& o) {
    require_open(*data_, "add_spheres");
    const auto id = static_cast<ObjectId>(data_->objects);
    if (s.centers.count > 0 && s.centers.data == nullptr)
        usage_error(data_->name, "add_spheres: centers.data is null");
    if (s.radii.data != nullptr && s.radii.count < s.centers.count)
        usage_error(data_->name, "add_spheres: " + std::to_string(s.radii.count) + " radii for " +
                                     std::to_string(s.centers.count) + " centers");
    scene::Description& d = data_->description;
    d.objects.reserve(d.objects.size() + s.centers.count);
    const auto* base = reinterpret_cast<const char*>(s.centers.data);
    const auto* radii = reinterpret_cast<const char*>(s.radii.data);
    for (std::size_t i = 0; i < s.centers.count; ++i) {
        const auto* c = reinterpret_cast<const float*>(base + i * s.centers.stride);
        const float r = radii ? *reinterpret_cast<const float*>(radii + i * s.radii.stride) : s.radius;
        ObjectDesc od;
        od.shape = scene::SphereDesc{{double(c[0]), double(c[1]), double(c[2])}, double(r)};
        od.material = static_cast<std::int32_t>(std::min<MaterialId>(o.material, 0x7FFFFFFF));
        od.where.path = "objects[" + std::to_string(id) + "].spheres[" + std::to_string(i) + "]";
        place(od, o.transform);
        d.objects.push_back(std::move(od));
        data_->object_of.push_back(id);
        data_->first_primitive_of.push_back(static_cast<std::uint32_t>(i));
    }
    ++data_->objects;
    return id;
}

ObjectId Scene::add_mesh(const MeshView& m, const ObjectOptions& o, Sharing sharing) {
    require_open(*data_, "add_mesh");
    if ((m.vertices.count > 0 && m.vertices.data == nullptr) || (m.triangle_count > 0 && m.indices == nullptr))
        usage_error(data_->name, "add_mesh: a null vertex or index buffer");
    if (m.normals.data != nullptr && m.normals.count != m.vertices.count)
        usage_error(data_->name, "add_mesh: " + std::to_string(m.normals.count) + " normals for " +
                                     std::to_string(m.vertices.count) + " vertices");
    auto b = std::make_shared<scene::MeshBuffers>();
    b->vertex_count = m.vertices.count;
    b->triangle_count = m.triangle_count;
    if (sharing == Sharing::shared) {
        b->vertices = m.vertices.data, b->vertex_stride = m.vertices.stride;
        b->indices = m.indices, b->index_stride = m.index_stride;
        b->normals = m.normals.data, b->normal_stride = m.normals.stride;
    } else {  // one copy, packed
        const auto copy3 = [](const Float3View& v, std::vector<float>& out) {
            out.resize(3 * v.count);
            const auto* base = reinterpret_cast<const char*>(v.data);
            for (std::size_t i = 0; i < v.count; ++i) {
                const auto* p = reinterpret_cast<const float*>(base + i * v.stride);
                out[3 * i] = p[0], out[3 * i + 1] = p[1], out[3 * i + 2] = p[2];
            }
        };
        copy3(m.vertices, b->own_vertices);
        b->own_indices.resize(3 * m.triangle_count);
        const auto* ibase = reinterpret_cast<const char*>(m.indices);
        for (std::size_t k = 0; k < m.triangle_count; ++k) {
            const auto* p = reinterpret_cast<const std::uint32_t*>(ibase + k * m.index_stride);
            b->own_indices[3 * k] = p[0], b->own_indices[3 * k + 1] = p[1], b->own_indices[3 * k + 2] = p[2];
        }
        b->vertices = b->own_vertices.data(), b->vertex_stride = 3 * sizeof(float);
        b->indices = b->own_indices.data(), b->index_stride = 3 * sizeof(std::uint32_t);
        if (m.normals.data != nullptr) {
            copy3(m.normals, b->own_normals);
            b->normals = b->own_normals.data(), b->normal_stride = 3 * sizeof(float);
        }
    }
    scene::MeshDesc mesh;
    mesh.buffers = std::move(b);
    return add_object(*data_, std::move(mesh), o);
}

// ---- commit ----------------------------------------------------------------------------------

namespace {

// The build in the arena the options ask for: one thread (no worker is started), N threads, or
// the arena the caller is already in (lanecast/tbb.hpp).
template <class F>
void in_arena(int threads, F&& f) {
    if (threads == CommitOptions::kCallerArena) {
        f();
        return;
    }
    const int n = threads == 0 ? oneapi::tbb::this_task_arena::max_concurrency() : threads;
    oneapi::tbb::task_arena arena(std::max(1, n));
    arena.execute(f);
}

}  // namespace

void Scene::commit(const CommitOptions& options) {
    SceneData& d = *data_;
    if (d.committed) return;
    if (!simd_supported())
        usage_error(d.name, std::string("this CPU lacks ") + platform::required_isa() +
                                ", which this build of the library requires");
    if (options.threads < CommitOptions::kCallerArena)
        usage_error(d.name, "commit: threads must be >= 0 (or kCallerArena), got " + std::to_string(options.threads));
    // A scene built without materials gets one: Material{} (the JSON format requires them).
    if (d.description.materials.empty()) add_material(Material{});
    scene::validate(d.description);
    CompiledScene compiled;
    try {
        compiled = scene::compile(d.description);
    } catch (const std::bad_alloc&) {
        throw OutOfMemory("out of memory while compiling " + d.name);
    }
    const auto t0 = std::chrono::steady_clock::now();
    try {
        in_arena(options.threads, [&] { build_bvh_into(compiled); });
    } catch (const std::bad_alloc&) {
        std::size_t primitives = 0;
        for_each_kind(compiled.tables, [&](auto, const auto& table) { primitives += table.count; });
        throw OutOfMemory("out of memory while building the BVH (" + std::to_string(primitives) + " primitives)");
    }
    d.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    d.compiled = std::move(compiled);
    d.disabled_effects = d.description.render.disable_effects;
    map_rows_to_objects(d);
    d.description = scene::Description{};  // compiled; the caller's shared buffers are no longer read
    d.description.name = d.name;
    d.committed = true;
}

SceneInfo Scene::info() const {
    const SceneData& d = *data_;
    if (!d.committed) usage_error(d.name, "info() needs a committed scene");
    const CompiledScene& s = d.compiled;
    SceneInfo info;
    info.width = s.width, info.height = s.height;
    for_each_kind(s.tables, [&](auto kind, const auto& table) {
        using Kind = decltype(kind);
        info.primitives.push_back({Kind::name, table.count, Kind::bounded});
    });
    std::map<LightType, int> lights;
    for (const Light& l : s.lights.lights) {
        ++lights[l.type];
        info.shadowing_lights += l.casts_shadows ? 1 : 0;
    }
    for (const auto& [kind, n] : lights) info.lights.emplace_back(light_type_name(kind), n);
    for (const Light& l : s.lights.lights)
        info.light_table.push_back({light_type_name(l.type), {l.position.x, l.position.y, l.position.z},
                                    {l.direction.x, l.direction.y, l.direction.z}, l.casts_shadows});
    info.materials = s.material_names.size();
    info.objects = d.objects;
    info.object_primitives.assign(d.objects, 0);
    for (std::size_t k = 0; k < PrimitiveKinds::size; ++k)
        for (std::size_t r = 0; r < d.row_object[k].size(); ++r) {
            const ObjectId id = d.row_object[k][r];
            if (id < d.objects) info.object_primitives[id] = std::max(info.object_primitives[id], d.row_primitive[k][r] + 1);
        }
    info.effects = s.effects.names();
    info.bounded = !s.bounds.empty();
    if (info.bounded) {
        info.bounds_min = {s.bounds.lo.x, s.bounds.lo.y, s.bounds.lo.z};
        info.bounds_max = {s.bounds.hi.x, s.bounds.hi.y, s.bounds.hi.z};
    }
    const AccelStats a = accel_stats(s);
    info.bvh = a.present;
    info.bvh_nodes = a.nodes, info.bvh_leaves = a.leaves, info.bvh_primitives = a.primitives;
    info.bvh_bytes = a.memory_bytes;
    info.build_seconds = a.present ? a.build_seconds : 0.0;
    return info;
}

Scene scene_from_description(scene::Description description) {
    Scene s(description.name);
    SceneData& d = s.data();
    const std::size_t n = description.objects.size();
    d.description = std::move(description);
    d.object_of.resize(n);
    for (std::size_t i = 0; i < n; ++i) d.object_of[i] = static_cast<ObjectId>(i);
    d.first_primitive_of.assign(n, 0);
    d.objects = n;
    return s;
}

}  // namespace lanecast
