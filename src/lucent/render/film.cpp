// SPDX-License-Identifier: MIT
// Film helpers.
#include "lucent/render/film.h"

#include <cstring>

namespace lucent {

void SampleFilm::merge(const SampleFilm& other) {
    for (size_t i = 0; i < m_pixels.size(); ++i) m_pixels[i].add(other.m_pixels[i]);
}

Film SampleFilm::develop() const {
    Film film(m_width, m_height);
    for (int y = 0; y < m_height; ++y)
        for (int x = 0; x < m_width; ++x) film.at(x, y) = at(x, y).value();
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
