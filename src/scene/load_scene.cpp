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
// Object and light types are tables of (type name, accepted keys, parser): adding a type is one
// parser function and one table row here, plus its Description struct and its compile step.
#include "src/scene/load_scene.hpp"

#include "src/scene/budget.hpp"
#include "src/geometry/tessellate.hpp"
#include "src/io/image_input.hpp"
#include "src/io/mesh_import.hpp"
#include "src/shading/effects.hpp"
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

// ---- positions ------------------------------------------------------------------------------

// The scene text with its line starts; maps byte offsets to (line, column). Lines end at "\n",
// "\r\n" or "\r", as JsonCpp counts them, so its positions and ours agree.
class Source {
public:
    Source(std::string_view text, const std::string& name) : text_(text), name_(name) {
        line_starts_.push_back(0);
        for (std::size_t i = 0; i < text_.size(); ++i) {
            if (text_[i] == '\r' && i + 1 < text_.size() && text_[i + 1] == '\n') ++i;
            if (text_[i] == '\n' || text_[i] == '\r') line_starts_.push_back(i + 1);
        }
    }

    std::string_view text() const noexcept { return text_; }
    const std::string& name() const noexcept { return name_; }

    SourceLocation at(std::size_t offset, std::string path) const {
        offset = std::min(offset, text_.size());
        const auto next = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
        const std::size_t line = static_cast<std::size_t>(next - line_starts_.begin());  // >= 1
        const std::size_t start = line_starts_[line - 1];
        int column = 1;
        for (std::size_t i = start; i < offset; ++i)
            if ((static_cast<unsigned char>(text_[i]) & 0xC0u) != 0x80u) ++column;  // skip UTF-8 continuations
        return {static_cast<int>(line), column, std::move(path)};
    }

    // JsonCpp reports 1-based line and byte column; back to an offset.
    std::size_t offset_of(int line, int byte_column) const {
        if (line < 1) return 0;
        const std::size_t l = std::min(static_cast<std::size_t>(line), line_starts_.size());
        return line_starts_[l - 1] + static_cast<std::size_t>(std::max(byte_column, 1) - 1);
    }

private:
    std::string_view text_;
    std::string name_;
    std::vector<std::size_t> line_starts_;
};

// ---- the value walker -----------------------------------------------------------------------

// The member `key` of an object value, or nullptr (JsonCpp's find takes a [begin, end) range).
const Json::Value* find_member(const Json::Value& object, std::string_view key) {
    return object.find(key.data(), key.data() + key.size());
}

const char* type_name(const Json::Value& v) {
    switch (v.type()) {
        case Json::nullValue: return "null";
        case Json::intValue:
        case Json::uintValue: return "an integer";
        case Json::realValue: return "a number";
        case Json::stringValue: return "a string";
        case Json::booleanValue: return "a boolean";
        case Json::arrayValue: return "an array";
        case Json::objectValue: return "an object";
    }
    return "a value";
}

// A value in the tree and its JSON path.
struct Node {
    const Json::Value* value;
    std::string path;

    const Json::Value& operator*() const noexcept { return *value; }
    const Json::Value* operator->() const noexcept { return value; }
};

class Walker {
public:
    explicit Walker(const Source& src) : src_(src) {}

    [[noreturn]] void fail_at(std::size_t offset, std::string path, const std::string& message) const {
        throw SceneError(src_.name(), SceneErrorKind::invalid, src_.at(offset, std::move(path)), message);
    }
    [[noreturn]] void fail(const Node& n, const std::string& message) const {
        fail_at(static_cast<std::size_t>(n->getOffsetStart()), n.path, message);
    }
    // The scene file's name as given to load_scene / parse_scene (relative paths in the file
    // are relative to its directory).
    const std::string& source_name() const noexcept { return src_.name(); }

    // The source text of a value (numbers are quoted as written: "got -1", not "got -1.000000"),
    // shortened as names are.
    std::string literal(const Node& n) const {
        const auto start = static_cast<std::size_t>(n->getOffsetStart());
        const auto limit = static_cast<std::size_t>(n->getOffsetLimit());
        if (limit > start && limit <= src_.text().size()) return shortened(src_.text().substr(start, limit - start));
        return shortened(n->toStyledString());
    }

    // Offset of the key whose value is `member`: the value's offset, back over white space and
    // ':' to the key's closing quote, then to its opening quote. A comment between key and
    // value makes this fall back to the value's own position.
    std::size_t key_offset(const Json::Value& member) const {
        const std::string_view t = src_.text();
        const auto value_at = static_cast<std::size_t>(member.getOffsetStart());
        std::size_t p = value_at;
        const auto skip_space = [&] {
            while (p > 0 && std::isspace(static_cast<unsigned char>(t[p - 1]))) --p;
        };
        skip_space();
        if (p == 0 || t[p - 1] != ':') return value_at;
        --p;
        skip_space();
        if (p < 2 || t[p - 1] != '"') return value_at;
        for (std::size_t q = p - 1; q-- > 0;) {
            if (t[q] != '"') continue;
            std::size_t backslashes = 0;
            while (q >= backslashes + 1 && t[q - backslashes - 1] == '\\') ++backslashes;
            if (backslashes % 2 == 0) return q;
        }
        return value_at;
    }

    double number(const Node& n) const {
        if (!n->isNumeric()) fail(n, "expected a number, got " + std::string(type_name(*n)));
        const double v = n->asDouble();
        // JsonCpp already refuses NaN, Infinity and 1e999 (allowSpecialFloats is off); this keeps
        // the guarantee independent of the reader's settings.
        if (!std::isfinite(v)) fail(n, "number is not finite: " + literal(n));
        if (std::abs(v) > kFloatMax) fail(n, "number " + literal(n) + " is outside the 32-bit float range");
        return v;
    }
    long long integer(const Node& n, long long lo, long long hi, const char* what) const {
        if (!n->isNumeric()) fail(n, "expected an integer, got " + std::string(type_name(*n)));
        const double v = n->asDouble();
        if (!std::isfinite(v) || std::floor(v) != v) fail(n, "expected an integer, got " + literal(n));
        if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
            fail(n, std::string(what) + " must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + literal(n));
        return static_cast<long long>(v);
    }
    bool boolean(const Node& n) const {
        if (!n->isBool()) fail(n, "expected true or false, got " + std::string(type_name(*n)));
        return n->asBool();
    }
    std::string string(const Node& n) const {
        if (!n->isString()) fail(n, "expected a string, got " + std::string(type_name(*n)));
        return n->asString();
    }
    std::vector<Node> array(const Node& n) const {
        if (!n->isArray()) fail(n, "expected an array, got " + std::string(type_name(*n)));
        std::vector<Node> out;
        out.reserve(n->size());
        for (Json::ArrayIndex i = 0; i < n->size(); ++i)
            out.push_back({&(*n)[i], n.path + "[" + std::to_string(i) + "]"});
        return out;
    }
    Vec3d vec3(const Node& n) const {
        if (!n->isArray() || n->size() != 3)
            fail(n, "expected an array of 3 numbers [x, y, z], got " +
                        (n->isArray() ? "an array of " + std::to_string(n->size()) : std::string(type_name(*n))));
        const std::vector<Node> e = array(n);
        return {number(e[0]), number(e[1]), number(e[2])};
    }
    Vec3d color(const Node& n) const {
        if (!n->isArray() || n->size() != 3)
            fail(n, "expected a colour [r, g, b], got " +
                        (n->isArray() ? "an array of " + std::to_string(n->size()) : std::string(type_name(*n))));
        const std::vector<Node> e = array(n);
        for (const Node& c : e)
            if (number(c) < 0) fail(c, "colour components must be >= 0, got " + literal(c));
        return {number(e[0]), number(e[1]), number(e[2])};
    }
    Vec3d direction(const Node& n, const char* what) const {
        const Vec3d d = vec3(n);
        if (d.x == 0 && d.y == 0 && d.z == 0) fail(n, std::string(what) + " must not be the zero vector");
        return d;
    }
    // A real number with a lower bound, inclusive or not.
    double at_least(const Node& n, double lo, bool inclusive, const char* what) const {
        const double v = number(n);
        if (inclusive ? !(v >= lo) : !(v > lo))
            fail(n, std::string(what) + " must be " + (inclusive ? ">= " : "> ") + shortest(lo) + ", got " + literal(n));
        return v;
    }
    // lo < v < hi or lo < v <= hi.
    double in_open_range(const Node& n, double lo, double hi, bool hi_inclusive, const char* what) const {
        const double v = number(n);
        if (!(v > lo && (hi_inclusive ? v <= hi : v < hi)))
            fail(n, std::string(what) + " must be in (" + shortest(lo) + ", " + shortest(hi) + (hi_inclusive ? "]" : ")") +
                        ", got " + literal(n));
        return v;
    }

    static std::string shortest(double v) { return format_number(v); }

    const Source& source() const noexcept { return src_; }

private:
    const Source& src_;
};

// An object's members in the order they appear in the file (JsonCpp keeps them sorted by key).
std::vector<std::pair<std::string, Node>> members_in_file_order(const Node& object) {
    std::vector<std::pair<std::string, Node>> out;
    for (auto it = object->begin(); it != object->end(); ++it)
        out.push_back({it.name(), Node{&*it, member_path(object.path, it.name())}});
    std::sort(out.begin(), out.end(),
              [](const auto& a, const auto& b) { return a.second->getOffsetStart() < b.second->getOffsetStart(); });
    return out;
}

// An object node whose keys have been checked against the keys its parser accepts.
class Fields {
public:
    Fields(const Walker& w, const Node& node, const std::vector<std::string_view>& accepted, const char* what)
        : w_(w), node_(node) {
        if (!node->isObject()) w.fail(node, std::string("expected ") + what + " (a JSON object), got " + type_name(*node));
        check_keys(accepted);
    }

    const Walker& walker() const noexcept { return w_; }
    const Node& node() const noexcept { return node_; }

    std::optional<Node> find(std::string_view key) const {
        const Json::Value* v = node_->find(key.data(), key.data() + key.size());
        if (v == nullptr) return std::nullopt;
        return Node{v, member_path(node_.path, key)};
    }
    Node get(std::string_view key) const {
        if (auto n = find(key)) return *n;
        w_.fail(node_, "missing required key '" + std::string(key) + "'");
    }

    Vec3d color_or(std::string_view key, Vec3d fallback) const {
        auto n = find(key);
        return n ? w_.color(*n) : fallback;
    }

private:
    void check_keys(const std::vector<std::string_view>& accepted) const {
        for (const auto& [key, member] : members_in_file_order(node_)) {
            if (std::find(accepted.begin(), accepted.end(), key) != accepted.end()) continue;
            std::string hint = suggestion(key, accepted);
            if (hint.empty()) {
                std::string list;
                for (std::string_view a : accepted) list += (list.empty() ? "'" : ", '") + std::string(a) + "'";
                hint = list.empty() ? std::string(" (no keys are accepted here)") : " (accepted: " + list + ")";
            }
            w_.fail_at(w_.key_offset(*member), member.path, "unknown key '" + shortened(key) + "'" + hint);
        }
    }

    const Walker& w_;
    Node node_;
};

// ---- objects --------------------------------------------------------------------------------

Shape parse_sphere(const Fields& f) {
    const Walker& w = f.walker();
    SphereDesc s;
    s.center = w.vec3(f.get("center"));
    s.radius = w.at_least(f.get("radius"), 0.0, false, "radius");
    return s;
}

Shape parse_plane(const Fields& f) {
    const Walker& w = f.walker();
    PlaneDesc p;
    p.point = w.vec3(f.get("point"));
    p.normal = w.direction(f.get("normal"), "normal");
    return p;
}

Shape parse_triangle(const Fields& f) {
    const Walker& w = f.walker();
    const Node list = f.get("vertices");
    const std::vector<Node> v = w.array(list);
    if (v.size() != 3) w.fail(list, "a triangle needs exactly 3 vertices, got " + std::to_string(v.size()));
    return TriangleDesc{{w.vec3(v[0]), w.vec3(v[1]), w.vec3(v[2])}};
}

// "smooth": true: shading normals interpolated from area-weighted vertex normals (tessellate.hpp).
bool smooth_option(const Fields& f) {
    const auto n = f.find("smooth");
    return n && f.walker().boolean(*n);
}

Shape parse_triangles(const Fields& f) {
    const Walker& w = f.walker();
    MeshDesc m;
    for (const Node& v : w.array(f.get("vertices"))) m.vertices.push_back(w.vec3(v));
    const auto limit = static_cast<long long>(m.vertices.size());
    for (const Node& face : w.array(f.get("faces"))) {
        const std::vector<Node> idx = w.array(face);
        if (idx.size() != 3) w.fail(face, "a face needs exactly 3 vertex indices, got " + std::to_string(idx.size()));
        std::array<std::int32_t, 3> tri{};
        for (std::size_t k = 0; k < 3; ++k) {
            const long long i = w.integer(idx[k], std::numeric_limits<std::int32_t>::min(),
                                          std::numeric_limits<std::int32_t>::max(), "a face index");
            if (i < 0) w.fail(idx[k], "face indices must be >= 0, got " + std::to_string(i));
            if (i >= limit)
                w.fail(idx[k], "face index " + std::to_string(i) + " is out of range: the mesh has " +
                                   std::to_string(limit) + " vertices");
            tri[k] = static_cast<std::int32_t>(i);
        }
        m.faces.push_back(tri);
    }
    if (auto list = f.find("normals")) {
        if (auto sm = f.find("smooth")) w.fail(*sm, "give either \"normals\" or \"smooth\", not both");
        const std::vector<Node> n = w.array(*list);
        if (n.size() != m.vertices.size())
            w.fail(*list, "\"normals\" needs one normal per vertex (" + std::to_string(m.vertices.size()) + "), got " +
                              std::to_string(n.size()));
        for (const Node& e : n) m.normals.push_back(normalize(w.direction(e, "a vertex normal")));
    } else if (smooth_option(f)) {
        m.normals = smooth_vertex_normals(m.vertices, m.faces);
    }
    return m;
}

// {"type": "mesh", "file": "..."}: a triangle mesh file read with assimp (src/io/mesh_import.hpp),
// the path relative to the scene file's directory. A missing, unreadable or corrupt file, and a
// mesh over the memory budget, is reported at the "file" value.
// Memory per byte of a mesh file whose counts are unknown before reading (OBJ, STL, glTF, ...):
// an OBJ vertex or face line is at least 8 bytes, a binary glTF position 12, and each costs
// ~100-160 bytes in assimp and the copies after it (budget.cpp).
inline constexpr double kMeshBytesPerFileByte = 16;
Shape parse_mesh(const Fields& f) {
    const Walker& w = f.walker();
    const Node file = f.get("file");
    const std::string name = w.string(file);
    if (name.empty()) w.fail(file, "the mesh file name is empty");
    std::filesystem::path path(name);
    if (path.is_relative()) path = std::filesystem::path(w.source_name()).parent_path() / path;
    const bool smooth = smooth_option(f);
    // Memory: before assimp reads the file, what its header declares (PLY) or what its size
    // allows (other formats: kMeshBytesPerFileByte); after, the real counts.
    MeshFileInfo info;
    try {
        info = inspect_mesh_file(path.string());
    } catch (const MeshImportError& e) {
        w.fail(file, "cannot load mesh '" + name + "': " + e.what());
    }
    // A PLY face may be a polygon that becomes several triangles; counted as one here, the rest
    // is charged after the import.
    const double before = info.counts_known ? imported_mesh_bytes(double(info.vertices), double(info.faces), smooth) +
                                                  mesh_compiled_bytes(double(info.faces), smooth)
                                            : double(info.file_bytes) * kMeshBytesPerFileByte;
    const double before_compiled = info.counts_known ? mesh_compiled_bytes(double(info.faces), smooth) : 0.0;
    const std::string counts = info.counts_known ? " (" + std::to_string(info.vertices) + " vertices, " +
                                                       std::to_string(info.faces) + " faces)"
                                                 : " (" + format_bytes(double(info.file_bytes)) + ")";
    if (const std::string why = charge_memory(before, "mesh '" + name + "'" + counts, before_compiled); !why.empty())
        w.fail(file, why);
    TriangleMesh mesh;
    try {
        mesh = import_mesh(path.string());
    } catch (const MeshImportError& e) {
        w.fail(file, "cannot load mesh '" + name + "': " + e.what());
    } catch (const std::bad_alloc&) {
        w.fail(file, "out of memory while reading mesh '" + name + "'" + counts);
    }
    const double after_compiled = mesh_compiled_bytes(double(mesh.faces.size()), smooth);
    const double after = imported_mesh_bytes(double(mesh.vertices.size()), double(mesh.faces.size()), smooth) + after_compiled;
    if (after > before) {
        const std::string why = charge_memory(after - before,
                                              "mesh '" + name + "' (" + std::to_string(mesh.vertices.size()) + " vertices, " +
                                                  std::to_string(mesh.faces.size()) + " triangles)",
                                              std::max(0.0, after_compiled - before_compiled));
        if (!why.empty()) w.fail(file, why);
    }
    MeshDesc m;
    m.vertices.reserve(mesh.vertices.size());
    for (const Vec3<float>& v : mesh.vertices) m.vertices.push_back({v.x, v.y, v.z});
    std::vector<Vec3<float>>().swap(mesh.vertices);  // the float copy is not needed past here
    m.faces = std::move(mesh.faces);
    if (smooth) {
        if (mesh.normals.empty()) {
            m.normals = smooth_vertex_normals(m.vertices, m.faces);
        } else {
            m.normals.reserve(mesh.normals.size());
            for (const Vec3<float>& n : mesh.normals) m.normals.push_back({n.x, n.y, n.z});
        }
    }
    return m;
}

MeshDesc mesh_of(TessellatedMesh&& t) {
    MeshDesc m;
    m.vertices = std::move(t.vertices);
    m.faces = std::move(t.faces);
    m.normals = std::move(t.normals);
    return m;
}

// {"type": "height_field", "image": FILE | "heights": [[row], ...], "smooth": bool,
//  "water_level": h}: the unit-box height field of tessellate.hpp. Image row 0 is the top of the
// picture and lies at z = 1 (POV-Ray: the picture's lower left corner at the origin); inline
// rows run from z = 0 upward.
inline constexpr int kMaxHeightFieldSide = 2048;
// " (W x D NOUN)" for messages.
std::string grid_of(long long a, long long b, const char* noun) {
    return " (" + std::to_string(a) + " x " + std::to_string(b) + " " + noun + ")";
}
// Memory of a W x D height field's mesh (two triangles per cell; budget.cpp), and its share of
// the compiled tables and BVH.
double height_field_bytes(int width, int depth, bool smooth) {
    return tessellated_mesh_bytes(double(width) * depth, 2.0 * (width - 1) * (depth - 1), smooth);
}
double height_field_compiled_bytes(int width, int depth, bool smooth) {
    return mesh_compiled_bytes(2.0 * (width - 1) * (depth - 1), smooth);
}
Shape parse_height_field(const Fields& f) {
    const Walker& w = f.walker();
    const bool smooth = smooth_option(f);
    const auto image = f.find("image");
    const auto rows = f.find("heights");
    if (image && rows) w.fail(*rows, "give either \"image\" or \"heights\", not both");
    if (!image && !rows) w.fail(f.node(), "a height_field needs \"image\" (a file) or \"heights\" (rows of numbers)");
    std::vector<double> heights;
    int width = 0, depth = 0;
    if (image) {
        const std::string name = w.string(*image);
        if (name.empty()) w.fail(*image, "the image file name is empty");
        std::filesystem::path path(name);
        if (path.is_relative()) path = std::filesystem::path(w.source_name()).parent_path() / path;
        HeightImage img;
        try {
            const ImageSize size = read_image_size(path.string());
            if (size.width <= kMaxHeightFieldSide && size.height <= kMaxHeightFieldSide) {
                const double cells = double(size.width) * double(size.height);
                const double compiled = height_field_compiled_bytes(size.width, size.height, smooth);
                const std::string why = charge_memory(
                    height_image_bytes(cells, size.channels) + height_field_bytes(size.width, size.height, smooth) + compiled,
                    "this height field" + grid_of(size.width, size.height, "heights"), compiled);
                if (!why.empty()) w.fail(f.node(), why);
            }
            img = read_height_image(path.string(), kMaxHeightFieldSide);
        } catch (const ImageInputError& e) {
            w.fail(*image, "cannot load height map '" + name + "': " + e.what());
        } catch (const std::bad_alloc&) {
            w.fail(f.node(), "out of memory while reading height map '" + name + "'");
        }
        width = img.width, depth = img.height;
        if (width < 2 || depth < 2)
            w.fail(*image, "a height map needs at least 2 x 2 pixels, got " + std::to_string(width) + " x " + std::to_string(depth));
        // Bottom picture row first (z grows up the picture): the rows reversed in place.
        heights = std::move(img.values);
        for (int j = 0; j < depth / 2; ++j)
            std::swap_ranges(heights.begin() + static_cast<std::ptrdiff_t>(j) * width,
                             heights.begin() + static_cast<std::ptrdiff_t>(j + 1) * width,
                             heights.begin() + static_cast<std::ptrdiff_t>(depth - 1 - j) * width);
        for (std::size_t k = 0; k < heights.size(); ++k)
            if (!std::isfinite(heights[k]))
                w.fail(*image, "height map '" + name + "' has a pixel that is not finite (NaN or Inf)");
    } else {
        const std::vector<Node> r = w.array(*rows);
        if (r.size() < 2) w.fail(*rows, "\"heights\" needs at least 2 rows, got " + std::to_string(r.size()));
        if (r.size() > std::size_t{kMaxHeightFieldSide})
            w.fail(*rows, "\"heights\" may have at most " + std::to_string(kMaxHeightFieldSide) + " rows");
        depth = static_cast<int>(r.size());
        for (const Node& row : r) {
            const std::vector<Node> e = w.array(row);
            if (width == 0) {
                if (e.size() < 2) w.fail(row, "a row of \"heights\" needs at least 2 numbers, got " + std::to_string(e.size()));
                if (e.size() > std::size_t{kMaxHeightFieldSide})
                    w.fail(row, "a row of \"heights\" may have at most " + std::to_string(kMaxHeightFieldSide) + " numbers");
                width = static_cast<int>(e.size());
            } else if (e.size() != static_cast<std::size_t>(width)) {
                w.fail(row, "every row of \"heights\" needs " + std::to_string(width) + " numbers (as the first), got " +
                                std::to_string(e.size()));
            }
            for (const Node& h : e) heights.push_back(w.number(h));
        }
    }
    double water_level = -std::numeric_limits<double>::infinity();
    if (auto n = f.find("water_level")) water_level = w.number(*n);
    if (!image) {  // an image's grid was charged before it was read
        const double compiled = height_field_compiled_bytes(width, depth, smooth);
        const std::string why = charge_memory(height_field_bytes(width, depth, smooth) + compiled,
                                              "this height field" + grid_of(width, depth, "heights"), compiled);
        if (!why.empty()) w.fail(f.node(), why);
    }
    TessellatedMesh t;
    try {
        t = height_field_mesh(heights, width, depth, water_level, smooth);
    } catch (const std::bad_alloc&) {
        w.fail(f.node(), "out of memory while tessellating this height field" + grid_of(width, depth, "heights"));
    }
    if (t.faces.empty()) w.fail(f.find("water_level").value_or(f.node()), "the whole height field lies below water_level");
    return mesh_of(std::move(t));
}

// {"type": "bicubic_patch", "points": [16 x [x, y, z]], "subdivisions": [nu, nv] | "tolerance": e,
//  "smooth": bool (default true)}: a Bezier patch tessellated as tessellate.hpp describes; without
// either option the tolerance is 1e-3 of the control points' bounding-box diagonal.
inline constexpr int kMaxPatchCells = 1024;
Shape parse_bicubic_patch(const Fields& f) {
    const Walker& w = f.walker();
    const Node list = f.get("points");
    const std::vector<Node> pts = w.array(list);
    if (pts.size() != 16)
        w.fail(list, "a bicubic patch needs 16 control points (4 rows of 4), got " + std::to_string(pts.size()));
    PatchPoints p;
    for (std::size_t k = 0; k < 16; ++k) p[k] = w.vec3(pts[k]);
    const auto sub = f.find("subdivisions");
    const auto tol = f.find("tolerance");
    if (sub && tol) w.fail(*tol, "give either \"subdivisions\" or \"tolerance\", not both");
    std::array<int, 2> grid{};
    if (sub) {
        const std::vector<Node> e = w.array(*sub);
        if (e.size() != 2) w.fail(*sub, "\"subdivisions\" needs [nu, nv], got " + std::to_string(e.size()) + " numbers");
        for (int k = 0; k < 2; ++k) grid[k] = static_cast<int>(w.integer(e[k], 1, kMaxPatchCells, "a subdivision count"));
    } else {
        double tolerance;
        if (tol) {
            tolerance = w.at_least(*tol, 0.0, false, "tolerance");
        } else {
            Vec3d lo = p[0], hi = p[0];
            for (const Vec3d& q : p) {
                lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
                hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
            }
            const Vec3d d = hi - lo;
            tolerance = 1e-3 * std::sqrt(dot(d, d));
            if (!(tolerance > 0)) w.fail(list, "the 16 control points are all the same point");
        }
        try {
            grid = bezier_patch_grid(p, tolerance, kMaxPatchCells);
        } catch (const std::invalid_argument& e) {
            w.fail(tol ? *tol : list, e.what());
        }
    }
    bool smooth = true;
    if (auto n = f.find("smooth")) smooth = w.boolean(*n);
    const std::string cells = grid_of(grid[0], grid[1], "cells");
    const double compiled = mesh_compiled_bytes(2.0 * grid[0] * grid[1], smooth);
    const std::string why = charge_memory(
        tessellated_mesh_bytes(double(grid[0] + 1) * (grid[1] + 1), 2.0 * grid[0] * grid[1], smooth) + compiled,
        "this patch" + cells, compiled);
    if (!why.empty()) w.fail(f.node(), why);
    TessellatedMesh t;
    try {
        t = bezier_patch_mesh(p, grid[0], grid[1], smooth);
    } catch (const std::bad_alloc&) {
        w.fail(f.node(), "out of memory while tessellating this patch" + cells);
    }
    if (t.faces.empty()) w.fail(list, "the patch has no area (its control points are collinear or coincide)");
    return mesh_of(std::move(t));
}

// {"type": "quadric", "shape": NAME, "radii": [a, b, c] | r, "clip": {"min": [..], "max": [..]}}
// or {"type": "quadric", "shape": "raw", "coefficients": [10 numbers]} (src/geometry/quadric.hpp).
Shape parse_quadric(const Fields& f) {
    const Walker& w = f.walker();
    static const std::pair<std::string_view, QuadricShape> kShapes[] = {
        {"ellipsoid", QuadricShape::ellipsoid},
        {"cylinder", QuadricShape::cylinder},
        {"cone", QuadricShape::cone},
        {"paraboloid", QuadricShape::paraboloid},
        {"hyperbolic_paraboloid", QuadricShape::hyperbolic_paraboloid},
        {"hyperboloid", QuadricShape::hyperboloid},
        {"hyperboloid2", QuadricShape::hyperboloid2},
        {"raw", QuadricShape::raw},
    };
    QuadricDesc q;
    const Node shape = f.get("shape");
    const std::string name = w.string(shape);
    const auto it = std::find_if(std::begin(kShapes), std::end(kShapes), [&](const auto& e) { return e.first == name; });
    if (it == std::end(kShapes)) {
        std::vector<std::string_view> names;
        for (const auto& e : kShapes) names.push_back(e.first);
        w.fail(shape, "unknown quadric shape '" + shortened(name) + "'" + suggestion(name, names));
    }
    q.shape = it->second;
    if (q.shape == QuadricShape::raw) {
        if (auto r = f.find("radii")) w.fail(*r, "a raw quadric takes \"coefficients\", not \"radii\"");
        const Node list = f.get("coefficients");
        const std::vector<Node> c = w.array(list);
        if (c.size() != 10) w.fail(list, "a raw quadric needs 10 coefficients [xx, yy, zz, xy, xz, yz, x, y, z, k], got " + std::to_string(c.size()));
        bool all_zero = true;
        for (std::size_t i = 0; i < 10; ++i) all_zero = (q.coefficients[i] = w.number(c[i])) == 0 && all_zero;
        if (all_zero) w.fail(list, "quadric coefficients must not all be 0");
    } else {
        if (auto c = f.find("coefficients")) w.fail(*c, "only shape \"raw\" takes \"coefficients\"; named shapes take \"radii\"");
        const Node r = f.get("radii");
        if (r->isNumeric()) {
            const double v = w.at_least(r, 0.0, false, "radius");
            q.radii = {v, v, v};
        } else {
            q.radii = w.vec3(r);
            for (const Node& e : w.array(r)) w.at_least(e, 0.0, false, "each radius");
        }
    }
    if (auto clip = f.find("clip")) {
        const Fields cf(w, *clip, {"min", "max"}, "a clip box");
        q.clipped = true;
        q.clip_min = w.vec3(cf.get("min"));
        q.clip_max = w.vec3(cf.get("max"));
        if (!(q.clip_min.x < q.clip_max.x && q.clip_min.y < q.clip_max.y && q.clip_min.z < q.clip_max.z))
            w.fail(*clip, "clip box needs min < max on every axis");
    }
    return q;
}

// {"type": "torus", "major": R, "minor": r}: about the object's y axis, 0 < r < R.
Shape parse_torus(const Fields& f) {
    const Walker& w = f.walker();
    TorusDesc t;
    t.major = w.at_least(f.get("major"), 0.0, false, "major radius");
    const Node minor = f.get("minor");
    t.minor = w.at_least(minor, 0.0, false, "minor radius");
    if (!(t.minor < t.major))
        w.fail(minor, "minor radius must be smaller than the major radius (spindle and horn tori are not supported), got " +
                          w.literal(minor));
    return t;
}

// {"type": "polygon", "vertices": [[x, y, z], ...]} (one loop) or {"type": "polygon", "loops":
// [[[x, y, z], ...], ...]}: a planar polygon filled by the even-odd rule (a loop inside another
// is a hole). Checked here, in object space (make_polygon: at least 3 vertices per loop, a first
// loop with area, coplanar vertices), so an error points at the loop or vertex. An invertible
// transform keeps all three up to rounding; should an extreme non-uniform scale push a vertex
// past the coplanarity tolerance, compiling the scene reports it at the object.
Shape parse_polygon(const Fields& f) {
    const Walker& w = f.walker();
    const auto loops_node = f.find("loops");
    if (loops_node && f.find("vertices")) w.fail(*loops_node, "a polygon takes \"vertices\" (one loop) or \"loops\", not both");
    const Node where = loops_node ? *loops_node : f.get("vertices");
    std::vector<Node> loop_nodes = loops_node ? w.array(where) : std::vector<Node>{where};
    if (loop_nodes.empty()) w.fail(where, "a polygon needs at least one loop");
    PolygonDesc p;
    std::vector<std::vector<Node>> vertex_nodes;
    for (const Node& loop : loop_nodes) {
        vertex_nodes.push_back(w.array(loop));
        p.loops.emplace_back();
        for (const Node& v : vertex_nodes.back()) p.loops.back().push_back(w.vec3(v));
    }
    try {
        make_polygon(p.loops, Affine3::identity());
    } catch (const PolygonError& e) {
        const Node& loop = loop_nodes[e.loop < loop_nodes.size() ? e.loop : 0];
        const std::vector<Node>& vs = vertex_nodes[e.loop < vertex_nodes.size() ? e.loop : 0];
        w.fail(e.vertex < vs.size() ? vs[e.vertex] : loop, e.what());
    }
    return p;
}

// The two numbers of [a, b] (profile points, height ranges); `shape` names them in the error,
// e.g. "a profile vertex is [x, z]". The nodes come back for errors about one of them.
std::pair<Node, Node> two_numbers(const Walker& w, const Node& n, const std::string& shape) {
    const std::vector<Node> e = w.array(n);
    if (e.size() != 2) w.fail(n, shape + ", 2 numbers, got " + std::to_string(e.size()));
    w.number(e[0]), w.number(e[1]);
    return {e[0], e[1]};
}

// {"type": "prism", "profile": [[x, z], ...] (one loop) or "loops": [[[x, z], ...], ...],
// "height": [y_lo, y_hi]}: the profile (in the object's xz plane, even-odd filled) swept along
// y from y_lo to y_hi, a closed solid (walls and caps).
Shape parse_prism(const Fields& f) {
    const Walker& w = f.walker();
    const auto loops_node = f.find("loops");
    if (loops_node && f.find("profile")) w.fail(*loops_node, "a prism takes \"profile\" (one loop) or \"loops\", not both");
    const Node where = loops_node ? *loops_node : f.get("profile");
    const std::vector<Node> loop_nodes = loops_node ? w.array(where) : std::vector<Node>{where};
    if (loop_nodes.empty()) w.fail(where, "a prism needs at least one profile loop");
    PrismDesc p;
    for (const Node& loop : loop_nodes) {
        const std::vector<Node> vertices = w.array(loop);
        if (vertices.size() < 3)
            w.fail(loop, "a prism profile loop needs at least 3 vertices, got " + std::to_string(vertices.size()));
        p.loops.emplace_back();
        for (const Node& v : vertices) {
            const auto [x, z] = two_numbers(w, v, "a profile vertex is [x, z]");
            p.loops.back().push_back({w.number(x), w.number(z)});
        }
    }
    const Node height = f.get("height");
    const auto [lo, hi] = two_numbers(w, height, "height is [y_lo, y_hi]");
    p.y_lo = w.number(lo);
    p.y_hi = w.number(hi);
    if (!(p.y_lo < p.y_hi)) w.fail(height, "height needs y_lo < y_hi, got " + w.literal(height));
    try {
        make_prism(p.loops, p.y_lo, p.y_hi, Affine3::identity());
    } catch (const std::invalid_argument& e) {
        w.fail(where, e.what());
    }
    return p;
}

// {"type": "lathe", "profile": [[r, y], ...]}: the polyline of (radius, height) points, at least
// 2, r >= 0, turned about the object's y axis.
Shape parse_lathe(const Fields& f) {
    const Walker& w = f.walker();
    const Node list = f.get("profile");
    const std::vector<Node> points = w.array(list);
    if (points.size() < 2) w.fail(list, "a lathe profile needs at least 2 points, got " + std::to_string(points.size()));
    LatheDesc l;
    for (const Node& p : points) {
        const auto [r_node, y_node] = two_numbers(w, p, "a lathe profile point is [r, y]");
        const double r = w.number(r_node);
        if (r < 0) w.fail(r_node, "a lathe radius must be >= 0, got " + w.literal(r_node));
        l.profile.push_back({r, w.number(y_node)});
    }
    try {
        make_lathe(l.profile, Affine3::identity());
    } catch (const std::invalid_argument& e) {
        w.fail(list, e.what());
    }
    return l;
}

// "transform": a list of steps applied in order, each an object with one key:
// {"translate": [x, y, z]}, {"rotate": [degrees about x, y, z]} (x first, then y, then z),
// {"rotate": {"axis": [x, y, z], "angle": degrees}}, {"scale": [sx, sy, sz]} or {"scale": s},
// {"matrix": [12 numbers]} (3x4 row-major: rows of the linear part with the translation last).
bool within_float_range(const Affine3& a) {
    for (const auto& row : a.m)
        for (double v : row)
            if (!(std::abs(v) <= kFloatMax)) return false;
    return true;
}

Affine3 parse_transform(const Walker& w, const Node& list) {
    static const std::vector<std::string_view> kSteps = {"translate", "rotate", "scale", "matrix"};
    Affine3 m = Affine3::identity();
    for (const Node& step : w.array(list)) {
        if (!step->isObject() || step->size() != 1)
            w.fail(step, "a transform step is an object with exactly one key: translate, rotate, scale or matrix");
        const auto members = members_in_file_order(step);
        const auto& [key, v] = members.front();
        Affine3 s;
        if (key == "translate") {
            s = Affine3::translate(w.vec3(v));
        } else if (key == "rotate") {
            if (v->isObject()) {
                const Fields rf(w, v, {"axis", "angle"}, "a rotation");
                const Vec3d axis = w.direction(rf.get("axis"), "rotation axis");
                s = Affine3::rotate(axis, w.number(rf.get("angle")));
            } else {
                s = Affine3::rotate_xyz(w.vec3(v));
            }
        } else if (key == "scale") {
            if (v->isNumeric()) {
                const double k = w.number(v);
                s = Affine3::scale({k, k, k});
            } else {
                s = Affine3::scale(w.vec3(v));
            }
        } else if (key == "matrix") {
            const std::vector<Node> e = w.array(v);
            if (e.size() != 12) w.fail(v, "a matrix step needs 12 numbers (3 rows of 4), got " + std::to_string(e.size()));
            std::array<double, 12> a{};
            for (std::size_t i = 0; i < 12; ++i) a[i] = w.number(e[i]);
            s = Affine3::from_rows(a);
        } else {
            w.fail_at(w.key_offset(*v), v.path, "unknown transform step '" + shortened(key) + "'" + suggestion(key, kSteps));
        }
        if (!s.invertible()) w.fail(v, "transform step '" + key + "' is singular (e.g. a zero scale)");
        m = then(m, s);
        // The kernels see the composed matrix and its inverse in float: both must fit.
        if (!within_float_range(m) || (m.invertible() && !within_float_range(m.inverse())))
            w.fail(v, "the transform composed up to this step overflows the 32-bit float range "
                      "(an entry of its matrix or of its inverse is over 3.4e38)");
    }
    if (!m.invertible()) w.fail(list, "the composed transform is singular or too ill-conditioned");
    return m;
}

// The "type" member of an object or light, matched against a table of type names.
template <class Table>
const auto& lookup_type(const Walker& w, const Node& node, const Table& table, const char* what) {
    if (!node->isObject()) w.fail(node, std::string("expected ") + what + " (a JSON object), got " + type_name(*node));
    const Json::Value* t = find_member(*node, "type");
    if (t == nullptr) {
        // A misspelt "type" is reported as such, not as a missing key.
        for (const auto& [key, member] : members_in_file_order(node))
            if (!suggestion(key, std::vector<std::string_view>{"type"}).empty())
                w.fail_at(w.key_offset(*member), member.path, "unknown key '" + shortened(key) + "', did you mean 'type'?");
        w.fail(node, std::string("missing required key 'type' of the ") + what);
    }
    const Node type_node{t, member_path(node.path, "type")};
    const std::string name = w.string(type_node);
    std::vector<std::string_view> names;
    for (const auto& row : table) {
        if (row.name == name) return row;
        names.push_back(row.name);
    }
    std::string known;
    for (std::string_view n : names) known += (known.empty() ? "'" : ", '") + std::string(n) + "'";
    w.fail(type_node, "unknown " + std::string(what) + " type '" + shortened(name) + "'" + suggestion(name, names) +
                          " (known: " + known + ")");
}

struct ObjectParser {
    std::string_view name;                // the "type" value
    std::vector<std::string_view> keys;   // every key the object accepts
    Shape (*parse)(const Fields&);
};

// {"type": "box", "min": [x, y, z], "max": [x, y, z]}: min < max on every axis.
Shape parse_box(const Fields& f) {
    const Walker& w = f.walker();
    BoxDesc b;
    b.min = w.vec3(f.get("min"));
    const Node hi = f.get("max");
    b.max = w.vec3(hi);
    if (!(b.min.x < b.max.x && b.min.y < b.max.y && b.min.z < b.max.z))
        w.fail(hi, "a box needs min < max on every axis");
    return b;
}

// {"type": "blob", "threshold": T, "components": [{"center": [..], "radius": r, "strength": s}, ...]}
Shape parse_blob(const Fields& f) {
    const Walker& w = f.walker();
    BlobDesc b;
    b.threshold = w.at_least(f.get("threshold"), 0.0, false, "threshold");
    const Node list = f.get("components");
    const std::vector<Node> comps = w.array(list);
    if (comps.empty() || comps.size() > std::size_t{kMaxBlobComponents})
        w.fail(list, "a blob needs 1 to " + std::to_string(kMaxBlobComponents) + " components, got " +
                         std::to_string(comps.size()));
    bool positive = false;
    for (const Node& c : comps) {
        const Fields cf(w, c, {"center", "radius", "strength"}, "a blob component");
        BlobComponent k;
        k.center = w.vec3(cf.get("center"));
        k.radius = w.at_least(cf.get("radius"), 0.0, false, "radius");
        if (auto s = cf.find("strength")) {
            k.strength = w.number(*s);
            if (k.strength == 0) w.fail(*s, "a component's strength must not be 0");
        }
        positive = positive || k.strength > 0;
        b.components.push_back(k);
    }
    if (!positive) w.fail(list, "a blob needs at least one component with strength > 0 (the others only subtract)");
    return b;
}

Shape parse_csg(const Fields& f);

// The types a CSG solid is made of; they take no material (the CSG object's is used).
const ObjectParser kCsgChildTypes[] = {
    {"sphere", {"type", "center", "radius", "transform"}, parse_sphere},
    {"quadric", {"type", "shape", "radii", "coefficients", "transform"}, parse_quadric},
    {"plane", {"type", "point", "normal", "transform"}, parse_plane},
    {"box", {"type", "min", "max", "transform"}, parse_box},
    {"torus", {"type", "major", "minor", "transform"}, parse_torus},
    {"csg", {"type", "operation", "children", "transform"}, parse_csg},
};

// {"type": "csg", "operation": "union" | "merge" | "intersection" | "difference", "children": [...]}
Shape parse_csg(const Fields& f) {
    const Walker& w = f.walker();
    const Node opn = f.get("operation");
    const std::string op = w.string(opn);
    static const std::pair<std::string_view, CsgOp> kOps[] = {{"union", CsgOp::union_},
                                                              {"merge", CsgOp::union_},
                                                              {"intersection", CsgOp::intersection},
                                                              {"difference", CsgOp::difference}};
    const auto it = std::find_if(std::begin(kOps), std::end(kOps), [&](const auto& e) { return e.first == op; });
    if (it == std::end(kOps)) {
        std::vector<std::string_view> names;
        for (const auto& e : kOps) names.push_back(e.first);
        w.fail(opn, "unknown csg operation '" + shortened(op) + "'" + suggestion(op, names) +
                        " (known: 'union', 'merge', 'intersection', 'difference')");
    }
    CsgDesc c;
    c.op = it->second;
    const Node list = f.get("children");
    const std::vector<Node> children = w.array(list);
    const std::size_t least = c.op == CsgOp::difference ? 2 : 1;
    if (children.size() < least)
        w.fail(list, "a csg " + op + " needs at least " + std::to_string(least) + " children, got " +
                         std::to_string(children.size()));
    for (const Node& child : children) {
        if (child->isObject() && child->isMember("material"))
            w.fail(Node{&(*child)["material"], member_path(child.path, "material")},
                   "csg children take the csg object's material; give \"material\" on the csg object only");
        const ObjectParser& type = lookup_type(w, child, kCsgChildTypes, "csg child");
        const Fields cf(w, child, type.keys, "a csg child");
        ObjectDesc o;
        o.where = w.source().at(static_cast<std::size_t>(child->getOffsetStart()), child.path);
        o.shape = type.parse(cf);
        if (auto t = cf.find("transform")) {
            o.transform = parse_transform(w, *t);
            o.transformed = true;
        }
        c.children.push_back(std::move(o));
    }
    return c;
}

const ObjectParser kObjectTypes[] = {
    {"sphere", {"type", "material", "center", "radius", "transform"}, parse_sphere},
    {"plane", {"type", "material", "point", "normal", "transform"}, parse_plane},
    {"triangle", {"type", "material", "vertices", "transform"}, parse_triangle},
    {"triangles", {"type", "material", "vertices", "faces", "normals", "smooth", "transform"}, parse_triangles},
    {"mesh", {"type", "material", "file", "smooth", "transform"}, parse_mesh},
    {"height_field", {"type", "material", "image", "heights", "smooth", "water_level", "transform"}, parse_height_field},
    {"bicubic_patch", {"type", "material", "points", "subdivisions", "tolerance", "smooth", "transform"}, parse_bicubic_patch},
    {"quadric", {"type", "material", "shape", "radii", "coefficients", "clip", "transform"}, parse_quadric},
    {"torus", {"type", "material", "major", "minor", "transform"}, parse_torus},
    {"polygon", {"type", "material", "vertices", "loops", "transform"}, parse_polygon},
    {"prism", {"type", "material", "profile", "loops", "height", "transform"}, parse_prism},
    {"lathe", {"type", "material", "profile", "transform"}, parse_lathe},
    {"box", {"type", "material", "min", "max", "transform"}, parse_box},
    {"csg", {"type", "material", "operation", "children", "transform"}, parse_csg},
    {"blob", {"type", "material", "threshold", "components", "transform"}, parse_blob},
};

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
    const ObjectParser& type = lookup_type(w, node, kObjectTypes, "object");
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
