// SPDX-License-Identifier: MIT
// Film helpers.
#include "lucent/render/film.h"

#include <algorithm>
#include <cstring>

#include "lucent/core/parallel.h"

namespace lucent {

void SampleFilm::merge(const SampleFilm& other) {
    for (size_t i = 0; i < m_pixels.size(); ++i) m_pixels[i].add(other.m_pixels[i]);
}

Film SampleFilm::develop() const {
    // Rows on all cores: each pixel's value depends on its own sums only, and the image's first
    // touch of its memory is spread over the threads too.
    Film film(m_width, m_height);
    constexpr int kRows = 16;
    parallel_for((m_height + kRows - 1) / kRows, hardware_threads(), [&](int band, int) {
        for (int y = band * kRows; y < std::min(m_height, (band + 1) * kRows); ++y)
            for (int x = 0; x < m_width; ++x) film.at(x, y) = at(x, y).value();
    });
    return film;
}

uint64_t Film::hash() const {
    uint64_t h = 1469598103934665603ull;
    for (const Color& c : m_pixels) {
        const float v[3] = {c.r, c.g, c.b};
        unsigned char bytes[sizeof v];
        std::memcpy(bytes, v, sizeof v);
        for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
    }
    return h;
}

}  // namespace lucent
