// SPDX-License-Identifier: MIT
// Warping functions: uniform samples in [0,1)^2 to points and directions of known density.
#pragma once

#include <cstdint>
#include <vector>

#include "lucent/core/math.h"
#include "lucent/core/vector.h"

namespace lucent {

// Every function takes u in [0,1)^2 (u = 0 and 1 - ulp included) and returns finite values; pdfs
// of directions are per unit solid angle, and local frames have +z as the axis.

/// Shirley-Chiu concentric map of the unit square onto the unit disk; uniform in area.
Point2f sample_uniform_disk_concentric(Point2f u);

/// A direction in the hemisphere about +z with density cos(theta) / pi (Malley's method).
Vector3f sample_cosine_hemisphere(Point2f u);
/// Density of sample_cosine_hemisphere: cos(theta) / pi, 0 below the horizon.
float cosine_hemisphere_pdf(float cos_theta);

/// A direction uniform over the hemisphere about +z.
Vector3f sample_uniform_hemisphere(Point2f u);
/// Density of sample_uniform_hemisphere: 1 / (2 pi).
float uniform_hemisphere_pdf();

/// A direction uniform over the whole sphere.
Vector3f sample_uniform_sphere(Point2f u);
/// Density of sample_uniform_sphere: 1 / (4 pi).
float uniform_sphere_pdf();

/// A direction uniform in solid angle inside the cone about +z with half-angle acos(cos_theta_max).
Vector3f sample_uniform_cone(Point2f u, float cos_theta_max);
/// Density of sample_uniform_cone: 1 / (2 pi (1 - cos_theta_max)); infinite for a zero-angle cone.
float uniform_cone_pdf(float cos_theta_max);

/// A direction in the hemisphere about +z with density proportional to cos^exponent(theta).
Vector3f sample_phong_lobe(Point2f u, float exponent);
/// Density of sample_phong_lobe: (n + 1) / (2 pi) cos^n(theta), 0 below the horizon.
float phong_lobe_pdf(float cos_theta, float exponent);

/// Barycentrics (b0, b1) uniform over a triangle, b2 = 1 - b0 - b1 (Heitz 2019, low distortion).
Point2f sample_uniform_triangle(Point2f u);

/// Solid-angle sampling of a rectangle seen from a point: Urena, Fajardo, King, "An Area-Preserving
/// Parametrization for Spherical Rectangles" (EGSR 2013).
///
/// Built by make_spherical_rectangle; the fields are its precomputed state. The math runs in double
/// because the solid angle is a sum of four angles near pi/2 minus 2 pi, which float cannot resolve
/// for small or distant rectangles. A rectangle is degenerate (solid_angle == 0) when an edge is
/// zero, the reference point lies in its plane (within float rounding of the inputs) or it subtends
/// less than kMinRectangleSolidAngle; callers then fall back to area sampling, which is what
/// sample_spherical_rectangle does for it.
struct SphericalRectangle {
    /// The point the rectangle is seen from.
    double ref[3] = {0, 0, 0};
    /// Local frame: x along edge_u, y along edge_v, z the normal pointing away from ref.
    double x_axis[3] = {1, 0, 0}, y_axis[3] = {0, 1, 0}, z_axis[3] = {0, 0, 1};
    /// Rectangle bounds in the local frame centred at ref: [x0, x1] x [y0, y1] at height z0 < 0.
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0, z0 = 0;
    /// Urena et al.'s constants: b0 = n0.z, b1 = n2.z, k = 2 pi - g2 - g3.
    double b0 = 0, b1 = 0, k = 0;
    /// Subtended solid angle in steradians; 0 when degenerate.
    double solid_angle = 0;
    /// The rectangle as given, for the area-sampling fallback of a degenerate rectangle.
    Point3f corner;
    Vector3f edge_u, edge_v;
};

/// Rectangles subtending less than this (steradians) count as degenerate: area sampling is as good
/// there (cos / r^2 is nearly constant) and the spherical parametrisation loses accuracy.
inline constexpr double kMinRectangleSolidAngle = 1e-8;

/// The rectangle corner + s edge_u + t edge_v, s, t in [0,1], seen from ref; the edges must be
/// perpendicular.
SphericalRectangle make_spherical_rectangle(const Point3f& ref, const Point3f& corner,
                                            const Vector3f& edge_u, const Vector3f& edge_v);

/// Solid angle subtended by the rectangle from its reference point; 0 if degenerate.
float solid_angle(const SphericalRectangle& rect);

/// A point on the rectangle whose direction from ref is uniform in solid angle (pdf 1/solid_angle);
/// for a degenerate rectangle, a point uniform in area (pdf 1/area).
Point3f sample_spherical_rectangle(const SphericalRectangle& rect, Point2f u);

/// Walker's alias method (Vose's construction): picks index i with probability w_i / sum w in
/// constant time, whatever the number of entries.
class AliasTable {
public:
    AliasTable() = default;
    /// From non-negative weights; all zero (or none) leaves the table empty.
    explicit AliasTable(const std::vector<float>& weights);

    bool empty() const { return m_pmf.empty(); }
    size_t size() const { return m_pmf.size(); }
    /// The probability of index i.
    float pmf(size_t i) const { return m_pmf[i]; }
    /// The index for u in [0, 1); the table must not be empty.
    uint32_t sample(float u) const;

private:
    std::vector<float> m_pmf;
    std::vector<float> m_threshold;  // below it the bin's own index, else its alias
    std::vector<uint32_t> m_alias;
};

}  // namespace lucent
