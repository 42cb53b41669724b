// SPDX-License-Identifier: MIT
// Image comparison metrics against hand-computed values, the error maps, the report and JSON.
#include "lucent/app/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lucent/core/error.h"
#include "lucent/render/false_color.h"
#include "test_helpers.h"

namespace lucent {
namespace {
using testing::contains;

// A film whose values are exact in binary, so that differences are exact too.
Film pattern(int w, int h) {
    Film film(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) film.at(x, y) = Color(0.5f * x, 0.25f * y, 1.0f);
    return film;
}

TEST(CompareImages, IdenticalImagesHaveZeroErrorAndInfinitePsnr) {
    Film a = pattern(4, 3);
    ImageDifference d = compare_images(a, a);
    EXPECT_EQ(d.width, 4);
    EXPECT_EQ(d.height, 3);
    EXPECT_EQ(d.rmse, 0);
    EXPECT_EQ(d.relative_mse, 0);
    EXPECT_EQ(d.max_error, 0);
    EXPECT_EQ(d.differing_pixels, 0);
    EXPECT_TRUE(std::isinf(d.psnr) && d.psnr > 0);
}

TEST(CompareImages, ConstantOffsetGivesRmseOfTheOffset) {
    Film b = pattern(4, 3), a = b;
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x) a.at(x, y) = b.at(x, y) + Color(0.125f);
    ImageDifference d = compare_images(a, b);
    EXPECT_DOUBLE_EQ(d.rmse, 0.125);
    EXPECT_DOUBLE_EQ(d.psnr, -20 * std::log10(0.125));  // 18.06 dB
    EXPECT_DOUBLE_EQ(d.max_error, 0.125);
    EXPECT_EQ(d.max_x, 0);  // every pixel ties: the first in reading order
    EXPECT_EQ(d.max_y, 0);
    EXPECT_EQ(d.differing_pixels, 12);
    // By hand: the mean of 0.125^2 / (b^2 + 0.01) over the 36 reference values.
    double sum = 0;
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x)
            for (double v : {0.5 * x, 0.25 * y, 1.0}) sum += 0.015625 / (v * v + 0.01);
    EXPECT_DOUBLE_EQ(d.relative_mse, sum / 36);
}

TEST(CompareImages, SinglePixelChangeIsFoundAtItsPixel) {
    Film b(5, 4), a(5, 4);
    a.at(3, 2) = Color(0, 0.5f, -0.25f);
    ImageDifference d = compare_images(a, b);
    EXPECT_EQ(d.differing_pixels, 1);
    EXPECT_DOUBLE_EQ(d.max_error, 0.5);
    EXPECT_EQ(d.max_x, 3);
    EXPECT_EQ(d.max_y, 2);
    EXPECT_DOUBLE_EQ(d.rmse, std::sqrt((0.25 + 0.0625) / 60));
    EXPECT_DOUBLE_EQ(d.relative_mse, (0.25 / 0.01 + 0.0625 / 0.01) / 60);
}

TEST(CompareImages, RelativeMseDividesByTheSecondImage) {
    Film two(1, 1), one(1, 1);
    two.at(0, 0) = Color(2);
    one.at(0, 0) = Color(1);
    EXPECT_DOUBLE_EQ(compare_images(two, one).relative_mse, 1 / 1.01);
    EXPECT_DOUBLE_EQ(compare_images(one, two).relative_mse, 1 / 4.01);
    EXPECT_DOUBLE_EQ(compare_images(one, two).rmse, compare_images(two, one).rmse);
}

TEST(CompareImages, DifferentSizesAreAnError) {
    EXPECT_THROW(compare_images(Film(4, 3), Film(3, 4)), Error);
    EXPECT_THROW(error_map(Film(4, 3), Film(4, 2)), Error);
}

TEST(CompareImages, NanIsAnInfiniteErrorUnlessInBothImages) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    Film a(2, 1), b(2, 1);
    a.at(0, 0) = b.at(0, 0) = Color(nan, 0, 0);
    EXPECT_EQ(compare_images(a, b).rmse, 0);
    a.at(1, 0) = Color(0, nan, 0);
    ImageDifference d = compare_images(a, b);
    EXPECT_TRUE(std::isinf(d.rmse));
    EXPECT_TRUE(std::isinf(d.max_error));
    EXPECT_EQ(d.max_x, 1);
    EXPECT_EQ(d.differing_pixels, 1);
}

TEST(CompareImages, ErrorMapHoldsEachPixelsLargestChannelError) {
    Film b = pattern(3, 2), a = b;
    a.at(2, 1) = b.at(2, 1) + Color(0.25f, -0.5f, 0.125f);
    a.at(0, 0) = b.at(0, 0) + Color(0, 0, 0.25f);
    Film map = error_map(a, b);
    ASSERT_EQ(map.width(), 3);
    ASSERT_EQ(map.height(), 2);
    EXPECT_EQ(map.at(2, 1), Color(0.5f));
    EXPECT_EQ(map.at(0, 0), Color(0.25f));
    EXPECT_EQ(map.at(1, 0), Color(0));

    Film colored = false_color_error_map(a, b, 0.5);
    EXPECT_EQ(colored.width(), 3);
    EXPECT_GT(colored.height(), 2);  // the legend strip under the image
    EXPECT_EQ(colored.at(2, 1), turbo(1));
    EXPECT_EQ(colored.at(0, 0), turbo(0.5f));
    EXPECT_EQ(colored.at(1, 0), turbo(0));
}

TEST(CompareImages, ReportHasOneLinePerMetric) {
    Film b(5, 4), a(5, 4);
    a.at(3, 2) = Color(0, 0.5f, -0.25f);
    EXPECT_EQ(format_difference(compare_images(a, b), "a.png", "b.exr"),
              "test         a.png\n"
              "reference    b.exr\n"
              "size         5 x 4\n"
              "rmse         0.0721688\n"
              "relative mse 0.520833\n"
              "psnr         22.83 dB\n"
              "max error    0.5 at (3, 2)\n"
              "differing    1 of 20 pixels\n");
    EXPECT_TRUE(
        contains(format_difference(compare_images(b, b), "a", "b"), "psnr         inf dB\n"));
}

TEST(CompareImages, JsonHasEveryFigureAndNullForInfinity) {
    Film a = pattern(2, 2);
    CompareArgs args;
    args.test = "dir/a \"1\".png";
    args.reference = "b.png";
    std::string json = difference_json(compare_images(a, a), args, true);
    for (const char* key :
         {"test", "reference", "width", "height", "rmse", "relative_mse", "psnr_db", "max_error",
          "max_error_x", "max_error_y", "differing_pixels", "pixels", "max_rmse", "passed"})
        EXPECT_TRUE(contains(json, std::string("\"") + key + "\": ")) << key << "\n" << json;
    EXPECT_TRUE(contains(json, "\"psnr_db\": null")) << json;
    EXPECT_TRUE(contains(json, "\"max_rmse\": null")) << json;
    EXPECT_TRUE(contains(json, "\"test\": \"dir/a \\\"1\\\".png\"")) << json;
    EXPECT_TRUE(contains(json, "\"pixels\": 4,")) << json;

    Film b = a;
    b.at(1, 1) = a.at(1, 1) + Color(0.5f);
    args.max_rmse = 0.01;
    json = difference_json(compare_images(a, b), args, false);
    EXPECT_TRUE(contains(json, "\"rmse\": 0.25,")) << json;
    EXPECT_TRUE(contains(json, "\"max_error_x\": 1,")) << json;
    EXPECT_TRUE(contains(json, "\"max_rmse\": 0.01,")) << json;
    EXPECT_TRUE(contains(json, "\"passed\": false")) << json;
}

}  // namespace
}  // namespace lucent
