// SPDX-License-Identifier: MIT
// Unit and statistical tests of the warping functions: domains, normalisation and chi-square fits.
#include "lucent/core/sampling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numeric>
#include <random>
#include <vector>

#include "statistics.h"

namespace lucent {
namespace {

constexpr double kPiD = 3.14159265358979323846;
constexpr float kOneMinusUlp = 0x1.fffffep-1f;

// Inputs that the samplers must survive: both ends of [0,1) and the middle.
const float kEdgeInputs[] = {0.0f, 1e-30f, 0.5f, kOneMinusUlp};

// Uniform floats in [0,1) from a fixed-seed Mersenne twister (24 random bits, never 1).
class UniformSource {
public:
    explicit UniformSource(uint32_t seed) : m_rng(seed) {}
    float next() { return float(m_rng() >> 8) * 0x1p-24f; }
    Point2f next_2d() {
        float a = next();
        return {a, next()};
    }

private:
    std::mt19937 m_rng;
};

using testing::chi_square_p_value;

// The significance of each chi-square test: 1% over the whole file, split Sidak-style over the
// bounded number of goodness-of-fit tests it runs.
const double kChiSquareAlpha = 1.0 - std::pow(0.99, 1.0 / 20.0);

// Composite Simpson rule of f over [a, b] with n (even) intervals.
double simpson(const std::function<double(double)>& f, double a, double b, int n) {
    double h = (b - a) / n, sum = f(a) + f(b);
    for (int i = 1; i < n; ++i) sum += f(a + i * h) * (i % 2 ? 4 : 2);
    return sum * h / 3;
}

// Chi-square test of a direction sampler against an isotropic (phi-independent) pdf of cos theta:
// theta_bins x phi_bins cells over theta in [0, theta_max], plus one cell for theta > theta_max.
double direction_chi_square(const std::function<Vector3f(Point2f)>& sample,
                            const std::function<double(double)>& pdf_of_cos, double theta_max,
                            int num_samples = 1000000, int theta_bins = 20, int phi_bins = 20) {
    int cells = theta_bins * phi_bins + 1;
    std::vector<double> observed(cells, 0.0), expected(cells, 0.0);
    UniformSource source(1234567u);
    for (int i = 0; i < num_samples; ++i) {
        Vector3f w = sample(source.next_2d());
        // atan2 keeps small polar angles accurate, where z = cos theta is quantised by float.
        double theta = std::atan2(std::hypot(double(w.x), double(w.y)), double(w.z));
        double phi = std::atan2(double(w.y), double(w.x));
        if (phi < 0) phi += 2 * kPiD;
        if (theta >= theta_max) {
            observed[cells - 1] += 1;
            continue;
        }
        int ti = std::min(int(theta / theta_max * theta_bins), theta_bins - 1);
        int pi = std::min(int(phi / (2 * kPiD) * phi_bins), phi_bins - 1);
        observed[ti * phi_bins + pi] += 1;
    }
    auto density = [&](double theta) { return pdf_of_cos(std::cos(theta)) * std::sin(theta); };
    double dtheta = theta_max / theta_bins, dphi = 2 * kPiD / phi_bins;
    for (int ti = 0; ti < theta_bins; ++ti) {
        double p = simpson(density, ti * dtheta, (ti + 1) * dtheta, 64) * dphi;
        for (int pi = 0; pi < phi_bins; ++pi) expected[ti * phi_bins + pi] = p * num_samples;
    }
    if (theta_max < kPiD) {
        // Midpoint rule: it never evaluates the pdf exactly at theta_max, where a cone's jumps.
        const int steps = 1 << 16;
        double h = (kPiD - theta_max) / steps, sum = 0;
        for (int i = 0; i < steps; ++i) sum += density(theta_max + (i + 0.5) * h);
        expected[cells - 1] = sum * h * 2 * kPiD * num_samples;
    }
    return chi_square_p_value(observed, expected);
}

// Integral of an isotropic pdf over the sphere (Simpson in theta; phi contributes 2 pi).
double integrate_over_sphere(const std::function<double(double)>& pdf_of_cos, double theta_a = 0,
                             double theta_b = kPiD) {
    return 2 * kPiD *
           simpson([&](double t) { return pdf_of_cos(std::cos(t)) * std::sin(t); }, theta_a,
                   theta_b, 200000);
}

bool is_unit(const Vector3f& v, float tolerance = 1e-5f) {
    return is_finite(v) && std::fabs(length(v) - 1.0f) < tolerance;
}

// A rectangle configuration: corner, two perpendicular edges and the reference point.
struct RectangleCase {
    const char* name;
    Point3f ref, corner;
    Vector3f edge_u, edge_v;
};

const RectangleCase kRectangleCases[] = {
    {"centred above", {0.5f, 0.5f, 1.0f}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
    {"close above a corner", {0.02f, 0.03f, 0.05f}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
    {"off to the side and close", {1.3f, -0.4f, 0.15f}, {0, 0, 0}, {1, 0, 0}, {0, 2, 0}},
    {"below, long thin", {0.2f, 3.0f, -0.7f}, {-1, 0, 0}, {4, 0, 0}, {0, 0.25f, 0}},
    {"tilted and translated",
     {3.0f, -1.0f, 2.5f},
     {1.0f, 2.0f, -0.5f},
     {0.6f, 0.8f, 0.0f},
     {-0.8f * 0.5f, 0.6f * 0.5f, 1.5f}},
    {"grazing, nearly in plane", {2.0f, 0.5f, 0.02f}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
    {"far away", {30.0f, -20.0f, 100.0f}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
};

// Unit normal of a rectangle case.
Vector3f rectangle_normal(const RectangleCase& c) { return normalize(cross(c.edge_u, c.edge_v)); }

// Integral of cos / r^2 over the part [s0,s1] x [t0,t1] of the rectangle (midpoint rule, n x n).
double integrate_solid_angle(const RectangleCase& c, double s0, double s1, double t0, double t1,
                             int n) {
    Vector3f normal = rectangle_normal(c);
    double area = length(cross(c.edge_u, c.edge_v));
    double ds = (s1 - s0) / n, dt = (t1 - t0) / n, sum = 0;
    double cx = double(c.corner.x) - c.ref.x, cy = double(c.corner.y) - c.ref.y,
           cz = double(c.corner.z) - c.ref.z;
    for (int i = 0; i < n; ++i) {
        double s = s0 + (i + 0.5) * ds;
        for (int j = 0; j < n; ++j) {
            double t = t0 + (j + 0.5) * dt;
            double px = cx + s * c.edge_u.x + t * c.edge_v.x;
            double py = cy + s * c.edge_u.y + t * c.edge_v.y;
            double pz = cz + s * c.edge_u.z + t * c.edge_v.z;
            double r2 = px * px + py * py + pz * pz;
            double cos_light =
                std::fabs(px * normal.x + py * normal.y + pz * normal.z) / std::sqrt(r2);
            sum += cos_light / r2;
        }
    }
    return sum * ds * dt * area;
}

// Rectangle parameters (s, t) of a point: p = corner + s edge_u + t edge_v + h normal.
void rectangle_coordinates(const RectangleCase& c, const Point3f& p, double* s, double* t,
                           double* h) {
    Vector3f d = p - c.corner;
    *s = dot(d, c.edge_u) / dot(c.edge_u, c.edge_u);
    *t = dot(d, c.edge_v) / dot(c.edge_v, c.edge_v);
    *h = dot(d, rectangle_normal(c));
}

// Chi-square test of points on a rectangle against uniform density in solid angle: a histogram
// over an 8 x 8 grid of the rectangle, where a cell's probability is its own solid angle (the
// integral of cos / r^2 over it) divided by the whole rectangle's.
double rectangle_chi_square(const RectangleCase& c, const std::function<Point3f(Point2f)>& sample,
                            int num_samples) {
    const int grid = 8;
    double total = integrate_solid_angle(c, 0, 1, 0, 1, 1024);
    std::vector<double> observed(grid * grid, 0.0), expected(grid * grid, 0.0);
    for (int i = 0; i < grid; ++i) {
        for (int j = 0; j < grid; ++j) {
            double cell = integrate_solid_angle(c, double(i) / grid, double(i + 1) / grid,
                                                double(j) / grid, double(j + 1) / grid, 128);
            expected[i * grid + j] = cell / total * num_samples;
        }
    }
    UniformSource source(10);
    for (int k = 0; k < num_samples; ++k) {
        double s, t, h;
        rectangle_coordinates(c, sample(source.next_2d()), &s, &t, &h);
        int i = std::clamp(int(s * grid), 0, grid - 1);
        int j = std::clamp(int(t * grid), 0, grid - 1);
        observed[i * grid + j] += 1;
    }
    return chi_square_p_value(observed, expected);
}

}  // namespace

TEST(SamplingDomain, EdgeInputsGiveFiniteResults) {
    const float cone_limits[] = {-1.0f, 0.0f, 0.5f, 1.0f - 1e-7f, 1.0f};
    const float exponents[] = {0.0f, 1.0f, 30.0f, 1e4f, 1e7f};
    for (float a : kEdgeInputs) {
        for (float b : kEdgeInputs) {
            Point2f u(a, b);
            Point2f d = sample_uniform_disk_concentric(u);
            EXPECT_TRUE(std::isfinite(d.x) && std::isfinite(d.y));
            EXPECT_LE(d.x * d.x + d.y * d.y, 1.0f + 1e-6f);
            EXPECT_TRUE(is_unit(sample_cosine_hemisphere(u))) << a << " " << b;
            EXPECT_TRUE(is_unit(sample_uniform_hemisphere(u))) << a << " " << b;
            EXPECT_TRUE(is_unit(sample_uniform_sphere(u))) << a << " " << b;
            for (float c : cone_limits) {
                EXPECT_TRUE(is_unit(sample_uniform_cone(u, c))) << a << " " << b << " " << c;
            }
            for (float n : exponents) {
                EXPECT_TRUE(is_unit(sample_phong_lobe(u, n))) << a << " " << b << " " << n;
            }
            Point2f bary = sample_uniform_triangle(u);
            EXPECT_GE(bary.x, 0.0f);
            EXPECT_GE(bary.y, 0.0f);
            EXPECT_LE(bary.x + bary.y, 1.0f);
        }
    }
}

TEST(SamplingDisk, ConcentricPointsLieInUnitDisk) {
    UniformSource source(1);
    for (int i = 0; i < 100000; ++i) {
        Point2f d = sample_uniform_disk_concentric(source.next_2d());
        ASSERT_LE(d.x * d.x + d.y * d.y, 1.0f + 1e-6f);
    }
}

TEST(SamplingDisk, ConcentricIsUniformInArea) {
    // Uniform in area means r^2 and the angle are independent and uniform: bin them.
    const int bins = 16, n = 400000;
    std::vector<double> observed(bins * bins, 0.0),
        expected(bins * bins, double(n) / (bins * bins));
    UniformSource source(2);
    for (int i = 0; i < n; ++i) {
        Point2f d = sample_uniform_disk_concentric(source.next_2d());
        double r2 = std::min(double(d.x) * d.x + double(d.y) * d.y, 1.0 - 1e-12);
        double phi = std::atan2(double(d.y), double(d.x)) + kPiD;
        int ri = std::min(int(r2 * bins), bins - 1);
        int pi = std::min(int(phi / (2 * kPiD) * bins), bins - 1);
        observed[ri * bins + pi] += 1;
    }
    EXPECT_GT(chi_square_p_value(observed, expected), kChiSquareAlpha);
}

TEST(SamplingHemisphere, CosineAndUniformDirectionsAreUnitAndAboveHorizon) {
    UniformSource source(3);
    for (int i = 0; i < 100000; ++i) {
        Point2f u = source.next_2d();
        Vector3f c = sample_cosine_hemisphere(u);
        Vector3f h = sample_uniform_hemisphere(u);
        ASSERT_TRUE(is_unit(c));
        ASSERT_GE(c.z, 0.0f);
        ASSERT_TRUE(is_unit(h));
        ASSERT_GT(h.z, 0.0f);
        ASSERT_TRUE(is_unit(sample_uniform_sphere(u)));
    }
}

TEST(SamplingCone, DirectionsStayInsideTheCone) {
    UniformSource source(4);
    const float limits[] = {-0.9f, 0.0f, 0.7f, 0.9999f, 1.0f - 1e-6f};
    for (float cos_max : limits) {
        for (int i = 0; i < 20000; ++i) {
            Vector3f w = sample_uniform_cone(source.next_2d(), cos_max);
            ASSERT_TRUE(is_unit(w));
            ASSERT_GE(w.z, cos_max - 1e-6f) << cos_max;
        }
    }
    EXPECT_FLOAT_EQ(uniform_cone_pdf(0.0f), 1.0f / (2.0f * kPi));
    EXPECT_FLOAT_EQ(uniform_cone_pdf(-1.0f), uniform_sphere_pdf());
}

TEST(SamplingPhong, DirectionsAreUnitAndAboveHorizon) {
    UniformSource source(5);
    const float exponents[] = {0.0f, 2.0f, 100.0f, 1e5f};
    for (float n : exponents) {
        for (int i = 0; i < 20000; ++i) {
            Vector3f w = sample_phong_lobe(source.next_2d(), n);
            ASSERT_TRUE(is_unit(w)) << n;
            ASSERT_GE(w.z, 0.0f) << n;
        }
    }
    EXPECT_FLOAT_EQ(phong_lobe_pdf(1.0f, 0.0f), uniform_hemisphere_pdf());
    EXPECT_FLOAT_EQ(phong_lobe_pdf(-0.1f, 3.0f), 0.0f);
}

TEST(SamplingPdf, EachPdfIntegratesToOne) {
    EXPECT_NEAR(integrate_over_sphere([](double c) { return cosine_hemisphere_pdf(float(c)); }),
                1.0, 1e-4);
    EXPECT_NEAR(integrate_over_sphere([](double) { return uniform_sphere_pdf(); }), 1.0, 1e-4);
    EXPECT_NEAR(integrate_over_sphere([](double) { return uniform_hemisphere_pdf(); }, 0, kPiD / 2),
                1.0, 1e-4);
    for (float cos_max : {-0.5f, 0.0f, 0.6f, 0.99f}) {
        double theta_max = std::acos(double(cos_max));
        EXPECT_NEAR(
            integrate_over_sphere([&](double) { return uniform_cone_pdf(cos_max); }, 0, theta_max),
            1.0, 1e-4)
            << cos_max;
    }
    for (float n : {0.0f, 1.0f, 7.5f, 100.0f, 1000.0f}) {
        EXPECT_NEAR(integrate_over_sphere([&](double c) { return phong_lobe_pdf(float(c), n); }),
                    1.0, 1e-4)
            << n;
    }
}

TEST(SamplingChiSquare, CosineHemisphereMatchesItsPdf) {
    double p = direction_chi_square(
        sample_cosine_hemisphere, [](double c) { return c > 0 ? c / kPiD : 0.0; }, kPiD / 2);
    EXPECT_GT(p, kChiSquareAlpha);
}

TEST(SamplingChiSquare, UniformSphereMatchesItsPdf) {
    double p = direction_chi_square(
        sample_uniform_sphere, [](double) { return 1 / (4 * kPiD); }, kPiD);
    EXPECT_GT(p, kChiSquareAlpha);
}

TEST(SamplingChiSquare, PhongLobeMatchesItsPdf) {
    for (double n : {1.0, 10.0, 100.0, 1000.0}) {
        // Bin the region holding all but 0.1% of the lobe (P(cos < c) = c^(n+1)).
        double theta_max = std::acos(std::pow(1e-3, 1 / (n + 1)));
        double p = direction_chi_square(
            [&](Point2f u) { return sample_phong_lobe(u, float(n)); },
            [&](double c) { return c > 0 ? (n + 1) / (2 * kPiD) * std::pow(c, n) : 0.0; },
            theta_max);
        EXPECT_GT(p, kChiSquareAlpha) << "exponent " << n;
    }
}

TEST(SamplingChiSquare, UniformConeMatchesItsPdf) {
    for (float cos_max_float : {-0.5f, 0.3f, 0.95f, 0.9999f}) {
        double cos_max = cos_max_float;
        double theta_max = std::acos(cos_max);
        double p = direction_chi_square(
            [&](Point2f u) { return sample_uniform_cone(u, float(cos_max)); },
            [&](double c) { return c >= cos_max - 1e-12 ? 1 / (2 * kPiD * (1 - cos_max)) : 0.0; },
            theta_max);
        EXPECT_GT(p, kChiSquareAlpha) << "cos_theta_max " << cos_max;
    }
}

TEST(SamplingChiSquare, RejectsASamplerThatDoesNotMatchThePdf) {
    // The test must have power: cosine samples are not a cos^2 lobe.
    double p = direction_chi_square(
        sample_cosine_hemisphere, [](double c) { return c > 0 ? 3 / (2 * kPiD) * c * c : 0.0; },
        kPiD / 2, 100000);
    EXPECT_LT(p, 1e-6);
}

TEST(SamplingTriangle, BarycentricsLieInTheTriangle) {
    UniformSource source(6);
    for (int i = 0; i < 100000; ++i) {
        Point2f b = sample_uniform_triangle(source.next_2d());
        ASSERT_GE(b.x, 0.0f);
        ASSERT_GE(b.y, 0.0f);
        ASSERT_GE(1.0f - b.x - b.y, 0.0f);
    }
}

TEST(SamplingTriangle, MeanBarycentricsAreOneThird) {
    UniformSource source(7);
    const int n = 1000000;
    double sum0 = 0, sum1 = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
        Point2f b = sample_uniform_triangle(source.next_2d());
        sum0 += b.x;
        sum1 += b.y;
        sum2 += 1.0 - b.x - b.y;
    }
    // Each barycentric has standard deviation sqrt(1/18); allow five standard errors.
    double tolerance = 5 * std::sqrt(1.0 / 18.0 / n);
    EXPECT_NEAR(sum0 / n, 1.0 / 3.0, tolerance);
    EXPECT_NEAR(sum1 / n, 1.0 / 3.0, tolerance);
    EXPECT_NEAR(sum2 / n, 1.0 / 3.0, tolerance);
}

TEST(SamplingTriangle, UniformInAreaOverSubTriangles) {
    // Split the triangle into k^2 congruent sub-triangles: in each lattice cell (i, j) of (b0, b1)
    // with i + j < k, a lower triangle and, if i + j < k - 1, an upper one.
    const int k = 8, n = 640000;
    std::vector<double> observed(2 * k * k, 0.0), expected(2 * k * k, 0.0);
    for (int i = 0; i < k; ++i) {
        for (int j = 0; i + j < k; ++j) {
            expected[2 * (i * k + j)] = double(n) / (k * k);
            if (i + j < k - 1) expected[2 * (i * k + j) + 1] = double(n) / (k * k);
        }
    }
    UniformSource source(8);
    for (int s = 0; s < n; ++s) {
        Point2f b = sample_uniform_triangle(source.next_2d());
        double x = double(b.x) * k, y = double(b.y) * k;
        int i = std::min(int(x), k - 1), j = std::min(int(y), k - 1);
        bool upper = (x - i) + (y - j) >= 1;
        observed[2 * (i * k + j) + (upper ? 1 : 0)] += 1;
    }
    EXPECT_GT(chi_square_p_value(observed, expected), kChiSquareAlpha);
}

TEST(SamplingSphericalRectangle, SolidAngleOfCentredSquareMatchesClosedForm) {
    // A 2 x 2 square seen from distance 1 above its centre subtends 4 atan(1 / sqrt(3)) = 2 pi / 3.
    SphericalRectangle rect =
        make_spherical_rectangle({0, 0, 1}, {-1, -1, 0}, {2, 0, 0}, {0, 2, 0});
    EXPECT_NEAR(solid_angle(rect), 2 * kPi / 3, 1e-6);
}

TEST(SamplingSphericalRectangle, SolidAngleMatchesNumericIntegral) {
    for (const RectangleCase& c : kRectangleCases) {
        SphericalRectangle rect = make_spherical_rectangle(c.ref, c.corner, c.edge_u, c.edge_v);
        double reference = integrate_solid_angle(c, 0, 1, 0, 1, 2048);
        EXPECT_GT(solid_angle(rect), 0.0f) << c.name;
        EXPECT_NEAR(solid_angle(rect), reference, 2e-4 * reference) << c.name;
    }
}

TEST(SamplingSphericalRectangle, SolidAngleDoesNotDependOnSideOrEdgeOrder) {
    for (const RectangleCase& c : kRectangleCases) {
        float base = solid_angle(make_spherical_rectangle(c.ref, c.corner, c.edge_u, c.edge_v));
        float swapped = solid_angle(make_spherical_rectangle(c.ref, c.corner, c.edge_v, c.edge_u));
        Point3f opposite = c.corner + c.edge_u + c.edge_v;
        float reversed =
            solid_angle(make_spherical_rectangle(c.ref, opposite, -c.edge_u, -c.edge_v));
        EXPECT_NEAR(swapped, base, 1e-5f * base) << c.name;
        EXPECT_NEAR(reversed, base, 1e-5f * base) << c.name;
    }
}

TEST(SamplingSphericalRectangle, DegenerateCasesHaveZeroSolidAngle) {
    const Point3f corner(0, 0, 0);
    const Vector3f eu(1, 0, 0), ev(0, 1, 0);
    // In the plane, inside and outside the rectangle.
    EXPECT_EQ(solid_angle(make_spherical_rectangle({0.5f, 0.5f, 0}, corner, eu, ev)), 0.0f);
    EXPECT_EQ(solid_angle(make_spherical_rectangle({3, -2, 0}, corner, eu, ev)), 0.0f);
    // Extremely far away.
    EXPECT_EQ(solid_angle(make_spherical_rectangle({0, 0, 1e5f}, corner, eu, ev)), 0.0f);
    EXPECT_EQ(solid_angle(make_spherical_rectangle({1e6f, 0, 1}, corner, eu, ev)), 0.0f);
    // Zero or parallel edges.
    EXPECT_EQ(solid_angle(make_spherical_rectangle({0, 0, 1}, corner, {0, 0, 0}, ev)), 0.0f);
    EXPECT_EQ(solid_angle(make_spherical_rectangle({0, 0, 1}, corner, eu, {2, 0, 0})), 0.0f);
    // Non-finite input.
    EXPECT_EQ(solid_angle(make_spherical_rectangle({kInfinity, 0, 1}, corner, eu, ev)), 0.0f);

    // The fallback is area sampling: points on the rectangle, spread over it.
    SphericalRectangle rect = make_spherical_rectangle({0.5f, 0.5f, 0}, corner, eu, ev);
    Point3f p = sample_spherical_rectangle(rect, {0.25f, 0.75f});
    EXPECT_FLOAT_EQ(p.x, 0.25f);
    EXPECT_FLOAT_EQ(p.y, 0.75f);
    EXPECT_FLOAT_EQ(p.z, 0.0f);
}

TEST(SamplingSphericalRectangle, SmallButResolvableRectangleKeepsItsSolidAngle) {
    // 1e-6 steradian: far beyond float's reach in the sum-of-angles formula, fine in double.
    SphericalRectangle rect =
        make_spherical_rectangle({0.0005f, 0.0005f, 1}, {0, 0, 0}, {0.001f, 0, 0}, {0, 0.001f, 0});
    EXPECT_NEAR(solid_angle(rect), 1e-6, 1e-9);
}

TEST(SamplingSphericalRectangle, SamplesLieOnTheRectangle) {
    UniformSource source(9);
    for (const RectangleCase& c : kRectangleCases) {
        SphericalRectangle rect = make_spherical_rectangle(c.ref, c.corner, c.edge_u, c.edge_v);
        double size = std::max(length(c.edge_u), length(c.edge_v));
        auto check = [&](Point2f u) {
            Point3f p = sample_spherical_rectangle(rect, u);
            ASSERT_TRUE(is_finite(p)) << c.name;
            double s, t, h;
            rectangle_coordinates(c, p, &s, &t, &h);
            EXPECT_GE(s, -1e-5) << c.name;
            EXPECT_LE(s, 1 + 1e-5) << c.name;
            EXPECT_GE(t, -1e-5) << c.name;
            EXPECT_LE(t, 1 + 1e-5) << c.name;
            EXPECT_LT(std::fabs(h), 1e-5 * size) << c.name;
        };
        for (float a : kEdgeInputs) {
            for (float b : kEdgeInputs) check({a, b});
        }
        for (int i = 0; i < 20000; ++i) check(source.next_2d());
    }
}

TEST(SamplingSphericalRectangle, DirectionsAreUniformInSolidAngle) {
    for (const RectangleCase& c : kRectangleCases) {
        SphericalRectangle rect = make_spherical_rectangle(c.ref, c.corner, c.edge_u, c.edge_v);
        double p = rectangle_chi_square(
            c, [&](Point2f u) { return sample_spherical_rectangle(rect, u); }, 200000);
        EXPECT_GT(p, kChiSquareAlpha) << c.name;
    }
}

TEST(SamplingSphericalRectangle, ChiSquareRejectsAreaSamplingOfACloseRectangle) {
    // The uniformity test has power: area-uniform points are not uniform in solid angle.
    const RectangleCase& c = kRectangleCases[2];
    double p = rectangle_chi_square(
        c, [&](Point2f u) { return c.corner + c.edge_u * u.x + c.edge_v * u.y; }, 20000);
    EXPECT_LT(p, 1e-6);
}

}  // namespace lucent
