// SPDX-License-Identifier: MIT
// Turns a validated SceneDesc into per-kind shape arrays, material and light tables.
#include "lucent/scene/build_scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <unordered_map>

#include <fmt/format.h>

#include "lucent/accel/bvh_accel.h"
#include "lucent/core/memory_budget.h"
#if defined(LUCENT_WITH_EMBREE)
#include "lucent/accel/embree_accel.h"
#endif
#include "lucent/geometry/index_table.h"
#include "lucent/geometry/polygon.h"
#include "lucent/io/image_io.h"
#include "lucent/io/mesh_reader.h"
#include "lucent/scene/sky.h"
#include "lucent/scene/surface_maps.h"

namespace lucent {
namespace {

bool finite(const Point3f& p) { return is_finite(p); }
bool finite(const Vector3f& v) { return is_finite(v); }
bool finite(const Normal3f& n) { return is_finite(to_vector(n)); }
bool finite(const Color& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}
bool non_negative(const Color& c) { return c.r >= 0 && c.g >= 0 && c.b >= 0; }

void check(bool ok, const SourceLoc& loc, const std::string& message) {
    if (!ok) throw Error(loc, message);
}

Camera build_camera(const CameraDesc& c) {
    check(finite(c.from) && finite(c.at) && finite(c.up), c.loc,
          "camera position, target and up must be finite numbers");
    check(length(c.at - c.from) > 0, c.loc, "camera 'from' and 'at' are the same point");
    check(length(cross(normalize(c.at - c.from), c.up)) > 1e-6f, c.loc,
          "camera 'up' is zero or parallel to the viewing direction");
    check(c.fov > 0 && c.fov < 180, c.loc,
          fmt::format("field of view must lie strictly between 0 and 180 degrees, got {}", c.fov));
    check(c.hither >= 0 && std::isfinite(c.hither), c.loc, "hither must be a finite number >= 0");
    check(c.width >= 1 && c.height >= 1 && c.width <= 65536 && c.height <= 65536, c.loc,
          fmt::format("resolution must be between 1 and 65536 pixels a side, got {} x {}",
                      c.width, c.height));
    check(std::isfinite(c.aperture) && c.aperture >= 0, c.loc,
          "camera aperture must be a finite radius >= 0");
    check(std::isfinite(c.focus_distance) && c.focus_distance >= 0, c.loc,
          "camera focus_distance must be a finite distance > 0");
    check(std::isfinite(c.shutter_open) && std::isfinite(c.shutter_close) &&
              c.shutter_close >= c.shutter_open,
          c.loc, "camera shutter must be [open, close] with open <= close");
    float fov = c.fov, aperture = c.aperture;
    if (c.focal_length > 0) {
        // The sensor spans the image's longer side (Blender's "auto" fit); the field of view is
        // taken across the shorter side, as `fov` is.
        float half_long = std::atan(0.5f * c.sensor / c.focal_length);
        float shorter = float(std::min(c.width, c.height)), longer = float(std::max(c.width, c.height));
        fov = 2 * std::atan(std::tan(half_long) * shorter / longer) * 180 / kPi;
        // f-number N = focal length / aperture diameter, in the scene's units.
        if (c.f_number_set) aperture = 0.5f * c.focal_length * 1e-3f / c.meters_per_unit / c.f_number;
    }
    Camera camera(c.from, c.at, c.up, fov, c.hither, c.width, c.height);
    camera.set_lens(aperture, c.focus_distance > 0 ? c.focus_distance : length(c.at - c.from));
    camera.set_shutter(c.shutter_open, c.shutter_close);
    if (c.physical) {
        float t = c.exposure_time > 0 ? c.exposure_time
                  : c.shutter_close > c.shutter_open ? c.shutter_close - c.shutter_open
                                                     : 1.0f / 125;
        camera.set_photographic_exposure(c.iso, t, c.f_number);
    }
    camera.set_vignetting(c.vignetting);
    return camera;
}

// The material of a visible area light: it only emits.
Material emitter_material(const Color& radiance, bool two_sided) {
    Material m;
    m.color = Color(0);
    m.ambient = 0;
    m.diffuse = 0;
    m.emission = radiance;
    m.two_sided = two_sided;
    m.emits_both_faces = two_sided;
    m.bsdf = DiffuseBsdf{Color(0)};
    return m;
}

// Adds the light of a LightDesc. Visible area lights become emitting shapes instead (appended to
// `shapes`, with their materials and the materials' names appended): the lights of emitting
// shapes are made once all shapes exist, by add_emitter_lights.
void build_light(const LightDesc& l, float light_radius, std::vector<Light>& lights,
                 std::vector<Material>& materials, std::vector<std::string>& material_names,
                 std::vector<std::pair<ShapeDesc, int>>& shapes) {
    check(finite(l.color) && non_negative(l.color), l.loc,
          "light colour must be finite and non-negative");
    check(std::isfinite(l.radius) && l.radius >= 0, l.loc, "light radius must be a number >= 0");
    auto emitter = [&](ShapeDesc shape) {
        shape.loc = l.loc;
        materials.push_back(emitter_material(l.color, l.two_sided));
        material_names.push_back("(light at " + l.loc.to_string() + ")");
        shapes.emplace_back(std::move(shape), static_cast<int>(materials.size() - 1));
    };
    switch (l.kind) {
        case LightDesc::Kind::Point: {
            check(finite(l.position), l.loc, "light position must be finite");
            float r = l.radius > 0 ? l.radius : light_radius;
            if (r > 0)
                lights.emplace_back(SphericalPointLight{l.position, r, l.color});
            else
                lights.emplace_back(PointLight{l.position, l.color});
            return;
        }
        case LightDesc::Kind::Directional:
            check(finite(l.direction) && length(l.direction) > 0, l.loc,
                  "light direction must be finite and non-zero");
            check(std::isfinite(l.angle) && l.angle >= 0 && l.angle <= 90, l.loc,
                  "directional light angle must be between 0 and 90 degrees");
            if (l.angle > 0) {
                // The same irradiance as the delta light, spread over the disk's solid angle.
                DistantDiskLight disk = make_distant_disk(-l.direction, radians(l.angle) / 2, l.color);
                disk.radiance = l.color * (1 / solid_angle(disk));
                lights.emplace_back(disk);
            } else {
                lights.emplace_back(DirectionalLight{normalize(l.direction), l.color});
            }
            return;
        case LightDesc::Kind::Rect: {
            check(finite(l.corner) && finite(l.edge_u) && finite(l.edge_v), l.loc,
                  "rect light corner and edges must be finite");
            check(length(cross(l.edge_u, l.edge_v)) > 0, l.loc,
                  "rect light edges are zero or parallel: it has no area");
            if (!l.visible) {
                lights.emplace_back(
                    make_rect_light(l.corner, l.edge_u, l.edge_v, l.color, l.two_sided));
                return;
            }
            ShapeDesc quad;
            quad.kind = ShapeDesc::Kind::Polygon;
            quad.points = {l.corner, l.corner + l.edge_u, l.corner + l.edge_u + l.edge_v,
                           l.corner + l.edge_v};
            emitter(quad);
            return;
        }
        case LightDesc::Kind::Disk: {
            check(finite(l.position) && finite(l.normal) && length(l.normal) > 0, l.loc,
                  "disk light centre and normal must be finite, the normal non-zero");
            check(l.radius > 0, l.loc, "disk light needs a radius > 0");
            if (!l.visible) {
                lights.emplace_back(
                    make_disk_light(l.position, l.normal, l.radius, l.color, l.two_sided));
                return;
            }
            ShapeDesc disk;
            disk.kind = ShapeDesc::Kind::Disk;
            disk.center = l.position;
            disk.normal = Normal3f(normalize(l.normal));
            disk.radius = l.radius;
            emitter(disk);
            return;
        }
        case LightDesc::Kind::Sphere: {
            check(finite(l.position), l.loc, "sphere light centre must be finite");
            check(l.radius > 0, l.loc, "sphere light needs a radius > 0");
            if (!l.visible) {
                lights.emplace_back(SphereLight{l.position, l.radius, l.color});
                return;
            }
            ShapeDesc sphere;
            sphere.kind = ShapeDesc::Kind::Sphere;
            sphere.center = l.position;
            sphere.radius = l.radius;
            emitter(sphere);
            return;
        }
    }
}

// True if the four points are a parallelogram a, b, c, d (in order).
bool is_parallelogram(const Point3f* p) {
    Vector3f e1 = p[1] - p[0], e2 = p[3] - p[0];
    Vector3f gap = (p[2] - p[0]) - (e1 + e2);
    return length(gap) <= 1e-5f * (length(e1) + length(e2));
}

// Every shape whose material emits becomes a light too: spheres, disks and rectangles are
// sampled by their own shape, other polygons and mesh triangles as triangle lights (one per
// polygon, and one per mesh placement and material).
void add_emitter_lights(Scene& scene) {
    const ShapeSet& s = scene.shapes;
    const std::vector<Material>& materials = scene.materials;
    std::vector<Light>& lights = scene.lights;
    // A textured emitter is no light: light sampling would see its untextured emission. Paths
    // that hit it still find its light, unweighted (it has no light to compete with).
    auto emits = [&](int material) {
        return material >= 0 && !materials[material].emission.is_black() &&
               materials[material].emission_texture < 0;
    };
    scene.first_emitter_light = lights.size();
    EmitterLights& of = scene.emitter_lights;
    of.spheres.assign(s.spheres.size(), -1);
    of.disks.assign(s.disks.size(), -1);
    of.polygons.assign(s.polygons.size(), -1);
    of.instances.assign(s.instances.size(), {});
    // Each light is named after the shape it came from, for `lucent explain`.
    auto name = [&](const std::vector<int>& origins, size_t i) {
        int shape = i < origins.size() ? origins[i] : -1;
        if (shape < 0) return std::string("emitting triangles");
        const ShapeInfo& info = scene.shape_info[shape];
        return "emitting " + std::string(shape_kind_name(info.kind, info.light)) + " at " +
               scene.shape_loc(shape).to_string();
    };
    for (size_t i = 0; i < s.spheres.size(); ++i) {
        const Sphere& sphere = s.spheres[i];
        if (!emits(sphere.material) || sphere.inward) continue;
        scene.emitter_lights.spheres[i] = int(lights.size());
        lights.emplace_back(SphereLight{sphere.center, std::fabs(sphere.radius),
                                        materials[sphere.material].emission,
                                        materials[sphere.material].emits_both_faces});
        scene.light_names.push_back(name(scene.origins.spheres, i));
    }
    for (size_t i = 0; i < s.disks.size(); ++i) {
        const Disk& disk = s.disks[i];
        if (!emits(disk.material)) continue;
        scene.light_names.push_back(name(scene.origins.disks, i));
        const Material& m = materials[disk.material];
        DiskLight light = make_disk_light(disk.center, to_vector(disk.normal), disk.radius,
                                          m.emission, m.two_sided);
        light.inner_radius = disk.inner_radius;
        light.emits_both_faces = m.emits_both_faces;
        of.disks[i] = int(lights.size());
        lights.emplace_back(light);
    }
    for (size_t i = 0; i < s.polygons.size(); ++i) {
        const Polygon& poly = s.polygons[i];
        if (!emits(poly.material)) continue;
        const Material& m = materials[poly.material];
        const Point3f* p = &s.polygon_vertices[poly.first];
        if (poly.count == 4 && is_parallelogram(p)) {
            RectLight rect =
                make_rect_light(p[0], p[1] - p[0], p[3] - p[0], m.emission, m.two_sided);
            rect.emits_both_faces = m.emits_both_faces;
            of.polygons[i] = int(lights.size());
            lights.emplace_back(rect);
            scene.light_names.push_back(name(scene.origins.polygons, i));
            continue;
        }
        TriangleLight light;
        light.radiance = m.emission;
        light.two_sided = m.two_sided;
        light.emits_both_faces = m.emits_both_faces;
        std::vector<Point3f> points(p, p + poly.count);
        for (const auto& t : triangulate(points, poly.normal))
            add_light_triangle(light, points[t[0]], points[t[1]], points[t[2]]);
        if (finish_triangle_light(light)) {
            of.polygons[i] = int(lights.size());
            lights.emplace_back(std::move(light));
            scene.light_names.push_back(name(scene.origins.polygons, i));
        }
    }
    for (size_t i = 0; i < s.instances.size(); ++i) {
        const MeshInstance& inst = s.instances[i];
        const TriangleMesh& mesh = s.meshes[inst.mesh];
        std::map<int, TriangleLight> by_material;
        for (size_t t = 0; t < mesh.triangle_count(); ++t) {
            int mat = mesh.material_of(t);
            if (!emits(mat)) continue;
            TriangleLight& light = by_material[mat];
            light.radiance = materials[mat].emission;
            light.two_sided = materials[mat].two_sided;
            light.emits_both_faces = materials[mat].emits_both_faces;
            add_light_triangle(light, inst.world_from_object(mesh.vertex(t, 0)),
                               inst.world_from_object(mesh.vertex(t, 1)),
                               inst.world_from_object(mesh.vertex(t, 2)));
        }
        for (auto& [mat, light] : by_material)
            if (finish_triangle_light(light)) {
                of.instances[i].emplace_back(mat, int(lights.size()));
                lights.emplace_back(std::move(light));
                scene.light_names.push_back(name(scene.origins.instances, i) + ", material " +
                                            scene.material_names[mat]);
            }
    }
}

// Image files are decoded once, however many textures use them: once as colour (from sRGB) and
// once as data (linear: normal maps, masks) when both are asked for.
class ImageCache {
public:
    /// The image in `path`, or for an image inside a mesh file its encoded bytes `embedded`
    /// (path then only names it); errors name loc, then the image's problem.
    std::shared_ptr<const Image> get(const std::string& path, const SourceLoc& loc,
                                     bool linear = false,
                                     const std::vector<unsigned char>* embedded = nullptr) {
        auto key = std::make_pair(path, linear);
        auto it = m_images.find(key);
        if (it != m_images.end()) return it->second;
        std::shared_ptr<const Image> image;
        try {
            image = std::make_shared<const Image>(
                embedded ? decode_image(embedded->data(), embedded->size(), path, linear)
                         : load_image(path, linear));
        } catch (const Error& e) {
            throw Error(loc, e.what());  // the scene's line, then the image's own problem
        }
        m_images.emplace(key, image);
        return image;
    }

private:
    std::map<std::pair<std::string, bool>, std::shared_ptr<const Image>> m_images;
};

// `linear`: the texture's image holds data (a normal map, a mask), not sRGB colours.
Texture build_texture(const TextureDesc& t, ImageCache& images, bool linear) {
    check(finite(t.even) && finite(t.odd), t.loc, "texture colours must be finite");
    switch (t.kind) {
        case TextureDesc::Kind::Image: {
            ImageTexture tex;
            tex.image = images.get(t.file, t.loc, linear);
            check(t.wrap == "repeat" || t.wrap == "clamp" || t.wrap == "mirror", t.loc,
                  "unknown wrap mode '" + t.wrap + "' (known: repeat, clamp, mirror)");
            tex.wrap = t.wrap == "clamp"    ? WrapMode::Clamp
                       : t.wrap == "mirror" ? WrapMode::Mirror
                                            : WrapMode::Repeat;
            check(std::isfinite(t.scale_u) && std::isfinite(t.scale_v), t.loc,
                  "texture scale must be finite");
            tex.scale_u = t.scale_u;
            tex.scale_v = t.scale_v;
            return tex;
        }
        case TextureDesc::Kind::Noise:
            check(t.noise_scale > 0 && std::isfinite(t.noise_scale), t.loc,
                  "noise scale must be a number > 0");
            check(t.octaves >= 1 && t.octaves <= 16, t.loc, "noise octaves must be 1 to 16");
            return NoiseTexture{t.even, t.odd, t.noise_scale, t.octaves};
        case TextureDesc::Kind::Checker:
        default:
            check(t.size > 0 && std::isfinite(t.size), t.loc, "checker size must be a number > 0");
            return CheckerTexture{t.even, t.odd, t.size, t.solid};
    }
}

// The BSDF of a typed material (m.type not empty).
Bsdf typed_bsdf(const MaterialDesc& m) {
    float alpha = roughness_to_alpha(m.roughness);
    if (m.type == "diffuse") return DiffuseBsdf{m.color};
    if (m.type == "conductor") {
        ConductorBsdf c;
        if (!m.metal.empty()) {
            conductor_preset(m.metal.c_str(), &c.eta, &c.k);
        } else if (m.has_eta_k) {
            c.eta = m.eta;
            c.k = m.k;
        } else {
            c.use_f0 = true;
            c.f0 = m.color;
        }
        c.alpha_x = c.alpha_y = alpha;
        return c;
    }
    if (m.type == "dielectric") return DielectricBsdf{m.ior, alpha, alpha, m.color};
    if (m.type == "thin_dielectric") return ThinDielectricBsdf{m.ior};
    if (m.type == "plastic") return PlasticBsdf{m.color, m.ior, alpha};
    if (m.type == "principled")
        return PrincipledBsdf{m.color, m.metallic, m.roughness, m.ior, m.transmission_weight};
    return DiffuseBsdf{m.color};
}

Material build_material(const MaterialDesc& m,
                        const std::unordered_map<std::string, int>& texture_index) {
    check(finite(m.color) && finite(m.specular) && finite(m.reflection) &&
              finite(m.transmission) && std::isfinite(m.ambient) && std::isfinite(m.diffuse) &&
              std::isfinite(m.shininess) && std::isfinite(m.ior),
          m.loc, "material '" + m.name + "' has a value that is not a finite number");
    check(non_negative(m.color) && non_negative(m.specular) && non_negative(m.reflection) &&
              non_negative(m.transmission) && m.ambient >= 0 && m.diffuse >= 0,
          m.loc, "material '" + m.name + "' has a negative colour or coefficient");
    check(m.shininess >= 0, m.loc, "material '" + m.name + "' has a negative shininess");
    check(std::isfinite(m.roughness) && m.roughness >= 0 && m.roughness <= 1 &&
              std::isfinite(m.transmission_roughness) && m.transmission_roughness >= 0 &&
              m.transmission_roughness <= 1,
          m.loc, "material '" + m.name + "' has a roughness outside [0, 1]");
    check(finite(m.emission) && non_negative(m.emission), m.loc,
          "material '" + m.name + "' has an emission that is negative or not finite");
    check(m.ior >= 0, m.loc,
          fmt::format("material '{}' has a negative index of refraction ({})", m.name, m.ior));
    Material out;
    out.color = m.color;
    out.ambient = m.ambient;
    out.diffuse = m.diffuse;
    out.specular = m.specular;
    out.shininess = m.shininess;
    out.reflection = m.reflection;
    out.transmission = m.transmission;
    out.ior = m.ior;
    out.two_sided = m.two_sided;
    out.fresnel = m.fresnel;
    out.emission = m.emission;
    out.reflection_exponent = roughness_to_exponent(m.roughness);
    out.transmission_exponent = roughness_to_exponent(m.transmission_roughness);
    check(!out.is_transmissive() || m.ior > 0, m.loc,
          "material '" + m.name + "' transmits light but its index of refraction is 0");
    auto find_texture = [&](const std::string& name) {
        if (name.empty()) return -1;
        auto it = texture_index.find(name);
        check(it != texture_index.end(), m.loc, "unknown texture '" + name + "'");
        return it->second;
    };
    out.typed = !m.type.empty();
    out.bsdf = out.typed ? typed_bsdf(m) : Bsdf{};
    out.emits_both_faces = m.two_sided_set && m.two_sided;
    out.roughness = m.type.empty() ? 0 : m.roughness;
    if (out.typed) {
        // Whitted's shading of a typed material: its colour as diffuse, metals and glass as
        // mirrors and clear glass, so that both integrators draw something sensible.
        out.diffuse =
            (m.type == "diffuse" || m.type == "plastic" || m.type == "principled") ? 1 : 0;
        if (m.type == "conductor") out.reflection = m.color;
        if (m.type == "dielectric" || m.type == "thin_dielectric") {
            out.transmission = Color(1);
            out.fresnel = true;
            out.ior = m.type == "dielectric" ? m.ior : 1.0f;
        }
        if (m.type == "principled" && m.metallic > 0.5f) {
            out.diffuse = 0;
            out.reflection = m.color;
        }
        out.ambient = 0;
    }
    out.roughness_texture = find_texture(m.roughness_texture);
    out.metallic_texture = find_texture(m.metallic_texture);
    out.emission_texture = find_texture(m.emission_texture);
    out.texture = find_texture(m.texture);
    if (!out.typed) out.bsdf = whitted_bsdf(out);
    out.specular_texture = find_texture(m.specular_texture);
    out.diffuse_texture = find_texture(m.diffuse_texture);
    out.reflection_texture = find_texture(m.reflection_texture);
    out.transmission_texture = find_texture(m.transmission_texture);
    out.shininess_texture = find_texture(m.shininess_texture);
    check(m.normal_texture.empty() || m.bump_texture.empty(), m.loc,
          "material '" + m.name + "' has both a normal_texture and a bump_texture");
    out.normal_texture = find_texture(m.normal_texture.empty() ? m.bump_texture : m.normal_texture);
    out.normal_is_bump = !m.bump_texture.empty();
    check(std::isfinite(m.bump_scale), m.loc,
          "material '" + m.name + "' has a bump_scale that is not a finite number");
    out.normal_scale = out.normal_is_bump ? m.bump_scale : 1.0f;
    out.alpha_texture = find_texture(m.alpha_texture);
    check(std::isfinite(m.alpha_cutoff) && m.alpha_cutoff >= 0 && m.alpha_cutoff <= 1, m.loc,
          "material '" + m.name + "' has an alpha_cutoff outside [0, 1]");
    out.alpha_cutoff = m.alpha_cutoff;
    return out;
}

// Mesh files are read once, whatever the number of times they are placed; each (file,
// material) pair is one mesh with its own BVH, shared by all its instances.
class MeshCache {
public:
    MeshCache(std::vector<Material>& materials, std::vector<std::string>& material_names,
              std::vector<Texture>& textures, ImageCache& images,
              std::vector<std::string>& warnings)
        : scene_materials(materials), scene_material_names(material_names), scene_textures(textures), m_images(images), m_warnings(warnings) {}

    /// Whitted weights for an MTL material, or a principled BSDF for glTF's and MTL's PBR
    /// materials (see docs/scene-format.md for the mapping); textures come later (add_maps).
    static Material from_file(const FileMaterial& f) {
        Material m;
        m.color = Color(f.kd[0], f.kd[1], f.kd[2]);
        m.emission = Color(f.ke[0], f.ke[1], f.ke[2]);
        if (f.principled) {
            float metallic = clamp(f.metallic, 0.0f, 1.0f);
            float roughness = clamp(f.roughness, 0.0f, 1.0f);
            // tinyobjloader's Ni is 1 when absent, which would leave no specular at all.
            float eta = f.ni > 1 ? f.ni : 1.5f;
            m.typed = true;
            m.roughness = roughness;
            m.bsdf = PrincipledBsdf{m.color, metallic, roughness, eta,
                                    clamp(f.transmission, 0.0f, 1.0f)};
            // Whitted's view of it, as build_material gives typed materials.
            m.ambient = 0.1f;
            m.diffuse = metallic > 0.5f ? 0 : 1;
            if (metallic > 0.5f) m.reflection = m.color;
            m.reflection_exponent = roughness_to_exponent(roughness);
            return m;
        }
        m.ambient = 0.1f;
        m.diffuse = 1;
        m.specular = Color(f.ks[0], f.ks[1], f.ks[2]);
        m.shininess = std::max(1.0f, f.ns);
        bool mirror = f.illum == 3 || f.illum == 5;
        // With map_d, d is the cut-out's coverage, not glass.
        bool faded = f.dissolve < 1 && !f.alpha_mask;
        bool glass = f.illum == 4 || f.illum == 6 || f.illum == 7 || f.illum == 9 || faded;
        if (mirror) m.reflection = m.specular;
        if (glass) {
            m.transmission = Color(faded ? 1 - f.dissolve : 1.0f);
            m.ior = f.ni > 0 ? f.ni : 1.5f;
            m.fresnel = true;
            m.diffuse = faded ? f.dissolve : 0;
        }
        m.bsdf = whitted_bsdf(m);
        return m;
    }

    /// The texture of a mesh file's image (-1 if t is empty): `linear` for data, one channel
    /// of it (ImageTexture::channel) or all, times tint.
    int add_texture(const FileTexture& t, const SourceLoc& loc, bool linear, int channel = -1,
                    Color tint = Color(1)) {
        if (t.empty()) return -1;
        ImageTexture tex;
        tex.image = m_images.get(t.file, loc, linear, t.embedded.get());
        tex.wrap = t.wrap == "clamp" ? WrapMode::Clamp
                   : t.wrap == "mirror" ? WrapMode::Mirror
                                        : WrapMode::Repeat;
        tex.scale_u = std::isfinite(t.scale_u) ? t.scale_u : 1;
        tex.scale_v = std::isfinite(t.scale_v) ? t.scale_v : 1;
        tex.channel = channel;
        tex.tint = tint;
        scene_textures.push_back(tex);
        return static_cast<int>(scene_textures.size()) - 1;
    }

    /// The file material's textures: colour, specular and shininess (Whitted), roughness,
    /// metallic and emission, the normal or bump map and the alpha cut-out.
    void add_maps(const FileMaterial& f, const SourceLoc& loc, Material& m) {
        m.texture = add_texture(f.map_kd, loc, false, -1, f.kd_scales_map ? m.color : Color(1));
        m.specular_texture = add_texture(f.map_ks, loc, false);
        m.shininess_texture = add_texture(f.map_ns, loc, true);
        m.emission_texture = add_texture(f.map_ke, loc, false);
        const bool packed = f.packed_metallic_roughness;
        int green = packed ? 1 : -1, blue = packed ? 2 : -1;
        m.roughness_texture = add_texture(f.map_roughness, loc, true, green);
        m.metallic_texture = add_texture(f.map_metallic, loc, true, blue);
        if (!f.map_normal.empty()) {
            m.normal_texture = add_texture(f.map_normal, loc, true);
            m.normal_scale = f.normal_scale;
        } else if (!f.map_bump.empty()) {
            // map_Bump holds heights, or (as Blender writes it) a normal map: the image tells.
            m.normal_texture = add_texture(f.map_bump, loc, true);
            const auto& image = *std::get<ImageTexture>(scene_textures[m.normal_texture]).image;
            m.normal_is_bump = !looks_like_normal_map(image);
            m.normal_scale = f.normal_scale;
        }
        if (f.alpha_mask) {
            m.alpha = clamp(f.dissolve, 0.0f, 1.0f);
            m.alpha_cutoff = f.alpha_cutoff;
            if (!f.alpha_from_color) {
                m.alpha_texture = add_texture(f.map_alpha, loc, true);
            } else if (!f.map_kd.empty()) {
                // glTF's coverage is the base colour image's alpha; without one, the factor's.
                auto image = m_images.get(f.map_kd.file, loc, false, f.map_kd.embedded.get());
                if (!image->alpha.empty()) m.alpha_texture = add_texture(f.map_kd, loc, false);
            }
        }
    }

    uint32_t get(const ShapeDesc& d, int material, ShapeSet& s) {
        auto key = std::make_pair(d.file, material);
        auto it = m_index.find(key);
        if (it != m_index.end()) return it->second;
        TriangleMesh mesh;
        try {
            // A preloaded mesh is used once: the first placement takes it, later ones share it.
            mesh = d.preloaded ? std::move(*d.preloaded) : read_any_mesh(d.file, &m_warnings);
        } catch (const Error& e) {
            // Name the line of the scene that asked for the file, then what went wrong in it.
            throw Error(d.loc, e.what());
        }
        for (const Point3f& p : mesh.positions)
            check(is_finite(p), d.loc, "mesh '" + d.file + "' has a coordinate that is not finite");
        if (material >= 0 || mesh.file_materials.empty()) {
            // The scene's material overrides whatever the file says.
            mesh.material = std::max(material, 0);
            mesh.materials.clear();
        } else {
            // The file's own materials (MTL), appended to the scene's.
            auto base = static_cast<int>(scene_materials.size());
            for (const FileMaterial& f : mesh.file_materials) {
                Material m = from_file(f);
                add_maps(f, d.loc, m);
                scene_materials.push_back(m);
                scene_material_names.push_back(d.file + ":" + f.name);
            }
            scene_materials.push_back(Material());  // for faces without a material
            scene_material_names.push_back(d.file + ":(none)");
            int fallback = static_cast<int>(scene_materials.size()) - 1;
            for (int& m : mesh.materials) m = m >= 0 ? base + m : fallback;
            mesh.material = fallback;
        }
        s.meshes.push_back(std::move(mesh));
        auto index = static_cast<uint32_t>(s.meshes.size() - 1);
        m_index.emplace(key, index);
        return index;
    }

private:
    std::vector<Material>& scene_materials;
    std::vector<std::string>& scene_material_names;  // "FILE:NAME" for a file's materials
    std::vector<Texture>& scene_textures;
    ImageCache& m_images;
    std::vector<std::string>& m_warnings;
    std::map<std::pair<std::string, int>, uint32_t> m_index;
};

// Loose triangles of the scene file go into two meshes: flat ones and smooth (patch) ones.
struct LooseTriangles {
    TriangleMesh flat, smooth;
    std::vector<int> flat_origins, smooth_origins;  // Scene::shape_info index per triangle

    /// Room for the list's triangles, so that the arrays do not grow by doubling (up to twice
    /// the memory, and three times while they are copied).
    void reserve(const PolygonListDesc& list) {
        size_t flat_triangles = 0, smooth_triangles = 0;
        for (const PolygonListDesc::Entry& e : list.entries) {
            if (e.sphere) continue;
            if (e.patch) smooth_triangles += e.count - 2;
            else if (e.count == 3) ++flat_triangles;
        }
        auto room = [](TriangleMesh& m, std::vector<int>& origins, size_t n, bool smooth) {
            m.positions.reserve(3 * n);
            if (smooth) m.normals.reserve(3 * n);
            m.indices.reserve(3 * n);
            m.materials.reserve(n);
            origins.reserve(n);
        };
        room(flat, flat_origins, flat_triangles, false);
        room(smooth, smooth_origins, smooth_triangles, true);
    }

    void add(const Point3f& a, const Point3f& b, const Point3f& c, const Normal3f* normals,
             int material) {
        TriangleMesh& m = normals ? smooth : flat;
        IndexTable& table = normals ? smooth_corners : flat_corners;
        m.indices.push_back(corner(m, table, a, normals ? &normals[0] : nullptr));
        m.indices.push_back(corner(m, table, b, normals ? &normals[1] : nullptr));
        m.indices.push_back(corner(m, table, c, normals ? &normals[2] : nullptr));
        m.materials.push_back(material);
    }

private:
    // Corners written again (each of the mountain's is in six triangles) are stored once: the
    // same bits of position (and normal), so every triangle keeps exactly its vertices.
    IndexTable flat_corners, smooth_corners;

    static uint32_t corner(TriangleMesh& m, IndexTable& table, const Point3f& p,
                           const Normal3f* n) {
        auto index = static_cast<uint32_t>(m.positions.size());
        m.positions.push_back(p);
        if (n) m.normals.push_back(*n);
        auto hash_of = [&](uint32_t i) {
            const Point3f& q = m.positions[i];
            if (!n) {
                const float v[3] = {q.x, q.y, q.z};
                return hash_float_bits(v, 3);
            }
            const Normal3f& k = m.normals[i];
            const float v[6] = {q.x, q.y, q.z, k.x, k.y, k.z};
            return hash_float_bits(v, 6);
        };
        auto same = [&](uint32_t i, uint32_t j) {
            return std::memcmp(&m.positions[i], &m.positions[j], sizeof(Point3f)) == 0 &&
                   (!n || std::memcmp(&m.normals[i], &m.normals[j], sizeof(Normal3f)) == 0);
        };
        uint32_t found = table.find_or_insert(index, hash_of, same);
        if (found != index) {
            m.positions.pop_back();
            if (n) m.normals.pop_back();
        }
        return found;
    }
};

// Applies a shape's placement to its own coordinates. Spheres and cones stay analytic, so they
// accept only similarities (rotation, translation, uniform scale); meshes keep theirs.
ShapeDesc bake_transform(const ShapeDesc& d) {
    using Kind = ShapeDesc::Kind;
    if (!d.transformed || d.kind == Kind::Mesh) return d;
    const Transform& t = d.world_from_object;
    ShapeDesc out = d;
    out.transformed = false;
    out.world_from_object = Transform();
    float scale = 1;
    bool similar = t.is_similarity(&scale);
    auto need_similarity = [&](const char* what) {
        check(similar, d.loc, std::string(what) +
                                  " cannot take a non-uniform scale or shear (use a mesh instead)");
    };
    switch (d.kind) {
        case Kind::Sphere:
            need_similarity("a sphere");
            out.center = t(d.center);
            out.radius = d.radius * scale;
            break;
        case Kind::Disk:
            need_similarity("a disk");
            out.center = t(d.center);
            out.normal = t(d.normal);  // by the inverse transpose; make_disk normalises it
            out.radius = d.radius * scale;
            out.inner_radius = d.inner_radius * scale;
            break;
        case Kind::Cone:
            need_similarity("a cone");
            out.base = t(d.base);
            out.apex = t(d.apex);
            out.base_radius = d.base_radius * scale;
            out.apex_radius = d.apex_radius * scale;
            break;
        case Kind::Plane: {
            // A point on the plane moves with t; the normal by the inverse transpose.
            Normal3f n = d.normal;
            float len2 = dot(n, n);
            check(len2 > 0, d.loc, "plane normal (A, B, C) is zero");
            Point3f on(-d.offset * n.x / len2, -d.offset * n.y / len2, -d.offset * n.z / len2);
            Normal3f tn = t(n);
            out.normal = tn;
            out.offset = -dot(tn, to_vector(t(on)));
            break;
        }
        default:
            for (Point3f& p : out.points) p = t(p);
            for (Normal3f& n : out.normals) n = t(n);
            break;
    }
    return out;
}

// A moving shape is at the entrywise interpolation of its two matrices, which must not
// flatten it at any time between: the chord between two rotations by nearly 180 degrees or
// more passes through a singular matrix. The determinant of the linear part is a cubic in
// time; sampled densely, a sign change or a near-zero value shows.
void check_motion(const ShapeDesc& d) {
    const Matrix4 &a = d.world_from_object.matrix(), &b = d.world_from_object_end.matrix();
    double scale = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            scale = std::max(scale, std::max(std::fabs(double(a.m[i][j])),
                                             std::fabs(double(b.m[i][j]))));
    double first = 0;
    for (int k = 0; k <= 256; ++k) {
        double t = k / 256.0, m[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) m[i][j] = (1 - t) * a.m[i][j] + t * b.m[i][j];
        double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
        if (k == 0) first = det;
        check(det * first > 0 && std::fabs(det) > 1e-6 * scale * scale * scale, d.loc,
              "the motion from transform to transform_end flattens the shape on the way "
              "(matrices are interpolated entrywise, so a turn of about 180 degrees or more "
              "cannot be one step)");
    }
}

// A sphere with transform_end: both placements must be similarities of the same scale.
void build_moving_sphere(const ShapeDesc& d, int material, ShapeSet& s) {
    check(finite(d.center) && std::isfinite(d.radius), d.loc,
          "sphere centre and radius must be finite numbers");
    check(d.radius != 0, d.loc, "sphere has zero radius");
    float scale0 = 1, scale1 = 1;
    check(d.world_from_object.is_similarity(&scale0) &&
              d.world_from_object_end.is_similarity(&scale1),
          d.loc, "a sphere cannot take a non-uniform scale or shear (use a mesh instead)");
    check(std::fabs(scale0 - scale1) <= 1e-5f * std::max(scale0, scale1), d.loc,
          "a moving sphere keeps its radius (transform and transform_end must scale it alike)");
    MovingSphere sphere;
    sphere.center0 = d.world_from_object(d.center);
    sphere.center1 = d.world_from_object_end(d.center);
    sphere.radius = std::fabs(d.radius) * scale0;
    sphere.material = material;
    sphere.inward = d.radius < 0;
    check(finite(sphere.center0) && finite(sphere.center1), d.loc,
          "the moving sphere's placement is not finite");
    s.moving_spheres.push_back(sphere);
}

// A polygon of points[first, first + count) (count >= 3): a triangle goes to the loose triangles
// (the faster watertight test, keeping NFF's counter-clockwise front), others to s.polygons;
// so do triangles asked to take the angle-sum test, which only polygons have.
void build_polygon(const std::vector<Point3f>& points, uint32_t first, uint32_t count,
                   int material, const std::string& test, const SourceLoc& loc, ShapeSet& s,
                   LooseTriangles& loose) {
    const Point3f* p = &points[first];
    for (uint32_t i = 0; i < count; ++i) check(finite(p[i]), loc, "vertex is not a finite number");
    Polygon poly;
    check(make_polygon(points, first, count, material, &poly), loc,
          "polygon has zero area (its vertices are collinear or repeated)");
    check(parse_polygon_test(test, &poly.test), loc, "unknown polygon test '" + test + "'");
    if (count == 3 && poly.test == PolygonTest::Crossings) {
        loose.add(p[0], p[1], p[2], nullptr, material);
        return;
    }
    poly.first = static_cast<uint32_t>(s.polygon_vertices.size());
    s.polygon_vertices.insert(s.polygon_vertices.end(), p, p + count);
    s.polygons.push_back(poly);
}

// A patch: the polygon points[first, first + count) with a normal per point, split into smooth
// triangles.
void build_patch(const std::vector<Point3f>& points, const std::vector<Normal3f>& normals,
                 uint32_t first, uint32_t count, int material, const SourceLoc& loc,
                 LooseTriangles& loose) {
    const Point3f* p = &points[first];
    for (uint32_t i = 0; i < count; ++i) check(finite(p[i]), loc, "vertex is not a finite number");
    Normal3f unit[3];
    std::vector<Normal3f> many;
    Normal3f* n = count <= 3 ? unit : (many.resize(count), many.data());
    for (uint32_t i = 0; i < count; ++i) {
        const Normal3f& given = normals[first + i];
        check(finite(given) && length(given) > 0, loc, "patch vertex normal is zero or not finite");
        n[i] = normalize(given);
    }
    Polygon poly;
    check(make_polygon(points, first, count, material, &poly), loc,
          "patch has zero area (its vertices are collinear or repeated)");
    if (count == 3) {
        loose.add(p[0], p[1], p[2], n, material);  // what triangulate gives three points
        return;
    }
    std::vector<Point3f> outline(p, p + count);
    for (const auto& tri : triangulate(outline, poly.normal)) {
        Normal3f corner[3] = {n[tri[0]], n[tri[1]], n[tri[2]]};
        loose.add(p[tri[0]], p[tri[1]], p[tri[2]], corner, material);
    }
}

void build_shape(const ShapeDesc& shape, int material, const std::string& polygon_test,
                 ShapeSet& s, LooseTriangles& loose, MeshCache& meshes) {
    using Kind = ShapeDesc::Kind;
    if (shape.moving) {
        check(shape.kind == Kind::Sphere || shape.kind == Kind::Mesh, shape.loc,
              "motion (transform_end) is supported on spheres and meshes");
        // Only a sphere's centre moves (on a straight line), so any turn is fine for it.
        if (shape.kind == Kind::Sphere) {
            build_moving_sphere(shape, material, s);
            return;
        }
        check_motion(shape);
    }
    if (shape.kind == Kind::Mesh) {
        uint32_t mesh = meshes.get(shape, material, s);
        if (shape.moving)
            s.add_moving_instance(mesh, shape.world_from_object, shape.world_from_object_end);
        else
            s.add_instance(mesh, shape.transformed ? &shape.world_from_object : nullptr);
        return;
    }
    ShapeDesc d = bake_transform(shape);
    for (const Point3f& p : d.points) check(finite(p), d.loc, "vertex is not a finite number");
    switch (d.kind) {
        case Kind::Sphere:
            check(finite(d.center) && std::isfinite(d.radius), d.loc,
                  "sphere centre and radius must be finite numbers");
            check(d.radius != 0, d.loc, "sphere has zero radius");
            s.spheres.push_back(Sphere{d.center, std::fabs(d.radius), material, d.radius < 0});
            break;
        case Kind::Plane: {
            check(finite(d.normal) && std::isfinite(d.offset), d.loc,
                  "plane coefficients must be finite numbers");
            check(length(d.normal) > 0, d.loc, "plane normal (A, B, C) is zero");
            s.planes.push_back(make_plane(d.normal.x, d.normal.y, d.normal.z, d.offset, material));
            break;
        }
        case Kind::Triangle:
        case Kind::Polygon:
            check(d.points.size() >= 3, d.loc,
                  fmt::format("polygon needs at least 3 vertices, got {}", d.points.size()));
            build_polygon(d.points, 0, static_cast<uint32_t>(d.points.size()), material,
                          d.polygon_test.empty() ? polygon_test : d.polygon_test, d.loc, s, loose);
            break;
        case Kind::Patch:
            check(d.points.size() >= 3, d.loc,
                  fmt::format("patch needs at least 3 vertices, got {}", d.points.size()));
            check(d.normals.size() == d.points.size(), d.loc,
                  "patch needs one normal per vertex");
            build_patch(d.points, d.normals, 0, static_cast<uint32_t>(d.points.size()), material,
                        d.loc, loose);
            break;
        case Kind::Disk: {
            check(finite(d.center) && finite(d.normal) && std::isfinite(d.radius) &&
                      std::isfinite(d.inner_radius),
                  d.loc, "disk centre, normal and radii must be finite numbers");
            check(length(d.normal) > 0, d.loc, "disk normal is zero");
            check(d.radius > 0, d.loc, fmt::format("disk radius must be > 0, got {}", d.radius));
            check(d.inner_radius >= 0 && d.inner_radius < d.radius, d.loc,
                  fmt::format("disk inner_radius must be >= 0 and below its radius {}, got {}",
                              d.radius, d.inner_radius));
            Disk disk;
            make_disk(d.center, d.normal, d.radius, d.inner_radius, material, &disk);
            s.disks.push_back(disk);
            break;
        }
        case Kind::Mesh:
            break;  // placed as an instance above
        case Kind::Cone: {
            check(finite(d.base) && finite(d.apex) && std::isfinite(d.base_radius) &&
                      std::isfinite(d.apex_radius),
                  d.loc, "cone coordinates and radii must be finite numbers");
            bool inward = d.base_radius < 0 && d.apex_radius < 0;
            check(inward || (d.base_radius >= 0 && d.apex_radius >= 0), d.loc,
                  "cone radii must both be >= 0 (or both negative for an inside-only cone)");
            Cone cone;
            check(make_cone(d.base, std::fabs(d.base_radius), d.apex, std::fabs(d.apex_radius),
                            material, inward, &cone),
                  d.loc, "cone has coincident base and apex or zero radii");
            s.cones.push_back(cone);
            break;
        }
    }
}

}  // namespace

std::unique_ptr<Accel> make_accel(const ShapeSet& shapes, AccelKind kind, int threads) {
    switch (kind) {
        case AccelKind::Linear:
            return std::make_unique<LinearAccel>(shapes);
        case AccelKind::Embree:
#if defined(LUCENT_WITH_EMBREE)
            return std::make_unique<EmbreeAccel>(shapes, threads);
#else
            throw Error("this build of Lucent has no Embree backend (LUCENT_WITH_EMBREE=OFF)");
#endif
        case AccelKind::BvhObjectSplits:
            return std::make_unique<BvhAccel>(shapes, threads, BvhSplits::Object);
        case AccelKind::BvhSpatialSplits:
            return std::make_unique<BvhAccel>(shapes, threads, BvhSplits::Spatial);
        case AccelKind::Bvh:
        default:
            return std::make_unique<BvhAccel>(shapes, threads);
    }
}

Bounds3f shape_set_bounds(const ShapeSet& s) {
    Bounds3f bounds;
    for (uint32_t i = 0; i < s.spheres.size(); ++i)
        bounds.extend(shape_bounds(s, make_prim_ref(PrimKind::Sphere, i)));
    for (uint32_t i = 0; i < s.polygons.size(); ++i)
        bounds.extend(shape_bounds(s, make_prim_ref(PrimKind::Polygon, i)));
    for (uint32_t i = 0; i < s.cones.size(); ++i)
        bounds.extend(shape_bounds(s, make_prim_ref(PrimKind::Cone, i)));
    for (uint32_t i = 0; i < s.disks.size(); ++i)
        bounds.extend(shape_bounds(s, make_prim_ref(PrimKind::Disk, i)));
    for (uint32_t i = 0; i < s.moving_spheres.size(); ++i)
        bounds.extend(shape_bounds(s, make_prim_ref(PrimKind::MovingSphere, i)));
    for (const MeshInstance& inst : s.instances) {
        for (const Point3f& p : s.meshes[inst.mesh].positions)
            bounds.extend(inst.world_from_object(p));
        if (!inst.moving) continue;
        // The ends bound the whole motion: points move on straight lines.
        for (const Point3f& p : s.meshes[inst.mesh].positions)
            bounds.extend(inst.world_from_object_end(p));
    }
    return bounds;
}

// The light from outside the scene: the background's constant, an HDR map, or Preetham's sky
// baked into a map with the sun as a distant disk light.
Environment build_environment(const SceneDesc& desc, std::vector<Light>& lights,
                              std::vector<std::string>& light_names,
                              std::vector<std::string>& warnings) {
    const EnvironmentDesc& e = desc.environment;
    check(std::isfinite(e.intensity) && e.intensity >= 0, e.loc,
          "environment intensity must be a finite number >= 0");
    switch (e.kind) {
        case EnvironmentDesc::Kind::None:
            return Environment(desc.background);
        case EnvironmentDesc::Kind::Map: {
            Film map(1, 1);
            try {
                map = read_image(e.file);
            } catch (const Error& err) {
                throw Error(e.loc, "cannot read environment map: " + std::string(err.what()));
            }
            for (const Color& c : map.pixels())
                check(finite(c), e.loc,
                      "environment map " + e.file + " has an infinite or NaN pixel");
            // Lossy EXR compression (DWA) leaves tiny negatives around dark texels: no light.
            for (int y = 0; y < map.height(); ++y)
                for (int x = 0; x < map.width(); ++x) {
                    Color& c = map.at(x, y);
                    c = Color(std::max(0.0f, c.r), std::max(0.0f, c.g), std::max(0.0f, c.b));
                }
            if (map.width() != 2 * map.height())
                warnings.push_back(fmt::format(
                    "{}: warning: environment map {} is {} x {}, not 2:1: a latitude-longitude "
                    "map spans 360 degrees across and 180 down, so it will look stretched",
                    e.loc.to_string(), e.file, map.width(), map.height()));
            return Environment(map, e.rotation, e.intensity);
        }
        case EnvironmentDesc::Kind::Sky: {
            PreethamSky sky(e.sun, e.turbidity);
            if (!sky.sun_up()) {
                warnings.push_back(e.loc.to_string() +
                                   ": warning: the sun is below the horizon: Preetham's model "
                                   "is a daylight sky, so the night sky is dark");
                return Environment();
            }
            if (e.sun_disk) {
                lights.emplace_back(make_distant_disk(e.sun, kSunAngularRadius,
                                                      sky.sun_radiance() * e.intensity));
                light_names.push_back("the sun (sky at " + e.loc.to_string() + ")");
            }
            return Environment(sky.bake(e.resolution, e.resolution / 2), 0, e.intensity);
        }
    }
    return Environment();
}

namespace {

// Everything but the accelerator, whose memory is checked here; build_scene adds it.
std::unique_ptr<Scene> build_scene_shapes(const SceneDesc& desc, AccelKind accel) {
    auto scene = std::make_unique<Scene>();
    scene->camera = build_camera(desc.camera);
    scene->background = desc.background;
    scene->ambient = desc.ambient;
    scene->settings = desc.settings;
    SourceLoc file_loc{desc.source, 0, 0};
    check(finite(desc.background) && finite(desc.ambient), file_loc,
          "background and ambient colours must be finite");

    std::unordered_map<std::string, int> texture_index;
    ImageCache images;
    // Textures that materials read as data (normal, bump and alpha maps) are not sRGB-decoded.
    std::set<std::string> data_textures;
    for (const MaterialDesc& m : desc.materials)
        for (const std::string* name : {&m.normal_texture, &m.bump_texture, &m.alpha_texture})
            if (!name->empty()) data_textures.insert(*name);
    for (const TextureDesc& t : desc.textures) {
        check(texture_index.emplace(t.name, static_cast<int>(scene->textures.size())).second, t.loc,
              "texture '" + t.name + "' is defined twice");
        scene->textures.push_back(build_texture(t, images, data_textures.count(t.name) > 0));
    }

    std::unordered_map<std::string, int> material_index;
    for (const MaterialDesc& m : desc.materials) {
        check(material_index.emplace(m.name, static_cast<int>(scene->materials.size())).second,
              m.loc, "material '" + m.name + "' is defined twice");
        scene->materials.push_back(build_material(m, texture_index));
        scene->material_names.push_back(m.name);
    }

    check(std::isfinite(desc.settings.light_radius) && desc.settings.light_radius >= 0, file_loc,
          "light radius must be a number >= 0");
    std::vector<std::pair<ShapeDesc, int>> light_shapes;
    static const char* const kLightKinds[] = {"point", "directional", "rect", "disk", "sphere"};
    for (const LightDesc& l : desc.lights) {
        size_t before = scene->lights.size();
        build_light(l, desc.settings.light_radius, scene->lights, scene->materials,
                    scene->material_names, light_shapes);
        if (scene->lights.size() > before)
            scene->light_names.push_back(std::string(kLightKinds[int(l.kind)]) + " light at " +
                                         l.loc.to_string());
    }
    scene->environment =
        build_environment(desc, scene->lights, scene->light_names, scene->warnings);
    if (desc.environment.kind == EnvironmentDesc::Kind::Map)
        scene->environment_name = "the environment map " + desc.environment.file;
    else if (desc.environment.kind == EnvironmentDesc::Kind::Sky)
        scene->environment_name = "the sky (" + desc.environment.loc.to_string() + ")";
    for (size_t i = 0; i < scene->lights.size(); ++i)
        if (std::holds_alternative<DistantDiskLight>(scene->lights[i]))
            scene->distant_disks.push_back(int(i));

    LooseTriangles loose;
    MeshCache meshes(scene->materials, scene->material_names, scene->textures, images,
                     scene->warnings);
    ShapeOrigins& origins = scene->origins;
    const ShapeSet& set = scene->shapes;
    // Files named by shape_info, each once (almost always one: the scene's).
    auto file_index = [&](const std::string& file) {
        std::vector<std::string>& files = scene->files;
        for (size_t i = files.size(); i-- > 0;)
            if (files[i] == file) return static_cast<uint32_t>(i);
        files.push_back(file);
        return static_cast<uint32_t>(files.size() - 1);
    };
    // Which described shape each new primitive came from: the arrays only grow, so what a
    // shape added is what lies past the last recorded origin.
    auto record = [&](ShapeDesc::Kind kind, bool light, uint32_t file, int line, int mesh_file) {
        int index = static_cast<int>(scene->shape_info.size());
        scene->shape_info.push_back(ShapeInfo{kind, light, line, file, mesh_file});
        origins.spheres.resize(set.spheres.size(), index);
        origins.moving_spheres.resize(set.moving_spheres.size(), index);
        origins.planes.resize(set.planes.size(), index);
        origins.polygons.resize(set.polygons.size(), index);
        origins.cones.resize(set.cones.size(), index);
        origins.disks.resize(set.disks.size(), index);
        origins.instances.resize(set.instances.size(), index);
        loose.flat_origins.resize(loose.flat.triangle_count(), index);
        loose.smooth_origins.resize(loose.smooth.triangle_count(), index);
    };
    auto build_and_record = [&](const ShapeDesc& d, int material, bool light) {
        build_shape(d, material, desc.settings.polygon_test, scene->shapes, loose, meshes);
        record(d.kind, light, file_index(d.loc.file), d.loc.line,
               d.file.empty() ? -1 : static_cast<int>(file_index(d.file)));
    };
    // The compact polygon list, interleaved with the shapes in the order they were read.
    const PolygonListDesc& list = desc.polygons;
    loose.reserve(list);
    SourceLoc list_loc{desc.source, 0, 0};
    const uint32_t list_file = list.empty() ? 0 : file_index(desc.source);
    scene->shape_info.reserve(desc.shapes.size() + list.size() + light_shapes.size());
    size_t next = 0;
    auto build_list_until = [&](size_t shapes_before) {
        for (; next < list.size() && list.entries[next].shapes_before <= shapes_before; ++next) {
            const PolygonListDesc::Entry& e = list.entries[next];
            list_loc.line = e.line;
            check(e.material >= 0 && size_t(e.material) < desc.materials.size(), list_loc,
                  fmt::format("unknown material #{}", e.material));
            if (e.sphere) {
                check(e.first < list.spheres.size(), list_loc, "sphere is missing");
                const PolygonListDesc::Sphere& sp = list.spheres[e.first];
                check(finite(sp.center) && std::isfinite(sp.radius), list_loc,
                      "sphere centre and radius must be finite numbers");
                check(sp.radius != 0, list_loc, "sphere has zero radius");
                scene->shapes.spheres.push_back(
                    Sphere{sp.center, std::fabs(sp.radius), e.material, sp.radius < 0});
                record(ShapeDesc::Kind::Sphere, false, list_file, e.line, -1);
                continue;
            }
            check(e.count >= 3 && size_t(e.first) + e.count <= list.points.size() &&
                      (!e.patch || list.normals.size() == list.points.size()),
                  list_loc, "polygon's vertices are missing");
            if (e.patch)
                build_patch(list.points, list.normals, e.first, e.count, e.material, list_loc,
                            loose);
            else
                build_polygon(list.points, e.first, e.count, e.material,
                              desc.settings.polygon_test, list_loc, scene->shapes, loose);
            record(e.patch ? ShapeDesc::Kind::Patch : ShapeDesc::Kind::Polygon, false, list_file,
                   e.line, -1);
        }
    };
    for (size_t i = 0; i < desc.shapes.size(); ++i) {
        build_list_until(i);
        const ShapeDesc& d = desc.shapes[i];
        int material = -1;  // a mesh without one keeps its file's materials
        if (!(d.kind == ShapeDesc::Kind::Mesh && d.material.empty())) {
            auto it = material_index.find(d.material);
            check(it != material_index.end(), d.loc, "unknown material '" + d.material + "'");
            material = it->second;
        }
        build_and_record(d, material, false);
    }
    build_list_until(desc.shapes.size());
    for (const auto& [d, material] : light_shapes) build_and_record(d, material, true);
    // After the meshes: their MTL materials are appended to the scene's.
    for (const Material& m : scene->materials) {
        scene->has_transmissive |= m.is_transmissive();
        scene->has_cutouts |= m.has_cutout();
    }
    for (TriangleMesh* m : {&loose.flat, &loose.smooth}) {
        if (m->indices.empty()) continue;
        m->name = m == &loose.flat ? "triangles" : "patches";
        // One material for all (SPD's mountain): no table of them.
        if (std::all_of(m->materials.begin(), m->materials.end(),
                        [&](int id) { return id == m->materials[0]; })) {
            m->material = m->materials[0];
            m->materials = {};
        }
        uint32_t mesh = scene->shapes.add_mesh(std::move(*m));
        origins.instances.push_back(-1);  // the triangles are told apart one by one
        origins.mesh_triangles.resize(scene->shapes.meshes.size());
        origins.mesh_triangles[mesh] =
            std::move(m == &loose.flat ? loose.flat_origins : loose.smooth_origins);
    }
    add_emitter_lights(*scene);
    Bounds3f bounds = shape_set_bounds(scene->shapes);
    scene->scene_radius = bounds.empty() ? 1 : std::max(1e-6f, 0.5f * length(bounds.diagonal()));
    if (!bounds.empty()) scene->scene_center = bounds.center();
    // Path tracing picks lights by power; the environment of radiance L around a scene of
    // radius R sends 4 pi^2 R^2 L (pbrt-v4's UniformInfiniteLight::Phi).
    std::vector<float> power;
    for (const Light& l : scene->lights) power.push_back(light_power(l, scene->scene_radius));
    if (!scene->environment.is_black()) {
        // pi R^2 times the integral of L over the sphere: 4 pi^2 R^2 L for a constant.
        scene->environment_light = int(scene->lights.size());
        power.push_back(kPi * scene->scene_radius * scene->scene_radius *
                        scene->environment.luminance_integral());
    }
    scene->light_choice = AliasTable(power);
    if (accel != AccelKind::Linear) {
        // Embree's tree is of the same order as Lucent's; both are checked by Lucent's estimate.
        const ShapeSet& s = scene->shapes;
        uint64_t shapes = s.spheres.size() + s.polygons.size() + s.cones.size() + s.disks.size() +
                          s.moving_spheres.size();
        uint64_t primitives = shapes, largest = shapes, meshes = 0;
        for (const TriangleMesh& m : s.meshes) {
            primitives += m.triangle_count();
            largest = std::max<uint64_t>(largest, m.triangle_count());
            // The meshes stay while the tree is built over them.
            meshes += m.positions.size() * sizeof(Point3f) + m.normals.size() * sizeof(Normal3f) +
                      m.uvs.size() * sizeof(m.uvs[0]) + m.indices.size() * sizeof(uint32_t) +
                      m.materials.size() * sizeof(int);
        }
        check_memory(SourceLoc{desc.source, 0, 0},
                     fmt::format("building the BVH over {} primitives", primitives),
                     meshes + bvh_bytes(primitives, largest) +
                         polygon_tree_bytes(s.polygons.size(), s.polygon_vertices.size()));
    }
    return scene;
}

}  // namespace

std::unique_ptr<Scene> build_scene(const SceneDesc& desc, AccelKind accel) {
    auto scene = build_scene_shapes(desc, accel);
    scene->accel = make_accel(scene->shapes, accel);
    return scene;
}

std::unique_ptr<Scene> build_scene(SceneDesc&& desc, AccelKind accel) {
    auto scene = build_scene_shapes(desc, accel);
    desc.polygons = {};  // in the scene's meshes now: freed before the tree is built
    scene->accel = make_accel(scene->shapes, accel);
    return scene;
}

}  // namespace lucent
