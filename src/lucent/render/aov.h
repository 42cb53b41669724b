// SPDX-License-Identifier: MIT
// Debug images ("AOVs"): depth, normals, albedo, ids, ray-tree counts, BVH nodes and acne, from
// one un-jittered sample through each pixel centre, traced after the beauty render.
#pragma once

#include <string>
#include <vector>

#include "lucent/geometry/primitive.h"
#include "lucent/render/film.h"

namespace lucent {

struct Scene;

/// The debug images `lucent render --aov NAME` can write.
enum class AovKind { Depth, Normal, Albedo, Object, Material, Hits, RayDepth, BvhNodes, Acne };

/// Every kind, in the order of the documentation.
inline constexpr AovKind kAllAovKinds[] = {
    AovKind::Depth, AovKind::Normal,   AovKind::Albedo,   AovKind::Object, AovKind::Material,
    AovKind::Hits,  AovKind::RayDepth, AovKind::BvhNodes, AovKind::Acne};

/// "depth", "normal", "albedo", "object", "material", "hits", "ray_depth", "bvh_nodes", "acne".
const char* aov_name(AovKind kind);

/// The kind called `name`; false if there is none.
bool parse_aov_kind(const std::string& name, AovKind* kind);

/// Every name, as "depth, normal, ...", for usage messages.
std::string aov_names();

/// The kinds named by `names`, each a name or a comma list ("depth,normal"), duplicates
/// dropped, order kept; throws std::invalid_argument naming an unknown one and the known ones.
std::vector<AovKind> parse_aov_list(const std::vector<std::string>& names);

/// Where the AOV goes beside the image `output`: "img.png" -> "img.depth.png".
std::string aov_path(const std::string& output, AovKind kind);

/// What the debug pass learns about one pixel. Ids and counts are -1 / 0 where the eye ray
/// misses; bvh_nodes counts even then (the boxes the ray was tested against).
struct AovPixel {
    bool hit = false;   ///< The eye ray hit something.
    float depth = 0;    ///< Distance along the eye ray to the first hit (0 on a miss).
    Normal3f normal;    ///< World-space shading normal at the first hit, turned to the viewer.
    Color albedo;       ///< The surface colour at the first hit: material colour or texture.
    int object = -1;    ///< Scene::shape_of of the first hit (see object_id).
    int material = -1;  ///< Material index of the first hit.
    int hits = 0;       ///< Rays of the pixel's tree that hit something, shadow rays included.
    int ray_depth = 0;  ///< Deepest level traced (eye ray 1); 0 when the eye ray misses.
    int bvh_nodes = 0;  ///< Nodes (interior and leaf) of Lucent's BVH the eye ray visited.
    bool acne = false;  ///< A ray spawned at the first hit re-hit its own primitive too close.
};

/// The debug pass's result: one AovPixel per pixel, row 0 at the top.
struct AovBuffer {
    int width = 0, height = 0;
    std::vector<AovPixel> pixels;
    AovPixel& at(int x, int y) { return pixels[size_t(y) * width + x]; }
    const AovPixel& at(int x, int y) const { return pixels[size_t(y) * width + x]; }
};

/// An id for the object hit: Scene::shape_of (the shape's index in the scene file's order, the
/// visible area lights after them), or where that is unknown, shape_info.size() plus a dense
/// index by primitive kind and index (a mesh instance counts as one object).
int object_id(const Scene& scene, const SurfaceHit& hit);

/// Largest distance at which a ray spawned at `origin` that meets the same primitive again
/// counts as acne: max(8 p_error, 1e-4 scene_size) (see docs/debug-images.md for why).
float acne_distance_bound(const SurfaceHit& origin, float scene_size);

/// True if `next`, the hit of a ray spawned at `origin`, is on the same primitive (same kind,
/// index and mesh instance) at a distance t <= bound: self-intersection, not a real second hit.
bool is_self_hit(const SurfaceHit& origin, const SurfaceHit& next, float bound);

/// The diagonal of the box around the bounded shapes and the camera: the scene's size.
float scene_size(const Scene& scene);

/// Traces the debug sample of pixel (x, y): sample 0 of the scene's sampler, through the pixel
/// centre. count_bvh_nodes needs the scene's accelerator to be Lucent's BVH.
AovPixel trace_aov_pixel(const Scene& scene, int x, int y, float scene_size, bool count_bvh_nodes);

/// The debug pass over the whole image on `threads` threads; throws std::invalid_argument if
/// count_bvh_nodes is asked of another accelerator than Lucent's BVH (--accel embree, linear).
AovBuffer render_aovs(const Scene& scene, bool count_bvh_nodes, int threads);

/// The raw values of one AOV, for .pfm (and .exr): scalars repeated in R, G and B.
Film aov_values(const AovBuffer& aovs, AovKind kind);

/// The AOV as a picture for .png and .ppm: counts and depth through the turbo ramp with a legend
/// strip below, normals as 0.5 + 0.5 n, albedo as is, ids as hashed colours, acne in red over
/// a dimmed grey albedo.
Film aov_preview(const AovBuffer& aovs, AovKind kind);

/// Writes the beauty image (times 2^exposure) to `output` and each AOV beside it (aov_path),
/// raw for .pfm, previews for .png and .ppm. With an .exr output, the AOVs become layers of the
/// one file instead. Each file is written atomically; if one fails, those already written are
/// removed and the Error is rethrown.
void write_image_with_aovs(const Film& beauty, const std::string& output, float exposure,
                           const AovBuffer& aovs, const std::vector<AovKind>& kinds);

}  // namespace lucent
