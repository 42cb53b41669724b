// SPDX-License-Identifier: MIT
// OBJ corners to shared vertices, worked by hand: a corner is one vertex per distinct
// (position, normal, uv), numbered in the order first met, and a position met with two normals
// (a crease) becomes two vertices.
#include "lucent/io/mesh_reader.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include <fmt/format.h>

#include "lucent/core/error.h"

namespace lucent {
namespace {
namespace fs = std::filesystem;

int i_of(int s) { return (s * 3) % 10; }

TriangleMesh read_text(const std::string& name, const std::string& text) {
    fs::path p = fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".obj");
    std::ofstream(p) << text;
    TriangleMesh m = read_mesh(p.string());
    fs::remove(p);
    return m;
}

TEST(ObjVertices, ACreaseSplitsAPositionAndSharedCornersStayShared) {
    // Two triangles of a folded quad: positions 1 and 3 are on the fold, met with normal 1 by
    // the first triangle and normal 2 by the second, so each becomes two vertices; position 4
    // is unused and dropped.
    TriangleMesh m = read_text("crease",
                               "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 1\nv 9 9 9\n"
                               "vn 0 0 1\nvn 0 1 0\n"
                               "f 1//1 2//1 3//1\n"
                               "f 1//2 3//2 4//2\n"
                               "f 2//1 3//1 1//1\n");
    // First met: (1,1) (2,1) (3,1) | (1,2) (3,2) (4,2) | all three again.
    EXPECT_EQ(m.positions.size(), 6u);
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5, 1, 2, 0}));
    ASSERT_EQ(m.normals.size(), 6u);
    EXPECT_EQ(m.normals[3].y, 1);
    EXPECT_EQ(m.positions[4].x, 1);
    EXPECT_EQ(m.positions[4].y, 1);
}

TEST(ObjVertices, PositionsAloneAreSharedWhateverTheUvsOfSomeCorners) {
    // uvs on some corners only: none are kept, and corners share by position.
    TriangleMesh m = read_text("partial-uvs",
                               "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 1\n"
                               "f 1/1 2/2 3/1\nf 2 4 3\n");
    EXPECT_EQ(m.positions.size(), 4u);
    EXPECT_TRUE(m.uvs.empty());
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));
}

// Both meshes, number for number.
void expect_same_mesh(const TriangleMesh& a, const TriangleMesh& b) {
    EXPECT_EQ(a.indices, b.indices);
    ASSERT_EQ(a.positions.size(), b.positions.size());
    ASSERT_EQ(a.normals.size(), b.normals.size());
    ASSERT_EQ(a.uvs.size(), b.uvs.size());
    for (size_t i = 0; i < a.positions.size(); ++i) {
        EXPECT_EQ(a.positions[i], b.positions[i]) << i;
        if (!a.normals.empty()) {
            EXPECT_EQ(a.normals[i].x, b.normals[i].x) << i;
            EXPECT_EQ(a.normals[i].y, b.normals[i].y) << i;
            EXPECT_EQ(a.normals[i].z, b.normals[i].z) << i;
        }
        if (!a.uvs.empty()) {
            EXPECT_EQ(a.uvs[i][0], b.uvs[i][0]) << i;
            EXPECT_EQ(a.uvs[i][1], b.uvs[i][1]) << i;
        }
    }
}

// The values the strict check keeps, read in chunks, against tinyobjloader's LoadObj on the
// same file: the same mesh, number for number, with negative indices into earlier chunks,
// creases, uvs, groups, comments and mixed line ends. A file of quads or with materials is
// LoadObj's alone.
TEST(ObjChunks, GiveLoadObjsMeshExactly) {
    std::string t = "# generated\r\no strips\n";
    for (int s = 0; s < 300; ++s) {
        for (int i = 0; i < 4; ++i)
            t += fmt::format("v {} {}.{} {}e-1\n", s, i, s % 10, (s * 7 + i) % 13);
        t += fmt::format("vt 0.{} 0.{}\rvn 0 {} 1\r\nvn 1 0 0\n", s % 10, i_of(s), s % 3);
        t += "g part\ns 1\n";
        t += "f -4/-1/-2 -3/-1/-2 -2/-1/-2\n";
        t += fmt::format("f {}/1/1 -2/-1/-1 -1/-1/-1\n", 4 * s + 1);
        if (s > 0 && s % 9 == 0) t += "f -1/1/1 -9/1/1 -17/1/2\n";
    }
    fs::path p = fs::temp_directory_path() / ("chunks-" + std::to_string(::getpid()) + ".obj");
    std::ofstream(p) << t;
    TriangleMesh chunked = read_mesh(p.string(), nullptr, ObjParser::Chunks);
    TriangleMesh loadobj = read_mesh(p.string(), nullptr, ObjParser::LoadObj);
    expect_same_mesh(chunked, loadobj);
    EXPECT_GT(chunked.normals.size(), 0u);
    EXPECT_GT(chunked.uvs.size(), 0u);
    EXPECT_EQ(chunked.triangle_count(), 300u * 2 + 33);
    std::ofstream(p) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    EXPECT_THROW(read_mesh(p.string(), nullptr, ObjParser::Chunks), Error);
    EXPECT_EQ(read_mesh(p.string()).triangle_count(), 2u);
    fs::remove(p);
}

// The same on the meshes that ship, as their authors' tools wrote them.
TEST(ObjChunks, GiveLoadObjsMeshOnTheShippedMeshes) {
    for (const char* name : {"bunny-npm-lowres.obj", "stanford-bunny.obj"}) {  // triangles
        const std::string path = std::string(LUCENT_SOURCE_DIR) + "/scenes/meshes/" + name;
        SCOPED_TRACE(name);
        expect_same_mesh(read_mesh(path, nullptr, ObjParser::Chunks),
                         read_mesh(path, nullptr, ObjParser::LoadObj));
    }
}

}  // namespace
}  // namespace lucent
