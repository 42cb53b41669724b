// SPDX-License-Identifier: MIT
// The format-neutral description of a scene that every reader fills in; build_scene() turns it
// into the runtime Scene. Every entity remembers where in which file it was written.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lucent/core/color.h"
#include "lucent/core/error.h"
#include "lucent/core/transform.h"
#include "lucent/core/vector.h"
#include "lucent/geometry/mesh.h"
#include "lucent/scene/animation.h"

namespace lucent {

struct CameraDesc {
    Point3f from{0, 0, 0};
    Point3f at{0, 0, -1};
    Vector3f up{0, 1, 0};
    float fov = 45;  ///< Degrees, across the shorter image side.
    float hither = 0;
    int width = 512, height = 512;
    float aperture = 0;        ///< Lens radius (world units); 0 is a pinhole, all in focus.
    float focus_distance = 0;  ///< Distance of the sharp plane along the view; 0: |at - from|.
    float shutter_open = 0, shutter_close = 0;  ///< Times the eye rays are spread over.
    // The physical camera (docs/photography.md): the image's exposure follows from ISO, shutter
    // time and f-number by EV100 = log2(N^2 / t * 100 / S).
    bool physical = false;       ///< iso, f_number or a shutter time was given.
    float iso = 100;             ///< S, the sensor's sensitivity.
    float exposure_time = 0;     ///< t, seconds; 0: the shutter interval's length, else 1/125.
    float f_number = 16;         ///< N; with focal_length it also sets the lens's aperture.
    bool f_number_set = false;
    float focal_length = 0;      ///< Millimetres; 0: none (fov gives the field of view).
    float sensor = 36;           ///< Millimetres across the image's longer side (full frame).
    bool fov_set = false;
    float meters_per_unit = 1;   ///< The scene's unit, for the aperture a focal length gives.
    bool vignetting = false;     ///< Natural vignetting: cos^4 of the angle off the axis.
    SourceLoc loc;
};

struct TextureDesc {
    enum class Kind { Checker, Image, Noise } kind = Kind::Checker;
    std::string name;
    Color even{1, 1, 1}, odd{0, 0, 0};  ///< Checker colours; noise lerps from even to odd.
    float size = 1;       ///< Checker cell edge (world units, or uv units when not solid).
    bool solid = true;    ///< Checker: 3D cells in space; false: 2D cells in uv.
    std::string file;     ///< Image: the file, resolved against the scene's folder.
    std::string wrap = "repeat";  ///< Image: repeat, clamp or mirror.
    float scale_u = 1, scale_v = 1;  ///< Image: uv repeats.
    float noise_scale = 1;  ///< Noise: frequency.
    int octaves = 4;        ///< Noise: octaves summed.
    SourceLoc loc;
};

/// Parameters of Whitted's model: I = ka C Ia + sum_l vis (kd C N.L + ks (R.V)^shine) Il
/// + kr I_reflected + kt I_transmitted.
struct MaterialDesc {
    std::string name;
    Color color{1, 1, 1};      ///< Diffuse (and ambient) colour C.
    std::string texture;       ///< Name of a texture replacing `color`, or empty.
    std::string specular_texture;  ///< Name of a texture scaling `specular`, or empty.
    std::string diffuse_texture;   ///< Name of a texture scaling `diffuse` (its grey), or empty.
    std::string reflection_texture;  ///< Name of a texture scaling `reflection`, or empty.
    std::string transmission_texture;  ///< Name of a texture scaling `transmission`, or empty.
    std::string shininess_texture;     ///< Name of a texture scaling `shininess` (grey), or empty.
    float ambient = 0.1f;      ///< ka
    float diffuse = 1.0f;      ///< kd
    Color specular{0, 0, 0};   ///< ks: weight of the highlight.
    float shininess = 32;      ///< Phong exponent of the highlight.
    Color reflection{0, 0, 0};    ///< kr: weight of the mirror-reflected ray.
    Color transmission{0, 0, 0};  ///< kt: weight of the refracted ray.
    float ior = 1;             ///< Index of refraction inside relative to outside.
    bool two_sided = true;     ///< Shade back faces as front faces (the normal turns to the viewer).
    bool fresnel = false;      ///< Split kt into reflection and refraction by Fresnel's equations.
    Color emission{0, 0, 0};   ///< Radiance the surface gives off; emitting shapes are lights.
    float roughness = 0;       ///< Blur of the reflected ray: 0 a mirror, 1 very rough.
    float transmission_roughness = 0;  ///< Blur of the refracted ray (translucency).
    bool two_sided_set = false;  ///< two_sided was written: emitters then emit from both faces.
    /// A physically based material (path tracing): diffuse, conductor, dielectric,
    /// thin_dielectric, plastic or principled; empty for Whitted's model (mapped, in path mode,
    /// as docs/path-tracing.md says). Typed materials use color, roughness (GGX, perceptual),
    /// ior, emission and the fields below.
    std::string type;
    std::string metal;       ///< Conductor: a named metal (gold, silver, copper, aluminium).
    bool has_eta_k = false;  ///< Conductor: eta and k were given.
    Color eta{1, 1, 1}, k{0, 0, 0};  ///< Conductor: complex index of refraction per channel.
    float metallic = 0;              ///< Principled: 0 dielectric, 1 metal.
    float transmission_weight = 0;   ///< Principled: share of the dielectric part refracted.
    std::string roughness_texture;   ///< Scales roughness by the texture's grey.
    std::string metallic_texture;    ///< Scales metallic by the texture's grey.
    std::string emission_texture;    ///< Scales emission by the texture's colour.
    std::string normal_texture;      ///< A tangent-space normal map (read as linear data).
    std::string bump_texture;        ///< A height map (its grey), instead of a normal map.
    float bump_scale = 1;            ///< World units of displacement per unit of height.
    std::string alpha_texture;       ///< Coverage: its alpha channel, or its grey.
    float alpha_cutoff = 0.5f;       ///< Cut out where the coverage is below this.
    SourceLoc loc;
};

/// A light. Point and directional lights follow Whitted's model (no falloff); a point light with
/// a radius keeps its brightness but casts soft shadows. Rect, disk and sphere lights are area
/// emitters of radiance `color`: they are visible shapes too, unless `visible` is false.
struct LightDesc {
    enum class Kind { Point, Directional, Rect, Disk, Sphere } kind = Kind::Point;
    Point3f position;              ///< Point light, or the centre of a disk or sphere.
    Vector3f direction{0, 0, -1};  ///< Direction the light travels (directional lights).
    Color color{1, 1, 1};          ///< Intensity (point, directional) or radiance (area).
    float radius = 0;              ///< Point (soft shadows), disk, sphere.
    Point3f corner;                ///< Rect: corner + s edge_u + t edge_v, s, t in [0, 1].
    Vector3f edge_u{1, 0, 0}, edge_v{0, 1, 0};
    Vector3f normal{0, 0, -1};     ///< Disk: the side it emits to.
    bool two_sided = false;        ///< Rect, disk: emit from both faces.
    bool visible = true;           ///< Rect, disk, sphere: also a shape that rays see.
    float angle = 0;               ///< Directional: angular diameter, degrees (0: a delta light).
    SourceLoc loc;
};

/// Light from outside the scene: a latitude-longitude HDR map or Preetham's daylight sky
/// (the constant `background` is the third kind, kept in SceneDesc::background).
struct EnvironmentDesc {
    enum class Kind { None, Map, Sky } kind = Kind::None;
    std::string file;        ///< Map: .exr, .hdr or .pfm, resolved against the scene's folder.
    float rotation = 0;      ///< Degrees about +Y (right-handed).
    float intensity = 1;     ///< Scales the radiance (and the sun's).
    Vector3f sun{0, 1, 0};   ///< Sky: unit direction towards the sun.
    float turbidity = 3;     ///< Sky: 2 very clear, 3 clear, 6 hazy.
    bool sun_disk = true;    ///< Sky: the sun as a distant disk light.
    int resolution = 512;    ///< Sky: width of the map it is baked into (height half).
    SourceLoc loc;
};

struct ShapeDesc {
    enum class Kind : uint8_t { Sphere, Plane, Polygon, Patch, Triangle, Cone, Mesh, Disk };
    Kind kind = Kind::Sphere;
    std::string material;
    Transform world_from_object;  ///< Placement (composed through groups); at time 0 if moving.
    bool transformed = false;     ///< world_from_object is not the identity.
    bool moving = false;          ///< Placed at world_from_object_end at time 1 (lerped between).
    Transform world_from_object_end;  ///< Placement at time 1 (`transform_end`); when moving.
    std::string file;             ///< Mesh: the mesh file, resolved against the scene's folder.
    /// Mesh: the file already read (a quick look reads it to frame the camera), or null.
    std::shared_ptr<TriangleMesh> preloaded;
    Point3f center;              ///< Sphere, disk.
    float radius = 1;            ///< Sphere (negative: visible from inside only), disk.
    float inner_radius = 0;      ///< Disk: radius of the hole (0: none).
    Normal3f normal{0, 0, 1};    ///< Plane: A, B, C. Disk: the front side.
    float offset = 0;            ///< Plane: D.
    std::vector<Point3f> points;     ///< Polygon, patch, triangle.
    std::vector<Normal3f> normals;   ///< Patch: one per point.
    Point3f base, apex;              ///< Cone.
    float base_radius = 1, apex_radius = 1;  ///< Cone (both negative: visible from inside).
    std::string polygon_test;        ///< Polygon: crossings or angle_sum; empty: the render's.
    SourceLoc loc;
};

/// Polygons, patches and spheres read one by one (NFF's p, pp and s), kept as compactly as a
/// mesh: a ShapeDesc each would cost a kilobyte, and reading SPD's balls spent most of its time
/// making them. build_scene checks and places them in the file's order: each one before
/// desc.shapes[shapes_before].
struct PolygonListDesc {
    struct Entry {
        uint32_t first = 0;          ///< Its first point in `points`; a sphere's index in `spheres`.
        uint32_t count : 30 = 0;     ///< Its points (a sphere: 1).
        uint32_t patch : 1 = 0;      ///< Smooth: normals[first, first + count) are its normals.
        uint32_t sphere : 1 = 0;     ///< The sphere spheres[first].
        int material = 0;            ///< Index into SceneDesc::materials.
        int line = 0;                ///< Its command's line in SceneDesc::source.
        uint32_t shapes_before = 0;  ///< How many ShapeDescs were read before it.
    };
    /// A sphere's centre and radius (negative: visible from inside only).
    struct Sphere {
        Point3f center;
        float radius = 0;
    };
    std::vector<Entry> entries;
    std::vector<Point3f> points;
    std::vector<Sphere> spheres;
    /// Empty while there are no patches, then one per point (zero for flat polygons' points).
    std::vector<Normal3f> normals;

    size_t size() const { return entries.size(); }
    bool empty() const { return entries.empty(); }
};

/// How the path tracer finds light: both strategies weighed by MIS (the default), or one alone
/// (for teaching and for tests that both converge to the same image). BSDF sampling alone
/// cannot find point and directional lights, so those are always sampled.
enum class PathSampling { Mis, Light, Bsdf };

/// How the recursion is run; NFF scenes default to SPD's rules, others to Lucent's.
struct RenderSettings {
    int max_depth = 8;               ///< Longest ray path, counting the eye ray as depth 1.
    float min_weight = 1.0f / 256;   ///< Rays whose accumulated weight falls below are not traced.
    bool spd_rules = false;          ///< Spawn reflection rays on every Ks > 0 or T > 0 hit.
    int spp = 1;                     ///< Samples per pixel (1: through the pixel's centre).
    std::string sampler = "sobol";   ///< independent, stratified or sobol.
    uint32_t seed = 0;               ///< Changes every random number of the render.
    std::string filter = "box";      ///< box, tent, gaussian or mitchell.
    float filter_radius = 0;         ///< Pixels; 0 takes the filter's own default.
    float adaptive_threshold = 0;    ///< > 0: refine pixels whose samples disagree by more.
    int max_spp = 0;                 ///< Most samples a refined pixel takes (0: 16 x spp).
    float light_radius = 0;          ///< > 0: point lights become spheres of this radius.
    std::string integrator;          ///< whitted, path or sppm; empty: whitted.
    float clamp = 0;                 ///< > 0: path samples' radiance is clamped to this.
    int rr_depth = 3;                ///< Path segments before Russian roulette may end a path.
    PathSampling path_sampling = PathSampling::Mis;
    std::string polygon_test = "crossings";  ///< Inside test of polygons: crossings, angle_sum.
    int photons = 0;                 ///< SPPM: photons per iteration (0: one per pixel).
    float sppm_radius = 0;           ///< SPPM: initial radius (0: from the scene's size).
    float sppm_alpha = 2.0f / 3;     ///< SPPM: the share of new photons kept, in (0, 1).
};

/// How the image is developed for display (docs/photography.md): the tone operator and its
/// parameters. Only PNG and PPM outputs are developed; EXR and PFM stay scene-linear.
struct ToneMapSettings {
    std::string op = "clamp";    ///< clamp, reinhard, reinhard-local, ward, aces, khronos-neutral
    float exposure = 0;          ///< Stops: the image is scaled by 2^exposure before the operator.
    bool auto_exposure = false;  ///< Choose the exposure that maps the log-average to `key`.
    float key = 0.18f;           ///< Reinhard's key a (> 0); also auto exposure's target.
    float white = 0;             ///< Reinhard's L_white (> 0); 0: the largest scaled luminance.
    float display_max = 100;     ///< Ward: the display's maximum luminance, cd/m^2 (> 0).
    float phi = 8;               ///< Reinhard's local operator: the sharpening parameter (>= 0).
    float epsilon = 0.05f;       ///< Reinhard's local operator: scale-selection threshold (> 0).
};

/// An animation (docs/animation.md): frames first..last, over which camera values and shape
/// transforms may be keyed. A description is read at one frame, with every key evaluated there.
struct AnimationDesc {
    bool present = false;  ///< The scene has an `animation:` map.
    int first = 1, last = 1;
    Interpolation interpolation = Interpolation::Linear;
    double frame = 1;  ///< The frame the keys were evaluated at.
    int tracks = 0;    ///< Keyed things: the camera's keys count once, each transform_keys once.
    SourceLoc loc;
};

struct SceneDesc {
    std::string source;  ///< The file it was read from.
    AnimationDesc animation;
    CameraDesc camera;
    Color background{0, 0, 0};
    EnvironmentDesc environment;
    Color ambient{1, 1, 1};  ///< Ambient light intensity Ia.
    bool ambient_set = false;  ///< The scene gave `ambient` (which path tracing ignores).
    SourceLoc ambient_loc;
    std::vector<LightDesc> lights;
    std::vector<TextureDesc> textures;
    std::vector<MaterialDesc> materials;
    std::vector<ShapeDesc> shapes;
    PolygonListDesc polygons;  ///< NFF's polygons and patches (other readers use shapes).
    RenderSettings settings;
    ToneMapSettings tonemap;  ///< The `tonemap:` map of a YAML scene.
};

}  // namespace lucent
