// SPDX-License-Identifier: MIT
// `lucent render --frames`: one image per frame, named by the output's ####; each frame is the
// still of the keyed values at that frame (written out by hand here); parts of a frame merge to
// it and refuse parts of another frame; --resume skips finished frames; and bad patterns or
// ranges are refused before anything is written.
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
using testing::RunResult;
using testing::write_file;

// The camera moves from x = 0 at frame 1 to x = 2 at frame 3; the ball rises from y = 0 to 1.
std::string scene(const std::string& camera_from, const std::string& ball) {
    return "camera:\n"
           "  at: [0, 0, 0]\n"
           "  resolution: [24, 16]\n" + camera_from +
           "background: [0.2, 0.3, 0.4]\n"
           "lights: [{type: point, position: [3, 5, 4]}]\n"
           "materials: [{name: m, color: [0.8, 0.4, 0.2]}]\n"
           "shapes:\n"
           "  - {type: plane, normal: [0, 1, 0], offset: 1, material: m}\n"
           "  - type: sphere\n"
           "    center: [0, 0, 0]\n"
           "    radius: 0.7\n"
           "    material: m\n" + ball;
}

const std::string kAnimated = "animation: {frames: [1, 3]}\n" +
    scene("  keys:\n"
          "    - {frame: 1, from: [0, 1, 5]}\n"
          "    - {frame: 3, from: [2, 1, 5]}\n",
          "    transform_keys:\n"
          "      - {frame: 1, transform: {translate: [0, 0, 0]}}\n"
          "      - {frame: 3, transform: {translate: [0, 1, 0]}}\n");

// Frame 2 by hand: halfway along both tracks.
const std::string kFrameTwo =
    scene("  from: [1, 1, 5]\n", "    transform: {translate: [0, 0.5, 0]}\n");

class AnimationCli : public testing::CliTest {
protected:
    void SetUp() override {
        testing::CliTest::SetUp();
        write_file(m_work / "anim.yaml", kAnimated);
        write_file(m_work / "two.yaml", kFrameTwo);
    }
    uint64_t hash_of(const std::string& name) { return read_image((m_work / name).string()).hash(); }
};

TEST_F(AnimationCli, EachFrameIsTheStillOfItsKeyedValues) {
    // Without --frames, the scene's own range; the #### takes each frame's number.
    RunResult r = run("render anim.yaml -o f.###.pfm --threads 2");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "3 frames rendered")) << r.err;
    EXPECT_EQ(listing(), (std::set<std::string>{"anim.yaml", "two.yaml", "f.001.pfm", "f.002.pfm",
                                                "f.003.pfm"}));
    ASSERT_EQ(run("render two.yaml -q -o still.pfm --threads 1").exit_code, 0);
    EXPECT_EQ(hash_of("f.002.pfm"), hash_of("still.pfm"));
    EXPECT_NE(hash_of("f.001.pfm"), hash_of("f.002.pfm"));
    EXPECT_NE(hash_of("f.003.pfm"), hash_of("f.002.pfm"));
    // --frames picks a range of its own (outside the scene's, the keys hold their ends).
    ASSERT_EQ(run("render anim.yaml -q --frames 2 -o only#.pfm").exit_code, 0);
    EXPECT_EQ(hash_of("only2.pfm"), hash_of("still.pfm"));
    ASSERT_EQ(run("render anim.yaml -q --frames 3:4 -o late####.pfm").exit_code, 0);
    EXPECT_EQ(hash_of("late0003.pfm"), hash_of("late0004.pfm"));
}

TEST_F(AnimationCli, PartsOfAFrameMergeToItAndNotWithAnotherFrame) {
    for (int k = 1; k <= 2; ++k) {
        std::string part = std::to_string(k);
        RunResult r = run("render anim.yaml -q --frames 1:2 --part " + part + "/2 -o p" + part +
                          ".#.exr");
        ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    ASSERT_EQ(run("merge p1.2.exr p2.2.exr -o merged.pfm -q").exit_code, 0);
    ASSERT_EQ(run("render two.yaml -q -o still.pfm").exit_code, 0);
    EXPECT_EQ(hash_of("merged.pfm"), hash_of("still.pfm"));
    RunResult mixed = run("merge p1.1.exr p2.2.exr -o mixed.pfm");
    EXPECT_EQ(mixed.exit_code, 1);
    EXPECT_TRUE(contains(mixed.err, "p2.2.exr: error:")) << mixed.err;
    EXPECT_FALSE(fs::exists(m_work / "mixed.pfm"));
}

TEST_F(AnimationCli, ResumeSkipsFinishedFrames) {
    ASSERT_EQ(run("render anim.yaml -q -o f#.pfm").exit_code, 0);
    const uint64_t third = hash_of("f3.pfm");
    fs::remove(m_work / "f3.pfm");
    RunResult r = run("render anim.yaml --resume -o f#.pfm");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "frame 1: f1.pfm is there, skipped")) << r.err;
    EXPECT_TRUE(contains(r.err, "frame 2: f2.pfm is there, skipped")) << r.err;
    EXPECT_TRUE(contains(r.err, "1 frames rendered")) << r.err;
    EXPECT_EQ(hash_of("f3.pfm"), third);
}

TEST_F(AnimationCli, BadFramesAndPatternsAreRefusedBeforeAnyOutput) {
    RunResult no_pattern = run("render anim.yaml -o out.png");
    EXPECT_EQ(no_pattern.exit_code, 2);
    EXPECT_TRUE(contains(no_pattern.err, "3 frames (1 to 3) need a run of '#' in out.png"))
        << no_pattern.err;
    RunResult stats = run("render anim.yaml -o o#.png --stats s.json");
    EXPECT_EQ(stats.exit_code, 2);
    EXPECT_TRUE(contains(stats.err, "in s.json")) << stats.err;
    for (const char* bad : {"3:1", "a:b", "-1", "1:", "1.5"}) {
        RunResult r = run(std::string("render anim.yaml -o o#.png --frames ") + bad);
        EXPECT_EQ(r.exit_code, 2) << bad;
        EXPECT_TRUE(contains(r.err, "--frames")) << bad << ": " << r.err;
    }
    // A still scene: frames are the same image, and the user is told so.
    write_file(m_work / "still.nff", testing::kOneSphereNff);
    RunResult still = run("render still.nff --frames 1:2 -o s#.png");
    EXPECT_EQ(still.exit_code, 0) << still.err;
    EXPECT_TRUE(contains(still.err, "nothing in still.nff is keyed")) << still.err;
    EXPECT_EQ(listing(), (std::set<std::string>{"anim.yaml", "two.yaml", "still.nff", "s1.png",
                                                "s2.png"}));
}

TEST_F(AnimationCli, TheShippedAnimationAtAKeyIsThatKeysStill) {
    // scenes/animation/whitted-orbit.yaml at frame 12, its middle key, with the keys written
    // out as a still: the camera at the key's position and the glass raised by 0.6.
    std::string text = testing::read_file(fs::path(LUCENT_SOURCE_DIR) /
                                          "scenes/animation/whitted-orbit.yaml");
    write_file(m_work / "orbit.yaml", text);
    size_t keys = text.find("  keys:\n"), end = text.find("\n\n", keys);
    ASSERT_NE(keys, std::string::npos);
    text.replace(keys, end - keys, "  from: [0.0000, 1.2, -1.0000]");
    size_t tk = text.find("    transform_keys:\n"), children = text.find("    children:");
    ASSERT_NE(tk, std::string::npos);
    text.replace(tk, children - tk, "    transform: {translate: [0, 0.6, 0]}\n");
    write_file(m_work / "still.yaml", text.substr(text.find("camera:")));
    RunResult info = run("info orbit.yaml");
    EXPECT_TRUE(contains(info.out, "animation  frames 1 to 24, 2 keyed")) << info.out;
    ASSERT_EQ(run("render orbit.yaml -q --frames 12 --width 64 -o o#.pfm").exit_code, 0);
    RunResult still = run("render still.yaml --width 64 -o still.pfm");
    ASSERT_EQ(still.exit_code, 0) << still.err;
    EXPECT_EQ(hash_of("o12.pfm"), hash_of("still.pfm"));
}

}  // namespace
}  // namespace lucent
