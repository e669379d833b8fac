// src/scene/scene_error.hpp — the one exception type for bad scene input.
//
// DESIGN.md §4 (errors): bad input gives one clear line naming the file, line and column and the
// JSON path of the offending value, in the compiler-style form editors and terminals understand:
//   FILE:LINE:COLUMN: error: MESSAGE (at JSON.PATH)
// JSON syntax errors have a position but no value to name, so no "(at ...)" part; a file that
// cannot be read has no position at all: `FILE: error: cannot open scene file: REASON`.
// The parts are also kept separately so callers (the CLI, tests) need not re-parse what().
#pragma once

#include <stdexcept>
#include <string>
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

// The JSON path as printed in messages: the top-level object has no path of its own.
inline std::string display_path(const std::string& path) { return path.empty() ? "top level" : path; }

inline std::string format_scene_error(const std::string& file, SceneErrorKind kind, const SourceLocation& where,
                                      const std::string& message) {
    if (kind == SceneErrorKind::io) return file + ": error: " + message;
    std::string out = file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) +
                      ": error: " + message;
    if (kind == SceneErrorKind::invalid) out += " (at " + display_path(where.path) + ")";
    return out;
}

class SceneError : public std::runtime_error {
public:
    SceneError(std::string file, SceneErrorKind kind, SourceLocation where, std::string message)
        : std::runtime_error(format_scene_error(file, kind, where, message)),
          file_(std::move(file)), kind_(kind), where_(std::move(where)), message_(std::move(message)) {}

    const std::string& file() const noexcept { return file_; }
    SceneErrorKind kind() const noexcept { return kind_; }
    const SourceLocation& where() const noexcept { return where_; }
    const std::string& message() const noexcept { return message_; }  // without file and position

private:
    std::string file_;
    SceneErrorKind kind_;
    SourceLocation where_;
    std::string message_;
};

}  // namespace lanecast::scene
