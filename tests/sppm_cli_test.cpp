// SPDX-License-Identifier: MIT
// SPPM from the command line: its flags and keys, and the bad values and scenes it refuses
// with a message, exit status 1 and no image.
#include <gtest/gtest.h>

#include "cli_fixture.h"
#include "test_helpers.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;
using testing::contains;
using testing::RunResult;
using testing::write_file;

class SppmCli : public testing::CliTest {
protected:
    // A glass ball on a floor under a point light, small and quick.
    void write_scene(const std::string& render, const std::string& lights =
                                                    "lights: [{type: point, position: [0, 4, 1], "
                                                    "color: 20}]\n") {
        write_file(m_work / "s.yaml",
                   "camera: {from: [0, 1, 4], at: [0, 0.5, 0], resolution: [16, 12]}\n"
                   "render: " + render + "\n" + lights +
                   "materials:\n"
                   "  - {name: m, type: diffuse, color: 0.5}\n"
                   "  - {name: g, type: dielectric, ior: 1.5}\n"
                   "shapes:\n"
                   "  - {type: disk, center: [0, 0, 0], normal: [0, 1, 0], radius: 3, "
                   "material: m}\n"
                   "  - {type: sphere, center: [0, 0.5, 0], radius: 0.5, material: g}\n");
    }
    // The run failed as bad input should: exit 1, the message, no image.
    void expect_refused(const std::string& args, const std::string& message) {
        RunResult r = run(args);
        EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.err;
        EXPECT_TRUE(contains(r.err, message)) << args << "\n" << r.err;
        EXPECT_FALSE(fs::exists(m_work / "out.png")) << args;
        EXPECT_EQ(listing().size(), 1u) << args << ": only the scene is there";
    }
};

TEST_F(SppmCli, RendersWithTheFlagAndTheKey) {
    write_scene("{spp: 2}");
    RunResult r = run("render s.yaml -o out.png --integrator sppm --photons 2000 --sppm-radius "
                      "0.1 --sppm-alpha 0.5 --stats stats.json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(m_work / "out.png"));
    const std::string stats = testing::read_file(m_work / "stats.json");
    EXPECT_TRUE(contains(stats, "\"integrator\": \"sppm\"")) << stats;
    EXPECT_TRUE(contains(stats, "\"photons\": 4000,")) << stats;  // 2 iterations of 2000
    EXPECT_TRUE(contains(r.err, "photons  4000 from the lights")) << r.err;
    write_scene("{integrator: sppm, spp: 2, photons: 1000, sppm_radius: 0.2, sppm_alpha: 0.7}");
    r = run("render s.yaml -o key.exr");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(m_work / "key.exr"));
    r = run("info s.yaml");
    EXPECT_TRUE(contains(r.out, "photon mapping (sppm), 2 iterations of 1000 photons, radius 0.2, "
                                "alpha 0.7")) << r.out;
}

TEST_F(SppmCli, BadFlagValuesAreRefused) {
    write_scene("{integrator: sppm, spp: 1}");
    expect_refused("render s.yaml -o out.png --sppm-alpha 1", "--sppm-alpha must be in (0, 1)");
    expect_refused("render s.yaml -o out.png --sppm-alpha 0", "--sppm-alpha must be in (0, 1)");
    expect_refused("render s.yaml -o out.png --sppm-alpha -0.5", "--sppm-alpha");
    expect_refused("render s.yaml -o out.png --sppm-radius 0", "--sppm-radius must be a positive");
    expect_refused("render s.yaml -o out.png --sppm-radius -2", "--sppm-radius");
    expect_refused("render s.yaml -o out.png --photons 0", "--photons must be a positive");
    expect_refused("render s.yaml -o out.png --photons -10", "--photons");
}

TEST_F(SppmCli, BadKeysAreNamedByFileAndLine) {
    write_scene("{integrator: sppm, sppm_alpha: 1.5}");
    expect_refused("render s.yaml -o out.png", "s.yaml:2: error: sppm_alpha must be in (0, 1)");
    write_scene("{integrator: sppm, sppm_radius: 0}");
    expect_refused("render s.yaml -o out.png", "s.yaml:2: error: sppm_radius must be a positive");
    write_scene("{integrator: sppm, photons: 0}");
    expect_refused("render s.yaml -o out.png", "s.yaml:2: error:");
}

TEST_F(SppmCli, SceneWithoutLightIsRefused) {
    // No light, no emitting shape and the background black by default: photons from nowhere.
    write_scene("{integrator: sppm}", "");
    expect_refused("render s.yaml -o out.png", "s.yaml: error: sppm traces photons from the lights");
}

TEST_F(SppmCli, ResumeAndPartsAreUsageErrors) {
    write_scene("{integrator: sppm}");
    RunResult r = run("render s.yaml -o out.exr --part 1/2");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "renders in one piece")) << r.err;
    EXPECT_FALSE(fs::exists(m_work / "out.exr"));
}

TEST_F(SppmCli, ExplainSaysItCannotFollowPhotons) {
    write_scene("{integrator: sppm}");
    RunResult r = run("explain s.yaml --pixel 3 3");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "--integrator path or whitted")) << r.err;
    r = run("explain s.yaml --pixel 3 3 --integrator path");
    EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace lucent
