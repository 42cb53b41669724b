// SPDX-License-Identifier: MIT
// Integration tests of `lucent render --aov`: the debug images' file names, raw values in PFM,
// layers in EXR, the beauty image left as it was, and usage errors that write nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "lucent/io/image_io.h"
#include "cli_fixture.h"
#include "test_helpers.h"

namespace lucent {
namespace {
namespace fs = std::filesystem;
using testing::contains;

using testing::read_file;
using testing::RunResult;
using testing::write_file;

// Every test starts from a lit unit sphere 5 in front of the camera, of 8x8 pixels.
class AovCli : public testing::CliTest {
protected:
    void SetUp() override {
        CliTest::SetUp();
        write_file(m_work / "scene.nff", testing::kOneSphereNff);
    }
};

TEST_F(AovCli, WritesEachDebugImageBesideTheOutput) {
    RunResult r = run("render scene.nff -o img.png --aov depth --aov normal,hits -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(listing(), (std::set<std::string>{"scene.nff", "img.png", "img.depth.png",
                                                "img.normal.png", "img.hits.png"}));
    Film depth = read_image((m_work / "img.depth.png").string());
    EXPECT_EQ(depth.width(), 8);
    EXPECT_GT(depth.height(), 8);  // the legend strip under the heat map
    Film normal = read_image((m_work / "img.normal.png").string());
    EXPECT_EQ(normal.height(), 8);
}

TEST_F(AovCli, PfmHoldsTheRawValues) {
    RunResult r = run("render scene.nff -o img.pfm --aov depth,object,material,acne,ray_depth -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(listing(),
              (std::set<std::string>{"scene.nff", "img.pfm", "img.depth.pfm", "img.object.pfm",
                                     "img.material.pfm", "img.acne.pfm", "img.ray_depth.pfm"}));
    Film depth = read_image((m_work / "img.depth.pfm").string());
    Film object = read_image((m_work / "img.object.pfm").string());
    Film material = read_image((m_work / "img.material.pfm").string());
    Film acne = read_image((m_work / "img.acne.pfm").string());
    Film ray_depth = read_image((m_work / "img.ray_depth.pfm").string());
    ASSERT_EQ(depth.width(), 8);
    ASSERT_EQ(depth.height(), 8);
    // Pixel (4, 4) looks 0.0733 rad off the axis: t = 5 cos a - sqrt(1 - (5 sin a)^2) = 4.0557.
    // The corners see the background.
    EXPECT_NEAR(depth.at(4, 4).r, 4.0557f, 1e-3f);
    EXPECT_EQ(depth.at(0, 0).r, 0);
    EXPECT_EQ(object.at(4, 4).r, 0);
    EXPECT_EQ(object.at(0, 0).r, -1);
    EXPECT_EQ(material.at(4, 4).r, 0);
    EXPECT_EQ(material.at(0, 0).r, -1);
    EXPECT_EQ(ray_depth.at(4, 4).r, 2);  // NFF's rules reflect on Ks > 0: a ray into the sky
    EXPECT_EQ(ray_depth.at(0, 0).r, 0);
    for (const Color& c : acne.pixels()) EXPECT_EQ(c.r, 0);
}

TEST_F(AovCli, BeautyImageIsTheSameWithDebugImages) {
    ASSERT_EQ(run("render scene.nff -o plain.png -q").exit_code, 0);
    RunResult r = run("render scene.nff -o img.png -q --aov albedo,object,material,acne,bvh_nodes");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(read_file(m_work / "plain.png"), read_file(m_work / "img.png"));
    EXPECT_TRUE(fs::exists(m_work / "img.bvh_nodes.png"));
}

TEST_F(AovCli, UnknownNameIsAUsageErrorListingTheKnownOnes) {
    RunResult r = run("render scene.nff -o img.png --aov depth,nromal");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, "nromal")) << r.err;
    EXPECT_TRUE(contains(r.err, "ray_depth")) << r.err;
    EXPECT_EQ(listing(), std::set<std::string>{"scene.nff"});
}

TEST_F(AovCli, BvhNodesWithAnotherAcceleratorIsAUsageError) {
    RunResult r = run("render scene.nff -o img.png --aov depth,bvh_nodes --accel linear");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, "--accel bvh")) << r.err;
    EXPECT_EQ(listing(), std::set<std::string>{"scene.nff"});
}

TEST_F(AovCli, UnwritableOutputWritesNoDebugImage) {
    RunResult r = run("render scene.nff -o missing/img.png --aov depth");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(listing(), std::set<std::string>{"scene.nff"});
}

TEST_F(AovCli, ExrOutputTakesTheDebugImagesAsLayers) {
    RunResult r = run("render scene.nff -o img.exr --aov depth,normal -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(listing(), (std::set<std::string>{"scene.nff", "img.exr"}));
    // The header lists the channels by name: the beauty's R, G, B and the layers'.
    std::string exr = read_file(m_work / "img.exr");
    EXPECT_TRUE(contains(exr, "depth.Y")) << "no depth layer";
    EXPECT_TRUE(contains(exr, "normal.R")) << "no normal layer";
    Film beauty = read_image((m_work / "img.exr").string());
    EXPECT_EQ(beauty.width(), 8);
}

}  // namespace
}  // namespace lucent
