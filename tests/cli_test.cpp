// SPDX-License-Identifier: MIT
// Integration tests of the `lucent` binary: exit statuses, file:line errors on bad scenes, no
// output left behind on failure, and the image and statistics files of a good render.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.h"
#include "test_helpers.h"

namespace lucent {
namespace {
namespace fs = std::filesystem;

const char* const kGoodScene = testing::kOneSphereNff;

using testing::contains;
using testing::read_file;
using testing::RunResult;
using testing::write_file;

class Cli : public testing::CliTest {};

const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);

TEST_F(Cli, HelpExitsZeroAndListsRender) {
    RunResult r = run("--help");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "render")) << r.out;
}

TEST_F(Cli, VersionPrintsTheVersion) {
    RunResult r = run("--version");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out + r.err, "lucent 0.1.0")) << r.out << r.err;
}

// Every shared library costs start-up time (relocation): those that only some runs need are
// opened when first used (core/shared_library.h), not linked. The loader lists what the program
// links when LD_TRACE_LOADED_OBJECTS is set (what ldd does), without running it.
TEST_F(Cli, StartsWithoutTheLibrariesOnlySomeRunsNeed) {
    std::string command = "LD_TRACE_LOADED_OBJECTS=1 '" LUCENT_BINARY "' > '" +
                          (m_root / "libraries.txt").string() + "'";
    ASSERT_EQ(std::system(command.c_str()), 0);
    std::string libraries = read_file(m_root / "libraries.txt");
    ASSERT_TRUE(contains(libraries, "libc.so")) << libraries;
    std::vector<const char*> unwanted = {"libOpenEXR", "libIex", "libImath", "libassimp", "libmpi",
                                         "libssl"};
#if !defined(LUCENT_SANITIZED_BUILD)  // which links Embree, and oneTBB with it, on purpose
    unwanted.insert(unwanted.end(), {"libembree", "libtbb"});
#endif
    for (const char* name : unwanted)
        EXPECT_FALSE(contains(libraries, name)) << name << " is linked:\n" << libraries;
}

TEST_F(Cli, UnknownFlagIsAUsageError) {
    RunResult r = run("--no-such-flag");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_FALSE(r.err.empty());
    write_file(m_work / "scene.nff", kGoodScene);
    RunResult sub = run("render scene.nff -o out.png --no-such-flag");
    EXPECT_EQ(sub.exit_code, 2);
    EXPECT_FALSE(fs::exists(m_work / "out.png"));
}

TEST_F(Cli, RenderWithoutOutputIsAUsageError) {
    write_file(m_work / "scene.nff", kGoodScene);
    RunResult r = run("render scene.nff");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, "output")) << r.err;
    EXPECT_EQ(listing(), std::set<std::string>{"scene.nff"});
}

TEST_F(Cli, MissingSceneFileIsBadInput) {
    RunResult r = run("render nowhere.nff -o out.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.err, "nowhere.nff")) << r.err;
    EXPECT_TRUE(listing().empty());
}

TEST_F(Cli, MalformedSceneReportsFileAndLineAndWritesNothing) {
    write_file(m_work / "scene.nff",
               "v from 0 0 5 at 0 0 0 up 0 1 0 angle 45 hither 0 resolution 8 8\n"
               "l 2 2 5\n"
               "s 0 0 abc 1\n");
    RunResult r = run("render scene.nff -o out.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.err, "scene.nff:3:")) << r.err;
    EXPECT_TRUE(contains(r.err, "abc")) << r.err;
    EXPECT_FALSE(fs::exists(m_work / "out.png"));
    EXPECT_EQ(listing(), std::set<std::string>{"scene.nff"});
}

TEST_F(Cli, UnknownNffCommandReportsFileAndLine) {
    std::string text = kGoodScene;
    text += "cube 0 0 0 1\n";  // line 12
    write_file(m_work / "scene.nff", text);
    RunResult r = run("render scene.nff -o out.png --stats stats.json");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.err, "scene.nff:12:")) << r.err;
    EXPECT_TRUE(contains(r.err, "cube")) << r.err;
    EXPECT_EQ(listing(), std::set<std::string>{"scene.nff"});
}

TEST_F(Cli, BuildErrorReportsFileAndLine) {
    std::string text = kGoodScene;
    text += "p 3\n0 0 0\n1 1 1\n2 2 2\n";  // collinear, line 12
    write_file(m_work / "scene.nff", text);
    RunResult r = run("render scene.nff -o out.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.err, "scene.nff:12:")) << r.err;
    EXPECT_FALSE(fs::exists(m_work / "out.png"));
}

TEST_F(Cli, YamlErrorReportsFileAndLine) {
    write_file(m_work / "scene.yaml", "camera:\n  from: [0, 0, 5]\n  at: [0, 0]\n");
    RunResult r = run("render scene.yaml -o out.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.err, "scene.yaml:3:")) << r.err;
    EXPECT_FALSE(fs::exists(m_work / "out.png"));
}

TEST_F(Cli, UnwritableOutputIsAUsageErrorAndLeavesNothing) {
    write_file(m_work / "scene.nff", kGoodScene);
    RunResult r = run("render scene.nff -o missing-folder/out.png");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, "missing-folder")) << r.err;
    EXPECT_EQ(listing(), std::set<std::string>{"scene.nff"});
}

TEST_F(Cli, UnknownOutputExtensionIsAUsageError) {
    write_file(m_work / "scene.nff", kGoodScene);
    RunResult r = run("render scene.nff -o out.xyz");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, ".xyz")) << r.err;
    EXPECT_EQ(listing(), std::set<std::string>{"scene.nff"});
}

TEST_F(Cli, GoodSceneWritesAPngAndNoTemporaryFiles) {
    write_file(m_work / "scene.nff", kGoodScene);
    RunResult r = run("render scene.nff -o out.png --width 32 --height 32");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string png = read_file(m_work / "out.png");
    ASSERT_GE(png.size(), kPngSignature.size());
    EXPECT_EQ(png.substr(0, kPngSignature.size()), kPngSignature);
    // The IHDR chunk holds the size as two big-endian 32-bit words.
    ASSERT_GE(png.size(), 24u);
    EXPECT_EQ(png.substr(16, 8), std::string("\0\0\0\x20\0\0\0\x20", 8));
    EXPECT_EQ(listing(), (std::set<std::string>{"out.png", "scene.nff"}));
}

TEST_F(Cli, StatsJsonHasTimingsAndRayCounts) {
    write_file(m_work / "scene.nff", kGoodScene);
    RunResult r = run("render scene.nff -o out.png --width 32 --height 32 --stats out.json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(listing(), (std::set<std::string>{"out.json", "out.png", "scene.nff"}));
    std::string json = read_file(m_work / "out.json");
    for (const char* key :
         {"wall_s", "load_s", "render_s", "width", "height", "primitives", "threads", "rays",
          "camera", "camera_hits", "shadow", "shadow_blocked", "reflected", "refracted"})
        EXPECT_TRUE(contains(json, std::string("\"") + key + "\":")) << key << "\n" << json;
    EXPECT_TRUE(contains(json, "\"camera\": 1024")) << json;
    EXPECT_TRUE(contains(json, "\"width\": 32")) << json;
    EXPECT_TRUE(contains(json, "\"height\": 32")) << json;
    EXPECT_TRUE(contains(json, "\"primitives\": 1")) << json;
    // The sphere fills part of the frame, so some but not all camera rays hit it.
    EXPECT_FALSE(contains(json, "\"camera_hits\": 0,")) << json;
    EXPECT_FALSE(contains(json, "\"camera_hits\": 1024,")) << json;
}

TEST_F(Cli, QuietPrintsNothingOnSuccess) {
    write_file(m_work / "scene.nff", kGoodScene);
    RunResult r = run("render scene.nff -o out.png --quiet");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(fs::exists(m_work / "out.png"));
    RunResult loud = run("render scene.nff -o out2.png");
    EXPECT_EQ(loud.exit_code, 0);
    EXPECT_FALSE(loud.err.empty());
}

TEST_F(Cli, ImageIsTheSameForOneAndTwoThreads) {
    std::string scene = std::string(LUCENT_SOURCE_DIR) + "/scenes/whitted.yaml";
    RunResult one = run("render '" + scene + "' -o one.png --width 64 --threads 1 -q");
    RunResult two = run("render '" + scene + "' -o two.png --width 64 --threads 2 -q");
    ASSERT_EQ(one.exit_code, 0) << one.err;
    ASSERT_EQ(two.exit_code, 0) << two.err;
    std::string a = read_file(m_work / "one.png"), b = read_file(m_work / "two.png");
    ASSERT_FALSE(a.empty());
    EXPECT_TRUE(a == b) << "the images differ";
}

}  // namespace
}  // namespace lucent

namespace lucent {
namespace {

// A unit cube as an OBJ file: 8 vertices, 6 quads (12 triangles).
const char* kCubeObj =
    "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

TEST_F(Cli, BareMeshRendersWithAFramingCamera) {
    write_file(m_work / "cube.obj", kCubeObj);
    RunResult r = run("render cube.obj -o out.png --width 64 --stats s.json -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string stats = read_file(m_work / "s.json");
    EXPECT_TRUE(contains(stats, "\"primitives\": 12")) << stats;
    EXPECT_TRUE(contains(stats, "\"width\": 64")) << stats;
    // The camera frames the cube: the centre ray hits it; some rays miss (background around it).
    EXPECT_TRUE(contains(stats, "\"camera\": 3072")) << stats;  // 64 x 48
    EXPECT_FALSE(contains(stats, "\"camera_hits\": 0,")) << stats;
    EXPECT_FALSE(contains(stats, "\"camera_hits\": 3072,")) << stats;
}

TEST_F(Cli, InfoSummarisesWithoutRendering) {
    write_file(m_work / "cube.obj", kCubeObj);
    write_file(m_work / "scene.yaml",
               "camera: {from: [0, 0, 9], at: [0, 0, 0]}\n"
               "materials:\n"
               "  - {name: used, color: 0.5}\n"
               "  - {name: spare, color: 0.2}\n"
               "shapes:\n"
               "  - {type: mesh, file: cube.obj, material: used}\n"
               "  - {type: mesh, file: cube.obj, material: used, transform: {translate: [3, 0, 0]}}\n"
               "  - {type: sphere, center: [0, 3, 0], radius: 1, material: used}\n");
    RunResult r = run("info scene.yaml");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "1 spheres")) << r.out;
    EXPECT_TRUE(contains(r.out, "24 triangles")) << r.out;
    EXPECT_TRUE(contains(r.out, "meshes     1 (placed 2 times)")) << r.out;
    EXPECT_TRUE(contains(r.out, "bounds     (-1, -1, -1) to (4, 4, 1)")) << r.out;
    EXPECT_TRUE(contains(r.out, "scene.yaml:4: warning: material 'spare' is not used")) << r.out;
    EXPECT_EQ(listing(), (std::set<std::string>{"cube.obj", "scene.yaml"}));
}

TEST_F(Cli, MissingMeshFileNamesTheSceneLine) {
    write_file(m_work / "scene.yaml",
               "camera: {from: [0, 0, 9], at: [0, 0, 0]}\n"
               "materials: [{name: m}]\n"
               "shapes:\n"
               "  - {type: mesh, file: nowhere.obj, material: m}\n");
    RunResult r = run("render scene.yaml -o out.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.err, "scene.yaml:4:")) << r.err;
    EXPECT_TRUE(contains(r.err, "nowhere.obj")) << r.err;
    EXPECT_FALSE(fs::exists(m_work / "out.png"));
}

TEST_F(Cli, IncludeLoopIsAnError) {
    write_file(m_work / "a.yaml", "camera: {from: [0, 0, 9], at: [0, 0, 0]}\ninclude: b.yaml\n");
    write_file(m_work / "b.yaml", "include: [a.yaml]\n");
    RunResult r = run("render a.yaml -o out.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.err, "b.yaml:1:")) << r.err;
    EXPECT_TRUE(contains(r.err, "include loop")) << r.err;
    EXPECT_FALSE(fs::exists(m_work / "out.png"));
}

TEST_F(Cli, TruncatedObjIsAnError) {
    write_file(m_work / "bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
    RunResult r = run("render bad.obj -o out.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.err, "bad.obj")) << r.err;
    EXPECT_FALSE(fs::exists(m_work / "out.png"));
}

TEST_F(Cli, AWordWhereAMeshNumberBelongsIsAnErrorAtItsLine) {
    write_file(m_work / "bad.obj", "v 0 0 0\nv 0 zero 0\nv 1 0 0\nf 1 2 3\n");
    write_file(m_work / "bad.ply",
               "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
               "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
               "end_header\n0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n");
    for (const char* mesh : {"bad.obj", "bad.ply"}) {
        RunResult r = run(std::string("render ") + mesh + " -o out.png");
        EXPECT_EQ(r.exit_code, 1) << mesh;
        const std::string expected = std::string(mesh) == "bad.obj"
                                         ? "bad.obj:2: error: 'zero' is not a number\n"
                                         : "bad.ply:12: error: 'nan' is not a finite number\n";
        EXPECT_EQ(r.err, expected);
        EXPECT_FALSE(fs::exists(m_work / "out.png"));
    }
    // In a scene, the error names the scene's line that asked for the mesh, then the mesh's.
    write_file(m_work / "scene.yaml",
               "camera: {from: [0, 0, 9], at: [0, 0, 0]}\n"
               "materials: [{name: m}]\n"
               "shapes:\n"
               "  - {type: mesh, file: bad.obj, material: m}\n");
    RunResult r = run("render scene.yaml -o out.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "scene.yaml:4: error: bad.obj:2: 'zero' is not a number\n");
    EXPECT_FALSE(fs::exists(m_work / "out.png"));
}

TEST_F(Cli, MaxMemoryRefusesWhatWouldNotFit) {
    write_file(m_work / "scene.nff", kGoodScene);
    // 4000 x 4000 pixels at 120 bytes each: 1.8 GiB.
    RunResult film = run("render scene.nff -o out.png --width 4000 --height 4000 --max-memory 512M");
    EXPECT_EQ(film.exit_code, 1);
    EXPECT_EQ(film.err, "scene.nff:2: error: the film of 4000x4000 pixels needs 1.8 GiB, more "
                        "than --max-memory 512 MiB\n");
    EXPECT_FALSE(fs::exists(m_work / "out.png"));
    // A 2-triangle OBJ: 3 * 48 + 2 * 160 bytes to read, 4 * 64 for the BVH. The lines are
    // counted before any value is kept.
    write_file(m_work / "quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\nf 1 3 2\n");
    RunResult mesh = run("info quad.obj --max-memory 400");
    EXPECT_EQ(mesh.exit_code, 1);
    EXPECT_EQ(mesh.err, "quad.obj: error: reading 3 vertices and 2 triangles needs 464 bytes, "
                        "more than --max-memory 400 bytes\n");
    // A quad is one face but two triangles: 4 * 48 + 2 * 160 = 512.
    write_file(m_work / "square.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    RunResult square = run("info square.obj --max-memory 500");
    EXPECT_EQ(square.exit_code, 1);
    EXPECT_EQ(square.err, "square.obj: error: reading 4 vertices and 2 triangles needs 512 "
                          "bytes, more than --max-memory 500 bytes\n");
    // Four placements with four materials make four meshes: 4 * (3 * 12 + 6 * 4) bytes held,
    // 8 * 64 + 2 * 64 for the BVH and 2 * 96 for the spatial splits of the largest mesh: 1072.
    write_file(m_work / "four.yaml",
               "camera: {from: [0, 0, 9], at: [0, 0, 0], resolution: [1, 1]}\n"
               "materials: [{name: a}, {name: b}, {name: c}, {name: d}]\n"
               "shapes:\n"
               "  - {type: mesh, file: quad.obj, material: a}\n"
               "  - {type: mesh, file: quad.obj, material: b}\n"
               "  - {type: mesh, file: quad.obj, material: c}\n"
               "  - {type: mesh, file: quad.obj, material: d}\n");
    RunResult bvh = run("render four.yaml -o out.png --max-memory 600");
    EXPECT_EQ(bvh.exit_code, 1);
    EXPECT_EQ(bvh.err, "four.yaml: error: building the BVH over 8 primitives needs 1.0 KiB, "
                       "more than --max-memory 600 bytes\n");
    EXPECT_FALSE(fs::exists(m_work / "out.png"));
    EXPECT_EQ(run("info quad.obj --max-memory 4G").exit_code, 0);
    RunResult usage = run("render scene.nff -o out.png --max-memory lots");
    EXPECT_EQ(usage.exit_code, 2);
    EXPECT_TRUE(contains(usage.err, "'lots' is not a size (e.g. 512M, 4G)")) << usage.err;
}

TEST_F(Cli, SamplingFlagsAreChecked) {
    write_file(m_work / "scene.nff", kGoodScene);
    for (const char* bad : {"--spp 0", "--sampler halton", "--filter lanczos",
                            "--filter-radius 0", "--light-radius -1", "--seed -3"}) {
        RunResult r = run(std::string("render scene.nff -o out.png ") + bad);
        EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
        EXPECT_FALSE(r.err.empty()) << bad;
        EXPECT_EQ(listing(), std::set<std::string>{"scene.nff"}) << bad;
    }
}

TEST_F(Cli, SampledRenderIsTheSameForAnyThreadCountAndChangesWithTheSeed) {
    write_file(m_work / "scene.nff", kGoodScene);
    auto hash_of = [&](const std::string& flags) {
        RunResult r = run("render scene.nff -o out.pfm --stats s.json --spp 8 --light-radius 0.5 "
                          "--filter mitchell " + flags);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        std::string stats = read_file(m_work / "s.json");
        EXPECT_TRUE(contains(stats, "\"spp\": 8")) << stats;
        auto at = stats.find("image_hash");
        return at == std::string::npos ? std::string() : stats.substr(at, 32);
    };
    std::string one = hash_of("--threads 1"), two = hash_of("--threads 2");
    EXPECT_FALSE(one.empty());
    EXPECT_EQ(one, two);
    EXPECT_NE(one, hash_of("--threads 2 --seed 5"));
}

TEST_F(Cli, BadAreaLightAndSamplingKeysNameTheirLine) {
    struct Case {
        const char* text;
        const char* where;
        const char* what;
    };
    const std::string head = "camera: {from: [0, 0, 5], at: [0, 0, 0]}\n";
    for (const Case& c : {
             Case{"lights:\n  - {type: rect, corner: [0, 0, 0], edge_u: [1, 0, 0]}\n",
                  "scene.yaml:3:", "edge_v"},
             Case{"lights:\n  - {type: area}\n", "scene.yaml:3:", "unknown light type"},
             Case{"lights:\n  - {type: rect, corner: [0, 0, 0], edge_u: [1, 0, 0], edge_v: [2, 0, "
                  "0]}\n", "scene.yaml:3:", "no area"},
             Case{"lights:\n  - {type: sphere, center: [0, 0, 0], radius: 0}\n", "scene.yaml:3:",
                  "radius"},
             Case{"render:\n  sampler: halton\n", "scene.yaml:3:", "unknown sampler"},
             Case{"render:\n  spp: 0\n", "scene.yaml:3:", "whole number"},
             Case{"materials:\n  - {name: m, roughness: 2}\n", "scene.yaml:3:", "out of range"},
         }) {
        write_file(m_work / "scene.yaml", head + c.text);
        RunResult r = run("render scene.yaml -o out.png");
        EXPECT_EQ(r.exit_code, 1) << c.text << r.err;
        EXPECT_TRUE(contains(r.err, c.where)) << c.text << r.err;
        EXPECT_TRUE(contains(r.err, c.what)) << c.text << r.err;
        EXPECT_FALSE(fs::exists(m_work / "out.png"));
    }
}

TEST_F(Cli, ExplainPrintsTheTreeAndItsPixelAndDrawsIt) {
    write_file(m_work / "scene.nff", kGoodScene);
    RunResult r = run("explain scene.nff --pixel 4 4 --svg tree.svg");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "[1] camera ray")) << r.out;
    EXPECT_TRUE(contains(r.out, "shadow ray to point light at scene.nff:9")) << r.out;
    EXPECT_TRUE(contains(r.out, "pixel colour")) << r.out;
    EXPECT_EQ(read_file(m_work / "tree.svg").rfind("<svg", 0), 0u);
    RunResult json = run("explain scene.nff --pixel 4 4 --json");
    ASSERT_EQ(json.exit_code, 0) << json.err;
    EXPECT_TRUE(contains(json.out, "\"pixel_color\"")) << json.out;
}

TEST_F(Cli, ExplainRejectsPixelsOutsideTheImageAndBadScenes) {
    write_file(m_work / "scene.nff", kGoodScene);
    RunResult outside = run("explain scene.nff --pixel 8 0");
    EXPECT_EQ(outside.exit_code, 2);
    EXPECT_TRUE(contains(outside.err, "outside")) << outside.err;
    RunResult missing = run("explain scene.nff");
    EXPECT_EQ(missing.exit_code, 2);
    write_file(m_work / "bad.nff", "v from 0 0 5 at 0 0 0 up 0 1 0 angle 45 hither 0 "
                                   "resolution 8 8\ns 0 0 abc 1\n");
    RunResult bad = run("explain bad.nff --pixel 1 1 --svg t.svg");
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_TRUE(contains(bad.err, "bad.nff:2:")) << bad.err;
    EXPECT_FALSE(fs::exists(m_work / "t.svg"));
}

TEST_F(Cli, RenderEndsWithItsReport) {
    write_file(m_work / "scene.nff", kGoodScene);
    RunResult r = run("render scene.nff -o out.png");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* line : {"  time ", "  rays ", "  memory ", "  image    hash", "  samples "})
        EXPECT_TRUE(contains(r.err, line)) << line << "\n" << r.err;
    RunResult quiet = run("render scene.nff -o out.png -q");
    EXPECT_TRUE(quiet.err.empty()) << quiet.err;
}

}  // namespace
}  // namespace lucent
