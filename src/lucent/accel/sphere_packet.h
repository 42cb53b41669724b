// SPDX-License-Identifier: MIT
// Four or eight spheres packed for SIMD (SSE, AVX), tested with exactly the scalar
// intersect(Sphere)'s arithmetic, lane by lane, so that the BVH and a brute-force scan agree to
// the bit.
#pragma once

#include <cstdint>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "lucent/accel/packet.h"
#include "lucent/geometry/sphere.h"

namespace lucent {

/// Centres and radii of four spheres as [component][lane]; unused lanes have NaN centres (the
/// discriminant test fails on NaN) and prim kInvalidPrim.
struct alignas(16) Sphere4 {
    static constexpr int kLanes = 4;
    float c[3][4];
    float r[4];
    uint32_t prim[4];
};

/// Eight spheres, the same layout: one AVX test where Sphere4 takes two.
struct alignas(32) Sphere8 {
    static constexpr int kLanes = 8;
    float c[3][8];
    float r[8];
    uint32_t prim[8];
};

/// The packet of the spheres' tree: eight lanes with AVX (measured on SPD's balls,
/// docs/performance.md), else four.
#if defined(__AVX__)
using SpherePacket = Sphere8;
#else
using SpherePacket = Sphere4;
#endif

/// The scalar test of lane i, the reference the SIMD tests follow.
template <typename Packet>
inline bool intersect_sphere_lane(const Packet& s, int i, const Ray& ray, float& t_far,
                                  uint32_t* prim) {
    if (s.prim[i] == kInvalidPrim) return false;
    Sphere sphere{Point3f(s.c[0][i], s.c[1][i], s.c[2][i]), s.r[i], 0, false};
    float t;
    if (!lucent::intersect(sphere, ray, t_far, &t)) return false;
    t_far = t;
    *prim = s.prim[i];
    return true;
}

/// Closest hit among the four spheres with t in (t_min, t_far); lowers t_far.
LUCENT_ALWAYS_INLINE bool intersect(const Sphere4& s, const Ray& ray, float& t_far,
                                    uint32_t* prim) {
#if defined(__SSE2__)
    const __m128 dx = _mm_set1_ps(ray.d.x), dy = _mm_set1_ps(ray.d.y), dz = _mm_set1_ps(ray.d.z);
    __m128 fx = _mm_sub_ps(_mm_set1_ps(ray.o.x), _mm_load_ps(s.c[0]));
    __m128 fy = _mm_sub_ps(_mm_set1_ps(ray.o.y), _mm_load_ps(s.c[1]));
    __m128 fz = _mm_sub_ps(_mm_set1_ps(ray.o.z), _mm_load_ps(s.c[2]));
    const __m128 sign_mask = _mm_set1_ps(-0.0f);
    // b = -dot(f, d), summed in the scalar code's order.
    __m128 b = _mm_xor_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(fx, dx), _mm_mul_ps(fy, dy)), _mm_mul_ps(fz, dz)),
                          sign_mask);
    __m128 px = _mm_add_ps(fx, _mm_mul_ps(dx, b));
    __m128 py = _mm_add_ps(fy, _mm_mul_ps(dy, b));
    __m128 pz = _mm_add_ps(fz, _mm_mul_ps(dz, b));
    __m128 radius = _mm_load_ps(s.r);
    __m128 r2 = _mm_mul_ps(radius, radius);
    __m128 disc = _mm_sub_ps(r2, _mm_add_ps(_mm_add_ps(_mm_mul_ps(px, px), _mm_mul_ps(py, py)), _mm_mul_ps(pz, pz)));
    const __m128 zero = _mm_setzero_ps();
    __m128 valid = _mm_cmpge_ps(disc, zero);
    if (_mm_movemask_ps(valid) == 0) return false;
    __m128 c = _mm_sub_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(fx, fx), _mm_mul_ps(fy, fy)), _mm_mul_ps(fz, fz)), r2);
    __m128 root = _mm_sqrt_ps(_mm_max_ps(disc, zero));
    __m128 q = _mm_add_ps(b, _mm_or_ps(_mm_andnot_ps(sign_mask, root), _mm_and_ps(b, sign_mask)));
    __m128 q_nonzero = _mm_cmpneq_ps(q, zero);
    __m128 t0 = _mm_and_ps(_mm_div_ps(c, q), q_nonzero);  // c / q, or 0 when q == 0
    __m128 t1 = q;
    __m128 near = _mm_min_ps(t0, t1), far = _mm_max_ps(t0, t1);
    __m128 t_min = _mm_set1_ps(ray.t_min), t_max = _mm_set1_ps(t_far);
    __m128 near_ok = _mm_and_ps(_mm_cmpgt_ps(near, t_min), _mm_cmplt_ps(near, t_max));
    __m128 far_ok = _mm_and_ps(_mm_cmpgt_ps(far, t_min), _mm_cmplt_ps(far, t_max));
    __m128 t = _mm_or_ps(_mm_and_ps(near_ok, near), _mm_andnot_ps(near_ok, far));
    int mask = _mm_movemask_ps(_mm_and_ps(valid, _mm_or_ps(near_ok, far_ok)));
    if (mask == 0) return false;
    alignas(16) float ts[4];
    _mm_store_ps(ts, t);
    return take_closest(mask, ts, s.prim, t_far, prim);
#else
    bool found = false;
    for (int i = 0; i < 4; ++i) found |= intersect_sphere_lane(s, i, ray, t_far, prim);
    return found;
#endif
}

/// Closest hit among the eight spheres, as Sphere4's test with eight lanes.
LUCENT_ALWAYS_INLINE bool intersect(const Sphere8& s, const Ray& ray, float& t_far,
                                    uint32_t* prim) {
#if defined(__AVX__)
    const __m256 dx = _mm256_set1_ps(ray.d.x), dy = _mm256_set1_ps(ray.d.y),
                 dz = _mm256_set1_ps(ray.d.z);
    __m256 fx = _mm256_sub_ps(_mm256_set1_ps(ray.o.x), _mm256_load_ps(s.c[0]));
    __m256 fy = _mm256_sub_ps(_mm256_set1_ps(ray.o.y), _mm256_load_ps(s.c[1]));
    __m256 fz = _mm256_sub_ps(_mm256_set1_ps(ray.o.z), _mm256_load_ps(s.c[2]));
    const __m256 sign_mask = _mm256_set1_ps(-0.0f);
    __m256 b = _mm256_xor_ps(
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(fx, dx), _mm256_mul_ps(fy, dy)),
                      _mm256_mul_ps(fz, dz)),
        sign_mask);
    __m256 px = _mm256_add_ps(fx, _mm256_mul_ps(dx, b));
    __m256 py = _mm256_add_ps(fy, _mm256_mul_ps(dy, b));
    __m256 pz = _mm256_add_ps(fz, _mm256_mul_ps(dz, b));
    __m256 radius = _mm256_load_ps(s.r);
    __m256 r2 = _mm256_mul_ps(radius, radius);
    __m256 disc = _mm256_sub_ps(
        r2, _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(px, px), _mm256_mul_ps(py, py)),
                          _mm256_mul_ps(pz, pz)));
    const __m256 zero = _mm256_setzero_ps();
    // The predicates of SSE's cmpge, cmpneq, cmpgt and cmplt, so that NaNs go the same way.
    __m256 valid = _mm256_cmp_ps(disc, zero, _CMP_GE_OS);
    if (_mm256_movemask_ps(valid) == 0) return false;
    __m256 c = _mm256_sub_ps(
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(fx, fx), _mm256_mul_ps(fy, fy)),
                      _mm256_mul_ps(fz, fz)),
        r2);
    __m256 root = _mm256_sqrt_ps(_mm256_max_ps(disc, zero));
    __m256 q = _mm256_add_ps(
        b, _mm256_or_ps(_mm256_andnot_ps(sign_mask, root), _mm256_and_ps(b, sign_mask)));
    __m256 q_nonzero = _mm256_cmp_ps(q, zero, _CMP_NEQ_UQ);
    __m256 t0 = _mm256_and_ps(_mm256_div_ps(c, q), q_nonzero);
    __m256 t1 = q;
    __m256 near = _mm256_min_ps(t0, t1), far = _mm256_max_ps(t0, t1);
    __m256 t_min = _mm256_set1_ps(ray.t_min), t_max = _mm256_set1_ps(t_far);
    __m256 near_ok = _mm256_and_ps(_mm256_cmp_ps(near, t_min, _CMP_GT_OS),
                                   _mm256_cmp_ps(near, t_max, _CMP_LT_OS));
    __m256 far_ok = _mm256_and_ps(_mm256_cmp_ps(far, t_min, _CMP_GT_OS),
                                  _mm256_cmp_ps(far, t_max, _CMP_LT_OS));
    __m256 t = _mm256_or_ps(_mm256_and_ps(near_ok, near), _mm256_andnot_ps(near_ok, far));
    int mask = _mm256_movemask_ps(_mm256_and_ps(valid, _mm256_or_ps(near_ok, far_ok)));
    if (mask == 0) return false;
    alignas(32) float ts[8];
    _mm256_store_ps(ts, t);
    return take_closest(mask, ts, s.prim, t_far, prim);
#else
    bool found = false;
    for (int i = 0; i < 8; ++i) found |= intersect_sphere_lane(s, i, ray, t_far, prim);
    return found;
#endif
}

}  // namespace lucent
