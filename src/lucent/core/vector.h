// SPDX-License-Identifier: MIT
// Geometric types: points, vectors and normals kept apart so that the compiler rejects meaningless
// operations (adding two points) and transforms can treat normals correctly.
#pragma once

#include <cmath>

#include "lucent/core/math.h"

namespace lucent {

/// A point in the unit square (sample values) or on the image plane.
struct Point2f {
    float x = 0, y = 0;
    constexpr Point2f() = default;
    constexpr Point2f(float x_, float y_) : x(x_), y(y_) {}
};

/// A direction or displacement in 3D.
struct Vector3f {
    float x = 0, y = 0, z = 0;
    constexpr Vector3f() = default;
    constexpr Vector3f(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
    float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    float& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
};

/// A position in 3D.
struct Point3f {
    float x = 0, y = 0, z = 0;
    constexpr Point3f() = default;
    constexpr Point3f(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
    float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    float& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
};

/// A surface normal; not necessarily of unit length until normalised.
struct Normal3f {
    float x = 0, y = 0, z = 0;
    constexpr Normal3f() = default;
    constexpr Normal3f(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
    constexpr explicit Normal3f(const Vector3f& v) : x(v.x), y(v.y), z(v.z) {}
    float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

constexpr Vector3f to_vector(const Normal3f& n) { return {n.x, n.y, n.z}; }
constexpr Vector3f to_vector(const Point3f& p) { return {p.x, p.y, p.z}; }

// Vector algebra.
constexpr Vector3f operator+(const Vector3f& a, const Vector3f& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
constexpr Vector3f operator-(const Vector3f& a, const Vector3f& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
constexpr Vector3f operator-(const Vector3f& a) { return {-a.x, -a.y, -a.z}; }
constexpr Vector3f operator*(const Vector3f& a, float s) { return {a.x * s, a.y * s, a.z * s}; }
constexpr Vector3f operator*(float s, const Vector3f& a) { return a * s; }
constexpr Vector3f operator/(const Vector3f& a, float s) { return a * (1.0f / s); }
inline Vector3f& operator+=(Vector3f& a, const Vector3f& b) { return a = a + b; }

/// Subtracting two points gives the vector between them.
constexpr Vector3f operator-(const Point3f& a, const Point3f& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
constexpr Point3f operator+(const Point3f& p, const Vector3f& v) {
    return {p.x + v.x, p.y + v.y, p.z + v.z};
}
constexpr Point3f operator-(const Point3f& p, const Vector3f& v) {
    return {p.x - v.x, p.y - v.y, p.z - v.z};
}
constexpr bool operator==(const Point3f& a, const Point3f& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
}

constexpr Normal3f operator-(const Normal3f& n) { return {-n.x, -n.y, -n.z}; }
constexpr Normal3f operator*(const Normal3f& n, float s) { return {n.x * s, n.y * s, n.z * s}; }
constexpr Normal3f operator+(const Normal3f& a, const Normal3f& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}

constexpr float dot(const Vector3f& a, const Vector3f& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr float dot(const Normal3f& n, const Vector3f& v) { return n.x * v.x + n.y * v.y + n.z * v.z; }
constexpr float dot(const Vector3f& v, const Normal3f& n) { return dot(n, v); }
constexpr float dot(const Normal3f& a, const Normal3f& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

constexpr Vector3f cross(const Vector3f& a, const Vector3f& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

inline float length_squared(const Vector3f& v) { return dot(v, v); }
inline float length(const Vector3f& v) { return std::sqrt(dot(v, v)); }
inline float length(const Normal3f& n) { return std::sqrt(dot(n, n)); }
inline float distance(const Point3f& a, const Point3f& b) { return length(a - b); }
inline Vector3f normalize(const Vector3f& v) { return v / length(v); }
inline Normal3f normalize(const Normal3f& n) { return n * (1.0f / length(n)); }

/// The largest absolute component: the scale that float rounding errors are relative to.
inline float max_abs(const Point3f& p) {
    return std::max(std::fabs(p.x), std::max(std::fabs(p.y), std::fabs(p.z)));
}
inline float max_abs(const Vector3f& v) {
    return std::max(std::fabs(v.x), std::max(std::fabs(v.y), std::fabs(v.z)));
}

/// The normal turned to lie in the same hemisphere as v.
inline Normal3f face_forward(const Normal3f& n, const Vector3f& v) { return dot(n, v) < 0 ? -n : n; }

inline bool is_finite(const Point3f& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}
inline bool is_finite(const Vector3f& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Mirror reflection of the incoming direction d about n (both pointing anywhere).
inline Vector3f reflect(const Vector3f& d, const Normal3f& n) {
    return d - to_vector(n) * (2.0f * dot(n, d));
}

/// Refraction of the unit direction d through a surface with unit normal n facing against d,
/// with eta = n_incident / n_transmitted (Snell's law). Returns false on total internal reflection.
inline bool refract(const Vector3f& d, const Normal3f& n, float eta, Vector3f* transmitted) {
    float cos_i = -dot(n, d);
    float sin2_t = eta * eta * std::max(0.0f, 1.0f - cos_i * cos_i);
    if (sin2_t >= 1.0f) return false;
    float cos_t = std::sqrt(1.0f - sin2_t);
    *transmitted = d * eta + to_vector(n) * (eta * cos_i - cos_t);
    return true;
}

/// Two unit vectors that with n form a right-handed orthonormal frame (Duff et al. 2017).
inline void coordinate_system(const Vector3f& n, Vector3f* t, Vector3f* b) {
    float sign = std::copysign(1.0f, n.z);
    float a = -1.0f / (sign + n.z);
    float c = n.x * n.y * a;
    *t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
    *b = {c, sign + n.y * n.y * a, -n.y};
}

}  // namespace lucent
