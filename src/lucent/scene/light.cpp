// SPDX-License-Identifier: MIT
// Sampling of each light: by solid angle for spheres and rectangles (less noise), by area for
// disks and triangles.
#include "lucent/scene/light.h"

#include <algorithm>
#include <cmath>

#include "lucent/core/sampling.h"

namespace lucent {
namespace {

// Below this solid angle (steradians) the spherical-rectangle map loses precision; area
// sampling is as good there, because the rectangle then looks almost like a point.
constexpr float kMinSolidAngle = 1e-5f;

// Fills the sample for an area-sampled point p of an emitter with unit normal n.
bool area_sample(const Point3f& ref, const Point3f& p, const Normal3f& n, float area,
                 const Color& radiance, bool two_sided, LightSample* s) {
    Vector3f d = p - ref;
    float dist2 = dot(d, d);
    if (!(dist2 > 0)) return false;
    Vector3f wi = d / std::sqrt(dist2);
    float cos_light = -dot(n, wi);  // positive when ref is on the side n points to
    if (two_sided) cos_light = std::fabs(cos_light);
    if (cos_light <= 0) return false;
    s->wi = wi;
    s->target = p;
    s->infinite = false;
    s->intensity = radiance * (cos_light * area / (kPi * dist2));
    return true;
}

// A uniform direction inside the cone that a sphere (center, radius) covers seen from ref, and
// the point where it meets the sphere; returns 1 - cos of the cone's half-angle, or -1 if ref is
// inside the sphere.
float sample_sphere_cone(const Point3f& ref, const Point3f& center, float radius, Point2f u,
                         Vector3f* wi, Point3f* target) {
    Vector3f to_center = center - ref;
    float dc2 = dot(to_center, to_center);
    if (dc2 <= radius * radius) return -1;
    float dc = std::sqrt(dc2);
    float sin2_max = radius * radius / dc2;
    float cos_max = std::sqrt(std::max(0.0f, 1 - sin2_max));
    float one_minus_cos = sin2_max / (1 + cos_max);  // without cancellation for small lights
    Vector3f w = to_center / dc, t, b;
    coordinate_system(w, &t, &b);
    Vector3f local = sample_uniform_cone(u, cos_max);
    Vector3f dir = normalize(t * local.x + b * local.y + w * local.z);
    // The nearer intersection of the sampled direction with the sphere.
    float proj = dot(dir, to_center);
    float disc = std::max(0.0f, radius * radius - (dc2 - proj * proj));
    *wi = dir;
    *target = ref + dir * (proj - std::sqrt(disc));
    return one_minus_cos;
}

}  // namespace

bool is_area_light(const Light& light) {
    return !std::holds_alternative<PointLight>(light) &&
           !std::holds_alternative<DirectionalLight>(light);
}

RectLight make_rect_light(const Point3f& corner, const Vector3f& edge_u, const Vector3f& edge_v,
                          const Color& radiance, bool two_sided) {
    RectLight r;
    r.corner = corner;
    r.edge_u = edge_u;
    r.edge_v = edge_v;
    Vector3f n = cross(edge_u, edge_v);
    r.area = length(n);
    r.normal = Normal3f(n / r.area);
    r.radiance = radiance;
    r.two_sided = two_sided;
    return r;
}

DiskLight make_disk_light(const Point3f& center, const Vector3f& normal, float radius,
                          const Color& radiance, bool two_sided) {
    DiskLight d;
    d.center = center;
    Vector3f n = normalize(normal);
    d.normal = Normal3f(n);
    coordinate_system(n, &d.u, &d.v);
    d.radius = radius;
    d.radiance = radiance;
    d.two_sided = two_sided;
    return d;
}

void add_light_triangle(TriangleLight& light, const Point3f& a, const Point3f& b,
                        const Point3f& c) {
    float area = 0.5f * length(cross(b - a, c - a));
    if (!(area > 0)) return;  // degenerate triangles emit nothing
    light.vertices.insert(light.vertices.end(), {a, b, c});
    light.area += area;
    light.cdf.push_back(light.area);
}

bool finish_triangle_light(TriangleLight& light) {
    if (!(light.area > 0)) return false;
    for (float& c : light.cdf) c /= light.area;
    light.cdf.back() = 1;
    return true;
}

bool sample_other_light(const Light& light, const Point3f& ref, Point2f u, float u_pick,
                        LightSample* s) {
    if (const auto* dir = std::get_if<DirectionalLight>(&light)) {
        *s = LightSample{-dir->direction, Point3f(), true, dir->intensity};
        return true;
    }
    if (const auto* blurred = std::get_if<SphericalPointLight>(&light)) {
        s->infinite = false;
        s->intensity = blurred->intensity;
        if (sample_sphere_cone(ref, blurred->center, blurred->radius, u, &s->wi, &s->target) < 0) {
            // Inside the sphere: all of it is around the point, so light it as the point light.
            Vector3f d = blurred->center - ref;
            float dist = length(d);
            if (!(dist > 0)) return false;
            s->wi = d / dist;
            s->target = blurred->center;
        }
        return true;
    }
    if (const auto* sphere = std::get_if<SphereLight>(&light)) {
        float one_minus_cos =
            sample_sphere_cone(ref, sphere->center, sphere->radius, u, &s->wi, &s->target);
        if (one_minus_cos < 0) return false;  // inside an emitting sphere: it faces away
        s->infinite = false;
        // L / (pi pdf) with pdf = 1 / (2 pi (1 - cos_max)), uniform over the cone.
        s->intensity = sphere->radiance * (2 * one_minus_cos);
        return true;
    }
    if (const auto* rect = std::get_if<RectLight>(&light)) {
        float side = dot(rect->normal, ref - rect->corner);
        if (!rect->two_sided && side <= 0) return false;
        // Solid-angle sampling is exact for rectangles; parallelograms fall back to area.
        bool rectangular = std::fabs(dot(rect->edge_u, rect->edge_v)) <=
                           1e-4f * length(rect->edge_u) * length(rect->edge_v);
        if (rectangular && side != 0) {
            SphericalRectangle sr =
                make_spherical_rectangle(ref, rect->corner, rect->edge_u, rect->edge_v);
            float omega = solid_angle(sr);
            if (omega > kMinSolidAngle) {
                Point3f p = sample_spherical_rectangle(sr, u);
                Vector3f d = p - ref;
                float dist = length(d);
                if (!(dist > 0)) return false;
                *s = LightSample{d / dist, p, false, rect->radiance * (omega / kPi)};
                return true;
            }
        }
        Point3f p = rect->corner + rect->edge_u * u.x + rect->edge_v * u.y;
        return area_sample(ref, p, rect->normal, rect->area, rect->radiance, rect->two_sided, s);
    }
    if (const auto* disk = std::get_if<DiskLight>(&light)) {
        if (!disk->two_sided && dot(disk->normal, ref - disk->center) <= 0) return false;
        float r2_in = disk->inner_radius * disk->inner_radius;
        float r2_out = disk->radius * disk->radius;
        Point2f q;
        if (r2_in > 0) {
            // Uniform over the annulus: r^2 uniform between the radii.
            float r = std::sqrt(r2_in + u.x * (r2_out - r2_in)) / disk->radius;
            float phi = 2 * kPi * u.y;
            q = Point2f(r * std::cos(phi), r * std::sin(phi));
        } else {
            q = sample_uniform_disk_concentric(u);
        }
        Point3f p = disk->center + (disk->u * q.x + disk->v * q.y) * disk->radius;
        return area_sample(ref, p, disk->normal, kPi * (r2_out - r2_in), disk->radiance,
                           disk->two_sided, s);
    }
    const auto& tris = std::get<TriangleLight>(light);
    size_t i = std::upper_bound(tris.cdf.begin(), tris.cdf.end(), u_pick) - tris.cdf.begin();
    i = std::min(i, tris.cdf.size() - 1);
    const Point3f& a = tris.vertices[3 * i];
    const Point3f& b = tris.vertices[3 * i + 1];
    const Point3f& c = tris.vertices[3 * i + 2];
    Point2f bary = sample_uniform_triangle(u);
    Point3f p = a + (b - a) * bary.x + (c - a) * bary.y;
    Normal3f n(normalize(cross(b - a, c - a)));
    // Choosing triangle i with probability area_i / A and a point uniformly on it is uniform
    // sampling of the whole area A.
    return area_sample(ref, p, n, tris.area, tris.radiance, tris.two_sided, s);
}

}  // namespace lucent
