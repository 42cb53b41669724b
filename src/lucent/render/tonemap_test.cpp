// SPDX-License-Identifier: MIT
// Unit tests of the tone operators against their papers' equations, computed here independently
// in double precision, and the clamp path against the old write path byte for byte.
#include "lucent/render/tonemap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

#include "cli_fixture.h"  // read_file
#include "lucent/core/error.h"
#include "lucent/io/image_io.h"

namespace lucent {
namespace {

// A high dynamic range image: colours over six decades, a black pixel, saturated hues.
Film hdr_image() {
    const Color colors[] = {{0.001f, 0.002f, 0.0015f},
                            {0.05f, 0.04f, 0.03f},
                            {0.2f, 0.5f, 0.1f},
                            {1, 1, 1},
                            {3.5f, 2.0f, 0.5f},
                            {0, 0, 0},
                            {12, 30, 8},
                            {250, 200, 400},
                            {0.7f, 0.1f, 0.9f}};
    Film film(3, 3);
    for (int i = 0; i < 9; ++i) film.at(i % 3, i / 3) = colors[i];
    return film;
}

double lum(const Color& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

double log_average(const Film& film) {
    double sum = 0;
    for (const Color& c : film.pixels()) sum += std::log(1e-6 + lum(c));
    return std::exp(sum / double(film.pixels().size()));
}

// Reinhard et al. 2002, equations 1 to 4, applied to one image.
std::vector<Color> reinhard_reference(const Film& film, double key, double white) {
    const double lw_bar = log_average(film);
    double l_white = white;
    if (white <= 0)
        for (const Color& c : film.pixels()) l_white = std::max(l_white, key / lw_bar * lum(c));
    std::vector<Color> out;
    for (const Color& c : film.pixels()) {
        double lw = lum(c);
        double l = key / lw_bar * lw;
        double ld = l * (1 + l / (l_white * l_white)) / (1 + l);
        double s = lw > 0 ? ld / lw : 0;
        out.push_back(Color(float(c.r * s), float(c.g * s), float(c.b * s)));
    }
    return out;
}

// Within `tolerance`, relative above 1 (burnt-out pixels past the white point reach 100s).
void expect_near_colors(const Film& got, const std::vector<Color>& want, double tolerance) {
    ASSERT_EQ(got.pixels().size(), want.size());
    auto near = [&](float a, float b) { return std::fabs(a - b) <= tolerance * std::max(1.0f, b); };
    for (size_t i = 0; i < want.size(); ++i) {
        const Color& g = got.pixels()[i];
        EXPECT_TRUE(near(g.r, want[i].r) && near(g.g, want[i].g) && near(g.b, want[i].b))
            << "pixel " << i << ": (" << g.r << ", " << g.g << ", " << g.b << ") instead of ("
            << want[i].r << ", " << want[i].g << ", " << want[i].b << ")";
    }
}

ToneMapSettings with_operator(const char* op) {
    ToneMapSettings s;
    s.op = op;
    return s;
}

// Two pixels and a third grey one whose luminance is the image's own log-average: the fixed point
// of c = exp((log(a) + log(b) + log(1e-6 + c)) / 3), found by iteration (a contraction by 1/3).
Film image_with_log_average_pixel() {
    Film film(3, 1);
    film.at(0, 0) = Color(0.02f, 0.03f, 0.01f);
    film.at(1, 0) = Color(40, 25, 60);
    double c = 1;
    for (int i = 0; i < 200; ++i) {
        film.at(2, 0) = Color(float(c));
        c = log_average(film);
    }
    film.at(2, 0) = Color(float(c));
    return film;
}

TEST(Reinhard, MatchesThePaperWithTheLargestLuminanceAsWhite) {
    Film film = hdr_image();
    expect_near_colors(tone_map(film, with_operator("reinhard")), reinhard_reference(film, 0.18, 0),
                       1e-5);
}

TEST(Reinhard, MatchesThePaperWithAKeyAndAWhitePoint) {
    Film film = hdr_image();
    ToneMapSettings s = with_operator("reinhard");
    s.key = 0.36f;
    s.white = 2.5f;
    expect_near_colors(tone_map(film, s), reinhard_reference(film, 0.36, 2.5), 1e-5);
}

TEST(Reinhard, LogAverageLuminanceMapsToTheKey) {
    Film film = image_with_log_average_pixel();
    EXPECT_NEAR(log_average_luminance(film), lum(film.at(2, 0)), 1e-6);
    for (float key : {0.09f, 0.18f, 0.72f}) {
        ToneMapSettings s = with_operator("reinhard");
        s.key = key;
        s.white = 1e30f;  // Ld = L / (1 + L), which inverts to L = Ld / (1 - Ld)
        double ld = lum(tone_map(film, s).at(2, 0));
        EXPECT_NEAR(ld / (1 - ld), key, 1e-5) << "key " << key;
    }
}

TEST(AutoExposure, MapsTheLogAverageToTheKey) {
    Film film = image_with_log_average_pixel();
    EXPECT_NEAR(auto_exposure(film, 0.18f), std::log2(0.18 / log_average(film)), 1e-5);
    ToneMapSettings s;  // clamp
    s.auto_exposure = true;
    s.exposure = 5;  // replaced by the automatic exposure
    EXPECT_NEAR(lum(tone_map(film, s).at(2, 0)), 0.18, 1e-5);
}

TEST(Ward, ScaleFactorMatchesItsFormula) {
    for (double adaptation : {0.01, 1.0, 50.0, 3000.0})
        for (double display_max : {50.0, 100.0, 400.0}) {
            double want = std::pow((1.219 + std::pow(display_max / 2, 0.4)) /
                                       (1.219 + std::pow(adaptation, 0.4)),
                                   2.5) /
                          display_max;
            EXPECT_NEAR(ward_scale_factor(adaptation, display_max), want, 1e-12 * want);
        }
}

TEST(Ward, ScalesEveryColourByTheFactorOfTheLogAverage) {
    Film film = hdr_image();
    ToneMapSettings s = with_operator("ward");
    s.display_max = 80;
    s.exposure = 1;  // before the operator: the adaptation luminance doubles too
    Film exposed(film.width(), film.height());
    for (size_t i = 0; i < film.pixels().size(); ++i)
        exposed.at(int(i) % 3, int(i) / 3) = film.pixels()[i] * 2.0f;
    double lwa = log_average(exposed);
    double m = std::pow((1.219 + std::pow(40.0, 0.4)) / (1.219 + std::pow(lwa, 0.4)), 2.5) / 80;
    std::vector<Color> want;
    for (const Color& c : exposed.pixels())
        want.push_back(Color(float(m * c.r), float(m * c.g), float(m * c.b)));
    Film got = tone_map(film, s);
    for (size_t i = 0; i < want.size(); ++i) {
        EXPECT_NEAR(got.pixels()[i].r, want[i].r, 1e-5 * std::max(1.0f, want[i].r)) << i;
        EXPECT_NEAR(got.pixels()[i].g, want[i].g, 1e-5 * std::max(1.0f, want[i].g)) << i;
        EXPECT_NEAR(got.pixels()[i].b, want[i].b, 1e-5 * std::max(1.0f, want[i].b)) << i;
    }
}

TEST(Aces, FollowsNarkowiczsFit) {
    for (double x : {0.0, 0.01, 0.18, 0.5, 1.0, 4.0}) {
        double want = std::min(1.0, x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14));
        EXPECT_NEAR(aces_filmic(float(x)), want, 1e-6) << x;
    }
    EXPECT_EQ(aces_filmic(1e6f), 1.0f);
    EXPECT_EQ(aces_filmic(-1), 0.0f);
    EXPECT_EQ(aces_filmic(std::numeric_limits<float>::quiet_NaN()), 0.0f);
}

TEST(KhronosNeutral, FollowsTheReference) {
    // Below the compression start only the toe offset applies: 0.04 above x = 0.08, else
    // x - 6.25 x^2.
    Color mid = khronos_neutral(Color(0.5f, 0.3f, 0.1f));
    EXPECT_NEAR(mid.r, 0.46, 1e-6);
    EXPECT_NEAR(mid.b, 0.06, 1e-6);
    Color toe = khronos_neutral(Color(0.5f, 0.3f, 0.04f));
    double offset = 0.04 - 6.25 * 0.04 * 0.04;
    EXPECT_NEAR(toe.r, 0.5 - offset, 1e-6);
    // Above it: the peak compressed to 1 - d^2 / (peak + d - start), then desaturated.
    double start = 0.76, d = 0.24, peak = 2.0 - 0.04;
    double new_peak = 1 - d * d / (peak + d - start);
    double g = 1 - 1 / (0.15 * (peak - new_peak) + 1);
    Color bright = khronos_neutral(Color(2.0f, 1.0f, 0.5f));
    EXPECT_NEAR(bright.r, new_peak, 1e-6);
    EXPECT_NEAR(bright.g, (0.96 * new_peak / peak) * (1 - g) + new_peak * g, 1e-6);
    EXPECT_NEAR(bright.b, (0.46 * new_peak / peak) * (1 - g) + new_peak * g, 1e-6);
}

TEST(ToneMap, EveryOperatorIsMonotonicInLuminance) {
    const Color bases[] = {{1, 1, 1}, {1, 0.5f, 0.25f}, {0.1f, 0.8f, 0.3f}, {0.2f, 0.1f, 1}};
    const int steps = 200;
    Film film(steps, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < steps; ++x)
            film.at(x, y) = bases[y] * float(std::pow(10.0, -3 + 6.0 * x / (steps - 1)));
    for (const char* op : kToneOperatorNames) {
        // Dodging and burning is local: across an image, a brighter pixel in a brighter surround
        // can come out darker. It is tested on uniform images below.
        if (std::string(op) == "reinhard-local") continue;
        Film out = tone_map(film, with_operator(op));
        for (int y = 0; y < 4; ++y)
            for (int x = 1; x < steps; ++x)
                EXPECT_GE(lum(out.at(x, y)), lum(out.at(x - 1, y)) - 1e-7)
                    << op << " row " << y << " step " << x;
        // Brighter input somewhere along each row gives brighter output: not all flat.
        for (int y = 0; y < 4; ++y) EXPECT_GT(lum(out.at(steps - 1, y)), lum(out.at(0, y))) << op;
    }
}

// Equations 5 to 9 of Reinhard et al. 2002, by brute force: direct 2D convolutions with the
// normalised profile exp(-(x^2 + y^2) / (alpha s)^2), radius ceil(3 alpha s), edges repeated.
std::vector<Color> reinhard_local_reference(const Film& film, double key, double phi,
                                            double epsilon) {
    const int w = film.width(), h = film.height();
    const double lw_bar = log_average(film);
    auto l = [&](int x, int y) {
        return key / lw_bar * lum(film.at(std::clamp(x, 0, w - 1), std::clamp(y, 0, h - 1)));
    };
    auto v1 = [&](int x, int y, double width) {
        int r = std::max(1, int(std::ceil(3 * width)));
        double sum = 0, weights = 0;
        for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx) {
                double g = std::exp(-(dx * dx + dy * dy) / (width * width));
                sum += g * l(x + dx, y + dy);
                weights += g;
            }
        return sum / weights;
    };
    const double alpha1 = 0.35355339059327373, alpha2 = 1.6 * alpha1;
    std::vector<Color> out;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double chosen = v1(x, y, alpha1);
            for (int k = 0; k < 8; ++k) {
                double s = std::pow(1.6, k);
                double center = v1(x, y, alpha1 * s), surround = v1(x, y, alpha2 * s);
                double v = (center - surround) / (std::pow(2, phi) * key / (s * s) + center);
                if (std::fabs(v) >= epsilon) break;
                chosen = center;
            }
            const Color& c = film.at(x, y);
            double scale = lum(c) > 0 ? l(x, y) / (1 + chosen) / lum(c) : 0;
            out.push_back(Color(float(c.r * scale), float(c.g * scale), float(c.b * scale)));
        }
    return out;
}

// A bright window in a dim wall, with texture: the scale choice differs between pixels.
Film window_image() {
    Film film(24, 20);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 24; ++x) {
            bool window = x >= 8 && x < 15 && y >= 5 && y < 12;
            float texture = 1 + 0.5f * std::sin(0.9f * x) * std::cos(1.3f * y);
            film.at(x, y) = (window ? Color(40, 36, 30) : Color(0.05f, 0.04f, 0.06f)) * texture;
        }
    return film;
}

TEST(ReinhardLocal, MatchesThePaperByBruteForce) {
    Film film = window_image();
    expect_near_colors(tone_map(film, with_operator("reinhard-local")),
                       reinhard_local_reference(film, 0.18, 8, 0.05), 1e-5);
    ToneMapSettings s = with_operator("reinhard-local");
    s.key = 0.3f;
    s.phi = 4;
    s.epsilon = 0.2f;
    expect_near_colors(tone_map(film, s), reinhard_local_reference(film, 0.3, 4, 0.2), 1e-5);
}

TEST(ReinhardLocal, KeepsTheContrastInsideABrightRegion) {
    // The window's luminance is far above the key: the global curve flattens its texture towards
    // white, the local operator divides by the local average and keeps it.
    Film film = window_image();
    ToneMapSettings global = with_operator("reinhard");
    global.white = 1e30f;
    Film local = tone_map(film, with_operator("reinhard-local"));
    Film flat = tone_map(film, global);
    auto contrast = [](const Film& f) {
        double lo = 1e30, hi = 0;
        for (int y = 6; y < 11; ++y)
            for (int x = 9; x < 14; ++x) {
                lo = std::min(lo, lum(f.at(x, y)));
                hi = std::max(hi, lum(f.at(x, y)));
            }
        return hi / lo;
    };
    // Brightest over darkest, less 1: about 0.12 against 0.015 (the input's texture gives 1.7).
    EXPECT_GT(contrast(local) - 1, 4 * (contrast(flat) - 1));
}

TEST(ReinhardLocal, UniformImagesFollowTheGlobalCurveAndAreMonotonic) {
    // Without contrast every scale passes and V1 = L: Ld = L / (1 + L), whatever the brightness.
    double previous = -1;
    for (double v : {1e-3, 0.01, 0.1, 1.0, 10.0, 1e3}) {
        Film film(9, 7);
        for (int y = 0; y < 7; ++y)
            for (int x = 0; x < 9; ++x) film.at(x, y) = Color(float(v));
        for (float key : {0.18f, 0.5f}) {
            ToneMapSettings s = with_operator("reinhard-local");
            s.key = key;
            double l = key * v / (v + 1e-6);
            double ld = lum(tone_map(film, s).at(4, 3));
            EXPECT_NEAR(ld, l / (1 + l), 1e-5) << v;
        }
        double ld = lum(tone_map(film, with_operator("reinhard-local")).at(4, 3));
        EXPECT_GE(ld, previous);
        previous = ld;
    }
}

TEST(ToneMap, ReinhardAndWardKeepRgbRatios) {
    Film film = hdr_image();
    for (const char* op : {"reinhard", "reinhard-local", "ward"}) {
        Film out = tone_map(film, with_operator(op));
        for (size_t i = 0; i < film.pixels().size(); ++i) {
            const Color& in = film.pixels()[i];
            const Color& o = out.pixels()[i];
            if (in.g == 0) continue;
            EXPECT_NEAR(o.r / o.g, in.r / in.g, 1e-5 * in.r / in.g) << op << " pixel " << i;
            EXPECT_NEAR(o.b / o.g, in.b / in.g, 1e-5 * in.b / in.g) << op << " pixel " << i;
        }
    }
}

TEST(ToneMap, ClampWritesTheSameBytesAsTheOldWritePath) {
    // Every 8-bit code and its neighbourhood, values past 1, negative, NaN and infinity.
    Film film(512, 9);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 512; ++x) {
            float v = (x + 512 * y) / 3600.0f;
            film.at(x, y) = Color(v, v * 0.37f, 1.3f - v);
        }
    film.at(0, 8) = Color(-1, std::numeric_limits<float>::quiet_NaN(), INFINITY);
    const auto dir = std::filesystem::temp_directory_path() /
                     ("lucent-tonemap-clamp-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    // The render's write path (write_developed_image) relies on this to skip the copy.
    for (float exposure : {0.0f, 0.7f, -1.5f})
        for (const char* ext : {".png", ".ppm"})
            for (int bits : {8, 16}) {
                ImageEncoding encoding;
                encoding.bit_depth = bits;
                std::string old_path = (dir / (std::string("old") + ext)).string();
                std::string new_path = (dir / (std::string("new") + ext)).string();
                write_image(film, old_path, exposure, encoding);
                ToneMapSettings s;
                s.exposure = exposure;
                write_image(tone_map(film, s), new_path, 0, encoding);
                EXPECT_TRUE(testing::read_file(old_path) == testing::read_file(new_path))
                    << ext << " exposure " << exposure << ", " << bits << " bits";
            }
    std::filesystem::remove_all(dir);
}

TEST(ToneMap, UnknownOperatorThrowsNamingTheKnownOnes) {
    try {
        tone_map(hdr_image(), with_operator("filmic"));
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("khronos-neutral"), std::string::npos) << e.what();
    }
    ToneOperator op;
    EXPECT_FALSE(parse_tone_operator("Reinhard", &op));
    ASSERT_TRUE(parse_tone_operator("khronos-neutral", &op));
    EXPECT_EQ(op, ToneOperator::KhronosNeutral);
}

}  // namespace
}  // namespace lucent
