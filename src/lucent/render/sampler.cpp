// SPDX-License-Identifier: MIT
// Counter-based sample generators: every value is a hash of (pixel, sample index, dimension, seed).
#include "lucent/render/sampler.h"

#include <algorithm>
#include <cmath>

#if defined(__GFNI__) || defined(__AVX2__)
#include <immintrin.h>
#endif

namespace lucent {

namespace {

// The anti-diagonal 8x8 matrix over GF(2): GFNI's affine transform by it reverses a byte's bits.
constexpr long long kReverseByteBits = 0x8040201008040201ll;

}  // namespace

// With GFNI one affine transform reverses each byte's bits: four instructions in all instead
// of fourteen. A Sobol point takes four to six reversals, and they were a third of the
// sampler's time in the path tracer.
uint32_t reverse_bits(uint32_t v) {
#if defined(__GFNI__)
    const __m128i bytes = _mm_cvtsi32_si128(static_cast<int>(v));
    const __m128i reversed =
        _mm_gf2p8affine_epi64_epi8(bytes, _mm_set1_epi64x(kReverseByteBits), 0);
    return __builtin_bswap32(static_cast<uint32_t>(_mm_cvtsi128_si32(reversed)));
#else
    return reverse_bits_without_gfni(v);
#endif
}

namespace {

#if defined(__AVX2__) && defined(__GFNI__)
#define LUCENT_SAMPLER_BLOCK_SIMD 1
// Eight 32-bit lanes with the operators that the hashes below use, so that the same hash code
// serves one dimension (uint32_t) and a block of eight (Sampler::make_block).
struct Lanes32 {
    __m256i v;
    static Lanes32 splat(uint32_t c) { return {_mm256_set1_epi32(static_cast<int>(c))}; }
    friend Lanes32 operator^(Lanes32 a, Lanes32 b) { return {_mm256_xor_si256(a.v, b.v)}; }
    friend Lanes32 operator|(Lanes32 a, Lanes32 b) { return {_mm256_or_si256(a.v, b.v)}; }
    friend Lanes32 operator+(Lanes32 a, Lanes32 b) { return {_mm256_add_epi32(a.v, b.v)}; }
    friend Lanes32 operator*(Lanes32 a, Lanes32 b) { return {_mm256_mullo_epi32(a.v, b.v)}; }
    friend Lanes32 operator^(Lanes32 a, uint32_t c) { return a ^ splat(c); }
    friend Lanes32 operator|(Lanes32 a, uint32_t c) { return a | splat(c); }
    friend Lanes32 operator*(Lanes32 a, uint32_t c) { return a * splat(c); }
    friend Lanes32 operator>>(Lanes32 a, int n) { return {_mm256_srli_epi32(a.v, n)}; }
    Lanes32& operator^=(Lanes32 b) { return *this = *this ^ b; }
    Lanes32& operator+=(Lanes32 b) { return *this = *this + b; }
    Lanes32& operator*=(Lanes32 b) { return *this = *this * b; }
    Lanes32& operator*=(uint32_t c) { return *this = *this * c; }
};

// reverse_bits lane by lane: each byte's bits by the affine transform, then each lane's bytes.
inline Lanes32 reverse_bits(Lanes32 a) {
    const __m256i byte_swap = _mm256_setr_epi8(3, 2, 1, 0, 7, 6, 5, 4, 11, 10, 9, 8, 15, 14, 13,
                                               12, 3, 2, 1, 0, 7, 6, 5, 4, 11, 10, 9, 8, 15, 14,
                                               13, 12);
    const __m256i bytes =
        _mm256_gf2p8affine_epi64_epi8(a.v, _mm256_set1_epi64x(kReverseByteBits), 0);
    return {_mm256_shuffle_epi8(bytes, byte_swap)};
}
#endif

#if defined(__AVX512F__) && defined(__AVX512DQ__)
#define LUCENT_SAMPLER_KEYS_SIMD 1
// Eight 64-bit lanes, for mix64 on a block's eight keys. The shift and the narrowing are the
// zero-masked forms: GCC 12 warns that the unmasked ones read an uninitialised register.
struct Lanes64 {
    __m512i v;
    static Lanes64 splat(uint64_t c) { return {_mm512_set1_epi64(static_cast<long long>(c))}; }
    friend Lanes64 operator^(Lanes64 a, Lanes64 b) { return {_mm512_xor_si512(a.v, b.v)}; }
    friend Lanes64 operator+(Lanes64 a, Lanes64 b) { return {_mm512_add_epi64(a.v, b.v)}; }
    friend Lanes64 operator*(Lanes64 a, Lanes64 b) { return {_mm512_mullo_epi64(a.v, b.v)}; }
    friend Lanes64 operator*(Lanes64 a, uint64_t c) { return a * splat(c); }
    friend Lanes64 operator>>(Lanes64 a, int n) { return {_mm512_maskz_srli_epi64(0xff, a.v, n)}; }
    /// The low 32 bits of each lane.
    __m256i low_halves() const { return _mm512_maskz_cvtepi64_epi32(0xff, v); }
    Lanes64& operator^=(Lanes64 b) { return *this = *this ^ b; }
    Lanes64& operator*=(uint64_t c) { return *this = *this * c; }
};
#endif

// The largest float below 1.
constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;
// Odd multipliers that spread consecutive counters over the 64-bit hash input.
constexpr uint64_t kDimensionStep = 0x9e3779b97f4a7c15ull;
constexpr uint64_t kIndexStep = 0xd1b54a32d192ed03ull;
constexpr uint64_t kBatchStep = 0x8cb92ba72f3d8dd7ull;
// Mixed into a dimension's key for the seed of its second coordinate's scramble.
constexpr uint32_t kSeedY = 0x9e3779b9u;

// Stafford's "Mix13" 64-bit finaliser (the one splitmix64 uses): a bijection with full avalanche.
// U is uint64_t or Lanes64.
template <typename U>
inline U mix64(U v) {
    v ^= v >> 30;
    v *= 0xbf58476d1ce4e5b9ull;
    v ^= v >> 27;
    v *= 0x94d049bb133111ebull;
    v ^= v >> 31;
    return v;
}

// Wellons' "lowbias32" integer hash: two multiplies, full avalanche on 32 bits. U is uint32_t
// or Lanes32.
template <typename U>
inline U hash32(U v) {
    v ^= v >> 16;
    v *= 0x7feb352du;
    v ^= v >> 15;
    v *= 0x846ca68bu;
    v ^= v >> 16;
    return v;
}

// The top 24 bits as a float in [0, 1 - 2^-24]: exact, so never rounds up to 1.
inline float bits_to_unit(uint32_t bits) { return float(bits >> 8) * 0x1p-24f; }

// floor(v * n / 2^32): a value in [0, n) without a division (Lemire's multiply-shift).
inline uint32_t reduce(uint32_t v, uint32_t n) { return uint32_t((uint64_t(v) * n) >> 32); }

// A pseudo-random permutation of [0, n) indexed by seed: Kensler, "Correlated Multi-Jittered
// Sampling" (2013). The hash is a bijection on the next power of two; cycle-walking (on average
// fewer than two rounds) restricts it to [0, n). The final rotation uses a multiply-shift in place
// of Kensler's modulo.
inline uint32_t permute(uint32_t i, uint32_t n, uint32_t seed) {
    uint32_t mask = n - 1;
    mask |= mask >> 1;
    mask |= mask >> 2;
    mask |= mask >> 4;
    mask |= mask >> 8;
    mask |= mask >> 16;
    do {
        i ^= seed;
        i *= 0xe170893du;
        i ^= seed >> 16;
        i ^= (i & mask) >> 4;
        i ^= seed >> 8;
        i *= 0x0929eb3fu;
        i ^= seed >> 23;
        i ^= (i & mask) >> 1;
        i *= 1u | seed >> 27;
        i *= 0x6935fa69u;
        i ^= (i & mask) >> 11;
        i *= 0x74dcb303u;
        i ^= (i & mask) >> 2;
        i *= 0x9e501cc3u;
        i ^= (i & mask) >> 2;
        i *= 0xc860a3dfu;
        i &= mask;
        i ^= i >> 5;
    } while (i >= n);
    i += reduce(seed, n);
    return i >= n ? i - n : i;
}

// Burley's Laine-Karras-style hash with the constants of Vegdahl's improved variant ("Building a
// Better LK Hash", 2021). Every bit of the result depends only on the same and lower bits of v, so
// on bit-reversed values it is a nested uniform (Owen) scramble: each binary digit of the fraction
// is flipped by a hash of the digits before it. U is uint32_t or Lanes32.
template <typename U>
inline U laine_karras(U v, U seed) {
    v ^= v * 0x3d20adeau;
    v += seed;
    v *= (seed >> 16) | 1u;
    v ^= v * 0x05526c56u;
    v ^= v * 0x53a22864u;
    return v;
}

// The second Sobol dimension, bit-reversed (so ready for laine_karras), as XORs of byte tables.
// Its direction numbers come from the primitive polynomial x + 1: v_{k+1} = v_k ^ (v_k >> 1), the
// binary Pascal matrix. (The first dimension, van der Corput, is reverse_bits itself.)
struct SobolTable {
    uint32_t bytes[4][256] = {};
};

constexpr SobolTable make_sobol_table() {
    uint32_t directions[32] = {};
    directions[0] = 1u << 31;
    for (int k = 1; k < 32; ++k) directions[k] = directions[k - 1] ^ (directions[k - 1] >> 1);
    SobolTable table;
    for (int j = 0; j < 4; ++j) {
        for (uint32_t b = 0; b < 256; ++b) {
            uint32_t value = 0;
            for (int t = 0; t < 8; ++t) {
                if ((b >> t) & 1u) value ^= directions[8 * j + t];
            }
            table.bytes[j][b] = reverse_bits_without_gfni(value);
        }
    }
    return table;
}

constexpr SobolTable kSobolTable = make_sobol_table();

inline uint32_t sobol_second_dimension_reversed(uint32_t index) {
    return kSobolTable.bytes[0][index & 0xffu] ^ kSobolTable.bytes[1][(index >> 8) & 0xffu] ^
           kSobolTable.bytes[2][(index >> 16) & 0xffu] ^ kSobolTable.bytes[3][index >> 24];
}

#if defined(LUCENT_SAMPLER_BLOCK_SIMD)
// The same lane by lane: the four byte tables by gathers.
inline Lanes32 sobol_second_dimension_reversed(Lanes32 index) {
    const __m256i byte = _mm256_set1_epi32(0xff);
    __m256i y = _mm256_setzero_si256();
    for (int j = 0; j < 4; ++j) {
        const __m256i b = _mm256_and_si256(_mm256_srli_epi32(index.v, 8 * j), byte);
        y = _mm256_xor_si256(
            y, _mm256_i32gather_epi32(reinterpret_cast<const int*>(kSobolTable.bytes[j]), b, 4));
    }
    return {y};
}

// bits_to_unit of each lane, stored: the top 24 bits, converted exactly, times 2^-24.
inline void store_units(float* out, Lanes32 bits) {
    const __m256 top = _mm256_cvtepi32_ps((bits >> 8).v);
    _mm256_storeu_ps(out, _mm256_mul_ps(top, _mm256_set1_ps(0x1p-24f)));
}
#endif

// A jittered value in stratum s of n equal strata of [0,1): (s + jitter) / n, kept inside
// [s/n, (s+1)/n) despite rounding (the reciprocal and the conversion to float).
inline float stratum_value(uint32_t stratum, uint32_t count, double inverse_count, float jitter) {
    double lower = stratum, upper = stratum + 1.0;
    float v = float((lower + jitter) * inverse_count);
    if (double(v) * count >= upper) v = std::nextafter(v, 0.0f);
    if (double(v) * count < lower) v = std::nextafter(v, 1.0f);
    return std::min(v, kOneMinusEpsilon);
}

}  // namespace

bool parse_sampler_kind(const std::string& name, SamplerKind* kind) {
    if (name == "independent") {
        *kind = SamplerKind::Independent;
    } else if (name == "stratified") {
        *kind = SamplerKind::Stratified;
    } else if (name == "sobol") {
        *kind = SamplerKind::Sobol;
    } else {
        return false;
    }
    return true;
}

const char* sampler_name(SamplerKind kind) {
    switch (kind) {
        case SamplerKind::Independent:
            return "independent";
        case SamplerKind::Stratified:
            return "stratified";
        case SamplerKind::Sobol:
            return "sobol";
    }
    return "unknown";
}

Sampler::Sampler(SamplerKind kind, int samples_per_pixel, uint32_t seed)
    : m_kind(kind), m_samples_per_pixel(std::max(samples_per_pixel, 1)), m_seed(seed) {
    // The most nearly square factor pair, the shorter side first (12 -> 3 x 4, 7 -> 1 x 7).
    uint32_t spp = uint32_t(m_samples_per_pixel);
    uint32_t nx = uint32_t(std::sqrt(double(spp)));
    while (nx > 1 && spp % nx != 0) --nx;
    m_grid_x = std::max(nx, 1u);
    m_grid_y = spp / m_grid_x;
    m_inverse_spp = 1.0 / spp;
    m_inverse_grid_x = 1.0 / m_grid_x;
    m_inverse_grid_y = 1.0 / m_grid_y;
    m_seed_key = mix64(uint64_t(m_seed) + kDimensionStep);
}

uint64_t Sampler::dimension_key(uint32_t dimension) const {
    if (dimension >= kCachedDimensions)
        return mix64(m_pixel_key + (uint64_t(dimension) + 1) * kDimensionStep);
    uint64_t bit = uint64_t(1) << dimension;
    if (!(m_key_valid & bit)) {
        m_keys[dimension] = mix64(m_pixel_key + (uint64_t(dimension) + 1) * kDimensionStep);
        m_key_valid |= bit;
    }
    return m_keys[dimension];
}

uint32_t Sampler::block_slot(uint32_t dimension) const {
    const uint32_t first = dimension & ~(kBlockDimensions - 1);
    if (first != m_block) make_block(first);
    return dimension - first;
}

// The keys of dimensions [first, first + 8), split into their 32-bit halves: kept from an
// earlier sample of the pixel, or made all together (eight 64-bit lanes with AVX-512) and
// kept. A render takes its samples in 16 passes over the image (distribution.cpp), so up to
// 16 samples a pixel the keys are new for every sample, and their hashes were most of the
// sampler's time.
void Sampler::make_block_keys(uint32_t first, uint32_t* lo, uint32_t* hi) const {
    static_assert(kCachedDimensions % kBlockDimensions == 0, "a block is cached whole or not");
    constexpr uint64_t kAll = (uint64_t(1) << kBlockDimensions) - 1;
    const bool cached = first < kCachedDimensions;  // both multiples of the block
    if (cached && ((m_key_valid >> first) & kAll) == kAll) {
        for (uint32_t i = 0; i < kBlockDimensions; ++i) {
            lo[i] = uint32_t(m_keys[first + i]);
            hi[i] = uint32_t(m_keys[first + i] >> 32);
        }
        return;
    }
#if defined(LUCENT_SAMPLER_KEYS_SIMD)
    static_assert(kBlockDimensions == 8, "one AVX-512 register of 64-bit lanes");
    // dimension_key's mix64(m_pixel_key + (d + 1) * kDimensionStep), lane i for d = first + i.
    const Lanes64 steps = Lanes64{_mm512_setr_epi64(0, 1, 2, 3, 4, 5, 6, 7)} * kDimensionStep;
    const uint64_t base = m_pixel_key + (uint64_t(first) + 1) * kDimensionStep;
    const Lanes64 keys = mix64(Lanes64::splat(base) + steps);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(lo), keys.low_halves());
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(hi), (keys >> 32).low_halves());
    if (cached) {
        _mm512_storeu_si512(m_keys + first, keys.v);
        m_key_valid |= kAll << first;
    }
#else
    for (uint32_t i = 0; i < kBlockDimensions; ++i) {
        const uint64_t key = dimension_key(first + i);
        lo[i] = uint32_t(key);
        hi[i] = uint32_t(key >> 32);
    }
#endif
}

// For each dimension d of the block, with key = dimension_key(d): the shuffled index
// s = reverse_bits(laine_karras(reverse_bits(index), key.lo)), the first coordinate
// reverse_bits(laine_karras(s, key.hi)) and the second reverse_bits(laine_karras(
// sobol_second_dimension_reversed(s), hash32(key.hi ^ key.lo ^ kSeedY))). Both versions call
// the same hashes, on eight lanes or on one, so the values are bit for bit those of one
// dimension at a time (sampler_test.cpp checks both).
void Sampler::make_block(uint32_t first) const {
    alignas(32) uint32_t lo[kBlockDimensions], hi[kBlockDimensions];
    make_block_keys(first, lo, hi);
#if defined(LUCENT_SAMPLER_BLOCK_SIMD)
    static_assert(kBlockDimensions == 8, "one AVX2 register of 32-bit lanes");
    const Lanes32 key_lo{_mm256_load_si256(reinterpret_cast<const __m256i*>(lo))};
    const Lanes32 key_hi{_mm256_load_si256(reinterpret_cast<const __m256i*>(hi))};
    const Lanes32 index = reverse_bits(laine_karras(Lanes32::splat(m_reversed_index), key_lo));
    store_units(m_block_x, reverse_bits(laine_karras(index, key_hi)));
    store_units(m_block_y, reverse_bits(laine_karras(sobol_second_dimension_reversed(index),
                                                     hash32(key_hi ^ key_lo ^ kSeedY))));
#else
    for (uint32_t i = 0; i < kBlockDimensions; ++i) {
        const uint32_t index = reverse_bits(laine_karras(m_reversed_index, lo[i]));
        m_block_x[i] = bits_to_unit(reverse_bits(laine_karras(index, hi[i])));
        m_block_y[i] = bits_to_unit(reverse_bits(laine_karras(
            sobol_second_dimension_reversed(index), hash32(hi[i] ^ lo[i] ^ kSeedY))));
    }
#endif
    m_block = first;
}

void Sampler::start_pixel_sample(int x, int y, int index) {
    // The pixel's key is kept while the samples of one pixel follow each other, the usual order.
    if (x != m_pixel_x || y != m_pixel_y || !m_has_pixel) {
        uint64_t pixel = uint64_t(uint32_t(x)) | (uint64_t(uint32_t(y)) << 32);
        // mix64 is a bijection, so distinct pixels of one seed get distinct keys.
        m_pixel_key = mix64(pixel ^ m_seed_key);
        m_pixel_x = x;
        m_pixel_y = y;
        m_has_pixel = true;
        m_key_valid = 0;
    }
    m_index = uint32_t(std::max(index, 0));
    m_dimension = 0;
    m_block = kNoBlock;
    if (m_kind == SamplerKind::Sobol) {
        m_reversed_index = reverse_bits(m_index);  // shared by every dimension pair's shuffle
        return;
    }
    uint32_t spp = uint32_t(m_samples_per_pixel);
    uint32_t batch = m_index / spp;
    m_index_in_batch = m_index - batch * spp;
    m_sample_key = mix64(m_pixel_key + (uint64_t(m_index) + 1) * kIndexStep);
    if (m_kind == SamplerKind::Stratified)
        m_batch_key = mix64(m_pixel_key + (uint64_t(batch) + 1) * kBatchStep);
}

float Sampler::get_1d() {
    float v = value_1d(m_dimension);
    m_dimension += 1;
    return v;
}

Point2f Sampler::get_2d() {
    Point2f v = value_2d(m_dimension);
    m_dimension += 2;
    return v;
}

Point2f Sampler::get_pixel_2d() {
    m_dimension = std::max(m_dimension, 2u);
    return value_2d(0);
}

float Sampler::value_1d(uint32_t dimension) const {
    uint64_t step = (uint64_t(dimension) + 1) * kDimensionStep;
    switch (m_kind) {
        case SamplerKind::Independent:
            break;
        case SamplerKind::Stratified: {
            uint32_t spp = uint32_t(m_samples_per_pixel);
            uint32_t stratum = permute(m_index_in_batch, spp, uint32_t(mix64(m_batch_key + step)));
            float jitter = bits_to_unit(uint32_t(mix64(m_sample_key + step) >> 32));
            return stratum_value(stratum, spp, m_inverse_spp, jitter);
        }
        case SamplerKind::Sobol:
            // Owen-scrambled van der Corput of the shuffled index (the scramble of the reversed
            // bits of reverse_bits(index) works on index itself): value_2d's first coordinate.
            return m_block_x[block_slot(dimension)];
    }
    return bits_to_unit(uint32_t(mix64(m_sample_key + step) >> 32));
}

Point2f Sampler::value_2d(uint32_t dimension) const {
    uint64_t step = (uint64_t(dimension) + 1) * kDimensionStep;
    switch (m_kind) {
        case SamplerKind::Independent:
            break;
        case SamplerKind::Stratified: {
            uint32_t spp = uint32_t(m_samples_per_pixel);
            uint32_t stratum = permute(m_index_in_batch, spp, uint32_t(mix64(m_batch_key + step)));
            // stratum / grid_x without an integer division: the double quotient is off by at
            // most one ulp, never by a whole unit, for any stratum below 2^32.
            uint32_t row = uint32_t(double(stratum) * m_inverse_grid_x);
            if (row * m_grid_x > stratum) --row;
            if ((row + 1) * m_grid_x <= stratum) ++row;
            uint32_t column = stratum - row * m_grid_x;
            uint64_t bits = mix64(m_sample_key + step);
            return {stratum_value(column, m_grid_x, m_inverse_grid_x,
                                  bits_to_unit(uint32_t(bits >> 32))),
                    stratum_value(row, m_grid_y, m_inverse_grid_y, bits_to_unit(uint32_t(bits)))};
        }
        case SamplerKind::Sobol: {
            // Burley 2020: one shuffle of the index per (pixel, dimension pair), shared by both
            // coordinates so that the pair stays a net, and an independent scramble of each
            // (make_block: the shuffle and x with the key's halves, y's seed a 32-bit hash of
            // both). The index shuffle is an Owen scramble of the index: it maps every aligned
            // block of 2^k indices onto another aligned block of 2^k (the bits above k are
            // flipped by a function of the bits above k only), so the shuffled first 2^k
            // samples of a pixel are still 2^k consecutive Sobol points.
            const uint32_t slot = block_slot(dimension);
            return {m_block_x[slot], m_block_y[slot]};
        }
    }
    uint64_t bits = mix64(m_sample_key + step);
    return {bits_to_unit(uint32_t(bits >> 32)), bits_to_unit(uint32_t(bits))};
}

}  // namespace lucent
