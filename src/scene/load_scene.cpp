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
#include "src/shading/effects.hpp"
#include "src/scene/json_walker.hpp"
#include "src/scene/object_types.hpp"
#include "src/scene/scene_sections.hpp"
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

// ---- top level ------------------------------------------------------------------------------

ObjectDesc parse_object(const Walker& w, const Node& node) {
    const ObjectParser& type = lookup_type(w, node, object_parsers(), "object");
    const Fields f(w, node, type.keys, "an object");
    ObjectDesc o;
    o.where = w.source().at(static_cast<std::size_t>(node->getOffsetStart()), node.path);
    o.material = w.material_index(f.get("material"), o.material_name);
    o.shape = type.parse(f);
    if (auto t = f.find("transform")) {
        o.transform = parse_transform(w, *t);
        o.transformed = true;
    }
    if (auto n = f.find("no_shadow")) o.casts_shadow = !w.boolean(*n);
    return o;
}

Description parse_root(Walker& w, const Json::Value& root, const std::string& name) {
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
    w.set_materials(&d.materials);  // complete: objects and CSG children name them
    if (auto n = f.find("objects"))
        for (const Node& o : w.array(*n)) d.objects.push_back(parse_object(w, o));
    if (auto n = f.find("render")) d.render = parse_render(w, *n);
    return d;
}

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

    strict_json_scan(src);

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
    builder["stackLimit"] = 4 * kMaxJsonNesting;  // never reached: the pre-pass refuses deeper nesting first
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
    Walker w(src);
    return parse_root(w, root, name);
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
