// SPDX-License-Identifier: MIT
// Four cones (and cylinders) packed for SIMD, tested with exactly the scalar intersect(Cone)'s
// arithmetic, lane by lane and in the same order of operations, so the BVH, a brute-force scan
// and the images before packing agree to the bit.
#pragma once

#include <cstdint>
#include <limits>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "lucent/accel/packet.h"
#include "lucent/geometry/cone.h"

namespace lucent {

/// Frames and profiles of four cones as [component][lane]; unused lanes are NaN throughout (every
/// test fails on NaN) with prim kInvalidPrim.
struct alignas(16) Cone4 {
    float base[3][4];
    float u[3][4], v[3][4], w[3][4];
    float height[4], base_radius[4], slope[4];
    uint32_t prim[4];
};

/// Cone `i` of the packet, as the scalar test takes it.
inline Cone cone_lane(const Cone4& c, int i) {
    Cone cone;
    cone.base = Point3f(c.base[0][i], c.base[1][i], c.base[2][i]);
    cone.u = Vector3f(c.u[0][i], c.u[1][i], c.u[2][i]);
    cone.v = Vector3f(c.v[0][i], c.v[1][i], c.v[2][i]);
    cone.w = Vector3f(c.w[0][i], c.w[1][i], c.w[2][i]);
    cone.height = c.height[i];
    cone.base_radius = c.base_radius[i];
    cone.slope = c.slope[i];
    return cone;
}

/// Writes `cone` into a lane, or with nullptr marks the lane unused.
inline void set_lane(Cone4& p, int lane, const Cone* cone) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int k = 0; k < 3; ++k) {
        p.base[k][lane] = cone ? cone->base[k] : nan;
        p.u[k][lane] = cone ? cone->u[k] : nan;
        p.v[k][lane] = cone ? cone->v[k] : nan;
        p.w[k][lane] = cone ? cone->w[k] : nan;
    }
    p.height[lane] = cone ? cone->height : nan;
    p.base_radius[lane] = cone ? cone->base_radius : nan;
    p.slope[lane] = cone ? cone->slope : nan;
}

/// Lane i through the scalar test.
inline bool scalar_lane(const Cone4& c, int i, const Ray& ray, float& t_far, uint32_t* prim) {
    float t;
    if (c.prim[i] == kInvalidPrim || !lucent::intersect(cone_lane(c, i), ray, t_far, &t)) return false;
    t_far = t;
    *prim = c.prim[i];
    return true;
}

/// Closest hit among the four cones with t in (t_min, t_far); lowers t_far. A lane whose ray runs
/// nearly parallel to its surface (|a| < 1e-12, the scalar test's linear case) goes through the
/// scalar test.
LUCENT_ALWAYS_INLINE bool intersect(const Cone4& c, const Ray& ray, float& t_far, uint32_t* prim) {
#if defined(__SSE2__)
    __m128 base[3], u[3], v[3], w[3];
    load3(c.base, base);
    load3(c.u, u);
    load3(c.v, v);
    load3(c.w, w);
    const __m128 f[3] = {_mm_sub_ps(_mm_set1_ps(ray.o.x), base[0]),
                         _mm_sub_ps(_mm_set1_ps(ray.o.y), base[1]),
                         _mm_sub_ps(_mm_set1_ps(ray.o.z), base[2])};
    const __m128 d[3] = {_mm_set1_ps(ray.d.x), _mm_set1_ps(ray.d.y), _mm_set1_ps(ray.d.z)};
    __m128 ox = dot3(f, u), oy = dot3(f, v), oz = dot3(f, w);
    __m128 dx = dot3(d, u), dy = dot3(d, v), dz = dot3(d, w);
    __m128 k = _mm_load_ps(c.slope), r0 = _mm_load_ps(c.base_radius);
    __m128 r_o = _mm_add_ps(r0, _mm_mul_ps(k, oz));
    __m128 a = _mm_sub_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)),
                          _mm_mul_ps(_mm_mul_ps(_mm_mul_ps(k, k), dz), dz));
    __m128 b = _mm_mul_ps(_mm_set1_ps(2.0f),
                          _mm_sub_ps(_mm_add_ps(_mm_mul_ps(ox, dx), _mm_mul_ps(oy, dy)),
                                     _mm_mul_ps(_mm_mul_ps(k, dz), r_o)));
    __m128 cc = _mm_sub_ps(_mm_add_ps(_mm_mul_ps(ox, ox), _mm_mul_ps(oy, oy)), _mm_mul_ps(r_o, r_o));
    const __m128 sign_mask = _mm_set1_ps(-0.0f), zero = _mm_setzero_ps();
    int linear = _mm_movemask_ps(_mm_cmplt_ps(_mm_andnot_ps(sign_mask, a), _mm_set1_ps(1e-12f)));
    __m128 disc = _mm_sub_ps(_mm_mul_ps(b, b), _mm_mul_ps(_mm_mul_ps(_mm_set1_ps(4.0f), a), cc));
    __m128 valid = _mm_cmpge_ps(disc, zero);
    int mask = 0;
    alignas(16) float ts[4];
    if (_mm_movemask_ps(valid) & ~linear) {
        __m128 root = _mm_sqrt_ps(_mm_max_ps(disc, zero));
        __m128 q = _mm_mul_ps(_mm_set1_ps(-0.5f),
                              _mm_add_ps(b, _mm_or_ps(root, _mm_and_ps(b, sign_mask))));
        __m128 t0 = _mm_div_ps(q, a);
        __m128 q_zero = _mm_cmpeq_ps(q, zero);
        __m128 t1 = Lanes<4>::select(q_zero, t0, _mm_div_ps(cc, q));
        __m128 near = _mm_min_ps(t1, t0), far = _mm_max_ps(t1, t0);
        const __m128 t_min = _mm_set1_ps(ray.t_min), t_max = _mm_set1_ps(t_far);
        __m128 height = _mm_load_ps(c.height);
        // A root counts inside (t_min, t_far), between the discs and on the nappe of
        // non-negative radius; the comparisons are the scalar code's, negated alike.
        auto accepted = [&](__m128 t) {
            __m128 z = _mm_add_ps(oz, _mm_mul_ps(t, dz));
            __m128 outside = _mm_or_ps(_mm_or_ps(_mm_cmplt_ps(z, zero), _mm_cmpgt_ps(z, height)),
                                       _mm_cmplt_ps(_mm_add_ps(r0, _mm_mul_ps(k, z)), zero));
            __m128 in_range = _mm_and_ps(_mm_cmpgt_ps(t, t_min), _mm_cmplt_ps(t, t_max));
            return _mm_andnot_ps(outside, in_range);
        };
        __m128 near_ok = accepted(near), far_ok = accepted(far);
        _mm_store_ps(ts, Lanes<4>::select(near_ok, near, far));
        mask = _mm_movemask_ps(_mm_and_ps(valid, _mm_or_ps(near_ok, far_ok))) & ~linear;
    }
    bool found = take_closest(mask, ts, c.prim, t_far, prim);
    while (linear) {
        int i = __builtin_ctz(static_cast<unsigned>(linear));
        linear &= linear - 1;
        found |= scalar_lane(c, i, ray, t_far, prim);
    }
    return found;
#else
    bool found = false;
    for (int i = 0; i < 4; ++i) found |= scalar_lane(c, i, ray, t_far, prim);
    return found;
#endif
}

}  // namespace lucent
