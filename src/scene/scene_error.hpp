// SPDX-License-Identifier: Apache-2.0
// src/scene/scene_error.hpp — the one exception type for bad scene input.
//
// docs/design.md, "Errors and outputs": bad input gives one clear line naming the file, line and column and the
// JSON path of the offending value, in the compiler-style form editors and terminals understand:
//   FILE:LINE:COLUMN: error: MESSAGE (at JSON.PATH)
// JSON syntax errors have a position but no value to name, so no "(at ...)" part; a file that
// cannot be read has no position at all: `FILE: error: cannot open scene file: REASON`.
// The parts are also kept separately so callers (the CLI, tests) need not re-parse what().
//
// what() is always exactly one line of printable text: names from the scene (keys, material
// names, the file name itself) may hold newlines, escape codes or NUL, and printed raw they could
// forge a second "FILE:1:1: error:" line, drive the terminal or cut the message short. So
// format_scene_error escapes every byte below 0x20 and 0x7F (\n, \r, \t, else \u00XX) and every
// byte that is not part of valid UTF-8 (\xNN); valid UTF-8 text passes unchanged.
#pragma once

#include "lanecast/types.hpp"

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace lanecast::scene {

// Where a value sits in the scene text. line and column are 1-based (column counts Unicode
// code points from the start of the line). path is the value's JSON path, e.g.
// "objects[3].radius"; empty for the top-level object.
struct SourceLocation {
    int line = 0;
    int column = 0;
    std::string path;
};

enum class SceneErrorKind {
    io,       // the file could not be read: no position
    syntax,   // not valid JSON (as configured: comments allowed, no duplicate keys): a position
    invalid,  // valid JSON that is not a valid scene: a position and the value's JSON path
};

// `text` with control characters and invalid UTF-8 escaped, as described above.
inline std::string printable(std::string_view text) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out;
    out.reserve(text.size());
    std::size_t i = 0;
    while (i < text.size()) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x20 || c == 0x7F) {
            if (c == '\n') out += "\\n";
            else if (c == '\r') out += "\\r";
            else if (c == '\t') out += "\\t";
            else out += std::string("\\u00") + kHex[c >> 4] + kHex[c & 0xF];
            ++i;
            continue;
        }
        if (c < 0x80) {
            out += static_cast<char>(c);
            ++i;
            continue;
        }
        // A UTF-8 sequence (RFC 3629): lead byte, length, and the range of the first
        // continuation byte, which excludes overlong forms, surrogates and values past U+10FFFF.
        std::size_t length = 0;
        unsigned char lo = 0x80, hi = 0xBF;
        if (c >= 0xC2 && c <= 0xDF) length = 2;
        else if (c >= 0xE0 && c <= 0xEF) length = 3, lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
        else if (c >= 0xF0 && c <= 0xF4) length = 4, lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
        bool valid = length != 0 && i + length <= text.size();
        for (std::size_t k = 1; valid && k < length; ++k) {
            const auto d = static_cast<unsigned char>(text[i + k]);
            valid = k == 1 ? (d >= lo && d <= hi) : (d >= 0x80 && d <= 0xBF);
        }
        if (valid) {
            out.append(text.substr(i, length));
            i += length;
        } else {
            out += std::string("\\x") + kHex[c >> 4] + kHex[c & 0xF];
            ++i;
        }
    }
    return out;
}

// The JSON path as printed in messages: the top-level object has no path of its own.
inline std::string display_path(const std::string& path) { return path.empty() ? "top level" : path; }

inline std::string format_scene_error(const std::string& file, SceneErrorKind kind, const SourceLocation& where,
                                      const std::string& message) {
    if (kind == SceneErrorKind::io) return printable(file) + ": error: " + printable(message);
    // A scene built in code (lanecast::Scene) has no text, so no line: "SCENE: error: ...".
    std::string out = where.line == 0 ? printable(file) + ": error: " + printable(message)
                                      : printable(file) + ":" + std::to_string(where.line) + ":" +
                                            std::to_string(where.column) + ": error: " + printable(message);
    if (kind == SceneErrorKind::invalid) out += " (at " + printable(display_path(where.path)) + ")";
    return out;
}

// The public lanecast::Error (lanecast/types.hpp) with the position kept as a SourceLocation.
class SceneError : public Error {
public:
    SceneError(std::string file, SceneErrorKind kind, SourceLocation where, std::string message)
        : Error(public_kind(kind), file, where.line, where.column, where.path, message,
                format_scene_error(file, kind, where, message)),
          kind_(kind), where_(std::move(where)) {}

    SceneErrorKind kind() const noexcept { return kind_; }
    const SourceLocation& where() const noexcept { return where_; }

private:
    static Error::Kind public_kind(SceneErrorKind k) noexcept {
        return k == SceneErrorKind::io ? Error::Kind::io : k == SceneErrorKind::syntax ? Error::Kind::syntax : Error::Kind::invalid;
    }
    SceneErrorKind kind_;
    SourceLocation where_;
};

}  // namespace lanecast::scene
