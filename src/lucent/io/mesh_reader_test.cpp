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

namespace lucent {
namespace {
namespace fs = std::filesystem;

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

}  // namespace
}  // namespace lucent
