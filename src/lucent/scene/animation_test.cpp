// SPDX-License-Identifier: MIT
// Keyframe tracks against values worked by hand: straight lines between keys, the held ends,
// and the Catmull-Rom cubic (through its keys, exact on straight-line keys, no kink at a key).
#include "lucent/scene/animation.h"

#include <gtest/gtest.h>

namespace lucent {
namespace {

TEST(KeyTrack, LinearBetweenKeysAndHeldOutside) {
    KeyTrack t;
    t.add(0, {0, 10});
    t.add(10, {5, 10});
    t.add(20, {5, -10});
    EXPECT_FLOAT_EQ(t.at(4, Interpolation::Linear)[0], 2);
    EXPECT_FLOAT_EQ(t.at(4, Interpolation::Linear)[1], 10);
    EXPECT_FLOAT_EQ(t.at(15, Interpolation::Linear)[1], 0);
    EXPECT_FLOAT_EQ(t.at(-3, Interpolation::Linear)[0], 0);   // before the first key
    EXPECT_FLOAT_EQ(t.at(99, Interpolation::Smooth)[1], -10);  // after the last
    EXPECT_EQ(t.first_frame(), 0);
    EXPECT_EQ(t.last_frame(), 20);
}

TEST(KeyTrack, SmoothPassesThroughItsKeysWithTheWorkedValueBetween) {
    KeyTrack t;
    t.add(0, {0});
    t.add(1, {1});
    t.add(2, {0});
    for (double f : {0.0, 1.0, 2.0})
        EXPECT_FLOAT_EQ(t.at(f, Interpolation::Smooth)[0], f == 1 ? 1 : 0);
    // Slopes: 1 at frame 0 (one-sided), 0 at frame 1 (central). Hermite at t = 1/2:
    // h00 p0 + h10 m0 + h01 p1 + h11 m1 = 0 + 1/8 + 1/2 - 0 = 0.625.
    EXPECT_FLOAT_EQ(t.at(0.5, Interpolation::Smooth)[0], 0.625f);
    EXPECT_FLOAT_EQ(t.at(1.5, Interpolation::Smooth)[0], 0.625f);  // mirror image
}

TEST(KeyTrack, SmoothIsExactOnStraightLineKeysUnevenlySpaced) {
    KeyTrack t;
    for (double f : {0.0, 1.0, 5.0, 6.0, 20.0}) t.add(f, {float(3 * f - 2)});
    for (double f = 0; f <= 20; f += 0.37)
        EXPECT_NEAR(t.at(f, Interpolation::Smooth)[0], 3 * f - 2, 1e-4) << f;
}

TEST(KeyTrack, SmoothHasNoKinkAtAKey) {
    KeyTrack t;
    t.add(0, {0});
    t.add(4, {2});
    t.add(5, {7});
    t.add(9, {1});
    // The slopes just before and just after the inner keys agree; linear ones do not.
    const double h = 1e-3;
    for (double key : {4.0, 5.0}) {
        auto slope = [&](double a, double b, Interpolation how) {
            return (t.at(b, how)[0] - t.at(a, how)[0]) / (b - a);
        };
        EXPECT_NEAR(slope(key - h, key, Interpolation::Smooth),
                    slope(key, key + h, Interpolation::Smooth), 0.02)
            << key;
        EXPECT_GT(std::abs(slope(key - h, key, Interpolation::Linear) -
                           slope(key, key + h, Interpolation::Linear)),
                  1)
            << key;
    }
}

}  // namespace
}  // namespace lucent
