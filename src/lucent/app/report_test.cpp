// SPDX-License-Identifier: MIT
// The end-of-render summary: every line it promises, broken samples with their first pixel, and
// an explain command that carries the options that change the image.
#include "lucent/app/report.h"

#include <gtest/gtest.h>

#include "lucent/scene/build_scene.h"
#include "test_helpers.h"

namespace lucent {
namespace {

using testing::contains;

std::unique_ptr<Scene> tiny_scene() {
    SceneDesc d;
    d.source = "t.yaml";
    d.camera.width = 8;
    d.camera.height = 6;
    return build_scene(d);
}

TEST(Report, HasTimeRaysMemoryHashAndSampleLines) {
    auto scene = tiny_scene();
    RenderArgs args;
    args.scene = "t.yaml";
    args.output = "t.png";
    RenderTimes times{0.1, 0.2, 0.3, 0.04, 0.7};
    RayStats rays;
    rays.camera = 48;
    rays.shadow = 10;
    std::string r = render_report(args, *scene, times, rays, 2, 0xabcdef);
    for (const char* part : {"t.yaml -> t.png", "8 x 6", "load 0.100 s", "build 0.200 s",
                             "render 0.300 s", "write 0.040 s", "camera 48", "shadow 10",
                             "memory   peak", "hash 0000000000abcdef", "all finite"})
        EXPECT_TRUE(contains(r, part)) << part << "\n" << r;
    EXPECT_GT(peak_memory_bytes(), 1u << 20);
}

TEST(Report, BrokenSamplesNameTheirFirstPixelAndTheCommandThatExplainsIt) {
    auto scene = tiny_scene();
    RenderArgs args;
    args.scene = "my scene.yaml";
    args.output = "t.png";
    args.spp = 16;
    args.seed = 3;
    args.filter = "mitchell";
    args.width = 8;
    RayStats rays;
    rays.note_sample_problem(SampleProblem::NaN, 5, 4);
    rays.note_sample_problem(SampleProblem::NaN, 3, 4);
    rays.note_sample_problem(SampleProblem::NaN, 7, 2);
    rays.note_sample_problem(SampleProblem::Negative, 1, 1);
    std::string r = render_report(args, *scene, RenderTimes{}, rays, 1, 0);
    EXPECT_TRUE(contains(r, "3 NaN (first at pixel (7, 2))")) << r;
    EXPECT_TRUE(contains(r, "0 infinite")) << r;
    EXPECT_TRUE(contains(r, "1 negative (first at pixel (1, 1))")) << r;
    EXPECT_TRUE(contains(r, "lucent explain 'my scene.yaml' --pixel 7 2 --width 8 --spp 16 "
                            "--seed 3 --filter mitchell"))
        << r;
}

}  // namespace
}  // namespace lucent
