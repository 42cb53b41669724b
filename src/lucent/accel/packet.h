// SPDX-License-Identifier: MIT
// What the packet tests (triangle and sphere packets, Cone4, Disk4) share: the marker of an
// unused lane, the closest-lane pick at their end, and SSE loads and dot products summed in the
// scalar code's order, so that every lane's result is the scalar test's to the bit.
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

/// The nearest of the lanes in `mask` whose ts[i] is below t_far, in lane order (the first of
/// equal ones): lowers t_far and returns the lane, or -1 when none is nearer.
inline int closest_lane(int mask, const float* ts, float& t_far) {
    int best = -1;
    while (mask) {
        int i = __builtin_ctz(static_cast<unsigned>(mask));
        mask &= mask - 1;
        if (ts[i] < t_far) {
            t_far = ts[i];
            best = i;
        }
    }
    return best;
}

/// closest_lane, reporting the lane's prim: the common end of the packet tests.
inline bool take_closest(int mask, const float* ts, const uint32_t* prims, float& t_far,
                         uint32_t* prim) {
    int i = closest_lane(mask, ts, t_far);
    if (i < 0) return false;
    *prim = prims[i];
    return true;
}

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
