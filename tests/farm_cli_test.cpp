// SPDX-License-Identifier: MIT
// Renders split into parts and merged: four tile parts and four sample parts of the Whitted
// scene and of a path-traced, Gaussian-filtered scene merge to the one-process image's bits, in
// any order; sample parts merge progressively to a render of the samples they hold; and merge
// refuses a missing, repeated, foreign, differently rendered or corrupt part with FILE: error
// and no output.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_fixture.h"
#include "lucent/io/image_io.h"
#include "test_helpers.h"

namespace lucent {
namespace {
namespace fs = std::filesystem;
using testing::contains;
using testing::read_file;
using testing::RunResult;
using testing::write_file;

const std::string kPathScene =
    testing::path_traced_scene("{integrator: path, spp: 64, filter: gaussian}");

class FarmCli : public testing::CliTest {
protected:
    void SetUp() override {
        testing::CliTest::SetUp();
        write_file(m_work / "path.yaml", kPathScene);
        fs::copy_file(fs::path(LUCENT_SOURCE_DIR) / "scenes/whitted.yaml", m_work / "whitted.yaml");
    }
    uint64_t hash_of(const std::string& name) { return read_image((m_work / name).string()).hash(); }
    // Renders the four parts of `scene` split by `split` as NAME1.exr ... NAME4.exr.
    void render_parts(const std::string& scene, const std::string& split, const std::string& name,
                      const std::string& flags = "") {
        for (int k = 1; k <= 4; ++k) {
            RunResult r = run("render " + scene + " -q " + flags + " --split " + split + " --part " +
                              std::to_string(k) + "/4 -o " + name + std::to_string(k) + ".exr");
            ASSERT_EQ(r.exit_code, 0) << r.err;
        }
    }
};

TEST_F(FarmCli, TileAndSampleSplitsMergeToTheOneProcessImage) {
    for (const char* scene : {"whitted.yaml", "path.yaml"}) {
        // Whitted's scene at 4 samples a pixel, so that it splits into 4 sample ranges.
        const std::string flags = std::string(scene) == "whitted.yaml" ? "--width 160 --spp 4" : "";
        ASSERT_EQ(run(std::string("render ") + scene + " -q -o one.pfm " + flags).exit_code, 0);
        const uint64_t one = hash_of("one.pfm");
        for (const char* split : {"tiles", "samples"}) {
            render_parts(scene, split, "p", flags);
            RunResult r = run("merge p3.exr p1.exr p4.exr p2.exr -o merged.pfm");  // any order
            ASSERT_EQ(r.exit_code, 0) << r.err;
            EXPECT_EQ(hash_of("merged.pfm"), one) << scene << " by " << split;
            // The merged PNG is the one render writes, byte for byte.
            ASSERT_EQ(run("merge p1.exr p2.exr p3.exr p4.exr -o merged.png -q").exit_code, 0);
            ASSERT_EQ(run(std::string("render ") + scene + " -q -o one.png " + flags).exit_code, 0);
            EXPECT_EQ(read_file(m_work / "merged.png"), read_file(m_work / "one.png"));
        }
    }
}

TEST_F(FarmCli, SamplePartsMergeProgressivelyToARenderOfTheirSamples) {
    render_parts("path.yaml", "samples", "s");
    // Parts 1 and 2 of 64 samples hold samples 0 to 31: a preview equal to a 32-sample render.
    RunResult preview = run("merge s1.exr s2.exr -o preview.pfm --preview");
    ASSERT_EQ(preview.exit_code, 0) << preview.err;
    EXPECT_TRUE(contains(preview.err, "32 samples a pixel from 2 parts")) << preview.err;
    ASSERT_EQ(run("render path.yaml -q --spp 32 -o thirty-two.pfm").exit_code, 0);
    EXPECT_EQ(hash_of("preview.pfm"), hash_of("thirty-two.pfm"));
    // More samples later: the second half of a 128-sample split adds samples 64 to 127.
    ASSERT_EQ(run("render path.yaml -q --spp 128 --split samples --part 2/2 -o more.exr").exit_code, 0);
    ASSERT_EQ(run("merge s1.exr s2.exr s3.exr s4.exr more.exr -o all.pfm -q").exit_code, 0);
    ASSERT_EQ(run("render path.yaml -q --spp 128 -o hundred.pfm").exit_code, 0);
    EXPECT_EQ(hash_of("all.pfm"), hash_of("hundred.pfm"));
}

TEST_F(FarmCli, MergeRefusesPartsThatDoNotBelongTogether) {
    render_parts("path.yaml", "tiles", "t");
    auto refused = [&](const std::string& parts, const std::string& file, const std::string& why) {
        RunResult r = run("merge " + parts + " -o out.png");
        EXPECT_EQ(r.exit_code, 1) << parts;
        EXPECT_TRUE(contains(r.err, file + ": error: ")) << r.err;
        EXPECT_TRUE(contains(r.err, why)) << r.err;
        EXPECT_FALSE(fs::exists(m_work / "out.png"));
    };
    refused("t1.exr t2.exr t4.exr", "t1.exr", "part 3/4 is missing");
    refused("t1.exr t2.exr t3.exr t4.exr t2.exr", "t2.exr", "part 2/4 is given twice");
    // Another scene (the file changed), and other options.
    write_file(m_work / "path.yaml", kPathScene + "# changed\n");
    ASSERT_EQ(run("render path.yaml -q --part 3/4 -o other-scene.exr").exit_code, 0);
    refused("t1.exr t2.exr other-scene.exr t4.exr", "other-scene.exr", "a part of another scene");
    write_file(m_work / "path.yaml", kPathScene);
    ASSERT_EQ(run("render path.yaml -q --part 3/4 --seed 7 -o other-seed.exr").exit_code, 0);
    refused("t1.exr t2.exr other-seed.exr t4.exr", "other-seed.exr", "with other options");
    // A corrupt part, a plain EXR, and a part split the other way.
    std::string bytes = read_file(m_work / "t3.exr");
    write_file(m_work / "cut.exr", bytes.substr(0, bytes.size() / 2));
    refused("t1.exr t2.exr cut.exr t4.exr", "cut.exr", "EXR");
    ASSERT_EQ(run("render path.yaml -q -o plain.exr").exit_code, 0);
    refused("t1.exr plain.exr", "plain.exr", "not a Lucent part");
    ASSERT_EQ(run("render path.yaml -q --part 3/4 --split samples -o by-samples.exr").exit_code, 0);
    refused("t1.exr t2.exr by-samples.exr t4.exr", "by-samples.exr", "split by samples");
}

TEST_F(FarmCli, PartsAreExrAndAdaptiveRendersSplitOnlyByTiles) {
    RunResult png = run("render path.yaml --part 1/2 -o part.png");
    EXPECT_EQ(png.exit_code, 2);
    EXPECT_TRUE(contains(png.err, "give -o NAME.exr")) << png.err;
    RunResult adaptive = run("render path.yaml --part 1/2 --split samples --adaptive 0.05 -o a.exr");
    EXPECT_EQ(adaptive.exit_code, 2);
    EXPECT_TRUE(contains(adaptive.err, "cannot split an adaptive render")) << adaptive.err;
    EXPECT_EQ(run("render path.yaml --part 3/2 -o a.exr").exit_code, 2);
    RunResult few = run("render path.yaml --spp 2 --part 1/4 --split samples -o a.exr");
    EXPECT_EQ(few.exit_code, 2);
    EXPECT_TRUE(contains(few.err, "needs at least 4 samples a pixel, not 2")) << few.err;
    EXPECT_TRUE(listing().count("a.exr") == 0 && listing().count("part.png") == 0);
}

}  // namespace
}  // namespace lucent
