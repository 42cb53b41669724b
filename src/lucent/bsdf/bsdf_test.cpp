// SPDX-License-Identifier: MIT
// Tests of the BSDFs: chi-square fits of sampling to the pdfs, reciprocity, white furnaces against
// independent quadratures, Fresnel limits and the laws of specular reflection and refraction.
#include "lucent/bsdf/bsdf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "lucent/bsdf/microfacet.h"
#include "statistics.h"

namespace lucent {
namespace {

constexpr double kPiD = 3.14159265358979323846;

// A small fixed-seed generator (PCG32, O'Neill 2014) so that results do not depend on the
// standard library's distributions.
class Rng {
public:
    explicit Rng(uint64_t seed) : m_state(seed * 6364136223846793005ull + 1442695040888963407ull) {}
    uint32_t next_u32() {
        uint64_t old = m_state;
        m_state = old * 6364136223846793005ull + 1442695040888963407ull;
        uint32_t shifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
        uint32_t rot = static_cast<uint32_t>(old >> 59u);
        return (shifted >> rot) | (shifted << ((~rot + 1u) & 31));
    }
    /// Uniform in [0, 1), never 1.
    float uniform() { return static_cast<float>(next_u32() >> 8) * 0x1p-24f; }
    Point2f uniform2() { return {uniform(), uniform()}; }

private:
    uint64_t m_state;
};

Vector3f direction(double theta_degrees, double phi_degrees = 0) {
    double theta = theta_degrees * kPiD / 180, phi = phi_degrees * kPiD / 180;
    return {static_cast<float>(std::sin(theta) * std::cos(phi)),
            static_cast<float>(std::sin(theta) * std::sin(phi)),
            static_cast<float>(std::cos(theta))};
}

Vector3f random_direction(Rng& rng) {
    double z = 1 - 2.0 * rng.uniform(), phi = 2 * kPiD * rng.uniform();
    double r = std::sqrt(std::max(0.0, 1 - z * z));
    return {static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)),
            static_cast<float>(z)};
}

double channel_mean(const Color& c) { return (double(c.r) + c.g + c.b) / 3; }

// Chi-square goodness of fit, after Nori's chi2test.cpp.

using testing::gamma_q;

// P(X > chi2) for the chi-square distribution with dof degrees of freedom.
double chi_square_p_value(double chi2, int dof) { return gamma_q(0.5 * dof, 0.5 * chi2); }

template <typename F>
double simpson_step(const F& f, double a, double b, double fa, double fm, double fb, double whole,
                    double eps, int depth) {
    double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
    double flm = f(lm), frm = f(rm);
    double left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
    double both = left + right;
    if (depth <= 0 || std::fabs(both - whole) <= 15 * eps) return both + (both - whole) / 15;
    return simpson_step(f, a, m, fa, flm, fm, left, 0.5 * eps, depth - 1) +
           simpson_step(f, m, b, fm, frm, fb, right, 0.5 * eps, depth - 1);
}

// Adaptive Simpson quadrature of f over [a, b].
template <typename F>
double adaptive_simpson(const F& f, double a, double b, double eps, int max_depth) {
    double fa = f(a), fm = f(0.5 * (a + b)), fb = f(b);
    double whole = (b - a) / 6 * (fa + 4 * fm + fb);
    return simpson_step(f, a, b, fa, fm, fb, whole, eps, max_depth);
}

// Integral of the pdf over one (cos theta, phi) cell: dw = dcos dphi.
double integrate_pdf_cell(const Bsdf& bsdf, const Vector3f& wo, double z0, double z1, double phi0,
                          double phi1) {
    auto over_z = [&](double z) {
        double r = std::sqrt(std::max(0.0, 1 - z * z));
        auto over_phi = [&](double phi) {
            Vector3f wi{static_cast<float>(r * std::cos(phi)),
                        static_cast<float>(r * std::sin(phi)), static_cast<float>(z)};
            return static_cast<double>(bsdf_pdf(bsdf, wo, wi));
        };
        return adaptive_simpson(over_phi, phi0, phi1, 1e-8, 9);
    };
    return adaptive_simpson(over_z, z0, z1, 1e-8, 9);
}

constexpr int kCosBins = 16, kPhiBins = 32;
constexpr int kSamples = 1000000;
// Every chi-square test below; Sidak's correction keeps the whole suite's false-alarm rate at 1%.
constexpr int kChiSquareTests = 18;

struct ChiSquareResult {
    double p_value = 0;
    double pdf_integral = 0;
    int dof = 0;
    bool unexpected_samples = false;
};

// Histograms sample_bsdf's non-specular directions against the integrated pdf.
ChiSquareResult chi_square(const Bsdf& bsdf, const Vector3f& wo, uint64_t seed) {
    std::vector<double> observed(kCosBins * kPhiBins, 0), expected(kCosBins * kPhiBins, 0);
    Rng rng(seed);
    for (int n = 0; n < kSamples; ++n) {
        BsdfSample s;
        float uc = rng.uniform();
        Point2f u = rng.uniform2();
        if (!sample_bsdf(bsdf, wo, uc, u, &s) || s.is_specular()) continue;
        double z = std::clamp(double(s.wi.z), -1.0, 1.0);
        double phi = std::atan2(double(s.wi.y), double(s.wi.x));
        if (phi < 0) phi += 2 * kPiD;
        int i = std::clamp(static_cast<int>((z + 1) * 0.5 * kCosBins), 0, kCosBins - 1);
        int j = std::clamp(static_cast<int>(phi / (2 * kPiD) * kPhiBins), 0, kPhiBins - 1);
        observed[i * kPhiBins + j] += 1;
    }
    ChiSquareResult result;
    for (int i = 0; i < kCosBins; ++i) {
        for (int j = 0; j < kPhiBins; ++j) {
            double z0 = -1 + 2.0 * i / kCosBins, z1 = -1 + 2.0 * (i + 1) / kCosBins;
            double p0 = 2 * kPiD * j / kPhiBins, p1 = 2 * kPiD * (j + 1) / kPhiBins;
            double integral = integrate_pdf_cell(bsdf, wo, z0, z1, p0, p1);
            result.pdf_integral += integral;
            expected[i * kPhiBins + j] = integral * kSamples;
        }
    }
    // Pool the cells with few expected samples (the chi-square statistic needs about 5 or more).
    std::vector<int> order(expected.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return expected[a] < expected[b]; });
    const double min_expected = 5;
    double pooled_observed = 0, pooled_expected = 0, chi2 = 0;
    int cells = 0;
    for (int idx : order) {
        double e = expected[idx], o = observed[idx];
        if (e < 1e-9 * kSamples) {
            if (o > kSamples * 1e-5) result.unexpected_samples = true;
            pooled_observed += o;
            pooled_expected += e;
        } else if (e < min_expected || (pooled_expected > 0 && pooled_expected < min_expected)) {
            pooled_observed += o;
            pooled_expected += e;
        } else {
            chi2 += (o - e) * (o - e) / e;
            ++cells;
        }
    }
    if (pooled_expected > 0) {
        chi2 += (pooled_observed - pooled_expected) * (pooled_observed - pooled_expected) /
                pooled_expected;
        ++cells;
    }
    result.dof = cells - 1;
    result.p_value = chi_square_p_value(chi2, result.dof);
    return result;
}

void expect_sampling_matches_pdf(const Bsdf& bsdf, const Vector3f& wo, uint64_t seed) {
    ChiSquareResult r = chi_square(bsdf, wo, seed);
    double significance = 1 - std::pow(1 - 0.01, 1.0 / kChiSquareTests);
    EXPECT_FALSE(r.unexpected_samples) << bsdf_name(bsdf) << ": samples where the pdf is 0";
    EXPECT_GT(r.p_value, significance)
        << bsdf_name(bsdf) << " wo (" << wo.x << ", " << wo.y << ", " << wo.z << "), dof " << r.dof;
    EXPECT_LE(r.pdf_integral, 1.0 + 2e-3) << bsdf_name(bsdf);
    EXPECT_GT(r.pdf_integral, 0.0);
}

TEST(ChiSquare, PValueMatchesClosedForms) {
    // Two degrees of freedom: P(X > x) = exp(-x / 2); one: erfc(sqrt(x / 2)).
    for (double x : {0.1, 1.0, 3.0, 10.0, 40.0}) {
        EXPECT_NEAR(chi_square_p_value(x, 2), std::exp(-x / 2), 1e-12);
        EXPECT_NEAR(chi_square_p_value(x, 1), std::erfc(std::sqrt(x / 2)), 1e-10);
    }
    // The median of chi-square with k dof is about k (1 - 2 / (9 k))^3.
    EXPECT_NEAR(chi_square_p_value(300 * std::pow(1 - 2.0 / 2700, 3), 300), 0.5, 1e-3);
}

TEST(DiffuseBsdf, SamplingMatchesPdf) {
    expect_sampling_matches_pdf(DiffuseBsdf{Color(0.8f)}, direction(40, 10), 1);
    // Two-sided: wo below the surface reflects into the lower hemisphere.
    expect_sampling_matches_pdf(DiffuseBsdf{Color(0.8f)}, direction(125, 200), 2);
}

TEST(ConductorBsdf, SamplingMatchesPdf) {
    ConductorBsdf smooth_ish;
    smooth_ish.alpha_x = smooth_ish.alpha_y = 0.15f;
    expect_sampling_matches_pdf(smooth_ish, direction(40, 20), 3);
    ConductorBsdf rough;
    rough.alpha_x = rough.alpha_y = 0.6f;
    expect_sampling_matches_pdf(rough, direction(70, 80), 4);
    ConductorBsdf anisotropic;
    anisotropic.alpha_x = 0.1f;
    anisotropic.alpha_y = 0.4f;
    expect_sampling_matches_pdf(anisotropic, direction(50, 30), 5);
    ConductorBsdf below;
    below.alpha_x = 0.5f;
    below.alpha_y = 0.2f;
    expect_sampling_matches_pdf(below, direction(120, 60), 6);
}

TEST(DielectricBsdf, SamplingMatchesPdf) {
    DielectricBsdf glass;
    glass.alpha_x = glass.alpha_y = 0.3f;
    expect_sampling_matches_pdf(glass, direction(35, 10), 7);
    // From inside, below and near the critical angle (41.8 degrees).
    expect_sampling_matches_pdf(glass, direction(150, 40), 8);
    expect_sampling_matches_pdf(glass, direction(140, 40), 9);
    DielectricBsdf anisotropic;
    anisotropic.alpha_x = 0.2f;
    anisotropic.alpha_y = 0.5f;
    anisotropic.eta = 1.33f;
    expect_sampling_matches_pdf(anisotropic, direction(60, 45), 10);
}

TEST(PlasticBsdf, SamplingMatchesPdf) {
    PlasticBsdf rough{Color(0.5f), 1.5f, 0.2f};
    expect_sampling_matches_pdf(rough, direction(45, 0), 11);
    // The smooth coat's delta is left out of the histogram; the base is what remains.
    PlasticBsdf smooth{Color(0.7f), 1.5f, 0.0f};
    expect_sampling_matches_pdf(smooth, direction(60, 0), 12);
}

TEST(PrincipledBsdf, SamplingMatchesPdf) {
    PrincipledBsdf dielectric{Color(0.8f, 0.5f, 0.3f), 0, 0.5f, 1.5f, 0};
    expect_sampling_matches_pdf(dielectric, direction(30, 0), 13);
    PrincipledBsdf metal{Color(0.9f, 0.6f, 0.2f), 1, 0.4f, 1.5f, 0};
    expect_sampling_matches_pdf(metal, direction(55, 70), 14);
    PrincipledBsdf mix{Color(0.5f), 0.5f, 0.8f, 1.5f, 0};
    expect_sampling_matches_pdf(mix, direction(75, 10), 15);
    PrincipledBsdf transmissive{Color(0.9f), 0, 0.6f, 1.5f, 0.7f};
    expect_sampling_matches_pdf(transmissive, direction(40, 0), 16);
    expect_sampling_matches_pdf(transmissive, direction(160, 0), 17);
    PrincipledBsdf glossy_metal{Color(0.95f), 1, 0.6f, 1.5f, 0};
    expect_sampling_matches_pdf(glossy_metal, direction(-20, 0), 18);
}

// Integral of pdf over the sphere by the same cell quadrature the chi-square tests use.
double pdf_integral(const Bsdf& bsdf, const Vector3f& wo) {
    double sum = 0;
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j)
            sum += integrate_pdf_cell(bsdf, wo, -1 + i / 4.0, -1 + (i + 1) / 4.0, j * kPiD / 4,
                                      (j + 1) * kPiD / 4);
    return sum;
}

TEST(DiffuseBsdf, PdfIntegratesToOne) {
    EXPECT_NEAR(pdf_integral(DiffuseBsdf{}, direction(30)), 1.0, 1e-3);
    EXPECT_NEAR(pdf_integral(DiffuseBsdf{}, direction(100)), 1.0, 1e-3);
}

TEST(Bsdf, PdfIntegratesToAtMostOne) {
    ConductorBsdf conductor;
    conductor.alpha_x = conductor.alpha_y = 0.5f;
    DielectricBsdf glass;
    glass.alpha_x = glass.alpha_y = 0.4f;
    PlasticBsdf plastic{Color(0.5f), 1.5f, 0.4f};
    PrincipledBsdf principled{Color(0.5f), 0.3f, 0.5f, 1.5f, 0.5f};
    for (const Bsdf& b : std::vector<Bsdf>{conductor, glass, plastic, principled}) {
        for (double theta : {0.0, 45.0, 80.0, 135.0}) {
            double integral = pdf_integral(b, direction(theta, 30));
            EXPECT_LE(integral, 1.0 + 1e-3) << bsdf_name(b) << " theta " << theta;
            // The samplers lose only reflections below the horizon (and refractions that come
            // out on the wrong side).
            EXPECT_GT(integral, 0.6) << bsdf_name(b) << " theta " << theta;
        }
    }
    // At normal incidence the visible normals are distributed as D(h) cos(theta_h), under which
    // sin^2(theta_h) / (alpha^2 cos^2 + sin^2) is uniform; a reflection stays above the horizon
    // when theta_h < 45 degrees, with probability 1 / (1 + alpha^2) = 0.8 for alpha = 0.5.
    EXPECT_NEAR(pdf_integral(conductor, direction(0)), 0.8, 1e-3);
}

std::vector<Bsdf> reflective_bsdfs() {
    ConductorBsdf gold;
    conductor_preset("gold", &gold.eta, &gold.k);
    gold.alpha_x = 0.2f;
    gold.alpha_y = 0.5f;
    ConductorBsdf schlick;
    schlick.use_f0 = true;
    schlick.f0 = Color(0.9f, 0.5f, 0.1f);
    schlick.alpha_x = schlick.alpha_y = 0.3f;
    return {DiffuseBsdf{Color(0.3f, 0.6f, 0.9f)},
            gold,
            schlick,
            PlasticBsdf{Color(0.6f), 1.5f, 0.25f},
            PlasticBsdf{Color(0.6f), 1.5f, 0.0f},
            PrincipledBsdf{Color(0.8f, 0.4f, 0.2f), 0.0f, 0.5f, 1.5f, 0},
            PrincipledBsdf{Color(0.8f, 0.4f, 0.2f), 0.6f, 0.3f, 1.5f, 0},
            PrincipledBsdf{Color(0.8f, 0.4f, 0.2f), 1.0f, 0.9f, 1.5f, 0}};
}

TEST(Bsdf, ReflectionIsReciprocal) {
    Rng rng(12111);
    for (const Bsdf& b : reflective_bsdfs()) {
        for (int n = 0; n < 2000; ++n) {
            Vector3f wo = random_direction(rng), wi = random_direction(rng);
            if (wo.z * wi.z < 0) wi.z = -wi.z;
            Color a = bsdf_f(b, wo, wi), c = bsdf_f(b, wi, wo);
            double scale = std::max(1e-3, std::max(channel_mean(a), channel_mean(c)));
            EXPECT_NEAR(a.r, c.r, 1e-4 * scale) << bsdf_name(b);
            EXPECT_NEAR(a.g, c.g, 1e-4 * scale) << bsdf_name(b);
            EXPECT_NEAR(a.b, c.b, 1e-4 * scale) << bsdf_name(b);
        }
    }
}

TEST(Bsdf, SampleAgreesWithEvaluation) {
    std::vector<Bsdf> bsdfs = reflective_bsdfs();
    DielectricBsdf glass;
    glass.alpha_x = 0.3f;
    glass.alpha_y = 0.1f;
    glass.tint = Color(0.9f, 0.8f, 0.7f);
    bsdfs.push_back(glass);
    bsdfs.push_back(PrincipledBsdf{Color(0.7f), 0.2f, 0.5f, 1.4f, 0.6f});
    Rng rng(7);
    int checked = 0;
    for (const Bsdf& b : bsdfs) {
        for (TransportMode mode : {TransportMode::Radiance, TransportMode::Importance}) {
            for (int n = 0; n < 3000; ++n) {
                Vector3f wo = random_direction(rng);
                BsdfSample s;
                if (!sample_bsdf(b, wo, rng.uniform(), rng.uniform2(), &s, mode)) continue;
                EXPECT_GT(s.pdf, 0.0f);
                EXPECT_TRUE(std::isfinite(s.f.r) && std::isfinite(s.f.g) && std::isfinite(s.f.b));
                EXPECT_NEAR(length(s.wi), 1.0f, 1e-4f);
                if (s.is_specular()) continue;
                Color f = bsdf_f(b, wo, s.wi, mode);
                float pdf = bsdf_pdf(b, wo, s.wi);
                EXPECT_NEAR(s.pdf, pdf, 1e-3f * pdf) << bsdf_name(b);
                EXPECT_NEAR(s.f.r, f.r, 1e-3f * f.r + 1e-7f) << bsdf_name(b);
                EXPECT_NEAR(s.f.g, f.g, 1e-3f * f.g + 1e-7f) << bsdf_name(b);
                EXPECT_NEAR(s.f.b, f.b, 1e-3f * f.b + 1e-7f) << bsdf_name(b);
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 30000);
}

TEST(Bsdf, DegenerateInputsGiveZeroNotNan) {
    ConductorBsdf rough;
    rough.alpha_x = rough.alpha_y = 0.3f;
    ConductorBsdf half_rough;
    half_rough.alpha_x = 0.4f;  // alpha_y stays 0
    DielectricBsdf glass;
    glass.alpha_x = glass.alpha_y = 0.2f;
    std::vector<Bsdf> bsdfs = reflective_bsdfs();
    for (const Bsdf& b :
         std::vector<Bsdf>{rough, half_rough, glass, DielectricBsdf{}, ThinDielectricBsdf{},
                           ConductorBsdf{}, PrincipledBsdf{Color(0.5f), 0, 0, 1.5f, 1}})
        bsdfs.push_back(b);
    const Vector3f grazing{1, 0, 0}, up{0, 0, 1}, down{0, 0, -1};
    Rng rng(3);
    for (const Bsdf& b : bsdfs) {
        for (const Vector3f& wo : {grazing, up, down}) {
            for (const Vector3f& wi : {grazing, up, down, Vector3f{-1, 0, 0}}) {
                Color f = bsdf_f(b, wo, wi);
                float pdf = bsdf_pdf(b, wo, wi);
                EXPECT_TRUE(f.r >= 0 && f.g >= 0 && f.b >= 0) << bsdf_name(b);
                EXPECT_TRUE(std::isfinite(f.r) && std::isfinite(f.g) && std::isfinite(f.b));
                EXPECT_TRUE(pdf >= 0 && std::isfinite(pdf)) << bsdf_name(b);
            }
            BsdfSample s;
            if (sample_bsdf(b, grazing, 0.5f, {0.5f, 0.5f}, &s)) ADD_FAILURE() << bsdf_name(b);
            for (float uc : {0.0f, 0.999999f}) {
                for (Point2f u : {Point2f{0, 0}, Point2f{0.999999f, 0.999999f}, Point2f{0, 0.5f}}) {
                    if (!sample_bsdf(b, wo, uc, u, &s)) continue;
                    EXPECT_TRUE(s.pdf > 0 && std::isfinite(s.pdf)) << bsdf_name(b);
                    EXPECT_TRUE(std::isfinite(s.f.r) && s.f.r >= 0) << bsdf_name(b);
                    EXPECT_TRUE(is_finite(s.wi)) << bsdf_name(b);
                }
            }
        }
    }
}

// White furnaces: directional albedos against closed forms and independent quadratures.

// Estimate of the directional albedo int f |cos wi| dwi by sample_bsdf on a jittered grid.
double sampled_albedo(const Bsdf& bsdf, const Vector3f& wo, TransportMode mode, int grid = 256,
                      uint64_t seed = 5) {
    Rng rng(seed);
    double sum = 0;
    for (int i = 0; i < grid; ++i) {
        for (int j = 0; j < grid; ++j) {
            Point2f u{(i + rng.uniform()) / grid, (j + rng.uniform()) / grid};
            BsdfSample s;
            if (!sample_bsdf(bsdf, wo, rng.uniform(), u, &s, mode)) continue;
            sum += channel_mean(s.f) * std::fabs(s.wi.z) / s.pdf;
        }
    }
    return sum / (double(grid) * grid);
}

TEST(DiffuseBsdf, WhiteFurnaceReflectsEverything) {
    DiffuseBsdf white{Color(1)};
    EXPECT_NEAR(sampled_albedo(white, direction(30), TransportMode::Radiance, 64), 1.0, 1e-3);
    EXPECT_NEAR(sampled_albedo(white, direction(170), TransportMode::Radiance, 64), 1.0, 1e-3);
    // The same by quadrature of f |cos| over the hemisphere, without the sampler.
    double sum = 0;
    const int n = 400;
    for (int i = 0; i < n; ++i) {
        double z = (i + 0.5) / n, r = std::sqrt(1 - z * z);
        for (int j = 0; j < 8; ++j) {
            double phi = 2 * kPiD * (j + 0.5) / 8;
            Vector3f wi(r * std::cos(phi), r * std::sin(phi), z);
            sum += channel_mean(bsdf_f(white, direction(20), wi)) * z * (1.0 / n) * (2 * kPiD / 8);
        }
    }
    EXPECT_NEAR(sum, 1.0, 1e-3);
}

TEST(DielectricBsdf, SmoothWhiteFurnaceReflectsPlusTransmitsEverything) {
    Rng rng(11);
    for (float eta : {1.5f, 1.33f, 2.4f}) {
        DielectricBsdf glass;
        glass.eta = eta;
        for (double theta : {0.0, 30.0, 60.0, 89.0, 100.0, 135.0, 160.0, 180.0}) {
            Vector3f wo = direction(theta, 25);
            for (int n = 0; n < 200; ++n) {
                BsdfSample s;
                ASSERT_TRUE(sample_bsdf(glass, wo, rng.uniform(), rng.uniform2(), &s,
                                        TransportMode::Importance));
                // Each sample's weight is R / P(R) = R / R or T / T.
                EXPECT_NEAR(channel_mean(s.f) * std::fabs(s.wi.z) / s.pdf, 1.0, 1e-5)
                    << "eta " << eta << " theta " << theta;
            }
        }
    }
}

// Smith's Lambda of isotropic GGX for a direction of cosine cos_theta, in double.
double lambda_ggx(double alpha, double cos_theta) {
    double c2 = cos_theta * cos_theta;
    if (c2 <= 0) return 1e300;
    double tan2 = std::max(0.0, 1 - c2) / c2;
    return (std::sqrt(1 + alpha * alpha * tan2) - 1) / 2;
}

// Exact dielectric Fresnel from the textbook formulas (n1 the incident side's index).
double fresnel_textbook(double cos_i, double n1, double n2) {
    double sin_t = n1 / n2 * std::sqrt(std::max(0.0, 1 - cos_i * cos_i));
    if (sin_t >= 1) return 1;
    double cos_t = std::sqrt(1 - sin_t * sin_t);
    double rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
    double rp = (n1 * cos_t - n2 * cos_i) / (n1 * cos_t + n2 * cos_i);
    return 0.5 * (rs * rs + rp * rp);
}

// Single-scattering albedo of isotropic GGX by brute-force quadrature over microfacet normals:
// int D(h) h.z dwh is 1 and uniform in (y, phi) with y = t^2 / (1 + t^2), t = tan(theta_h) /
// alpha, so the albedo int f |cos wi| dwi becomes the average over (y, phi) of
// (wo.h / (cos_o h.z)) [F G2(wo, wr) + (1 - F) G2(wo, wt)] (the reflection and, when eta > 0,
// Importance-mode refraction Jacobians cancel against f's). eta == 0: a mirror with F = 1.
// wo = (sin, 0, cos) with cos_o > 0; eta = n_below / n_above.
double quadrature_albedo(double alpha, double cos_o, double eta) {
    const int ny = 3000, nphi = 256;
    double sin_o = std::sqrt(std::max(0.0, 1 - cos_o * cos_o));
    double wo[3] = {sin_o, 0, cos_o};
    double lambda_o = lambda_ggx(alpha, cos_o);
    double sum = 0;
    for (int i = 0; i < ny; ++i) {
        double y = (i + 0.5) / ny;
        double tan_h = alpha * std::sqrt(y / (1 - y));
        double cos_h = 1 / std::sqrt(1 + tan_h * tan_h), sin_h = tan_h * cos_h;
        for (int j = 0; j < nphi; ++j) {
            double phi = kPiD * (j + 0.5) / nphi;  // symmetric in phi: half the circle
            double h[3] = {sin_h * std::cos(phi), sin_h * std::sin(phi), cos_h};
            double c = wo[0] * h[0] + wo[1] * h[1] + wo[2] * h[2];
            if (c <= 0) continue;
            double weight = c / (cos_o * cos_h);
            double f = eta > 0 ? fresnel_textbook(c, 1, eta) : 1;
            double wr_z = 2 * c * h[2] - wo[2];
            double value = 0;
            if (wr_z > 0) value += f / (1 + lambda_o + lambda_ggx(alpha, wr_z));
            if (eta > 0 && f < 1) {
                // Snell's law about h: wt = -wo / eta + (c / eta - cos_t) h.
                double cos_t = std::sqrt(1 - (1 - c * c) / (eta * eta));
                double wt_z = -wo[2] / eta + (c / eta - cos_t) * h[2];
                if (wt_z < 0) value += (1 - f) / (1 + lambda_o + lambda_ggx(alpha, -wt_z));
            }
            sum += weight * value;
        }
    }
    return sum / (double(ny) * nphi);
}

TEST(ConductorBsdf, WhiteFurnaceLosesOnlySingleScatteringEnergy) {
    ConductorBsdf white;
    white.use_f0 = true;
    white.f0 = Color(1);
    std::printf("GGX conductor, F = 1: directional albedo (single scattering)\n");
    std::printf("roughness  alpha   albedo(0 deg)  quadrature   albedo(60 deg)  quadrature\n");
    double previous[2] = {2, 2};
    for (int r = 1; r <= 10; ++r) {
        float roughness = 0.1f * r;
        white.alpha_x = white.alpha_y = roughness_to_alpha(roughness);
        double albedo[2], reference[2];
        for (int a = 0; a < 2; ++a) {
            double theta = a == 0 ? 0.0 : 60.0;
            albedo[a] = sampled_albedo(white, direction(theta), TransportMode::Radiance);
            reference[a] = quadrature_albedo(white.alpha_x, std::cos(theta * kPiD / 180), 0);
            EXPECT_NEAR(albedo[a], reference[a], 3e-3) << "roughness " << roughness;
            EXPECT_LE(albedo[a], 1.0 + 1e-3);
            EXPECT_LE(albedo[a], previous[a] + 1e-3) << "albedo falls with roughness";
            previous[a] = albedo[a];
        }
        std::printf("%9.1f  %5.3f  %13.4f  %10.4f  %14.4f  %10.4f\n", roughness, white.alpha_x,
                    albedo[0], reference[0], albedo[1], reference[1]);
        if (r == 1) {
            EXPECT_GT(albedo[0], 0.995);
            EXPECT_GT(albedo[1], 0.99);
        }
        if (r == 10) {
            // At normal incidence with alpha = 1, h is distributed with sin^2(theta_h) uniform,
            // half the reflections go below the horizon and G2 = (1 - 2y) / (1 - y) for the rest
            // (y = sin^2): the albedo is 1 - ln 2 in closed form.
            EXPECT_NEAR(albedo[0], 1 - std::log(2.0), 2e-3);
            EXPECT_LT(albedo[1], 0.6);
            EXPECT_GT(albedo[1], 0.3);
        }
        RecordProperty("albedo_0deg_roughness_" + std::to_string(r), std::to_string(albedo[0]));
        RecordProperty("albedo_60deg_roughness_" + std::to_string(r), std::to_string(albedo[1]));
    }
}

TEST(DielectricBsdf, RoughWhiteFurnaceLosesOnlySingleScatteringEnergy) {
    struct Case {
        float alpha;
        double theta;
    };
    for (Case c : {Case{0.1f, 0}, Case{0.3f, 45}, Case{0.7f, 60}, Case{0.3f, 160}, Case{0.5f, 130},
                   Case{0.7f, 180}}) {
        DielectricBsdf glass;
        glass.alpha_x = glass.alpha_y = c.alpha;
        Vector3f wo = direction(c.theta);
        double albedo = sampled_albedo(glass, wo, TransportMode::Importance);
        // From inside, the same as from outside a medium of index 1 / eta (all directions turned).
        double eta = wo.z > 0 ? glass.eta : 1 / glass.eta;
        double reference = quadrature_albedo(c.alpha, std::fabs(wo.z), eta);
        EXPECT_NEAR(albedo, reference, 3e-3) << "alpha " << c.alpha << " theta " << c.theta;
        EXPECT_LE(albedo, 1.0 + 1e-3);
        if (c.alpha <= 0.1f) {
            EXPECT_GT(albedo, 0.99);
        }
    }
}

TEST(DielectricBsdf, RadianceModeScalesTransmissionByInverseEtaSquared) {
    DielectricBsdf glass;
    glass.alpha_x = glass.alpha_y = 0.3f;
    Vector3f wo = direction(30), wi = direction(165, 180), wo_inside = direction(165, 180),
             wi_outside = direction(30);
    Color radiance = bsdf_f(glass, wo, wi, TransportMode::Radiance);
    Color importance = bsdf_f(glass, wo, wi, TransportMode::Importance);
    ASSERT_GT(importance.r, 0);
    EXPECT_NEAR(radiance.r / importance.r, 1 / (1.5 * 1.5), 1e-5);
    Color radiance_out = bsdf_f(glass, wo_inside, wi_outside, TransportMode::Radiance);
    Color importance_out = bsdf_f(glass, wo_inside, wi_outside, TransportMode::Importance);
    ASSERT_GT(importance_out.r, 0);
    EXPECT_NEAR(radiance_out.r / importance_out.r, 1.5 * 1.5, 1e-4);
}

TEST(PlasticBsdf, WhiteBaseUnderSmoothCoatReflectsEverything) {
    // The base's geometric series (1 - Fdr)^-1 and the coat's transmittances conserve energy
    // exactly for a white base: what the coat does not reflect, the base returns.
    for (float eta : {1.3f, 1.5f, 2.0f}) {
        PlasticBsdf plastic{Color(1), eta, 0};
        for (double theta : {0.0, 45.0, 75.0}) {
            Vector3f wo = direction(theta);
            BsdfSample s;
            ASSERT_TRUE(sample_bsdf(plastic, wo, 0, {0.5f, 0.5f}, &s));
            ASSERT_TRUE(s.is_specular());
            double coat = channel_mean(s.f) * s.wi.z;
            double base = 0;
            const int n = 400;
            for (int i = 0; i < n; ++i) {
                double z = (i + 0.5) / n, r = std::sqrt(1 - z * z);
                Vector3f wi(r, 0, z);  // the base is isotropic
                base += channel_mean(bsdf_f(plastic, wo, wi)) * z * (2 * kPiD / n);
            }
            EXPECT_NEAR(coat + base, 1.0, 3e-3) << "eta " << eta << " theta " << theta;
        }
    }
}

// Fresnel reflectances against the textbook formulas.

TEST(Fresnel, ConductorAtNormalIncidence) {
    for (float eta : {0.2f, 1.1f, 1.65f}) {
        for (float k : {0.0f, 2.4f, 9.2f}) {
            double expected = ((eta - 1.0) * (eta - 1.0) + double(k) * k) /
                              ((eta + 1.0) * (eta + 1.0) + double(k) * k);
            EXPECT_NEAR(conductor_reflectance(1.0f, eta, k), expected, 1e-5);
        }
    }
    EXPECT_NEAR(conductor_reflectance(0.0f, 0.2f, 3.9f), 1.0, 1e-5);
    // k = 0 is a dielectric.
    for (double cos_i : {0.9, 0.5, 0.1})
        EXPECT_NEAR(conductor_reflectance(float(cos_i), 1.5f, 0.0f),
                    fresnel_textbook(cos_i, 1, 1.5), 1e-5);
}

TEST(Fresnel, DielectricLimitsAndTotalInternalReflection) {
    EXPECT_NEAR(dielectric_reflectance(1.0f, 1.5f), 0.04, 1e-6);
    EXPECT_NEAR(dielectric_reflectance(-1.0f, 1.5f), 0.04, 1e-6);
    EXPECT_NEAR(dielectric_reflectance(1.0f, 1.33f), (0.33 / 2.33) * (0.33 / 2.33), 1e-6);
    EXPECT_NEAR(dielectric_reflectance(0.0f, 1.5f), 1.0, 1e-6);
    // From inside glass the critical angle is asin(1 / 1.5) = 41.8 degrees.
    EXPECT_EQ(dielectric_reflectance(-std::cos(0.75f), 1.5f), 1.0f);
    EXPECT_LT(dielectric_reflectance(-std::cos(0.70f), 1.5f), 1.0f);
    for (double cos_i : {0.95, 0.6, 0.2}) {
        EXPECT_NEAR(dielectric_reflectance(float(cos_i), 1.5f), fresnel_textbook(cos_i, 1, 1.5),
                    1e-6);
        EXPECT_NEAR(dielectric_reflectance(float(-cos_i), 1.5f), fresnel_textbook(cos_i, 1.5, 1),
                    1e-6);
    }
}

TEST(Fresnel, SchlickAtNormalIncidenceIsF0) {
    EXPECT_FLOAT_EQ(schlick_reflectance(1.0f, 0.04f), 0.04f);
    EXPECT_FLOAT_EQ(schlick_reflectance(0.0f, 0.04f), 1.0f);
    Color c = schlick_reflectance(1.0f, Color(0.9f, 0.5f, 0.1f));
    EXPECT_FLOAT_EQ(c.g, 0.5f);
}

TEST(Fresnel, DiffuseReflectanceMatchesQuadrature) {
    for (double eta : {1.2, 1.33, 1.5, 2.0, 2.5, 1 / 1.33, 1 / 1.5}) {
        double sum = 0;
        const int n = 20000;
        for (int i = 0; i < n; ++i) {
            double mu = (i + 0.5) / n;
            sum += (eta >= 1 ? fresnel_textbook(mu, 1, eta) : fresnel_textbook(mu, 1 / eta, 1)) *
                   2 * mu / n;
        }
        EXPECT_NEAR(diffuse_fresnel_reflectance(float(eta)), sum, 2e-3) << "eta " << eta;
    }
}

// Delta lobes: the laws of reflection and refraction.

TEST(DielectricBsdf, SmoothSamplesObeySnellAndReflectionLaws) {
    DielectricBsdf glass;
    for (double theta : {10.0, 40.0, 70.0, 120.0, 145.0, 170.0}) {
        Vector3f wo = direction(theta, 35);
        const int n = 10000;
        int transmitted = 0;
        for (int i = 0; i < n; ++i) {
            BsdfSample s;
            ASSERT_TRUE(sample_bsdf(glass, wo, (i + 0.5f) / n, {0.5f, 0.5f}, &s));
            EXPECT_TRUE(s.is_specular());
            EXPECT_NEAR(length(s.wi), 1.0f, 1e-5f);
            // Either way, wi lies in the plane of wo and the normal, on the far side of the normal.
            EXPECT_NEAR(s.wi.x * wo.y - s.wi.y * wo.x, 0.0f, 1e-5f);
            EXPECT_LE(s.wi.x * wo.x + s.wi.y * wo.y, 1e-6f);
            if (s.is_transmission()) {
                ++transmitted;
                EXPECT_LT(s.wi.z * wo.z, 0.0f);
                double n_o = wo.z > 0 ? 1.0 : 1.5, n_i = wo.z > 0 ? 1.5 : 1.0;
                double sin_o = std::sqrt(1 - double(wo.z) * wo.z);
                double sin_i = std::sqrt(1 - double(s.wi.z) * s.wi.z);
                EXPECT_NEAR(n_o * sin_o, n_i * sin_i, 1e-5);
                EXPECT_NEAR(s.eta, n_i / n_o, 1e-6);
            } else {
                EXPECT_FLOAT_EQ(s.wi.z, wo.z);
                EXPECT_NEAR(s.wi.x, -wo.x, 1e-7f);
                EXPECT_EQ(s.eta, 1.0f);
            }
        }
        double cos_o = std::fabs(wo.z);
        double expected_t =
            1 - (wo.z > 0 ? fresnel_textbook(cos_o, 1, 1.5) : fresnel_textbook(cos_o, 1.5, 1));
        EXPECT_NEAR(double(transmitted) / n, expected_t, 2.0 / n) << "theta " << theta;
    }
}

TEST(ThinDielectricBsdf, SumsInterReflectionsAndGoesStraightThrough) {
    ThinDielectricBsdf sheet;
    for (double theta : {0.0, 50.0, 85.0, 130.0}) {
        Vector3f wo = direction(theta, 10);
        double r = fresnel_textbook(std::fabs(wo.z), 1, 1.5), t = 1 - r;
        double r_total = r + t * t * r / (1 - r * r);
        BsdfSample s;
        ASSERT_TRUE(sample_bsdf(sheet, wo, 0.999f, {0, 0}, &s, TransportMode::Radiance));
        ASSERT_TRUE(s.is_transmission());
        EXPECT_NEAR(s.wi.x, -wo.x, 1e-7f);
        EXPECT_NEAR(s.wi.z, -wo.z, 1e-7f);
        EXPECT_NEAR(s.pdf, 1 - r_total, 1e-5);
        EXPECT_NEAR(channel_mean(s.f) * std::fabs(s.wi.z), 1 - r_total, 1e-5);
        ASSERT_TRUE(sample_bsdf(sheet, wo, 0.0f, {0, 0}, &s));
        EXPECT_FALSE(s.is_transmission());
        EXPECT_NEAR(s.pdf, r_total, 1e-5);
        EXPECT_NEAR(channel_mean(s.f) * std::fabs(s.wi.z), r_total, 1e-5);
    }
}

TEST(ConductorBsdf, SmoothIsAMirrorWithExactFresnel) {
    ConductorBsdf copper;
    ASSERT_TRUE(conductor_preset("copper", &copper.eta, &copper.k));
    Vector3f wo = direction(0);
    BsdfSample s;
    ASSERT_TRUE(sample_bsdf(copper, wo, 0.3f, {0.2f, 0.7f}, &s));
    EXPECT_TRUE(s.is_specular());
    EXPECT_EQ(s.pdf, 1.0f);
    double n = copper.eta.r, k = copper.k.r;
    EXPECT_NEAR(s.f.r * s.wi.z, ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k), 1e-5);
    EXPECT_EQ(bsdf_pdf(copper, wo, s.wi), 0.0f);
    EXPECT_TRUE(bsdf_f(copper, wo, s.wi).is_black());
}

TEST(Bsdf, NamesFlagsAndPresets) {
    EXPECT_STREQ(bsdf_name(DiffuseBsdf{}), "diffuse");
    EXPECT_STREQ(bsdf_name(ThinDielectricBsdf{}), "thin_dielectric");
    EXPECT_EQ(bsdf_flags(ConductorBsdf{}), kBsdfReflection | kBsdfSpecular);
    DielectricBsdf rough;
    rough.alpha_x = rough.alpha_y = 0.2f;
    EXPECT_EQ(bsdf_flags(rough), kBsdfReflection | kBsdfTransmission | kBsdfGlossy);
    EXPECT_EQ(bsdf_flags(PlasticBsdf{}), kBsdfReflection | kBsdfDiffuse | kBsdfSpecular);
    EXPECT_EQ(bsdf_flags(PrincipledBsdf{}) & kBsdfSpecular, 0u);
    Color eta, k;
    for (const char* name : {"gold", "silver", "copper", "aluminium", "aluminum", "Au"})
        EXPECT_TRUE(conductor_preset(name, &eta, &k)) << name;
    EXPECT_FALSE(conductor_preset("unobtainium", &eta, &k));
    ASSERT_TRUE(conductor_preset("gold", &eta, &k));
    EXPECT_FLOAT_EQ(eta.b, 1.44248f);
    EXPECT_FLOAT_EQ(k.r, 3.98316f);
}

}  // namespace
}  // namespace lucent
