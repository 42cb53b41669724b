// SPDX-License-Identifier: MIT
// Light sources: Whitted's points and directions, point lights blurred into spheres, and area
// emitters (rectangles, disks, spheres, emissive triangles) sampled for soft shadows.
#pragma once

#include <variant>
#include <vector>

#include "lucent/core/color.h"
#include "lucent/core/vector.h"

namespace lucent {

/// Light from a point; as in Whitted's and SPD's model its intensity does not fall off.
struct PointLight {
    Point3f position;
    Color intensity{1, 1, 1};
};

/// Light from infinitely far away, travelling along `direction` (unit).
struct DirectionalLight {
    Vector3f direction{0, 0, -1};
    Color intensity{1, 1, 1};
};

/// A point light given a radius (`--light-radius`, or `radius:` on a point light): shadow rays aim
/// at points spread uniformly over the solid angle the sphere covers, so shadows soften, while the
/// unshadowed light stays the point light's (no falloff), so the scene keeps its brightness.
struct SphericalPointLight {
    Point3f center;
    float radius = 1;
    Color intensity{1, 1, 1};
};

/// A parallelogram emitter corner + s edge_u + t edge_v (s, t in [0, 1]) of uniform radiance,
/// emitting on the side of normal = normalize(edge_u x edge_v) unless two-sided.
struct RectLight {
    Point3f corner;
    Vector3f edge_u, edge_v;
    Normal3f normal;
    float area = 0;
    Color radiance{1, 1, 1};
    bool two_sided = false;
};

/// A disk emitter of uniform radiance, emitting on the side of its normal unless two-sided.
struct DiskLight {
    Point3f center;
    Normal3f normal{0, 0, 1};
    Vector3f u, v;  ///< Unit tangents completing the frame.
    float radius = 1;
    float inner_radius = 0;  ///< > 0: an annulus.
    Color radiance{1, 1, 1};
    bool two_sided = false;
};

/// A sphere emitting uniform radiance outwards.
struct SphereLight {
    Point3f center;
    float radius = 1;
    Color radiance{1, 1, 1};
};

/// Emissive triangles in world space (an emissive mesh, or a polygon cut into triangles), one
/// radiance; a triangle is chosen in proportion to its area.
struct TriangleLight {
    std::vector<Point3f> vertices;  ///< Three per triangle.
    std::vector<float> cdf;         ///< Cumulative area fraction, one per triangle, ending at 1.
    float area = 0;
    Color radiance{1, 1, 1};
    bool two_sided = true;
};

using Light = std::variant<PointLight, DirectionalLight, SphericalPointLight, RectLight, DiskLight,
                           SphereLight, TriangleLight>;

/// One shadow-ray target of a light, seen from a shading point.
struct LightSample {
    Vector3f wi;        ///< Unit direction from the shading point towards the light.
    Point3f target;     ///< The point sampled on the light (unused when infinite).
    bool infinite = false;  ///< Directional: the shadow ray has no end.
    /// The intensity a point light at the target would need to give the same expected light:
    /// Whitted's local model multiplies it by kd C cos + ks (R.V)^n. For an area emitter of
    /// radiance L this is L cos' A / (pi r^2) per area sample (L / (pi pdf) per solid angle), so
    /// a white diffuse surface under the emitter shows L times the form factor.
    Color intensity;
};

/// True if the light has area (its shadows are soft and it needs random numbers).
bool is_area_light(const Light& light);

/// sample_light for every light but the point light.
bool sample_other_light(const Light& light, const Point3f& ref, Point2f u, float u_pick,
                        LightSample* sample);

/// Samples the light as seen from `ref` with the random numbers u (2D) and u_pick (1D, used to
/// choose a triangle); false if it sends no light towards ref. Point lights, Whitted's and
/// SPD's only kind, stay inline: the shading loop calls this once per light per hit.
inline bool sample_light(const Light& light, const Point3f& ref, Point2f u, float u_pick,
                         LightSample* sample) {
    if (const auto* point = std::get_if<PointLight>(&light)) {
        Vector3f d = point->position - ref;
        float dist = length(d);
        if (!(dist > 0)) return false;
        *sample = LightSample{d / dist, point->position, false, point->intensity};
        return true;
    }
    return sample_other_light(light, ref, u, u_pick, sample);
}

/// The rectangle light for a parallelogram; two_sided emits both ways.
RectLight make_rect_light(const Point3f& corner, const Vector3f& edge_u, const Vector3f& edge_v,
                          const Color& radiance, bool two_sided);
/// The disk light; normal need not be unit.
DiskLight make_disk_light(const Point3f& center, const Vector3f& normal, float radius,
                          const Color& radiance, bool two_sided);
/// Adds a triangle to a triangle light being built; call finish_triangle_light when done.
void add_light_triangle(TriangleLight& light, const Point3f& a, const Point3f& b, const Point3f& c);
/// Turns the accumulated areas into the sampling table; false if the light has no area.
bool finish_triangle_light(TriangleLight& light);

}  // namespace lucent
