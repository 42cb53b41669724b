// SPDX-License-Identifier: MIT
#include "lucent/app/json.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace lucent {
namespace {

TEST(Json, FloatsPrintAsTheirShortestDecimal) {
    // As a double, 0.1f is 0.100000001490116...; the float's own shortest decimal is 0.1.
    EXPECT_EQ(json_float(0.1f).dump(), "0.1");
    EXPECT_EQ(json_float(1.0f / 3.0f).dump(), "0.33333334");
    EXPECT_EQ(json_float(-2.5f).dump(), "-2.5");
    // Reading the text back gives the same float, bit for bit, down to the smallest ones.
    for (float v : {1.17549435e-38f, 1e-45f, 3.4028235e38f, 0.7f, 123456.79f}) {
        float back = static_cast<float>(std::stod(json_float(v).dump()));
        EXPECT_EQ(back, v) << json_float(v).dump();
    }
}

TEST(Json, NumbersThatAreNotFiniteAreNull) {
    EXPECT_TRUE(json_float(std::numeric_limits<float>::infinity()).is_null());
    EXPECT_TRUE(json_float(std::nanf("")).is_null());
    EXPECT_TRUE(json_rounded(std::numeric_limits<double>::infinity(), 3).is_null());
    Json j;
    j["psnr"] = std::numeric_limits<double>::infinity();  // a plain double prints null too
    EXPECT_EQ(json_line(j), "{\"psnr\":null}");
}

TEST(Json, RoundedValuesKeepTheirPlaces) {
    EXPECT_EQ(json_rounded(0.37206912345, 6).dump(), "0.372069");
    EXPECT_EQ(json_rounded(16.41723, 4).dump(), "16.4172");
    EXPECT_EQ(json_rounded(2.0, 3).dump(), "2.0");
}

TEST(Json, KeysKeepTheirOrderAndStringsAreEscaped) {
    Json j;
    j["scene"] = "a \"quoted\"\\path\n";
    j["b"] = 1;
    j["a"] = true;
    EXPECT_EQ(json_text(j), "{\n  \"scene\": \"a \\\"quoted\\\"\\\\path\\n\",\n  \"b\": 1,\n"
                            "  \"a\": true\n}\n");
    EXPECT_EQ(json_line(j), "{\"scene\":\"a \\\"quoted\\\"\\\\path\\n\",\"b\":1,\"a\":true}");
}

TEST(Json, BytesThatAreNotUtf8BecomeTheReplacementCharacter) {
    // A file name in Latin-1 ("caf\xe9"): the document stays valid JSON instead of throwing.
    Json j;
    j["scene"] = std::string("caf\xe9.nff");
    EXPECT_EQ(json_line(j), "{\"scene\":\"caf\xef\xbf\xbd.nff\"}");
    EXPECT_NO_THROW(Json::parse(json_text(j)));
}

}  // namespace
}  // namespace lucent
