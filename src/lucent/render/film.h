// SPDX-License-Identifier: MIT
// The image being rendered: linear RGB floats, one per pixel, row 0 at the top; and the sums it
// is developed from, which merge in a fixed order.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "lucent/core/color.h"

namespace lucent {

/// A filter-weighted sum of radiance samples for one pixel, and the sum of their weights.
struct PixelSum {
    Color sum;
    float weight = 0;

    void add(const Color& L, float w) {
        sum += L * w;
        weight += w;
    }
    void add(const PixelSum& o) {
        sum += o.sum;
        weight += o.weight;
    }
    /// The pixel's value. Mitchell's negative lobes can cancel a weight: such a pixel stays black.
    Color value() const { return std::fabs(weight) > 1e-12f ? sum / weight : Color(0); }
};

class Film;

/// Bytes a render of width x height pixels holds at its peak, for the memory check.
/// Measured: the peak RSS of a 4096 x 4096 render less that of an 8 x 8 one is 40 bytes a pixel
/// to PNG and 48 to EXR. It is the sums (PixelSum, 16), twice while a wide filter starts them
/// afresh, the developed Film (Color, 12), run_render's Film (12), and the tone-mapped or
/// half-float copy written out.
inline constexpr uint64_t kFilmBytesPerPixel = 48;

inline uint64_t film_bytes(int width, int height) {
    return kFilmBytesPerPixel * uint64_t(width) * uint64_t(height);
}

/// Per-pixel sums of weighted radiance and weights (pbrt-v4's RGBFilm, Nori's ImageBlock): what
/// renders of parts of an image (tiles, sample batches, threads, processes) produce and merge.
/// Sums added in the same order give the same bits, so merging in a fixed order makes the image
/// independent of who computed which part.
class SampleFilm {
public:
    SampleFilm(int width, int height)
        : m_width(width), m_height(height), m_pixels(size_t(width) * height) {}

    int width() const { return m_width; }
    int height() const { return m_height; }
    PixelSum& at(int x, int y) { return m_pixels[size_t(y) * m_width + x]; }
    const PixelSum& at(int x, int y) const { return m_pixels[size_t(y) * m_width + x]; }
    const std::vector<PixelSum>& pixels() const { return m_pixels; }

    /// Adds another film's sums pixel by pixel (the films must have the same size).
    void merge(const SampleFilm& other);
    /// The image: each pixel's weighted mean.
    Film develop() const;

private:
    int m_width, m_height;
    std::vector<PixelSum> m_pixels;
};

class Film {
public:
    Film(int width, int height) : m_width(width), m_height(height), m_pixels(size_t(width) * height) {}

    int width() const { return m_width; }
    int height() const { return m_height; }
    Color& at(int x, int y) { return m_pixels[size_t(y) * m_width + x]; }
    const Color& at(int x, int y) const { return m_pixels[size_t(y) * m_width + x]; }
    const std::vector<Color>& pixels() const { return m_pixels; }

    /// FNV-1a hash of the pixel values' bits: equal hashes mean identical images.
    uint64_t hash() const;

private:
    int m_width, m_height;
    std::vector<Color> m_pixels;
};

}  // namespace lucent
