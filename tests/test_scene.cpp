// SPDX-License-Identifier: Apache-2.0
// tests/test_scene.cpp — the scene format v1: parsing, validation messages, compile to SoA.
//
// Good scenes parse to the values written and compile to the expected tables, lights, bounds
// and effects. The bad-scene corpus (tests/bad_scenes/*.json with expected.txt) checks every
// error class: each file must throw SceneError whose one-line message contains the expected
// "LINE:COLUMN: error: MESSAGE (at PATH)", and every file in the directory must be listed, so
// the corpus cannot silently shrink. The examples in docs/scene-format.md and scenes/examples/
// must load and compile, so the documentation cannot drift from the parser.
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "src/scene/validate.hpp"
#include "src/scene/suggest.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace lanecast;
using namespace lanecast::scene;

namespace {

const std::string kSourceDir = LANECAST_SOURCE_DIR;

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The message parse_scene throws for `text`, or "" when it does not throw.
std::string error_of(const std::string& text) {
    try {
        parse_scene(text, "t.json");
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

constexpr const char* kFullScene = R"(// every element of the format
{
  "lanecast": 1,
  "image": {"width": 320, "height": 200},
  "camera": {"eye": [0, 2, -6], "target": [0, 0.5, 0], "up": [0, 1, 0], "fov": 50},
  "background": [0.1, 0.2, 0.3],
  "ambient": [0.05, 0.05, 0.05],
  "materials": {
    "red": {"color": [0.9, 0.1, 0.1], "ka": 0.2, "kd": 0.7, "ks": 0.5, "shininess": 40},
    "floor": {"color": [0.5, 0.5, 0.5], "specular_color": [0.5, 0.25, 1], "ks": 0},
    "unused": {"color": [1, 1, 1], "ks": 1}
  },
  "lights": [
    {"type": "point", "position": [5, 8, -5], "color": [1, 0.5, 0.25], "intensity": 2},
    {"type": "directional", "direction": [0, -3, 4], "shadows": false},
    {"type": "spot", "position": [0, 6, 0], "target": [0, 0, 0], "cone_angle": 60, "falloff": 3},
    {"type": "headlight", "cone_angle": 30}
  ],
  "objects": [
    {"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "red"},
    {"type": "plane", "point": [0, -1, 0], "normal": [0, 2, 0], "material": "floor"},
    {"type": "triangle", "vertices": [[-3, 0, 2], [-1, 0, 2], [-2, 2, 2]], "material": "floor"},
    {"type": "triangles", "vertices": [[1, 0, 2], [3, 0, 2], [3, 2, 2], [1, 2, 2]],
     "faces": [[0, 1, 2], [0, 2, 3]], "material": "red"},
    {"type": "sphere", "center": [2, 0.5, -1], "radius": 0.5, "material": "floor"}
  ],
  "render": {"shadow_offset": 2e-4}
}
)";

// One camera and one light around a list of objects, for the effect tests.
std::string scene_with(const std::string& materials, const std::string& lights, const std::string& objects,
                       const std::string& ambient = "[0.1, 0.1, 0.1]") {
    return R"({"lanecast": 1, "camera": {"eye": [0, 0, -5], "target": [0, 0, 0]}, "ambient": )" + ambient +
           R"(, "materials": )" + materials + R"(, "lights": )" + lights + R"(, "objects": )" + objects + "}";
}

}  // namespace

TEST_CASE("parse_scene: keeps every value written, in file order, with source locations") {
    const Description d = parse_scene(kFullScene, "full.json");
    CHECK(d.name == "full.json");
    CHECK(d.image.width == 320);
    CHECK(d.image.height == 200);
    CHECK(d.camera.eye.y == 2.0);
    CHECK(d.camera.target.y == 0.5);
    CHECK(d.camera.fov_y_degrees == 50.0);
    CHECK(d.background.z == doctest::Approx(0.3));
    REQUIRE(d.materials.size() == 3);
    // File order, not JsonCpp's alphabetical order.
    CHECK(d.materials[0].name == "red");
    CHECK(d.materials[1].name == "floor");
    CHECK(d.materials[2].name == "unused");
    CHECK(d.materials[0].ka == 0.2);
    CHECK(d.materials[1].specular_color.z == 1.0);
    CHECK(d.materials[1].kd == 0.9);  // default
    CHECK(d.materials[0].where.line == 9);
    CHECK(d.materials[0].where.path == "materials.red");
    REQUIRE(d.lights.size() == 4);
    CHECK(d.lights[1].type == LightType::directional);
    CHECK_FALSE(d.lights[1].shadows);
    CHECK(d.lights[0].shadows);
    CHECK(d.lights[2].direction.y == -6.0);  // target - position
    CHECK(d.lights[3].cone_angle_degrees == 30.0);
    CHECK(d.lights[3].where.path == "lights[3]");
    REQUIRE(d.objects.size() == 5);
    CHECK(d.objects[0].material == 0);
    CHECK(d.objects[1].material == 1);
    CHECK(d.objects[3].material_name == "red");
    CHECK(d.objects[3].where.line == 23);
    CHECK(d.objects[3].where.column == 5);
    CHECK(d.objects[3].where.path == "objects[3]");
    const auto* mesh = std::get_if<MeshDesc>(&d.objects[3].shape);
    REQUIRE(mesh != nullptr);
    CHECK(mesh->vertices.size() == 4);
    CHECK(mesh->faces[1] == std::array<std::int32_t, 3>{0, 2, 3});
    CHECK(d.render.shadow_offset == 2e-4);
}

TEST_CASE("parse_scene: documented defaults for everything optional") {
    const Description d = parse_scene(R"({"lanecast": 1, "camera": {"eye": [0, 0, -5], "target": [0, 0, 0]},
        "materials": {"m": {"color": [1, 1, 1]}}, "lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0]}]})",
                                      "d.json");
    CHECK(d.image.width == 640);
    CHECK(d.image.height == 480);
    CHECK(d.camera.up.y == 1.0);
    CHECK(d.camera.fov_y_degrees == 45.0);
    CHECK(d.background.x == 0.0);
    CHECK(d.ambient.x == 0.0);
    CHECK(d.materials[0].ka == 0.1);
    CHECK(d.materials[0].kd == 0.9);
    CHECK(d.materials[0].ks == 0.0);
    CHECK(d.materials[0].shininess == 32.0);
    CHECK(d.materials[0].specular_color.y == 1.0);
    CHECK(d.lights[0].color.x == 1.0);
    CHECK(d.lights[0].intensity == 1.0);
    CHECK(d.lights[0].shadows);
    CHECK(d.lights[0].cone_angle_degrees == 90.0);
    CHECK(d.lights[0].falloff == 0.0);
    CHECK(d.objects.empty());
    CHECK(d.render.shadow_offset == 1e-5);
}

TEST_CASE("compile: each kind's table holds its primitives with material indices") {
    const CompiledScene s = compile(parse_scene(kFullScene, "full.json"));
    CHECK(s.name == "full.json");
    CHECK(s.width == 320);
    CHECK(s.height == 200);
    CHECK(s.camera.fov_y_degrees == 50.0);
    CHECK(s.background.y == 0.2f);
    CHECK(s.shadow_offset == 2e-4f);

    const SphereSoA& spheres = table_of<SphereKind>(s.tables);
    REQUIRE(spheres.count == 2);
    CHECK(spheres.center_x.size() == padded_size(2));
    CHECK(spheres.center_y[0] == 1.0f);
    CHECK(spheres.radius[0] == 1.0f);
    CHECK(spheres.material[0] == 0);
    CHECK(spheres.center_x[1] == 2.0f);
    CHECK(spheres.radius[1] == 0.5f);
    CHECK(spheres.material[1] == 1);

    const PlaneSoA& planes = table_of<PlaneKind>(s.tables);
    REQUIRE(planes.count == 1);
    CHECK(planes.normal_x[0] == 0.0f);
    CHECK(planes.normal_y[0] == 1.0f);  // [0, 2, 0] normalised
    CHECK(planes.offset[0] == -1.0f);   // n . point
    CHECK(planes.material[0] == 1);

    // The single triangle first, then the mesh's faces in order.
    const TriangleSoA& tris = table_of<TriangleKind>(s.tables);
    REQUIRE(tris.count == 3);
    CHECK(tris.v0_x[0] == -3.0f);
    CHECK(tris.v2_y[0] == 2.0f);
    CHECK(tris.material[0] == 1);
    CHECK(tris.v0_x[1] == 1.0f);
    CHECK(tris.v1_x[1] == 3.0f);
    CHECK(tris.v2_y[1] == 2.0f);
    CHECK(tris.v2_x[2] == 1.0f);  // face [0, 2, 3]: v2 = vertex 3 = (1, 2, 2)
    CHECK(tris.v2_y[2] == 2.0f);
    CHECK(tris.material[2] == 0);

    REQUIRE(s.materials.count == 3);
    CHECK(s.material_names == std::vector<std::string>{"red", "floor", "unused"});
    CHECK(s.materials.color_r[0] == 0.9f);
    CHECK(s.materials.ka[0] == 0.2f);
    CHECK(s.materials.ks[0] == 0.5f);
    CHECK(s.materials.shininess[0] == 40.0f);
    CHECK(s.materials.specular_b[1] == 1.0f);
    CHECK(s.materials.specular_g[1] == 0.25f);
    CHECK(s.materials.specular_r[0] == 1.0f);  // default white
}

TEST_CASE("compile: lights carry colour times intensity, unit directions and cone cosines") {
    const CompiledScene s = compile(parse_scene(kFullScene, "full.json"));
    const std::vector<Light>& l = s.lights.lights;
    REQUIRE(l.size() == 4);
    CHECK(s.lights.ambient.x == 0.05f);

    CHECK(l[0].type == LightType::point);
    CHECK(l[0].position.y == 8.0f);
    CHECK(l[0].color.x == 2.0f);
    CHECK(l[0].color.y == 1.0f);
    CHECK(l[0].color.z == 0.5f);
    CHECK(l[0].cos_cone == -1.0f);
    CHECK(l[0].casts_shadows);

    CHECK(l[1].type == LightType::directional);
    CHECK(l[1].direction.y == doctest::Approx(-0.6));
    CHECK(l[1].direction.z == doctest::Approx(0.8));
    CHECK_FALSE(l[1].casts_shadows);

    CHECK(l[2].type == LightType::spot);
    CHECK(l[2].direction.y == -1.0f);  // target - position, normalised
    CHECK(l[2].cos_cone == doctest::Approx(0.5));
    CHECK(l[2].falloff == 3.0f);

    // Headlight: a spot at the eye along the view direction.
    CHECK(l[3].type == LightType::headlight);
    CHECK(l[3].position.y == 2.0f);
    CHECK(l[3].position.z == -6.0f);
    const double len = std::sqrt(1.5 * 1.5 + 6.0 * 6.0);
    CHECK(l[3].direction.y == doctest::Approx(-1.5 / len));
    CHECK(l[3].direction.z == doctest::Approx(6.0 / len));
    CHECK(l[3].cos_cone == doctest::Approx(std::cos(30.0 * 3.14159265358979323846 / 180.0)));
}

TEST_CASE("compile: bounds cover the bounded primitives and not the planes") {
    const CompiledScene s = compile(parse_scene(kFullScene, "full.json"));
    CHECK(s.bounds.lo.x == -3.0f);  // the triangle
    CHECK(s.bounds.lo.y == 0.0f);   // sphere 0 reaches y = 0; the plane at y = -1 is not included
    CHECK(s.bounds.lo.z == -1.5f);  // sphere 1
    CHECK(s.bounds.hi.x == 3.0f);
    CHECK(s.bounds.hi.y == 2.0f);
    CHECK(s.bounds.hi.z == 2.0f);

    const CompiledScene only_plane = compile(parse_scene(
        scene_with(R"({"m": {"color": [1, 1, 1]}})", "[]",
                   R"([{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "m"}])"),
        "p.json"));
    CHECK(only_plane.bounds.empty());
}

TEST_CASE("compile: the effect set is what the scene uses") {
    const std::string sphere_m = R"([{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}])";
    const std::string point = R"([{"type": "point", "position": [0, 5, -5]}])";
    const auto effects = [](const std::string& text) { return compile(parse_scene(text, "e.json")).effects.names(); };
    using Names = std::vector<std::string>;

    CHECK(effects(kFullScene) == Names{"shadows", "spot_cones", "specular", "diffuse", "ambient"});
    // Default material (kd > 0, ks = 0) and one point light.
    CHECK(effects(scene_with(R"({"m": {"color": [1, 1, 1]}})", point, sphere_m)) ==
          Names{"shadows", "diffuse", "ambient"});
    // No light: nothing but ambient is computed.
    CHECK(effects(scene_with(R"({"m": {"color": [1, 1, 1], "ks": 1}})", "[]", sphere_m)) == Names{"ambient"});
    // No ambient light, or ka = 0: no ambient term.
    CHECK(effects(scene_with(R"({"m": {"color": [1, 1, 1]}})", point, sphere_m, "[0, 0, 0]")) ==
          Names{"shadows", "diffuse"});
    CHECK(effects(scene_with(R"({"m": {"color": [1, 1, 1], "ka": 0}})", point, sphere_m)) ==
          Names{"shadows", "diffuse"});
    // Lights without shadows: no shadow rays.
    CHECK(effects(scene_with(R"({"m": {"color": [1, 1, 1]}})", R"([{"type": "point", "position": [0, 5, 0], "shadows": false}])",
                             sphere_m)) == Names{"diffuse", "ambient"});
    // No geometry: nothing to cast a shadow, nothing to shade.
    CHECK(effects(scene_with(R"({"m": {"color": [1, 1, 1], "ks": 1}})", point, "[]")).empty());
    // A specular material that no object uses does not make the scene specular.
    CHECK(effects(scene_with(R"({"m": {"color": [1, 1, 1]}, "shiny": {"color": [1, 1, 1], "ks": 1}})", point, sphere_m)) ==
          Names{"shadows", "diffuse", "ambient"});
    // A headlight brings spot cones.
    CHECK(effects(scene_with(R"({"m": {"color": [1, 1, 1]}})", R"([{"type": "headlight", "shadows": false}])", sphere_m)) ==
          Names{"spot_cones", "diffuse", "ambient"});
}

TEST_CASE("compile: directions are normalised in double without overflow or underflow") {
    const CompiledScene s = compile(parse_scene(
        scene_with(R"({"m": {"color": [1, 1, 1]}})", R"([{"type": "directional", "direction": [1e-30, 0, 0]}])",
                   R"([{"type": "plane", "point": [0, 3, 0], "normal": [0, 3e38, 3e38], "material": "m"}])"),
        "n.json"));
    CHECK(s.lights.lights[0].direction.x == 1.0f);
    const PlaneSoA& p = table_of<PlaneKind>(s.tables);
    CHECK(p.normal_y[0] == doctest::Approx(std::sqrt(0.5)));
    CHECK(p.normal_z[0] == doctest::Approx(std::sqrt(0.5)));
    CHECK(std::isfinite(p.offset[0]));
}

TEST_CASE("parse_scene: an empty objects list is a valid scene") {
    const CompiledScene s = compile(parse_scene(R"({"lanecast": 1, "camera": {"eye": [0, 0, -5], "target": [0, 0, 0]},
                                                 "objects": []})",
                                                "empty.json"));
    std::size_t primitives = 0;
    for_each_kind(s.tables, [&](auto, const auto& table) { primitives += table.count; });
    CHECK(primitives == 0);
    CHECK(s.bounds.empty());
}

TEST_CASE("parse_scene: lines and columns count CRLF line ends, code points and skip a BOM") {
    const std::string crlf = "{\r\n  \"lanecast\": 1,\r\n  \"camera\": {\"eye\": [0, 0, -5], \"target\": [0, 0, 0], \"fov\": 0}\r\n}";
    CHECK(error_of(crlf) == "t.json:3:61: error: fov must be in (0, 180), got 0 (at camera.fov)");
    const std::string cr = "{\r  \"lanecast\": 3\r}";
    CHECK(error_of(cr) == "t.json:2:15: error: unsupported scene format version 3: this lanecast reads version 1 (at lanecast)");
    const std::string bom = "\xEF\xBB\xBF{\"lanecast\": 1, \"camera\": {\"eye\": [0, 0, -5], \"target\": [0, 0, 0]}, \"x\": 1}";
    CHECK(error_of(bom) == "t.json:1:69: error: unknown key 'x' (accepted: 'lanecast', 'image', 'camera', 'background', "
                           "'ambient', 'materials', 'lights', 'objects', 'render') (at x)");
    // A key with a non-identifier name is quoted in the path.
    const std::string odd = R"({"lanecast": 1, "camera": {"eye": [0, 0, -5], "target": [0, 0, 0]},
      "materials": {"my \"mat\"": {"color": [1, 1, 1], "ka": -1}}})";
    CHECK(error_of(odd) == R"(t.json:2:62: error: ka must be >= 0, got -1 (at materials["my \"mat\""].ka))");
}

TEST_CASE("parse_scene: numbers follow RFC 8259 exactly; comments and strings are not numbers") {
    const auto with_radius = [](const std::string& r) {
        return R"({"lanecast": 1, "camera": {"eye": [0, 0, -5], "target": [0, 0, 0]},
          "materials": {"m": {"color": [1, 1, 1]}}, "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": )" +
               r + R"(, "material": "m"}]})";
    };
    for (const char* good : {"1", "0.5", "2e0", "2E+0", "25e-1", "1.0e1", "0.25E1"}) {
        INFO("number: " << good);
        CHECK_NOTHROW(parse_scene(with_radius(good), "t.json"));
    }
    CHECK(error_of(with_radius("-0")).find("radius must be > 0, got -0") != std::string::npos);
    CHECK(error_of(with_radius(".5")) == "t.json:2:115: error: invalid JSON: a number needs a digit before the decimal point: '.5'");
    CHECK(error_of(with_radius("1e+")) == "t.json:2:118: error: invalid JSON: a number needs a digit in its exponent: '1e+'");
    CHECK(error_of(with_radius("0x1F")) == "t.json:2:116: error: invalid JSON: unexpected 'x' in the number: '0x1F'");
    CHECK(error_of(with_radius("-Infinity")) == "t.json:2:116: error: invalid JSON: a number needs a digit after '-': '-Infinity'");
    // Digits in comments, strings and escapes are not number tokens.
    const std::string quiet = "// 01 +1 1.\n/* 1.e3 */ {\"lanecast\": 1, \"camera\": {\"eye\": [0, 0, -5], \"target\": [0, 0, 0]}, "
                              "\"materials\": {\"01 +1 \\u0031.\": {\"color\": [1, 1, 1]}}}";
    CHECK_NOTHROW(parse_scene(quiet, "t.json"));
}

TEST_CASE("parse_scene: NUL bytes, raw control characters and nesting past 64 are refused where they are") {
    const std::string scene = R"({"lanecast": 1, "camera": {"eye": [0, 0, -5], "target": [0, 0, 0]}})";
    CHECK(error_of(scene + std::string("\0", 1)) == "t.json:1:68: error: invalid JSON: a NUL byte is not allowed in a scene file");
    CHECK(error_of(std::string("// a\0b\n", 7) + scene).rfind("t.json:1:5: error: invalid JSON: a NUL byte", 0) == 0);
    CHECK(error_of("{\"lanecast\": 1, \"a\x1f\": 1}").rfind(
              "t.json:1:19: error: invalid JSON: a string must not contain the control character U+001F", 0) == 0);
    // An escaped control character is fine JSON (the key is then unknown).
    CHECK(error_of(R"({"lanecast": 1, "camera": {"eye": [0, 0, -5], "target": [0, 0, 0]}, "a\u001f": 1})")
              .rfind("t.json:1:69: error: unknown key 'a\\u001f'", 0) == 0);
    // 64 levels (the scene object and 63 arrays) parse; the 65th bracket is reported.
    const auto nested = [&](int arrays) {
        return R"({"lanecast": 1, "camera": {"eye": [0, 0, -5], "target": [0, 0, 0]}, "x": )" + std::string(arrays, '[') +
               std::string(arrays, ']') + "}";
    };
    CHECK(error_of(nested(63)).find("unknown key 'x'") != std::string::npos);
    CHECK(error_of(nested(64)) == "t.json:1:137: error: invalid JSON: arrays and objects are nested more than 64 deep");
    CHECK(error_of(nested(100000)) == "t.json:1:137: error: invalid JSON: arrays and objects are nested more than 64 deep");
}

TEST_CASE("scene errors: what() is one line whatever the names and the file name hold") {
    CHECK(printable("a\nb\rc\td\x1b[0m\x7f") == "a\\nb\\rc\\td\\u001b[0m\\u007f");
    CHECK(printable(std::string("nul\0!", 5)) == "nul\\u0000!");
    CHECK(printable("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80") == "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80");  // valid UTF-8 kept
    CHECK(printable("\xC3 \xFF \xC0\xAF \xED\xA0\x80 \xF4\x90\x80\x80") ==
          "\\xc3 \\xff \\xc0\\xaf \\xed\\xa0\\x80 \\xf4\\x90\\x80\\x80");  // truncated, overlong, surrogate, > U+10FFFF
    try {
        parse_scene("{\"lanecast\": 2}", "evil\nt.json:1:1: error: forged.json");
        FAIL("no exception");
    } catch (const SceneError& e) {
        CHECK(std::string(e.what()) ==
              "evil\\nt.json:1:1: error: forged.json:1:14: error: unsupported scene format version 2: this lanecast reads "
              "version 1 (at lanecast)");
        CHECK(e.file() == "evil\nt.json:1:1: error: forged.json");  // the parts stay as they were
    }
}

TEST_CASE("suggestions: bounded work however long the word; long names shortened") {
    const std::vector<std::string_view> keys = {"type", "material", "center", "radius", "transform"};
    std::size_t cells = 0;
    CHECK(suggestion("raduis", keys, &cells) == ", did you mean 'radius'?");
    CHECK(cells > 0);
    CHECK(cells <= keys.size() * 5 * 7);  // the band: at most 5 cells in each of the word's rows
    CHECK(suggestion("materail", keys) == ", did you mean 'material'?");
    CHECK(suggestion("x", keys).empty());

    const std::string huge(1 << 20, 'r');
    cells = 0;
    CHECK(suggestion(huge, keys, &cells).empty());
    CHECK(cells == 0);
    const std::string near_limit = std::string(kMaxSuggestedWord - 1, 'a') + "b";
    const std::string near_other = std::string(kMaxSuggestedWord, 'a');
    cells = 0;
    CHECK(bounded_edit_distance(near_limit, near_other, &cells) == 1);
    CHECK(cells <= 5 * kMaxSuggestedWord);
    cells = 0;  // unrelated words of the same length stop after the first rows
    CHECK(bounded_edit_distance(std::string(60, 'a'), std::string(60, 'b'), &cells) == kMaxSuggestDistance + 1);
    CHECK(cells <= 3 * 5);

    CHECK(shortened("radius") == "radius");
    CHECK(shortened(huge) == std::string(kMaxQuotedName, 'r') + "...");
    const std::string euros = std::string(kMaxQuotedName - 1, 'e') + "\xE2\x82\xAC";  // a cut inside the euro sign
    CHECK(shortened(euros) == std::string(kMaxQuotedName - 1, 'e') + "...");

    // A scene with a 1 MB unknown key: no suggestion, a short message.
    const std::string scene = R"({"lanecast": 1, "camera": {"eye": [0, 0, -5], "target": [0, 0, 0]}, ")" + huge + R"(": 1})";
    const std::string message = error_of(scene);
    CHECK(message.rfind("t.json:1:69: error: unknown key '" + std::string(kMaxQuotedName, 'r') + "...' (accepted: ", 0) == 0);
    CHECK(message.size() < 400);
}

TEST_CASE("parse_scene: radiance, reflectance and transform bounds keep every pixel sum finite") {
    const auto scene = [](const std::string& material, const std::string& lights, const std::string& object_extra) {
        return R"({"lanecast": 1, "camera": {"eye": [0, 0, -5], "target": [0, 0, 0]}, "ambient": [1e19, 0, 0],
          "materials": {"m": )" + material + R"(}, "lights": )" + lights +
               R"(, "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m")" + object_extra + "}]}";
    };
    const std::string m = R"({"color": [1, 1, 1]})", l = R"([{"type": "point", "position": [0, 5, 0]}])";
    // At the limits: accepted.
    CHECK_NOTHROW(parse_scene(scene(R"({"color": [1e5, 1, 1], "kd": 10, "ks": 1e6, "emission": [1e20, 0, 0]})",
                                    R"([{"type": "point", "position": [0, 5, 0], "intensity": 9e19}])",
                                    R"(, "transform": [{"scale": 1e19}, {"scale": 1e19}])"),
                              "t.json"));
    // The ambient light counts towards the lights' total.
    CHECK(error_of(scene(m, R"([{"type": "point", "position": [0, 5, 0], "intensity": 9.5e19}])", "")) ==
          "t.json:2:118: error: the ambient light and the lights up to this one add up to radiance 1.05e+20, over the "
          "limit of 1e+20 (at lights[0].intensity)");
    // Without an intensity the colour is reported.
    CHECK(error_of(scene(m, R"([{"type": "point", "position": [0, 5, 0], "color": [0, 2e20, 0]}])", ""))
              .find("color * intensity = 2e+20 is over the radiance limit of 1e+20 (at lights[0].color)") != std::string::npos);
    CHECK(error_of(scene(m, R"([{"type": "rect", "position": [0, 5, 0], "u": [1, 0, 0], "v": [0, 0, 1], "visible": true,
                               "color": [2e20, 0, 0], "intensity": 1e-3}])", ""))
              .find("a visible area light's color is over the radiance limit of 1e+20 (at lights[0].color)") != std::string::npos);
    CHECK(error_of(scene(R"({"color": [1, 1, 1], "ks": 1, "specular_color": [0, 0, 2e6]})", l, ""))
              .find("ks * specular_color = 2e+06 is over the reflectance limit of 1e+06 (at materials.m.ks)") != std::string::npos);
    // A transform whose inverse overflows (two tiny scales), reported at the step that tips it over.
    CHECK(error_of(scene(m, l, R"(, "transform": [{"scale": 1e-20}, {"translate": [1, 2, 3]}, {"scale": 1e-20}])"))
              .find("overflows the 32-bit float range (an entry of its matrix or of its inverse is over 3.4e38) "
                    "(at objects[0].transform[2].scale)") != std::string::npos);
}

TEST_CASE("load_scene: a missing file is reported without a position") {
    const std::string path = kSourceDir + "/tests/bad_scenes/does-not-exist.json";
    try {
        load_scene(path);
        FAIL("no exception for a missing file");
    } catch (const SceneError& e) {
        CHECK(e.kind() == SceneErrorKind::io);
        CHECK(std::string(e.what()) == path + ": error: cannot open scene file: No such file or directory");
    }
    CHECK_THROWS_AS(load_scene(kSourceDir + "/tests/bad_scenes"), SceneError);
}

TEST_CASE("load_scene: every bad scene fails with its expected message") {
    const std::string dir = kSourceDir + "/tests/bad_scenes";
    std::map<std::string, std::string> expected;
    std::istringstream lines(read_text(dir + "/expected.txt"));
    for (std::string line; std::getline(lines, line);) {
        if (line.empty() || line[0] == '#') continue;
        const std::size_t tab = line.find('\t');
        REQUIRE_MESSAGE(tab != std::string::npos, "expected.txt line without a tab: " << line);
        const bool fresh = expected.emplace(line.substr(0, tab), line.substr(tab + 1)).second;
        CHECK_MESSAGE(fresh, "listed twice: " << line.substr(0, tab));
    }

    std::set<std::string> on_disk;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.path().extension() == ".json") on_disk.insert(entry.path().filename().string());
    for (const std::string& f : on_disk) CHECK_MESSAGE(expected.count(f) == 1, "not listed in expected.txt: " << f);
    CHECK(on_disk.size() >= 25);

    for (const auto& entry : expected) {
        const std::string& file = entry.first;  // not a structured binding: INFO captures it
        const std::string& text = entry.second;
        INFO("scene: " << file);
        REQUIRE_MESSAGE(on_disk.count(file) == 1, "listed but missing: " << file);
        const std::string path = dir + "/" + file;
        std::string message;
        try {
            compile(load_scene(path));
        } catch (const SceneError& e) {
            message = e.what();
            CHECK(e.kind() != SceneErrorKind::io);
            CHECK(e.file() == path);
            CHECK(e.where().line >= 1);
            CHECK(e.where().column >= 1);
        }
        INFO("message: " << message);
        REQUIRE_FALSE(message.empty());
        CHECK(message.find('\n') == std::string::npos);
        CHECK(message.rfind(path + ":", 0) == 0);
        CHECK(message.find(text) != std::string::npos);
    }
}

TEST_CASE("load_scene: the examples of docs/scene-format.md and scenes/examples load and compile") {
    const std::string doc = read_text(kSourceDir + "/docs/scene-format.md");
    int examples = 0;
    for (std::size_t at = doc.find("```json\n"); at != std::string::npos; at = doc.find("```json\n", at)) {
        at += 8;
        const std::size_t end = doc.find("```", at);
        REQUIRE(end != std::string::npos);
        const std::string block = doc.substr(at, end - at);
        at = end + 3;
        if (block.find("\"lanecast\"") == std::string::npos) continue;
        INFO("example:\n" << block);
        const Description d = parse_scene(block, "docs/scene-format.md");
        CHECK_NOTHROW(validate(d));  // what commit() checks for a scene built in code
        CHECK_NOTHROW(compile(d));
        ++examples;
    }
    CHECK(examples >= 8);

    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kSourceDir + "/scenes/examples")) {
        if (entry.path().extension() != ".json") continue;
        INFO("scene: " << entry.path().string());
        CHECK_NOTHROW(compile(load_scene(entry.path().string())));
        ++files;
    }
    CHECK(files >= 1);
}

TEST_CASE("compile: a Description built in code with a dangling reference is refused") {
    Description d = parse_scene(kFullScene, "full.json");
    d.objects[0].material = 7;
    CHECK_THROWS_AS(compile(d), std::out_of_range);
    d = parse_scene(kFullScene, "full.json");
    std::get<MeshDesc>(d.objects[3].shape).faces[0][1] = 4;
    CHECK_THROWS_AS(compile(d), std::out_of_range);
}
