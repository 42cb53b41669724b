// SPDX-License-Identifier: MIT
// Per-pixel sample streams: independent, stratified (jittered) and Owen-scrambled Sobol.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>

#include "lucent/core/vector.h"

namespace lucent {

/// The sample generators a render can use.
enum class SamplerKind { Independent, Stratified, Sobol };

/// "independent", "stratified", "sobol" -> kind; false for an unknown name.
bool parse_sampler_kind(const std::string& name, SamplerKind* kind);
/// The name parse_sampler_kind accepts for kind.
const char* sampler_name(SamplerKind kind);

/// The bits of v in reverse order with a byte swap and shifts and masks; also at compile time
/// (the Sobol sampler's tables).
constexpr uint32_t reverse_bits_without_gfni(uint32_t v) {
    v = __builtin_bswap32(v);
    v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
    v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
    return ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
}

/// The same value as the Sobol sampler computes it: with GFNI where the build has it.
uint32_t reverse_bits(uint32_t v);

/// The random numbers of one pixel sample. Every value derives only from (pixel, sample index,
/// dimension, seed), so images do not depend on thread count or tile order. Cheap to copy, no
/// allocation, no virtual calls: one per thread, restarted for each sample.
///
/// get_1d consumes one dimension and get_2d two. Independent hashes every value. Stratified gives
/// each batch of spp consecutive indices one jittered sample per stratum, in every dimension (spp
/// strata in 1D, the most nearly square nx x ny = spp grid in 2D), matched to indices by a hashed
/// permutation per (pixel, batch, dimension). Sobol is Burley's shuffled, Owen-scrambled Sobol
/// (JCGT 2020), in 2D pairs; any prefix of 2^k indices of a pixel is a (0,k,2)-net in each pair.
class Sampler {
public:
    /// A sampler for renders of samples_per_pixel samples (at least 1) per pixel per batch.
    Sampler(SamplerKind kind, int samples_per_pixel, uint32_t seed);

    /// Starts sample index (>= 0) of pixel (x, y); the dimension counter restarts at 0.
    void start_pixel_sample(int x, int y, int index);
    /// One value in [0, 1), never 1.
    float get_1d();
    /// Two values in [0, 1), one 2D dimension pair.
    Point2f get_2d();
    /// The sample's position in its pixel: dimensions 0 and 1; call it first.
    Point2f get_pixel_2d();
    /// Passes over dimensions a feature does not need (no lens, no shutter) without computing
    /// them, so that the later dimensions stay where they are.
    /// Inline: a pixel's sample skips up to three groups (lens, shutter), and out of line the
    /// calls were 2.5% of a render whose eye rays all miss.
    void skip(int dimensions) { m_dimension += uint32_t(std::max(dimensions, 0)); }

    /// The generator in use.
    SamplerKind kind() const { return m_kind; }
    /// Samples per pixel (the size of a stratified batch).
    int samples_per_pixel() const { return m_samples_per_pixel; }
    /// The seed every value is hashed with.
    uint32_t seed() const { return m_seed; }
    /// The next dimension get_1d or get_2d will use.
    int dimension() const { return int(m_dimension); }

private:
    // The value(s) of the current sample in `dimension` (and dimension + 1); no state change.
    float value_1d(uint32_t dimension) const;
    Point2f value_2d(uint32_t dimension) const;

    SamplerKind m_kind;
    int m_samples_per_pixel;
    uint32_t m_seed;
    uint32_t m_grid_x = 1, m_grid_y = 1;  // stratified 2D grid, m_grid_x * m_grid_y == spp
    // Reciprocals of spp, m_grid_x and m_grid_y.
    double m_inverse_spp = 1, m_inverse_grid_x = 1, m_inverse_grid_y = 1;
    uint64_t m_seed_key = 0;        // hash of the seed
    uint64_t m_pixel_key = 0;       // hash of (x, y, seed)
    int m_pixel_x = 0, m_pixel_y = 0;  // the pixel m_pixel_key belongs to
    bool m_has_pixel = false;
    uint32_t m_reversed_index = 0;  // Sobol: reverse_bits(m_index)
    // Sobol: the hash of (pixel, dimension) for the first dimensions, kept while the samples of
    // one pixel follow each other (bit d of m_key_valid: m_keys[d] is set).
    static constexpr uint32_t kCachedDimensions = 64;
    mutable uint64_t m_keys[kCachedDimensions] = {};
    mutable uint64_t m_key_valid = 0;
    uint64_t dimension_key(uint32_t dimension) const;
    // Sobol: the aligned block of eight dimensions that the last value came from, made all at
    // once (eight lanes of SIMD where the build has AVX2 and GFNI): each dimension's 2D pair,
    // whose first value is also the dimension's 1D value. A path vertex takes eight dimensions,
    // so a vertex makes about one block instead of five chains of dependent hashes.
    static constexpr uint32_t kBlockDimensions = 8;
    static constexpr uint32_t kNoBlock = 0xffffffffu;
    mutable uint32_t m_block = kNoBlock;  // the block's first dimension
    alignas(32) mutable float m_block_x[kBlockDimensions] = {};
    alignas(32) mutable float m_block_y[kBlockDimensions] = {};
    // dimension's place in the current block, made first if it is another block's.
    uint32_t block_slot(uint32_t dimension) const;
    void make_block(uint32_t first) const;
    void make_block_keys(uint32_t first, uint32_t* lo, uint32_t* hi) const;
    uint64_t m_sample_key = 0;      // hash of (pixel, index)
    uint64_t m_batch_key = 0;       // hash of (pixel, index / spp): stratified permutations
    uint32_t m_index = 0;           // sample index
    uint32_t m_index_in_batch = 0;  // index % spp
    uint32_t m_dimension = 0;
};

}  // namespace lucent
