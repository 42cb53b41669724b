// SPDX-License-Identifier: MIT
// The physical camera: the photographic exposure relation, the field of view and aperture of
// a lens on a sensor, and natural vignetting, against their formulas.
#include "lucent/scene/camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lucent/scene/build_scene.h"

namespace lucent {
namespace {

Camera camera_of(const CameraDesc& c) {
    SceneDesc d;
    d.source = "test";
    d.camera = c;
    return build_scene(d, AccelKind::Linear)->camera;
}

CameraDesc lens(int width, int height) {
    CameraDesc c;
    c.from = Point3f(0, 0, 0);
    c.at = Point3f(0, 0, -1);
    c.width = width;
    c.height = height;
    return c;
}

TEST(PhysicalCamera, ExposureFollowsEv100) {
    Camera c;
    c.set_photographic_exposure(100, 1.0f / 125, 16);
    // EV100 = log2(N^2 / t * 100 / S) = log2(256 * 125) = 14.9658; scale 1 / (1.2 * 2^EV100).
    EXPECT_NEAR(c.ev100(), 14.965784, 1e-5);
    EXPECT_NEAR(c.exposure_scale() * (1.2 * 32000), 1, 1e-6);
    EXPECT_TRUE(c.is_physical());
    EXPECT_FALSE(Camera().is_physical());
    EXPECT_FLOAT_EQ(Camera().exposure_scale(), 1);
}

TEST(PhysicalCamera, OneStopPerDoublingOfShutterIsoOrFNumberSquared) {
    auto scale = [](float iso, float t, float n) {
        Camera c;
        c.set_photographic_exposure(iso, t, n);
        return double(c.exposure_scale());
    };
    const double base = scale(100, 1.0f / 250, 8);
    EXPECT_NEAR(scale(100, 1.0f / 125, 8) / base, 2, 2e-6);
    EXPECT_NEAR(scale(200, 1.0f / 250, 8) / base, 2, 2e-6);
    EXPECT_NEAR(scale(100, 1.0f / 250, 8 / std::sqrt(2.0f)) / base, 2, 2e-6);
    EXPECT_NEAR(scale(400, 1.0f / 1000, 8) / base, 1, 2e-6);  // reciprocity
}

TEST(PhysicalCamera, FocalLengthOnASensorGivesTheFieldOfView) {
    CameraDesc c = lens(300, 200);
    c.focal_length = 50;  // on a 36 mm wide sensor: 39.6 degrees across
    Camera cam = camera_of(c);
    // The sensor spans the longer side; across the shorter one tan(half) = 18/50 * 200/300.
    EXPECT_NEAR(cam.half_fov(), std::atan(0.24), 1e-6);
    c.sensor = 24;
    EXPECT_NEAR(camera_of(c).half_fov(), std::atan(12.0 / 50 * 2 / 3), 1e-6);
    EXPECT_FALSE(cam.has_lens());  // no f-number: a pinhole
}

TEST(PhysicalCamera, FNumberWithFocalLengthSetsTheAperture) {
    CameraDesc c = lens(64, 64);
    c.focal_length = 50;
    c.f_number = 2;
    c.f_number_set = c.physical = true;
    Camera cam = camera_of(c);
    // Diameter f / N = 25 mm: radius 12.5 mm, in metres.
    EXPECT_NEAR(cam.aperture_radius(), 0.0125, 1e-7);
    c.meters_per_unit = 0.001f;  // a scene in millimetres
    EXPECT_NEAR(camera_of(c).aperture_radius(), 12.5, 1e-4);
    // Exposure defaults: ISO 100, 1/125 s.
    EXPECT_NEAR(cam.ev100(), std::log2(4.0 * 125), 1e-5);
}

TEST(PhysicalCamera, VignettingIsCosineToTheFourth) {
    CameraDesc c = lens(200, 100);
    c.fov = 60;
    c.vignetting = true;
    Camera cam = camera_of(c);
    EXPECT_FALSE(cam.is_physical());
    for (auto [x, y] : {std::pair{100.0f, 50.0f}, {0.0f, 0.0f}, {200.0f, 30.0f}, {37.5f, 99.0f}}) {
        double cos_theta = dot(cam.generate_ray(x, y).d, cam.forward());
        EXPECT_NEAR(cam.response(x, y), std::pow(cos_theta, 4), 1e-5) << x << " " << y;
    }
}

}  // namespace
}  // namespace lucent
