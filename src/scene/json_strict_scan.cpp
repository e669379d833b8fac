// SPDX-License-Identifier: Apache-2.0
// src/scene/json_strict_scan.cpp — the strict pre-pass over the scene text (scene_sections.hpp).
#include "src/scene/scene_sections.hpp"

#include "src/scene/json_walker.hpp"
#include "src/scene/suggest.hpp"
#include "src/scene/value_checks.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace lanecast::scene {

namespace {

// What JsonCpp lets through although RFC 8259 forbids it, refused before JsonCpp sees the text,
// each at the offending character: a number that does not match RFC 8259 section 6,
//   -? (0 | [1-9][0-9]*) (\.[0-9]+)? ([eE][+-]?[0-9]+)?
// (JsonCpp takes "+1", "01", "1.", "1.e3", "-" and calls "1e" not finite); a NUL byte anywhere
// (JsonCpp stops reading at one, so text after it was silently ignored); a raw control character
// U+0000-U+001F inside a string (section 7: they must be escaped); and nesting deeper than
// kMaxJsonNesting, reported at the bracket that goes past it (JsonCpp's own stack limit throws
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
                if (++depth_ > kMaxJsonNesting)
                    fail(i_, "arrays and objects are nested more than " + std::to_string(kMaxJsonNesting) + " deep");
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

}  // namespace

void strict_json_scan(const Source& src) { StrictJsonScan(src).run(); }

}  // namespace lanecast::scene
