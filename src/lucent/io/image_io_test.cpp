// SPDX-License-Identifier: MIT
// Image output: the sRGB curve, round trips through each format, and atomic writes.
#include "lucent/io/image_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include <zlib.h>

#include "lucent/core/error.h"

namespace lucent {
namespace {
namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
    fs::path dir = fs::temp_directory_path() / ("lucent-image-test-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

Film gradient(int w, int h) {
    Film film(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) film.at(x, y) = Color(x / float(w), y / float(h), 0.25f);
    return film;
}

TEST(ImageIo, SrgbCurveMatchesTheStandard) {
    EXPECT_FLOAT_EQ(linear_to_srgb(0), 0);
    EXPECT_FLOAT_EQ(linear_to_srgb(1), 1);
    EXPECT_FLOAT_EQ(linear_to_srgb(2), 1);    // clamped
    EXPECT_FLOAT_EQ(linear_to_srgb(-1), 0);   // clamped
    EXPECT_NEAR(linear_to_srgb(0.0031308f), 0.04045f, 1e-5);  // the knee of IEC 61966-2-1
    EXPECT_NEAR(linear_to_srgb(0.18f), 0.4614f, 1e-3);         // middle grey
    EXPECT_NEAR(linear_to_srgb(0.5f), 0.7354f, 1e-3);
    for (float v = 0; v <= 1; v += 0.01f) EXPECT_NEAR(srgb_to_linear(linear_to_srgb(v)), v, 1e-5);
}

TEST(ImageIo, EightBitCodesAreTheRoundedSrgbCurve) {
    // Every code written must equal round(255 * srgb(v)) computed directly, including values
    // right at and beside the rounding thresholds.
    fs::path dir = fresh_dir("codes");
    const int n = 4096;
    Film film(n, 3);
    for (int x = 0; x < n; ++x) {
        float v = float(x) / (n - 1);
        film.at(x, 0) = Color(v, std::nextafter(v, 0.0f), std::nextafter(v, 1.0f));
        float code_edge = srgb_to_linear((x % 256 + 0.5f) / 255);  // near a threshold
        film.at(x, 1) = Color(code_edge, std::nextafter(code_edge, 0.0f), std::nextafter(code_edge, 2.0f));
        film.at(x, 2) = Color(-v, v * 3, v * v * v);
    }
    std::string path = (dir / "codes.ppm").string();
    write_image(film, path);
    std::ifstream in(path, std::ios::binary);
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    size_t header = data.size() - size_t(n) * 3 * 3;
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < n; ++x) {
            const Color& c = film.at(x, y);
            const float v[3] = {c.r, c.g, c.b};
            for (int k = 0; k < 3; ++k) {
                auto expected = static_cast<unsigned char>(std::lround(linear_to_srgb(v[k]) * 255));
                auto got = static_cast<unsigned char>(data[header + (size_t(y) * n + x) * 3 + k]);
                ASSERT_EQ(got, expected) << "value " << v[k];
            }
        }
}

TEST(ImageIo, PfmRoundTripIsExact) {
    fs::path dir = fresh_dir("pfm");
    Film film = gradient(7, 5);
    film.at(3, 2) = Color(12.5f, -1, 1e-6f);  // values outside [0, 1] survive in PFM
    write_image(film, (dir / "a.pfm").string());
    Film back = read_image((dir / "a.pfm").string());
    ASSERT_EQ(back.width(), 7);
    ASSERT_EQ(back.height(), 5);
    EXPECT_EQ(back.hash(), film.hash());
}

TEST(ImageIo, PngAndPpmRoundTripWithinQuantisation) {
    fs::path dir = fresh_dir("png");
    Film film = gradient(16, 9);
    for (const char* name : {"a.png", "a.ppm"}) {
        std::string path = (dir / name).string();
        write_image(film, path);
        Film back = read_image(path);
        ASSERT_EQ(back.width(), 16);
        ASSERT_EQ(back.height(), 9);
        for (int y = 0; y < 9; ++y)
            for (int x = 0; x < 16; ++x) {
                // Half a step of 8-bit sRGB, converted back to linear, is below 0.005.
                EXPECT_NEAR(back.at(x, y).r, film.at(x, y).r, 0.005f) << name;
                EXPECT_NEAR(back.at(x, y).g, film.at(x, y).g, 0.005f) << name;
            }
    }
}

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The samples of a PNG that Lucent wrote, decoded here with zlib's inflate (which checks the
// stream's Adler-32) after checking every chunk's CRC; Lucent writes filters none and up only.
std::string png_samples(const std::string& path, size_t row) {
    std::string d = read_bytes(path), idat;
    auto be32 = [&](size_t at) {
        return uint32_t(uint8_t(d[at])) << 24 | uint32_t(uint8_t(d[at + 1])) << 16 |
               uint32_t(uint8_t(d[at + 2])) << 8 | uint32_t(uint8_t(d[at + 3]));
    };
    for (size_t at = 8; at + 12 <= d.size();) {
        uint32_t n = be32(at);
        std::string type = d.substr(at + 4, 4);
        EXPECT_EQ(be32(at + 8 + n),
                  uint32_t(crc32(0, reinterpret_cast<const Bytef*>(d.data() + at + 4), n + 4)))
            << type;
        if (type == "IDAT") idat += d.substr(at + 8, n);
        at += 12 + n;
    }
    std::string raw(d.size() * 64 + (row + 1) * 4096, '\0');
    uLongf size = raw.size();
    EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(raw.data()), &size,
                         reinterpret_cast<const Bytef*>(idat.data()), idat.size()), Z_OK);
    raw.resize(size);
    std::string out;
    for (size_t y = 0; y * (row + 1) < raw.size(); ++y) {
        std::string cur = raw.substr(y * (row + 1) + 1, row);
        int filter = raw[y * (row + 1)];
        EXPECT_TRUE(filter == 0 || filter == 2);
        if (filter == 2)
            for (size_t i = 0; i < row; ++i)
                cur[i] = char(uint8_t(cur[i]) + uint8_t(out[out.size() - row + i]));
        out += cur;
    }
    return out;
}

// The PNG encoder deflates strips of about 256 KiB on several threads and joins them into one
// zlib stream, each strip primed with the 32 KiB before it (rows it encodes again). An image of
// several strips, with rows unlike their neighbours, must decode to exactly the codes the PPM
// writer stores: through zlib here, and at 8 bits through stb_image. 700 x 500: 2101 bytes a
// row at 8 bits, 124 rows a strip, 5 strips, 16 rows of dictionary; 12000 x 10: rows of 36,001
// and 72,001 bytes, longer than the dictionary, 7 and 3 rows a strip.
class PngStrips : public testing::TestWithParam<std::pair<int, int>> {};

TEST_P(PngStrips, DecodeToThePpmCodes) {
    const int w = GetParam().first, h = GetParam().second;
    fs::path dir = fresh_dir("png-strips-" + std::to_string(w));  // ctest runs both at once
    Film film(w, h);
    uint32_t state = 12345;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            state = state * 1664525u + 1013904223u;
            float noise = float(state >> 8) / float(1 << 24);
            film.at(x, y) = Color(x / float(w), noise, (y % 7) / 6.0f);
        }
    for (int bits : {8, 16}) {
        ImageEncoding encoding;
        encoding.bit_depth = bits;
        std::string png = (dir / "a.png").string(), ppm = (dir / "a.ppm").string();
        write_image(film, png, 0, encoding);
        write_image(film, ppm, 0, encoding);
        const size_t bytes = size_t(w) * h * 3 * (bits / 8);
        std::string codes = read_bytes(ppm);
        codes = codes.substr(codes.size() - bytes);
        ASSERT_EQ(png_samples(png, size_t(w) * 3 * (bits / 8)), codes) << bits << " bits";
        if (bits != 8) continue;
        Film back = read_image(png);
        ASSERT_EQ(back.width(), w);
        ASSERT_EQ(back.height(), h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const unsigned char* c =
                    reinterpret_cast<const unsigned char*>(codes.data()) + (size_t(y) * w + x) * 3;
                ASSERT_EQ(back.at(x, y).r, srgb_to_linear(c[0] / 255.0f));
                ASSERT_EQ(back.at(x, y).g, srgb_to_linear(c[1] / 255.0f));
                ASSERT_EQ(back.at(x, y).b, srgb_to_linear(c[2] / 255.0f));
            }
    }
}

INSTANTIATE_TEST_SUITE_P(ImageIo, PngStrips,
                         testing::Values(std::pair<int, int>{700, 500},
                                         std::pair<int, int>{12000, 10}));

TEST(ImageIo, ExposureScalesByPowersOfTwo) {
    fs::path dir = fresh_dir("exposure");
    Film film(1, 1);
    film.at(0, 0) = Color(0.25f);
    write_image(film, (dir / "e.pfm").string(), 2);
    EXPECT_FLOAT_EQ(read_image((dir / "e.pfm").string()).at(0, 0).r, 1.0f);
}

TEST(ImageIo, WritesLeaveNoTemporaryFiles) {
    fs::path dir = fresh_dir("atomic");
    write_image(gradient(4, 4), (dir / "out.png").string());
    write_image(gradient(4, 4), (dir / "out.png").string());  // overwrite in place
    int files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        ++files;
        EXPECT_EQ(entry.path().filename(), "out.png");
    }
    EXPECT_EQ(files, 1);
}

TEST(ImageIo, RejectsUnknownExtensionsAndMissingFolders) {
    EXPECT_THROW(image_format_for("x.jpg2"), Error);
    EXPECT_THROW(check_writable("/nonexistent-folder-lucent/x.png"), Error);
    fs::path dir = fresh_dir("missing");
    EXPECT_THROW(write_image(gradient(2, 2), (dir / "no" / "x.png").string()), Error);
    EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace lucent
