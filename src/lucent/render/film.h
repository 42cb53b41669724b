// SPDX-License-Identifier: MIT
// The image being rendered: linear RGB floats, one per pixel, row 0 at the top; and the exact
// sums it is developed from, which merge in any order.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "lucent/core/color.h"
#include "lucent/core/zeroed_allocator.h"

namespace lucent {

/// A signed 128-bit integer (a GCC and Clang extension), and its unsigned twin.
__extension__ typedef __int128 Fixed128;
__extension__ typedef unsigned __int128 UFixed128;

/// A float's biased exponent (0 for zero and subnormals).
inline int float_exponent(float x) {
    uint32_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    return int((bits >> 23) & 0xff);
}
/// to_fixed keeps every bit of floats with exponents from kFixedExact (2^-41) up to, not
/// including, kFixedSaturated (2^40), where it saturates.
inline constexpr int kFixedExact = 86;
inline constexpr int kFixedSaturated = 127 + 40;

/// Fixed point in units of 2^-64 of a float: exact for magnitudes from 2^-41 up (a float's
/// lowest mantissa bit is then at least 2^-64); smaller ones are truncated towards zero to a
/// multiple of 2^-64, and magnitudes of 2^40 (1.1e12) or more saturate there, so that 2^23 such
/// values still sum without overflow. Each value is converted on its own, so the sums of the
/// converted values are exact and do not depend on their order.
inline Fixed128 to_fixed(float x) {
    uint32_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const int exponent = float_exponent(x);
    if (exponent == 0) return 0;  // zero and subnormals: below 2^-126
    // x = mantissa * 2^(exponent - 150); in units of 2^-64 the mantissa shifts by
    // exponent - kFixedExact.
    const int shift = std::min(exponent, kFixedSaturated) - kFixedExact;
    const uint64_t mantissa = exponent >= kFixedSaturated
                                  ? uint64_t(1) << 23
                                  : uint64_t((bits & 0x7fffff) | 0x800000);
    Fixed128 v = shift >= 0 ? Fixed128(mantissa) << shift
                            : (shift > -64 ? Fixed128(mantissa >> -shift) : 0);
    return (bits >> 31) ? -v : v;
}

/// A filter-weighted sum of radiance samples for one pixel, and the sum of their weights, in
/// exact fixed point (to_fixed). Adding sums is therefore associative: the image does not depend
/// on the order in which samples, tiles, passes, threads, processes or parts are added up.
struct PixelSum {
    Fixed128 sum[3] = {0, 0, 0};
    Fixed128 weight = 0;

    void add(const Color& L, float w) {
        const Color c = L * w;
        sum[0] += to_fixed(c.r);
        sum[1] += to_fixed(c.g);
        sum[2] += to_fixed(c.b);
        weight += to_fixed(w);
    }
    void add(const PixelSum& o) {
        for (int i = 0; i < 3; ++i) sum[i] += o.sum[i];
        weight += o.weight;
    }
    /// A pixel whose weight is no more than this stays black: Mitchell's negative lobes can
    /// cancel a weight.
    static constexpr double kMinWeight = 1e-12;

    /// The pixel's value (black where the weight is within kMinWeight of zero).
    Color value() const {
        double w = double(weight);
        if (!(std::fabs(w) > kMinWeight * 0x1p64)) return Color(0);
        return Color(float(double(sum[0]) / w), float(double(sum[1]) / w),
                     float(double(sum[2]) / w));
    }
    bool operator==(const PixelSum& o) const {
        return sum[0] == o.sum[0] && sum[1] == o.sum[1] && sum[2] == o.sum[2] &&
               weight == o.weight;
    }
};

/// A pixel's samples, developed to the value PixelSum gives for them, bit for bit, without the
/// fixed-point sums while there is one sample whose values to_fixed holds exactly (nearly
/// always): a sum of one then divides as the floats themselves do. For renders that finish a
/// pixel at once (one sample, a filter within the pixel), where the sums cost 4% of a render.
class PixelAccumulator {
public:
    void add(const Color& L, float w) {
        if (m_count++ == 0) {
            m_first = L;
            m_w = w;
            return;
        }
        if (m_count == 2) m_sum.add(m_first, m_w);
        m_sum.add(L, w);
    }
    Color value() const {
        if (m_count != 1) return m_sum.value();
        const Color c = m_first * m_w;  // PixelSum::add's product
        if (exact(c.r) && exact(c.g) && exact(c.b) && exact(m_w)) {
            // to_fixed(x) is x * 2^64 here (0 for a zero exponent), and quotients of values
            // scaled alike by 2^64 round alike.
            double w = flushed(m_w);
            if (!(std::fabs(w) > PixelSum::kMinWeight)) return Color(0);
            return Color(float(flushed(c.r) / w), float(flushed(c.g) / w), float(flushed(c.b) / w));
        }
        PixelSum one;
        one.add(m_first, m_w);
        return one.value();
    }

private:
    // to_fixed keeps every bit of x: zero exponents (0), or 2^-41 <= |x| < 2^40.
    static bool exact(float x) {
        const int e = float_exponent(x);
        return e == 0 || (e >= kFixedExact && e < kFixedSaturated);
    }
    static double flushed(float x) { return float_exponent(x) == 0 ? 0.0 : double(x); }

    int m_count = 0;
    Color m_first;  ///< The first sample and its weight, until a second one goes to m_sum.
    float m_w = 0;
    PixelSum m_sum;
};

class Film;

/// Bytes a render of width x height pixels holds at its peak, for the memory check.
/// Counted from the structures (and measured, before the sums became 64-byte fixed point, at 40
/// to 48 bytes a pixel with 16-byte sums), at most: the sums (PixelSum, 64), each pixel's
/// progress (PixelProgress, 8) and, when adaptive, its spread (PixelSpread, 24), the developed
/// Film (Color, 12), and the tone-mapped copy that operators other than clamp make (12).
inline constexpr uint64_t kFilmBytesPerPixel = 120;

inline uint64_t film_bytes(int width, int height) {
    return kFilmBytesPerPixel * uint64_t(width) * uint64_t(height);
}

/// Per-pixel sums of weighted radiance and weights (pbrt-v4's RGBFilm, Nori's ImageBlock): what
/// renders of parts of an image (tiles, sample batches, threads, processes) produce and merge.
/// The sums are exact, so films merge in any order to the same bits.
class SampleFilm {
public:
    SampleFilm(int width, int height)
        : m_width(width), m_height(height), m_pixels(size_t(width) * height) {}

    int width() const { return m_width; }
    int height() const { return m_height; }
    PixelSum& at(int x, int y) { return m_pixels[size_t(y) * m_width + x]; }
    const PixelSum& at(int x, int y) const { return m_pixels[size_t(y) * m_width + x]; }
    const ZeroedVector<PixelSum>& pixels() const { return m_pixels; }

    /// Adds another film's sums pixel by pixel (the films must have the same size).
    void merge(const SampleFilm& other);
    /// The image: each pixel's weighted mean.
    Film develop() const;

private:
    int m_width, m_height;
    ZeroedVector<PixelSum> m_pixels;
};

class Film {
public:
    Film(int width, int height) : m_width(width), m_height(height), m_pixels(size_t(width) * height) {}

    int width() const { return m_width; }
    int height() const { return m_height; }
    Color& at(int x, int y) { return m_pixels[size_t(y) * m_width + x]; }
    const Color& at(int x, int y) const { return m_pixels[size_t(y) * m_width + x]; }
    const ZeroedVector<Color>& pixels() const { return m_pixels; }

    /// A 64-bit hash (xxHash's XXH3) of the size and the pixel values' bits: equal hashes mean
    /// identical images, and the value does not depend on the thread count.
    uint64_t hash() const;

private:
    int m_width, m_height;
    ZeroedVector<Color> m_pixels;
};

}  // namespace lucent
