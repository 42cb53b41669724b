// SPDX-License-Identifier: MIT
// Four, eight or sixteen spheres packed for SIMD (SSE, AVX, AVX-512), still or moving, tested
// with exactly the scalar intersect(Sphere)'s (and sphere_at's) arithmetic, lane by lane, so that
// the BVH and a brute-force scan agree to the bit.
#pragma once

#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "lucent/accel/packet.h"
#include "lucent/geometry/sphere.h"

namespace lucent {

/// Centres and radii of W spheres as [component][lane]; unused lanes have NaN centres (the
/// discriminant test fails on NaN) and prim kInvalidPrim.
template <int W>
struct alignas(4 * W) SpherePacket {
    static constexpr int kLanes = W;
    static constexpr bool kSpheres = true;  ///< Tested by the sphere packets' intersect.
    float c[3][W];
    float r[W];
    uint32_t prim[W];
};
using Sphere4 = SpherePacket<4>;
using Sphere8 = SpherePacket<8>;
using Sphere16 = SpherePacket<16>;

/// The packet of the spheres' tree: sixteen lanes with AVX-512, eight with AVX (one test where
/// Sphere4 takes two; measured on SPD's balls, docs/performance.md), else four. Sixteen lanes
/// against eight, in leaves of 48 spheres (lucent-bench, two rounds): on SPD's shells camera rays
/// 1.10x, shadow 1.42x and diffuse 1.35x as fast; on balls 1.00x to 1.03x.
#if defined(__AVX512F__) && defined(__AVX512DQ__)
inline constexpr int kSphereLanes = 16;
#elif defined(__AVX__)
inline constexpr int kSphereLanes = 8;
#else
inline constexpr int kSphereLanes = 4;
#endif
using TreeSpheres = SpherePacket<kSphereLanes>;

/// W moving spheres: the centres at time 0 and at time 1 ([component][lane]) and the radii;
/// unused lanes as in SpherePacket. Tested at the ray's time, with sphere_at's arithmetic.
template <int W>
struct alignas(4 * W) MovingSpherePacket {
    static constexpr int kLanes = W;
    static constexpr bool kSpheres = true;
    float c0[3][W], c1[3][W];
    float r[W];
    uint32_t prim[W];
};
using TreeMovingSpheres = MovingSpherePacket<kSphereLanes>;

/// Lane i's sphere where it is at `time` (a still one is where it is).
template <int W>
inline Sphere lane_sphere(const SpherePacket<W>& s, int i, float) {
    return Sphere{Point3f(s.c[0][i], s.c[1][i], s.c[2][i]), s.r[i], 0, false};
}
template <int W>
inline Sphere lane_sphere(const MovingSpherePacket<W>& s, int i, float time) {
    return sphere_at(MovingSphere{Point3f(s.c0[0][i], s.c0[1][i], s.c0[2][i]),
                                  Point3f(s.c1[0][i], s.c1[1][i], s.c1[2][i]), s.r[i], 0, false},
                     time);
}

/// The scalar test of lane i (intersect(Sphere), or intersect(MovingSphere) at the ray's time),
/// the reference the SIMD test follows.
template <typename Packet>
    requires Packet::kSpheres
inline bool intersect_sphere_lane(const Packet& s, int i, const Ray& ray, float& t_far,
                                  uint32_t* prim) {
    if (s.prim[i] == kInvalidPrim) return false;
    // Up to the float after t_far, for a hit at exactly t_far (a tie: take_closest's rule).
    float t;
    if (!lucent::intersect(lane_sphere(s, i, ray.time), ray, std::nextafter(t_far, kInfinity),
                           &t))
        return false;
    if (!(t < t_far || (t == t_far && s.prim[i] < *prim))) return false;
    t_far = t;
    *prim = s.prim[i];
    return true;
}

#if defined(__SSE2__)
/// The two roots of each lane's quadratic with the scalar intersect(Sphere)'s arithmetic: q,
/// and c, whose quotient c / q is the other; valid marks the lanes whose discriminant is not
/// negative. Lane masks are M (mask registers at sixteen lanes).
template <int W>
struct SphereRoots {
    typename Lanes<W>::V q, c;
    typename Lanes<W>::M valid;
};

/// SphereRoots of the centres (cx, cy, cz) and radii already in lanes; false where no lane's
/// discriminant is positive or zero (the roots are then not made).
template <int W>
LUCENT_ALWAYS_INLINE bool sphere_roots(typename Lanes<W>::V cx, typename Lanes<W>::V cy,
                                       typename Lanes<W>::V cz, typename Lanes<W>::V radius,
                                       const Ray& ray, SphereRoots<W>* roots) {
    using L = Lanes<W>;
    using V = typename L::V;
    const V dx = L::set1(ray.d.x), dy = L::set1(ray.d.y), dz = L::set1(ray.d.z);
    V fx = L::sub(L::set1(ray.o.x), cx);
    V fy = L::sub(L::set1(ray.o.y), cy);
    V fz = L::sub(L::set1(ray.o.z), cz);
    // Dot products summed in the scalar code's order: (x x' + y y') + z z'.
    auto dot = [](V ax, V ay, V az, V bx, V by, V bz) {
        return L::add(L::add(L::mul(ax, bx), L::mul(ay, by)), L::mul(az, bz));
    };
    const V sign_mask = L::set1(-0.0f);
    V b = L::bit_xor(dot(fx, fy, fz, dx, dy, dz), sign_mask);  // -dot(f, d)
    V px = L::add(fx, L::mul(dx, b));
    V py = L::add(fy, L::mul(dy, b));
    V pz = L::add(fz, L::mul(dz, b));
    V r2 = L::mul(radius, radius);
    V disc = L::sub(r2, dot(px, py, pz, px, py, pz));
    const V zero = L::zero();
    roots->valid = L::mge(disc, zero);
    if (L::bits(roots->valid) == 0) return false;
    roots->c = L::sub(dot(fx, fy, fz, fx, fy, fz), r2);
    V root = L::sqrt(L::max(disc, zero));
    roots->q = L::add(b, L::bit_or(L::and_not(sign_mask, root), L::bit_and(b, sign_mask)));
    return true;
}

/// c / q, or 0 where q == 0: the root that needs the division.
template <int W>
LUCENT_ALWAYS_INLINE typename Lanes<W>::V quotient_root(const SphereRoots<W>& roots) {
    using L = Lanes<W>;
    return L::keep(L::mne(roots.q, L::zero()), L::div(roots.c, roots.q));
}

/// Lanes whose t lies in (t_min, t_far], t_far inclusive as take_closest settles ties.
template <int W>
LUCENT_ALWAYS_INLINE typename Lanes<W>::M in_range(typename Lanes<W>::V t, float t_min,
                                                   float t_far) {
    using L = Lanes<W>;
    return L::mand(L::mgt(t, L::set1(t_min)), L::mle(t, L::set1(t_far)));
}

/// The SIMD sphere test on centres (cx, cy, cz) and radii already in lanes: the scalar
/// intersect(Sphere)'s arithmetic, then take_closest.
template <int W>
LUCENT_ALWAYS_INLINE bool intersect_sphere_lanes(typename Lanes<W>::V cx, typename Lanes<W>::V cy,
                                                 typename Lanes<W>::V cz,
                                                 typename Lanes<W>::V radius,
                                                 const uint32_t* prims, const Ray& ray,
                                                 float& t_far, uint32_t* prim) {
    using L = Lanes<W>;
    using V = typename L::V;
    using M = typename L::M;
    SphereRoots<W> roots;
    if (!sphere_roots<W>(cx, cy, cz, radius, ray, &roots)) return false;
    V t0 = quotient_root(roots);
    V t1 = roots.q;
    V near = L::min(t0, t1), far = L::max(t0, t1);
    // Up to t_far inclusive: take_closest settles a root at exactly t_far (a tie).
    M near_ok = in_range<W>(near, ray.t_min, t_far);
    M far_ok = in_range<W>(far, ray.t_min, t_far);
    V t = L::select(near_ok, near, far);
    int mask = L::bits(L::mand(roots.valid, L::mor(near_ok, far_ok)));
    if (mask == 0) return false;
    alignas(64) float ts[W];
    L::store(ts, t);
    return take_closest(mask, ts, prims, t_far, prim);
}

/// Whether some lane's sphere has a root in (t_min, t_far), open at both ends: the answer of
/// the closest test from a prim of 0, whose tie rule takes no root at exactly t_far (the
/// any-hit test always asked it so). The root q, which needs no division, is asked first: a
/// shadow ray blocked by a sphere between its ends is answered by q alone.
template <int W>
LUCENT_ALWAYS_INLINE bool sphere_lanes_occlude(typename Lanes<W>::V cx, typename Lanes<W>::V cy,
                                               typename Lanes<W>::V cz,
                                               typename Lanes<W>::V radius, const Ray& ray,
                                               float t_far) {
    using L = Lanes<W>;
    using V = typename L::V;
    SphereRoots<W> roots;
    if (!sphere_roots<W>(cx, cy, cz, radius, ray, &roots)) return false;
    auto inside = [&](V t) {
        return L::mand(roots.valid,
                       L::mand(L::mgt(t, L::set1(ray.t_min)), L::mlt(t, L::set1(t_far))));
    };
    return L::bits(inside(roots.q)) || L::bits(inside(quotient_root(roots)));
}

/// The lanes' centres where they are at the ray's time, with sphere_at's arithmetic, (1 - t) a
/// + t b per coordinate, for moving ones.
template <int W>
LUCENT_ALWAYS_INLINE typename Lanes<W>::V lane_centres(const SpherePacket<W>& s, int k, float) {
    return Lanes<W>::load(s.c[k]);
}
template <int W>
LUCENT_ALWAYS_INLINE typename Lanes<W>::V lane_centres(const MovingSpherePacket<W>& s, int k,
                                                       float time) {
    using L = Lanes<W>;
    const float t = clamp(time, 0.0f, 1.0f);
    return L::add(L::mul(L::set1(1 - t), L::load(s.c0[k])), L::mul(L::set1(t), L::load(s.c1[k])));
}
#endif

/// Closest hit among the packet's spheres (still, or moving and where they are at the ray's
/// time) with t in (t_min, t_far), or at t_far with a prim below *prim (take_closest's rule for
/// ties); lowers t_far and sets *prim.
template <typename Packet>
    requires Packet::kSpheres
LUCENT_ALWAYS_INLINE bool intersect(const Packet& s, const Ray& ray, float& t_far,
                                    uint32_t* prim) {
    constexpr int W = Packet::kLanes;
#if defined(__SSE2__)
    if constexpr (W == 4 || kSphereLanes >= W) {
        return intersect_sphere_lanes<W>(lane_centres(s, 0, ray.time), lane_centres(s, 1, ray.time),
                                         lane_centres(s, 2, ray.time), Lanes<W>::load(s.r), s.prim,
                                         ray, t_far, prim);
    }
#endif
    bool found = false;
    for (int i = 0; i < W; ++i) found |= intersect_sphere_lane(s, i, ray, t_far, prim);
    return found;
}

/// Whether any of the packet's spheres has a root in (t_min, t_far): intersect's answer from a
/// prim of 0 (as the any-hit traversal asks it), for shadow rays, which need no t.
template <typename Packet>
    requires Packet::kSpheres
LUCENT_ALWAYS_INLINE bool occludes(const Packet& s, const Ray& ray, float t_far) {
    constexpr int W = Packet::kLanes;
#if defined(__SSE2__)
    if constexpr (W == 4 || kSphereLanes >= W) {
        return sphere_lanes_occlude<W>(lane_centres(s, 0, ray.time), lane_centres(s, 1, ray.time),
                                       lane_centres(s, 2, ray.time), Lanes<W>::load(s.r), ray,
                                       t_far);
    }
#endif
    uint32_t prim = 0;
    return intersect(s, ray, t_far, &prim);
}

}  // namespace lucent
