// SPDX-License-Identifier: MIT
// Film helpers.
#include "lucent/render/film.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "lucent/core/hash.h"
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

static_assert(sizeof(Color) == 3 * sizeof(float), "pixels are hashed as bytes: no padding");

uint64_t Film::hash() const {
    // hash_bytes (XXH3) of fixed blocks of pixels on all cores, then of the blocks' hashes in
    // order: the same value at any thread count. One byte at a time (FNV-1a), it was 7% of a
    // 1024x1024 SPD render.
    constexpr size_t kBlock = size_t(1) << 16;  // pixels, 768 KiB
    const size_t n = m_pixels.size();
    const size_t blocks = (n + kBlock - 1) / kBlock;
    std::vector<uint64_t> block_hash(blocks + 1);
    parallel_for(static_cast<int>(blocks), hardware_threads(), [&](int b, int) {
        const size_t first = size_t(b) * kBlock, count = std::min(kBlock, n - first);
        block_hash[b] = hash_bytes(m_pixels.data() + first, count * sizeof(Color));
    });
    block_hash[blocks] = (uint64_t(uint32_t(m_width)) << 32) | uint32_t(m_height);
    return hash_bytes(block_hash.data(), block_hash.size() * sizeof(uint64_t));
}

}  // namespace lucent
