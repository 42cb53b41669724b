// SPDX-License-Identifier: MIT
// Preetham's sky against the paper's formulas: the zenith's luminance and chromaticity for
// several turbidities and sun heights, the Perez shape relative to the zenith, and the sun seen
// through the atmosphere against measured daylight.
#include "lucent/scene/sky.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lucent/core/math.h"
#include "lucent/scene/environment.h"

namespace lucent {
namespace {

Vector3f sun_at(double elevation_degrees) {
    double e = elevation_degrees * M_PI / 180;
    return Vector3f(0, float(std::sin(e)), -float(std::cos(e)));
}

// Preetham et al. 1999, equation A.2 (kcd/m^2), written out again here.
double paper_zenith_luminance(double T, double theta_s) {
    double chi = (4.0 / 9.0 - T / 120.0) * (M_PI - 2 * theta_s);
    return (4.0453 * T - 4.9710) * std::tan(chi) - 0.2155 * T + 2.4192;
}

double paper_zenith_x(double T, double t) {
    return (0.00166 * t * t * t - 0.00375 * t * t + 0.00209 * t) * T * T +
           (-0.02903 * t * t * t + 0.06377 * t * t - 0.03202 * t + 0.00394) * T +
           (0.11693 * t * t * t - 0.21196 * t * t + 0.06052 * t + 0.25886);
}

// CIE xy of linear sRGB (IEC 61966-2-1's matrix).
void rgb_to_xy(const Color& c, double* x, double* y) {
    double X = 0.4124 * c.r + 0.3576 * c.g + 0.1805 * c.b;
    double Y = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    double Z = 0.0193 * c.r + 0.1192 * c.g + 0.9505 * c.b;
    *x = X / (X + Y + Z);
    *y = Y / (X + Y + Z);
}

TEST(PreethamSky, ZenithLuminanceFollowsThePaper) {
    // A value worked by hand: T = 3, sun 30 degrees up (theta_s = 60 degrees): chi = 0.43924,
    // tan chi = 0.46985, Y_z = 7.1649 * 0.46985 + 1.7727 = 5.1392 kcd/m^2.
    EXPECT_NEAR(PreethamSky(sun_at(30), 3).zenith_luminance(), 5139.2, 1.0);
    for (double T : {2.0, 3.0, 6.0})
        for (double elevation : {10.0, 30.0, 60.0}) {
            PreethamSky sky(sun_at(elevation), float(T));
            double theta_s = (90 - elevation) * M_PI / 180;
            double expected = 1000 * paper_zenith_luminance(T, theta_s);
            EXPECT_NEAR(sky.zenith_luminance(), expected, 1e-4 * expected) << T << " " << elevation;
            EXPECT_NEAR(sky.zenith_x(), paper_zenith_x(T, theta_s), 1e-5);
            // The sky's radiance straight up is the zenith's: Perez's shape is relative to it.
            Color up = sky.radiance(Vector3f(0, 1, 0));
            EXPECT_NEAR(luminance(up), expected, 2e-3 * expected);
            double x = 0, y = 0;
            rgb_to_xy(up, &x, &y);
            EXPECT_NEAR(x, sky.zenith_x(), 2e-3);
            EXPECT_NEAR(y, sky.zenith_y(), 2e-3);
        }
}

TEST(PreethamSky, BrightestNearTheSunAndBlackBelowTheHorizon) {
    PreethamSky sky(sun_at(30), 3);
    Vector3f near_sun = normalize(sun_at(33));
    Vector3f away = normalize(Vector3f(0, float(std::sin(M_PI / 6)), float(std::cos(M_PI / 6))));
    EXPECT_GT(luminance(sky.radiance(near_sun)), 2 * luminance(sky.radiance(away)));
    EXPECT_TRUE(sky.radiance(Vector3f(0, -0.1f, -1)).is_black());
    // The sky opposite the sun is bluer than near it.
    Color a = sky.radiance(near_sun), b = sky.radiance(away);
    EXPECT_GT(b.b / b.r, a.b / a.r);
}

TEST(PreethamSky, NightIsDark) {
    PreethamSky sky(sun_at(-5), 3);
    EXPECT_FALSE(sky.sun_up());
    EXPECT_TRUE(sky.radiance(Vector3f(0, 1, 0)).is_black());
    EXPECT_TRUE(sky.sun_radiance().is_black());
}

TEST(PreethamSky, BakedMapHoldsTheSkysRadianceAtTexelCentres) {
    PreethamSky sky(sun_at(40), 2.5f);
    Film map = sky.bake(64, 32);
    for (int y : {0, 5, 12, 15})
        for (int x : {0, 17, 40}) {
            Vector3f d = latlong_direction(Point2f((x + 0.5f) / 64, (y + 0.5f) / 32));
            EXPECT_FLOAT_EQ(map.at(x, y).g, sky.radiance(d).g);
        }
    for (int x = 0; x < 64; ++x) EXPECT_TRUE(map.at(x, 20).is_black());  // below the horizon
}

TEST(PreethamSky, SunIlluminanceMatchesClearDaylight) {
    const float solid_angle = 2 * kPi * (1 - std::cos(kSunAngularRadius));
    // The sun's solid angle: 6.8e-5 sr for its 0.533 degree disk.
    EXPECT_NEAR(solid_angle, 6.80e-5, 0.02e-5);
    // Direct normal illuminance under a clear sky with the sun high is measured at 90 to 110 klx
    // (for example CIE 171:2006's test cases; the luminous solar constant is 133.8 klx).
    float high = luminance(PreethamSky(sun_at(70), 2).sun_radiance()) * solid_angle;
    EXPECT_GT(high, 90e3f);
    EXPECT_LT(high, 115e3f);
    // Lower and hazier, it dims and reddens.
    Color noon = PreethamSky(sun_at(70), 3).sun_radiance();
    Color evening = PreethamSky(sun_at(5), 3).sun_radiance();
    Color hazy = PreethamSky(sun_at(70), 6).sun_radiance();
    EXPECT_LT(luminance(evening), 0.5f * luminance(noon));
    EXPECT_LT(luminance(hazy), luminance(noon));
    EXPECT_GT(evening.r / evening.b, 2 * noon.r / noon.b);
}

}  // namespace
}  // namespace lucent
