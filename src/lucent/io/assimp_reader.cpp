// SPDX-License-Identifier: MIT
// PLY, STL and glTF through assimp: all sub-meshes, pre-transformed, merged into one TriangleMesh.
#include "lucent/io/assimp_reader.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string_view>

#include <assimp/GltfMaterial.h>
#include <assimp/cimport.h>
#include <assimp/material.h>
#include <assimp/mesh.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include "lucent/core/error.h"
#include "lucent/core/memory_budget.h"
#include "lucent/core/shared_library.h"
#include "lucent/io/file_io.h"
#include "lucent/io/number_words.h"

namespace lucent {
namespace fs = std::filesystem;

namespace {

// assimp's C functions, from libassimp opened on first use (core/shared_library.h): linked,
// assimp and the libraries it brings took 7 ms of every start of the program.
#define LUCENT_ASSIMP_FUNCTIONS(X) \
    X(aiImportFile) \
    X(aiImportFileFromMemory) \
    X(aiReleaseImport) \
    X(aiGetErrorString) \
    X(aiGetMaterialString) \
    X(aiGetMaterialColor) \
    X(aiGetMaterialFloatArray) \
    X(aiGetMaterialTexture)

LUCENT_LIBRARY_API(AssimpApi, assimp_api, LUCENT_ASSIMP_FUNCTIONS,
                   LUCENT_ASSIMP_SONAME, "libassimp5")

// A material's string, colour or number under an AI_MATKEY_* key (key, type, index); the
// value is left alone where the material has none.
bool material_get(const aiMaterial* mat, const char* key, unsigned type, unsigned index,
                  aiString& out) {
    return assimp_api().aiGetMaterialString(mat, key, type, index, &out) == AI_SUCCESS;
}
bool material_get(const aiMaterial* mat, const char* key, unsigned type, unsigned index,
                  aiColor4D& out) {
    return assimp_api().aiGetMaterialColor(mat, key, type, index, &out) == AI_SUCCESS;
}
bool material_get(const aiMaterial* mat, const char* key, unsigned type, unsigned index,
                  aiColor3D& out) {
    aiColor4D c;
    if (!material_get(mat, key, type, index, c)) return false;
    out = aiColor3D(c.r, c.g, c.b);
    return true;
}
bool material_get(const aiMaterial* mat, const char* key, unsigned type, unsigned index,
                  float& out) {
    return assimp_api().aiGetMaterialFloatArray(mat, key, type, index, &out, nullptr) ==
           AI_SUCCESS;
}

std::string trimmed(std::string s) {
    auto is_space = [](unsigned char c) { return std::isspace(c) != 0; };
    while (!s.empty() && is_space(s.back())) s.pop_back();
    size_t first = 0;
    while (first < s.size() && is_space(s[first])) ++first;
    return s.substr(first);
}

// assimp 5.2.5's PLY loader loops forever on a header without end_header, aborts on an
// ai_assert for a face with no vertices, corrupts its heap on a second vertex element, loses its
// place after an element of another name before the faces, and silently accepts truncated
// bodies. So PLY files are checked here first: a header of known keywords in an order assimp
// reads, then a body whose rows match it exactly.
struct PlyProperty {
    std::string type;  ///< The type of the scalar or of each list item, as the header names it.
    bool is_list = false;
    bool is_face_indices = false;  ///< A face's vertex index list, which must not be empty.
    int count_size = 0;            ///< Bytes of a list's count; 0 for scalars.
    bool count_is_float = false;
    bool count_is_signed = false;
    int size = 0;  ///< Bytes of the scalar or of each list item.
    bool is_float = false;
    bool is_signed = false;
};

struct PlyElement {
    std::string name;
    int line = 0;  ///< Header line, for errors.
    uint64_t count = 0;
    std::vector<PlyProperty> properties;
};

// Size in bytes of a PLY scalar type, 0 if unknown.
int ply_type_size(std::string_view type, bool* is_float, bool* is_signed = nullptr) {
    *is_float = type == "float" || type == "float32" || type == "double" || type == "float64";
    if (is_signed)
        *is_signed = type == "char" || type == "int8" || type == "short" || type == "int16" ||
                     type == "int" || type == "int32";
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "int" || type == "uint" || type == "int32" || type == "uint32") return 4;
    if (type == "float" || type == "float32") return 4;
    if (type == "double" || type == "float64") return 8;
    return 0;
}

std::vector<std::string_view> split_words(std::string_view line) {
    std::vector<std::string_view> words;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        size_t start = i;
        while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        if (i > start) words.push_back(line.substr(start, i - start));
    }
    return words;
}

bool parse_unsigned(std::string_view word, uint64_t* value) {
    auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), *value);
    return ec == std::errc() && end == word.data() + word.size();
}

// Why a PLY value does not belong in its property, or empty: a float must be finite, an integer
// must fit its type, and a face's vertex index must name one of the declared vertices.
std::string ply_value_problem(double value, const PlyProperty& prop, uint64_t vertices) {
    if (!std::isfinite(value)) return fmt::format("'{}' is not a finite number", value);
    if (prop.is_float) return {};
    int bits = 8 * prop.size;
    double lo = prop.is_signed ? -std::ldexp(1.0, bits - 1) : 0;
    double hi = std::ldexp(1.0, prop.is_signed ? bits - 1 : bits) - 1;
    if (value < lo || value > hi)
        return fmt::format("{} does not fit the property's type {}", value, prop.type);
    if (prop.is_face_indices && (value < 0 || value >= double(vertices)))
        return fmt::format("face refers to vertex {}, but the header declares {} vertices", value,
                           vertices);
    return {};
}

// One ASCII value of the property's type; throws at loc unless it is a number that belongs.
void check_ascii_ply_value(std::string_view word, const PlyProperty& prop, uint64_t vertices,
                           const SourceLoc& loc) {
    double value = 0;
    bool number = true;
    if (prop.is_float) {
        WordNumber r = read_float_word(word, &value, prop.size == 8);
        if (r == WordNumber::NotFinite)
            throw Error(loc, fmt::format("'{}' is not a finite number", shown_word(word)));
        number = r == WordNumber::Ok;
    } else {
        int64_t i = 0;
        number = read_integer_word(word, &i);
        value = double(i);
    }
    if (!number)
        throw Error(loc, fmt::format("'{}' is not a number of the property's type",
                                     shown_word(word)));
    std::string problem = ply_value_problem(value, prop, vertices);
    if (!problem.empty()) throw Error(loc, problem);
}

uint64_t read_binary_count(const std::string& data, size_t at, int size, bool big_endian) {
    uint64_t v = 0;
    for (int b = 0; b < size; ++b) {
        int shift = 8 * (big_endian ? size - 1 - b : b);
        v |= uint64_t(static_cast<unsigned char>(data[at + size_t(b)])) << shift;
    }
    return v;
}

// One binary value of the property's item type at data[at], as a double.
double read_binary_value(const std::string& data, size_t at, const PlyProperty& prop,
                         bool big_endian) {
    uint64_t bits = read_binary_count(data, at, prop.size, big_endian);
    if (prop.is_float && prop.size == 4) return double(std::bit_cast<float>(uint32_t(bits)));
    if (prop.is_float) return std::bit_cast<double>(bits);
    int width = 8 * prop.size;
    if (prop.is_signed && width < 64 && (bits >> (width - 1)) != 0) bits |= ~uint64_t(0) << width;
    return prop.is_signed ? double(int64_t(bits)) : double(bits);
}

// Checks a PLY file; returns it rewritten in the other byte order where assimp would misread it
// as it is, or else an empty string.
std::string check_ply_structure(const std::string& path, const SourceLoc& loc) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(loc, "cannot open file");
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

    // Header: one keyword per line, up to end_header.
    std::vector<PlyElement> elements;
    enum class Format { None, Ascii, BinaryLittle, BinaryBig } format = Format::None;
    size_t pos = 0, format_word = 0, format_word_size = 0;
    int line_number = 0;
    bool ended = false;
    auto header_error = [&](const std::string& message) {
        return Error(SourceLoc{path, line_number, 0}, message);
    };
    while (pos < data.size() && !ended) {
        size_t eol = data.find('\n', pos);
        if (eol == std::string::npos) break;
        std::string_view line(data.data() + pos, eol - pos);
        pos = eol + 1;
        ++line_number;
        // assimp's tokenizer stops at a NUL and so would read a different header than this one.
        for (char c : line)
            if ((static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') || c == 0x7f)
                throw header_error("control character in the PLY header");
        std::vector<std::string_view> words = split_words(line);
        if (line_number == 1) {
            if (words.size() != 1 || words[0] != "ply") throw header_error("not a PLY file");
            continue;
        }
        if (words.empty()) continue;
        std::string_view key = words[0];
        if (key == "comment" || key == "obj_info") continue;
        if (key == "end_header") {
            ended = true;
        } else if (key == "format") {
            if (words.size() != 3)
                throw header_error("PLY format line needs a format and a version");
            format_word = size_t(words[1].data() - data.data());
            format_word_size = words[1].size();
            if (words[1] == "ascii")
                format = Format::Ascii;
            else if (words[1] == "binary_little_endian")
                format = Format::BinaryLittle;
            else if (words[1] == "binary_big_endian")
                format = Format::BinaryBig;
            else
                throw header_error(fmt::format("unknown PLY format '{}'", words[1]));
        } else if (key == "element") {
            PlyElement element;
            if (words.size() != 3 || !parse_unsigned(words[2], &element.count))
                throw header_error("PLY element line needs a name and a count");
            element.name = std::string(words[1]);
            element.line = line_number;
            // assimp builds one triangle per strip (the last) and drops the rest silently.
            if (element.name == "tristrips")
                throw header_error("PLY triangle strips are not supported");
            elements.push_back(std::move(element));
        } else if (key == "property") {
            if (elements.empty()) throw header_error("PLY property before any element");
            PlyProperty prop;
            if (words.size() == 5 && words[1] == "list") {
                prop.is_list = true;
                prop.is_face_indices = elements.back().name == "face" &&
                                       (words[4] == "vertex_indices" || words[4] == "vertex_index");
                prop.count_size =
                    ply_type_size(words[2], &prop.count_is_float, &prop.count_is_signed);
                prop.type = std::string(words[3]);
                prop.size = ply_type_size(words[3], &prop.is_float, &prop.is_signed);
                if (prop.count_size == 0 || prop.count_is_float || prop.size == 0)
                    throw header_error("bad PLY list property types");
            } else if (words.size() == 3) {
                prop.type = std::string(words[1]);
                prop.size = ply_type_size(words[1], &prop.is_float, &prop.is_signed);
                if (prop.size == 0)
                    throw header_error(fmt::format("unknown PLY property type '{}'", words[1]));
            } else {
                throw header_error("bad PLY property line");
            }
            elements.back().properties.push_back(prop);
        } else {
            throw header_error(fmt::format("unknown PLY header keyword '{}'", key));
        }
    }
    if (!ended) throw Error(loc, "PLY header has no end_header line");
    if (format == Format::None) throw Error(loc, "PLY header has no format line");
    size_t faces = elements.size();
    for (size_t i = 0; i < elements.size(); ++i) {
        const std::string& name = elements[i].name;
        SourceLoc element_loc{path, elements[i].line, 0};
        if (name == "face" && faces < elements.size())
            throw Error(element_loc, "second PLY face element");
        if (name == "face") faces = i;
        if (name == "vertex" && std::any_of(elements.begin(), elements.begin() + std::ptrdiff_t(i),
                                            [](const PlyElement& e) { return e.name == "vertex"; }))
            throw Error(element_loc, "second PLY vertex element");
    }
    if (faces == elements.size()) throw Error(loc, "the file has no triangles (no PLY faces)");
    uint64_t vertices = 0;
    for (const PlyElement& element : elements)
        if (element.name == "vertex") vertices = element.count;
    // Measured: assimp's peak RSS reading binary PLY grids and triangle soups fits 420 bytes a
    // vertex and 160 a face (the file, its property tables, the aiMesh, then the TriangleMesh).
    // Checked once the body is known to hold the rows, so that a lying header is told as such.
    auto check_reading_memory = [&] {
        check_memory(SourceLoc{path, elements[faces].line, 0},
                     fmt::format("reading {} vertices and {} faces", vertices,
                                 elements[faces].count),
                     420 * vertices + 160 * elements[faces].count);
    };
    for (size_t i = 0; i < faces; ++i) {
        const std::string& name = elements[i].name;
        if (name != "vertex" && name != "edge" && name != "material")
            throw Error(SourceLoc{path, elements[i].line, 0},
                        fmt::format("PLY element '{}' before the faces is not supported", name));
    }

    if (format == Format::Ascii) {
        // One row per line, each with exactly the numbers its properties call for.
        for (const PlyElement& element : elements) {
            for (uint64_t row = 0; row < element.count; ++row) {
                if (pos >= data.size())
                    throw Error(SourceLoc{path, line_number, 0},
                                fmt::format("PLY file ends after {} of {} '{}' rows", row,
                                            element.count, element.name));
                size_t eol = data.find('\n', pos);
                if (eol == std::string::npos) eol = data.size();
                std::string_view line(data.data() + pos, eol - pos);
                pos = eol + 1;
                ++line_number;
                std::vector<std::string_view> words = split_words(line);
                SourceLoc row_loc{path, line_number, 0};
                size_t w = 0;
                for (const PlyProperty& prop : element.properties) {
                    uint64_t n = 1;
                    if (prop.is_list) {
                        if (w >= words.size() || !parse_unsigned(words[w], &n))
                            throw Error(row_loc,
                                        fmt::format("bad list count in '{}' row", element.name));
                        if (n == 0 && prop.is_face_indices)
                            throw Error(row_loc, "PLY face with no vertices");
                        ++w;
                    }
                    if (n > words.size() - w)
                        throw Error(row_loc,
                                    fmt::format("too few numbers in '{}' row", element.name));
                    for (uint64_t k = 0; k < n; ++k, ++w)
                        check_ascii_ply_value(words[w], prop, vertices, row_loc);
                }
                if (w != words.size())
                    throw Error(row_loc, fmt::format("too many numbers in '{}' row", element.name));
            }
        }
        check_reading_memory();
        return {};
    }

    // Binary: walk the rows, reading list counts, and never past the end of the data; every
    // value is checked, and an error names the element's header line and the row.
    const bool big_endian = format == Format::BinaryBig;
    const size_t body = pos;
    for (const PlyElement& element : elements) {
        bool fixed_size = true;
        uint64_t row_size = 0;
        for (const PlyProperty& prop : element.properties) {
            fixed_size = fixed_size && !prop.is_list;
            row_size += uint64_t(prop.size);
        }
        const SourceLoc element_loc{path, element.line, 0};
        auto truncated = [&](uint64_t row) {
            return Error(element_loc, fmt::format("PLY file ends inside '{}' row {} of {}",
                                                  element.name, row + 1, element.count));
        };
        // A declared count is measured against the file before any row is read.
        uint64_t left = data.size() - pos;
        if (fixed_size && row_size > 0 && element.count > left / row_size)
            throw truncated(left / row_size);
        if (element.properties.empty()) continue;  // Rows of no bytes, maybe very many.
        for (uint64_t row = 0; row < element.count; ++row) {
            for (const PlyProperty& prop : element.properties) {
                uint64_t n = 1;
                if (prop.is_list) {
                    if (uint64_t(prop.count_size) > data.size() - pos) throw truncated(row);
                    n = read_binary_count(data, pos, prop.count_size, big_endian);
                    if (prop.count_is_signed && (n >> (8 * prop.count_size - 1)) != 0)
                        throw Error(element_loc, fmt::format("negative list count in '{}' row {}",
                                                             element.name, row + 1));
                    if (n == 0 && prop.is_face_indices)
                        throw Error(element_loc,
                                    fmt::format("PLY face {} has no vertices", row + 1));
                    pos += size_t(prop.count_size);
                }
                if (n > (data.size() - pos) / uint64_t(prop.size)) throw truncated(row);
                for (uint64_t k = 0; k < n; ++k, pos += size_t(prop.size)) {
                    std::string problem = ply_value_problem(
                        read_binary_value(data, pos, prop, big_endian), prop, vertices);
                    if (!problem.empty())
                        throw Error(element_loc,
                                    fmt::format("'{}' row {}: {}", element.name, row + 1, problem));
                }
            }
        }
    }

    check_reading_memory();

    // assimp skips newlines after end_header even in a binary file, and would then read every
    // value one byte late. The first byte is the low byte of the first value in little-endian
    // order (about one file in 256) and its high byte in big-endian order, so swap the order.
    if (body >= data.size() || data[body] != '\n') return {};
    pos = body;
    for (const PlyElement& element : elements) {
        if (element.properties.empty()) continue;  // Rows of no bytes, maybe very many.
        for (uint64_t row = 0; row < element.count; ++row) {
            for (const PlyProperty& prop : element.properties) {
                uint64_t n = 1;
                if (prop.is_list) {
                    n = read_binary_count(data, pos, prop.count_size, big_endian);
                    std::reverse(&data[pos], &data[pos] + prop.count_size);
                    pos += size_t(prop.count_size);
                }
                for (uint64_t k = 0; k < n; ++k, pos += size_t(prop.size))
                    std::reverse(&data[pos], &data[pos] + prop.size);
            }
        }
    }
    if (data[body] == '\n')
        throw Error(loc, "binary PLY data starting with a newline byte is misread by assimp");
    return data.substr(0, format_word) +
           (big_endian ? "binary_little_endian" : "binary_big_endian") +
           data.substr(format_word + format_word_size);
}

// assimp allocates and clears a GLB chunk's declared length before it compares it with the file
// size: a few flipped bits in a 500-byte file cost seconds and gigabytes. Check the container.
void check_glb_structure(const std::string& path, const SourceLoc& loc) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(loc, "cannot open file");
    in.seekg(0, std::ios::end);
    const uint64_t file_size = uint64_t(in.tellg());
    in.seekg(0);
    auto read_u32 = [&](uint32_t* v) {
        unsigned char b[4];
        if (!in.read(reinterpret_cast<char*>(b), 4)) return false;
        *v = uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
        return true;
    };
    uint32_t magic = 0, version = 0, length = 0;
    if (!read_u32(&magic) || !read_u32(&version) || !read_u32(&length) || magic != 0x46546C67)
        throw Error(loc, "not a GLB file (no glTF header)");
    if (version != 2) throw Error(loc, fmt::format("GLB version {} (Lucent reads 2)", version));
    if (length > file_size)
        throw Error(loc, fmt::format("GLB header declares {} bytes but the file has {}", length,
                                     file_size));
    uint64_t pos = 12;
    for (int chunk = 0; pos < length; ++chunk) {
        uint32_t chunk_length = 0, chunk_type = 0;
        if (length - pos < 8 || !read_u32(&chunk_length) || !read_u32(&chunk_type))
            throw Error(loc, "GLB file ends inside a chunk header");
        if (chunk == 0 && chunk_type != 0x4E4F534A)
            throw Error(loc, "GLB file does not start with a JSON chunk");
        pos += 8;
        if (chunk_length > length - pos)
            throw Error(loc, fmt::format("GLB chunk {} runs past the end of the file", chunk));
        pos += chunk_length;
        in.seekg(std::streamoff(pos));
    }
}


// The image a glTF material slot names: a file beside the model (its URI percent-decoded if
// need be) or an image embedded in it ("*N"), whose encoded bytes are shared between slots.
class GltfTextures {
public:
    GltfTextures(const aiScene* scene, const std::string& path,
                 std::vector<std::string>* warnings)
        : m_scene(scene), m_path(path), m_warnings(warnings) {}

    FileTexture get(const aiMaterial* mat, aiTextureType type) {
        FileTexture t;
        aiString file;
        aiTextureMapMode modes[2] = {aiTextureMapMode_Wrap, aiTextureMapMode_Wrap};
        if (assimp_api().aiGetMaterialTexture(mat, type, 0, &file, nullptr, nullptr, nullptr,
                                              nullptr, modes, nullptr) != AI_SUCCESS ||
            file.length == 0)
            return t;
        // Lucent has one wrap mode for both axes; u's is taken.
        t.wrap = modes[0] == aiTextureMapMode_Clamp    ? "clamp"
                 : modes[0] == aiTextureMapMode_Mirror ? "mirror"
                                                       : "repeat";
        std::string name = file.C_Str();
        if (const aiTexture* embedded = m_scene->GetEmbeddedTexture(name.c_str())) {
            if (embedded->mHeight != 0 || !embedded->pcData) {
                warn("an embedded image that is not PNG or JPEG data is not supported (ignored)");
                return t;
            }
            auto& bytes = m_embedded[name];
            if (!bytes) {
                const auto* data = reinterpret_cast<const unsigned char*>(embedded->pcData);
                bytes = std::make_shared<const std::vector<unsigned char>>(
                    data, data + embedded->mWidth);
            }
            t.file = m_path + "#" + name;
            t.embedded = bytes;
            return t;
        }
        fs::path folder = fs::path(m_path).parent_path();
        fs::path file_path = (folder / name).lexically_normal();
        std::error_code ec;
        if (!fs::exists(file_path, ec) && name.find('%') != std::string::npos)
            file_path = (folder / percent_decoded(name)).lexically_normal();
        t.file = file_path.string();
        return t;
    }

private:
    static std::string percent_decoded(const std::string& s) {
        std::string out;
        for (size_t i = 0; i < s.size(); ++i) {
            int value = 0;
            if (s[i] == '%' && i + 2 < s.size() &&
                std::from_chars(s.data() + i + 1, s.data() + i + 3, value, 16).ptr ==
                    s.data() + i + 3) {
                out += char(value);
                i += 2;
            } else {
                out += s[i];
            }
        }
        return out;
    }
    void warn(const std::string& message) {
        if (m_warnings) m_warnings->push_back(m_path + ": warning: " + message);
    }

    const aiScene* m_scene;
    std::string m_path;
    std::vector<std::string>* m_warnings;
    std::map<std::string, std::shared_ptr<const std::vector<unsigned char>>> m_embedded;
};

// glTF's metallic-roughness material as assimp 5.2 hands it over: factors under AI_MATKEY_*,
// the packed metallic-roughness image in aiTextureType_UNKNOWN (also METALNESS and
// DIFFUSE_ROUGHNESS), base colour alpha as the opacity.
FileMaterial gltf_material(const aiMaterial* mat, GltfTextures& textures,
                           const std::string& path, std::vector<std::string>* warnings) {
    FileMaterial f;
    f.principled = true;
    aiString name;
    if (material_get(mat, AI_MATKEY_NAME, name)) f.name = name.C_Str();
    aiColor4D base(1, 1, 1, 1);
    if (!material_get(mat, AI_MATKEY_BASE_COLOR, base))
        material_get(mat, AI_MATKEY_COLOR_DIFFUSE, base);
    f.kd[0] = base.r;
    f.kd[1] = base.g;
    f.kd[2] = base.b;
    f.dissolve = base.a;
    // glTF's defaults when pbrMetallicRoughness leaves them out: a rough metal.
    f.metallic = 1;
    f.roughness = 1;
    material_get(mat, AI_MATKEY_METALLIC_FACTOR, f.metallic);
    material_get(mat, AI_MATKEY_ROUGHNESS_FACTOR, f.roughness);
    float ior = 1.5f;
    if (material_get(mat, AI_MATKEY_REFRACTI, ior) && ior > 0) f.ni = ior;
    else f.ni = 1.5f;
    material_get(mat, AI_MATKEY_TRANSMISSION_FACTOR, f.transmission);
    aiColor3D emissive(0, 0, 0);
    material_get(mat, AI_MATKEY_COLOR_EMISSIVE, emissive);
    float strength = 1;  // KHR_materials_emissive_strength
    material_get(mat, AI_MATKEY_EMISSIVE_INTENSITY, strength);
    f.ke[0] = emissive.r * strength;
    f.ke[1] = emissive.g * strength;
    f.ke[2] = emissive.b * strength;

    f.kd_scales_map = true;
    f.map_kd = textures.get(mat, aiTextureType_BASE_COLOR);
    if (f.map_kd.empty()) f.map_kd = textures.get(mat, aiTextureType_DIFFUSE);
    FileTexture packed = textures.get(mat, aiTextureType_UNKNOWN);
    if (packed.empty()) packed = textures.get(mat, aiTextureType_METALNESS);
    if (packed.empty()) packed = textures.get(mat, aiTextureType_DIFFUSE_ROUGHNESS);
    if (!packed.empty()) {
        f.map_roughness = f.map_metallic = packed;
        f.packed_metallic_roughness = true;
    }
    f.map_normal = textures.get(mat, aiTextureType_NORMALS);
    material_get(mat, AI_MATKEY_GLTF_TEXTURE_SCALE(aiTextureType_NORMALS, 0), f.normal_scale);
    f.map_ke = textures.get(mat, aiTextureType_EMISSIVE);

    aiString mode;
    if (material_get(mat, AI_MATKEY_GLTF_ALPHAMODE, mode)) {
        std::string m = mode.C_Str();
        if (m == "BLEND" && warnings)
            warnings->push_back(fmt::format(
                "{}: warning: material '{}': alphaMode BLEND is rendered as MASK with cutoff "
                "0.5",
                path, f.name));
        if (m == "MASK" || m == "BLEND") {
            f.alpha_mask = true;
            f.alpha_from_color = true;
            f.alpha_cutoff = 0.5f;
            if (m == "MASK") material_get(mat, AI_MATKEY_GLTF_ALPHACUTOFF, f.alpha_cutoff);
        }
    }
    // OPAQUE ignores alpha: the colour alone is kept.
    if (!f.alpha_mask) f.dissolve = 1;
    return f;
}

}  // namespace

bool is_assimp_mesh_file(const std::string& path) {
    std::string ext = lower_extension(path);
    return ext == ".ply" || ext == ".stl" || ext == ".gltf" || ext == ".glb";
}

TriangleMesh read_assimp_mesh(const std::string& path, std::vector<std::string>* warnings) {
    SourceLoc loc{path, 0, 0};
    std::error_code ec;
    if (!fs::exists(path, ec)) throw Error(loc, "no such file");
    if (fs::is_directory(path, ec)) throw Error(loc, "is a directory, not a mesh file");
    if (!is_assimp_mesh_file(path))
        throw Error(loc, "unknown mesh format (Lucent reads .ply, .stl, .gltf and .glb here)");

    if (fs::file_size(path, ec) == 0 && !ec) throw Error(loc, "the file is empty");
    const std::string ext = lower_extension(path);
    std::string swapped_ply;
    if (ext == ".ply") swapped_ply = check_ply_structure(path, loc);
    if (ext == ".glb") check_glb_structure(path, loc);

    // No DefaultLogger is created, so assimp logs to its silent NullLogger. Normals are not
    // generated: a file without them is shaded flat rather than with invented normals.
    // ValidateDataStructure runs before the other steps and rejects out-of-range face indices,
    // which JoinIdenticalVertices and Triangulate would otherwise read out of bounds.
    const unsigned flags = aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                           aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                           aiProcess_SortByPType;
    const AssimpApi& api = assimp_api();
    const aiScene* scene = nullptr;
    try {
        scene = swapped_ply.empty()
                    ? api.aiImportFile(path.c_str(), flags)
                    : api.aiImportFileFromMemory(swapped_ply.data(),
                                                 static_cast<unsigned>(swapped_ply.size()), flags,
                                                 "ply");
    } catch (const std::exception& e) {
        // assimp's C functions catch their own errors; anything a plugin throws past them too.
        throw Error(loc, std::string("cannot read mesh: ") + e.what());
    }
    if (!scene) {
        std::string msg = trimmed(api.aiGetErrorString());
        throw Error(loc, "cannot read mesh: " + (msg.empty() ? std::string("unknown error") : msg));
    }
    // Released however this function ends.
    std::unique_ptr<const aiScene, decltype(api.aiReleaseImport)> owned(scene,
                                                                        api.aiReleaseImport);

    // First pass: count, and decide whether normals, uvs and per-triangle materials are kept.
    size_t n_vertices = 0, n_triangles = 0, n_skipped = 0;
    bool all_normals = true, any_normals = false, all_uvs = true;
    std::set<unsigned> distinct_materials;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* am = scene->mMeshes[m];
        if (!am) continue;
        size_t triangles = 0;
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            if (am->mFaces[f].mNumIndices == 3)
                ++triangles;
            else
                ++n_skipped;  // Points and lines; polygons were triangulated already.
        }
        if (triangles == 0) continue;
        n_triangles += triangles;
        n_vertices += am->mNumVertices;
        if (!am->mVertices) throw Error(loc, "a mesh has no vertex positions");
        if (am->HasNormals())
            any_normals = true;
        else
            all_normals = false;
        if (!am->HasTextureCoords(0)) all_uvs = false;
        distinct_materials.insert(am->mMaterialIndex);
    }
    if (n_triangles == 0) throw Error(loc, "the file has no triangles");
    if (n_vertices > std::numeric_limits<uint32_t>::max())
        throw Error(loc, fmt::format("too many vertices ({})", n_vertices));
    if (n_skipped > 0 && warnings)
        warnings->push_back(
            fmt::format("{}: warning: skipped {} point and line primitives", path, n_skipped));
    if (!all_normals && any_normals && warnings)
        warnings->push_back(path + ": warning: normals dropped: some parts of the mesh have none");
    bool per_triangle_materials = distinct_materials.size() > 1;

    TriangleMesh mesh;
    // glTF's materials become the mesh's own; assimp appends a default material after them,
    // which primitives without one use (-1 here: the scene's default).
    const bool gltf = ext == ".gltf" || ext == ".glb";
    const unsigned gltf_materials = gltf && scene->mNumMaterials > 0 ? scene->mNumMaterials - 1 : 0;
    bool uses_file_material = false;
    for (unsigned m : distinct_materials) uses_file_material |= m < gltf_materials;
    if (uses_file_material) {
        GltfTextures textures(scene, path, warnings);
        for (unsigned m = 0; m < gltf_materials; ++m)
            mesh.file_materials.push_back(
                gltf_material(scene->mMaterials[m], textures, path, warnings));
        per_triangle_materials = true;
    }
    mesh.name = fs::path(path).filename().string();
    mesh.positions.reserve(n_vertices);
    if (all_normals) mesh.normals.reserve(n_vertices);
    if (all_uvs) mesh.uvs.reserve(n_vertices);
    mesh.indices.reserve(3 * n_triangles);
    if (per_triangle_materials) mesh.materials.reserve(n_triangles);

    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* am = scene->mMeshes[m];
        if (!am) continue;
        bool has_triangles = false;
        for (unsigned f = 0; f < am->mNumFaces && !has_triangles; ++f)
            has_triangles = am->mFaces[f].mNumIndices == 3;
        if (!has_triangles) continue;

        const auto base = static_cast<uint32_t>(mesh.positions.size());
        for (unsigned v = 0; v < am->mNumVertices; ++v) {
            const aiVector3D& p = am->mVertices[v];
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                throw Error(loc, "vertex coordinate is not a finite number");
            mesh.positions.emplace_back(p.x, p.y, p.z);
            if (all_normals) {
                const aiVector3D& n = am->mNormals[v];
                Normal3f nn(n.x, n.y, n.z);
                float len = length(nn);
                mesh.normals.push_back(len > 0 && std::isfinite(len) ? nn * (1 / len)
                                                                     : Normal3f(0, 0, 0));
            }
            if (all_uvs) {
                const aiVector3D& t = am->mTextureCoords[0][v];
                mesh.uvs.push_back({t.x, t.y});
            }
        }
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            const aiFace& face = am->mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (int k = 0; k < 3; ++k) {
                if (face.mIndices[k] >= am->mNumVertices)
                    throw Error(loc, fmt::format("face refers to vertex {} of {}",
                                                 face.mIndices[k] + 1, am->mNumVertices));
                mesh.indices.push_back(base + face.mIndices[k]);
            }
            if (!per_triangle_materials) continue;
            int material = int(am->mMaterialIndex);
            if (uses_file_material && am->mMaterialIndex >= gltf_materials) material = -1;
            mesh.materials.push_back(material);
        }
    }
    return mesh;
}

}  // namespace lucent
