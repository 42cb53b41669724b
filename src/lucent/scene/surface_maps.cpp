// SPDX-License-Identifier: MIT
// Normal and bump mapping in the tangent frame of the uv derivatives; cut-outs by coverage.
#include "lucent/scene/surface_maps.h"

#include <cmath>

#include "lucent/core/math.h"
#include "lucent/geometry/offset.h"
#include "lucent/scene/scene.h"

namespace lucent {

bool uv_derivatives(const Scene& scene, const SurfaceHit& hit, Vector3f* dpdu, Vector3f* dpdv) {
    const ShapeSet& s = scene.shapes;
    auto sphere = [&](const Point3f& center, float radius) {
        Vector3f d = normalize(hit.p - center);
        // u = 0.5 + atan2(-dz, dx) / 2pi and v = 0.5 + asin(dy) / pi (sphere_uv).
        float ring = std::sqrt(std::max(0.0f, 1 - d.y * d.y));
        if (!(ring > 1e-4f)) return false;
        *dpdu = Vector3f(d.z, 0, -d.x) * (2 * kPi * radius);
        *dpdv = (Vector3f(0, 1, 0) - d * d.y) * (kPi * radius / ring);
        return true;
    };
    switch (kind_of(hit.prim)) {
        case PrimKind::Triangle: {
            if (hit.instance >= s.instances.size()) return false;
            const MeshInstance& inst = s.instances[hit.instance];
            const TriangleMesh& mesh = s.meshes[inst.mesh];
            if (mesh.uvs.empty()) return false;
            const uint32_t* idx = &mesh.indices[3 * size_t(hit.prim.index)];
            const auto &t0 = mesh.uvs[idx[0]], &t1 = mesh.uvs[idx[1]], &t2 = mesh.uvs[idx[2]];
            Vector3f e1 = mesh.positions[idx[1]] - mesh.positions[idx[0]];
            Vector3f e2 = mesh.positions[idx[2]] - mesh.positions[idx[0]];
            float du1 = t1[0] - t0[0], dv1 = t1[1] - t0[1];
            float du2 = t2[0] - t0[0], dv2 = t2[1] - t0[1];
            float det = du1 * dv2 - du2 * dv1;
            if (!(std::fabs(det) > 1e-12f)) return false;  // the triangle's uvs are collinear
            float inv = 1 / det;
            *dpdu = (e1 * dv2 - e2 * dv1) * inv;
            *dpdv = (e2 * du1 - e1 * du2) * inv;
            if (!inst.identity) {
                Transform t = world_from_object_at(inst, hit.time);
                *dpdu = t(*dpdu);
                *dpdv = t(*dpdv);
            }
            return is_finite(*dpdu) && is_finite(*dpdv);
        }
        case PrimKind::Plane:
        case PrimKind::Polygon:
            // plane_uv: world coordinates along coordinate_system's tangents of the normal.
            coordinate_system(normalize(to_vector(hit.ng)), dpdu, dpdv);
            return true;
        case PrimKind::Sphere: {
            const Sphere& sp = s.spheres[hit.prim.index];
            return sphere(sp.center, sp.radius);
        }
        case PrimKind::MovingSphere: {
            Sphere sp = sphere_at(s.moving_spheres[hit.prim.index], hit.time);
            return sphere(sp.center, sp.radius);
        }
        default:
            return false;
    }
}

namespace {

// The normal of a bump map: the surface displaced along n by scale * height (pbrt's BumpMap,
// without the change of n itself), its height differences taken half a texel apart.
Vector3f bumped_normal(const Scene& scene, const Material& m, const SurfaceHit& hit,
                       const Vector3f& n, Vector3f dpdu, Vector3f dpdv) {
    const Texture& bump = scene.textures[m.normal_texture];
    TexCoord tc = scene.tex_coord(hit);
    float du = 0.0005f, dv = 0.0005f;
    if (const auto* image = std::get_if<ImageTexture>(&bump); image && image->image) {
        du = 0.5f / std::max(1.0f, image->image->width * std::fabs(image->scale_u));
        dv = 0.5f / std::max(1.0f, image->image->height * std::fabs(image->scale_v));
    }
    float h = evaluate_scalar(bump, tc);
    TexCoord tu = tc, tv = tc;
    tu.u += du;
    tv.v += dv;
    float dh_du = (evaluate_scalar(bump, tu) - h) / du;
    float dh_dv = (evaluate_scalar(bump, tv) - h) / dv;
    dpdu = dpdu + n * (m.normal_scale * dh_du);
    dpdv = dpdv + n * (m.normal_scale * dh_dv);
    Vector3f bumped = cross(dpdu, dpdv);
    return dot(bumped, n) < 0 ? -bumped : bumped;
}

}  // namespace

Normal3f mapped_shading_normal(const Scene& scene, const Material& m, const SurfaceHit& hit) {
    if (m.normal_texture < 0) return hit.ns;
    Vector3f dpdu, dpdv;
    if (!uv_derivatives(scene, hit, &dpdu, &dpdv)) return hit.ns;
    const Vector3f n = to_vector(hit.ns);
    Vector3f mapped;
    if (m.normal_is_bump) {
        mapped = bumped_normal(scene, m, hit, n, dpdu, dpdv);
    } else {
        // Gram-Schmidt against the shading normal; the bitangent keeps dp/dv's side, so that
        // mirrored uvs still read the map's green as "up the texture".
        Vector3f t = dpdu - n * dot(n, dpdu);
        float length_t = length(t);
        if (!(length_t > 0)) return hit.ns;
        t = t / length_t;
        Vector3f b = cross(n, t);
        if (dot(b, dpdv) < 0) b = -b;
        Color c = evaluate(scene.textures[m.normal_texture], scene.tex_coord(hit));
        float x = (2 * c.r - 1) * m.normal_scale, y = (2 * c.g - 1) * m.normal_scale;
        float z = 2 * c.b - 1;
        mapped = t * x + b * y + n * z;
    }
    float len = length(mapped);
    // A texel pointing into the surface (bad data) or a degenerate frame keeps the normal.
    if (!(len > 0) || !std::isfinite(len) || !(dot(mapped, n) > 0)) return hit.ns;
    return Normal3f(mapped / len);
}

bool is_cut_out(const Scene& scene, const Material& m, const SurfaceHit& hit) {
    if (!m.has_cutout()) return false;
    float coverage = m.alpha;
    if (m.alpha_texture >= 0)
        coverage *= evaluate_coverage(scene.textures[m.alpha_texture], scene.tex_coord(hit));
    return coverage < m.alpha_cutoff;
}

bool occluded_with_cutouts(const Scene& scene, Ray ray) {
    if (!scene.has_cutouts) return scene.accel->occluded(ray);
    for (int i = 0; i < kMaxCutoutCrossings; ++i) {
        SurfaceHit hit;
        if (!scene.intersect(ray, &hit)) return false;
        if (!is_cut_out(scene, scene.materials[hit.material], hit)) return true;
        // On from the far side, to the same end point (as whitted.cpp's transmittance).
        ray = Ray{offset_origin(hit, ray.d), ray.d, 0.0f, ray.t_max - hit.t, ray.time};
    }
    return true;
}

bool looks_like_normal_map(const Image& image) {
    size_t count = image.pixels.size(), unit = 0;
    if (count == 0) return false;
    for (const Color& c : image.pixels) {
        Vector3f v(2 * c.r - 1, 2 * c.g - 1, 2 * c.b - 1);
        // 8-bit quantisation and filtered mip levels shorten the vectors a little.
        if (v.z > 0 && std::fabs(length(v) - 1) < 0.2f) ++unit;
    }
    return unit >= count * 9 / 10;
}

}  // namespace lucent
