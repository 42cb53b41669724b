// SPDX-License-Identifier: MIT
// The OBJ check: lines split as tinyobjloader splits them (\n, \r\n or \r; words by spaces and
// tabs), each v, vt, vn and f line read in full, face indices resolved as OBJ defines them.
#include "lucent/io/obj_check.h"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "lucent/core/error.h"
#include "lucent/core/parallel.h"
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

// A relative (negative) index that reaches before its chunk: whether the vertices before the
// chunk are enough is known only once the chunks before are counted.
struct Pending {
    int line;          ///< In the chunk, from 1.
    int kind;          ///< 0 position, 1 uv, 2 normal
    int64_t value;     ///< The index, below zero.
    uint64_t so_far;   ///< Of its kind, in the chunk above the line.
};

struct Largest {
    uint64_t index = 0;
    int line = 0;
};

/// What checking one chunk of lines found: its counts, lines, largest positive indices, the
/// relative indices left to check, and the first error (its line in the chunk, 0 if none).
struct ChunkCheck {
    ObjCounts counts;
    int lines = 0;
    Largest largest[3];
    std::vector<Pending> pending;
    int error_line = 0;
    std::string error;
};

class ObjChecker {
public:
    ObjChecker(std::string_view text, const std::string& path) : m_text(text), m_path(path) {}

    /// Checks the chunk's lines on their own; stops at the first error, which it records.
    ChunkCheck check_chunk() {
        ChunkCheck out;
        try {
            read_lines();
        } catch (const Error& e) {
            out.error_line = e.loc().line;
            out.error = e.message();
        }
        out.counts = m_counts;
        out.lines = m_line;
        for (int k = 0; k < 3; ++k) out.largest[k] = m_largest[k];
        out.pending = std::move(m_pending);
        return out;
    }

    static constexpr const char* kNames[3] = {"vertex", "uv (vt)", "normal (vn)"};
    static constexpr const char* kPlurals[3] = {"vertices", "uvs (vt)", "normals (vn)"};

    static std::string count_of(uint64_t n, int kind) {
        return n == 1 ? fmt::format("1 {}", kNames[kind]) : fmt::format("{} {}", n, kPlurals[kind]);
    }

private:
    void read_lines() {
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
        } else if (key == "usemtl" || key == "mtllib") {
            m_counts.materials = true;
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
            // Relative: -1 is the latest one defined above this line. One that reaches above
            // the chunk waits for the counts of the chunks before.
            if (uint64_t(-(value + 1)) >= so_far[kind])
                m_pending.push_back(Pending{m_line, kind, value, so_far[kind]});
            return;
        }
        if (uint64_t(value) > m_largest[kind].index) m_largest[kind] = {uint64_t(value), m_line};
    }

    std::string_view m_text;
    const std::string& m_path;
    int m_line = 0;
    ObjCounts m_counts;
    Largest m_largest[3];  ///< The largest positive index of each kind, and where it is.
    std::vector<Pending> m_pending;
};

}  // namespace

std::vector<std::string_view> obj_line_chunks(std::string_view text, int parts) {
    std::vector<std::string_view> chunks;
    size_t begin = 0;
    for (int i = 1; i < parts && begin < text.size(); ++i) {
        size_t cut = text.find('\n', std::max(begin, text.size() / size_t(parts) * size_t(i)));
        if (cut == std::string_view::npos) break;
        chunks.push_back(text.substr(begin, cut + 1 - begin));
        begin = cut + 1;
    }
    if (begin < text.size()) chunks.push_back(text.substr(begin));
    return chunks;
}

ObjCounts check_obj(std::string_view text, const std::string& path, int parts) {
    // Chunks of lines checked on all cores, then joined in file order: the first error of the
    // file is the first of the first chunk that has one, its line counted from the file's start.
    if (parts <= 0) parts = text.size() > (1 << 20) ? kObjChunks : 1;
    std::vector<std::string_view> chunks = obj_line_chunks(text, parts);
    std::vector<ChunkCheck> checked(chunks.size());
    parallel_for(int(chunks.size()), hardware_threads(), [&](int i, int) {
        checked[size_t(i)] = ObjChecker(chunks[size_t(i)], path).check_chunk();
    });
    ObjCounts total;
    Largest largest[3];
    int line_base = 0;
    for (const ChunkCheck& c : checked) {
        const uint64_t before[3] = {total.positions, total.uvs, total.normals};
        for (const Pending& p : c.pending) {
            uint64_t so_far = before[p.kind] + p.so_far;
            if (uint64_t(-(p.value + 1)) >= so_far)
                throw Error(SourceLoc{path, line_base + p.line, 0},
                            fmt::format("face refers to {} {}, but only {} come before this line",
                                        ObjChecker::kNames[p.kind], p.value,
                                        ObjChecker::count_of(so_far, p.kind)));
        }
        if (c.error_line > 0) throw Error(SourceLoc{path, line_base + c.error_line, 0}, c.error);
        for (int k = 0; k < 3; ++k)
            if (c.largest[k].index > largest[k].index)
                largest[k] = Largest{c.largest[k].index, line_base + c.largest[k].line};
        total.positions += c.counts.positions;
        total.uvs += c.counts.uvs;
        total.normals += c.counts.normals;
        total.corners += c.counts.corners;
        total.triangles += c.counts.triangles;
        total.materials = total.materials || c.counts.materials;
        line_base += c.lines;
    }
    // Positive indices may refer forward; they are checked against the whole file's counts.
    const uint64_t totals[3] = {total.positions, total.uvs, total.normals};
    for (int kind = 0; kind < 3; ++kind)
        if (largest[kind].index > totals[kind])
            throw Error(SourceLoc{path, largest[kind].line, 0},
                        fmt::format("face refers to {} {}, but the file has {}",
                                    ObjChecker::kNames[kind], largest[kind].index,
                                    ObjChecker::count_of(totals[kind], kind)));
    return total;
}

}  // namespace lucent
