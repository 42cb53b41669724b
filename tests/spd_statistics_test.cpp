// SPDX-License-Identifier: MIT
// Ray counts against the statistics Eric Haines published for the SPD scenes (SPD 3.14
// Readme.txt: 513 x 513 eye rays, depth 5, "should all be within about 10%").
#include <gtest/gtest.h>

#include <filesystem>

#include "lucent/io/nff_reader.h"
#include "test_scenes.h"

namespace lucent {
namespace {

std::string spd(const std::string& name) {
    return std::string(LUCENT_SOURCE_DIR) + "/scenes/spd/" + name;
}

RayStats spd_stats(const std::string& name) {
    SceneDesc d = read_nff(spd(name));
    // SPD shoots one ray per pixel corner of a 512 x 512 image: 513 x 513 rays.
    d.camera.width = d.camera.height = 513;
    RayStats stats;
    testing::render(d, 2, &stats);
    return stats;
}

TEST(SpdStatistics, BallsMatchesThePublishedTable) {
    RayStats s = spd_stats("balls-s4.nff");  // the default size, as in the table
    EXPECT_EQ(s.camera, 263169u);
    EXPECT_NEAR(double(s.camera_hits), 263169, 0.10 * 263169);
    EXPECT_NEAR(double(s.reflected), 175095, 0.10 * 175095);
    EXPECT_EQ(s.refracted, 0u);
    EXPECT_NEAR(double(s.shadow), 954368, 0.10 * 954368);
}

TEST(SpdStatistics, DiffuseTetraSpawnsNoSecondaryRays) {
    RayStats s = spd_stats("tetra-s2.nff");
    EXPECT_GT(s.camera_hits, 0u);
    EXPECT_EQ(s.reflected, 0u);
    EXPECT_EQ(s.refracted, 0u);
    // One light; a shadow ray per hit that faces it, never more.
    EXPECT_LE(s.shadow, s.camera_hits);
}

TEST(SpdStatistics, MountGlassSpawnsBothRaysWithinTheDepthLimit) {
    RayStats s = spd_stats("mount-s2.nff");
    EXPECT_GT(s.refracted, 0u);
    // Every transmitter hit spawns a reflection ray; a refraction ray unless it reflects totally.
    EXPECT_GE(s.reflected, s.refracted);
}

}  // namespace
}  // namespace lucent
