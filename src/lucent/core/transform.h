// SPDX-License-Identifier: MIT
// Affine transforms as 4x4 matrices with their inverses, applied to points, vectors and
// normals (normals by the inverse transpose, so they stay perpendicular under any scale).
#pragma once

#include <string>

#include "lucent/core/vector.h"

namespace lucent {

/// Row-major 4x4 matrix.
struct Matrix4 {
    float m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
};

Matrix4 operator*(const Matrix4& a, const Matrix4& b);

/// Inverse of an affine or projective 4x4 matrix (computed in double); false if singular or
/// ill-conditioned (|det| relative to the scale of the matrix below 1e-12).
bool invert(const Matrix4& m, Matrix4* inverse);

class Transform {
public:
    Transform() = default;
    /// From a matrix and its inverse (the caller guarantees they match).
    Transform(const Matrix4& m, const Matrix4& inverse) : m_m(m), m_inv(inverse) {}

    static Transform translate(const Vector3f& t);
    static Transform scale(float x, float y, float z);
    /// Rotation by angle degrees about a (not necessarily unit) axis, right-handed.
    static Transform rotate(float degrees, const Vector3f& axis);
    /// Rotations about x, then y, then z (degrees): R = Rz * Ry * Rx.
    static Transform rotate_euler(float x_degrees, float y_degrees, float z_degrees);
    /// The transform that places an object at `from` with its -z axis towards `at`, +y up
    /// (like a camera): world_from_object for a "look_at" placement.
    static Transform look_at(const Point3f& from, const Point3f& at, const Vector3f& up);

    const Matrix4& matrix() const { return m_m; }
    const Matrix4& inverse_matrix() const { return m_inv; }
    Transform inverse() const { return Transform(m_inv, m_m); }
    bool is_identity() const;
    /// True if it scales all directions by the same factor (a similarity), returning the factor.
    bool is_similarity(float* scale) const;

    Point3f operator()(const Point3f& p) const;
    Vector3f operator()(const Vector3f& v) const;
    /// Normals use the inverse transpose; the result is not normalised.
    Normal3f operator()(const Normal3f& n) const;

    /// The inverse applied to a point or vector, without building the inverse Transform.
    Point3f apply_inverse(const Point3f& p) const { return apply(m_inv, p); }
    Vector3f apply_inverse(const Vector3f& v) const { return apply(m_inv, v); }

    friend Transform operator*(const Transform& a, const Transform& b) {
        return Transform(a.m_m * b.m_m, b.m_inv * a.m_inv);
    }

private:
    static Point3f apply(const Matrix4& m, const Point3f& p);
    static Vector3f apply(const Matrix4& m, const Vector3f& v);

    Matrix4 m_m, m_inv;
};

/// The entrywise interpolation (1 - t) a + t b of the two matrices, with its inverse, for t
/// clamped to [0, 1]: points move on straight lines and rotations follow the chord, as in
/// Embree's linear instance motion. The caller makes sure no interpolated matrix is singular.
Transform interpolate(const Transform& a, const Transform& b, float t);

}  // namespace lucent
