// SPDX-License-Identifier: MIT
// Every scene of the tutorial (docs/tutorial.md) renders to its stored picture, within a small
// tolerance for rounding on another CPU; and every scene has its picture and its step in the
// page, so that the page and the scenes cannot drift apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_fixture.h"
#include "test_helpers.h"

namespace lucent {
namespace {
namespace fs = std::filesystem;
using testing::contains;

const fs::path kSource = LUCENT_SOURCE_DIR;

std::vector<std::string> tutorial_scenes() {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(kSource / "scenes" / "tutorial"))
        if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

class TutorialImages : public testing::CliTest,
                       public ::testing::WithParamInterface<std::string> {};

TEST_P(TutorialImages, SceneRendersToItsStoredPicture) {
    const std::string name = GetParam();
    const fs::path scene = kSource / "scenes" / "tutorial" / (name + ".yaml");
    const fs::path picture = kSource / "docs" / "images" / "tutorial" / (name + ".png");
    ASSERT_TRUE(fs::exists(picture)) << picture;
    testing::RunResult r = run("render '" + scene.string() + "' -o out.png -q --threads 2");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // 8-bit PNGs decoded to linear; 0.01 RMSE is about one sRGB step everywhere, or a few
    // pixels flipped at an edge.
    testing::RunResult c = run("compare out.png '" + picture.string() + "' --max-rmse 0.01");
    EXPECT_EQ(c.exit_code, 0) << c.out << c.err;
}

INSTANTIATE_TEST_SUITE_P(Tutorial, TutorialImages, ::testing::ValuesIn(tutorial_scenes()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string name = "step" + info.param;
                             for (char& ch : name)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return name;
                         });

TEST(Tutorial, EveryStepIsInThePage) {
    std::string page = testing::read_file(kSource / "docs" / "tutorial.md");
    std::vector<std::string> scenes = tutorial_scenes();
    EXPECT_GE(scenes.size(), 14u);
    for (const std::string& name : scenes) {
        EXPECT_TRUE(contains(page, "images/tutorial/" + name + ".png")) << name;
        EXPECT_TRUE(contains(page, "lucent render scenes/tutorial/" + name + ".yaml")) << name;
        EXPECT_TRUE(contains(page, "lucent explain scenes/tutorial/" + name + ".yaml")) << name;
    }
}

}  // namespace
}  // namespace lucent
