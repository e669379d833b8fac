// SPDX-License-Identifier: Apache-2.0
// src/scene/json_walker.hpp — the generic walk over a JsonCpp value tree: positions, typed values, keys.
//
// Source maps byte offsets of the scene text to 1-based line and column (code points). Node is
// a value and its JSON path; Walker reads typed values from nodes (numbers in float range,
// integers, vectors, colours, directions, bounded reals), failing with a SceneError at the
// node's position. Fields is an object node whose keys have been checked against the keys its
// parser accepts (an unknown key gets a "did you mean", src/scene/suggest.hpp). lookup_type()
// picks a row of a type table by the "type" member; parse_transform() reads a "transform".
// Used by the loader (src/scene/load_scene.cpp) and the shapes' parsers (src/shapes/*_format.cpp),
// all in the JSON component.
#pragma once

#include "soa/transform.hpp"
#include "src/scene/description.hpp"
#include "src/scene/scene_error.hpp"
#include "src/scene/suggest.hpp"
#include "src/scene/value_checks.hpp"

#include <json/json.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lanecast::scene {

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
inline const Json::Value* find_member(const Json::Value& object, std::string_view key) {
    return object.find(key.data(), key.data() + key.size());
}

inline const char* type_name(const Json::Value& v) {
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

    // The scene's materials, once read (object and CSG child parsers name them).
    void set_materials(const std::vector<MaterialDesc>* materials) noexcept { materials_ = materials; }
    // The index of the material a string value names; fails at the value with the known names.
    std::int32_t material_index(const Node& n, std::string& name) const {
        name = string(n);
        static const std::vector<MaterialDesc> none;
        const std::vector<MaterialDesc>& all = materials_ ? *materials_ : none;
        const auto it = std::find_if(all.begin(), all.end(), [&](const MaterialDesc& m) { return m.name == name; });
        if (it == all.end()) {
            std::vector<std::string> names;
            for (const MaterialDesc& m : all) names.push_back(m.name);
            fail(n, "unknown material '" + shortened(name) + "'" + suggestion(name, names));
        }
        return static_cast<std::int32_t>(it - all.begin());
    }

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
    const std::vector<MaterialDesc>* materials_ = nullptr;
};

// An object's members in the order they appear in the file (JsonCpp keeps them sorted by key).
inline std::vector<std::pair<std::string, Node>> members_in_file_order(const Node& object) {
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


// "transform": a list of steps applied in order, each an object with one key:
// {"translate": [x, y, z]}, {"rotate": [degrees about x, y, z]} (x first, then y, then z),
// {"rotate": {"axis": [x, y, z], "angle": degrees}}, {"scale": [sx, sy, sz]} or {"scale": s},
// {"matrix": [12 numbers]} (3x4 row-major: rows of the linear part with the translation last).
inline bool within_float_range(const Affine3& a) {
    for (const auto& row : a.m)
        for (double v : row)
            if (!(std::abs(v) <= kFloatMax)) return false;
    return true;
}

inline Affine3 parse_transform(const Walker& w, const Node& list) {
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

// The two numbers of [a, b] (profile points, height ranges); `shape` names them in the error,
// e.g. "a profile vertex is [x, z]". The nodes come back for errors about one of them.
inline std::pair<Node, Node> two_numbers(const Walker& w, const Node& n, const std::string& shape) {
    const std::vector<Node> e = w.array(n);
    if (e.size() != 2) w.fail(n, shape + ", 2 numbers, got " + std::to_string(e.size()));
    w.number(e[0]), w.number(e[1]);
    return {e[0], e[1]};
}

}  // namespace lanecast::scene
