// SPDX-License-Identifier: MIT
// PLY triangle strips, ASCII and binary, through read_any_mesh.
#include "lucent/io/ply_reader.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "lucent/core/error.h"
#include "lucent/io/mesh_reader.h"

namespace lucent {
namespace {
namespace fs = std::filesystem;

fs::path write(const std::string& name, const std::string& bytes) {
    fs::path dir = fs::temp_directory_path() / "lucent-ply-test";
    fs::create_directories(dir);
    fs::path p = dir / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
}

// Five vertices along a zig-zag; the strip 0 1 2 3 4 makes three triangles, -1 restarts.
const char* kStripHeader =
    "element vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
    "element tristrips 1\nproperty list int int vertex_indices\nend_header\n";

void expect_consistent_winding(const TriangleMesh& m) {
    // Every triangle of the flat strip faces +z: the strip's alternate flips were undone.
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        Vector3f n = cross(m.vertex(t, 1) - m.vertex(t, 0), m.vertex(t, 2) - m.vertex(t, 0));
        EXPECT_GT(n.z, 0) << "triangle " << t;
    }
}

TEST(PlyReader, AsciiTriangleStripsMakeEveryTriangle) {
    std::string ply = std::string("ply\nformat ascii 1.0\n") + kStripHeader +
                      "0 0 0\n0 1 0\n1 0 0\n1 1 0\n2 0 0\n"
                      "8 0 1 2 3 -1 2 3 4\n";  // strip 0 1 2 3 (2 triangles), then 2 3 4 (1)
    fs::path p = write("strip.ply", ply);
    EXPECT_TRUE(ply_has_triangle_strips(p.string()));
    TriangleMesh m = read_any_mesh(p.string());
    EXPECT_EQ(m.triangle_count(), 3u);
    EXPECT_EQ(m.positions.size(), 5u);
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        Vector3f n = cross(m.vertex(t, 1) - m.vertex(t, 0), m.vertex(t, 2) - m.vertex(t, 0));
        EXPECT_NE(n.z, 0);
    }
}

TEST(PlyReader, BinaryStripsInBothByteOrders) {
    for (bool big : {false, true}) {
        std::string body;
        auto put = [&](const void* v, size_t n) {
            std::string bytes(static_cast<const char*>(v), n);
            if (big) std::reverse(bytes.begin(), bytes.end());
            body += bytes;
        };
        const float verts[5][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}};
        for (const auto& v : verts)
            for (float c : v) put(&c, 4);
        const int32_t list[] = {5, 0, 1, 2, 3, 4};
        for (int32_t i : list) put(&i, 4);
        std::string ply = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                          " 1.0\n" + kStripHeader + body;
        TriangleMesh m = read_any_mesh(write(big ? "big.ply" : "little.ply", ply).string());
        ASSERT_EQ(m.triangle_count(), 3u) << (big ? "big" : "little");
        EXPECT_FLOAT_EQ(m.positions[4].y, 2);
        expect_consistent_winding(m);
    }
}

TEST(PlyReader, TruncatedOrBadStripsAreErrors) {
    std::string head = std::string("ply\nformat ascii 1.0\n") + kStripHeader;
    EXPECT_THROW(read_any_mesh(write("short.ply", head + "0 0 0\n0 1 0\n").string()), Error);
    EXPECT_THROW(read_any_mesh(write("index.ply", head + "0 0 0\n0 1 0\n1 0 0\n1 1 0\n2 0 0\n3 0 1 9\n").string()),
                 Error);
    EXPECT_THROW(read_any_mesh(write("nan.ply", head + "nan 0 0\n0 1 0\n1 0 0\n1 1 0\n2 0 0\n3 0 1 2\n").string()),
                 Error);
    std::string binary = std::string("ply\nformat binary_little_endian 1.0\n") + kStripHeader + "abc";
    EXPECT_THROW(read_any_mesh(write("trunc.ply", binary).string()), Error);
}

Error strip_error(const std::string& name, const std::string& bytes) {
    try {
        read_any_mesh(write(name, bytes).string());
    } catch (const Error& e) {
        return e;
    }
    ADD_FAILURE() << "no error for " << name;
    return Error("no error");
}

// The ASCII header takes 9 lines: the vertices are lines 10 to 14, the strip line 15.
TEST(PlyReader, BadStripNumbersNameTheirLine) {
    std::string head = std::string("ply\nformat ascii 1.0\n") + kStripHeader;
    const std::string points = "0 0 0\n0 1 0\n1 0 0\n1 1 0\n2 0 0\n";
    Error word = strip_error("word.ply", head + "0 0 0\n0 one 0\n1 0 0\n1 1 0\n2 0 0\n3 0 1 2\n");
    EXPECT_EQ(word.loc().line, 11);
    EXPECT_EQ(word.message(), "'one' is not a number");
    Error inf = strip_error("inf.ply", head + "0 0 0\n0 1 0\n1 0 0\n1 1 0\n2 1e999 0\n3 0 1 2\n");
    EXPECT_EQ(inf.loc().line, 14);
    EXPECT_EQ(inf.message(), "'1e999' is not a finite number");
    Error index = strip_error("index.ply", head + points + "4 0 1 2 5\n");
    EXPECT_EQ(index.loc().line, 15);
    EXPECT_EQ(index.message(), "face refers to vertex 5, but the header declares 5 vertices");
}

TEST(PlyReader, DeclaredRowsAndListsBeyondTheFileAreRefused) {
    std::string header = kStripHeader;
    header.replace(header.find("vertex 5"), 8, "vertex 1000000000");
    Error rows = strip_error("rows.ply", "ply\nformat binary_little_endian 1.0\n" + header +
                                             std::string(60, '\0'));
    EXPECT_EQ(rows.loc().line, 3);
    EXPECT_EQ(rows.message(),
              "the header declares 1000000000 'vertex' rows, more than the 60 bytes after it can "
              "hold");
    std::string head = std::string("ply\nformat ascii 1.0\n") + kStripHeader;
    Error list = strip_error("list.ply", head + "0 0 0\n0 1 0\n1 0 0\n1 1 0\n2 0 0\n99999999 0 1 2\n");
    EXPECT_EQ(list.loc().line, 15);
    EXPECT_EQ(list.message(), "an index list in the PLY data has a bad length (99999999)");
}

}  // namespace
}  // namespace lucent
