// SPDX-License-Identifier: MIT
// Filter profiles against their definitions: supports, symmetry and partitions of unity.
#include "lucent/render/filter.h"

#include <cmath>

#include <gtest/gtest.h>

namespace lucent {
namespace {

TEST(Filter, BoxCoversExactlyThePixelsOwnSquare) {
    Filter box = make_filter(FilterKind::Box);
    EXPECT_EQ(box.radius, 0.5f);
    EXPECT_EQ(box.evaluate(0, 0), 1);
    EXPECT_EQ(box.evaluate(0.49f, -0.49f), 1);
    EXPECT_EQ(box.evaluate(0.51f, 0), 0);
    // A sample on the border between two pixels counts for exactly one of them.
    EXPECT_EQ(box.evaluate_1d(0.5f) + box.evaluate_1d(-0.5f), 1);
}

TEST(Filter, ProfilesAreSymmetricPeakAtTheCentreAndVanishAtTheRadius) {
    for (FilterKind kind : {FilterKind::Tent, FilterKind::Gaussian, FilterKind::Mitchell}) {
        Filter f = make_filter(kind, 1.7f);
        EXPECT_EQ(f.radius, 1.7f);
        for (float x = 0.05f; x < 1.7f; x += 0.1f) {
            EXPECT_FLOAT_EQ(f.evaluate_1d(x), f.evaluate_1d(-x)) << filter_name(kind) << " " << x;
            EXPECT_LE(f.evaluate_1d(x), f.evaluate_1d(0)) << filter_name(kind);
        }
        EXPECT_NEAR(f.evaluate_1d(1.7f), 0, 1e-6f) << filter_name(kind);
        EXPECT_EQ(f.evaluate_1d(1.71f), 0) << filter_name(kind);
        EXPECT_EQ(f.evaluate(0.3f, 0.4f), f.evaluate_1d(0.3f) * f.evaluate_1d(0.4f));
    }
}

// With one sample per pixel on a regular grid, the tent of radius 1 and Mitchell-Netravali
// (B + 2C = 1) of radius 2 sum to one at every offset: a flat image stays flat.
TEST(Filter, TentAndMitchellArePartitionsOfUnity) {
    Filter tent = make_filter(FilterKind::Tent, 1);
    Filter mitchell = make_filter(FilterKind::Mitchell, 2);
    for (float x = 0; x < 1; x += 0.0625f) {
        float t = 0, m = 0;
        for (int k = -3; k <= 3; ++k) {
            t += tent.evaluate_1d(x + k);
            m += mitchell.evaluate_1d(x + k);
        }
        EXPECT_NEAR(t, 1, 1e-6f) << x;
        EXPECT_NEAR(m, 1, 1e-6f) << x;
    }
}

TEST(Filter, MitchellHasItsNegativeLobe) {
    Filter m = make_filter(FilterKind::Mitchell);
    EXPECT_EQ(m.radius, 2);
    // Between 1 and 2 of the cubic's own range it dips below zero: -5/144 at 1.5.
    EXPECT_NEAR(m.evaluate_1d(1.5f), -5.0f / 144, 1e-6f);
    EXPECT_NEAR(m.evaluate_1d(0), (6 - 2.0f / 3) / 6, 1e-6f);
}

TEST(Filter, GaussianFollowsItsBellUpToTheShift) {
    Filter g = make_filter(FilterKind::Gaussian);  // radius 1.5, sigma 0.5
    auto bell = [](float x) { return std::exp(-x * x / (2 * 0.25f)); };
    for (float x : {0.0f, 0.25f, 0.5f, 1.0f})
        EXPECT_NEAR(g.evaluate_1d(x), bell(x) - bell(1.5f), 1e-6f);
}

TEST(Filter, TableFollowsTheProfile) {
    for (FilterKind kind :
         {FilterKind::Box, FilterKind::Tent, FilterKind::Gaussian, FilterKind::Mitchell}) {
        Filter f = make_filter(kind);
        FilterTable table(f);
        for (float x = -f.radius - 0.1f; x <= f.radius + 0.1f; x += 0.0137f)
            EXPECT_NEAR(table.evaluate_1d(x), f.evaluate_1d(x), 5e-5f) << filter_name(kind) << x;
        EXPECT_EQ(table.evaluate_1d(f.radius), f.evaluate_1d(f.radius));
        EXPECT_EQ(table.evaluate_1d(-f.radius), 0);
    }
}

TEST(Filter, NamesRoundTrip) {
    for (FilterKind kind :
         {FilterKind::Box, FilterKind::Tent, FilterKind::Gaussian, FilterKind::Mitchell}) {
        FilterKind parsed;
        ASSERT_TRUE(parse_filter_kind(filter_name(kind), &parsed));
        EXPECT_EQ(parsed, kind);
    }
    FilterKind k;
    EXPECT_FALSE(parse_filter_kind("lanczos", &k));
}

}  // namespace
}  // namespace lucent
