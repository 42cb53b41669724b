// SPDX-License-Identifier: MIT
// Light sources: Whitted's points and directions, point lights blurred into spheres, and area
// emitters (rectangles, disks, spheres, emissive triangles) sampled for soft shadows.
#pragma once

#include <variant>
#include <vector>

#include "lucent/core/color.h"
#include "lucent/core/sampling.h"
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

/// A distant disk: light from every direction within a small cone about `to_light`, of uniform
/// radiance (the sun, or a directional light given an angular size). Its irradiance at normal
/// incidence is radiance times the cone's solid angle: Whitted's shading takes that as a
/// directional light's intensity, the path tracer samples the cone.
struct DistantDiskLight {
    Vector3f to_light{0, 1, 0};  ///< Unit: towards the centre of the disk.
    Vector3f u{1, 0, 0}, v{0, 0, 1};  ///< Unit tangents completing the frame.
    float one_minus_cos = 0;     ///< 1 - cos of the angular radius, kept apart for precision.
    Color radiance{1, 1, 1};
};

/// The distant disk of angular radius `radius` (radians) about the unit direction to_light.
DistantDiskLight make_distant_disk(const Vector3f& to_light, float radius, const Color& radiance);
/// The solid angle a distant disk covers.
float solid_angle(const DistantDiskLight& light);
/// True if a ray leaving the scene along the unit direction d sees the disk.
bool sees(const DistantDiskLight& light, const Vector3f& d);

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
    /// Path tracing: also emits from the back face (a material's explicit two_sided; Whitted's
    /// shading, which lights both faces of two-sided materials, uses two_sided).
    bool emits_both_faces = false;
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
    bool emits_both_faces = false;  ///< As RectLight's.
};

/// A sphere emitting uniform radiance outwards (and inwards too when emits_both_faces).
struct SphereLight {
    Point3f center;
    float radius = 1;
    Color radiance{1, 1, 1};
    bool emits_both_faces = false;  ///< Path tracing: the inside emits too.
};

/// Emissive triangles in world space (an emissive mesh, or a polygon cut into triangles), one
/// radiance; a triangle is chosen in proportion to its area.
struct TriangleLight {
    std::vector<Point3f> vertices;  ///< Three per triangle.
    std::vector<float> cdf;         ///< Cumulative area fraction, one per triangle, ending at 1.
    std::vector<Normal3f> normals;  ///< Unit normal of each triangle, (b - a) x (c - a).
    /// Path tracing picks a triangle by area in constant time, however many there are (Whitted's
    /// shading keeps the cdf's binary search, and so its images).
    AliasTable by_area;
    float area = 0;
    Color radiance{1, 1, 1};
    bool two_sided = true;
    bool emits_both_faces = false;  ///< As RectLight's.
};

using Light = std::variant<PointLight, DirectionalLight, SphericalPointLight, RectLight, DiskLight,
                           SphereLight, TriangleLight, DistantDiskLight>;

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

/// A light sample for physically based rendering: the radiance arriving from a point of the
/// light and the density (per unit solid angle at ref) of having chosen it.
struct LightLiSample {
    Color L;                ///< Radiance arriving along -wi (delta lights: irradiance scale).
    Vector3f wi;            ///< Unit direction from ref towards the light.
    Point3f target;         ///< The point on the light (unused when infinite).
    float pdf = 0;          ///< Solid angle density; 1 for delta lights.
    bool delta = false;     ///< A point or a direction: no ray can hit it by chance.
    bool infinite = false;  ///< The shadow ray has no end (directional, environment).
};

/// Samples a point of the light as seen from ref, for the path tracer. Point lights are
/// physical here: intensity I gives L = I / r^2 (Whitted's model has no falloff); a point light
/// with a radius is a sphere of radiance I / (pi r^2), whose intensity is I. False if no light
/// reaches ref.
bool sample_li(const Light& light, const Point3f& ref, Point2f u, float u_pick,
               LightLiSample* sample);

/// The density (solid angle at ref) with which sample_li picks the point p, of unit normal n,
/// on the light; 0 for delta lights and points it cannot pick. A distant disk's density is
/// constant over its cone, whatever p.
float pdf_li(const Light& light, const Point3f& ref, const Point3f& p, const Normal3f& n);

/// True for point and directional lights: found by light sampling only.
bool is_delta_light(const Light& light);

/// The light's power (luminance, watts up to a constant) for choosing lights in proportion;
/// scene_radius bounds the scene, for directional light.
float light_power(const Light& light, float scene_radius);

/// A photon leaving a light (stochastic progressive photon mapping): where it starts, which way
/// it goes, and its power Le |cos| / (pdf_position pdf_direction), before dividing by the
/// probability of having chosen the light.
struct LightEmission {
    Point3f origin;
    Vector3f direction;  ///< Unit.
    Color power;
};

/// Samples a photon of the light with the numbers u_position, u_direction (2D) and u_pick (a
/// triangle). Area lights emit by the cosine from a point uniform over their area; point lights
/// uniformly over the sphere; directional lights and distant disks from a disk of radius
/// scene_radius about scene_center that faces them (light_power's area). False if none leaves.
bool sample_emission(const Light& light, const Point3f& scene_center, float scene_radius,
                     Point2f u_position, Point2f u_direction, float u_pick, LightEmission* e);

class Environment;
/// A photon of the environment: a direction by the map's importance, from a disk of radius
/// scene_radius facing it, outside the scene's bounding sphere.
bool sample_environment_emission(const Environment& environment, const Point3f& scene_center,
                                 float scene_radius, Point2f u_position, Point2f u_direction,
                                 LightEmission* e);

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
