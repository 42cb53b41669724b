// SPDX-License-Identifier: MIT
// The physical camera: the photographic exposure relation, the field of view and aperture of
// a lens on a sensor, and natural vignetting, against their formulas. And the eye rays made a
// row at a time, against those made one by one.
#include "lucent/scene/camera.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>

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

bool same_bits(float a, float b) {
    return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b);
}

// Pixels x0 .. x0 + n - 1 of row y from generate_centre_rays against generate_ray through each
// centre, every field bit for bit; adds the rays compared to *rays.
void expect_row_of_centre_rays(const Camera& c, int view, int x0, int y, int n, int* rays) {
    Ray row[Camera::kCentreRays];
    ASSERT_TRUE(c.generate_centre_rays(x0, y, n, row));
    for (int i = 0; i < n; ++i, ++*rays) {
        Point2f centre(x0 + i + 0.5f, y + 0.5f);
        Ray r = c.generate_ray(centre, Point2f(0.5f, 0.5f), 0);
        for (int k = 0; k < 3; ++k) {
            ASSERT_TRUE(same_bits(row[i].o[k], r.o[k])) << view << " " << x0 + i;
            ASSERT_TRUE(same_bits(row[i].d[k], r.d[k]))
                << "view " << view << " pixel " << x0 + i << ", " << y << " axis " << k << ": "
                << row[i].d[k] << " against " << r.d[k];
        }
        ASSERT_TRUE(same_bits(row[i].t_min, r.t_min)) << view << " " << x0 + i;
        ASSERT_TRUE(same_bits(row[i].t_max, r.t_max));
        ASSERT_TRUE(same_bits(row[i].time, r.time));
    }
}

// Every pixel's ray from generate_centre_rays, a tile's row of 16 at a time and at other starts
// and counts, has the bits of generate_ray through the pixel's centre: random views (some
// looking along an axis, where the basis has zeros), odd sizes and the widest and tallest.
TEST(CentreRays, AreTheRaysOfEachPixelsCentreBitForBit) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-10, 10);
    const int sizes[][2] = {{1024, 1024}, {37, 19}, {1, 1}, {4097, 3}, {3, 2049}, {640, 480}};
    int rays = 0;
    for (int view = 0; view < 24; ++view) {
        Point3f from(u(rng), u(rng), u(rng));
        Point3f at = view % 4 == 0 ? from + Vector3f(0, 0, -3) : Point3f(u(rng), u(rng), u(rng));
        Vector3f up = view % 4 == 0 ? Vector3f(0, 1, 0) : Vector3f(u(rng), u(rng), u(rng));
        const int* size = sizes[view % 6];
        Camera c(from, at, up, 5 + 30 * (view % 5), view % 3 * 0.25f, size[0], size[1]);
        const int starts[] = {0, 16, size[0] - 16, size[0] - 5, size[0] / 2 + 3};
        for (int y = 0; y < size[1]; y += std::max(1, size[1] / 7))
            for (int x0 : starts) {
                if (x0 < 0) continue;
                const int n = std::min(Camera::kCentreRays, size[0] - x0);
                expect_row_of_centre_rays(c, view, x0, y, n, &rays);
                if (HasFatalFailure()) return;
            }
    }
    EXPECT_GT(rays, 5000);
}

// A lens or a shutter needs samples for each ray: no row is made, and nothing is written.
TEST(CentreRays, AreNotMadeForALensOrAShutter) {
    for (int k = 0; k < 2; ++k) {
        Camera c(Point3f(0, 0, 0), Point3f(0, 0, -1), Vector3f(0, 1, 0), 40, 0, 64, 64);
        if (k == 0) c.set_lens(0.1f, 5);
        if (k == 1) c.set_shutter(0, 1);
        Ray row[Camera::kCentreRays];
        row[0].t_min = 42;
        EXPECT_FALSE(c.generate_centre_rays(0, 0, 16, row));
        EXPECT_EQ(row[0].t_min, 42);
    }
}

}  // namespace
}  // namespace lucent
