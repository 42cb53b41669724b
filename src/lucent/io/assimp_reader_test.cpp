// SPDX-License-Identifier: MIT
// Unit tests of the assimp mesh reader: PLY, STL and glTF files written here byte by byte, and
// corrupt input that must throw Error rather than crash.
#include "lucent/io/assimp_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "lucent/core/error.h"
#include "test_helpers.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;
using testing::contains;

// A fresh directory under the system temp dir, removed again when the test ends.
class TempDir {
public:
    explicit TempDir(const std::string& name)
        : m_path(fs::temp_directory_path() / ("lucent-assimp-test-" + name)) {
        fs::remove_all(m_path);
        fs::create_directories(m_path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(m_path, ec);
    }
    /// Writes `bytes` to `file` in this directory and returns its full path.
    std::string write(const std::string& file, const std::string& bytes) const {
        fs::path p = m_path / file;
        std::ofstream out(p, std::ios::binary);
        out.write(bytes.data(), std::streamsize(bytes.size()));
        return p.string();
    }

private:
    fs::path m_path;
};

// Little-endian writers, so that the binary files do not depend on the host's byte order.
void put_u8(std::string& s, uint8_t v) { s.push_back(char(v)); }
void put_u16(std::string& s, uint16_t v) {
    for (int i = 0; i < 2; ++i) s.push_back(char((v >> (8 * i)) & 0xff));
}
void put_u32(std::string& s, uint32_t v) {
    for (int i = 0; i < 4; ++i) s.push_back(char((v >> (8 * i)) & 0xff));
}
void put_i32(std::string& s, int32_t v) { put_u32(s, uint32_t(v)); }
void put_f32(std::string& s, float f) {
    uint32_t bits;
    std::memcpy(&bits, &f, 4);
    put_u32(s, bits);
}

std::string base64(const std::string& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        uint32_t n = uint32_t(uint8_t(bytes[i])) << 16;
        if (i + 1 < bytes.size()) n |= uint32_t(uint8_t(bytes[i + 1])) << 8;
        if (i + 2 < bytes.size()) n |= uint32_t(uint8_t(bytes[i + 2]));
        out += table[(n >> 18) & 63];
        out += table[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? table[n & 63] : '=';
    }
    return out;
}

// The Error that reading `path` throws; records a failure if it throws none.
Error read_error(const std::string& path) {
    try {
        read_assimp_mesh(path);
    } catch (const Error& e) {
        return e;
    }
    ADD_FAILURE() << "no error for " << path;
    return Error("no error");
}

float triangle_area(const TriangleMesh& mesh, size_t tri) {
    Vector3f e1 = mesh.vertex(tri, 1) - mesh.vertex(tri, 0);
    Vector3f e2 = mesh.vertex(tri, 2) - mesh.vertex(tri, 0);
    return 0.5f * length(cross(e1, e2));
}

// The unit square in z = 0, split into two triangles facing +z: the geometry of every PLY and
// STL file below. Vertex order may change (JoinIdenticalVertices), so check corners and area.
void expect_unit_square(const TriangleMesh& mesh) {
    ASSERT_EQ(mesh.triangle_count(), 2u);
    float area = 0;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        area += triangle_area(mesh, t);
        Vector3f n =
            cross(mesh.vertex(t, 1) - mesh.vertex(t, 0), mesh.vertex(t, 2) - mesh.vertex(t, 0));
        EXPECT_GT(n.z, 0) << "triangle " << t << " is not counter-clockwise seen from +z";
        for (int k = 0; k < 3; ++k) {
            const Point3f& p = mesh.vertex(t, k);
            EXPECT_TRUE(std::abs(p.x) < 1e-6f || std::abs(p.x - 1) < 1e-6f) << p.x;
            EXPECT_TRUE(std::abs(p.y) < 1e-6f || std::abs(p.y - 1) < 1e-6f) << p.y;
            EXPECT_NEAR(p.z, 0, 1e-6f);
        }
    }
    EXPECT_NEAR(area, 1, 1e-5f);
    for (uint32_t i : mesh.indices) EXPECT_LT(i, mesh.positions.size());
    EXPECT_TRUE(mesh.materials.empty());
}

void expect_normals_plus_z(const TriangleMesh& mesh) {
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (const Normal3f& n : mesh.normals) {
        EXPECT_NEAR(n.x, 0, 1e-6f);
        EXPECT_NEAR(n.y, 0, 1e-6f);
        EXPECT_NEAR(n.z, 1, 1e-6f);
    }
}

constexpr const char* kSquareVertices = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
constexpr const char* kSquareVerticesWithNormals =
    "0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0 1\n0 1 0 0 0 1\n";

std::string ascii_ply(bool normals, const std::string& vertices, const std::string& faces,
                      int n_faces) {
    std::string s =
        "ply\nformat ascii 1.0\nelement vertex 4\n"
        "property float x\nproperty float y\nproperty float z\n";
    if (normals) s += "property float nx\nproperty float ny\nproperty float nz\n";
    s += "element face " + std::to_string(n_faces) + "\n";
    s += "property list uchar int vertex_indices\nend_header\n";
    return s + vertices + faces;
}

// The unit square as binary PLY; `x0` replaces the first corner's x (0) when given.
std::string binary_ply(bool normals, bool big_endian = false, float x0 = 0) {
    std::string s = std::string("ply\nformat ") +
                    (big_endian ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex 4\n"
                    "property float x\nproperty float y\nproperty float z\n";
    if (normals) s += "property float nx\nproperty float ny\nproperty float nz\n";
    s += "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
    // Values are written little-endian and reversed in place for big-endian files.
    auto put = [&](auto put_le, auto value) {
        size_t start = s.size();
        put_le(s, value);
        if (big_endian) std::reverse(s.begin() + std::ptrdiff_t(start), s.end());
    };
    const float corners[4][3] = {{x0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    for (const auto& c : corners) {
        for (float x : c) put(put_f32, x);
        if (normals)
            for (float n : {0.f, 0.f, 1.f}) put(put_f32, n);
    }
    for (const auto& face : {std::array<int32_t, 3>{0, 1, 2}, std::array<int32_t, 3>{0, 2, 3}}) {
        put_u8(s, 3);
        for (int32_t i : face) put(put_i32, i);
    }
    return s;
}

TEST(AssimpReader, RecognisesExtensionsInAnyCase) {
    EXPECT_TRUE(is_assimp_mesh_file("a.ply"));
    EXPECT_TRUE(is_assimp_mesh_file("dir/a.STL"));
    EXPECT_TRUE(is_assimp_mesh_file("a.Gltf"));
    EXPECT_TRUE(is_assimp_mesh_file("a.GLB"));
    EXPECT_FALSE(is_assimp_mesh_file("a.obj"));
    EXPECT_FALSE(is_assimp_mesh_file("ply"));
    EXPECT_FALSE(is_assimp_mesh_file("a.ply.txt"));
}

TEST(AssimpReader, AsciiPlyTriangles) {
    TempDir dir("ascii-ply");
    TriangleMesh mesh = read_assimp_mesh(
        dir.write("square.ply", ascii_ply(false, kSquareVertices, "3 0 1 2\n3 0 2 3\n", 2)));
    expect_unit_square(mesh);
    EXPECT_EQ(mesh.positions.size(), 4u);
    EXPECT_TRUE(mesh.normals.empty());
    EXPECT_TRUE(mesh.uvs.empty());
    EXPECT_EQ(mesh.name, "square.ply");
}

TEST(AssimpReader, AsciiPlyWithNormals) {
    TempDir dir("ascii-ply-normals");
    TriangleMesh mesh = read_assimp_mesh(dir.write(
        "square.ply", ascii_ply(true, kSquareVerticesWithNormals, "3 0 1 2\n3 0 2 3\n", 2)));
    expect_unit_square(mesh);
    expect_normals_plus_z(mesh);
}

TEST(AssimpReader, AsciiPlyQuadIsTriangulated) {
    TempDir dir("ascii-ply-quad");
    TriangleMesh mesh = read_assimp_mesh(
        dir.write("quad.ply", ascii_ply(false, kSquareVertices, "4 0 1 2 3\n", 1)));
    expect_unit_square(mesh);
    EXPECT_TRUE(mesh.normals.empty());
}

TEST(AssimpReader, BinaryPly) {
    TempDir dir("binary-ply");
    TriangleMesh plain = read_assimp_mesh(dir.write("plain.ply", binary_ply(false)));
    expect_unit_square(plain);
    EXPECT_TRUE(plain.normals.empty());
    TriangleMesh with_normals = read_assimp_mesh(dir.write("normals.ply", binary_ply(true)));
    expect_unit_square(with_normals);
    expect_normals_plus_z(with_normals);
    TriangleMesh big_endian = read_assimp_mesh(dir.write("big.ply", binary_ply(true, true)));
    expect_unit_square(big_endian);
    expect_normals_plus_z(big_endian);
}

// assimp skips newline bytes after end_header, so a little-endian file whose first value has
// 0x0a as its low byte would be read one byte late; the reader hands it over byte-swapped.
TEST(AssimpReader, BinaryPlyWhoseDataStartsWithNewlineByte) {
    TempDir dir("binary-ply-newline");
    uint32_t bits = 0x3f80000a;  // Just above 1.
    float x0;
    std::memcpy(&x0, &bits, 4);
    for (bool big_endian : {false, true}) {
        std::string ply = binary_ply(false, big_endian, x0);
        ASSERT_EQ(ply[ply.find("end_header\n") + 11 + (big_endian ? 3 : 0)], '\n');
        TriangleMesh mesh = read_assimp_mesh(dir.write("newline.ply", ply));
        ASSERT_EQ(mesh.triangle_count(), 2u) << big_endian;
        std::vector<Point3f> expected = {{x0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
        for (const Point3f& p : mesh.positions) {
            bool found = false;
            for (const Point3f& q : expected) found |= p.x == q.x && p.y == q.y && p.z == q.z;
            EXPECT_TRUE(found) << p.x << " " << p.y << " " << p.z;
        }
    }
}

// assimp loses its place after an element of another name before the faces, and corrupts its
// heap (double free) on a second vertex element.
TEST(AssimpReader, PlyElementsAssimpMisreadsAreErrors) {
    TempDir dir("ply-elements");
    std::string extra = "element extra 1\nproperty float quality\n";
    std::string ply = ascii_ply(false, kSquareVertices, "3 0 1 2\n3 0 2 3\n", 2);
    std::string before = ply;
    before.insert(before.find("element face"), extra);
    before.insert(before.find("3 0 1 2"), "0.5\n");
    Error e = read_error(dir.write("before.ply", before));
    EXPECT_TRUE(contains(e.message(), "'extra' before the faces")) << e.message();
    EXPECT_EQ(e.loc().line, 7);
    std::string after = ply;
    after.insert(after.find("end_header"), extra);
    expect_unit_square(read_assimp_mesh(dir.write("after.ply", after + "0.5\n")));
    std::string twice = ply;
    twice.insert(twice.find("element face"), "element vertex 1\nproperty float x\n");
    twice.insert(twice.find("3 0 1 2"), "0\n");
    e = read_error(dir.write("twice.ply", twice));
    EXPECT_TRUE(contains(e.message(), "second PLY vertex element")) << e.message();
}

// assimp 5.2.5 reads a "tristrips" element but keeps only the last triangle of each strip (one
// of two here), so the reader refuses strips rather than drop geometry without a word.
TEST(AssimpReader, PlyTriangleStripsAreRefused) {
    TempDir dir("ply-tristrip");
    std::string ply =
        "ply\nformat ascii 1.0\nelement vertex 4\n"
        "property float x\nproperty float y\nproperty float z\n"
        "element tristrips 1\nproperty list int int vertex_indices\nend_header\n";
    ply += kSquareVertices;
    ply += "4 0 1 3 2\n";
    Error e = read_error(dir.write("strip.ply", ply));
    EXPECT_TRUE(contains(e.message(), "triangle strips are not supported")) << e.message();
    EXPECT_EQ(e.loc().line, 7);
}

constexpr const char* kStlFacets[2][3] = {{"0 0 0", "1 0 0", "1 1 0"}, {"0 0 0", "1 1 0", "0 1 0"}};

TEST(AssimpReader, AsciiStl) {
    TempDir dir("ascii-stl");
    std::string stl = "solid square\n";
    for (const auto& facet : kStlFacets) {
        stl += "facet normal 0 0 1\n outer loop\n";
        for (const char* v : facet) stl += std::string("  vertex ") + v + "\n";
        stl += " endloop\nendfacet\n";
    }
    stl += "endsolid square\n";
    TriangleMesh mesh = read_assimp_mesh(dir.write("square.stl", stl));
    expect_unit_square(mesh);
    expect_normals_plus_z(mesh);
}

TEST(AssimpReader, BinaryStl) {
    TempDir dir("binary-stl");
    // The 80-byte header must not start with "solid", or the file is taken for ASCII.
    std::string stl(80, ' ');
    stl.replace(0, 12, "binary-lucnt");
    put_u32(stl, 2);
    const float facets[2][3][3] = {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}},
                                   {{0, 0, 0}, {1, 1, 0}, {0, 1, 0}}};
    for (const auto& facet : facets) {
        put_f32(stl, 0);
        put_f32(stl, 0);
        put_f32(stl, 1);
        for (const auto& v : facet)
            for (float x : v) put_f32(stl, x);
        put_u16(stl, 0);
    }
    TriangleMesh mesh = read_assimp_mesh(dir.write("square.stl", stl));
    expect_unit_square(mesh);
    expect_normals_plus_z(mesh);
}

// One triangle (0,0,0) (1,0,0) (0,1,0) with 16-bit indices: 36 bytes of positions, 6 of indices
// and 2 of padding so that the buffer length is a multiple of 4.
std::string triangle_buffer() {
    std::string b;
    for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put_f32(b, x);
    for (uint16_t i : {0, 1, 2}) put_u16(b, i);
    put_u16(b, 0);
    return b;
}

// The glTF JSON for the triangle under a node translated by (2, 3, 4); `buffer` is the whole
// buffers[0] object.
std::string triangle_gltf_json(const std::string& buffer) {
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
           R"("nodes":[{"mesh":0,"translation":[2,3,4]}],)"
           R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
           R"("buffers":[)" +
           buffer +
           R"(],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36,"target":34962},)"
           R"({"buffer":0,"byteOffset":36,"byteLength":6,"target":34963}],)"
           R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
           R"("min":[0,0,0],"max":[1,1,0]},)"
           R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})";
}

std::string triangle_glb() {
    std::string json = triangle_gltf_json(R"({"byteLength":44})");
    while (json.size() % 4 != 0) json += ' ';
    std::string bin = triangle_buffer();
    std::string glb;
    put_u32(glb, 0x46546C67);  // "glTF"
    put_u32(glb, 2);
    put_u32(glb, uint32_t(12 + 8 + json.size() + 8 + bin.size()));
    put_u32(glb, uint32_t(json.size()));
    put_u32(glb, 0x4E4F534A);  // "JSON"
    glb += json;
    put_u32(glb, uint32_t(bin.size()));
    put_u32(glb, 0x004E4942);  // "BIN\0"
    return glb + bin;
}

void expect_translated_triangle(const TriangleMesh& mesh) {
    ASSERT_EQ(mesh.triangle_count(), 1u);
    ASSERT_EQ(mesh.positions.size(), 3u);
    const float expected[3][3] = {{2, 3, 4}, {3, 3, 4}, {2, 4, 4}};
    for (int k = 0; k < 3; ++k) {
        const Point3f& p = mesh.vertex(0, k);
        EXPECT_NEAR(p.x, expected[k][0], 1e-6f) << "corner " << k;
        EXPECT_NEAR(p.y, expected[k][1], 1e-6f) << "corner " << k;
        EXPECT_NEAR(p.z, expected[k][2], 1e-6f) << "corner " << k;
    }
    EXPECT_TRUE(mesh.normals.empty());
    EXPECT_TRUE(mesh.materials.empty());
}

TEST(AssimpReader, GltfWithEmbeddedBufferAppliesNodeTranslation) {
    TempDir dir("gltf");
    std::string buffer = R"({"byteLength":44,"uri":"data:application/octet-stream;base64,)" +
                         base64(triangle_buffer()) + R"("})";
    expect_translated_triangle(
        read_assimp_mesh(dir.write("triangle.gltf", triangle_gltf_json(buffer))));
}

TEST(AssimpReader, GlbAppliesNodeTranslation) {
    TempDir dir("glb");
    expect_translated_triangle(read_assimp_mesh(dir.write("triangle.glb", triangle_glb())));
}

// Two triangle primitives with different materials, only the first with normals, and a points
// primitive: materials per triangle, no normals at all, and a warning for the three points.
TEST(AssimpReader, GltfMixedPrimitives) {
    TempDir dir("gltf-mixed");
    std::string b = triangle_buffer();
    for (int i = 0; i < 3; ++i) {
        put_f32(b, 0);
        put_f32(b, 0);
        put_f32(b, 1);
    }
    std::string json =
        R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
        R"("materials":[{"name":"red"},{"name":"blue"}],)"
        R"("meshes":[{"primitives":[)"
        R"({"attributes":{"POSITION":0,"NORMAL":2},"indices":1,"material":0},)"
        R"({"attributes":{"POSITION":0},"indices":1,"material":1},)"
        R"({"attributes":{"POSITION":0},"mode":0,"material":1}]}],)"
        R"("buffers":[{"byteLength":80,"uri":"data:application/octet-stream;base64,)" +
        base64(b) +
        R"("}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},)"
        R"({"buffer":0,"byteOffset":36,"byteLength":6},)"
        R"({"buffer":0,"byteOffset":44,"byteLength":36}],)"
        R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
        R"("min":[0,0,0],"max":[1,1,0]},)"
        R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"},)"
        R"({"bufferView":2,"componentType":5126,"count":3,"type":"VEC3"}]})";
    std::vector<std::string> warnings;
    TriangleMesh mesh = read_assimp_mesh(dir.write("mixed.gltf", json), &warnings);
    ASSERT_EQ(mesh.triangle_count(), 2u);
    EXPECT_TRUE(mesh.normals.empty());
    ASSERT_EQ(mesh.materials.size(), 2u);
    EXPECT_NE(mesh.materials[0], mesh.materials[1]);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_TRUE(contains(warnings[0], "skipped 3 point")) << warnings[0];
    EXPECT_TRUE(contains(warnings[1], "normals dropped")) << warnings[1];
}

// Every cut of the body must fail; assimp alone accepts most of them with garbage indices.
TEST(AssimpReader, TruncatedBinaryPlyIsAnError) {
    TempDir dir("truncated-ply");
    std::string ply = binary_ply(true);
    size_t body = ply.find("end_header\n") + 11;
    for (size_t cut = body; cut < ply.size(); ++cut) {
        std::string path = dir.write("cut" + std::to_string(cut) + ".ply", ply.substr(0, cut));
        EXPECT_TRUE(contains(read_error(path).message(), "PLY file ends")) << cut;
    }
}

// assimp 5.2.5 loops forever on a PLY header without end_header.
TEST(AssimpReader, PlyHeaderWithoutEndIsAnError) {
    TempDir dir("ply-header-cut");
    std::string ply = binary_ply(false);
    for (size_t cut : {size_t(4), size_t(40), ply.find("end_header") + 7}) {
        std::string path = dir.write("cut" + std::to_string(cut) + ".ply", ply.substr(0, cut));
        EXPECT_TRUE(contains(read_error(path).message(), "no end_header")) << cut;
    }
}

// A NUL where a property name should be: assimp then reads faces with no indices and aborts.
TEST(AssimpReader, PlyHeaderWithNulIsAnError) {
    TempDir dir("ply-header-nul");
    std::string ply = binary_ply(false);
    ply[ply.find("float z") + 6] = '\0';
    Error e = read_error(dir.write("nul.ply", ply));
    EXPECT_TRUE(contains(e.message(), "control character")) << e.message();
    EXPECT_EQ(e.loc().line, 6);
}

TEST(AssimpReader, TruncatedAsciiPlyIsAnError) {
    TempDir dir("truncated-ascii-ply");
    std::string ply = ascii_ply(false, kSquareVertices, "3 0 1 2\n3 0 2 3\n", 2);
    for (size_t cut : {ply.size() - 3, ply.size() - 9, ply.size() - 20, ply.size() - 30})
        read_error(dir.write("cut" + std::to_string(cut) + ".ply", ply.substr(0, cut)));
    Error e = read_error(dir.write("short.ply", ply.substr(0, ply.size() - 8)));
    EXPECT_TRUE(contains(e.message(), "ends after 1 of 2 'face' rows")) << e.message();
}

// A face with no vertices trips an ai_assert (an abort in Debian's build) in Triangulate.
TEST(AssimpReader, PlyFaceWithoutVerticesIsAnError) {
    TempDir dir("ply-empty-face");
    Error e = read_error(
        dir.write("empty-face.ply", ascii_ply(false, kSquareVertices, "3 0 1 2\n0\n", 2)));
    EXPECT_TRUE(contains(e.message(), "face with no vertices")) << e.message();
    EXPECT_EQ(e.loc().line, 15);
    std::string ply = binary_ply(false);
    ply[ply.size() - 13] = 0;  // The second face's count, followed by 12 bytes of indices.
    e = read_error(dir.write("empty-face-binary.ply", ply));
    EXPECT_TRUE(contains(e.message(), "face 2 has no vertices")) << e.message();
}

TEST(AssimpReader, GarbageGlbIsAnError) {
    TempDir dir("garbage-glb");
    std::string garbage;
    uint32_t state = 12111;
    for (int i = 0; i < 512; ++i) {
        state = state * 1664525u + 1013904223u;
        garbage.push_back(char(state >> 24));
    }
    read_error(dir.write("garbage.glb", garbage));
    // A valid header followed by garbage, and a valid file cut short.
    std::string header;
    put_u32(header, 0x46546C67);
    put_u32(header, 2);
    put_u32(header, 524);
    read_error(dir.write("header.glb", header + garbage));
    std::string glb = triangle_glb();
    read_error(dir.write("cut.glb", glb.substr(0, glb.size() - 20)));
    // A JSON chunk length of about 2 GB: assimp alone allocates and clears it before noticing.
    glb[15] = char(0x75);
    Error e = read_error(dir.write("huge-chunk.glb", glb));
    EXPECT_TRUE(contains(e.message(), "runs past the end")) << e.message();
}

TEST(AssimpReader, EmptyFileIsAnError) {
    TempDir dir("empty");
    for (const char* name : {"empty.ply", "empty.stl", "empty.gltf", "empty.glb"})
        EXPECT_EQ(read_error(dir.write(name, "")).message(), "the file is empty") << name;
}

TEST(AssimpReader, MissingFileIsAnError) {
    Error e = read_error((fs::temp_directory_path() / "lucent-assimp-test-missing.ply").string());
    EXPECT_EQ(e.message(), "no such file");
    EXPECT_TRUE(contains(e.loc().file, "lucent-assimp-test-missing.ply"));
}

TEST(AssimpReader, UnknownExtensionIsAnError) {
    TempDir dir("unknown-extension");
    Error e =
        read_error(dir.write("square.xyz", ascii_ply(false, kSquareVertices, "3 0 1 2\n", 1)));
    EXPECT_TRUE(contains(e.message(), "unknown mesh format")) << e.message();
}

TEST(AssimpReader, NanCoordinateIsAnError) {
    TempDir dir("nan");
    Error e = read_error(dir.write(
        "nan.ply", ascii_ply(false, "0 0 0\n1 nan 0\n1 1 0\n0 1 0\n", "3 0 1 2\n3 0 2 3\n", 2)));
    EXPECT_TRUE(contains(e.message(), "not a finite number")) << e.message();
}

// The header takes 9 lines, so the first vertex is on line 10 and the first face on line 14.
TEST(AssimpReader, BadAsciiPlyNumbersNameTheirLine) {
    TempDir dir("ascii-numbers");
    const std::string faces = "3 0 1 2\n3 0 2 3\n";
    struct Case {
        std::string vertices, faces, message;
        int line;
    } cases[] = {
        {"0 0 0\n1 0 0\n1 inf 0\n0 1 0\n", faces, "'inf' is not a finite number", 12},
        {"0 0 0\n1 0 1e999\n1 1 0\n0 1 0\n", faces, "'1e999' is not a finite number", 11},
        {"0 0 0\n1 0 0\n1 1 0\n0 one 0\n", faces, "'one' is not a number of the property's type",
         13},
        {kSquareVertices, "3 0 1 2\n3 0 2 4\n",
         "face refers to vertex 4, but the header declares 4 vertices", 15},
        {kSquareVertices, "3 0 1 2\n3 0 -2 3\n",
         "face refers to vertex -2, but the header declares 4 vertices", 15},
        {kSquareVertices, "3 0 1 2\n3 0 2.5 3\n",
         "'2.5' is not a number of the property's type", 15},
    };
    for (const Case& c : cases) {
        Error e = read_error(dir.write("bad.ply", ascii_ply(false, c.vertices, c.faces, 2)));
        EXPECT_EQ(e.loc().line, c.line) << c.message;
        EXPECT_EQ(e.message(), c.message);
    }
}

TEST(AssimpReader, BadBinaryPlyValuesNameTheElementAndRow) {
    TempDir dir("binary-values");
    for (bool big_endian : {false, true}) {
        Error nan = read_error(
            dir.write("nan.ply", binary_ply(false, big_endian, std::nanf(""))));
        EXPECT_EQ(nan.loc().line, 3);  // element vertex 4
        EXPECT_EQ(nan.message(), "'vertex' row 1: 'nan' is not a finite number");
        std::string ply = binary_ply(false, big_endian);
        // The last index of the second face, the file's last four bytes, becomes 9.
        std::string nine(4, '\0');
        nine[big_endian ? 3 : 0] = 9;
        ply.replace(ply.size() - 4, 4, nine);
        Error index = read_error(dir.write("index.ply", ply));
        EXPECT_EQ(index.loc().line, 7);  // element face 2
        EXPECT_EQ(index.message(),
                  "'face' row 2: face refers to vertex 9, but the header declares 4 vertices");
    }
}

TEST(AssimpReader, ABillionDeclaredVerticesInATinyFileAreRefusedAtTheirLine) {
    TempDir dir("billion");
    std::string ply = binary_ply(false);
    ply.replace(ply.find("vertex 4"), 8, "vertex 1000000000");
    Error e = read_error(dir.write("huge.ply", ply));
    EXPECT_EQ(e.loc().line, 3);
    EXPECT_EQ(e.message(), "PLY file ends inside 'vertex' row 7 of 1000000000");
}

TEST(AssimpReader, IndexOutOfRangeIsAnError) {
    TempDir dir("bad-index");
    Error e = read_error(
        dir.write("bad.ply", ascii_ply(false, kSquareVertices, "3 0 1 7\n3 0 2 3\n", 2)));
    EXPECT_EQ(e.loc().line, 14);
    EXPECT_EQ(e.message(), "face refers to vertex 7, but the header declares 4 vertices");
}

TEST(AssimpReader, NoTrianglesIsAnError) {
    TempDir dir("no-triangles");
    std::string ply =
        "ply\nformat ascii 1.0\nelement vertex 4\n"
        "property float x\nproperty float y\nproperty float z\nend_header\n";
    read_error(dir.write("points.ply", ply + kSquareVertices));
}

}  // namespace
}  // namespace lucent
