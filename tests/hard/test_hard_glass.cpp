// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_glass.cpp — coincident faces of transparent solids (src/render/interfaces.hpp):
// touching glass must render as the same glass not touching anything, pixel for pixel.
//
// Each case pairs a scene whose solids share a face with a scene where, by construction, the
// optics are the same and nothing coincides:
//  * a glass box standing on an opaque floor (its bottom face in the floor's plane) against the
//    same box sunk half into the floor (the floor hides the sunk part from every ray);
//  * two glass blocks of the same ior face to face against one block of their union;
//  * a glass ball resting in a glass cup whose hollow is the ball (same ior) against the CSG union
//    of the two.
// Everything is flat-shaded (ambient only, transparency 1) in front of a striped backdrop, so a
// ray that takes another path through the joint changes its pixel's colour. The count of pixels
// that differ must be 0 with the default interfaces=merged; with interfaces=nearest (the plain
// closest hit, which rounding settles pixel by pixel) it must be large: the case has teeth.
#include "src/render/render_image.hpp"
#include "src/scene/acceleration.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

using namespace lanecast;

namespace {

// Vertical and horizontal strips of the floor's colour on the wall, for refraction to distort.
std::string backdrop() {
    std::string s;
    char line[256];
    for (int i = -8; i < 8; ++i) {
        const double x0 = i * 0.25, x1 = x0 + 0.125;
        std::snprintf(line, sizeof line,
                      "{\"type\": \"triangles\", \"material\": \"floor\", \"vertices\": [[%g, -2, 3], [%g, -2, 3], "
                      "[%g, 4, 3], [%g, 4, 3]], \"faces\": [[0, 2, 1], [0, 3, 2]]},\n",
                      x0, x1, x1, x0);
        s += line;
    }
    for (int j = -4; j < 8; ++j) {
        const double y0 = j * 0.25, y1 = y0 + 0.06;
        std::snprintf(line, sizeof line,
                      "{\"type\": \"triangles\", \"material\": \"floor\", \"vertices\": [[-3, %g, 2.99], [3, %g, 2.99], "
                      "[3, %g, 2.99], [-3, %g, 2.99]], \"faces\": [[0, 2, 1], [0, 3, 2]]},\n",
                      y0, y0, y1, y1);
        s += line;
    }
    return s;
}

std::string scene_text(const char* camera, double ior, const std::string& objects) {
    char materials[512];
    std::snprintf(materials, sizeof materials,
                  "\"materials\": {\"floor\": {\"color\": [0.8, 0.2, 0.2], \"ka\": 1, \"kd\": 0},"
                  " \"wall\": {\"color\": [0.2, 0.7, 0.2], \"ka\": 1, \"kd\": 0},"
                  " \"glass\": {\"color\": [1, 1, 1], \"ka\": 0, \"kd\": 0, \"transparency\": 1, \"ior\": %g}},\n",
                  ior);
    return std::string("{\"lanecast\": 1, \"image\": {\"width\": 160, \"height\": 120},\n"
                       "\"background\": [0.1, 0.1, 0.6], \"ambient\": [1, 1, 1],\n") +
           materials + "\"render\": {\"max_depth\": 8, \"min_weight\": 0},\n\"camera\": " + camera +
           ",\n\"objects\": [\n" + backdrop() +
           "{\"type\": \"plane\", \"point\": [0, 0, 4], \"normal\": [0, 0, -1], \"material\": \"wall\"},\n" + objects +
           "]}\n";
}

Framebuffer render_text(const std::string& text, const char* accuracy) {
    scene::Description d = scene::parse_scene(text, "glass.json");
    d.render.accuracy = parse_accuracy(accuracy);
    CompiledScene s = scene::compile(d);
    build_bvh_into(s);
    Framebuffer fb;
    RenderOptions o;
    o.backend = Backend::simd;
    o.threads = 1;
    render_image(s, o, fb);
    return fb;
}

// Pixels whose colour differs by more than 1/100 in some channel.
int differing_pixels(const Framebuffer& a, const Framebuffer& b) {
    REQUIRE(a.rgb.size() == b.rgb.size());
    int n = 0;
    for (std::size_t p = 0; p + 2 < a.rgb.size(); p += 3) {
        float d = 0;
        for (std::size_t c = 0; c < 3; ++c) d = std::max(d, std::abs(a.rgb[p + c] - b.rgb[p + c]));
        n += d > 0.01f ? 1 : 0;
    }
    return n;
}

struct Case {
    const char* name;
    std::string touching, reference;
};

Case box_on_floor() {
    const char* camera = "{\"eye\": [0.5, 4, -5], \"target\": [0, 0.5, 0], \"fov\": 40}";
    const std::string floor = "{\"type\": \"plane\", \"point\": [0, 0, 0], \"normal\": [0, 1, 0], \"material\": \"floor\"},\n";
    return {"a glass box standing on the floor",
            scene_text(camera, 1.15, floor + "{\"type\": \"box\", \"min\": [-1, 0, -1], \"max\": [1, 1.5, 1], \"material\": \"glass\"}\n"),
            scene_text(camera, 1.15, floor + "{\"type\": \"box\", \"min\": [-1, -0.5, -1], \"max\": [1, 1.5, 1], \"material\": \"glass\"}\n")};
}

Case blocks_face_to_face() {
    const char* camera = "{\"eye\": [0.4, 0.75, -6], \"target\": [0, 0.75, 0], \"fov\": 22}";
    const std::string floor = "{\"type\": \"plane\", \"point\": [0, -0.5, 0], \"normal\": [0, 1, 0], \"material\": \"floor\"},\n";
    return {"two glass blocks face to face",
            scene_text(camera, 1.3, floor +
                                        "{\"type\": \"box\", \"min\": [-1, 0, -1], \"max\": [1, 1.5, 0], \"material\": \"glass\"},\n"
                                        "{\"type\": \"box\", \"min\": [-1, 0, 0], \"max\": [1, 1.5, 1], \"material\": \"glass\"}\n"),
            scene_text(camera, 1.3, floor + "{\"type\": \"box\", \"min\": [-1, 0, -1], \"max\": [1, 1.5, 1], \"material\": \"glass\"}\n")};
}

Case ball_in_cup() {
    const char* camera = "{\"eye\": [0.3, 3.5, -3.5], \"target\": [0, 0.8, 0], \"fov\": 40}";
    const std::string floor = "{\"type\": \"plane\", \"point\": [0, 0, 0], \"normal\": [0, 1, 0], \"material\": \"floor\"},\n";
    const std::string cup =
        "{\"type\": \"csg\", \"operation\": \"difference\", \"children\": [\n"
        " {\"type\": \"csg\", \"operation\": \"intersection\", \"children\": [\n"
        "  {\"type\": \"quadric\", \"shape\": \"cylinder\", \"radii\": [1, 1, 1]},\n"
        "  {\"type\": \"box\", \"min\": [-1, 0.1, -1], \"max\": [1, 1.1, 1]}]},\n"
        " {\"type\": \"sphere\", \"center\": [0, 1, 0], \"radius\": 0.8}]";
    const std::string ball = "{\"type\": \"sphere\", \"center\": [0, 1, 0], \"radius\": 0.8";
    return {"a glass ball resting in a glass cup",
            scene_text(camera, 1.2, floor + ball + ", \"material\": \"glass\"},\n" + cup + ", \"material\": \"glass\"}\n"),
            scene_text(camera, 1.2, floor + "{\"type\": \"csg\", \"operation\": \"union\", \"material\": \"glass\", \"children\": [\n" +
                                        ball + "},\n" + cup + "}]}\n")};
}

}  // namespace

TEST_CASE("glass: touching transparent solids render as if they did not touch (interfaces=merged)") {
    for (const Case& c : {box_on_floor(), blocks_face_to_face(), ball_in_cup()}) {
        CAPTURE(c.name);
        const Framebuffer reference = render_text(c.reference, "default");
        const int merged = differing_pixels(render_text(c.touching, "default"), reference);
        const int nearest = differing_pixels(render_text(c.touching, "default,interfaces=nearest"), reference);
        MESSAGE(std::string(c.name) << ": " << merged << " pixels differ with interfaces=merged, " << nearest
                       << " with interfaces=nearest (of 19200)");
        CHECK(merged == 0);
        CHECK(nearest >= 100);  // the naive closest hit speckles: the case has teeth
    }
}
