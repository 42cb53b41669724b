// SPDX-License-Identifier: MIT
// Tests of the sample streams: determinism, range, stratification, nets, correlation, convergence.
#include "lucent/render/sampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <vector>

namespace lucent {
namespace {

const SamplerKind kAllKinds[] = {SamplerKind::Independent, SamplerKind::Stratified,
                                 SamplerKind::Sobol};

// The values of one pixel sample: the pixel position, then alternately get_1d and get_2d.
std::vector<float> sample_values(Sampler& sampler, int x, int y, int index, int count = 10) {
    sampler.start_pixel_sample(x, y, index);
    std::vector<float> values;
    Point2f p = sampler.get_pixel_2d();
    values.push_back(p.x);
    values.push_back(p.y);
    while (int(values.size()) < count) {
        values.push_back(sampler.get_1d());
        Point2f q = sampler.get_2d();
        values.push_back(q.x);
        values.push_back(q.y);
    }
    return values;
}

// How many entries two value lists share exactly.
int count_equal(const std::vector<float>& a, const std::vector<float>& b) {
    int equal = 0;
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) equal += a[i] == b[i];
    return equal;
}

// How a test draws one 2D value of a sample: the pixel position or a later pair.
enum class Draw { Pixel, SecondPair, AfterOneD };

Point2f draw_2d(Sampler& sampler, int x, int y, int index, Draw draw) {
    sampler.start_pixel_sample(x, y, index);
    Point2f pixel = sampler.get_pixel_2d();
    if (draw == Draw::Pixel) return pixel;
    if (draw == Draw::AfterOneD) sampler.get_1d();
    return sampler.get_2d();
}

// The 1D value of dimension `skip` of a sample (after the pixel pair and `skip` 1D draws).
float draw_1d(Sampler& sampler, int x, int y, int index, int skip) {
    sampler.start_pixel_sample(x, y, index);
    sampler.get_pixel_2d();
    for (int i = 0; i < skip; ++i) sampler.get_1d();
    return sampler.get_1d();
}

// True when each elementary interval of area 1/n (n = 2^m points) holds exactly one point.
bool is_zero_m_two_net(const std::vector<Point2f>& points) {
    int n = int(points.size()), m = 0;
    while ((1 << m) < n) ++m;
    if ((1 << m) != n) return false;
    for (int a = 0; a <= m; ++a) {
        int cells_x = 1 << a, cells_y = 1 << (m - a);
        std::vector<int> counts(n, 0);
        for (const Point2f& p : points) {
            int cx = int(double(p.x) * cells_x), cy = int(double(p.y) * cells_y);
            if (cx < 0 || cx >= cells_x || cy < 0 || cy >= cells_y) return false;
            if (++counts[cy * cells_x + cx] > 1) return false;
        }
    }
    return true;
}

// Pearson correlation coefficient of two equally long series.
double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    double n = double(a.size()), ma = 0, mb = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        ma += a[i];
        mb += b[i];
    }
    ma /= n;
    mb /= n;
    double sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return sab / std::sqrt(saa * sbb);
}

// Upper tail of the chi-square distribution with dof degrees of freedom, by the Wilson-Hilferty
// cube-root normal approximation (accurate to ~1e-3 for the large dof used here).
double chi_square_upper_tail(double chi2, int dof) {
    double k = dof, z = (std::cbrt(chi2 / k) - (1 - 2 / (9 * k))) / std::sqrt(2 / (9 * k));
    return 0.5 * std::erfc(z / std::sqrt(2.0));
}

}  // namespace

TEST(SamplerBits, ReversalMovesBitKToBit31MinusK) {
    // Worked by hand, then every single bit and random words: both ways (GFNI where the build
    // has it) agree with the definition, bit k to bit 31 - k.
    EXPECT_EQ(reverse_bits(0x00000001u), 0x80000000u);
    EXPECT_EQ(reverse_bits(0x0000000fu), 0xf0000000u);
    EXPECT_EQ(reverse_bits(0x12345678u), 0x1e6a2c48u);
    for (int k = 0; k < 32; ++k) {
        EXPECT_EQ(reverse_bits(1u << k), 1u << (31 - k)) << k;
        EXPECT_EQ(reverse_bits_without_gfni(1u << k), 1u << (31 - k)) << k;
    }
    uint32_t v = 0x9e3779b9u;
    for (int i = 0; i < 100000; ++i) {
        v = v * 1664525u + 1013904223u;
        uint32_t expected = 0;
        for (int k = 0; k < 32; ++k) expected |= ((v >> k) & 1u) << (31 - k);
        ASSERT_EQ(reverse_bits(v), expected) << v;
        ASSERT_EQ(reverse_bits_without_gfni(v), expected) << v;
    }
}

TEST(SamplerName, ParsesKnownNamesAndRejectsOthers) {
    for (SamplerKind kind : kAllKinds) {
        SamplerKind parsed = SamplerKind::Independent;
        ASSERT_TRUE(parse_sampler_kind(sampler_name(kind), &parsed));
        EXPECT_EQ(parsed, kind);
    }
    SamplerKind kind = SamplerKind::Stratified;
    EXPECT_FALSE(parse_sampler_kind("halton", &kind));
    EXPECT_FALSE(parse_sampler_kind("", &kind));
    EXPECT_EQ(kind, SamplerKind::Stratified);
    EXPECT_STREQ(sampler_name(SamplerKind::Sobol), "sobol");
}

TEST(SamplerDeterminism, SameInputsGiveSameValuesInAnyOrder) {
    for (SamplerKind kind : kAllKinds) {
        Sampler a(kind, 16, 7), b(kind, 16, 7);
        std::vector<float> first = sample_values(a, 3, 5, 9);
        // Another pixel in between must not change anything: no state is carried.
        sample_values(b, 100, 2, 1);
        Sampler copy = b;
        EXPECT_EQ(sample_values(b, 3, 5, 9), first) << sampler_name(kind);
        EXPECT_EQ(sample_values(copy, 3, 5, 9), first) << sampler_name(kind);
        EXPECT_EQ(a.kind(), kind);
        EXPECT_EQ(a.samples_per_pixel(), 16);
        EXPECT_EQ(a.seed(), 7u);
    }
}

TEST(SamplerDeterminism, DifferentPixelsSeedsAndIndicesGiveDifferentValues) {
    for (SamplerKind kind : kAllKinds) {
        Sampler sampler(kind, 16, 7), other_seed(kind, 16, 8);
        std::vector<float> base = sample_values(sampler, 3, 5, 9, 40);
        EXPECT_LE(count_equal(base, sample_values(sampler, 4, 5, 9, 40)), 1) << sampler_name(kind);
        EXPECT_LE(count_equal(base, sample_values(sampler, 3, 6, 9, 40)), 1) << sampler_name(kind);
        EXPECT_LE(count_equal(base, sample_values(sampler, 3, 5, 10, 40)), 1) << sampler_name(kind);
        EXPECT_LE(count_equal(base, sample_values(other_seed, 3, 5, 9, 40)), 1)
            << sampler_name(kind);
        // Within one sample the dimensions differ from each other.
        std::vector<float> sorted = base;
        std::sort(sorted.begin(), sorted.end());
        EXPECT_EQ(std::unique(sorted.begin(), sorted.end()), sorted.end()) << sampler_name(kind);
    }
}

TEST(SamplerDeterminism, PixelPositionIsTheFirstPairAndAdvancesTheDimension) {
    for (SamplerKind kind : kAllKinds) {
        Sampler sampler(kind, 8, 1);
        sampler.start_pixel_sample(2, 3, 4);
        Point2f first = sampler.get_2d();
        sampler.start_pixel_sample(2, 3, 4);
        Point2f pixel = sampler.get_pixel_2d();
        EXPECT_EQ(pixel.x, first.x);
        EXPECT_EQ(pixel.y, first.y);
        EXPECT_EQ(sampler.dimension(), 2);
        sampler.get_1d();
        EXPECT_EQ(sampler.dimension(), 3);
        sampler.get_2d();
        EXPECT_EQ(sampler.dimension(), 5);
    }
}

TEST(SamplerRange, ValuesLieInTheUnitInterval) {
    for (SamplerKind kind : kAllKinds) {
        for (int spp : {1, 7, 16, 64}) {
            Sampler sampler(kind, spp, 12345);
            for (int index : {0, 1, spp - 1, spp, 1000, 1 << 20, 2147483647}) {
                for (int x : {-5, 0, 17, 100000}) {
                    std::vector<float> values = sample_values(sampler, x, 3, index, 64);
                    for (float v : values) {
                        ASSERT_GE(v, 0.0f) << sampler_name(kind);
                        ASSERT_LT(v, 1.0f) << sampler_name(kind);
                    }
                }
            }
        }
    }
}

TEST(SamplerStratified, EachStratumHoldsOneSampleOfAPixelPerBatch) {
    struct Grid {
        int spp, nx, ny;
    };
    for (Grid grid : {Grid{16, 4, 4}, Grid{12, 3, 4}, Grid{7, 1, 7}, Grid{1, 1, 1}}) {
        Sampler sampler(SamplerKind::Stratified, grid.spp, 99);
        for (int batch : {0, 1, 5}) {
            for (int px : {0, 13, -4}) {
                for (Draw draw : {Draw::Pixel, Draw::SecondPair, Draw::AfterOneD}) {
                    std::vector<int> cells(grid.spp, 0);
                    for (int i = 0; i < grid.spp; ++i) {
                        Point2f p = draw_2d(sampler, px, 7, batch * grid.spp + i, draw);
                        int cx = int(double(p.x) * grid.nx), cy = int(double(p.y) * grid.ny);
                        ++cells[cy * grid.nx + cx];
                    }
                    for (int c : cells) EXPECT_EQ(c, 1) << grid.spp << " batch " << batch;
                }
                for (int skip : {0, 1, 4}) {
                    std::vector<int> strata(grid.spp, 0);
                    for (int i = 0; i < grid.spp; ++i) {
                        float v = draw_1d(sampler, px, 7, batch * grid.spp + i, skip);
                        ++strata[int(double(v) * grid.spp)];
                    }
                    for (int c : strata) EXPECT_EQ(c, 1) << grid.spp << " batch " << batch;
                }
            }
        }
    }
}

TEST(SamplerStratified, BatchesUseFreshRandomness) {
    Sampler sampler(SamplerKind::Stratified, 16, 3);
    for (int i = 0; i < 16; ++i) {
        EXPECT_LE(count_equal(sample_values(sampler, 1, 1, i, 20),
                              sample_values(sampler, 1, 1, 16 + i, 20)),
                  1);
    }
}

TEST(SamplerSobol, PixelSamplesFormZeroMTwoNets) {
    for (int m = 0; m <= 10; ++m) {
        int spp = 1 << m;
        Sampler sampler(SamplerKind::Sobol, spp, 2024);
        for (int px : {0, 1, 77}) {
            for (Draw draw : {Draw::Pixel, Draw::SecondPair, Draw::AfterOneD}) {
                std::vector<Point2f> points;
                for (int i = 0; i < spp; ++i) points.push_back(draw_2d(sampler, px, 5, i, draw));
                EXPECT_TRUE(is_zero_m_two_net(points)) << "spp " << spp << " pixel " << px;
            }
        }
    }
}

TEST(SamplerSobol, PrefixesAndLaterBlocksAreNets) {
    // Progressive rendering: the first 2^j samples of a pixel, and each later aligned block of
    // 2^j (an adaptive batch), are nets on their own.
    Sampler sampler(SamplerKind::Sobol, 256, 5);
    for (int j = 0; j <= 8; ++j) {
        for (int block : {0, 1, 3}) {
            std::vector<Point2f> points;
            for (int i = 0; i < (1 << j); ++i) {
                points.push_back(draw_2d(sampler, 9, 9, block * (1 << j) + i, Draw::SecondPair));
            }
            EXPECT_TRUE(is_zero_m_two_net(points)) << "2^" << j << " block " << block;
        }
    }
}

TEST(SamplerSobol, OneDimensionalValuesAreStratified) {
    for (int spp : {1, 2, 16, 256, 1024}) {
        Sampler sampler(SamplerKind::Sobol, spp, 11);
        for (int px : {0, 31}) {
            for (int skip : {0, 1, 6}) {
                std::vector<int> strata(spp, 0);
                for (int i = 0; i < spp; ++i) {
                    ++strata[int(double(draw_1d(sampler, px, 2, i, skip)) * spp)];
                }
                for (int c : strata) EXPECT_EQ(c, 1) << "spp " << spp;
            }
        }
    }
}

// A dimension's value is a function of (pixel, index, dimension, seed) alone, however it is
// reached: the Sobol sampler makes eight dimensions at a time, and must give each the value it
// would have on its own, after any other pixel or sample, in any order of calls.
TEST(SamplerDeterminism, AValueDoesNotDependOnTheCallsBeforeIt) {
    const int dims = 70;  // past the cached keys (64) and across many blocks of eight
    for (SamplerKind kind : kAllKinds) {
        Sampler alone(kind, 16, 9), sequential(kind, 16, 9), shuffled(kind, 16, 9);
        for (int trial = 0; trial < 40; ++trial) {
            const int x = (trial * 37) % 23, y = (trial * 11) % 7, index = (trial * 5) % 19;
            // One at a time from a fresh start: skip to d, then one 1D and one 2D value.
            std::vector<float> first(dims), pair_x(dims), pair_y(dims);
            for (int d = 0; d < dims; ++d) {
                alone.start_pixel_sample(x, y, index);
                alone.skip(d);
                first[d] = alone.get_1d();
                alone.start_pixel_sample(x, y, index);
                alone.skip(d);
                Point2f p = alone.get_2d();
                pair_x[d] = p.x;
                pair_y[d] = p.y;
            }
            // In order, after another pixel's sample left its values behind.
            sequential.start_pixel_sample(x + 1, y, index);
            for (int d = 0; d < 9; ++d) sequential.get_1d();
            sequential.start_pixel_sample(x, y, index);
            for (int d = 0; d < dims; ++d)
                ASSERT_EQ(sequential.get_1d(), first[d]) << sampler_name(kind) << " dim " << d;
            // Backwards and by pairs, after another sample of the same pixel.
            shuffled.start_pixel_sample(x, y, index + 1);
            shuffled.get_2d();
            for (int d = dims - 1; d >= 0; --d) {
                shuffled.start_pixel_sample(x, y, index);
                shuffled.skip(d);
                Point2f p = shuffled.get_2d();
                ASSERT_EQ(p.x, pair_x[d]) << sampler_name(kind) << " dim " << d;
                ASSERT_EQ(p.y, pair_y[d]) << sampler_name(kind) << " dim " << d;
                if (kind == SamplerKind::Sobol) {
                    // The 2D pair's first value is the 1D value of its dimension.
                    ASSERT_EQ(p.x, first[d]) << "dim " << d;
                }
            }
        }
    }
}

// Every image depends on these values, so a change to them must be deliberate. The hash is of
// the values the sampler gave before its Sobol dimensions were made eight at a time, with the
// same figure from builds with AVX-512 and GFNI, with AVX2 alone and with SSE4.2 alone, which
// take different code (a regression check, not a proof of correctness: the tests above are).
TEST(SamplerDeterminism, ValuesAreTheSameInEveryBuild) {
    uint64_t hash = 1469598103934665603ull;  // FNV-1a over the values' bits
    auto add = [&hash](float v) {
        uint32_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        hash = (hash ^ bits) * 1099511628211ull;
    };
    for (SamplerKind kind : {SamplerKind::Sobol, SamplerKind::Stratified,
                             SamplerKind::Independent}) {
        Sampler sampler(kind, 16, 7);
        for (int y = 0; y < 20; ++y) {
            for (int x = 0; x < 20; ++x) {
                for (int i = 0; i < 16; ++i) {
                    sampler.start_pixel_sample(x, y, i);
                    Point2f p = sampler.get_pixel_2d();
                    add(p.x);
                    add(p.y);
                    for (int d = 0; d < 30; ++d) {
                        add(sampler.get_1d());
                        Point2f q = sampler.get_2d();
                        add(q.x);
                        add(q.y);
                    }
                }
            }
        }
    }
    EXPECT_EQ(hash, 0xe948e0fc462b51f7ull);
}

TEST(SamplerCorrelation, DimensionsAreUncorrelated) {
    // 64 x 64 pixels x 16 samples: the standard error of r is 1/256, so |r| < 0.02 is five of them.
    const int side = 64, spp = 16, dims = 10;
    for (SamplerKind kind : kAllKinds) {
        Sampler sampler(kind, spp, 42);
        std::vector<std::vector<double>> series(dims);
        for (int y = 0; y < side; ++y) {
            for (int x = 0; x < side; ++x) {
                for (int i = 0; i < spp; ++i) {
                    std::vector<float> values = sample_values(sampler, x, y, i, dims);
                    for (int d = 0; d < dims; ++d) series[d].push_back(values[d]);
                }
            }
        }
        for (int a = 0; a < dims; ++a) {
            for (int b = a + 1; b < dims; ++b) {
                EXPECT_LT(std::fabs(correlation(series[a], series[b])), 0.02)
                    << sampler_name(kind) << " dimensions " << a << ", " << b;
            }
        }
    }
}

TEST(SamplerUniformity, MeanIsOneHalfAndHistogramsAreUniform) {
    const int side = 32, spp = 16, bins = 64;
    for (SamplerKind kind : kAllKinds) {
        Sampler sampler(kind, spp, 8);
        std::vector<double> hist_1d(bins, 0.0), hist_2d(bins * bins, 0.0);
        double sum = 0;
        int count = 0, count_2d = 0;
        for (int y = 0; y < side; ++y) {
            for (int x = 0; x < side; ++x) {
                for (int i = 0; i < spp; ++i) {
                    std::vector<float> v = sample_values(sampler, x, y, i, 8);
                    for (float value : v) {
                        sum += value;
                        ++count;
                        hist_1d[int(value * bins)] += 1;
                    }
                    // Pairs (0,1), (3,4), (6,7) are the 2D draws.
                    for (int d : {0, 3, 6}) {
                        hist_2d[int(v[d] * bins) * bins + int(v[d + 1] * bins)] += 1;
                        ++count_2d;
                    }
                }
            }
        }
        // Sample standard deviation sqrt(1/12); allow five standard errors.
        EXPECT_NEAR(sum / count, 0.5, 5 * std::sqrt(1.0 / 12.0 / count)) << sampler_name(kind);
        auto p_value = [](const std::vector<double>& hist, int total) {
            double expected = double(total) / hist.size(), chi2 = 0;
            for (double o : hist) chi2 += (o - expected) * (o - expected) / expected;
            return chi_square_upper_tail(chi2, int(hist.size()) - 1);
        };
        EXPECT_GT(p_value(hist_1d, count), 0.001) << sampler_name(kind);
        EXPECT_GT(p_value(hist_2d, count_2d), 0.001) << sampler_name(kind);
    }
}

TEST(SamplerConvergence, SobolAndStratifiedBeatIndependentOnSmoothIntegrands) {
    // RMSE over 256 pixels of the 256-sample estimate of two smooth integrals on [0,1)^2.
    const int spp = 256, pixels = 256;
    const double sigma = 0.2;
    const double gauss_1d =
        sigma * std::sqrt(2 * 3.14159265358979323846) * std::erf(0.5 / (sigma * std::sqrt(2.0)));
    struct Integrand {
        std::function<double(double, double)> f;
        double exact;
    };
    const Integrand integrands[] = {
        {[](double x, double y) { return x * y; }, 0.25},
        {[&](double x, double y) {
             return std::exp(-((x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5)) /
                             (2 * sigma * sigma));
         },
         gauss_1d * gauss_1d},
    };
    for (const Integrand& integrand : integrands) {
        for (Draw draw : {Draw::Pixel, Draw::AfterOneD}) {
            double rmse[3] = {0, 0, 0};
            for (int k = 0; k < 3; ++k) {
                Sampler sampler(kAllKinds[k], spp, 77);
                double squared_error = 0;
                for (int p = 0; p < pixels; ++p) {
                    double estimate = 0;
                    for (int i = 0; i < spp; ++i) {
                        Point2f u = draw_2d(sampler, p % 16, p / 16, i, draw);
                        estimate += integrand.f(u.x, u.y);
                    }
                    double error = estimate / spp - integrand.exact;
                    squared_error += error * error;
                }
                rmse[k] = std::sqrt(squared_error / pixels);
            }
            // Expected: independent ~ N^-1/2, jittered ~ N^-1, scrambled Sobol ~ N^-3/2.
            EXPECT_LT(rmse[2], 0.1 * rmse[0]) << "sobol " << rmse[2] << " vs " << rmse[0];
            EXPECT_LT(rmse[1], 0.5 * rmse[0]) << "stratified " << rmse[1] << " vs " << rmse[0];
        }
    }
}

}  // namespace lucent
