// SPDX-License-Identifier: MIT
// What the packet tests (triangle and sphere packets, Cone4, Disk4) share: the marker of an
// unused lane, the closest-lane pick at their end, the lane operations at each width, and SSE
// loads and dot products summed in the scalar code's order, so that every lane's result is the
// scalar test's to the bit.
#pragma once

#include <cstdint>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace lucent {

/// The prim of an unused lane.
inline constexpr uint32_t kInvalidPrim = 0xFFFFFFFFu;

#if defined(__GNUC__)
#define LUCENT_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define LUCENT_ALWAYS_INLINE inline
#endif

/// The nearest of the lanes in `mask` below t_far, the common end of the packet tests: lowers
/// t_far, sets *prim to the lane's prim and returns the lane, or -1 when none is nearer. A lane
/// at exactly t_far wins too if its prim is below *prim, so that of primitives hit at the same t
/// the lowest index wins, in whatever order the tree visits them (as the linear scan, which
/// tests them in index order). *prim is the best so far: 0 where no tie may win (t_far is the
/// ray's end, or the hit of a tree that the scan tests first), 0xFFFFFFFF where any may (the
/// hit of a tree that the scan tests later: BvhAccel::scan_rank).
inline int take_closest_lane(int mask, const float* ts, const uint32_t* prims, float& t_far,
                             uint32_t* prim) {
    int best = -1;
    while (mask) {
        int i = __builtin_ctz(static_cast<unsigned>(mask));
        mask &= mask - 1;
        if (ts[i] < t_far || (ts[i] == t_far && prims[i] < *prim)) {
            t_far = ts[i];
            *prim = prims[i];
            best = i;
        }
    }
    return best;
}

/// take_closest_lane for the packets that report no more than the prim.
inline bool take_closest(int mask, const float* ts, const uint32_t* prims, float& t_far,
                         uint32_t* prim) {
    return take_closest_lane(mask, ts, prims, t_far, prim) >= 0;
}

#if defined(__SSE2__)
/// The few lane operations the packet tests need, on 4 (SSE), 8 (AVX) or 16 (AVX-512) floats.
/// The comparisons are SSE's (ordered, but not-equal unordered), so that every width gives the same
/// lanes; AVX-512's comparison masks are widened to vectors to keep one code for all;
/// the M masks (meq ... bits) stay in mask registers at sixteen lanes.
template <int W>
struct Lanes;

/// The M masks of widths whose comparisons give vectors: the vectors themselves (M = V).
template <typename L>
struct VectorMasks {
    template <typename V> static V meq(V a, V b) { return L::eq(a, b); }
    template <typename V> static V mne(V a, V b) { return L::ne(a, b); }
    template <typename V> static V mlt(V a, V b) { return L::lt(a, b); }
    template <typename V> static V mgt(V a, V b) { return L::gt(a, b); }
    template <typename V> static V mle(V a, V b) { return L::le(a, b); }
    template <typename V> static V mge(V a, V b) { return L::ge(a, b); }
    template <typename V> static V mor(V a, V b) { return L::bit_or(a, b); }
    template <typename V> static V mand(V a, V b) { return L::bit_and(a, b); }
    template <typename V> static V mandnot(V a, V b) { return L::and_not(a, b); }
    template <typename V> static int bits(V a) { return L::mask(a); }
    /// a where m is set, else b; and a where m is set, else +0.
    template <typename V> static V select(V m, V a, V b) {
        return L::bit_or(L::bit_and(m, a), L::and_not(m, b));
    }
    template <typename V> static V keep(V m, V a) { return L::bit_and(m, a); }
};

template <>
struct Lanes<4> : VectorMasks<Lanes<4>> {
    using V = __m128;
    using M = V;
    static V load(const float* p) { return _mm_load_ps(p); }
    static void store(float* p, V a) { _mm_store_ps(p, a); }
    static V set1(float x) { return _mm_set1_ps(x); }
    static V zero() { return _mm_setzero_ps(); }
    static V add(V a, V b) { return _mm_add_ps(a, b); }
    static V sub(V a, V b) { return _mm_sub_ps(a, b); }
    static V mul(V a, V b) { return _mm_mul_ps(a, b); }
    static V div(V a, V b) { return _mm_div_ps(a, b); }
    static V bit_and(V a, V b) { return _mm_and_ps(a, b); }
    static V bit_or(V a, V b) { return _mm_or_ps(a, b); }
    static V bit_xor(V a, V b) { return _mm_xor_ps(a, b); }
    static V and_not(V a, V b) { return _mm_andnot_ps(a, b); }
    static V min(V a, V b) { return _mm_min_ps(a, b); }
    static V max(V a, V b) { return _mm_max_ps(a, b); }
    static V sqrt(V a) { return _mm_sqrt_ps(a); }
    static V eq(V a, V b) { return _mm_cmpeq_ps(a, b); }
    static V ne(V a, V b) { return _mm_cmpneq_ps(a, b); }
    static V lt(V a, V b) { return _mm_cmplt_ps(a, b); }
    static V le(V a, V b) { return _mm_cmple_ps(a, b); }
    static V gt(V a, V b) { return _mm_cmpgt_ps(a, b); }
    static V ge(V a, V b) { return _mm_cmpge_ps(a, b); }
    static int mask(V a) { return _mm_movemask_ps(a); }
};

#if defined(__AVX__)
template <>
struct Lanes<8> : VectorMasks<Lanes<8>> {
    using V = __m256;
    using M = V;
    static V load(const float* p) { return _mm256_load_ps(p); }
    static void store(float* p, V a) { _mm256_store_ps(p, a); }
    static V set1(float x) { return _mm256_set1_ps(x); }
    static V zero() { return _mm256_setzero_ps(); }
    static V add(V a, V b) { return _mm256_add_ps(a, b); }
    static V sub(V a, V b) { return _mm256_sub_ps(a, b); }
    static V mul(V a, V b) { return _mm256_mul_ps(a, b); }
    static V div(V a, V b) { return _mm256_div_ps(a, b); }
    static V bit_and(V a, V b) { return _mm256_and_ps(a, b); }
    static V bit_or(V a, V b) { return _mm256_or_ps(a, b); }
    static V bit_xor(V a, V b) { return _mm256_xor_ps(a, b); }
    static V and_not(V a, V b) { return _mm256_andnot_ps(a, b); }
    static V min(V a, V b) { return _mm256_min_ps(a, b); }
    static V max(V a, V b) { return _mm256_max_ps(a, b); }
    static V sqrt(V a) { return _mm256_sqrt_ps(a); }
    static V eq(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_EQ_OQ); }
    static V ne(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_NEQ_UQ); }
    static V lt(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LT_OS); }
    static V le(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LE_OS); }
    static V gt(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_GT_OS); }
    static V ge(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_GE_OS); }
    static int mask(V a) { return _mm256_movemask_ps(a); }
};
#endif
#if defined(__AVX512F__) && defined(__AVX512DQ__)
template <>
struct Lanes<16> {
    using V = __m512;
    static V from(__mmask16 m) { return _mm512_castsi512_ps(_mm512_movm_epi32(m)); }
    static V load(const float* p) { return _mm512_load_ps(p); }
    static void store(float* p, V a) { _mm512_store_ps(p, a); }
    static V set1(float x) { return _mm512_set1_ps(x); }
    static V zero() { return _mm512_setzero_ps(); }
    static V add(V a, V b) { return _mm512_add_ps(a, b); }
    static V sub(V a, V b) { return _mm512_sub_ps(a, b); }
    static V mul(V a, V b) { return _mm512_mul_ps(a, b); }
    static V div(V a, V b) { return _mm512_div_ps(a, b); }
    static V bit_and(V a, V b) { return _mm512_and_ps(a, b); }
    static V bit_or(V a, V b) { return _mm512_or_ps(a, b); }
    static V bit_xor(V a, V b) { return _mm512_xor_ps(a, b); }
    static V and_not(V a, V b) { return _mm512_andnot_ps(a, b); }
    // The zero-masked forms, with every lane set: GCC 12 warns that the unmasked ones read an
    // uninitialised register.
    static V min(V a, V b) { return _mm512_maskz_min_ps(0xffff, a, b); }
    static V max(V a, V b) { return _mm512_maskz_max_ps(0xffff, a, b); }
    static V sqrt(V a) { return _mm512_maskz_sqrt_ps(0xffff, a); }
    static V eq(V a, V b) { return from(_mm512_cmp_ps_mask(a, b, _CMP_EQ_OQ)); }
    static V ne(V a, V b) { return from(_mm512_cmp_ps_mask(a, b, _CMP_NEQ_UQ)); }
    static V lt(V a, V b) { return from(_mm512_cmp_ps_mask(a, b, _CMP_LT_OS)); }
    static V le(V a, V b) { return from(_mm512_cmp_ps_mask(a, b, _CMP_LE_OS)); }
    static V gt(V a, V b) { return from(_mm512_cmp_ps_mask(a, b, _CMP_GT_OS)); }
    static V ge(V a, V b) { return from(_mm512_cmp_ps_mask(a, b, _CMP_GE_OS)); }
    static int mask(V a) { return _mm512_movepi32_mask(_mm512_castps_si512(a)); }
    // Lane masks stay in AVX-512's mask registers: widening each comparison to a vector and
    // back cost two instructions a comparison in the triangle test.
    using M = __mmask16;
    static M meq(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_EQ_OQ); }
    static M mne(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_NEQ_UQ); }
    static M mlt(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_LT_OS); }
    static M mgt(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_GT_OS); }
    static M mle(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_LE_OS); }
    static M mge(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_GE_OS); }
    static M mor(M a, M b) { return M(a | b); }
    static M mand(M a, M b) { return M(a & b); }
    static M mandnot(M a, M b) { return M(~a & b); }
    static int bits(M a) { return static_cast<int>(a); }
    static V select(M m, V a, V b) { return _mm512_mask_blend_ps(m, b, a); }
    static V keep(M m, V a) { return _mm512_maskz_mov_ps(m, a); }
};
#endif
#endif

#if defined(__SSE2__)
/// The three rows of a [component][lane] vector.
LUCENT_ALWAYS_INLINE void load3(const float (&a)[3][4], __m128* x) {
    for (int k = 0; k < 3; ++k) x[k] = _mm_load_ps(a[k]);
}

/// dot(a, b) lane by lane, summed as the scalar dot(): (a.x b.x + a.y b.y) + a.z b.z.
LUCENT_ALWAYS_INLINE __m128 dot3(const __m128* a, const __m128* b) {
    return _mm_add_ps(_mm_add_ps(_mm_mul_ps(a[0], b[0]), _mm_mul_ps(a[1], b[1])),
                      _mm_mul_ps(a[2], b[2]));
}
#endif

}  // namespace lucent
