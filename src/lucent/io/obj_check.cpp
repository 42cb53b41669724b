// SPDX-License-Identifier: MIT
// The OBJ check: lines split as tinyobjloader splits them (\n, \r\n or \r; words by spaces and
// tabs), each v, vt, vn and f line read in full, face indices resolved as OBJ defines them.
#include "lucent/io/obj_check.h"

#include <vector>

#include <fmt/format.h>

#include "lucent/core/error.h"
#include "lucent/io/number_words.h"

namespace lucent {
namespace {

std::vector<std::string_view> split(std::string_view line) {
    std::vector<std::string_view> words;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) words.push_back(line.substr(start, i - start));
    }
    return words;
}

class ObjChecker {
public:
    ObjChecker(std::string_view text, const std::string& path) : m_text(text), m_path(path) {}

    ObjCounts run() {
        size_t pos = 0;
        while (pos < m_text.size()) {
            size_t end = m_text.find_first_of("\r\n", pos);
            if (end == std::string_view::npos) end = m_text.size();
            std::string_view line = m_text.substr(pos, end - pos);
            pos = end + 1;
            if (end + 1 < m_text.size() && m_text[end] == '\r' && m_text[end + 1] == '\n') ++pos;
            ++m_line;
            // tinyobjloader reads each line as a C string: it ends at a NUL byte.
            line = line.substr(0, line.find('\0'));
            check_line(line);
        }
        // Positive indices may refer forward; they are checked against the whole file's counts.
        const uint64_t totals[3] = {m_counts.positions, m_counts.uvs, m_counts.normals};
        for (int kind = 0; kind < 3; ++kind)
            if (m_largest[kind].index > totals[kind])
                throw Error(SourceLoc{m_path, m_largest[kind].line, 0},
                            fmt::format("face refers to {} {}, but the file has {}",
                                        kNames[kind], m_largest[kind].index,
                                        count_of(totals[kind], kind)));
        return m_counts;
    }

private:
    static constexpr const char* kNames[3] = {"vertex", "uv (vt)", "normal (vn)"};
    static constexpr const char* kPlurals[3] = {"vertices", "uvs (vt)", "normals (vn)"};

    static std::string count_of(uint64_t n, int kind) {
        return n == 1 ? fmt::format("1 {}", kNames[kind]) : fmt::format("{} {}", n, kPlurals[kind]);
    }

    [[noreturn]] void fail(const std::string& message) const {
        throw Error(SourceLoc{m_path, m_line, 0}, message);
    }

    void check_line(std::string_view line) {
        std::vector<std::string_view> words = split(line.substr(0, line.find('#')));
        if (words.empty()) return;
        std::string_view key = words[0];
        words.erase(words.begin());
        if (key == "v") {
            numbers(words, 3, 7, "v takes x y z (then optionally w, or r g b)");
            ++m_counts.positions;
        } else if (key == "vt") {
            numbers(words, 1, 3, "vt takes u (then optionally v and w)");
            ++m_counts.uvs;
        } else if (key == "vn") {
            numbers(words, 3, 3, "vn takes x y z");
            ++m_counts.normals;
        } else if (key == "f") {
            face(words);
        }
    }

    void numbers(const std::vector<std::string_view>& words, size_t least, size_t most,
                 const char* usage) const {
        if (words.size() < least)
            fail(fmt::format("{}: {} {} missing", usage, least - words.size(),
                             least - words.size() == 1 ? "number is" : "numbers are"));
        if (words.size() > most)
            fail(fmt::format("{}: too many numbers ('{}' is one too many)", usage,
                             shown_word(words[most])));
        for (std::string_view w : words) coordinate(w);
    }

    void coordinate(std::string_view word) const {
        double value;
        WordNumber r = read_float_word(word, &value);
        if (r == WordNumber::NotANumber) fail(fmt::format("'{}' is not a number", shown_word(word)));
        if (r == WordNumber::NotFinite)
            fail(fmt::format("'{}' is not a finite number", shown_word(word)));
    }

    void face(const std::vector<std::string_view>& corners) {
        if (corners.size() < 3)
            fail(fmt::format("a face needs at least 3 vertices, got {}", corners.size()));
        for (std::string_view corner : corners) {
            // v, v/vt, v//vn or v/vt/vn.
            std::string_view parts[3];
            size_t n = 0, start = 0;
            for (size_t i = 0; i <= corner.size(); ++i) {
                if (i < corner.size() && corner[i] != '/') continue;
                if (n == 3) fail(fmt::format("'{}' is not a face corner (v/vt/vn)", shown_word(corner)));
                parts[n++] = corner.substr(start, i - start);
                start = i + 1;
            }
            for (size_t kind = 0; kind < n; ++kind) {
                // An empty uv between two slashes (v//vn) means none; any other empty part is an
                // index left out.
                if (parts[kind].empty() && kind == 1 && n == 3) continue;
                index(parts[kind], static_cast<int>(kind), corner);
            }
        }
        m_counts.corners += corners.size();
        m_counts.triangles += corners.size() - 2;
    }

    void index(std::string_view word, int kind, std::string_view corner) {
        const uint64_t so_far[3] = {m_counts.positions, m_counts.uvs, m_counts.normals};
        int64_t value = 0;
        if (!read_integer_word(word, &value))
            fail(fmt::format("'{}' in the face corner '{}' is not a {} index", shown_word(word),
                             shown_word(corner), kNames[kind]));
        if (value == 0)
            fail(fmt::format("face refers to {} 0, but OBJ counts from 1", kNames[kind]));
        if (value < 0) {
            // Relative: -1 is the latest one defined above this line.
            if (uint64_t(-(value + 1)) >= so_far[kind])
                fail(fmt::format("face refers to {} {}, but only {} come before this line",
                                 kNames[kind], value, count_of(so_far[kind], kind)));
            return;
        }
        if (uint64_t(value) > m_largest[kind].index) m_largest[kind] = {uint64_t(value), m_line};
    }

    struct Largest {
        uint64_t index = 0;
        int line = 0;
    };

    std::string_view m_text;
    const std::string& m_path;
    int m_line = 0;
    ObjCounts m_counts;
    Largest m_largest[3];  ///< The largest positive index of each kind, and where it is.
};

}  // namespace

ObjCounts check_obj(std::string_view text, const std::string& path) {
    return ObjChecker(text, path).run();
}

}  // namespace lucent
