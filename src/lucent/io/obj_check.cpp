// SPDX-License-Identifier: MIT
// The OBJ check: lines split as tinyobjloader splits them (\n, \r\n or \r; words by spaces and
// tabs), each v, vt, vn and f line read in full, face indices resolved as OBJ defines them.
#include "lucent/io/obj_check.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#include <fmt/format.h>

#include "lucent/core/error.h"
#include "lucent/core/memory_budget.h"
#include "lucent/core/parallel.h"
#include "lucent/io/number_words.h"

namespace lucent {
namespace {

// Splits into `words` (kept by the caller, so that a line allocates nothing).
void split(std::string_view line, std::vector<std::string_view>* words) {
    words->clear();
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) words->push_back(line.substr(start, i - start));
    }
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

// The values of one chunk, while they are kept (until a polygon or a material line). A
// relative index is kept as its place among the chunk's own vertices, which may be below zero,
// and listed, so that the count of the chunks before is added once it is known.
struct ChunkValues {
    struct Relative {
        size_t corner;
        int kind;  ///< 0 position, 1 uv, 2 normal
    };
    ObjValues::Array<float> positions, uvs, normals;
    ObjValues::Array<ObjCorner> corners;
    std::vector<Relative> relative;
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
    ChunkValues values;
};

// What a quick look at each line's first letters finds: the room a chunk's values need (the
// arrays then grow only where a line holds more than one of them), and what the memory check
// is told before anything is kept.
struct LineCount {
    size_t positions = 0, uvs = 0, normals = 0;
    size_t corners = 0, triangles = 0;  ///< A face of n corners makes n - 2 triangles.
};

// The corners of a face line from its 'f' on: words that follow a space, a tab or a carriage
// return. A comment's words count too, so the estimate may be high, never low. Written as a
// sum over pairs of bytes, which the compiler vectorises.
size_t face_corners(const char* p, const char* end) {
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    size_t words = 0;
    for (const char* q = p + 1; q < end; ++q) words += blank(q[-1]) & !blank(q[0]);
    return words;
}

LineCount count_lines(std::string_view text) {
    LineCount n;
    for (size_t pos = 0; pos < text.size();) {
        const char* nl = static_cast<const char*>(
            std::memchr(text.data() + pos, '\n', text.size() - pos));
        size_t end = nl ? size_t(nl - text.data()) : text.size();
        if (end - pos >= 2) {
            const char a = text[pos], b = text[pos + 1];
            if (a == 'v') {
                n.positions += b == ' ' || b == '\t';
                n.uvs += b == 't';
                n.normals += b == 'n';
            }
            if (a == 'f' && (b == ' ' || b == '\t')) {
                size_t corners = face_corners(text.data() + pos, text.data() + end);
                n.corners += corners;
                n.triangles += corners > 2 ? corners - 2 : 0;
            }
        }
        pos = end + 1;
    }
    return n;
}

void reserve_values(const LineCount& n, ChunkValues* v) {
    v->positions.reserve(3 * n.positions);
    v->uvs.reserve(2 * n.uvs);
    v->normals.reserve(3 * n.normals);
    v->corners.reserve(n.corners);
}

class ObjChecker {
public:
    ObjChecker(std::string_view text, const std::string& path) : m_text(text), m_path(path) {}

    /// Checks the chunk's lines on their own; stops at the first error, which it records. With
    /// `keep` (the chunk's line count), the values are kept while every face is a triangle and
    /// no material is named.
    ChunkCheck check_chunk(const LineCount* keep) {
        ChunkCheck out;
        if (keep) {
            m_values = &out.values;
            reserve_values(*keep, m_values);
        }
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
        const char* text = m_text.data();
        const size_t size = m_text.size();
        size_t pos = 0;
        while (pos < size) {
            // The line's words end at a comment, or at a NUL byte: tinyobjloader reads each
            // line as a C string.
            size_t end = pos, words_end = std::string_view::npos;
            for (; end < size; ++end) {
                const char c = text[end];
                if (c == '\n' || c == '\r') break;
                if ((c == '#' || c == '\0') && words_end == std::string_view::npos) words_end = end;
            }
            check_line(m_text.substr(pos, std::min(end, words_end) - pos));
            pos = end + 1;
            if (end + 1 < size && text[end] == '\r' && text[end + 1] == '\n') ++pos;
        }
    }

    [[noreturn]] void fail(const std::string& message) const {
        throw Error(SourceLoc{m_path, m_line, 0}, message);
    }

    // A polygon or a material: the file goes to tinyobjloader's LoadObj, so nothing is kept.
    void stop_keeping() {
        if (m_values) *m_values = ChunkValues();
        m_values = nullptr;
    }

    // The line's words, without its comment and end.
    void check_line(std::string_view line) {
        ++m_line;
        split(line, &m_words);
        if (m_words.empty()) return;
        std::string_view key = m_words[0];
        const std::string_view* args = m_words.data() + 1;
        const size_t n = m_words.size() - 1;
        if (key == "v") {
            numbers(args, n, 3, 7, "v takes x y z (then optionally w, or r g b)",
                    m_values ? &m_values->positions : nullptr, 3);
            ++m_counts.positions;
        } else if (key == "vt") {
            numbers(args, n, 1, 3, "vt takes u (then optionally v and w)",
                    m_values ? &m_values->uvs : nullptr, 2);
            if (m_values && n == 1) m_values->uvs.push_back(0);  // v left out is 0
            ++m_counts.uvs;
        } else if (key == "vn") {
            numbers(args, n, 3, 3, "vn takes x y z", m_values ? &m_values->normals : nullptr, 3);
            ++m_counts.normals;
        } else if (key == "f") {
            face(args, n);
        } else if (key == "usemtl" || key == "mtllib") {
            m_counts.materials = true;
            stop_keeping();
        }
    }

    // Checks the line's numbers and keeps the first `kept` in `out`, if given.
    void numbers(const std::string_view* words, size_t n, size_t least, size_t most,
                 const char* usage, ObjValues::Array<float>* out, size_t kept) const {
        if (n < least)
            fail(fmt::format("{}: {} {} missing", usage, least - n,
                             least - n == 1 ? "number is" : "numbers are"));
        if (n > most)
            fail(fmt::format("{}: too many numbers ('{}' is one too many)", usage,
                             shown_word(words[most])));
        for (size_t i = 0; i < n; ++i) {
            double v = coordinate(words[i]);
            if (out && i < kept) out->push_back(static_cast<float>(v));
        }
    }

    double coordinate(std::string_view word) const {
        double value = 0;
        WordNumber r = read_float_word(word, &value);
        if (r == WordNumber::NotANumber) fail(fmt::format("'{}' is not a number", shown_word(word)));
        if (r == WordNumber::NotFinite)
            fail(fmt::format("'{}' is not a finite number", shown_word(word)));
        return value;
    }

    void face(const std::string_view* corners, size_t n) {
        if (n < 3) fail(fmt::format("a face needs at least 3 vertices, got {}", n));
        if (n != 3) stop_keeping();
        for (size_t c = 0; c < n; ++c) {
            const std::string_view corner = corners[c];
            // v, v/vt, v//vn or v/vt/vn.
            std::string_view parts[3];
            size_t count = 0, start = 0;
            for (size_t i = 0; i <= corner.size(); ++i) {
                if (i < corner.size() && corner[i] != '/') continue;
                if (count == 3)
                    fail(fmt::format("'{}' is not a face corner (v/vt/vn)", shown_word(corner)));
                parts[count++] = corner.substr(start, i - start);
                start = i + 1;
            }
            int resolved[3] = {-1, -1, -1};
            for (size_t kind = 0; kind < count; ++kind) {
                // An empty uv between two slashes (v//vn) means none; any other empty part is an
                // index left out.
                if (parts[kind].empty() && kind == 1 && count == 3) continue;
                resolved[kind] = index(parts[kind], static_cast<int>(kind), corner);
            }
            if (m_values) m_values->corners.push_back({resolved[0], resolved[1], resolved[2]});
        }
        m_counts.corners += n;
        m_counts.triangles += n - 2;
    }

    // The index's place among the vertices of its kind, 0-based: from the file's start for a
    // positive one, from the chunk's start for a relative one.
    int index(std::string_view word, int kind, std::string_view corner) {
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
            if (m_values) m_values->relative.push_back({m_values->corners.size(), kind});
            return clamped(int64_t(so_far[kind]) + value);
        }
        if (uint64_t(value) > m_largest[kind].index) m_largest[kind] = {uint64_t(value), m_line};
        return clamped(value - 1);
    }

    // Indices past an int are past any mesh that fits in memory; check_obj rejects them.
    static int clamped(int64_t i) {
        return int(std::clamp<int64_t>(i, INT32_MIN, INT32_MAX));
    }

    std::string_view m_text;
    const std::string& m_path;
    int m_line = 0;
    ObjCounts m_counts;
    Largest m_largest[3];  ///< The largest positive index of each kind, and where it is.
    std::vector<Pending> m_pending;
    std::vector<std::string_view> m_words;  ///< The current line's words.
    ChunkValues* m_values = nullptr;        ///< Where values go while they are kept.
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

namespace {

// The kept values of the chunks joined in file order: each relative index gets the counts of
// the chunks before it, and each chunk's attributes are copied to their place on all cores.
void join_values(std::vector<ChunkCheck>& checked, ObjValues* values) {
    const size_t n = checked.size();
    std::vector<std::array<size_t, 3>> first(n + 1, {0, 0, 0});  // floats before each chunk
    for (size_t i = 0; i < n; ++i) {
        const ChunkValues& v = checked[i].values;
        first[i + 1] = {first[i][0] + v.positions.size(), first[i][1] + v.uvs.size(),
                        first[i][2] + v.normals.size()};
    }
    values->positions.resize(first[n][0]);
    values->uvs.resize(first[n][1]);
    values->normals.resize(first[n][2]);
    values->corners.resize(n);
    parallel_for(int(n), hardware_threads(), [&](int i, int) {
        ChunkValues& v = checked[size_t(i)].values;
        const std::array<size_t, 3>& at = first[size_t(i)];
        std::copy(v.positions.begin(), v.positions.end(), values->positions.begin() + at[0]);
        std::copy(v.uvs.begin(), v.uvs.end(), values->uvs.begin() + at[1]);
        std::copy(v.normals.begin(), v.normals.end(), values->normals.begin() + at[2]);
        const int before[3] = {int(at[0] / 3), int(at[1] / 2), int(at[2] / 3)};
        for (const ChunkValues::Relative& r : v.relative) {
            ObjCorner& c = v.corners[r.corner];
            (r.kind == 0 ? c.position : r.kind == 1 ? c.uv : c.normal) += before[r.kind];
        }
        values->corners[size_t(i)] = std::move(v.corners);
        v = ChunkValues();
    });
}

}  // namespace

ObjCounts check_obj(std::string_view text, const std::string& path, int parts,
                    ObjValues* values) {
    // Chunks of lines checked on all cores, then joined in file order: the first error of the
    // file is the first of the first chunk that has one, its line counted from the file's start.
    if (parts <= 0) parts = text.size() > (1 << 20) ? kObjChunks : 1;
    std::vector<std::string_view> chunks = obj_line_chunks(text, parts);
    // Before any value is kept, the memory they and the mesh will need is checked, from the
    // lines that start with v, and the triangles of those that start with f (--max-memory;
    // measured as read_mesh's estimate).
    std::vector<LineCount> lines(values ? chunks.size() : 0);
    if (values) {
        parallel_for(int(chunks.size()), hardware_threads(),
                     [&](int i, int) { lines[size_t(i)] = count_lines(chunks[size_t(i)]); });
        uint64_t positions = 0, triangles = 0;
        for (const LineCount& n : lines) {
            positions += n.positions;
            triangles += n.triangles;
        }
        check_memory(SourceLoc{path, 0, 0},
                     fmt::format("reading {} vertices and {} triangles", positions, triangles),
                     kObjBytesPerVertex * positions + kObjBytesPerTriangle * triangles);
    }
    std::vector<ChunkCheck> checked(chunks.size());
    parallel_for(int(chunks.size()), hardware_threads(), [&](int i, int) {
        checked[size_t(i)] = ObjChecker(chunks[size_t(i)], path)
                                 .check_chunk(values ? &lines[size_t(i)] : nullptr);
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
    if (values) {
        *values = ObjValues();
        if (total.corners == 3 * total.triangles && !total.materials) join_values(checked, values);
    }
    return total;
}

}  // namespace lucent
