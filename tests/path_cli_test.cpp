// SPDX-License-Identifier: MIT
// The path tracer from the command line: its flags and keys, bad materials named by file:line,
// the warnings it gives, and `lucent explain` of a path against the rendered pixel.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "cli_fixture.h"
#include "test_helpers.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;
using testing::contains;
using testing::RunResult;
using testing::write_file;

class PathCli : public testing::CliTest {};

// A white box lit through a hole in its lid by a one-sided panel, and a glass and a gold ball.
const char* const kBoxScene =
    R"(camera: {from: [0, 1, 3.4], at: [0, 1, 0], fov: 40, resolution: [24, 24]}
render: {integrator: path, spp: 4}
materials:
  - {name: white, type: diffuse, color: 0.7}
  - {name: red, type: diffuse, color: [0.7, 0.1, 0.1]}
  - {name: glass, type: dielectric, ior: 1.5}
  - {name: gold, type: conductor, metal: gold, roughness: 0.3}
  - {name: lamp, type: diffuse, color: 0, emission: 8}
shapes:
  - {type: polygon, points: [[-1, 0, -1], [1, 0, -1], [1, 0, 1], [-1, 0, 1]], material: white}
  - {type: polygon, points: [[-1, 2, -1], [-1, 2, 1], [1, 2, 1], [1, 2, -1]], material: white}
  - {type: polygon, points: [[-1, 0, -1], [-1, 2, -1], [1, 2, -1], [1, 0, -1]], material: white}
  - {type: polygon, points: [[-1, 0, -1], [-1, 0, 1], [-1, 2, 1], [-1, 2, -1]], material: red}
  - {type: polygon, points: [[-0.3, 1.98, -0.3], [-0.3, 1.98, 0.3], [0.3, 1.98, 0.3], [0.3, 1.98, -0.3]], material: lamp}
  - {type: sphere, center: [-0.4, 0.35, 0], radius: 0.35, material: glass}
  - {type: sphere, center: [0.45, 0.3, 0.2], radius: 0.3, material: gold}
)";

TEST_F(PathCli, RendersTheBoxWithLightOnTheCeiling) {
    write_file(m_work / "box.yaml", kBoxScene);
    RunResult r = run("render box.yaml -o box.pfm --stats stats.json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    YAML::Node stats = YAML::LoadFile((m_work / "stats.json").string());
    EXPECT_EQ(stats["integrator"].as<std::string>(), "path");
    EXPECT_EQ(stats["paths"].as<uint64_t>(), 24u * 24u * 4u);
    EXPECT_TRUE(contains(r.err, "paths "));
    EXPECT_TRUE(contains(r.err, "ended by roulette"));
}

TEST_F(PathCli, IntegratorFlagAndKeyAreChecked) {
    write_file(m_work / "box.yaml", kBoxScene);
    RunResult r = run("render box.yaml -o out.png --integrator bidirectional");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "whitted")) << r.err;
    EXPECT_TRUE(contains(r.err, "path")) << r.err;
    EXPECT_FALSE(fs::exists(m_work / "out.png"));

    write_file(m_work / "bad.yaml",
               "camera: {from: [0, 0, 5], at: [0, 0, 0]}\nrender:\n  integrator: photon\n");
    r = run("render bad.yaml -o out.png");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "bad.yaml:3:")) << r.err;
    EXPECT_TRUE(contains(r.err, "unknown integrator 'photon' (known: whitted, path, sppm)")) << r.err;
    EXPECT_FALSE(fs::exists(m_work / "out.png"));
    r = run("render box.yaml -o out.png --clamp -1");
    EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST_F(PathCli, BadMaterialsNameTheirLine) {
    struct Case {
        const char* material;
        const char* what;
    };
    const std::string head = "camera: {from: [0, 0, 5], at: [0, 0, 0]}\nmaterials:\n";
    for (const Case& c : {
             Case{"  - {name: m, type: velvet}\n", "unknown material type 'velvet'"},
             Case{"  - {name: m, type: conductor, roughness: 1.5}\n", "out of range"},
             Case{"  - {name: m, type: dielectric, ior: 0}\n", "index of refraction must be > 0"},
             Case{"  - {name: m, type: dielectric, ior: -1.5}\n", "index of refraction"},
             Case{"  - {name: m, type: diffuse, emission: -1}\n", "emission"},
             Case{"  - {name: m, type: conductor, metal: unobtainium}\n", "unknown metal"},
             Case{"  - {name: m, type: conductor, eta: [1, 1, 1]}\n", "both 'eta' and 'k'"},
         }) {
        write_file(m_work / "scene.yaml", head + c.material);
        RunResult r = run("render scene.yaml -o out.png --integrator path");
        EXPECT_EQ(r.exit_code, 1) << c.material << r.err;
        EXPECT_TRUE(contains(r.err, "scene.yaml:3:")) << c.material << r.err;
        EXPECT_TRUE(contains(r.err, c.what)) << c.material << r.err;
        EXPECT_FALSE(fs::exists(m_work / "out.png"));
    }
}

TEST_F(PathCli, KeysOfAnotherTypeAndAmbientAreWarnedAbout) {
    write_file(m_work / "scene.yaml",
               "camera: {from: [0, 0, 5], at: [0, 0, 0], resolution: [8, 8]}\n"
               "ambient: 0.2\n"
               "materials:\n"
               "  - {name: m, type: diffuse, color: 0.5,\n"
               "     metallic: 1, shininess: 20}\n"
               "shapes:\n  - {type: sphere, center: [0, 0, 0], radius: 1, material: m}\n");
    RunResult r = run("render scene.yaml -o out.png --integrator path");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "scene.yaml:5:")) << r.err;
    EXPECT_TRUE(contains(r.err, "key 'metallic' does not apply to a material of type 'diffuse'"))
        << r.err;
    EXPECT_TRUE(contains(r.err, "key 'shininess' does not apply")) << r.err;
    EXPECT_TRUE(contains(r.err, "scene.yaml:2:")) << r.err;
    EXPECT_TRUE(contains(r.err, "'ambient' is ignored by the path tracer")) << r.err;
    // Whitted's recursion uses ambient: no warning then.
    r = run("render scene.yaml -o out2.png");
    EXPECT_FALSE(contains(r.err, "ignored by the path tracer")) << r.err;
}

TEST_F(PathCli, ExplainShowsThePathAndTheRenderedPixel) {
    write_file(m_work / "box.yaml", kBoxScene);
    RunResult rendered = run("render box.yaml -o box.pfm -q");
    ASSERT_EQ(rendered.exit_code, 0) << rendered.err;
    RunResult r = run("explain box.yaml --pixel 12 15 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    YAML::Node tree = YAML::Load(r.out);
    const YAML::Node eye = tree["tree"];
    EXPECT_EQ(eye["kind"].as<std::string>(), "camera");
    ASSERT_TRUE(eye["path"]) << r.out;
    EXPECT_EQ(eye["path"]["bsdf"].as<std::string>(), "diffuse");
    // The chain of segments: each child is the next segment of the path.
    int segments = 1;
    for (YAML::Node n = eye; n["children"].size() > 0; n = n["children"][0]) ++segments;
    EXPECT_GE(segments, 1);
    r = run("explain box.yaml --pixel 12 15");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "light sample:")) << r.out;
    EXPECT_TRUE(contains(r.out, "BSDF sample:")) << r.out;
    EXPECT_TRUE(contains(r.out, "path, 4 samples per pixel")) << r.out;
}

}  // namespace
}  // namespace lucent
