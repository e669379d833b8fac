// SPDX-License-Identifier: Apache-2.0
// src/scene/load_scene.cpp — JSON scene text -> validated scene::Description (format v1).
//
// Three passes over the text. A linear scan (StrictJsonScan) refuses what JsonCpp would let
// through although RFC 8259 forbids it: malformed numbers, NUL bytes, raw control characters in
// strings, and nesting past 64 levels, each at its own line and column. JsonCpp's CharReader
// then builds the value tree (comments allowed; duplicate keys, trailing commas, single quotes
// and trailing garbage rejected). Its error text "* Line L, Column C\n  MESSAGE" is turned into
// our one-line form. Then a recursive walk checks the tree against the format: every object's
// keys against the list its parser accepts (typos get a "did you mean", src/scene/suggest.hpp),
// types, ranges, references. Every Json::Value knows its byte offset
// (getOffsetStart); Source maps offsets to 1-based line and column (code points).
//
// Object types come from the shape bindings (src/shapes/, object_types.hpp: type name, accepted
// keys, parser); light types are the table of (type name, accepted keys, parser) here.
#include "src/scene/load_scene.hpp"

#include "src/scene/budget.hpp"
#include "src/scene/effects.hpp"
#include "src/scene/json_walker.hpp"
#include "src/scene/object_types.hpp"
#include "src/scene/suggest.hpp"
#include "src/scene/value_checks.hpp"

#include <json/json.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

namespace lanecast::scene {

namespace {

// kFloatMax, kMaxRadiance, kMaxReflectance and the integer limits: src/scene/value_checks.hpp.


// ---- lights ---------------------------------------------------------------------------------

void parse_cone(const Fields& f, LightDesc& l) {
    const Walker& w = f.walker();
    if (auto n = f.find("cone_angle")) l.cone_angle_degrees = w.in_open_range(*n, 0.0, 90.0, true, "cone_angle");
    if (auto n = f.find("falloff")) l.falloff = w.at_least(*n, 0.0, true, "falloff");
    if (auto n = f.find("soft_edge")) {
        l.soft_edge_degrees = w.at_least(*n, 0.0, true, "soft_edge");
        if (l.soft_edge_degrees > l.cone_angle_degrees)
            w.fail(*n, "soft_edge must be <= cone_angle (" + Walker::shortest(l.cone_angle_degrees) + "), got " +
                           w.literal(*n));
    }
}

// "attenuation": [c, l, q], the light falling off as 1 / (c + l d + q d^2).
void parse_attenuation(const Fields& f, LightDesc& l) {
    const Walker& w = f.walker();
    const auto n = f.find("attenuation");
    if (!n) return;
    const Vec3d a = w.vec3(*n);
    for (const Node& c : w.array(*n))
        if (w.number(c) < 0) w.fail(c, "attenuation coefficients must be >= 0, got " + w.literal(c));
    if (a.x == 0 && a.y == 0 && a.z == 0) w.fail(*n, "attenuation [c, l, q] must not be all zero");
    l.attenuation = a;
}

void parse_point(const Fields& f, LightDesc& l) {
    l.position = f.walker().vec3(f.get("position"));
    parse_attenuation(f, l);
}

// The keys every area light (rect, disc) shares: samples, sampling, visible, attenuation.
void parse_area(const Fields& f, LightDesc& l) {
    const Walker& w = f.walker();
    l.position = w.vec3(f.get("position"));
    if (auto n = f.find("samples")) l.samples = static_cast<int>(w.integer(*n, 1, kMaxAreaLightSamples, "samples"));
    if (auto n = f.find("sampling")) {
        const std::string s = w.string(*n);
        if (s == "area")
            l.sampling = AreaSampling::area;
        else if (s == "center")
            l.sampling = AreaSampling::center;
        else
            w.fail(*n, "sampling must be 'area' or 'center', got '" + shortened(s) + "'" +
                           suggestion(s, std::vector<std::string_view>{"area", "center"}));
    }
    if (auto n = f.find("visible")) l.visible = w.boolean(*n);
    parse_attenuation(f, l);
}

void parse_rect(const Fields& f, LightDesc& l) {
    const Walker& w = f.walker();
    parse_area(f, l);
    l.edge_u = w.direction(f.get("u"), "u");
    const Node v = f.get("v");
    l.edge_v = w.direction(v, "v");
    const Vec3d n = cross(normalize(l.edge_u), normalize(l.edge_v));
    if (!(length(n) > 1.0e-6)) w.fail(v, "the rect's edges u and v must not be parallel");
}

void parse_disc(const Fields& f, LightDesc& l) {
    const Walker& w = f.walker();
    parse_area(f, l);
    l.direction = w.direction(f.get("normal"), "normal");
    l.radius = w.at_least(f.get("radius"), 0.0, false, "radius");
}

void parse_directional(const Fields& f, LightDesc& l) {
    l.direction = f.walker().direction(f.get("direction"), "direction");
}

void parse_spot(const Fields& f, LightDesc& l) {
    const Walker& w = f.walker();
    l.position = w.vec3(f.get("position"));
    const auto direction = f.find("direction");
    const auto target = f.find("target");
    if (direction && target) w.fail(*target, "give either 'direction' or 'target', not both");
    if (direction) {
        l.direction = w.direction(*direction, "direction");
    } else if (target) {
        const Vec3d t = w.vec3(*target);
        if (t.x == l.position.x && t.y == l.position.y && t.z == l.position.z)
            w.fail(*target, "target must differ from position");
        l.direction = t - l.position;
    } else {
        w.fail(f.node(), "missing required key 'direction' (or 'target')");
    }
    parse_cone(f, l);
    parse_attenuation(f, l);
}

void parse_headlight(const Fields& f, LightDesc& l) {
    parse_cone(f, l);
    parse_attenuation(f, l);
}

struct LightParser {
    std::string_view name;                // the "type" value
    LightType type;
    std::vector<std::string_view> keys;   // every key the light accepts
    void (*parse)(const Fields&, LightDesc&);
};

const LightParser kLightTypes[] = {
    {"point", LightType::point, {"type", "color", "intensity", "shadows", "position", "attenuation"}, parse_point},
    {"directional", LightType::directional, {"type", "color", "intensity", "shadows", "direction"},
     parse_directional},
    {"spot", LightType::spot,
     {"type", "color", "intensity", "shadows", "position", "direction", "target", "cone_angle", "falloff",
      "soft_edge", "attenuation"},
     parse_spot},
    {"headlight", LightType::headlight,
     {"type", "color", "intensity", "shadows", "cone_angle", "falloff", "soft_edge", "attenuation"}, parse_headlight},
    {"rect", LightType::rect,
     {"type", "color", "intensity", "shadows", "position", "u", "v", "samples", "sampling", "visible", "attenuation"},
     parse_rect},
    {"disc", LightType::disc,
     {"type", "color", "intensity", "shadows", "position", "normal", "radius", "samples", "sampling", "visible",
      "attenuation"},
     parse_disc},
};


// ---- top level ------------------------------------------------------------------------------

MaterialDesc parse_material(const Walker& w, const std::string& name, const Node& node) {
    const Fields f(w, node,
                   {"color", "specular_color", "ka", "kd", "ks", "shininess", "emission", "reflectivity",
                    "transparency", "ior"},
                   "a material");
    MaterialDesc m;
    m.name = name;
    m.where = w.source().at(static_cast<std::size_t>(node->getOffsetStart()), node.path);
    m.color = w.color(f.get("color"));
    m.specular_color = f.color_or("specular_color", m.specular_color);
    if (auto n = f.find("ka")) m.ka = w.at_least(*n, 0.0, true, "ka");
    if (auto n = f.find("kd")) m.kd = w.at_least(*n, 0.0, true, "kd");
    if (auto n = f.find("ks")) m.ks = w.at_least(*n, 0.0, true, "ks");
    if (auto n = f.find("shininess")) m.shininess = w.at_least(*n, 0.0, true, "shininess");
    m.emission = f.color_or("emission", m.emission);
    const auto unit_interval = [&](const char* key, double& out) {
        if (auto n = f.find(key)) {
            out = w.number(*n);
            if (!(out >= 0 && out <= 1)) w.fail(*n, std::string(key) + " must be in [0, 1], got " + w.literal(*n));
        }
    };
    unit_interval("reflectivity", m.reflectivity);
    unit_interval("transparency", m.transparency);
    if (auto n = f.find("ior")) m.ior = w.at_least(*n, 0.0, false, "ior");
    if (auto n = f.find("emission")) {
        const std::vector<Node> e = w.array(*n);
        for (const Node& c : e)
            if (w.number(c) > kMaxRadiance)
                w.fail(c, "emission " + w.literal(c) + " is over the radiance limit of " + Walker::shortest(kMaxRadiance));
    }
    // Each reflection coefficient times its colour, reported at the coefficient (or the colour
    // when the coefficient is the default).
    const auto reflectance = [&](const char* key, double k, const char* colour_key, const Vec3d& colour) {
        const double most = k * std::max({colour.x, colour.y, colour.z});
        if (!(most > kMaxReflectance)) return;
        const auto at = f.find(key);
        w.fail(at ? *at : f.get(colour_key), std::string(key) + " * " + colour_key + " = " + Walker::shortest(most) +
                                                 " is over the reflectance limit of " + Walker::shortest(kMaxReflectance));
    };
    reflectance("ka", m.ka, "color", m.color);
    reflectance("kd", m.kd, "color", m.color);
    reflectance("ks", m.ks, f.find("specular_color") ? "specular_color" : "color", m.specular_color);
    return m;
}

LightDesc parse_light(const Walker& w, const Node& node) {
    const LightParser& type = lookup_type(w, node, kLightTypes, "light");
    const Fields f(w, node, type.keys, "a light");
    LightDesc l;
    l.type = type.type;
    l.where = w.source().at(static_cast<std::size_t>(node->getOffsetStart()), node.path);
    l.color = f.color_or("color", l.color);
    if (auto n = f.find("intensity")) l.intensity = w.at_least(*n, 0.0, true, "intensity");
    if (auto n = f.find("shadows")) l.shadows = w.boolean(*n);
    type.parse(f, l);
    const double brightest = l.intensity * std::max({l.color.x, l.color.y, l.color.z});
    if (brightest > kMaxRadiance)
        w.fail(f.find("intensity").value_or(f.find("color").value_or(node)),
               "color * intensity = " + Walker::shortest(brightest) + " is over the radiance limit of " +
                   Walker::shortest(kMaxRadiance));
    if (l.visible && std::max({l.color.x, l.color.y, l.color.z}) > kMaxRadiance)
        w.fail(f.get("color"), "a visible area light's color is over the radiance limit of " + Walker::shortest(kMaxRadiance));
    return l;
}

ObjectDesc parse_object(const Walker& w, const Node& node, const std::vector<MaterialDesc>& materials) {
    const ObjectParser& type = lookup_type(w, node, object_parsers(), "object");
    const Fields f(w, node, type.keys, "an object");
    ObjectDesc o;
    o.where = w.source().at(static_cast<std::size_t>(node->getOffsetStart()), node.path);
    const Node mat = f.get("material");
    o.material_name = w.string(mat);
    const auto it = std::find_if(materials.begin(), materials.end(),
                                 [&](const MaterialDesc& m) { return m.name == o.material_name; });
    if (it == materials.end()) {
        std::vector<std::string> names;
        for (const MaterialDesc& m : materials) names.push_back(m.name);
        w.fail(mat, "unknown material '" + shortened(o.material_name) + "'" + suggestion(o.material_name, names));
    }
    o.material = static_cast<std::int32_t>(it - materials.begin());
    o.shape = type.parse(f);
    if (auto t = f.find("transform")) {
        o.transform = parse_transform(w, *t);
        o.transformed = true;
    }
    return o;
}

CameraDesc parse_camera(const Walker& w, const Node& node) {
    const Fields f(w, node, {"eye", "target", "up", "fov"}, "the camera");
    CameraDesc c;
    c.where = w.source().at(static_cast<std::size_t>(node->getOffsetStart()), node.path);
    c.eye = w.vec3(f.get("eye"));
    const Node target = f.get("target");
    c.target = w.vec3(target);
    if (auto n = f.find("up")) c.up = w.direction(*n, "up");
    if (auto n = f.find("fov")) c.fov_y_degrees = w.in_open_range(*n, 0.0, 180.0, false, "fov");
    // The basis of WORKLOADS.md: f = normalize(target - eye), r = normalize(cross(up, f)).
    const Vec3d view = c.target - c.eye;
    if (view.x == 0 && view.y == 0 && view.z == 0) w.fail(target, "camera target must differ from eye");
    const Vec3d fw = normalize(view), up = normalize(c.up);
    const Vec3d side = cross(up, fw);
    // sin of the angle between up and the view direction; below 1e-6 the basis is meaningless.
    if (!(length(side) > 1.0e-6))
        w.fail(f.find("up") ? *f.find("up") : f.node(), "camera up is parallel to the view direction (target - eye)");
    return c;
}

ImageDesc parse_image(const Walker& w, const Node& node) {
    const Fields f(w, node, {"width", "height"}, "the image size");
    ImageDesc im;
    if (auto n = f.find("width")) im.width = static_cast<int>(w.integer(*n, 1, kMaxImageSize, "width"));
    if (auto n = f.find("height")) im.height = static_cast<int>(w.integer(*n, 1, kMaxImageSize, "height"));
    return im;
}

RenderDesc parse_render(const Walker& w, const Node& node) {
    const Fields f(w, node,
                   {"shadow_offset", "max_depth", "samples_per_pixel", "adaptive_threshold", "disable_effects",
                    "accuracy"},
                   "render settings");
    RenderDesc r;
    r.where = w.source().at(static_cast<std::size_t>(node->getOffsetStart()), node.path);
    if (auto n = f.find("shadow_offset")) r.shadow_offset = w.at_least(*n, 0.0, true, "shadow_offset");
    if (auto n = f.find("accuracy")) {
        try {
            r.accuracy = parse_accuracy(w.string(*n));
        } catch (const std::invalid_argument& e) {
            w.fail(*n, e.what());
        }
    }
    if (auto n = f.find("max_depth")) r.max_depth = static_cast<int>(w.integer(*n, 0, kMaxRenderDepth, "max_depth"));
    if (auto n = f.find("samples_per_pixel"))
        r.samples_per_pixel = static_cast<int>(w.integer(*n, 1, kMaxSamplesPerPixel, "samples_per_pixel"));
    if (auto n = f.find("adaptive_threshold")) r.adaptive_threshold = w.at_least(*n, 0.0, true, "adaptive_threshold");
    if (auto n = f.find("disable_effects")) {
        std::vector<std::string_view> known;
        for (Effect e : kAllEffects) known.push_back(effect_name(e));
        for (const Node& e : w.array(*n)) {
            const std::string name = w.string(e);
            if (!effect_from_name(name)) w.fail(e, "unknown effect '" + shortened(name) + "'" + suggestion(name, known));
            r.disable_effects.push_back(name);
        }
    }
    return r;
}

Description parse_root(const Walker& w, const Json::Value& root, const std::string& name) {
    const Node top{&root, ""};
    if (!root.isObject()) w.fail(top, std::string("a scene must be a JSON object, got ") + type_name(root));
    // The version first: a file for another version may well use keys this one does not know.
    const Json::Value* version = find_member(root, "lanecast");
    if (version == nullptr) w.fail(top, "missing required key 'lanecast' (the format version, 1)");
    const Node vnode{version, "lanecast"};
    if (!version->isNumeric())
        w.fail(vnode, "the format version must be the number " + std::to_string(kFormatVersion) + ", got " +
                          type_name(*version));
    if (version->asDouble() != kFormatVersion)
        w.fail(vnode, "unsupported scene format version " + w.literal(vnode) + ": this lanecast reads version " +
                          std::to_string(kFormatVersion));

    const Fields f(w, top,
                   {"lanecast", "image", "camera", "background", "ambient", "materials", "lights", "objects", "render"},
                   "a scene");
    Description d;
    d.name = name;
    if (auto n = f.find("image")) d.image = parse_image(w, *n);
    d.camera = parse_camera(w, f.get("camera"));
    d.background = f.color_or("background", d.background);
    d.ambient = f.color_or("ambient", d.ambient);
    if (auto n = f.find("materials")) {
        if (!(*n)->isObject()) w.fail(*n, std::string("expected materials (an object of named materials), got ") + type_name(**n));
        for (const auto& [mname, mnode] : members_in_file_order(*n)) {
            if (mname.empty()) w.fail_at(w.key_offset(*mnode), mnode.path, "material names must not be empty");
            d.materials.push_back(parse_material(w, mname, mnode));
        }
    }
    if (auto n = f.find("ambient")) {
        for (const Node& c : w.array(*n))
            if (w.number(c) > kMaxRadiance)
                w.fail(c, "ambient " + w.literal(c) + " is over the radiance limit of " + Walker::shortest(kMaxRadiance));
    }
    if (auto n = f.find("lights")) {
        Vec3d total = d.ambient;  // the radiance limit holds for the ambient light and all lights together
        for (const Node& l : w.array(*n)) {
            d.lights.push_back(parse_light(w, l));
            const LightDesc& light = d.lights.back();
            total = total + light.color * light.intensity;
            const double most = std::max({total.x, total.y, total.z});
            if (most > kMaxRadiance) {
                const Json::Value* intensity = find_member(*l, "intensity");
                const Json::Value* colour = find_member(*l, "color");
                const Node at = intensity ? Node{intensity, member_path(l.path, "intensity")}
                                : colour  ? Node{colour, member_path(l.path, "color")}
                                          : l;
                w.fail(at, "the ambient light and the lights up to this one add up to radiance " + Walker::shortest(most) +
                               ", over the limit of " + Walker::shortest(kMaxRadiance));
            }
        }
    }
    if (auto n = f.find("objects"))
        for (const Node& o : w.array(*n)) d.objects.push_back(parse_object(w, o, d.materials));
    if (auto n = f.find("render")) d.render = parse_render(w, *n);
    return d;
}

// ---- the strict pre-pass --------------------------------------------------------------------

inline constexpr int kMaxNesting = 64;  // arrays and objects nested deeper are refused

// What JsonCpp lets through although RFC 8259 forbids it, refused before JsonCpp sees the text,
// each at the offending character: a number that does not match RFC 8259 section 6,
//   -? (0 | [1-9][0-9]*) (\.[0-9]+)? ([eE][+-]?[0-9]+)?
// (JsonCpp takes "+1", "01", "1.", "1.e3", "-" and calls "1e" not finite); a NUL byte anywhere
// (JsonCpp stops reading at one, so text after it was silently ignored); a raw control character
// U+0000-U+001F inside a string (section 7: they must be escaped); and nesting deeper than
// kMaxNesting, reported at the bracket that goes past it (JsonCpp's own stack limit throws
// without a position). One linear scan that steps over strings and comments (comments are the
// format's documented extension); everything else (structure, keys, escapes, literals) is left
// to JsonCpp, which also rejects what this scan passes over unchecked, such as an unterminated
// string or comment.
class StrictJsonScan {
public:
    explicit StrictJsonScan(const Source& src) : src_(src), t_(src.text()) {}

    void run() {
        while (i_ < t_.size()) {
            const char c = t_[i_];
            if (c == '\0') fail(i_, "a NUL byte is not allowed in a scene file");
            if (c == '"') {
                string();
            } else if (c == '/' && i_ + 1 < t_.size() && (t_[i_ + 1] == '/' || t_[i_ + 1] == '*')) {
                comment();
            } else if (c == '[' || c == '{') {
                if (++depth_ > kMaxNesting)
                    fail(i_, "arrays and objects are nested more than " + std::to_string(kMaxNesting) + " deep");
                ++i_;
            } else if (c == ']' || c == '}') {
                if (depth_ > 0) --depth_;
                ++i_;
            } else if (c == '-' || c == '+' || c == '.' || is_digit(c)) {
                number();
            } else if (is_word(c)) {
                while (i_ < t_.size() && is_word(t_[i_])) ++i_;  // true, false, null or an error for JsonCpp
            } else {
                ++i_;
            }
        }
    }

private:
    static bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }
    static bool is_word(char c) noexcept {
        return is_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    }

    [[noreturn]] void fail(std::size_t at, const std::string& message) const {
        throw SceneError(src_.name(), SceneErrorKind::syntax, src_.at(at, ""), "invalid JSON: " + message);
    }

    void string() {
        for (++i_; i_ < t_.size(); ++i_) {
            const auto c = static_cast<unsigned char>(t_[i_]);
            if (c == '"') {
                ++i_;
                return;
            }
            if (c < 0x20) fail(i_, control_message(c));
            if (c == '\\' && i_ + 1 < t_.size()) {
                ++i_;  // the escaped character; a control character there is refused too
                if (static_cast<unsigned char>(t_[i_]) < 0x20) fail(i_, control_message(static_cast<unsigned char>(t_[i_])));
            }
        }
    }
    static std::string control_message(unsigned char c) {
        static constexpr char kHex[] = "0123456789ABCDEF";
        if (c == 0) return "a NUL byte is not allowed in a scene file";
        return std::string("a string must not contain the control character U+00") + kHex[c >> 4] + kHex[c & 0xF] +
               " (write it as an escape such as \\n or \\u00XX)";
    }

    void comment() {
        const bool line = t_[i_ + 1] == '/';
        for (i_ += 2; i_ < t_.size(); ++i_) {
            if (t_[i_] == '\0') fail(i_, "a NUL byte is not allowed in a scene file");
            if (line && (t_[i_] == '\n' || t_[i_] == '\r')) return;
            if (!line && t_[i_] == '*' && i_ + 1 < t_.size() && t_[i_ + 1] == '/') {
                i_ += 2;
                return;
            }
        }
    }

    // A number token: the run of characters that can continue one, checked against the grammar.
    void number() {
        const std::size_t start = i_;
        std::size_t end = i_;
        while (end < t_.size() && (is_word(t_[end]) || t_[end] == '.' || t_[end] == '+' || t_[end] == '-')) ++end;
        const std::string_view token = t_.substr(start, end - start);
        const auto quoted = [&] { return ": '" + shortened(token) + "'"; };
        std::size_t p = start;
        const auto digits = [&] {
            const std::size_t from = p;
            while (p < end && is_digit(t_[p])) ++p;
            return p - from;
        };
        if (t_[p] == '+') fail(p, "a number must not start with '+'" + quoted());
        if (t_[p] == '.') fail(p, "a number needs a digit before the decimal point" + quoted());
        if (t_[p] == '-') ++p;
        if (p == end || !is_digit(t_[p])) fail(p, "a number needs a digit after '-'" + quoted());
        if (t_[p] == '0' && p + 1 < end && is_digit(t_[p + 1])) fail(p + 1, "a number must not have a leading zero" + quoted());
        digits();
        if (p < end && t_[p] == '.') {
            ++p;
            if (digits() == 0) fail(p, "a number needs a digit after the decimal point" + quoted());
        }
        if (p < end && (t_[p] == 'e' || t_[p] == 'E')) {
            ++p;
            if (p < end && (t_[p] == '+' || t_[p] == '-')) ++p;
            if (digits() == 0) fail(p, "a number needs a digit in its exponent" + quoted());
        }
        if (p < end) fail(p, "unexpected '" + std::string(1, t_[p]) + "' in the number" + quoted());
        i_ = end;
    }

    const Source& src_;
    std::string_view t_;
    std::size_t i_ = 0;
    int depth_ = 0;
};

// JsonCpp's "* Line L, Column C\n  MESSAGE\n..." -> (line, column, message) of the first error.
SceneError syntax_error(const Source& src, const std::string& errors) {
    int line = 1, column = 1;
    std::string message = "invalid JSON";
    const std::size_t at = errors.find("* Line ");
    if (at != std::string::npos && std::sscanf(errors.c_str() + at, "* Line %d, Column %d", &line, &column) == 2) {
        const std::size_t nl = errors.find('\n', at);
        if (nl != std::string::npos) {
            std::size_t end = errors.find('\n', nl + 1);
            std::string text = errors.substr(nl + 1, end == std::string::npos ? std::string::npos : end - nl - 1);
            text.erase(0, text.find_first_not_of(' '));
            while (!text.empty() && text.back() == '.') text.pop_back();
            // JsonCpp refuses numbers outside the double range with "'1e999' is not a number".
            if (text.size() > 2 && text.front() == '\'' && text.ends_with("' is not a number"))
                text = "number " + text.substr(1, text.size() - 18) + " is not finite (outside the double range)";
            message = "invalid JSON: " + text;
        }
    }
    const std::size_t offset = src.offset_of(line, column);
    // Hints for the mistakes JsonCpp words generically, recognised by the text at the error.
    const std::string_view rest = src.text().substr(std::min(offset, src.text().size()));
    if (rest.starts_with("/*"))
        message = "invalid JSON: unterminated /* comment";
    else if (message.ends_with("value, object or array expected") && (rest.starts_with("]") || rest.starts_with("}")))
        message += " (trailing commas are not allowed)";
    else if (rest.starts_with("'"))
        message += " (strings and keys take double quotes)";
    return SceneError(src.name(), SceneErrorKind::syntax, src.at(offset, ""), message);
}

}  // namespace

// The text parsed and validated; charges to the active ledger (budget.hpp) as elements are built.
static Description parse_text(std::string_view text, const std::string& name) {
    // A UTF-8 byte order mark is not part of the JSON; dropped here so offsets stay file offsets
    // of the rest (lines and columns are unaffected: the mark is on line 1 before column 1).
    const std::string_view bom = "\xEF\xBB\xBF";
    if (text.starts_with(bom)) text.remove_prefix(bom.size());
    const Source src(text, name);

    StrictJsonScan(src).run();

    Json::CharReaderBuilder builder;
    builder["collectComments"] = false;
    builder["allowComments"] = true;
    builder["allowTrailingCommas"] = false;
    builder["strictRoot"] = true;
    builder["allowDroppedNullPlaceholders"] = false;
    builder["allowNumericKeys"] = false;
    builder["allowSingleQuotes"] = false;
    builder["failIfExtra"] = true;
    builder["rejectDupKeys"] = true;
    builder["allowSpecialFloats"] = false;
    builder["skipBom"] = false;
    builder["stackLimit"] = 4 * kMaxNesting;  // never reached: the pre-pass refuses deeper nesting first
    const std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
    Json::Value root;
    std::string errors;
    bool ok = false;
    try {
        ok = reader->parse(text.data(), text.data() + text.size(), &root, &errors);
    } catch (const std::exception& e) {  // JsonCpp throws (without a position) past stackLimit
        throw SceneError(name, SceneErrorKind::syntax, src.at(0, ""), std::string("invalid JSON: ") + e.what());
    }
    if (!ok) throw syntax_error(src, errors);
    return parse_root(Walker(src), root, name);
}

namespace {

// What a scene's text costs while it is parsed: the text and Source's line table (~2 bytes per
// byte), and per JSON token (every string, key included, number, literal, array and object)
// JsonCpp's value and the map node holding it (arrays are maps too): ~120 bytes, measured on
// W2's 64k spheres (9.7 MB of text, 0.79M tokens, ~100 MB of parse tree). Inline triangle
// lists ("[0,0,0],") come to ~60 bytes per byte of text.
constexpr double kParseBytesPerTextByte = 2;
constexpr double kParseBytesPerToken = 120;

// Counts the tokens above in one pass, skipping comments and the insides of strings; the count
// is at least what JsonCpp builds (keys are counted as values), whatever the text holds.
std::size_t json_token_count(std::string_view t) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < t.size();) {
        const char c = t[i];
        if (c == '"') {
            ++n;
            for (++i; i < t.size() && t[i] != '"'; ++i)
                if (t[i] == '\\') ++i;
            ++i;
        } else if (c == '/' && i + 1 < t.size() && t[i + 1] == '/') {
            while (i < t.size() && t[i] != '\n') ++i;
        } else if (c == '/' && i + 1 < t.size() && t[i + 1] == '*') {
            const std::size_t end = t.find("*/", i + 2);
            i = end == std::string_view::npos ? t.size() : end + 2;
        } else if (c == '[' || c == '{') {
            ++n, ++i;
        } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '-') {
            ++n;  // a number or a literal: one token to the next delimiter
            while (i < t.size() && (std::isalnum(static_cast<unsigned char>(t[i])) || t[i] == '-' || t[i] == '+' || t[i] == '.')) ++i;
        } else {
            ++i;
        }
    }
    return n;
}

[[noreturn]] void io_error(const std::string& path, const std::string& message) {
    throw SceneError(path, SceneErrorKind::io, {}, message);
}

std::string file_kind(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

// The whole file, checked with stat before it is opened (a FIFO would block the open, a device
// such as /dev/zero would never end) and again on the open descriptor (the path may have been
// replaced in between); opened non-blocking so even a FIFO swapped in cannot block.
std::string read_scene_file(const std::string& path) {
    struct stat st{};
    if (::stat(path.c_str(), &st) != 0) io_error(path, std::string("cannot open scene file: ") + std::strerror(errno));
    if (!S_ISREG(st.st_mode)) io_error(path, "cannot open scene file: it is " + file_kind(st.st_mode));
    const auto too_large = [&](std::uint64_t size) {
        io_error(path, "the scene file is " + format_bytes(double(size)) + ", over the limit of " +
                           format_bytes(double(kMaxSceneFileBytes)) + " (put large meshes in mesh files)");
    };
    if (static_cast<std::uint64_t>(st.st_size) > kMaxSceneFileBytes) too_large(static_cast<std::uint64_t>(st.st_size));
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) io_error(path, std::string("cannot open scene file: ") + std::strerror(errno));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    if (::fstat(fd, &st) != 0) io_error(path, std::string("cannot read scene file: ") + std::strerror(errno));
    if (!S_ISREG(st.st_mode)) io_error(path, "cannot open scene file: it is " + file_kind(st.st_mode));
    if (static_cast<std::uint64_t>(st.st_size) > kMaxSceneFileBytes) too_large(static_cast<std::uint64_t>(st.st_size));
    // Read up to one byte past the limit: a file that grew since fstat is still refused.
    std::string text(static_cast<std::size_t>(st.st_size), '\0');
    std::size_t got = 0;
    for (;;) {
        if (got == text.size()) {
            if (text.size() > kMaxSceneFileBytes) too_large(text.size());
            text.resize(std::min<std::size_t>(text.size() + 65536, kMaxSceneFileBytes + 1));
        }
        const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
        if (n < 0) {
            if (errno == EINTR) continue;
            io_error(path, std::string("cannot read scene file: ") + std::strerror(errno));
        }
        if (n == 0) break;
        got += static_cast<std::size_t>(n);
    }
    text.resize(got);
    return text;
}

}  // namespace

Description load_scene(const std::string& path, const Limits& limits) {
    return parse_scene(read_scene_file(path), path, limits);
}

Description parse_scene(std::string_view text, const std::string& path, const Limits& limits) {
    MemoryLedger ledger(limits.max_memory);
    const LedgerScope scope(ledger);
    const std::size_t tokens = json_token_count(text);
    const std::string why_text =
        ledger.charge(double(text.size()) * kParseBytesPerTextByte + double(tokens) * kParseBytesPerToken,
                      "the scene text (" + format_bytes(double(text.size())) + ", " + std::to_string(tokens) +
                          " JSON values)");
    if (!why_text.empty()) io_error(path, why_text);
    Description d = parse_text(text, path);
    if (limits.width > 0) d.image.width = limits.width;
    if (limits.height > 0) d.image.height = limits.height;

    const int width = d.image.width, height = d.image.height;
    std::size_t triangles = 0;
    for (const ObjectDesc& o : d.objects) {
        if (const auto* m = std::get_if<MeshDesc>(&o.shape)) triangles += m->faces.size();
        if (std::holds_alternative<TriangleDesc>(o.shape)) ++triangles;
    }
    const std::string why_compiled = ledger.charge(
        std::max(0.0, compiled_scene_bytes(d, width, height) - ledger.compiled_share),
        "the compiled scene (" + std::to_string(triangles) + " triangles and " +
            std::to_string(d.objects.size()) + " objects, their BVH and the " + std::to_string(width) + " x " +
            std::to_string(height) + " framebuffer)");
    if (!why_compiled.empty()) io_error(path, why_compiled);

    const RayEstimate rays = estimated_rays(d, width, height);
    if (rays.rays > static_cast<double>(limits.max_rays)) {
        // 786432, 2.6e10: integers below a million, two significant digits above.
        const auto count = [](double v) {
            char buf[32];
            if (v < 1e6) {
                std::snprintf(buf, sizeof buf, "%.0f", v);
                return std::string(buf);
            }
            int exponent = static_cast<int>(std::floor(std::log10(v)));
            std::snprintf(buf, sizeof buf, "%.2g", v / std::pow(10.0, exponent));
            std::string mantissa(buf);
            if (mantissa == "10") mantissa = "1", ++exponent;
            return mantissa + "e" + std::to_string(exponent);
        };
        const std::string generations = count(rays.generations) + (rays.generations == 1 ? " ray generation" : " ray generations");
        // Reported at the area light with the most samples when there is one, else at the render
        // settings (or the camera, the view that sets the pixel count, when there are none).
        SourceLocation where = d.render.where.line > 0 ? d.render.where : d.camera.where;
        int most = 0;
        for (const LightDesc& l : d.lights)
            if ((l.type == LightType::rect || l.type == LightType::disc) && l.sampling == AreaSampling::area &&
                l.samples > most)
                most = l.samples, where = l.where;
        throw SceneError(path, SceneErrorKind::invalid, where, "this render traces up to " + count(rays.rays) + " rays (" + count(rays.camera_rays) +
                           " camera rays x (1 + " + count(rays.shadow_per_hit) + " shadow rays and area light samples per hit) x " +
                           generations + "), over the budget of " + count(double(limits.max_rays)) +
                           " (--max-rays); lower samples_per_pixel, the area lights' samples or max_depth");
    }
    return d;
}

}  // namespace lanecast::scene
