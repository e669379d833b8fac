// SPDX-License-Identifier: Apache-2.0
// tests/test_api_scene.cpp — lanecast::Scene built in code against the same scene in JSON.
//
// One scene with every light kind and every object kind the format has, written twice: as JSON
// text (load_json) and through the public builder. Both must render bit-identical images, with
// the same compiled primitive counts; and the builder's own rules (ids, usage errors, the
// default material, commit's thread options) hold.
#include "lanecast/scene.hpp"
#include "lanecast/scene_json.hpp"
#include "lanecast/tbb.hpp"
#include "src/accel/bvh.hpp"
#include "src/api/scene_data.hpp"
#include "tests/render_fixture.hpp"

#include <doctest/doctest.h>

#include <dirent.h>

#include <string>
#include <vector>

namespace {

using namespace lanecast;

const char* const kJson = R"({
  "lanecast": 1,
  "image": {"width": 48, "height": 36},
  "camera": {"eye": [0, 2, -9], "target": [0, 0.5, 0], "up": [0, 1, 0], "fov": 50},
  "background": [0.1, 0.1, 0.2],
  "ambient": [0.2, 0.2, 0.2],
  "materials": {
    "red": {"color": [0.9, 0.2, 0.2], "ks": 0.4, "shininess": 20},
    "mirror": {"color": [0.8, 0.8, 0.8], "reflectivity": 0.5},
    "glass": {"color": [1, 1, 1], "transparency": 0.7, "ior": 1.5, "kd": 0.1}
  },
  "lights": [
    {"type": "point", "position": [3, 6, -4], "intensity": 0.6, "attenuation": [1, 0.01, 0]},
    {"type": "directional", "direction": [-1, -2, 1], "intensity": 0.3, "color": [1, 0.9, 0.8]},
    {"type": "spot", "position": [-3, 5, -3], "direction": [1, -1.5, 1], "cone_angle": 40, "falloff": 2, "soft_edge": 5},
    {"type": "headlight", "intensity": 0.2, "cone_angle": 60},
    {"type": "rect", "position": [0, 6, 0], "u": [1, 0, 0], "v": [0, 0, 1], "samples": 4, "intensity": 0.3},
    {"type": "disc", "position": [2, 5, 2], "normal": [0, -1, 0], "radius": 0.5, "samples": 3, "intensity": 0.2, "shadows": false}
  ],
  "objects": [
    {"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "mirror"},
    {"type": "sphere", "center": [-2, 0, 0], "radius": 0.75, "material": "red"},
    {"type": "sphere", "center": [0, 0, 0], "radius": 0.5, "material": "glass", "transform": [{"scale": [1, 2, 1]}]},
    {"type": "triangle", "vertices": [[1, -1, 1], [2, -1, 1], [1.5, 0, 1]], "material": "red"},
    {"type": "triangles", "vertices": [[-3, -1, 2], [-2, -1, 2], [-2.5, 0.5, 2], [-3, 0.5, 2.5]],
     "faces": [[0, 1, 2], [0, 2, 3]], "material": "red"},
    {"type": "quadric", "shape": "cylinder", "radii": [0.3, 1, 0.3], "clip": {"min": [-1, -1, -1], "max": [1, 0.5, 1]},
     "material": "red", "transform": [{"translate": [2.5, 0, -1]}]},
    {"type": "torus", "major": 0.6, "minor": 0.15, "material": "red", "transform": [{"rotate": [30, 0, 0]}, {"translate": [0, 1.5, 0]}]},
    {"type": "polygon", "vertices": [[-1, -0.9, -2], [0, -0.9, -2.5], [1, -0.9, -2]], "material": "red"},
    {"type": "prism", "profile": [[0, 0], [0.4, 0], [0.2, 0.4]], "height": [0, 0.5], "material": "red",
     "transform": [{"translate": [-1, -1, -1]}]},
    {"type": "lathe", "spline": "quadratic", "profile": [[0.2, 0], [0.3, 0.4], [0.1, 0.8]], "material": "red",
     "transform": [{"translate": [1, -1, -2]}]},
    {"type": "box", "min": [-0.3, -0.3, -0.3], "max": [0.3, 0.3, 0.3], "material": "mirror",
     "transform": [{"rotate": {"axis": [1, 1, 0], "angle": 25}}, {"translate": [3, 1, 1]}]},
    {"type": "blob", "threshold": 0.5, "components": [{"center": [0, 0, 0], "radius": 0.5, "strength": 1},
                                                      {"center": [0.4, 0, 0], "radius": 0.4, "strength": 1}],
     "material": "red", "transform": [{"translate": [-3, 1.5, 0]}]},
    {"type": "blob", "field": "exponential", "threshold": 0.4,
     "components": [{"from": [0, 0, 0], "to": [0.6, 0.3, 0], "radius": 0.3}, {"center": [0, 0.4, 0], "radius": 0.3, "strength": 0.8}],
     "material": "red", "transform": [{"translate": [-2.5, -1, 0.5]}]},
    {"type": "csg", "operation": "difference", "children": [
        {"type": "sphere", "center": [0, 0, 0], "radius": 0.5},
        {"type": "box", "min": [0, 0, -1], "max": [1, 1, 1]},
        {"type": "csg", "operation": "union", "children": [{"type": "torus", "major": 0.4, "minor": 0.1}],
         "transform": [{"rotate": [90, 0, 0]}]}],
     "material": "red", "transform": [{"translate": [0, 2.5, 1]}]},
    {"type": "height_field", "heights": [[0, 0.5, 0], [0.25, 1, 0.25], [0, 0.5, 0.1]], "smooth": true,
     "material": "red", "transform": [{"scale": [2, 0.5, 2]}, {"translate": [-1, -1, 3]}]},
    {"type": "bicubic_patch", "points": [[0,0,0],[1,0,0],[2,0,0],[3,0,0],[0,1,1],[1,1,1],[2,1,1],[3,1,1],
                                          [0,2,1],[1,2,1],[2,2,1],[3,2,1],[0,3,0],[1,3,0],[2,3,0],[3,3,0]],
     "subdivisions": [4, 3], "material": "red", "transform": [{"scale": 0.4}, {"translate": [1, 0, 3]}]},
    {"type": "disc", "center": [2, -0.5, -2], "normal": [0, 1, -1], "radius": 0.6, "hole_radius": 0.2, "material": "red"},
    {"type": "poly", "degree": 2, "coefficients": [1, 0, 0, 0, 1, 0, 0, 1, 0, -1], "clip": {"min": [-1, -1, -1], "max": [1, 1, 0.5]},
     "material": "red", "transform": [{"scale": 0.3}, {"translate": [-2, 2, -1]}]},
    {"type": "bicubic_patch", "points": [[0,0,0],[1,0,0],[2,0,0],[3,0,0],[0,1,1],[1,1,1],[2,1,1],[3,1,1],
                                          [0,2,1],[1,2,1],[2,2,1],[3,2,1],[0,3,0],[1,3,0],[2,3,0],[3,3,0]],
     "material": "red", "transform": [{"scale": 0.4}, {"rotate": [0, 30, 0]}, {"translate": [-1, -0.5, 3]}]},
    {"type": "cylinder", "base": [3, -1, -1], "cap": [3.5, 0, -1.5], "radius": 0.3, "material": "red"},
    {"type": "cone", "base": [-3, -1, -1], "base_radius": 0.5, "cap": [-3, 0, -1], "cap_radius": 0.1, "open": true,
     "material": "red", "transform": [{"scale": [1, 1.5, 1]}]},
    {"type": "csg", "operation": "difference", "children": [
        {"type": "box", "min": [-0.4, -0.4, -0.4], "max": [0.4, 0.4, 0.4]},
        {"type": "cylinder", "base": [0, -1, 0], "cap": [0, 1, 0], "radius": 0.2, "material": "mirror"},
        {"type": "cone", "base": [-1, 0, 0], "base_radius": 0.3, "cap": [1, 0, 0], "cap_radius": 0}],
     "material": "red", "transform": [{"translate": [1.5, 2, -1]}]},
    {"type": "sphere_sweep", "spline": "cubic", "material": "red", "transform": [{"rotate": [0, 20, 0]}],
     "spheres": [[-1, -0.8, -3, 0.05], [-0.5, -0.6, -3, 0.1], [0, -0.5, -3.2, 0.12], [0.5, -0.6, -3, 0.1], [1, -0.8, -3, 0.05]]}
  ],
  "render": {"max_depth": 3, "samples_per_pixel": 2, "shadow_offset": 2e-5}
})";

// The scene of kJson, built through the public API.
Scene build_in_code() {
    Scene s("built.json");
    RenderSettings r;
    r.width = 48, r.height = 36;
    r.background = {0.1, 0.1, 0.2};
    r.ambient = {0.2, 0.2, 0.2};
    r.max_depth = 3;
    r.samples_per_pixel = 2;
    r.shadow_offset = 2e-5;
    s.set_render_settings(r);
    s.set_camera({{0, 2, -9}, {0, 0.5, 0}, {0, 1, 0}, 50});
    Material red;
    red.name = "red", red.color = {0.9, 0.2, 0.2}, red.ks = 0.4, red.shininess = 20;
    Material mirror;
    mirror.name = "mirror", mirror.color = {0.8, 0.8, 0.8}, mirror.reflectivity = 0.5;
    Material glass;
    glass.name = "glass", glass.transparency = 0.7, glass.ior = 1.5, glass.kd = 0.1;
    const MaterialId m_red = s.add_material(red), m_mirror = s.add_material(mirror), m_glass = s.add_material(glass);

    PointLight point;
    point.position = {3, 6, -4}, point.intensity = 0.6, point.attenuation = {1, 0.01, 0};
    s.add_light(point);
    DirectionalLight dir;
    dir.direction = {-1, -2, 1}, dir.intensity = 0.3, dir.color = {1, 0.9, 0.8};
    s.add_light(dir);
    SpotLight spot;
    spot.position = {-3, 5, -3}, spot.direction = {1, -1.5, 1}, spot.cone = {40, 2, 5};
    s.add_light(spot);
    Headlight head;
    head.intensity = 0.2, head.cone.cone_angle_degrees = 60;
    s.add_light(head);
    RectLight rect;
    rect.position = {0, 6, 0}, rect.edge_u = {1, 0, 0}, rect.edge_v = {0, 0, 1}, rect.samples = 4, rect.intensity = 0.3;
    s.add_light(rect);
    DiscLight disc;
    disc.position = {2, 5, 2}, disc.normal = {0, -1, 0}, disc.radius = 0.5, disc.samples = 3, disc.intensity = 0.2;
    disc.shadows = false;
    s.add_light(disc);

    const auto with = [](MaterialId m, std::optional<Transform> t = {}) { return ObjectOptions{m, t}; };
    CHECK(s.add(Plane{{0, -1, 0}, {0, 1, 0}}, with(m_mirror)) == 0);
    CHECK(s.add(Sphere{{-2, 0, 0}, 0.75}, with(m_red)) == 1);
    s.add(Sphere{{0, 0, 0}, 0.5}, with(m_glass, Transform::scale({1, 2, 1})));
    s.add(Triangle{{1, -1, 1}, {2, -1, 1}, {1.5, 0, 1}}, with(m_red));
    const float vertices[] = {-3, -1, 2, -2, -1, 2, -2.5f, 0.5f, 2, -3, 0.5f, 2.5f};
    const std::uint32_t indices[] = {0, 1, 2, 0, 2, 3};
    MeshView mesh;
    mesh.vertices = {vertices, 4};
    mesh.indices = indices;
    mesh.triangle_count = 2;
    s.add_mesh(mesh, with(m_red));
    Quadric cyl;
    cyl.shape = QuadricType::cylinder, cyl.radii = {0.3, 1, 0.3};
    cyl.clipped = true, cyl.clip_min = {-1, -1, -1}, cyl.clip_max = {1, 0.5, 1};
    s.add(cyl, with(m_red, Transform::translate({2.5, 0, -1})));
    s.add(Torus{0.6, 0.15}, with(m_red, Transform::rotate_x(30).then(Transform::translate({0, 1.5, 0}))));
    s.add(Polygon{{{{-1, -0.9, -2}, {0, -0.9, -2.5}, {1, -0.9, -2}}}}, with(m_red));
    s.add(Prism{{{{0, 0}, {0.4, 0}, {0.2, 0.4}}}, 0, 0.5}, with(m_red, Transform::translate({-1, -1, -1})));
    s.add(Lathe{{{0.2, 0}, {0.3, 0.4}, {0.1, 0.8}}, LatheSpline::quadratic}, with(m_red, Transform::translate({1, -1, -2})));
    s.add(Box{{-0.3, -0.3, -0.3}, {0.3, 0.3, 0.3}},
          with(m_mirror, Transform::rotate({1, 1, 0}, 25).then(Transform::translate({3, 1, 1}))));
    Blob blob;
    blob.threshold = 0.5;
    blob.components = {{{0, 0, 0}, 0.5, 1}, {{0.4, 0, 0}, 0.4, 1}};
    s.add(blob, with(m_red, Transform::translate({-3, 1.5, 0})));
    Blob blinn;
    blinn.field = BlobField::exponential;
    blinn.threshold = 0.4;
    Blob::Component bar{{0, 0, 0}, 0.3, 1};
    bar.cylinder = true, bar.end = {0.6, 0.3, 0};
    blinn.components = {bar, {{0, 0.4, 0}, 0.3, 0.8}};
    s.add(blinn, with(m_red, Transform::translate({-2.5, -1, 0.5})));
    Csg inner{CsgOp::union_, {CsgChild::of(Torus{0.4, 0.1})}};
    // A difference written as an intersection with inverse children.
    Csg csg{CsgOp::intersection,
            {CsgChild::of(Sphere{{0, 0, 0}, 0.5}), CsgChild::of(Box{{0, 0, -1}, {1, 1, 1}}),
             CsgChild::of(inner, Transform::rotate_x(90))}};
    csg.children[1].inverse = csg.children[2].inverse = true;
    s.add(csg, with(m_red, Transform::translate({0, 2.5, 1})));
    const float heights[] = {0, 0.5f, 0, 0.25f, 1, 0.25f, 0, 0.5f, 0.1f};
    HeightField hf;
    hf.heights = heights, hf.width = 3, hf.depth = 3, hf.smooth = true;
    s.add(hf, with(m_red, Transform::scale({2, 0.5, 2}).then(Transform::translate({-1, -1, 3}))));
    BicubicPatch patch;
    const double pts[16][3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {0, 1, 1}, {1, 1, 1}, {2, 1, 1}, {3, 1, 1},
                               {0, 2, 1}, {1, 2, 1}, {2, 2, 1}, {3, 2, 1}, {0, 3, 0}, {1, 3, 0}, {2, 3, 0}, {3, 3, 0}};
    for (int k = 0; k < 16; ++k) patch.points[k] = {pts[k][0], pts[k][1], pts[k][2]};
    patch.method = PatchMethod::tessellated;
    patch.subdivisions_u = 4, patch.subdivisions_v = 3;
    CHECK(s.add(patch, with(m_red, Transform::scale(0.4).then(Transform::translate({1, 0, 3})))) == 15);
    CHECK(s.add(Disc{{2, -0.5, -2}, {0, 1, -1}, 0.6, 0.2}, with(m_red)) == 16);
    CHECK(s.add(Poly{2, {1, 0, 0, 0, 1, 0, 0, 1, 0, -1}, {-1, -1, -1}, {1, 1, 0.5}},
                with(m_red, Transform::scale(0.3).then(Transform::translate({-2, 2, -1})))) == 17);
    BicubicPatch direct;  // intersected directly: PatchMethod::direct is the default
    for (int k = 0; k < 16; ++k) direct.points[k] = patch.points[k];
    CHECK(s.add(direct, with(m_red, Transform::scale(0.4)
                                        .then(Transform::rotate_y(30))
                                        .then(Transform::translate({-1, -0.5, 3})))) == 18);
    CHECK(s.add(Cylinder{{3, -1, -1}, {3.5, 0, -1.5}, 0.3}, with(m_red)) == 19);
    CHECK(s.add(CappedCone{{-3, -1, -1}, 0.5, {-3, 0, -1}, 0.1, true}, with(m_red, Transform::scale({1, 1.5, 1}))) == 20);
    Csg drilled{CsgOp::difference,
                {CsgChild::of(Box{{-0.4, -0.4, -0.4}, {0.4, 0.4, 0.4}}), CsgChild::of(Cylinder{{0, -1, 0}, {0, 1, 0}, 0.2}),
                 CsgChild::of(CappedCone{{-1, 0, 0}, 0.3, {1, 0, 0}, 0})}};
    drilled.children[1].material = m_mirror;
    CHECK(s.add(drilled, with(m_red, Transform::translate({1.5, 2, -1}))) == 21);
    SphereSweep sweep;
    sweep.spline = SphereSweepSpline::cubic;
    sweep.spheres = {{{-1, -0.8, -3}, 0.05}, {{-0.5, -0.6, -3}, 0.1}, {{0, -0.5, -3.2}, 0.12}, {{0.5, -0.6, -3}, 0.1}, {{1, -0.8, -3}, 0.05}};
    CHECK(s.add(sweep, with(m_red, Transform::rotate_y(20))) == 22);
    return s;
}

int task_count() {
    int n = 0;
    if (DIR* d = ::opendir("/proc/self/task")) {
        while (const dirent* e = ::readdir(d)) n += e->d_name[0] != '.';
        ::closedir(d);
    }
    return n;
}

}  // namespace

TEST_CASE("a scene built in code renders bit-identical to the same scene loaded from JSON") {
    Scene from_json = load_json(kJson, "scene.json");
    Scene in_code = build_in_code();
    from_json.commit();
    in_code.commit();
    const CompiledScene& a = from_json.data().compiled;
    const CompiledScene& b = in_code.data().compiled;
    for_each_kind(a.tables, [&](auto kind, const auto& table) {
        using Kind = decltype(kind);
        const std::string kind_name = Kind::name;
        INFO(kind_name);
        CHECK(table.count == table_of<Kind>(b.tables).count);
    });
    CHECK(a.effects.names() == b.effects.names());
    CHECK(from_json.object_count() == 23);
    CHECK(in_code.object_count() == 23);
    CHECK(table_of<PatchKind>(b.tables).count > 0);
    CHECK(table_of<CylinderKind>(b.tables).count == 1);
    CHECK(table_of<ConeKind>(b.tables).count == 1);
    const Framebuffer fa = testing::render_frame(a, Backend::simd, 1);
    const Framebuffer fb = testing::render_frame(b, Backend::simd, 1);
    CHECK(testing::same_image_bits(fa, fb));
    std::size_t hits = 0;
    for (std::uint8_t h : fa.hit) hits += h;
    CHECK(hits > fa.pixel_count() / 2);  // the scene is in view
}

TEST_CASE("Scene: ids, the default material, usage errors and validation at commit") {
    Scene s("ids");
    SpheresView spheres;
    const float centers[] = {0, 0, 0, 2, 0, 0, 4, 0, 0};
    spheres.centers = {centers, 3};
    spheres.radius = 0.5f;
    CHECK(s.add_spheres(spheres) == 0);
    CHECK(s.add(Torus{1, 0.2}) == 1);
    CHECK(s.object_count() == 2);
    s.commit();
    CHECK(s.committed());
    const SceneInfo info = s.info();
    CHECK(info.materials == 1);  // Material{} added by commit
    CHECK(info.objects == 2);
    const SceneData& d = s.data();
    CHECK(d.row_object[kind_id<SphereKind>] == std::vector<ObjectId>{0, 0, 0});
    CHECK(d.row_primitive[kind_id<SphereKind>] == std::vector<std::uint32_t>{0, 1, 2});
    CHECK(d.row_object[kind_id<TorusKind>] == std::vector<ObjectId>{1});
    CHECK_THROWS_AS(s.add(Sphere{}), Error);
    try {
        s.add(Sphere{});
    } catch (const Error& e) {
        CHECK(e.kind() == Error::Kind::usage);
    }

    Scene bad("bad");
    bad.add_material(Material{});
    bad.add(Sphere{}, {7, {}});  // no material 7
    try {
        bad.commit();
        FAIL("commit accepted an unknown material");
    } catch (const Error& e) {
        CHECK(e.kind() == Error::Kind::invalid);
        CHECK(e.line() == 0);
        CHECK(e.path() == "objects[0].material");
        CHECK(std::string(e.what()).rfind("bad: error: ", 0) == 0);
    }
    CHECK_FALSE(bad.committed());
}

TEST_CASE("commit builds on the caller's thread unless asked for threads") {
    // A scene big enough for the BVH build's parallel paths (over 2^15 primitives).
    std::vector<float> centers;
    for (int i = 0; i < 40000; ++i) {
        centers.push_back(float(i % 200));
        centers.push_back(float(i / 200));
        centers.push_back(0);
    }
    Scene serial("serial");
    serial.add_spheres({{centers.data(), centers.size() / 3}, {}, 0.4f});
    const int before = task_count();
    serial.commit();
    CHECK(task_count() == before);  // no thread started by a default commit

    Scene parallel("parallel");
    parallel.add_spheres({{centers.data(), centers.size() / 3}, {}, 0.4f});
    oneapi::tbb::task_arena arena(2);
    lanecast::commit(parallel, arena);
    CHECK(parallel.committed());
    const auto& bs = serial.data().compiled.bvh->stats;
    const auto& bp = parallel.data().compiled.bvh->stats;
    CHECK(bs.nodes == bp.nodes);  // the same tree at any thread count
    CHECK(bs.leaves == bp.leaves);
}
