// SPDX-License-Identifier: MIT
// NFF parsing: whitespace tokens with their lines, one function per command.
// Shading follows SPD's readnff: ka = 0.1, the highlight weight and mirror weight are both Ks,
// surfaces with T > 0 are two-sided and all others one-sided.
#include "lucent/io/nff_reader.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string_view>

#include <fmt/format.h>

#include "lucent/io/file_io.h"
#include "lucent/io/image_io.h"

namespace lucent {
namespace {

struct Token {
    std::string_view text;
    int line = 0;
};

// Tokens with their lines, from text in memory or from a stream read in pieces of 1 MiB (a big
// scene's text then never sits in memory whole). A token's text stays valid until the next
// call; a peeked one until the next peek.
class Lexer {
public:
    Lexer(std::string_view text, std::string file) : m_text(text), m_file(std::move(file)) {}
    Lexer(std::istream& in, std::string file) : m_in(&in), m_file(std::move(file)) {}

    /// The next token, or an empty one at the end of the input. Comments run from '#' to the end
    /// of the line.
    Token next() {
        if (m_peeked) {
            m_peeked = false;
            return m_peek;
        }
        for (;;) {
            if (m_pos == m_text.size() && !refill(m_pos)) return Token{{}, m_line};
            char c = m_text[m_pos];
            if (c == '\n') {
                ++m_line;
                ++m_pos;
            } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
                ++m_pos;
            } else if (c == '#') {
                do {
                    while (m_pos < m_text.size() && m_text[m_pos] != '\n') ++m_pos;
                } while (m_pos == m_text.size() && refill(m_pos));  // a comment across pieces
            } else {
                size_t start = m_pos;
                for (;;) {
                    while (m_pos < m_text.size() && !is_space(m_text[m_pos]) &&
                           m_text[m_pos] != '#')
                        ++m_pos;
                    if (m_pos < m_text.size()) break;
                    size_t kept = m_pos - start;  // a word across pieces: keep its start
                    bool more = refill(start);
                    start = m_pos - kept;
                    if (!more) break;  // the word ends with the input
                }
                return Token{m_text.substr(start, m_pos - start), m_line};
            }
        }
    }

    Token peek() {
        if (!m_peeked) {
            Token t = next();
            m_peek_text.assign(t.text);
            m_peek = Token{m_peek_text, t.line};
            m_peeked = true;
        }
        return m_peek;
    }

    SourceLoc loc(int line) const { return SourceLoc{m_file, line, 0}; }
    const std::string& file() const { return m_file; }

private:
    static bool is_space(char c) {
        return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
    }

    // Drops the text before `keep`, reads the next piece after the rest; false at the end.
    bool refill(size_t keep) {
        if (!m_in || !*m_in) return false;
        m_buffer.erase(0, keep);
        size_t kept = m_buffer.size();
        m_buffer.resize(kept + kPiece);
        m_in->read(m_buffer.data() + kept, kPiece);
        m_buffer.resize(kept + static_cast<size_t>(m_in->gcount()));
        if (m_in->bad()) throw Error(SourceLoc{m_file, m_line, 0}, "read error");
        m_text = m_buffer;
        m_pos = kept;
        return m_buffer.size() > kept;
    }

    // 64 KiB: the buffer is zeroed as it grows, and a MiB cost a scene of a few lines 256 page
    // faults.
    static constexpr size_t kPiece = size_t(64) << 10;
    std::istream* m_in = nullptr;
    std::string m_buffer;  // the piece m_text views when reading a stream
    std::string_view m_text;
    std::string m_file;
    size_t m_pos = 0;
    int m_line = 1;
    bool m_peeked = false;
    Token m_peek;
    std::string m_peek_text;
};

constexpr std::string_view kCommands[] = {"v", "b", "l", "f", "c", "s", "p", "pp"};

bool is_command(std::string_view w) {
    return std::find(std::begin(kCommands), std::end(kCommands), w) != std::end(kCommands);
}

// The command's name as a view that outlives the text it was read from (empty if unknown).
std::string_view command_name(std::string_view w) {
    auto it = std::find(std::begin(kCommands), std::end(kCommands), w);
    return it == std::end(kCommands) ? std::string_view() : *it;
}

bool parse_float(std::string_view w, float* out) {
    if (w.empty() || w.size() > 64) return false;
    // from_chars rounds as strtof does; what it refuses ('+2', hex, underflow) strtof decides.
    float fast;
    auto [ptr, ec] = std::from_chars(w.data(), w.data() + w.size(), fast);
    if (ec == std::errc() && ptr == w.data() + w.size()) {
        if (!std::isfinite(fast)) return false;
        *out = fast;
        return true;
    }
    char buf[65];
    w.copy(buf, w.size());
    buf[w.size()] = '\0';
    char* end = nullptr;
    errno = 0;
    float v = std::strtof(buf, &end);
    if (end != buf + w.size()) return false;
    if (!std::isfinite(v)) return false;  // "inf", "nan" and overflow are not coordinates
    *out = v;
    return true;
}

class NffParser {
public:
    NffParser(std::string_view text, const std::string& file, NffColors colors)
        : m_lex(text, file), m_colors(colors) {
        init(file, text.size());
    }
    NffParser(std::istream& in, size_t size, const std::string& file, NffColors colors)
        : m_lex(in, file), m_colors(colors) {
        init(file, size);
    }

    SceneDesc parse() {
        for (Token t = m_lex.next(); !t.text.empty(); t = m_lex.next()) {
            // The command's text as a literal: errors name it after more text was read.
            m_cmd = Token{command_name(t.text), t.line};
            if (t.text == "v") {
                parse_view();
            } else if (t.text == "b") {
                m_desc.background = read_color("background colour", true);
            } else if (t.text == "l") {
                parse_light();
            } else if (t.text == "f") {
                parse_material();
            } else if (t.text == "s") {
                parse_sphere();
            } else if (t.text == "c") {
                parse_cone();
            } else if (t.text == "p") {
                parse_polygon(false);
            } else if (t.text == "pp") {
                parse_polygon(true);
            } else {
                float dummy;
                if (parse_float(t.text, &dummy) && !m_last_cmd_name.empty())
                    fail(t, fmt::format("unexpected number '{}': too many arguments for the "
                                        "'{}' command on line {}",
                                        t.text, m_last_cmd_name, m_last_cmd_line));
                if (parse_float(t.text, &dummy))
                    fail(t, fmt::format("unexpected number '{}' where a command belongs",
                                        t.text));
                fail(t, fmt::format("unknown command '{}' (NFF knows v, b, l, f, c, s, p, pp "
                                    "and # comments)",
                                    printable(t.text)));
            }
            m_last_cmd_name = std::string(m_cmd.text);
            m_last_cmd_line = m_cmd.line;
        }
        if (!m_have_view) fail_at(m_lex.loc(1), "no view ('v') block: the file sets no camera");
        // SPD's POV-Ray exporter gives each uncoloured light 1/sqrt(N), keeping the total constant.
        float share = m_desc.lights.empty() ? 1.0f : 1.0f / std::sqrt(float(m_desc.lights.size()));
        for (size_t i = 0; i < m_desc.lights.size(); ++i)
            if (!m_light_coloured[i]) m_desc.lights[i].color = Color(share);
        return std::move(m_desc);
    }

private:
    // `size`: the text's length, for the room reserved for polygons.
    void init(const std::string& file, size_t size) {
        m_desc.source = file;
        m_desc.settings.max_depth = 5;     // SPD: five levels, counting the eye ray
        m_desc.settings.min_weight = 0;    // SPD forbids ray-tree pruning
        m_desc.settings.spd_rules = true;
        // As many polygons as the text could hold ("p 3" and three points of "0 0 0" take 22
        // bytes): doubling would hold up to three times the list while it is copied, and the
        // pages reserved beyond what is read are never touched, so they take no memory.
        if (size > (1 << 20)) {
            m_desc.polygons.points.reserve(size / 7);
            m_desc.polygons.entries.reserve(size / 22);
        }
    }

    [[noreturn]] void fail(const Token& t, const std::string& msg) { fail_at(m_lex.loc(t.line), msg); }
    [[noreturn]] void fail_at(const SourceLoc& loc, const std::string& msg) { throw Error(loc, msg); }

    static std::string printable(std::string_view w) {
        std::string out;
        for (char c : w.substr(0, 40)) {
            auto u = static_cast<unsigned char>(c);
            out += (u >= 32 && u < 127) ? std::string(1, c) : fmt::format("\\x{:02x}", u);
        }
        if (w.size() > 40) out += "...";
        return out;
    }

    float read_float(const char* what) {
        Token t = m_lex.next();
        if (t.text.empty())
            fail(m_cmd, fmt::format("unexpected end of file: '{}' on line {} needs {}",
                                    m_cmd.text, m_cmd.line, what));
        float v;
        if (!parse_float(t.text, &v)) {
            if (is_command(t.text))
                fail(t, fmt::format("missing {} for '{}' on line {} (found the command '{}')",
                                    what, m_cmd.text, m_cmd.line, t.text));
            fail(t, fmt::format("expected a number ({}) for '{}', got '{}'", what, m_cmd.text,
                                printable(t.text)));
        }
        return v;
    }

    int read_count(const char* what, int lo, int hi) {
        Token t = m_lex.peek();
        float v = read_float(what);
        if (v != std::floor(v) || v < lo || v > hi)
            fail(t, fmt::format("{} must be a whole number from {} to {}, got '{}'", what, lo, hi,
                                t.text));
        return static_cast<int>(v);
    }

    Point3f read_point(const char* what) {
        float x = read_float(what), y = read_float(what), z = read_float(what);
        return {x, y, z};
    }
    // `display`: a surface's or the background's colour, decoded from sRGB unless the file's
    // colours are to be read as linear; a light's colour is an intensity and stays as written.
    Color read_color(const char* what, bool display = false) {
        float r = read_float(what), g = read_float(what), b = read_float(what);
        if (!display || m_colors == NffColors::Linear) return {r, g, b};
        // Values above 1 are not display values: their excess stays linear.
        auto decode = [](float v) { return v > 1 ? v : srgb_to_linear(std::max(0.0f, v)); };
        return {decode(r), decode(g), decode(b)};
    }

    void expect_word(const char* word) {
        Token t = m_lex.next();
        if (t.text != word)
            fail(t.text.empty() ? m_cmd : t,
                 fmt::format("expected '{}' in the view block begun on line {}, got '{}'", word,
                             m_cmd.line, t.text.empty() ? "end of file" : printable(t.text)));
    }

    void parse_view() {
        if (m_have_view) fail(m_cmd, "a second view ('v') block; NFF allows one");
        m_have_view = true;
        CameraDesc& c = m_desc.camera;
        c.loc = m_lex.loc(m_cmd.line);
        expect_word("from");
        c.from = read_point("eye position");
        expect_word("at");
        c.at = read_point("look-at point");
        expect_word("up");
        Point3f up = read_point("up vector");
        c.up = Vector3f(up.x, up.y, up.z);
        expect_word("angle");
        c.fov = read_float("field of view angle");
        expect_word("hither");
        c.hither = read_float("hither distance");
        expect_word("resolution");
        c.width = read_count("resolution width", 1, 65536);
        c.height = read_count("resolution height", 1, 65536);
    }

    void parse_light() {
        LightDesc l;
        l.loc = m_lex.loc(m_cmd.line);
        l.position = read_point("light position");
        // The colour is optional: three more numbers on the same command.
        float dummy;
        bool coloured = parse_float(m_lex.peek().text, &dummy);
        if (coloured) l.color = read_color("light colour");
        m_desc.lights.push_back(l);
        m_light_coloured.push_back(coloured);
    }

    void parse_material() {
        MaterialDesc m;
        m.loc = m_lex.loc(m_cmd.line);
        // Named by position, not just line: several commands may share a line.
        m.name = fmt::format("f#{} (line {})", m_desc.materials.size() + 1, m_cmd.line);
        m.color = read_color("colour", true);
        m.diffuse = read_float("Kd");
        float ks = read_float("Ks");
        float shine = read_float("Shine");
        float t = read_float("T");
        m.ior = read_float("index of refraction");
        m.ambient = 0.1f;
        m.specular = Color(ks);
        m.reflection = Color(ks);
        m.shininess = std::max(1.0f, shine);  // readnff clamps exponents below 1
        m.transmission = Color(t);
        m.two_sided = t > 0;
        if (m.ior < 0)
            fail(m_cmd, fmt::format("negative index of refraction ({})", m.ior));
        if (t > 0 && m.ior == 0)
            fail(m_cmd, "transmitting material (T > 0) with index of refraction 0");
        m_desc.materials.push_back(m);
        m_material = static_cast<int>(m_desc.materials.size()) - 1;
    }

    // The current material's index; shapes before any 'f' get readnff's default: white, diffuse.
    int current_material() {
        if (m_material < 0) {
            MaterialDesc m;
            m.name = "f@default";
            m.loc = m_lex.loc(m_cmd.line);
            m.two_sided = false;
            m_desc.materials.push_back(m);
            m_material = static_cast<int>(m_desc.materials.size()) - 1;
        }
        return m_material;
    }

    ShapeDesc begin_shape(ShapeDesc::Kind kind) {
        ShapeDesc s;
        s.kind = kind;
        s.material = m_desc.materials[current_material()].name;
        s.loc = m_lex.loc(m_cmd.line);
        return s;
    }

    // Spheres go to the compact list too (SPD's balls and shells are thousands of them).
    void parse_sphere() {
        PolygonListDesc::Entry e;
        e.material = current_material();
        PolygonListDesc::Sphere sphere;
        sphere.center = read_point("sphere centre");
        sphere.radius = read_float("sphere radius");
        if (sphere.radius == 0) fail(m_cmd, "sphere has zero radius");
        PolygonListDesc& list = m_desc.polygons;
        if (list.spheres.size() >= UINT32_MAX) fail(m_cmd, "more than 2^32 spheres in one file");
        e.first = static_cast<uint32_t>(list.spheres.size());
        e.count = 1;
        e.sphere = 1;
        e.line = m_cmd.line;
        e.shapes_before = static_cast<uint32_t>(m_desc.shapes.size());
        list.spheres.push_back(sphere);
        list.entries.push_back(e);
    }

    void parse_cone() {
        ShapeDesc s = begin_shape(ShapeDesc::Kind::Cone);
        s.base = read_point("cone base");
        s.base_radius = read_float("cone base radius");
        s.apex = read_point("cone apex");
        s.apex_radius = read_float("cone apex radius");
        m_desc.shapes.push_back(std::move(s));
    }

    // Polygons go to the compact list, not a ShapeDesc each: SPD's big scenes are all polygons.
    void parse_polygon(bool patch) {
        int material = current_material();
        Token count_token = m_lex.peek();
        float n = read_float("vertex count");
        if (n != std::floor(n) || n < 0 || n > 1e7f)
            fail(count_token, fmt::format("vertex count must be a whole number, got '{}'",
                                          count_token.text));
        if (n < 3)
            fail(count_token, fmt::format("{} needs at least 3 vertices, got {}",
                                          patch ? "patch" : "polygon", static_cast<int>(n)));
        PolygonListDesc& list = m_desc.polygons;
        auto count = static_cast<uint32_t>(n);
        if (list.points.size() + count > UINT32_MAX)
            fail(m_cmd, "more than 2^32 polygon vertices in one file");
        PolygonListDesc::Entry e;
        e.first = static_cast<uint32_t>(list.points.size());
        e.count = count;
        e.patch = patch;
        e.material = material;
        e.line = m_cmd.line;
        e.shapes_before = static_cast<uint32_t>(m_desc.shapes.size());
        if (patch && list.normals.empty()) {
            list.normals.reserve(list.points.capacity());
            list.normals.resize(list.points.size());
        }
        for (uint32_t i = 0; i < count; ++i) {
            list.points.push_back(read_point("vertex"));
            if (patch) {
                Point3f nn = read_point("vertex normal");
                list.normals.emplace_back(nn.x, nn.y, nn.z);
            } else if (!list.normals.empty()) {
                list.normals.emplace_back(0, 0, 0);
            }
        }
        list.entries.push_back(e);
    }

    Lexer m_lex;
    SceneDesc m_desc;
    Token m_cmd;
    int m_material = -1;  ///< Index into m_desc.materials of the last 'f'; -1 before any.
    std::vector<bool> m_light_coloured;
    NffColors m_colors;
    bool m_have_view = false;
    std::string m_last_cmd_name;
    int m_last_cmd_line = 0;
};

}  // namespace

SceneDesc parse_nff(const std::string& text, const std::string& filename, NffColors colors) {
    return NffParser(text, filename, colors).parse();
}

SceneDesc read_nff(const std::string& path, NffColors colors) {
    size_t size = 0;
    std::ifstream in = open_input_file(path, &size);
    return NffParser(in, size, path, colors).parse();
}

}  // namespace lucent
