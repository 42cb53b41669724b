// SPDX-License-Identifier: MIT
// PLY: the header, then each element's rows, as text or as binary in either byte order.
#include "lucent/io/ply_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "lucent/core/error.h"
#include "lucent/core/memory_budget.h"
#include "lucent/io/number_words.h"

namespace lucent {
namespace {

enum class Format { Ascii, BinaryLittle, BinaryBig };

struct Property {
    std::string name, type, count_type;  ///< count_type empty for scalars.
};

struct Element {
    std::string name;
    int line = 0;  ///< Header line, for errors in binary rows.
    size_t count = 0;
    std::vector<Property> properties;
};

size_t type_size(const std::string& t) {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32")
        return 4;
    if (t == "double" || t == "float64") return 8;
    return 0;
}

class PlyParser {
public:
    explicit PlyParser(std::string path) : m_path(std::move(path)), m_loc{m_path, 0, 0} {}

    TriangleMesh parse() {
        std::ifstream in(m_path, std::ios::binary);
        if (!in) throw Error(m_loc, "cannot open");
        m_data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        read_header();
        TriangleMesh mesh;
        mesh.name = m_path;
        for (const Element& e : m_elements)
            if (e.name == "vertex") m_vertex_count = e.count;
        for (const Element& e : m_elements) {
            m_element_line = e.line;
            check_declared_rows(e);
            if (e.properties.empty()) continue;  // Rows of no bytes, maybe very many.
            if (e.name == "vertex") {
                // Positions and normals take 24 bytes a vertex, twice that while vectors grow.
                check_memory(SourceLoc{m_path, e.line, 0},
                             fmt::format("reading {} vertices", e.count), 48 * uint64_t(e.count));
                read_vertices(e, mesh);
            } else if (e.name == "face" || e.name == "tristrips") {
                read_indices(e, mesh, e.name == "tristrips");
            } else {
                for (size_t i = 0; i < e.count; ++i)
                    for (const Property& p : e.properties) skip(p);
            }
        }
        if (mesh.indices.empty()) throw Error(m_loc, "the PLY file has no triangles");
        for (uint32_t i : mesh.indices)
            if (i >= mesh.positions.size())
                throw Error(m_loc, fmt::format("a face refers to vertex {} of {}", i, mesh.positions.size()));
        return mesh;
    }

private:
    // ASCII data is blamed on its line; binary data on its element's header line.
    [[noreturn]] void fail(const std::string& msg) const {
        throw Error(SourceLoc{m_path, m_format == Format::Ascii ? m_line : m_element_line, 0},
                    msg);
    }

    // Each row takes a byte per value at least (ASCII) or its fixed size (binary): a header
    // that declares more rows than the rest of the file can hold is refused before any is read.
    void check_declared_rows(const Element& e) {
        size_t least = 0;
        for (const Property& p : e.properties)
            least += m_format == Format::Ascii ? 1 : type_size(p.count_type.empty() ? p.type : p.count_type);
        size_t left = m_data.size() - m_pos;
        if (least > 0 && e.count > left / least)
            fail(fmt::format("the header declares {} '{}' rows, more than the {} bytes after it "
                             "can hold",
                             e.count, e.name, left));
    }

    void read_header() {
        size_t end = m_data.find("end_header");
        if (m_data.compare(0, 3, "ply") != 0 || end == std::string::npos)
            fail("not a PLY file (no 'ply' magic or no 'end_header')");
        std::istringstream header(m_data.substr(0, end));
        std::string line;
        bool have_format = false;
        int line_number = 0;
        while (std::getline(header, line)) {
            ++line_number;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            std::istringstream words(line);
            std::string kw;
            words >> kw;
            if (kw == "format") {
                std::string f;
                words >> f;
                m_format = f == "ascii"                  ? Format::Ascii
                           : f == "binary_little_endian" ? Format::BinaryLittle
                           : f == "binary_big_endian"    ? Format::BinaryBig
                                                         : (fail("unknown PLY format '" + f + "'"), Format::Ascii);
                have_format = true;
            } else if (kw == "element") {
                Element e;
                long long count = -1;
                words >> e.name >> count;
                if (count < 0 || count > (1LL << 31)) fail("element '" + e.name + "' has a bad count");
                e.count = static_cast<size_t>(count);
                e.line = line_number;
                m_elements.push_back(e);
            } else if (kw == "property") {
                if (m_elements.empty()) fail("a property before any element");
                Property p;
                std::string t;
                words >> t;
                if (t == "list") {
                    words >> p.count_type >> p.type >> p.name;
                    if (!type_size(p.count_type)) fail("unknown PLY type '" + p.count_type + "'");
                } else {
                    p.type = t;
                    words >> p.name;
                }
                if (!type_size(p.type)) fail("unknown PLY type '" + p.type + "'");
                m_elements.back().properties.push_back(p);
            }
        }
        if (!have_format) fail("the PLY header has no format line");
        m_pos = end + std::strlen("end_header");
        // The header ends with one line break (\n or \r\n); binary data starts right after it.
        if (m_pos < m_data.size() && m_data[m_pos] == '\r') ++m_pos;
        if (m_pos < m_data.size() && m_data[m_pos] == '\n') ++m_pos;
        m_line = 1 + static_cast<int>(std::count(m_data.begin(), m_data.begin() + std::ptrdiff_t(m_pos), '\n'));
    }

    double read_value(const std::string& type) {
        if (m_format == Format::Ascii) {
            auto space = [&](size_t i) {
                return std::isspace(static_cast<unsigned char>(m_data[i])) != 0;
            };
            for (; m_pos < m_data.size() && space(m_pos); ++m_pos) m_line += m_data[m_pos] == '\n';
            if (m_pos >= m_data.size()) fail("unexpected end of file in the PLY data");
            size_t start = m_pos;
            while (m_pos < m_data.size() && !space(m_pos)) ++m_pos;
            std::string_view word(m_data.data() + start, m_pos - start);
            double v = 0;
            WordNumber r = read_float_word(word, &v, true);
            if (r == WordNumber::NotANumber)
                fail(fmt::format("'{}' is not a number", shown_word(word)));
            if (r == WordNumber::NotFinite)
                fail(fmt::format("'{}' is not a finite number", shown_word(word)));
            return v;
        }
        size_t n = type_size(type);
        if (m_pos + n > m_data.size()) fail("the PLY file is truncated");
        unsigned char b[8];
        std::memcpy(b, m_data.data() + m_pos, n);
        m_pos += n;
        bool little = true;
        {
            uint16_t probe = 1;
            unsigned char c;
            std::memcpy(&c, &probe, 1);
            little = c == 1;
        }
        if ((m_format == Format::BinaryLittle) != little)
            for (size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
        auto get = [&](auto value) {
            std::memcpy(&value, b, sizeof value);
            return static_cast<double>(value);
        };
        if (type == "char" || type == "int8") return get(int8_t{});
        if (type == "uchar" || type == "uint8") return get(uint8_t{});
        if (type == "short" || type == "int16") return get(int16_t{});
        if (type == "ushort" || type == "uint16") return get(uint16_t{});
        if (type == "int" || type == "int32") return get(int32_t{});
        if (type == "uint" || type == "uint32") return get(uint32_t{});
        if (type == "float" || type == "float32") return get(float{});
        return get(double{});
    }

    void skip(const Property& p) {
        if (p.count_type.empty()) {
            read_value(p.type);
            return;
        }
        double n = read_value(p.count_type);
        if (n < 0 || n > 1e8) fail("a list in the PLY data has a bad length");
        for (long long i = 0; i < static_cast<long long>(n); ++i) read_value(p.type);
    }

    void read_vertices(const Element& e, TriangleMesh& mesh) {
        int ix = -1, iy = -1, iz = -1, inx = -1, iny = -1, inz = -1;
        for (size_t k = 0; k < e.properties.size(); ++k) {
            const std::string& n = e.properties[k].name;
            int idx = static_cast<int>(k);
            if (n == "x") ix = idx;
            if (n == "y") iy = idx;
            if (n == "z") iz = idx;
            if (n == "nx") inx = idx;
            if (n == "ny") iny = idx;
            if (n == "nz") inz = idx;
        }
        if (ix < 0 || iy < 0 || iz < 0) fail("the vertex element has no x, y and z");
        bool normals = inx >= 0 && iny >= 0 && inz >= 0;
        std::vector<double> row(e.properties.size());
        for (size_t i = 0; i < e.count; ++i) {
            for (size_t k = 0; k < e.properties.size(); ++k) {
                if (!e.properties[k].count_type.empty()) {
                    skip(e.properties[k]);
                    row[k] = 0;
                } else {
                    row[k] = read_value(e.properties[k].type);
                }
            }
            Point3f p(static_cast<float>(row[ix]), static_cast<float>(row[iy]),
                      static_cast<float>(row[iz]));
            if (!is_finite(p)) fail("vertex coordinate is not a finite number");
            mesh.positions.push_back(p);
            if (normals) mesh.normals.emplace_back(float(row[inx]), float(row[iny]), float(row[inz]));
        }
    }

    void read_indices(const Element& e, TriangleMesh& mesh, bool strips) {
        for (size_t i = 0; i < e.count; ++i) {
            for (const Property& p : e.properties) {
                bool indices = !p.count_type.empty() &&
                               (p.name == "vertex_indices" || p.name == "vertex_index");
                if (!indices) {
                    skip(p);
                    continue;
                }
                double n = read_value(p.count_type);
                // Each item takes at least a byte: a longer list cannot be in the file.
                if (n < 0 || n != std::floor(n) || n > double(m_data.size() - m_pos))
                    fail(fmt::format("an index list in the PLY data has a bad length ({})", n));
                std::vector<long long> list(static_cast<size_t>(n));
                for (long long& v : list) v = static_cast<long long>(read_value(p.type));
                if (strips) {
                    add_strips(list, mesh);
                } else {
                    for (size_t k = 1; k + 1 < list.size(); ++k) add(list[0], list[k], list[k + 1], mesh);
                }
            }
        }
    }

    // A strip a b c d ... makes (a b c), (c b d), (c d e), ...: every other triangle is flipped
    // back to keep one winding; -1 starts a new strip.
    void add_strips(const std::vector<long long>& list, TriangleMesh& mesh) {
        size_t start = 0;
        while (start < list.size()) {
            size_t end = start;
            while (end < list.size() && list[end] >= 0) ++end;
            for (size_t k = start; k + 2 < end; ++k) {
                bool odd = (k - start) % 2 == 1;
                if (odd) {
                    add(list[k + 1], list[k], list[k + 2], mesh);
                } else {
                    add(list[k], list[k + 1], list[k + 2], mesh);
                }
            }
            start = end + 1;
        }
    }

    void add(long long a, long long b, long long c, TriangleMesh& mesh) {
        for (long long v : {a, b, c})
            if (v < 0 || uint64_t(v) >= m_vertex_count)
                fail(fmt::format("face refers to vertex {}, but the header declares {} vertices",
                                 v, m_vertex_count));
        if (a == b || b == c || a == c) return;  // degenerate: strips repeat vertices to turn
        mesh.indices.insert(mesh.indices.end(), {uint32_t(a), uint32_t(b), uint32_t(c)});
    }

    std::string m_path;
    SourceLoc m_loc;
    std::string m_data;
    size_t m_pos = 0;
    int m_line = 0;          ///< Line of m_pos in ASCII data.
    int m_element_line = 0;  ///< Header line of the element being read.
    uint64_t m_vertex_count = 0;
    Format m_format = Format::Ascii;
    std::vector<Element> m_elements;
};

}  // namespace

bool ply_has_triangle_strips(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string header(4096, '\0');
    in.read(header.data(), static_cast<std::streamsize>(header.size()));
    header.resize(static_cast<size_t>(in.gcount()));
    size_t end = header.find("end_header");
    return header.substr(0, end).find("element tristrips") != std::string::npos;
}

TriangleMesh read_ply(const std::string& path) {
    TriangleMesh mesh = PlyParser(path).parse();
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) mesh.normals.clear();
    return mesh;
}

}  // namespace lucent
