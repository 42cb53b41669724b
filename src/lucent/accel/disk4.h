// SPDX-License-Identifier: MIT
// Four disks (and rings) packed for SIMD, tested with exactly the scalar intersect(Disk)'s
// arithmetic, lane by lane, so the BVH, a brute-force scan and the images agree to the bit.
#pragma once

#include <cstdint>
#include <limits>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "lucent/accel/packet.h"
#include "lucent/geometry/disk.h"

namespace lucent {

/// Four disks as [component][lane]; unused lanes are NaN throughout, prim kInvalidPrim.
struct alignas(16) Disk4 {
    float center[3][4], normal[3][4], u[3][4], v[3][4];
    float radius[4], inner_radius[4];
    uint32_t prim[4];
};

/// Writes `disk` into a lane, or with nullptr marks the lane unused.
inline void set_lane(Disk4& p, int lane, const Disk* disk) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int k = 0; k < 3; ++k) {
        p.center[k][lane] = disk ? disk->center[k] : nan;
        p.normal[k][lane] = disk ? disk->normal[k] : nan;
        p.u[k][lane] = disk ? disk->u[k] : nan;
        p.v[k][lane] = disk ? disk->v[k] : nan;
    }
    p.radius[lane] = disk ? disk->radius : nan;
    p.inner_radius[lane] = disk ? disk->inner_radius : nan;
}

/// Closest hit among the four disks with t in (t_min, t_far); lowers t_far.
LUCENT_ALWAYS_INLINE bool intersect(const Disk4& p, const Ray& ray, float& t_far, uint32_t* prim) {
#if defined(__SSE2__)
    __m128 c[3], n[3], u[3], v[3];
    load3(p.center, c);
    load3(p.normal, n);
    load3(p.u, u);
    load3(p.v, v);
    const __m128 d[3] = {_mm_set1_ps(ray.d.x), _mm_set1_ps(ray.d.y), _mm_set1_ps(ray.d.z)};
    const __m128 to_center[3] = {_mm_sub_ps(c[0], _mm_set1_ps(ray.o.x)),
                                 _mm_sub_ps(c[1], _mm_set1_ps(ray.o.y)),
                                 _mm_sub_ps(c[2], _mm_set1_ps(ray.o.z))};
    __m128 denom = dot3(n, d);
    __m128 th = _mm_div_ps(dot3(n, to_center), denom);
    __m128 ok = _mm_and_ps(_mm_cmpneq_ps(denom, _mm_setzero_ps()),
                           _mm_and_ps(_mm_cmpgt_ps(th, _mm_set1_ps(ray.t_min)),
                                      _mm_cmplt_ps(th, _mm_set1_ps(t_far))));
    if (_mm_movemask_ps(ok) == 0) return false;
    const __m128 f[3] = {_mm_sub_ps(_mm_mul_ps(d[0], th), to_center[0]),
                         _mm_sub_ps(_mm_mul_ps(d[1], th), to_center[1]),
                         _mm_sub_ps(_mm_mul_ps(d[2], th), to_center[2])};
    __m128 x = dot3(f, u), y = dot3(f, v);
    __m128 r2 = _mm_add_ps(_mm_mul_ps(x, x), _mm_mul_ps(y, y));
    __m128 radius = _mm_load_ps(p.radius), inner = _mm_load_ps(p.inner_radius);
    __m128 off = _mm_or_ps(_mm_cmpgt_ps(r2, _mm_mul_ps(radius, radius)),
                           _mm_cmplt_ps(r2, _mm_mul_ps(inner, inner)));
    int mask = _mm_movemask_ps(_mm_andnot_ps(off, ok));
    alignas(16) float ts[4];
    _mm_store_ps(ts, th);
    return take_closest(mask, ts, p.prim, t_far, prim);
#else
    // Without SSE: the scalar test, lane by lane.
    alignas(16) float ts[4];
    int mask = 0;
    for (int i = 0; i < 4; ++i) {
        if (p.prim[i] == kInvalidPrim) continue;
        Disk disk;
        disk.center = Point3f(p.center[0][i], p.center[1][i], p.center[2][i]);
        disk.normal = Normal3f(p.normal[0][i], p.normal[1][i], p.normal[2][i]);
        disk.u = Vector3f(p.u[0][i], p.u[1][i], p.u[2][i]);
        disk.v = Vector3f(p.v[0][i], p.v[1][i], p.v[2][i]);
        disk.radius = p.radius[i];
        disk.inner_radius = p.inner_radius[i];
        if (lucent::intersect(disk, ray, t_far, &ts[i])) mask |= 1 << i;
    }
    return take_closest(mask, ts, p.prim, t_far, prim);
#endif
}

}  // namespace lucent
