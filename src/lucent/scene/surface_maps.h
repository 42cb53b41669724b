// SPDX-License-Identifier: MIT
// Maps that change a surface's geometry at shading time: tangent-space normal maps, bump maps and
// alpha cut-outs, with the shadow test that lets light through cut-out parts.
#pragma once

#include "lucent/core/ray.h"
#include "lucent/core/vector.h"
#include "lucent/geometry/primitive.h"

namespace lucent {

struct Image;
struct Material;
struct Scene;

/// How many cut-out surfaces a ray may pass through before it counts as blocked, so that a stack
/// of them cannot hang a renderer.
constexpr int kMaxCutoutCrossings = 128;

/// The derivatives of the hit point along the shape's texture coordinates (Scene::tex_coord), in
/// world space: a triangle's from its uvs, a plane's and polygon's tangent frame, a sphere's
/// longitude and latitude. False where there are none (meshes without uvs, cones, disks, poles).
bool uv_derivatives(const Scene& scene, const SurfaceHit& hit, Vector3f* dpdu, Vector3f* dpdv);

/// The shading normal after the material's tangent-space normal map (x along dp/du, y along
/// dp/dv, z along hit.ns) or bump map; unit and on the side of hit.ns. hit.ns itself when the
/// material has neither or the shape has no uv derivatives there.
Normal3f mapped_shading_normal(const Scene& scene, const Material& m, const SurfaceHit& hit);

/// True when the material's coverage (alpha times its alpha texture) at the hit is below its
/// cutoff: the ray goes on as if the surface were not there.
bool is_cut_out(const Scene& scene, const Material& m, const SurfaceHit& hit);

/// accel->occluded, except that cut-out parts of surfaces do not block the ray; only scenes with
/// Scene::has_cutouts pay for the closest-hit loop this takes.
bool occluded_with_cutouts(const Scene& scene, Ray ray);

/// True if the image, read as linear data, holds unit vectors 2c - 1 pointing out of the surface
/// (z > 0) nearly everywhere: a tangent-space normal map rather than a height map.
bool looks_like_normal_map(const Image& image);

}  // namespace lucent
