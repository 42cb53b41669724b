// SPDX-License-Identifier: MIT
// Watertight ray/triangle intersection (Woop, Benthin and Wald, JCGT 2013).
#pragma once

#include <cmath>
#include <cstdint>
#include <utility>

#include "lucent/core/ray.h"
#include "lucent/geometry/primitive.h"

namespace lucent {

/// Hit of the triangle (p0, p1, p2) within (ray.t_min, t_max). Watertight: a ray through an
/// edge or vertex shared by several triangles hits at least one of them, because the edge tests
/// of neighbours are exact negations after the shear (with double precision when a test is
/// zero). A ray exactly on the edge may hit both, at the same t.
inline bool intersect_triangle(const Point3f& p0, const Point3f& p1, const Point3f& p2,
                               const Ray& ray, float t_max, float* t, float* b1, float* b2) {
    // Permute so that z is the ray's dominant axis, keeping the winding.
    float ax = std::fabs(ray.d.x), ay = std::fabs(ray.d.y), az = std::fabs(ray.d.z);
    int kz = (ax > ay && ax > az) ? 0 : (ay > az ? 1 : 2);
    int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
    if (ray.d[kz] < 0) std::swap(kx, ky);
    float sx = ray.d[kx] / ray.d[kz], sy = ray.d[ky] / ray.d[kz], sz = 1.0f / ray.d[kz];

    Vector3f a = p0 - ray.o, b = p1 - ray.o, c = p2 - ray.o;
    float a_x = a[kx] - sx * a[kz], a_y = a[ky] - sy * a[kz];
    float b_x = b[kx] - sx * b[kz], b_y = b[ky] - sy * b[kz];
    float c_x = c[kx] - sx * c[kz], c_y = c[ky] - sy * c[kz];
    float u = c_x * b_y - c_y * b_x;
    float v = a_x * c_y - a_y * c_x;
    float w = b_x * a_y - b_y * a_x;
    if (u == 0 || v == 0 || w == 0) {
        u = static_cast<float>(double(c_x) * b_y - double(c_y) * b_x);
        v = static_cast<float>(double(a_x) * c_y - double(a_y) * c_x);
        w = static_cast<float>(double(b_x) * a_y - double(b_y) * a_x);
    }
    if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return false;
    float det = u + v + w;
    if (det == 0) return false;
    float a_z = sz * a[kz], b_z = sz * b[kz], c_z = sz * c[kz];
    float t_scaled = u * a_z + v * b_z + w * c_z;
    // Compare t against the interval without dividing: scale the bounds by det instead.
    if (det < 0 ? (t_scaled >= ray.t_min * det || t_scaled <= t_max * det)
                : (t_scaled <= ray.t_min * det || t_scaled >= t_max * det))
        return false;
    float inv_det = 1.0f / det;
    *t = t_scaled * inv_det;
    *b1 = v * inv_det;
    *b2 = w * inv_det;
    return true;
}

/// The t_max to give intersect_triangle for hits up to t_far inclusive. Its test of t is
/// scaled by det and rounds otherwise than the t it returns, so a triangle whose t rounds to
/// t_far, or just below, may fail a test against t_far itself; against a bound a few ulps above,
/// every such triangle passes. The caller then compares the t returned with t_far, and settles
/// ties by index (the lowest wins), so that no order of testing changes the hit.
inline float triangle_t_bound(float t_far) { return t_far * (1.0f + 0x1p-20f); }

/// Hit point from barycentrics (more accurate than o + t d), normals and error bound.
inline void triangle_surface(const Point3f& p0, const Point3f& p1, const Point3f& p2,
                             const Normal3f* normals, float t, float b1, float b2,
                             SurfaceHit* hit) {
    float b0 = 1 - b1 - b2;
    hit->p = Point3f(b0 * p0.x + b1 * p1.x + b2 * p2.x, b0 * p0.y + b1 * p1.y + b2 * p2.y,
                     b0 * p0.z + b1 * p1.z + b2 * p2.z);
    Vector3f ng = cross(p1 - p0, p2 - p0);
    hit->ng = normalize(Normal3f(ng));
    if (normals) {
        Normal3f ns = normals[0] * b0 + normals[1] * b1 + normals[2] * b2;
        float len = length(ns);
        hit->ns = len > 0 ? ns * (1 / len) : hit->ng;
        // The vertex normals may disagree with the winding; the geometric normal follows them,
        // so that "front" means the side the patch's normals point to.
        if (dot(hit->ns, hit->ng) < 0) hit->ng = -hit->ng;
    } else {
        hit->ns = hit->ng;
    }
    hit->t = t;
    hit->p_error = point_error(std::max(max_abs(p0), std::max(max_abs(p1), max_abs(p2))));
}

}  // namespace lucent
