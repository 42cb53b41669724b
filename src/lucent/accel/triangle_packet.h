// SPDX-License-Identifier: MIT
// Four, eight or sixteen triangles packed for SIMD (Embree's TriangleM idea), tested with the
// same watertight algorithm as the scalar intersect_triangle, operation for operation, so both give
// the same t.
#pragma once

#include <cstdint>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "lucent/accel/packet.h"
#include "lucent/core/ray.h"
#include "lucent/geometry/triangle.h"

namespace lucent {

/// Vertices of W triangles (4, 8 or 16) as [vertex][axis][lane]; unused lanes are degenerate
/// (never hit). Triangle4 is tested with SSE, Triangle8 with AVX and Triangle16 with AVX-512
/// where the build has them; a wider packet than the build's falls back to the scalar test.
template <int W>
struct alignas(4 * W) TrianglePacket {
    float v[3][3][W];
    uint32_t prim[W];  ///< Triangle index within its mesh; kInvalidPrim for unused lanes.
};
using Triangle4 = TrianglePacket<4>;
using Triangle8 = TrianglePacket<8>;
using Triangle16 = TrianglePacket<16>;

/// The packet the meshes' trees use, the widest the build's instructions test at once: sixteen
/// lanes with AVX-512, eight with AVX, four with SSE (measured on the bunny and a million
/// triangles with lucent-bench: each width was faster than the one below; docs/performance.md).
#if defined(__AVX512F__) && defined(__AVX512DQ__)
inline constexpr int kTriangleLanes = 16;
#elif defined(__AVX__)
inline constexpr int kTriangleLanes = 8;
#else
inline constexpr int kTriangleLanes = 4;
#endif
using MeshPacket = TrianglePacket<kTriangleLanes>;

/// Per-ray constants of the watertight test: the permutation and shear (Woop et al. 2013).
/// The origin stays in the Ray: copied here, its y and z were read in one 8-byte load just
/// after the two 4-byte stores that made them, which waits for the stores to retire.
struct ShearedRay {
    int kx, ky, kz;
    float sx, sy, sz;
    float t_min;

    ShearedRay() = default;
    // Always inlined: out of line, shadow rays spent 3% of a render of SPD's balls calling it.
    LUCENT_ALWAYS_INLINE explicit ShearedRay(const Ray& ray) : t_min(ray.t_min) {
        float ax = std::fabs(ray.d.x), ay = std::fabs(ray.d.y), az = std::fabs(ray.d.z);
        kz = (ax > ay && ax > az) ? 0 : (ay > az ? 1 : 2);
        kx = (kz + 1) % 3;
        ky = (kx + 1) % 3;
        if (ray.d[kz] < 0) std::swap(kx, ky);
        sx = ray.d[kx] / ray.d[kz];
        sy = ray.d[ky] / ray.d[kz];
        sz = 1.0f / ray.d[kz];
    }
};

/// A ray's ShearedRay, made when a triangle leaf first needs it: a ray that reaches none (most
/// camera rays that miss a mesh's box) never pays for its three divisions.
class LazyShearedRay {
public:
    explicit LazyShearedRay(const Ray& ray) : m_ray(&ray) {}
    LUCENT_ALWAYS_INLINE const ShearedRay& get() {
        if (!m_made) {
            m_sheared = ShearedRay(*m_ray);
            m_made = true;
        }
        return m_sheared;
    }

private:
    const Ray* m_ray;
    ShearedRay m_sheared;
    bool m_made = false;
};

/// One lane through the scalar test (which falls back to double precision on a zero edge), up
/// to t_far inclusive; take_closest_lane's rule decides.
template <int W>
inline bool intersect_lane(const TrianglePacket<W>& tri, int i, const Ray& ray, float& t_far,
                           uint32_t* prim, float* b1, float* b2) {
    if (tri.prim[i] == kInvalidPrim) return false;
    Point3f p[3];
    for (int k = 0; k < 3; ++k) p[k] = Point3f(tri.v[k][0][i], tri.v[k][1][i], tri.v[k][2][i]);
    float t, c1, c2;
    if (!intersect_triangle(p[0], p[1], p[2], ray, triangle_t_bound(t_far), &t, &c1, &c2) ||
        take_closest_lane(1, &t, &tri.prim[i], t_far, prim) < 0)
        return false;
    *b1 = c1;
    *b2 = c2;
    return true;
}

/// Closest hit among the packet's triangles with t in (t_min, t_far), or at t_far with a prim
/// below *prim (take_closest_lane's rule: of triangles hit at the same t the lowest index wins,
/// in any order of leaves); lowers t_far and reports the lane's prim and barycentrics. The
/// zero-edge case falls back to the scalar test, which recomputes in double precision exactly
/// as intersect_triangle does.
template <int W>
LUCENT_ALWAYS_INLINE bool intersect(const TrianglePacket<W>& tri, const ShearedRay& r,
                                    const Ray& ray, float& t_far, uint32_t* prim, float* b1,
                                    float* b2) {
#if defined(__SSE2__)
    if constexpr (W == 4 || kTriangleLanes >= W) {
        using L = Lanes<W>;
        using V = typename L::V;
        const V ox = L::set1(ray.o[r.kx]), oy = L::set1(ray.o[r.ky]);
        const V oz = L::set1(ray.o[r.kz]);
        const V sx = L::set1(r.sx), sy = L::set1(r.sy), sz = L::set1(r.sz);
        auto vertex = [&](int k, V& x, V& y, V& z) {
            V px = L::sub(L::load(tri.v[k][r.kx]), ox);
            V py = L::sub(L::load(tri.v[k][r.ky]), oy);
            z = L::sub(L::load(tri.v[k][r.kz]), oz);
            x = L::sub(px, L::mul(sx, z));
            y = L::sub(py, L::mul(sy, z));
        };
        V ax, ay, az, bx, by, bz, cx, cy, cz;
        vertex(0, ax, ay, az);
        vertex(1, bx, by, bz);
        vertex(2, cx, cy, cz);
        V u = L::sub(L::mul(cx, by), L::mul(cy, bx));
        V v = L::sub(L::mul(ax, cy), L::mul(ay, cx));
        V w = L::sub(L::mul(bx, ay), L::mul(by, ax));
        const V zero = L::zero();
        using M = typename L::M;
        int zero_lanes =
            L::bits(L::mor(L::mor(L::meq(u, zero), L::meq(v, zero)), L::meq(w, zero)));
        M negative = L::mor(L::mor(L::mlt(u, zero), L::mlt(v, zero)), L::mlt(w, zero));
        M positive = L::mor(L::mor(L::mgt(u, zero), L::mgt(v, zero)), L::mgt(w, zero));
        V det = L::add(L::add(u, v), w);
        V t_scaled = L::add(L::add(L::mul(u, L::mul(sz, az)), L::mul(v, L::mul(sz, bz))),
                            L::mul(w, L::mul(sz, cz)));
        // t = t_scaled / det lies in (t_min, t_far): compare with the sign of det folded in.
        const V sign_mask = L::set1(-0.0f);
        V det_sign = L::bit_and(det, sign_mask);
        V abs_det = L::and_not(sign_mask, det);
        V t_signed = L::bit_xor(t_scaled, det_sign);
        M valid = L::mandnot(L::mand(negative, positive), L::mne(det, zero));
        valid = L::mand(valid, L::mgt(t_signed, L::mul(L::set1(r.t_min), abs_det)));
        valid = L::mand(valid,
                        L::mlt(t_signed, L::mul(L::set1(triangle_t_bound(t_far)), abs_det)));
        int mask = L::bits(valid) & ~zero_lanes;
        bool found = false;
        if (mask) {
            V inv_det = L::div(L::set1(1.0f), det);
            alignas(64) float t[W], bv[W], bw[W];
            L::store(t, L::mul(t_scaled, inv_det));
            L::store(bv, L::mul(v, inv_det));
            L::store(bw, L::mul(w, inv_det));
            if (int i = take_closest_lane(mask, t, tri.prim, t_far, prim); i >= 0) {
                *b1 = bv[i];
                *b2 = bw[i];
                found = true;
            }
        }
        while (zero_lanes) {
            int i = __builtin_ctz(static_cast<unsigned>(zero_lanes));
            zero_lanes &= zero_lanes - 1;
            found |= intersect_lane(tri, i, ray, t_far, prim, b1, b2);
        }
        return found;
    }
#endif
    bool found = false;
    for (int i = 0; i < W; ++i) found |= intersect_lane(tri, i, ray, t_far, prim, b1, b2);
    (void)r;
    return found;
}

}  // namespace lucent
