// SPDX-License-Identifier: MIT
// The piecewise-constant distributions: densities that integrate to one, samples whose density
// is what pdf() says, and a chi-square fit of 2D samples to the function they follow.
#include "lucent/core/piecewise.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "statistics.h"

namespace lucent {
namespace {

TEST(Distribution1D, DensityIsTheFunctionOverItsMean) {
    const float f[4] = {1, 0, 3, 4};  // mean 2
    Distribution1D d(f, 4);
    EXPECT_FLOAT_EQ(d.integral(), 2);
    EXPECT_FLOAT_EQ(d.pdf(0.1f), 0.5f);
    EXPECT_FLOAT_EQ(d.pdf(0.3f), 0);
    EXPECT_FLOAT_EQ(d.pdf(0.6f), 1.5f);
    EXPECT_FLOAT_EQ(d.pdf(0.9f), 2);
    // The CDF's inverse: a quarter of the mass (bin 0 holds 1/8, bin 2 holds 3/8) ...
    float pdf = 0;
    int bin = -1;
    float x = d.sample(0.0625f, &pdf, &bin);  // halfway through bin 0's share
    EXPECT_EQ(bin, 0);
    EXPECT_FLOAT_EQ(x, 0.125f);
    EXPECT_FLOAT_EQ(pdf, 0.5f);
    x = d.sample(0.125f, &pdf, &bin);  // the start of bin 2: the empty bin 1 is skipped
    EXPECT_EQ(bin, 2);
    EXPECT_FLOAT_EQ(x, 0.5f);
    x = d.sample(0.999f, &pdf, &bin);
    EXPECT_EQ(bin, 3);
    EXPECT_LT(x, 1.0f);
}

TEST(Distribution1D, AllZeroIsUniform) {
    const float f[3] = {0, 0, 0};
    Distribution1D d(f, 3);
    EXPECT_FLOAT_EQ(d.integral(), 0);
    float pdf = 0;
    int bin = -1;
    EXPECT_NEAR(d.sample(0.5f, &pdf, &bin), 0.5f, 1e-6f);
    EXPECT_EQ(bin, 1);
    EXPECT_FLOAT_EQ(pdf, 1);
}

TEST(Distribution2D, SamplesFollowTheFunction) {
    const int nu = 12, nv = 7;
    std::vector<float> f(nu * nv);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> value(0, 1);
    for (float& v : f) v = value(rng) < 0.2f ? 0 : value(rng);  // some empty cells
    Distribution2D d(f.data(), nu, nv);
    double total = 0;
    for (float v : f) total += v;
    EXPECT_NEAR(d.integral(), total / (nu * nv), 1e-6);

    const int n = 200000;
    std::vector<double> observed(nu * nv, 0.0), expected(nu * nv);
    for (int i = 0; i < nu * nv; ++i) expected[i] = n * f[i] / total;
    for (int i = 0; i < n; ++i) {
        float pdf = 0;
        Point2f p = d.sample(Point2f(value(rng), value(rng)), &pdf);
        int cell = std::min(int(p.y * nv), nv - 1) * nu + std::min(int(p.x * nu), nu - 1);
        observed[cell] += 1;
        // The density reported with the sample is the density at it, f / mean.
        ASSERT_NEAR(pdf, d.pdf(p), 1e-4f * pdf);
        ASSERT_NEAR(pdf, f[cell] / d.integral(), 1e-4f * pdf);
    }
    EXPECT_GT(testing::chi_square_p_value(observed, expected), 0.01);
}

}  // namespace
}  // namespace lucent
