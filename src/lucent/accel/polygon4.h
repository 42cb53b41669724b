// SPDX-License-Identifier: MIT
// Four polygons packed for SIMD: the plane hit of all four at once, with exactly the scalar
// intersect(Polygon)'s arithmetic, then the crossings test of the outlines on all four lanes
// (the same arithmetic again), or for angle sums and long outlines the scalar outline test of
// each lane whose plane the ray meets nearer than the best hit so far.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "lucent/accel/packet.h"
#include "lucent/geometry/polygon.h"

namespace lucent {

/// The most corners a packet's outlines are tested with in SIMD; longer ones take the scalar
/// test, lane by lane.
inline constexpr uint32_t kMaxPacketCorners = 16;

/// Four polygons' planes as [component][lane], and their outlines: unused lanes are NaN, prim
/// kInvalidPrim. prim indexes `polygons`, whose vertices are in `vertices` (the scene's arrays,
/// which outlive the tree). Where every lane uses the crossings test and no outline has more
/// than kMaxPacketCorners corners, `outline` holds the outlines in the planes their polygons
/// project to, as [corner][u, v][lane] (shorter ones repeat their last corner, which adds edges
/// of no length that cross nothing), and the crossings test runs on all lanes at once.
struct alignas(16) Polygon4 {
    float normal[3][4];
    float d[4];
    uint32_t prim[4];
    /// All bits set in row k for the lanes whose polygon drops axis k (x or y; a lane in
    /// neither row drops z).
    uint32_t drop[2][4];
    const float* outline = nullptr;
    uint32_t corners = 0;  ///< Of `outline`; 0 for the scalar test.
    const Polygon* polygons = nullptr;
    const Point3f* vertices = nullptr;
};

/// Writes `polygon` (number `index` of its array) into a lane, or with nullptr marks the lane
/// unused. The packet's arrays (polygons, vertices) and its outline come once it is full.
inline void set_lane(Polygon4& p, int lane, const Polygon* polygon, uint32_t index) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int k = 0; k < 3; ++k) p.normal[k][lane] = polygon ? polygon->normal[k] : nan;
    p.d[lane] = polygon ? polygon->d : nan;
    p.prim[lane] = polygon ? index : kInvalidPrim;
    for (int k = 0; k < 2; ++k)
        p.drop[k][lane] = polygon && polygon->drop_axis == k ? 0xFFFFFFFFu : 0;
}

/// Appends the packet's outline block to `outlines` and returns its offset there, setting
/// p.corners; or leaves p.corners 0 (the scalar test) and returns 0 where a lane uses the angle
/// sum or an outline is longer than kMaxPacketCorners. p.polygons and p.vertices must be set.
/// The caller points p.outline at outlines.data() + offset once every block is in.
template <typename Floats>
size_t add_outline(Polygon4& p, Floats& outlines) {
    p.corners = 0;
    uint32_t corners = 0;
    for (int lane = 0; lane < 4; ++lane) {
        if (p.prim[lane] == kInvalidPrim) continue;
        const Polygon& polygon = p.polygons[p.prim[lane]];
        if (polygon.test != PolygonTest::Crossings || polygon.count > kMaxPacketCorners) return 0;
        corners = std::max(corners, polygon.count);
    }
    size_t offset = outlines.size();
    outlines.resize(offset + size_t(corners) * 8, std::numeric_limits<float>::quiet_NaN());
    for (int lane = 0; lane < 4; ++lane) {
        if (p.prim[lane] == kInvalidPrim) continue;
        const Polygon& polygon = p.polygons[p.prim[lane]];
        int iu = (polygon.drop_axis + 1) % 3, iv = (polygon.drop_axis + 2) % 3;
        for (uint32_t k = 0; k < corners; ++k) {
            const Point3f& v = p.vertices[polygon.first + std::min(k, polygon.count - 1)];
            outlines[offset + k * 8 + lane] = v[iu];
            outlines[offset + k * 8 + 4 + lane] = v[iv];
        }
    }
    p.corners = corners;
    return offset;
}

#if defined(__SSE2__)
/// The lanes of `candidates` whose hit points (at ts) lie inside their outlines: contains_2d's
/// arithmetic on all four lanes, edge by edge (the parity of the crossings does not depend on
/// their order).
LUCENT_ALWAYS_INLINE int outline_crossings(const Polygon4& p, const Ray& ray, __m128 th,
                                           int candidates) {
    // The hit point, ray.at(t), and its two coordinates in each lane's projection.
    __m128 px = _mm_add_ps(_mm_set1_ps(ray.o.x), _mm_mul_ps(_mm_set1_ps(ray.d.x), th));
    __m128 py = _mm_add_ps(_mm_set1_ps(ray.o.y), _mm_mul_ps(_mm_set1_ps(ray.d.y), th));
    __m128 pz = _mm_add_ps(_mm_set1_ps(ray.o.z), _mm_mul_ps(_mm_set1_ps(ray.d.z), th));
    const __m128 drop_x = _mm_load_ps(reinterpret_cast<const float*>(p.drop[0]));
    const __m128 drop_y = _mm_load_ps(reinterpret_cast<const float*>(p.drop[1]));
    using L = Lanes<4>;  // L::select(mask, a, b): a where the mask is set, else b
    // The coordinate of each lane's polygon that drops x, y or z.
    auto pick = [&](__m128 if_x, __m128 if_y, __m128 if_z) {
        return L::select(drop_x, if_x, L::select(drop_y, if_y, if_z));
    };
    const __m128 u = pick(py, pz, px), v = pick(pz, px, py);
    const float* corner = p.outline;
    __m128 uj = _mm_load_ps(corner + (p.corners - 1) * 8);
    __m128 vj = _mm_load_ps(corner + (p.corners - 1) * 8 + 4);
    __m128 above_j = _mm_cmpgt_ps(vj, v);
    __m128 inside = _mm_setzero_ps();
    for (uint32_t k = 0; k < p.corners; ++k, corner += 8) {
        __m128 ui = _mm_load_ps(corner), vi = _mm_load_ps(corner + 4);
        __m128 above_i = _mm_cmpgt_ps(vi, v);
        __m128 straddles = _mm_xor_ps(above_i, above_j);
        if (_mm_movemask_ps(straddles) != 0) {
            // From the lower end, as contains_2d: (v - v0) * (u1 - u0) / (v1 - v0) + u0.
            __m128 swap = _mm_cmpgt_ps(vi, vj);
            __m128 u0 = L::select(swap, uj, ui), v0 = L::select(swap, vj, vi);
            __m128 u1 = L::select(swap, ui, uj), v1 = L::select(swap, vi, vj);
            __m128 cross_u = _mm_add_ps(
                u0, _mm_div_ps(_mm_mul_ps(_mm_sub_ps(v, v0), _mm_sub_ps(u1, u0)),
                               _mm_sub_ps(v1, v0)));
            inside = _mm_xor_ps(inside, _mm_and_ps(straddles, _mm_cmplt_ps(u, cross_u)));
        }
        uj = ui;
        vj = vi;
        above_j = above_i;
    }
    return candidates & _mm_movemask_ps(inside);
}
#endif

/// Closest hit among the four polygons with t in (t_min, t_far); lowers t_far. Of polygons hit
/// at the same t the lowest prim wins (take_closest's rule).
LUCENT_ALWAYS_INLINE bool intersect(const Polygon4& p, const Ray& ray, float& t_far,
                                    uint32_t* prim) {
    alignas(16) float ts[4];
    int mask = 0;
#if defined(__SSE2__)
    __m128 n[3];
    load3(p.normal, n);
    const __m128 d[3] = {_mm_set1_ps(ray.d.x), _mm_set1_ps(ray.d.y), _mm_set1_ps(ray.d.z)};
    const __m128 o[3] = {_mm_set1_ps(ray.o.x), _mm_set1_ps(ray.o.y), _mm_set1_ps(ray.o.z)};
    __m128 denom = dot3(n, d);
    // -(dot(n, o) + d) / denom, negated exactly as the scalar code does.
    __m128 numer = _mm_xor_ps(_mm_add_ps(dot3(n, o), _mm_load_ps(p.d)), _mm_set1_ps(-0.0f));
    __m128 th = _mm_div_ps(numer, denom);
    // Up to t_far inclusive: take_closest settles a polygon at exactly t_far (a tie).
    __m128 ok = _mm_and_ps(_mm_cmpneq_ps(denom, _mm_setzero_ps()),
                           _mm_and_ps(_mm_cmpgt_ps(th, _mm_set1_ps(ray.t_min)),
                                      _mm_cmple_ps(th, _mm_set1_ps(t_far))));
    mask = _mm_movemask_ps(ok);
    if (mask == 0) return false;
    _mm_store_ps(ts, th);
    if (p.corners != 0) {
        mask = outline_crossings(p, ray, th, mask);
    } else {
        // Angle sums or long outlines: the scalar outline test of each lane whose plane is hit.
        for (int rest = mask; rest; rest &= rest - 1) {
            const int i = __builtin_ctz(static_cast<unsigned>(rest));
            if (!contains(p.polygons[p.prim[i]], p.vertices, ray.at(ts[i]))) mask &= ~(1 << i);
        }
    }
#else
    // Without SSE: the scalar test, lane by lane, up to the float after t_far (for a tie).
    for (int i = 0; i < 4; ++i)
        if (p.prim[i] != kInvalidPrim &&
            lucent::intersect(p.polygons[p.prim[i]], p.vertices, ray,
                              std::nextafter(t_far, kInfinity), &ts[i]))
            mask |= 1 << i;
#endif
    return mask != 0 && take_closest(mask, ts, p.prim, t_far, prim);
}

}  // namespace lucent
