// SPDX-License-Identifier: MIT
// Four triangles packed for SIMD (Embree's TriangleM idea), tested with the same watertight
// algorithm as the scalar intersect_triangle, operation for operation, so both give the same t.
#pragma once

#include <cstdint>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "lucent/accel/packet.h"
#include "lucent/core/ray.h"
#include "lucent/geometry/triangle.h"

namespace lucent {

/// Vertices of four triangles as [vertex][axis][lane]; unused lanes are degenerate (never hit).
struct alignas(16) Triangle4 {
    float v[3][3][4];
    uint32_t prim[4];  ///< Triangle index within its mesh; kInvalidPrim for unused lanes.
};

/// Per-ray constants of the watertight test: the permutation and shear (Woop et al. 2013).
struct ShearedRay {
    int kx, ky, kz;
    float sx, sy, sz;
    float o[3];
    float t_min;

    explicit ShearedRay(const Ray& ray) : t_min(ray.t_min) {
        float ax = std::fabs(ray.d.x), ay = std::fabs(ray.d.y), az = std::fabs(ray.d.z);
        kz = (ax > ay && ax > az) ? 0 : (ay > az ? 1 : 2);
        kx = (kz + 1) % 3;
        ky = (kx + 1) % 3;
        if (ray.d[kz] < 0) std::swap(kx, ky);
        sx = ray.d[kx] / ray.d[kz];
        sy = ray.d[ky] / ray.d[kz];
        sz = 1.0f / ray.d[kz];
        o[0] = ray.o.x;
        o[1] = ray.o.y;
        o[2] = ray.o.z;
    }
};

/// One lane through the scalar test (which falls back to double precision on a zero edge).
inline bool intersect_lane(const Triangle4& tri, int i, const Ray& ray, float& t_far, uint32_t* prim,
                           float* b1, float* b2) {
    if (tri.prim[i] == kInvalidPrim) return false;
    Point3f p[3];
    for (int k = 0; k < 3; ++k) p[k] = Point3f(tri.v[k][0][i], tri.v[k][1][i], tri.v[k][2][i]);
    float t, c1, c2;
    if (!intersect_triangle(p[0], p[1], p[2], ray, t_far, &t, &c1, &c2)) return false;
    t_far = t;
    *prim = tri.prim[i];
    *b1 = c1;
    *b2 = c2;
    return true;
}

/// Closest hit among the four triangles with t in (t_min, t_far); lowers t_far and reports the
/// lane's prim and barycentrics. The zero-edge case falls back to the scalar test, which
/// recomputes in double precision exactly as intersect_triangle does.
LUCENT_ALWAYS_INLINE bool intersect(const Triangle4& tri, const ShearedRay& r, const Ray& ray,
                                    float& t_far, uint32_t* prim, float* b1, float* b2) {
#if defined(__SSE2__)
    const __m128 ox = _mm_set1_ps(r.o[r.kx]), oy = _mm_set1_ps(r.o[r.ky]), oz = _mm_set1_ps(r.o[r.kz]);
    const __m128 sx = _mm_set1_ps(r.sx), sy = _mm_set1_ps(r.sy), sz = _mm_set1_ps(r.sz);
    auto vertex = [&](int k, __m128& x, __m128& y, __m128& z) {
        __m128 px = _mm_sub_ps(_mm_load_ps(tri.v[k][r.kx]), ox);
        __m128 py = _mm_sub_ps(_mm_load_ps(tri.v[k][r.ky]), oy);
        z = _mm_sub_ps(_mm_load_ps(tri.v[k][r.kz]), oz);
        x = _mm_sub_ps(px, _mm_mul_ps(sx, z));
        y = _mm_sub_ps(py, _mm_mul_ps(sy, z));
    };
    __m128 ax, ay, az, bx, by, bz, cx, cy, cz;
    vertex(0, ax, ay, az);
    vertex(1, bx, by, bz);
    vertex(2, cx, cy, cz);
    __m128 u = _mm_sub_ps(_mm_mul_ps(cx, by), _mm_mul_ps(cy, bx));
    __m128 v = _mm_sub_ps(_mm_mul_ps(ax, cy), _mm_mul_ps(ay, cx));
    __m128 w = _mm_sub_ps(_mm_mul_ps(bx, ay), _mm_mul_ps(by, ax));
    const __m128 zero = _mm_setzero_ps();
    int zero_lanes = _mm_movemask_ps(_mm_or_ps(_mm_or_ps(_mm_cmpeq_ps(u, zero), _mm_cmpeq_ps(v, zero)),
                                               _mm_cmpeq_ps(w, zero)));
    __m128 negative = _mm_or_ps(_mm_or_ps(_mm_cmplt_ps(u, zero), _mm_cmplt_ps(v, zero)), _mm_cmplt_ps(w, zero));
    __m128 positive = _mm_or_ps(_mm_or_ps(_mm_cmpgt_ps(u, zero), _mm_cmpgt_ps(v, zero)), _mm_cmpgt_ps(w, zero));
    __m128 det = _mm_add_ps(_mm_add_ps(u, v), w);
    __m128 t_scaled = _mm_add_ps(_mm_add_ps(_mm_mul_ps(u, _mm_mul_ps(sz, az)), _mm_mul_ps(v, _mm_mul_ps(sz, bz))),
                                 _mm_mul_ps(w, _mm_mul_ps(sz, cz)));
    // t = t_scaled / det lies in (t_min, t_far): compare with the sign of det folded in.
    const __m128 sign_mask = _mm_set1_ps(-0.0f);
    __m128 det_sign = _mm_and_ps(det, sign_mask);
    __m128 abs_det = _mm_andnot_ps(sign_mask, det);
    __m128 t_signed = _mm_xor_ps(t_scaled, det_sign);
    __m128 valid = _mm_andnot_ps(_mm_and_ps(negative, positive), _mm_cmpneq_ps(det, zero));
    valid = _mm_and_ps(valid, _mm_cmpgt_ps(t_signed, _mm_mul_ps(_mm_set1_ps(r.t_min), abs_det)));
    valid = _mm_and_ps(valid, _mm_cmplt_ps(t_signed, _mm_mul_ps(_mm_set1_ps(t_far), abs_det)));
    int mask = _mm_movemask_ps(valid) & ~zero_lanes;
    bool found = false;
    if (mask) {
        __m128 inv_det = _mm_div_ps(_mm_set1_ps(1.0f), det);
        alignas(16) float t[4], bv[4], bw[4];
        _mm_store_ps(t, _mm_mul_ps(t_scaled, inv_det));
        _mm_store_ps(bv, _mm_mul_ps(v, inv_det));
        _mm_store_ps(bw, _mm_mul_ps(w, inv_det));
        while (mask) {
            int i = __builtin_ctz(static_cast<unsigned>(mask));
            mask &= mask - 1;
            if (t[i] < t_far) {
                t_far = t[i];
                *prim = tri.prim[i];
                *b1 = bv[i];
                *b2 = bw[i];
                found = true;
            }
        }
    }
    while (zero_lanes) {
        int i = __builtin_ctz(static_cast<unsigned>(zero_lanes));
        zero_lanes &= zero_lanes - 1;
        found |= intersect_lane(tri, i, ray, t_far, prim, b1, b2);
    }
    return found;
#else
    bool found = false;
    for (int i = 0; i < 4; ++i) found |= intersect_lane(tri, i, ray, t_far, prim, b1, b2);
    (void)r;
    return found;
#endif
}

}  // namespace lucent
