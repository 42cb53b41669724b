// SPDX-License-Identifier: MIT
// Integration tests of what a student meets first (issue 17): the polygon test chosen on the
// command line, what `render` says of inputs it cannot read, and the report's account of an
// image where nothing is visible.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_fixture.h"
#include "lucent/io/image_io.h"
#include "test_helpers.h"

namespace lucent {
namespace {
using testing::contains;
using testing::RunResult;
using testing::write_file;

class FirstStepsCli : public testing::CliTest {
public:
    const std::filesystem::path& work() const { return m_work; }
    RunResult render(const std::string& args) { return run(args); }
};

// A pentagram as one self-crossing outline, filling a 9x9 image in front of a black background:
// its centre is wound twice (angle sum 720 degrees: inside), which the even-odd rule calls out.
const char* const kPentagram =
    "camera: {from: [0, 0, 3], at: [0, 0, 0], fov: 50, resolution: [9, 9]}\n"
    "background: [0, 0, 0]\n"
    "ambient: 1\n"
    "materials: [{name: m, color: 1, ambient: 1, diffuse: 0}]\n"
    "shapes:\n"
    "  - type: polygon\n"
    "    points: [[0, 1, 0], [-0.588, -0.809, 0], [0.951, 0.309, 0], [-0.951, 0.309, 0],\n"
    "             [0.588, -0.809, 0]]\n"
    "    material: m\n";

TEST_F(FirstStepsCli, PolygonTestFlagChangesTheWindingRule) {
    write_file(m_work / "star.yaml", kPentagram);
    RunResult crossings = run("render star.yaml -o c.pfm -q");
    ASSERT_EQ(crossings.exit_code, 0) << crossings.err;
    RunResult angles = run("render star.yaml -o a.pfm --polygon-test angle_sum -q");
    ASSERT_EQ(angles.exit_code, 0) << angles.err;
    Film c = read_image((m_work / "c.pfm").string()), a = read_image((m_work / "a.pfm").string());
    EXPECT_EQ(c.at(4, 4).g, 0) << "crossings: the doubly wound centre is outside";
    EXPECT_NEAR(a.at(4, 4).g, 1, 1e-5f) << "angle sum: 720 degrees is inside";
    // The star's top point, wound once, is inside for both; so is every other pixel alike.
    EXPECT_NEAR(c.at(4, 1).g, 1, 1e-5f);
    EXPECT_NEAR(a.at(4, 1).g, 1, 1e-5f);
    int differ = 0;
    for (int y = 0; y < 9; ++y)
        for (int x = 0; x < 9; ++x) differ += c.at(x, y).g != a.at(x, y).g;
    EXPECT_GE(differ, 1);
    EXPECT_LE(differ, 9) << "only the pentagon in the middle differs";

    RunResult bad = run("render star.yaml -o b.pfm --polygon-test winding");
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_TRUE(contains(bad.err, "--polygon-test")) << bad.err;
    EXPECT_FALSE(std::filesystem::exists(m_work / "b.pfm"));
}

// The quick look of a bare mesh frames it as a viewer's "frame all" does: the rendered
// silhouette's box fills 80-90% of the image along its limiting side, centred.
TEST_F(FirstStepsCli, QuickLookFillsMostOfTheImage) {
    for (const char* mesh : {"suzanne.obj", "bunny-npm-lowres.obj", "spot/spot_triangulated.obj",
                             "stanford-bunny.obj"}) {
        std::string path = std::string(LUCENT_SOURCE_DIR) + "/scenes/meshes/" + mesh;
        RunResult r = run("render '" + path + "' -o look.pfm --width 200 -q");
        ASSERT_EQ(r.exit_code, 0) << r.err;
        Film film = read_image((m_work / "look.pfm").string());
        ASSERT_EQ(film.width(), 200);
        ASSERT_EQ(film.height(), 150);
        const Color background = film.at(0, 0);
        int x0 = film.width(), x1 = -1, y0 = film.height(), y1 = -1;
        for (int y = 0; y < film.height(); ++y)
            for (int x = 0; x < film.width(); ++x)
                if (!(film.at(x, y) == background)) {
                    x0 = std::min(x0, x), x1 = std::max(x1, x);
                    y0 = std::min(y0, y), y1 = std::max(y1, y);
                }
        ASSERT_GE(x1, 0) << mesh << ": nothing drawn";
        double fill = std::max(double(x1 - x0 + 1) / film.width(),
                               double(y1 - y0 + 1) / film.height());
        EXPECT_GE(fill, 0.80) << mesh;
        EXPECT_LE(fill, 0.90) << mesh;
        EXPECT_LE(std::abs(x0 - (film.width() - 1 - x1)), 2) << mesh << ": centred across";
        EXPECT_LE(std::abs(y0 - (film.height() - 1 - y1)), 2) << mesh << ": centred down";
    }
}

TEST_F(FirstStepsCli, FolderOrUnknownFormatSaysWhatLucentReads) {
    std::filesystem::create_directories(m_work / "scenes");
    write_file(m_work / "scenes" / "a.yaml", kPentagram);
    write_file(m_work / "scenes" / "notes.txt", "not a scene");
    RunResult folder = run("render scenes -o out.png");
    EXPECT_EQ(folder.exit_code, 1);
    EXPECT_TRUE(contains(folder.err, "scenes: error: is a folder, not a scene")) << folder.err;
    EXPECT_TRUE(contains(folder.err, ".nff, .yaml, .yml")) << folder.err;
    EXPECT_TRUE(contains(folder.err, ".obj, .ply, .stl, .gltf, .glb")) << folder.err;
    EXPECT_TRUE(contains(folder.err, "it holds a.yaml")) << folder.err;
    EXPECT_FALSE(contains(folder.err, "notes.txt")) << folder.err;
    RunResult unknown = run("render scenes/notes.txt -o out.png");
    EXPECT_EQ(unknown.exit_code, 1);
    EXPECT_TRUE(contains(unknown.err, "unknown scene format '.txt': Lucent reads scenes (.nff"))
        << unknown.err;
    EXPECT_FALSE(std::filesystem::exists(m_work / "out.png"));
}

// A 16x12 YAML scene with one light above, a grey material, and the given camera and shapes.
std::string dark_scene(const std::string& camera, const std::string& lights,
                       const std::string& shapes) {
    return "camera: {" + camera + ", resolution: [16, 12]}\n"
           "background: [0.1, 0.1, 0.1]\n"
           "materials: [{name: grey, color: 0.8}]\n" +
           lights + "shapes:\n" + shapes;
}
const std::string kLight = "lights: [{position: [0, 8, 6]}]\n";

TEST_F(FirstStepsCli, ReportSaysEverythingIsBehindTheCamera) {
    write_file(m_work / "s.yaml",
               dark_scene("from: [0, 0, 5], at: [0, 0, 10]", kLight,
                          "  - {type: sphere, center: [0, 0, 0], radius: 1, material: grey}\n"
                          "  - {type: sphere, center: [2, 0, -1], radius: 0.5, material: grey}\n"));
    RunResult r = run("render s.yaml -o out.png");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(m_work / "out.png"));
    EXPECT_TRUE(contains(r.err, "why      no camera ray hit anything (0 of 192)")) << r.err;
    EXPECT_TRUE(contains(r.err, "everything is behind the camera: the shapes lie within "
                                "(-1, -1, -1.5) to (2.5, 1, 1), behind the eye at (0, 0, 5), "
                                "which looks along (0, 0, 1); point `at` to (0.75, 0, -0.25)"))
        << r.err;
}

TEST_F(FirstStepsCli, ReportSaysTheShapesAreOutsideTheView) {
    write_file(m_work / "s.yaml",
               dark_scene("from: [0, 0, 5], at: [0, 0, 0], fov: 10", kLight,
                          "  - {type: sphere, center: [3, 0, 0], radius: 1, material: grey}\n"));
    RunResult r = run("render s.yaml -o out.png");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "no camera ray hit anything (0 of 192)")) << r.err;
    EXPECT_TRUE(contains(r.err, "within (2, -1, -1) to (4, 1, 1), are outside the field of view"))
        << r.err;
}

TEST_F(FirstStepsCli, ReportSaysThereAreNoLights) {
    write_file(m_work / "s.yaml",
               dark_scene("from: [0, 0, 5], at: [0, 0, 0]", "",
                          "  - {type: sphere, center: [0, 0, 0], radius: 1, material: grey}\n"));
    RunResult r = run("render s.yaml -o out.png");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "why      the scene has no lights")) << r.err;
    EXPECT_FALSE(contains(r.err, "no camera ray hit")) << r.err;
    EXPECT_FALSE(contains(r.err, "shadow ray was blocked")) << r.err;
}

// The light inside a closed sphere: every shadow ray, from the sphere and from the floor, meets
// the sphere first. The camera sees the sphere and 112 pixels of the two; the sky, 80 more.
TEST_F(FirstStepsCli, ReportSaysEveryShadowRayWasBlocked) {
    write_file(m_work / "s.yaml",
               dark_scene("from: [0, 1, 6], at: [0, 0, 0]", "lights: [{position: [0, 0, 0]}]\n",
                          "  - {type: sphere, center: [0, 0, 0], radius: 1, material: grey}\n"
                          "  - {type: plane, normal: [0, 1, 0], offset: 1, material: grey}\n"));
    RunResult r = run("render s.yaml -o out.png");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "why      every shadow ray was blocked (")) << r.err;
    EXPECT_TRUE(contains(r.err, "shadow 112 (blocked 112)")) << r.err;
    EXPECT_FALSE(contains(r.err, "inside")) << r.err;
}

// Renders `shapes` from `from` (looking down -z) and returns the report, having checked that it
// says the camera is inside the shape described on the line holding `needle`, a `kind`.
std::string expect_camera_inside(FirstStepsCli& test, const std::string& from,
                                 const std::string& shapes, const std::string& needle,
                                 const std::string& kind) {
    std::string text = dark_scene("from: " + from + ", at: [0, 0, -1]", kLight, shapes);
    write_file(test.work() / "s.yaml", text);
    RunResult r = test.render("render s.yaml -o out.png");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(test.work() / "out.png"));
    EXPECT_TRUE(contains(r.err, "is inside " + kind + " at ")) << r.err;
    EXPECT_TRUE(contains(r.err, "s.yaml:" + std::to_string(testing::line_of(text, needle)) +
                                    ": every ray"))
        << r.err;
    return r.err;
}

TEST_F(FirstStepsCli, ReportSaysTheCameraIsInsideAShape) {
    std::string err = expect_camera_inside(
        *this, "[0, 0, 0.5]",
        "  - {type: sphere, center: [0, 0, 0], radius: 1, material: grey}\n"
        "  - {type: sphere, center: [0, 0, -3], radius: 1, material: grey}\n",
        "center: [0, 0, 0]", "sphere");
    EXPECT_TRUE(contains(err, "why      the camera at (0, 0, 0.5) is inside sphere")) << err;
    // Seen from inside, no point of the sphere sees the light outside it.
    EXPECT_TRUE(contains(err, "every shadow ray was blocked")) << err;
}

TEST_F(FirstStepsCli, ReportSaysTheCameraIsInsideABox) {
    std::string err = expect_camera_inside(
        *this, "[0.2, 0.1, 0]",
        "  - {type: sphere, center: [0, 0, -5], radius: 1, material: grey}\n"
        "  - {type: box, min: [-1, -1, -1], max: [1, 1, 1], material: grey}\n",
        "type: box", "polygon");
    EXPECT_TRUE(contains(err, "why      the camera at (0.2, 0.1, 0) is inside polygon")) << err;
}

TEST_F(FirstStepsCli, ReportOfAnOrdinarySceneHasNoWhy) {
    write_file(m_work / "s.yaml",
               dark_scene("from: [0, 0, 5], at: [0, 0, 0]", kLight,
                          "  - {type: sphere, center: [0, 0, 0], radius: 1, material: grey}\n"));
    RunResult r = run("render s.yaml -o out.png");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_FALSE(contains(r.err, "why")) << r.err;
}

}  // namespace
}  // namespace lucent
