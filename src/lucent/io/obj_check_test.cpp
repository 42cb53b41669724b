// SPDX-License-Identifier: MIT
// The strict OBJ pass: each bad number or index is an error at its own line, and what valid
// files hold is counted.
#include "lucent/io/obj_check.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lucent/core/error.h"
#include "lucent/core/memory_budget.h"
#include "test_helpers.h"

namespace lucent {
namespace {

using testing::error_from;

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

Error obj_error(const std::string& text) {
    return error_from([&] { check_obj(text, "m.obj"); }, text);
}

TEST(ObjCheck, CountsWhatAValidFileHolds) {
    ObjCounts c = check_obj("# a quad\n" + kTriangle +
                                "v 1 1 0 1\nvt 0 0\nvt 1\nvn 0 0 1\n"
                                "f 1/1/1 2/2/1 4//1 3/1\nf -4 -3 -2 # a comment\n",
                            "m.obj");
    EXPECT_EQ(c.positions, 4u);
    EXPECT_EQ(c.uvs, 2u);
    EXPECT_EQ(c.normals, 1u);
    EXPECT_EQ(c.corners, 7u);
    EXPECT_EQ(c.triangles, 3u);
}

TEST(ObjCheck, AcceptsTheNumberFormsTinyobjloaderReads) {
    ObjCounts c = check_obj("v +1 -2.5 1e-3\r\nv .5 1. 3E+2\rv 1e-999 0 0\nf 1 2 3\n", "m.obj");
    EXPECT_EQ(c.positions, 3u);
    EXPECT_EQ(c.triangles, 1u);
}

TEST(ObjCheck, AWordWhereANumberBelongsNamesItsLine) {
    Error e = obj_error(kTriangle + "v 0 zero 0\nf 1 2 3\n");
    EXPECT_EQ(e.loc().file, "m.obj");
    EXPECT_EQ(e.loc().line, 4);
    EXPECT_EQ(e.message(), "'zero' is not a number");
}

TEST(ObjCheck, MissingAndExtraNumbersAreErrors) {
    Error missing = obj_error("v 0 0 0\nvn 0 1\n");
    EXPECT_EQ(missing.loc().line, 2);
    EXPECT_EQ(missing.message(), "vn takes x y z: 1 number is missing");
    Error bare = obj_error("v\n");
    EXPECT_EQ(bare.loc().line, 1);
    EXPECT_EQ(bare.message(), "v takes x y z (then optionally w, or r g b): 3 numbers are missing");
    Error extra = obj_error("vt 0 0 0 7\n");
    EXPECT_EQ(extra.message(), "vt takes u (then optionally v and w): too many numbers ('7' is "
                               "one too many)");
}

TEST(ObjCheck, NanInfinityAndOverflowAreNotCoordinates) {
    for (const char* word : {"nan", "inf", "-infinity", "1e999", "3.5e38"}) {
        Error e = obj_error(kTriangle + "vn 0 " + word + " 1\n");
        EXPECT_EQ(e.loc().line, 4) << word;
        EXPECT_EQ(e.message(), std::string("'") + word + "' is not a finite number");
    }
}

TEST(ObjCheck, FaceIndicesMustNameDefinedVertices) {
    Error zero = obj_error(kTriangle + "f 0 1 2\n");
    EXPECT_EQ(zero.loc().line, 4);
    EXPECT_EQ(zero.message(), "face refers to vertex 0, but OBJ counts from 1");
    // Positive indices may point forward, so they are measured against the whole file.
    Error beyond = obj_error(kTriangle + "f 1 2 4\nf 1 2 3\nv 1 1 1\nf 1 2 5\n");
    EXPECT_EQ(beyond.loc().line, 7);
    EXPECT_EQ(beyond.message(), "face refers to vertex 5, but the file has 4 vertices");
    Error relative = obj_error(kTriangle + "f -1 -2 -4\n");
    EXPECT_EQ(relative.loc().line, 4);
    EXPECT_EQ(relative.message(),
              "face refers to vertex -4, but only 3 vertices come before this line");
    Error uv = obj_error(kTriangle + "vt 0 0\nf 1/1 2/2 3/1\n");
    EXPECT_EQ(uv.loc().line, 5);
    EXPECT_EQ(uv.message(), "face refers to uv (vt) 2, but the file has 1 uv (vt)");
    Error normal = obj_error(kTriangle + "f 1//1 2//1 3//1\n");
    EXPECT_EQ(normal.message(), "face refers to normal (vn) 1, but the file has 0 normals (vn)");
}

TEST(ObjCheck, MalformedFaceCornersAreErrors) {
    Error word = obj_error(kTriangle + "f 1 2 three\n");
    EXPECT_EQ(word.loc().line, 4);
    EXPECT_EQ(word.message(), "'three' in the face corner 'three' is not a vertex index");
    Error empty = obj_error(kTriangle + "f 1 2 3/\n");
    EXPECT_EQ(empty.message(), "'' in the face corner '3/' is not a uv (vt) index");
    Error slashes = obj_error(kTriangle + "f 1 2 3/1/1/1\n");
    EXPECT_EQ(slashes.message(), "'3/1/1/1' is not a face corner (v/vt/vn)");
    Error short_face = obj_error(kTriangle + "f 1 2\n");
    EXPECT_EQ(short_face.message(), "a face needs at least 3 vertices, got 2");
}

// A file of strips of triangles that refer back with negative indices (some reaching many
// chunks back), with uvs, normals, comments, CRLF and CR line ends.
std::string strip_file(int strips) {
    std::string t = "# strips\r\n";
    for (int s = 0; s < strips; ++s) {
        for (int i = 0; i < 4; ++i) t += fmt::format("v {} {} 0\n", s, i);
        t += "vt 0 0\rvn 0 0 1\r\n";
        t += "f -4/-1/-1 -3/-1/-1 -2/-1/-1\n";
        t += "f " + std::to_string(4 * s + 1) + " -2 -1 # positive and negative\n";
        if (s > 0 && s % 7 == 0) t += "f -1 -5 -9\n";  // into the strips before
    }
    return t;
}

std::string check_result(const std::string& text, int parts) {
    try {
        ObjCounts c = check_obj(text, "m.obj", parts);
        return fmt::format("{} {} {} {} {} {}", c.positions, c.uvs, c.normals, c.corners,
                           c.triangles, c.materials);
    } catch (const Error& e) {
        return e.what();
    }
}

TEST(ObjCheck, ChunksGiveTheOneChunkCountsAndFirstError) {
    // Chunked checking joins the chunks' counts, lines and relative indices: every split of a
    // file must give what the single pass gives, valid or not, wherever the error lies.
    std::string valid = strip_file(60);
    std::vector<std::string> files = {valid};
    auto lines_of = [](const std::string& t) {
        std::vector<size_t> starts{0};
        for (size_t i = 0; i < t.size(); ++i)
            if (t[i] == '\n') starts.push_back(i + 1);
        return starts;
    };
    std::vector<size_t> starts = lines_of(valid);
    for (size_t at : {size_t(5), starts.size() / 3, starts.size() / 2, starts.size() - 3}) {
        std::string t = valid;
        files.push_back(t.insert(starts[at], "v 1 x 2\n"));         // a word for a number
        t = valid;
        files.push_back(t.insert(starts[at], "f -1 -2 -99999\n"));  // before the file's start
        t = valid;
        files.push_back(t.insert(starts[at], "f 1 2 99999\n"));     // past the file's end
        t = valid;
        files.push_back(t.insert(starts[at], "usemtl red\n"));
    }
    files.push_back("v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r");  // no \n: one chunk
    for (const std::string& f : files) {
        std::string one = check_result(f, 1);
        for (int parts : {2, 3, 8, 13, 50}) EXPECT_EQ(check_result(f, parts), one) << parts;
    }
    EXPECT_EQ(check_result(files[2], 8),
              "m.obj:6: face refers to vertex -99999, but only 4 vertices come before this line");
    // Half-way down, a later chunk finds it: its line is still counted from the file's start.
    std::string late = check_result(files[10], 8);
    EXPECT_NE(late.find("face refers to vertex -99999, but only"), std::string::npos) << late;
    EXPECT_GT(std::stoi(late.substr(late.find(':') + 1)), 150) << late;
}

// The corners the strip file's faces name, worked out from how strip_file writes them.
std::vector<std::array<int, 3>> strip_corners(int strips) {
    std::vector<std::array<int, 3>> c;  // position, uv, normal; 0-based, -1 for none
    for (int s = 0; s < strips; ++s) {
        int v = 4 * s;
        for (int i = 0; i < 3; ++i) c.push_back({v + i, s, s});
        for (int i : {0, 2, 3}) c.push_back({v + i, -1, -1});
        if (s > 0 && s % 7 == 0)
            for (int i : {3, -1, -5}) c.push_back({v + i, -1, -1});
    }
    return c;
}

std::vector<float> floats(const ObjValues::Array<float>& a) { return {a.begin(), a.end()}; }

// Before any value is kept, the memory is checked from the lines: a face of n corners is n - 2
// triangles (the corners: the words after its f, however spaced), so a file of large faces is
// refused there, not after its values are held.
TEST(ObjCheck, CountsTheTrianglesOfLargeFacesBeforeKeepingValues) {
    std::string text;
    for (int i = 0; i < 10; ++i) text += fmt::format("v {} {} 0\n", i, i * i);
    text += "f 1 2 3\t4 5 6 7 8 9  10\r\n";
    set_memory_limit(1000);  // 10 * 48 + 8 * 160 = 1760 bytes (1 face alone: 640)
    ObjValues v;
    Error e = error_from([&] { check_obj(text, "m.obj", 1, &v); }, text);
    set_memory_limit(0);
    EXPECT_EQ(e.loc().file, "m.obj");
    EXPECT_EQ(e.message(), "reading 10 vertices and 8 triangles needs 1.7 KiB, more than "
                           "--max-memory 1000 bytes");
    EXPECT_TRUE(v.positions.empty());
}

TEST(ObjCheck, KeepsTheValuesOfTrianglesWhateverTheChunks) {
    const int strips = 60;
    const std::string text = strip_file(strips);
    const std::vector<std::array<int, 3>> expected = strip_corners(strips);
    for (int parts : {1, 2, 3, 8, 13, 50}) {
        ObjValues v;
        ObjCounts c = check_obj(text, "m.obj", parts, &v);
        ASSERT_EQ(v.positions.size(), 3u * c.positions) << parts;
        for (int s = 0; s < strips; ++s)
            for (int i = 0; i < 4; ++i) {
                const float* p = &v.positions[3 * size_t(4 * s + i)];
                EXPECT_EQ(p[0], float(s));
                EXPECT_EQ(p[1], float(i));
                EXPECT_EQ(p[2], 0.0f);
            }
        ASSERT_EQ(floats(v.uvs), std::vector<float>(2 * strips, 0.0f));
        ASSERT_EQ(v.normals.size(), 3u * strips);
        EXPECT_EQ(v.normals[3 * 17 + 2], 1.0f);
        std::vector<std::array<int, 3>> corners;
        for (const ObjValues::Array<ObjCorner>& chunk : v.corners)
            for (const ObjCorner& k : chunk) corners.push_back({k.position, k.uv, k.normal});
        EXPECT_EQ(corners, expected) << parts;
        EXPECT_EQ(corners.size(), c.corners);
    }
}

TEST(ObjCheck, KeepsEachCoordinateAsTheFloatNearestItsValue) {
    ObjValues v;
    check_obj("v 0.1 -0 1e-999\nv +2.5e3 .5 1.\nvt 0.25\nvt 1 0.75 9\nvn 0 0 -1\n"
              "f 1/1/1 2/2/1 1//1\n",
              "m.obj", 1, &v);
    EXPECT_EQ(floats(v.positions), (std::vector<float>{0.1f, -0.0f, 0, 2500, 0.5f, 1}));
    EXPECT_TRUE(std::signbit(v.positions[1]));
    EXPECT_EQ(floats(v.uvs), (std::vector<float>{0.25f, 0, 1, 0.75f}));  // a missing v is 0; w dropped
    EXPECT_EQ(floats(v.normals), (std::vector<float>{0, 0, -1}));
    ASSERT_EQ(v.corners.size(), 1u);
    ASSERT_EQ(v.corners[0].size(), 3u);
    EXPECT_EQ(v.corners[0][2].uv, -1);
    EXPECT_EQ(v.corners[0][1].uv, 1);
}

TEST(ObjCheck, KeepsNoValuesForPolygonsOrMaterials) {
    // Such files go to tinyobjloader's LoadObj: nothing is kept, in one chunk or many.
    const std::string tri = strip_file(30);
    for (const std::string& extra : {std::string("f 1 2 3 4\n"), std::string("usemtl red\n"),
                                     std::string("mtllib m.mtl\n")}) {
        for (size_t at : {size_t(0), tri.size() / 2, tri.size()}) {
            std::string t = tri;
            t.insert(t.find('\n', at) == std::string::npos ? t.size() : t.find('\n', at) + 1,
                     extra);
            for (int parts : {1, 8}) {
                ObjValues v;
                check_obj(t, "m.obj", parts, &v);
                EXPECT_TRUE(v.positions.empty() && v.corners.empty()) << extra << at << parts;
            }
        }
    }
}

}  // namespace
}  // namespace lucent
