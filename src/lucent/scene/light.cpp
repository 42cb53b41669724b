// SPDX-License-Identifier: MIT
// Sampling of each light: by solid angle for spheres and rectangles (less noise), by area for
// disks and triangles.
#include "lucent/scene/light.h"

#include <algorithm>
#include <cmath>

#include "lucent/core/frame.h"
#include "lucent/core/sampling.h"
#include "lucent/scene/environment.h"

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

// Whether light sampling takes the rectangle by solid angle from ref (else by area), and the
// spherical rectangle when it does.
bool rect_by_solid_angle(const RectLight& rect, const Point3f& ref, SphericalRectangle* sr) {
    bool rectangular = std::fabs(dot(rect.edge_u, rect.edge_v)) <=
                       1e-4f * length(rect.edge_u) * length(rect.edge_v);
    if (!rectangular || dot(rect.normal, ref - rect.corner) == 0) return false;
    *sr = make_spherical_rectangle(ref, rect.corner, rect.edge_u, rect.edge_v);
    return solid_angle(*sr) > kMinSolidAngle;
}

// The area of a disk or annulus.
float disk_area(const DiskLight& disk) {
    return kPi * (disk.radius * disk.radius - disk.inner_radius * disk.inner_radius);
}

// A point uniform in area on the disk (or annulus).
Point3f point_on_disk(const DiskLight& disk, Point2f u) {
    float r2_in = disk.inner_radius * disk.inner_radius;
    float r2_out = disk.radius * disk.radius;
    Point2f q;
    if (r2_in > 0) {
        // Uniform over the annulus: r^2 uniform between the radii.
        float r = std::sqrt(r2_in + u.x * (r2_out - r2_in)) / disk.radius;
        float phi = 2 * kPi * u.y;
        q = Point2f(r * std::cos(phi), r * std::sin(phi));
    } else {
        q = sample_uniform_disk_concentric(u);
    }
    return disk.center + (disk.u * q.x + disk.v * q.y) * disk.radius;
}

// A point uniform in area on triangle i of the light.
Point3f point_on_triangle(const TriangleLight& tris, size_t i, Point2f u) {
    const Point3f& a = tris.vertices[3 * i];
    const Point3f& b = tris.vertices[3 * i + 1];
    const Point3f& c = tris.vertices[3 * i + 2];
    Point2f bary = sample_uniform_triangle(u);
    return a + (b - a) * bary.x + (c - a) * bary.y;
}

}  // namespace

bool is_area_light(const Light& light) {
    return !std::holds_alternative<PointLight>(light) &&
           !std::holds_alternative<DirectionalLight>(light);
}

DistantDiskLight make_distant_disk(const Vector3f& to_light, float radius, const Color& radiance) {
    DistantDiskLight d;
    d.to_light = normalize(to_light);
    coordinate_system(d.to_light, &d.u, &d.v);
    // 1 - cos r = 2 sin^2(r / 2): exact for the sun's 4.65 mrad, where 1 - cosf(r) keeps only
    // two significant digits.
    double half = std::sin(double(radius) / 2);
    d.one_minus_cos = float(2 * half * half);
    d.radiance = radiance;
    return d;
}

float solid_angle(const DistantDiskLight& light) { return 2 * kPi * light.one_minus_cos; }

bool sees(const DistantDiskLight& light, const Vector3f& d) {
    // 1 - cos of the angle to the centre, from the chord: |d - to_light|^2 = 2 (1 - cos).
    Vector3f chord = d - light.to_light;
    return 0.5f * dot(chord, chord) <= light.one_minus_cos;
}

namespace {

// A direction uniformly within the distant disk's cone.
Vector3f sample_distant_disk(const DistantDiskLight& light, Point2f u) {
    float one_minus_cos = u.x * light.one_minus_cos;
    float sin_theta = std::sqrt(std::max(0.0f, one_minus_cos * (2 - one_minus_cos)));
    float phi = 2 * kPi * u.y;
    return normalize(light.u * (sin_theta * std::cos(phi)) + light.v * (sin_theta * std::sin(phi)) +
                     light.to_light * (1 - one_minus_cos));
}

}  // namespace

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
    light.normals.push_back(Normal3f(normalize(cross(b - a, c - a))));
    light.area += area;
    light.cdf.push_back(light.area);
}

bool finish_triangle_light(TriangleLight& light) {
    if (!(light.area > 0)) return false;
    std::vector<float> areas(light.cdf.size());
    for (size_t i = 0; i < areas.size(); ++i) areas[i] = light.cdf[i] - (i ? light.cdf[i - 1] : 0);
    light.by_area = AliasTable(areas);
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
    if (const auto* disk = std::get_if<DistantDiskLight>(&light)) {
        // A directional light with a size: its irradiance L omega, as a directional light's
        // intensity, from a direction spread over the disk (soft shadows, same brightness).
        *s = LightSample{sample_distant_disk(*disk, u), Point3f(), true,
                         disk->radiance * solid_angle(*disk)};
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
        SphericalRectangle sr;
        if (rect_by_solid_angle(*rect, ref, &sr)) {
            float omega = solid_angle(sr);
            Point3f p = sample_spherical_rectangle(sr, u);
            Vector3f d = p - ref;
            float dist = length(d);
            if (!(dist > 0)) return false;
            *s = LightSample{d / dist, p, false, rect->radiance * (omega / kPi)};
            return true;
        }
        Point3f p = rect->corner + rect->edge_u * u.x + rect->edge_v * u.y;
        return area_sample(ref, p, rect->normal, rect->area, rect->radiance, rect->two_sided, s);
    }
    if (const auto* disk = std::get_if<DiskLight>(&light)) {
        if (!disk->two_sided && dot(disk->normal, ref - disk->center) <= 0) return false;
        return area_sample(ref, point_on_disk(*disk, u), disk->normal, disk_area(*disk),
                           disk->radiance, disk->two_sided, s);
    }
    const auto& tris = std::get<TriangleLight>(light);
    size_t i = std::upper_bound(tris.cdf.begin(), tris.cdf.end(), u_pick) - tris.cdf.begin();
    i = std::min(i, tris.cdf.size() - 1);
    // Choosing triangle i with probability area_i / A and a point uniformly on it is uniform
    // sampling of the whole area A.
    return area_sample(ref, point_on_triangle(tris, i, u), tris.normals[i], tris.area,
                       tris.radiance, tris.two_sided, s);
}

}  // namespace lucent

namespace lucent {
namespace {

// The density per solid angle of area sampling: dist^2 / (cos_light area); 0 for the back of a
// one-sided emitter.
float area_pdf(const Point3f& ref, const Point3f& p, const Normal3f& n, float area,
               bool both_faces) {
    Vector3f d = p - ref;
    float dist2 = dot(d, d);
    if (!(dist2 > 0) || !(area > 0)) return 0;
    float cos_light = -dot(n, d) / std::sqrt(dist2);
    if (both_faces) cos_light = std::fabs(cos_light);
    if (cos_light <= 0) return 0;
    return dist2 / (cos_light * area);
}

// Completes an area-sampled light sample at p.
bool area_li(const Point3f& ref, const Point3f& p, const Normal3f& n, float area,
             const Color& radiance, bool both_faces, LightLiSample* s) {
    Vector3f d = p - ref;
    float dist2 = dot(d, d);
    if (!(dist2 > 0) || !(area > 0)) return false;
    float dist = std::sqrt(dist2);
    Vector3f wi = d / dist;
    float cos_light = -dot(n, wi);
    if (both_faces) cos_light = std::fabs(cos_light);
    if (cos_light <= 0) return false;
    float pdf = dist2 / (cos_light * area);
    if (!std::isfinite(pdf)) return false;
    *s = LightLiSample{radiance, wi, p, pdf, false, false};
    return true;
}

// Points this close to a sphere (relative to r^2) or inside it take the sphere by area: the cone
// it subtends degenerates there, and a point on an emitting sphere is often the reference.
constexpr float kSphereAreaMargin = 1e-3f;

bool sphere_by_area(const SphereLight& sphere, const Point3f& ref) {
    Vector3f d = ref - sphere.center;
    return dot(d, d) <= sphere.radius * sphere.radius * (1 + kSphereAreaMargin);
}

// The radiance of a point light blurred into a sphere: intensity I = pi r^2 L.
Color blurred_radiance(const SphericalPointLight& l) {
    return l.intensity * (1.0f / (kPi * l.radius * l.radius));
}

}  // namespace

bool is_delta_light(const Light& light) {
    return std::holds_alternative<PointLight>(light) ||
           std::holds_alternative<DirectionalLight>(light);
}

bool sample_li(const Light& light, const Point3f& ref, Point2f u, float u_pick, LightLiSample* s) {
    if (const auto* point = std::get_if<PointLight>(&light)) {
        Vector3f d = point->position - ref;
        float dist2 = dot(d, d);
        if (!(dist2 > 0)) return false;
        *s = LightLiSample{
            point->intensity * (1 / dist2), d / std::sqrt(dist2), point->position, 1, true, false};
        return true;
    }
    if (const auto* dir = std::get_if<DirectionalLight>(&light)) {
        *s = LightLiSample{dir->intensity, -dir->direction, Point3f(), 1, true, true};
        return true;
    }
    if (const auto* disk = std::get_if<DistantDiskLight>(&light)) {
        *s = LightLiSample{disk->radiance, sample_distant_disk(*disk, u), Point3f(),
                           1 / solid_angle(*disk), false, true};
        return true;
    }
    if (const auto* blurred = std::get_if<SphericalPointLight>(&light)) {
        Vector3f wi;
        Point3f target;
        float one_minus_cos =
            sample_sphere_cone(ref, blurred->center, blurred->radius, u, &wi, &target);
        if (one_minus_cos < 0) {  // inside: the point light it stands for
            Vector3f d = blurred->center - ref;
            float dist2 = dot(d, d);
            if (!(dist2 > 0)) return false;
            *s = LightLiSample{blurred->intensity * (1 / dist2),
                               d / std::sqrt(dist2),
                               blurred->center,
                               1,
                               true,
                               false};
            return true;
        }
        if (!(one_minus_cos > 0)) return false;
        *s = LightLiSample{blurred_radiance(*blurred),    wi,    target,
                           1 / (2 * kPi * one_minus_cos), false, false};
        return true;
    }
    if (const auto* sphere = std::get_if<SphereLight>(&light)) {
        if (sphere_by_area(*sphere, ref)) {
            Vector3f n = sample_uniform_sphere(u);
            return area_li(ref, sphere->center + n * sphere->radius, Normal3f(n),
                           4 * kPi * sphere->radius * sphere->radius, sphere->radiance,
                           sphere->emits_both_faces, s);
        }
        Vector3f wi;
        Point3f target;
        float one_minus_cos =
            sample_sphere_cone(ref, sphere->center, sphere->radius, u, &wi, &target);
        if (!(one_minus_cos > 0)) return false;
        *s = LightLiSample{
            sphere->radiance, wi, target, 1 / (2 * kPi * one_minus_cos), false, false};
        return true;
    }
    if (const auto* rect = std::get_if<RectLight>(&light)) {
        if (!rect->emits_both_faces && dot(rect->normal, ref - rect->corner) <= 0) return false;
        SphericalRectangle sr;
        if (rect_by_solid_angle(*rect, ref, &sr)) {
            Point3f p = sample_spherical_rectangle(sr, u);
            Vector3f d = p - ref;
            float dist = length(d);
            if (!(dist > 0)) return false;
            *s = LightLiSample{rect->radiance, d / dist, p, 1 / solid_angle(sr), false, false};
            return true;
        }
        Point3f p = rect->corner + rect->edge_u * u.x + rect->edge_v * u.y;
        return area_li(ref, p, rect->normal, rect->area, rect->radiance, rect->emits_both_faces, s);
    }
    if (const auto* disk = std::get_if<DiskLight>(&light))
        return area_li(ref, point_on_disk(*disk, u), disk->normal, disk_area(*disk),
                       disk->radiance, disk->emits_both_faces, s);
    const auto& tris = std::get<TriangleLight>(light);
    size_t i = tris.by_area.sample(u_pick);
    return area_li(ref, point_on_triangle(tris, i, u), tris.normals[i], tris.area, tris.radiance,
                   tris.emits_both_faces, s);
}

float pdf_li(const Light& light, const Point3f& ref, const Point3f& p, const Normal3f& n) {
    if (const auto* blurred = std::get_if<SphericalPointLight>(&light)) {
        Vector3f wi;
        Point3f target;
        float omc =
            sample_sphere_cone(ref, blurred->center, blurred->radius, Point2f(0, 0), &wi, &target);
        return omc > 0 ? 1 / (2 * kPi * omc) : 0;
    }
    if (const auto* sphere = std::get_if<SphereLight>(&light)) {
        if (sphere_by_area(*sphere, ref))
            return area_pdf(ref, p, n, 4 * kPi * sphere->radius * sphere->radius,
                            sphere->emits_both_faces);
        Vector3f wi;
        Point3f target;
        float omc =
            sample_sphere_cone(ref, sphere->center, sphere->radius, Point2f(0, 0), &wi, &target);
        return omc > 0 ? 1 / (2 * kPi * omc) : 0;
    }
    if (const auto* rect = std::get_if<RectLight>(&light)) {
        if (!rect->emits_both_faces && dot(rect->normal, ref - rect->corner) <= 0) return 0;
        SphericalRectangle sr;
        if (rect_by_solid_angle(*rect, ref, &sr)) return 1 / solid_angle(sr);
        return area_pdf(ref, p, rect->normal, rect->area, rect->emits_both_faces);
    }
    if (const auto* disk = std::get_if<DiskLight>(&light))
        return area_pdf(ref, p, disk->normal, disk_area(*disk), disk->emits_both_faces);
    if (const auto* tris = std::get_if<TriangleLight>(&light))
        return area_pdf(ref, p, n, tris->area, tris->emits_both_faces);
    if (const auto* disk = std::get_if<DistantDiskLight>(&light)) return 1 / solid_angle(*disk);
    return 0;  // point and directional lights: deltas
}

float light_power(const Light& light, float scene_radius) {
    if (const auto* point = std::get_if<PointLight>(&light))
        return 4 * kPi * luminance(point->intensity);
    if (const auto* dir = std::get_if<DirectionalLight>(&light))
        return kPi * scene_radius * scene_radius * luminance(dir->intensity);
    if (const auto* blurred = std::get_if<SphericalPointLight>(&light))
        return 4 * kPi * luminance(blurred->intensity);
    if (const auto* disk = std::get_if<DistantDiskLight>(&light))
        return kPi * scene_radius * scene_radius * solid_angle(*disk) * luminance(disk->radiance);
    if (const auto* sphere = std::get_if<SphereLight>(&light))
        return (sphere->emits_both_faces ? 2 : 1) * 4 * kPi * kPi * sphere->radius *
               sphere->radius * luminance(sphere->radiance);
    if (const auto* rect = std::get_if<RectLight>(&light))
        return (rect->emits_both_faces ? 2 : 1) * kPi * rect->area * luminance(rect->radiance);
    if (const auto* disk = std::get_if<DiskLight>(&light))
        return (disk->emits_both_faces ? 2 : 1) * kPi * disk_area(*disk) * luminance(disk->radiance);
    const auto& tris = std::get<TriangleLight>(light);
    return (tris.emits_both_faces ? 2 : 1) * kPi * tris.area * luminance(tris.radiance);
}

namespace {

// A photon leaving a surface point p of unit normal n (and -n too when both faces emit) by the
// cosine; radiance L over `area`. Power: L A pi, twice that for two faces.
bool surface_emission(const Point3f& p, const Normal3f& n, float area, const Color& radiance,
                      bool both_faces, Point2f u, LightEmission* e) {
    Vector3f normal = to_vector(n);
    float faces = 1;
    if (both_faces) {
        // The first half of u.x picks the front, the second the back, each rescaled to [0, 1).
        faces = 2;
        if (u.x < 0.5f) {
            u.x *= 2;
        } else {
            u.x = std::min(2 * u.x - 1, 0x1.fffffep-1f);
            normal = -normal;
        }
    }
    Vector3f local = sample_cosine_hemisphere(u);
    if (!(local.z > 0)) return false;
    e->direction = normalize(Frame::from_z(normal).from_local(local));
    // Off the surface, so that the photon does not hit the emitter's own shape at once.
    float scale = 1 + std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    e->origin = p + normal * (1e-5f * scale);
    e->power = radiance * (faces * kPi * area);
    return area > 0;
}

// A photon travelling along the unit direction d from a disk of radius R facing it, centred
// R beyond the scene's centre: it crosses the bounding sphere as parallel light does.
void parallel_emission(const Point3f& center, float radius, const Vector3f& d, Point2f u,
                       const Color& irradiance, LightEmission* e) {
    Vector3f s, t;
    coordinate_system(d, &s, &t);
    Point2f q = sample_uniform_disk_concentric(u);
    e->origin = center - d * radius + (s * q.x + t * q.y) * radius;
    e->direction = d;
    e->power = irradiance * (kPi * radius * radius);
}

}  // namespace

bool sample_emission(const Light& light, const Point3f& center, float scene_radius,
                     Point2f u_position, Point2f u_direction, float u_pick, LightEmission* e) {
    if (const auto* point = std::get_if<PointLight>(&light)) {
        e->origin = point->position;
        e->direction = sample_uniform_sphere(u_direction);
        e->power = point->intensity * (4 * kPi);
        return true;
    }
    if (const auto* dir = std::get_if<DirectionalLight>(&light)) {
        parallel_emission(center, scene_radius, normalize(dir->direction), u_position,
                          dir->intensity, e);
        return true;
    }
    if (const auto* disk = std::get_if<DistantDiskLight>(&light)) {
        parallel_emission(center, scene_radius, -sample_distant_disk(*disk, u_direction),
                          u_position, disk->radiance * solid_angle(*disk), e);
        return true;
    }
    if (const auto* blurred = std::get_if<SphericalPointLight>(&light)) {
        // A sphere of radiance I / (pi r^2): 4 pi I, the point light's power.
        Vector3f n = sample_uniform_sphere(u_position);
        return surface_emission(blurred->center + n * blurred->radius, Normal3f(n),
                                4 * kPi * blurred->radius * blurred->radius,
                                blurred_radiance(*blurred), false, u_direction, e);
    }
    if (const auto* sphere = std::get_if<SphereLight>(&light)) {
        Vector3f n = sample_uniform_sphere(u_position);
        return surface_emission(sphere->center + n * sphere->radius, Normal3f(n),
                                4 * kPi * sphere->radius * sphere->radius, sphere->radiance,
                                sphere->emits_both_faces, u_direction, e);
    }
    if (const auto* rect = std::get_if<RectLight>(&light))
        return surface_emission(rect->corner + rect->edge_u * u_position.x +
                                    rect->edge_v * u_position.y,
                                rect->normal, rect->area, rect->radiance, rect->emits_both_faces,
                                u_direction, e);
    if (const auto* disk = std::get_if<DiskLight>(&light))
        return surface_emission(point_on_disk(*disk, u_position), disk->normal, disk_area(*disk),
                                disk->radiance, disk->emits_both_faces, u_direction, e);
    const auto& tris = std::get<TriangleLight>(light);
    size_t i = tris.by_area.sample(u_pick);
    return surface_emission(point_on_triangle(tris, i, u_position), tris.normals[i], tris.area,
                            tris.radiance, tris.emits_both_faces, u_direction, e);
}

bool sample_environment_emission(const Environment& environment, const Point3f& center,
                                 float scene_radius, Point2f u_position, Point2f u_direction,
                                 LightEmission* e) {
    Vector3f wi;
    Color L;
    float pdf = 0;
    if (!environment.sample(u_direction, &wi, &L, &pdf) || !(pdf > 0)) return false;
    parallel_emission(center, scene_radius, -wi, u_position, L * (1 / pdf), e);
    return true;
}

}  // namespace lucent
