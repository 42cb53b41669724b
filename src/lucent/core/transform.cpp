// SPDX-License-Identifier: MIT
// Matrix algebra for transforms.
#include "lucent/core/transform.h"

#include <cmath>

#include "lucent/core/math.h"

namespace lucent {

Matrix4 operator*(const Matrix4& a, const Matrix4& b) {
    Matrix4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += double(a.m[i][k]) * b.m[k][j];
            r.m[i][j] = static_cast<float>(s);
        }
    return r;
}

bool invert(const Matrix4& m, Matrix4* inverse) {
    // Gauss-Jordan elimination with partial pivoting, in double.
    double a[4][8];
    double scale = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            a[i][j] = m.m[i][j];
            a[i][j + 4] = i == j ? 1 : 0;
            scale = std::max(scale, std::fabs(a[i][j]));
        }
    if (!(scale > 0) || !std::isfinite(scale)) return false;
    double det = 1;
    for (int c = 0; c < 4; ++c) {
        int pivot = c;
        for (int r = c + 1; r < 4; ++r)
            if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
        if (std::fabs(a[pivot][c]) < 1e-12 * scale) return false;
        if (pivot != c)
            for (int j = 0; j < 8; ++j) std::swap(a[c][j], a[pivot][j]);
        det *= a[c][c];
        double inv = 1 / a[c][c];
        for (int j = 0; j < 8; ++j) a[c][j] *= inv;
        for (int r = 0; r < 4; ++r) {
            if (r == c) continue;
            double f = a[r][c];
            for (int j = 0; j < 8; ++j) a[r][j] -= f * a[c][j];
        }
    }
    // A determinant tiny against the matrix's scale cubed means a (nearly) flattening transform.
    if (std::fabs(det) < 1e-12 * scale * scale * scale) return false;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) inverse->m[i][j] = static_cast<float>(a[i][j + 4]);
    return true;
}

Transform Transform::translate(const Vector3f& t) {
    Matrix4 m, inv;
    m.m[0][3] = t.x;
    m.m[1][3] = t.y;
    m.m[2][3] = t.z;
    inv.m[0][3] = -t.x;
    inv.m[1][3] = -t.y;
    inv.m[2][3] = -t.z;
    return Transform(m, inv);
}

Transform Transform::scale(float x, float y, float z) {
    Matrix4 m, inv;
    m.m[0][0] = x;
    m.m[1][1] = y;
    m.m[2][2] = z;
    inv.m[0][0] = 1 / x;
    inv.m[1][1] = 1 / y;
    inv.m[2][2] = 1 / z;
    return Transform(m, inv);
}

Transform Transform::rotate(float degrees, const Vector3f& axis) {
    Vector3f a = normalize(axis);
    double theta = double(degrees) * 3.14159265358979323846 / 180;
    double s = std::sin(theta), c = std::cos(theta);
    Matrix4 m;
    m.m[0][0] = float(a.x * a.x + (1 - a.x * a.x) * c);
    m.m[0][1] = float(a.x * a.y * (1 - c) - a.z * s);
    m.m[0][2] = float(a.x * a.z * (1 - c) + a.y * s);
    m.m[1][0] = float(a.x * a.y * (1 - c) + a.z * s);
    m.m[1][1] = float(a.y * a.y + (1 - a.y * a.y) * c);
    m.m[1][2] = float(a.y * a.z * (1 - c) - a.x * s);
    m.m[2][0] = float(a.x * a.z * (1 - c) - a.y * s);
    m.m[2][1] = float(a.y * a.z * (1 - c) + a.x * s);
    m.m[2][2] = float(a.z * a.z + (1 - a.z * a.z) * c);
    Matrix4 inv;  // a rotation's inverse is its transpose
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) inv.m[i][j] = m.m[j][i];
    return Transform(m, inv);
}

Transform Transform::rotate_euler(float x, float y, float z) {
    return rotate(z, {0, 0, 1}) * rotate(y, {0, 1, 0}) * rotate(x, {1, 0, 0});
}

Transform Transform::look_at(const Point3f& from, const Point3f& at, const Vector3f& up) {
    Vector3f forward = normalize(at - from);
    Vector3f right = normalize(cross(forward, up));
    Vector3f new_up = cross(right, forward);
    Matrix4 m;
    // Columns: object x -> right, y -> up, z -> -forward; origin -> from.
    const Vector3f cols[3] = {right, new_up, -forward};
    for (int c = 0; c < 3; ++c) {
        m.m[0][c] = cols[c].x;
        m.m[1][c] = cols[c].y;
        m.m[2][c] = cols[c].z;
    }
    m.m[0][3] = from.x;
    m.m[1][3] = from.y;
    m.m[2][3] = from.z;
    Matrix4 inv;
    invert(m, &inv);
    return Transform(m, inv);
}

bool Transform::is_identity() const {
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (m_m.m[i][j] != (i == j ? 1.0f : 0.0f)) return false;
    return true;
}

bool Transform::is_similarity(float* scale) const {
    // Columns of the linear part must be orthogonal and of equal length.
    Vector3f c[3];
    for (int j = 0; j < 3; ++j) c[j] = Vector3f(m_m.m[0][j], m_m.m[1][j], m_m.m[2][j]);
    float l0 = length(c[0]), l1 = length(c[1]), l2 = length(c[2]);
    float tol = 1e-5f * std::max(l0, std::max(l1, l2));
    if (std::fabs(l0 - l1) > tol || std::fabs(l0 - l2) > tol) return false;
    if (std::fabs(dot(c[0], c[1])) > tol * l0 || std::fabs(dot(c[0], c[2])) > tol * l0 ||
        std::fabs(dot(c[1], c[2])) > tol * l0)
        return false;
    if (m_m.m[3][0] != 0 || m_m.m[3][1] != 0 || m_m.m[3][2] != 0 || m_m.m[3][3] != 1) return false;
    *scale = l0;
    return true;
}

Transform interpolate(const Transform& a, const Transform& b, float t) {
    t = clamp(t, 0.0f, 1.0f);
    Matrix4 m;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            m.m[i][j] = (1 - t) * a.matrix().m[i][j] + t * b.matrix().m[i][j];
    const auto& e = m.m;
    Matrix4 inv;
    if (e[3][0] != 0 || e[3][1] != 0 || e[3][2] != 0 || e[3][3] != 1) {
        invert(m, &inv);  // projective: rare, so the general elimination in double
        return Transform(m, inv);
    }
    // Affine [A t; 0 1]: the inverse is [A^-1, -A^-1 t], A^-1 by cofactors. This runs once per
    // ray and moving instance, so it stays in float.
    float c00 = e[1][1] * e[2][2] - e[1][2] * e[2][1];
    float c01 = e[1][2] * e[2][0] - e[1][0] * e[2][2];
    float c02 = e[1][0] * e[2][1] - e[1][1] * e[2][0];
    float det = e[0][0] * c00 + e[0][1] * c01 + e[0][2] * c02;
    float r = 1 / det;
    auto& n = inv.m;
    n[0][0] = c00 * r;
    n[0][1] = (e[0][2] * e[2][1] - e[0][1] * e[2][2]) * r;
    n[0][2] = (e[0][1] * e[1][2] - e[0][2] * e[1][1]) * r;
    n[1][0] = c01 * r;
    n[1][1] = (e[0][0] * e[2][2] - e[0][2] * e[2][0]) * r;
    n[1][2] = (e[0][2] * e[1][0] - e[0][0] * e[1][2]) * r;
    n[2][0] = c02 * r;
    n[2][1] = (e[0][1] * e[2][0] - e[0][0] * e[2][1]) * r;
    n[2][2] = (e[0][0] * e[1][1] - e[0][1] * e[1][0]) * r;
    for (int i = 0; i < 3; ++i)
        n[i][3] = -(n[i][0] * e[0][3] + n[i][1] * e[1][3] + n[i][2] * e[2][3]);
    return Transform(m, inv);
}

Point3f Transform::operator()(const Point3f& p) const { return apply(m_m, p); }
Vector3f Transform::operator()(const Vector3f& v) const { return apply(m_m, v); }

Point3f Transform::apply(const Matrix4& matrix, const Point3f& p) {
    const auto& m = matrix.m;
    float x = m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3];
    float y = m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3];
    float z = m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3];
    float w = m[3][0] * p.x + m[3][1] * p.y + m[3][2] * p.z + m[3][3];
    return w == 1 ? Point3f(x, y, z) : Point3f(x / w, y / w, z / w);
}

Vector3f Transform::apply(const Matrix4& matrix, const Vector3f& v) {
    const auto& m = matrix.m;
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

Normal3f Transform::operator()(const Normal3f& n) const {
    const auto& i = m_inv.m;  // transpose of the inverse
    return {i[0][0] * n.x + i[1][0] * n.y + i[2][0] * n.z,
            i[0][1] * n.x + i[1][1] * n.y + i[2][1] * n.z,
            i[0][2] * n.x + i[1][2] * n.y + i[2][2] * n.z};
}

}  // namespace lucent
