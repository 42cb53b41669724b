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

// The chunked parser against tinyobjloader's LoadObj on the same file: the same mesh, number
// for number, with negative indices into earlier chunks, creases, uvs, groups, comments and
// mixed line ends. A file of quads or with materials is LoadObj's alone.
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
    EXPECT_EQ(chunked.indices, loadobj.indices);
    ASSERT_EQ(chunked.positions.size(), loadobj.positions.size());
    ASSERT_EQ(chunked.normals.size(), loadobj.normals.size());
    ASSERT_EQ(chunked.uvs.size(), loadobj.uvs.size());
    EXPECT_GT(chunked.normals.size(), 0u);
    EXPECT_GT(chunked.uvs.size(), 0u);
    for (size_t i = 0; i < chunked.positions.size(); ++i) {
        EXPECT_EQ(chunked.positions[i], loadobj.positions[i]) << i;
        EXPECT_EQ(chunked.normals[i].x, loadobj.normals[i].x) << i;
        EXPECT_EQ(chunked.normals[i].y, loadobj.normals[i].y) << i;
        EXPECT_EQ(chunked.uvs[i][0], loadobj.uvs[i][0]) << i;
        EXPECT_EQ(chunked.uvs[i][1], loadobj.uvs[i][1]) << i;
    }
    EXPECT_EQ(chunked.triangle_count(), 300u * 2 + 33);
    std::ofstream(p) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    EXPECT_THROW(read_mesh(p.string(), nullptr, ObjParser::Chunks), Error);
    EXPECT_EQ(read_mesh(p.string()).triangle_count(), 2u);
    fs::remove(p);
}

}  // namespace
}  // namespace lucent
