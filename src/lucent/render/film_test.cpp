// SPDX-License-Identifier: MIT
// Film::hash: equal for equal images, different for any changed bit, pixel or size; and
// PixelAccumulator, which must develop to PixelSum's value bit for bit.
#include "lucent/render/film.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <set>

namespace lucent {
namespace {

// A film of w x h pixels with values that differ from pixel to pixel.
Film pattern(int w, int h) {
    Film film(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            film.at(x, y) = Color(0.001f * float(x), 0.002f * float(y), float(x ^ y) / 7.0f);
    return film;
}

// The pixel with one bit of one channel flipped.
void flip_bit(Film& film, int x, int y, int channel, int bit) {
    Color& c = film.at(x, y);
    float* v = channel == 0 ? &c.r : channel == 1 ? &c.g : &c.b;
    uint32_t bits;
    std::memcpy(&bits, v, sizeof bits);
    bits ^= 1u << bit;
    std::memcpy(v, &bits, sizeof bits);
}

TEST(FilmHash, EqualImagesHashEqual) {
    EXPECT_EQ(pattern(300, 250).hash(), pattern(300, 250).hash());
    EXPECT_EQ(Film(4, 4).hash(), Film(4, 4).hash());
}

TEST(FilmHash, AnyFlippedBitChangesTheHash) {
    // 600 x 300 pixels span three of the hash's blocks of 65,536 pixels, the last one partial:
    // pixels in each block and at their edges, every channel, low and high bits.
    const int w = 600, h = 300;
    const uint64_t base = pattern(w, h).hash();
    std::set<uint64_t> seen{base};
    const int pixels[][2] = {{0, 0}, {w - 1, 0}, {65535 % w, 65535 / w}, {65536 % w, 65536 / w},
                             {131072 % w, 131072 / w}, {w / 2, h / 2}, {w - 1, h - 1}};
    for (const auto& p : pixels)
        for (int channel = 0; channel < 3; ++channel)
            for (int bit : {0, 13, 31}) {
                Film film = pattern(w, h);
                flip_bit(film, p[0], p[1], channel, bit);
                EXPECT_TRUE(seen.insert(film.hash()).second)
                    << "pixel (" << p[0] << ", " << p[1] << ") channel " << channel << " bit "
                    << bit;
            }
}

TEST(FilmHash, SwappedPixelsAndSizesDiffer) {
    Film a = pattern(64, 64), b = pattern(64, 64);
    std::swap(b.at(3, 5), b.at(40, 20));
    EXPECT_NE(a.hash(), b.hash());
    // The same bytes (all zero) in films of other shapes.
    EXPECT_NE(Film(8, 2).hash(), Film(2, 8).hash());
    EXPECT_NE(Film(4, 4).hash(), Film(2, 8).hash());
    // Zero and negative zero: the bits are hashed, not the values.
    Film zero(1, 1), negative_zero(1, 1);
    negative_zero.at(0, 0) = Color(-0.0f, 0, 0);
    EXPECT_NE(zero.hash(), negative_zero.hash());
}

uint32_t bits_of(float x) {
    uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

TEST(PixelAccumulator, DevelopsToThePixelSumsValueBitForBit) {
    // Values of every magnitude to_fixed meets: ordinary, tiny (truncated), subnormal, zero and
    // negative zero, huge (saturated), infinite and NaN; weights positive, negative (Mitchell's
    // lobes), tiny and zero.
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0, 1), e(-140, 140);
    const float special[] = {0.0f, -0.0f, 1e-40f, 3e-13f, 1e-12f, 1.5f, 1e12f, 2e12f, 1e30f,
                             std::numeric_limits<float>::infinity(),
                             std::numeric_limits<float>::quiet_NaN()};
    auto value = [&](int i) {
        if (i % 5 == 0) return special[rng() % std::size(special)] * (rng() & 1 ? 1.0f : -1.0f);
        return (rng() & 1 ? 1.0f : -1.0f) * u(rng) * std::exp2(e(rng));
    };
    int fast = 0;
    for (int n = 0; n < 200000; ++n) {
        const int samples = 1 + n % 3;
        PixelAccumulator acc;
        PixelSum sum;
        for (int k = 0; k < samples; ++k) {
            Color L(value(n + k), value(n + k + 1), value(n + k + 2));
            float w = n % 4 == 0 ? value(n) : (n % 4 == 1 ? -0.1f : 1.0f) * u(rng);
            if (n % 11 == 0) L = Color(u(rng), u(rng), u(rng)), w = 1;  // the common case
            acc.add(L, w);
            sum.add(L, w);
        }
        const Color a = acc.value(), b = sum.value();
        ASSERT_EQ(bits_of(a.r), bits_of(b.r)) << n << ": " << a.r << " " << b.r;
        ASSERT_EQ(bits_of(a.g), bits_of(b.g)) << n;
        ASSERT_EQ(bits_of(a.b), bits_of(b.b)) << n;
        fast += samples == 1 && std::isfinite(a.r) && a.r != 0;
    }
    EXPECT_GT(fast, 20000);
    EXPECT_EQ(bits_of(PixelAccumulator().value().r), bits_of(PixelSum().value().r));
}

}  // namespace
}  // namespace lucent
