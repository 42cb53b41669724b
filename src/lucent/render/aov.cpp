// SPDX-License-Identifier: MIT
// The debug pass: a RayObserver follows each pixel's ray tree and records what the debug images
// show; the values then become raw images or false-colour pictures.
#include "lucent/render/aov.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iterator>
#include <stdexcept>

#include "lucent/accel/bvh_accel.h"
#include "lucent/core/error.h"
#include "lucent/core/parallel.h"
#include "lucent/io/exr_io.h"
#include "lucent/io/image_io.h"
#include "lucent/render/distribution.h"
#include "lucent/render/false_color.h"
#include "lucent/render/ray_observer.h"
#include "lucent/render/sampler.h"
#include "lucent/scene/scene.h"

namespace lucent {
namespace {

bool same_primitive(const SurfaceHit& a, const SurfaceHit& b) {
    if (a.prim.kind != b.prim.kind || a.prim.index != b.prim.index) return false;
    return kind_of(a.prim) != PrimKind::Triangle || a.instance == b.instance;
}

// The surface colour shading uses at the hit (whitted.cpp's `base`).
Color albedo_at(const Scene& scene, const SurfaceHit& hit) {
    const Material& m = scene.materials[hit.material];
    if (m.texture < 0) return m.color;
    return evaluate(scene.textures[m.texture], scene.tex_coord(hit));
}

// Follows one pixel's ray tree. Depth 1 is the eye ray; every depth-2 ray and every shadow ray
// traced while at depth 1 was spawned at the first hit, which is what acne is checked against.
class AovObserver final : public RayObserver {
public:
    AovObserver(const Scene& scene, float scene_size, AovPixel& out)
        : m_scene(scene), m_scene_size(scene_size), m_out(out) {}

    const Ray& camera_ray() const { return m_camera_ray; }

    void begin_ray(RayKind kind, const Ray& ray, int depth, const Color&) override {
        if (kind == RayKind::Camera) m_camera_ray = ray;
        m_depth = depth;
        m_ray = ray;
        m_out.ray_depth = std::max(m_out.ray_depth, depth);
    }

    void hit(const SurfaceHit& hit, const Normal3f&, bool) override {
        ++m_out.hits;
        if (m_depth == 1) {
            m_first = hit;
            m_bound = acne_distance_bound(hit, m_scene_size);
            m_out.hit = true;
            m_out.depth = hit.t * length(m_ray.d);
            m_out.normal = face_forward(hit.ns, -m_ray.d);
            m_out.albedo = albedo_at(m_scene, hit);
            m_out.object = object_id(m_scene, hit);
            m_out.material = hit.material;
        } else if (m_depth == 2 && is_self_hit(m_first, hit, m_bound)) {
            m_out.acne = true;  // a reflected or transmitted ray from the first hit
        }
    }

    void miss(const Color&) override {}

    void shadow(int, const LightSample&, const Ray& shadow_ray, bool traced, const Color&,
                const Color&) override {
        if (!traced) return;
        SurfaceHit blocker;
        if (!m_scene.intersect(shadow_ray, &blocker)) return;
        ++m_out.hits;
        if (m_depth == 1 && is_self_hit(m_first, blocker, m_bound)) m_out.acne = true;
    }

    void shade(const Color&, const Color&, const Color&, const Color&, const Color&) override {}

    void end_ray(const Color&) override { --m_depth; }  // children are always one level down

private:
    const Scene& m_scene;
    float m_scene_size;
    AovPixel& m_out;
    int m_depth = 0;
    Ray m_ray, m_camera_ray;
    SurfaceHit m_first;
    float m_bound = 0;
};

const BvhAccel* bvh_of(const Scene& scene, bool count_bvh_nodes) {
    if (!count_bvh_nodes) return nullptr;
    const auto* bvh = dynamic_cast<const BvhAccel*>(scene.accel.get());
    if (!bvh)
        throw std::invalid_argument(
            "the bvh_nodes debug image counts the nodes of Lucent's BVH: render with --accel bvh");
    return bvh;
}

AovPixel trace_pixel(const Scene& scene, const SamplingPlan& plan, Sampler& sampler,
                     const BvhAccel* bvh, int x, int y, float size) {
    AovPixel pixel;
    AovObserver observer(scene, size, pixel);
    RayStats stats;
    Point2f film;
    trace_pixel_sample(scene, plan, sampler, x, y, 0, &film, stats, &observer);
    if (!pixel.hit) pixel.ray_depth = 0;
    if (bvh) {
        PrimHit ph;
        uint32_t nodes = 0;
        bvh->intersect_counting(observer.camera_ray(), &ph, &nodes);
        pixel.bvh_nodes = static_cast<int>(nodes);
    }
    return pixel;
}

// The plan of the beauty render, with every pixel's sample 0 moved to the pixel centre.
SamplingPlan debug_plan(const Scene& scene) {
    SamplingPlan plan = make_sampling_plan(scene.settings);
    plan.max_spp = 1;  // trace_pixel_sample's "one sample through the centre" case
    return plan;
}

bool is_scalar(AovKind kind) { return kind != AovKind::Normal && kind != AovKind::Albedo; }

Color raw_value(const AovPixel& p, AovKind kind) {
    switch (kind) {
        case AovKind::Depth: return Color(p.depth);
        case AovKind::Normal: return Color(p.normal.x, p.normal.y, p.normal.z);
        case AovKind::Albedo: return p.albedo;
        case AovKind::Object: return Color(float(p.object));
        case AovKind::Material: return Color(float(p.material));
        case AovKind::Hits: return Color(float(p.hits));
        case AovKind::RayDepth: return Color(float(p.ray_depth));
        case AovKind::BvhNodes: return Color(float(p.bvh_nodes));
        case AovKind::Acne: return Color(p.acne ? 1.0f : 0.0f);
    }
    return Color(0);
}

// A colour of its own for each id, bright enough to tell from the black background.
Color id_color(int id) {
    if (id < 0) return Color(0);
    uint64_t h = uint64_t(uint32_t(id)) + 0x9E3779B97F4A7C15ull;  // splitmix64
    h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
    h ^= h >> 31;
    auto channel = [&](int shift) {
        return srgb_to_linear(0.2f + 0.8f * float((h >> shift) & 0xFF) / 255.0f);
    };
    return Color(channel(0), channel(8), channel(16));
}

Film heat_map(const AovBuffer& aovs, AovKind kind) {
    // Depth ranges over the hits (the background stays black); counts start at 0.
    bool depth = kind == AovKind::Depth;
    float lo = depth ? kInfinity : 0, hi = 0;
    for (const AovPixel& p : aovs.pixels) {
        if (depth && !p.hit) continue;
        float v = raw_value(p, kind).r;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    if (lo > hi) lo = hi = 0;  // no hit at all
    Film image(aovs.width, aovs.height);
    for (int y = 0; y < aovs.height; ++y)
        for (int x = 0; x < aovs.width; ++x) {
            const AovPixel& p = aovs.at(x, y);
            if (depth && !p.hit) continue;
            float v = raw_value(p, kind).r;
            image.at(x, y) = turbo(hi > lo ? (v - lo) / (hi - lo) : 0.0f);
        }
    return with_legend(image, lo, hi);
}

ExrLayer exr_layer(const AovBuffer& aovs, AovKind kind) {
    ExrLayer layer{aov_name(kind), is_scalar(kind) ? 1 : 3, {}};
    layer.pixels.reserve(aovs.pixels.size() * layer.channels);
    for (const AovPixel& p : aovs.pixels) {
        Color c = raw_value(p, kind);
        if (layer.channels == 1)
            layer.pixels.push_back(c.r);
        else
            layer.pixels.insert(layer.pixels.end(), {c.r, c.g, c.b});
    }
    return layer;
}

}  // namespace

const char* aov_name(AovKind kind) {
    switch (kind) {
        case AovKind::Depth: return "depth";
        case AovKind::Normal: return "normal";
        case AovKind::Albedo: return "albedo";
        case AovKind::Object: return "object";
        case AovKind::Material: return "material";
        case AovKind::Hits: return "hits";
        case AovKind::RayDepth: return "ray_depth";
        case AovKind::BvhNodes: return "bvh_nodes";
        case AovKind::Acne: return "acne";
    }
    return "?";
}

bool parse_aov_kind(const std::string& name, AovKind* kind) {
    for (AovKind k : kAllAovKinds)
        if (name == aov_name(k)) {
            *kind = k;
            return true;
        }
    return false;
}

std::string aov_names() {
    std::string names;
    for (AovKind k : kAllAovKinds) names += (names.empty() ? "" : ", ") + std::string(aov_name(k));
    return names;
}

std::vector<AovKind> parse_aov_list(const std::vector<std::string>& names) {
    std::vector<AovKind> kinds;
    for (const std::string& list : names) {
        size_t start = 0;
        while (start <= list.size()) {
            size_t comma = std::min(list.find(',', start), list.size());
            std::string name = list.substr(start, comma - start);
            start = comma + 1;
            AovKind kind;
            if (!parse_aov_kind(name, &kind))
                throw std::invalid_argument("unknown debug image '" + name +
                                            "' (known: " + aov_names() + ")");
            if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) kinds.push_back(kind);
        }
    }
    return kinds;
}

std::string aov_path(const std::string& output, AovKind kind) {
    std::filesystem::path path(output);
    std::string extension = path.extension().string();
    path.replace_extension();
    return path.string() + "." + aov_name(kind) + extension;
}

int object_id(const Scene& scene, const SurfaceHit& hit) {
    int shape = scene.shape_of(hit);
    if (shape >= 0) return shape;
    // Scenes built without origins (by hand, in tests): a dense index after the described shapes.
    const ShapeSet& s = scene.shapes;
    const size_t sizes[] = {s.spheres.size(), s.planes.size(),   s.polygons.size(),
                            s.instances.size(), s.cones.size(), s.disks.size(),
                            s.moving_spheres.size()};
    static_assert(std::size(sizes) == size_t(PrimKind::Count), "one size per kind");
    size_t id = scene.shape_info.size();
    for (uint32_t k = 0; k < hit.prim.kind && k < std::size(sizes); ++k) id += sizes[k];
    id += kind_of(hit.prim) == PrimKind::Triangle ? hit.instance : hit.prim.index;
    return static_cast<int>(id);
}

float acne_distance_bound(const SurfaceHit& origin, float scene_size) {
    return std::max(8 * origin.p_error, 1e-4f * scene_size);
}

bool is_self_hit(const SurfaceHit& origin, const SurfaceHit& next, float bound) {
    return same_primitive(origin, next) && next.t <= bound;
}

float scene_size(const Scene& scene) {
    const ShapeSet& s = scene.shapes;
    Bounds3f box;
    box.extend(scene.camera.eye());
    auto add = [&](PrimKind kind, size_t count) {
        for (uint32_t i = 0; i < count; ++i) box.extend(shape_bounds(s, make_prim_ref(kind, i)));
    };
    add(PrimKind::Sphere, s.spheres.size());
    add(PrimKind::Polygon, s.polygons.size());
    add(PrimKind::Cone, s.cones.size());
    add(PrimKind::Disk, s.disks.size());
    add(PrimKind::MovingSphere, s.moving_spheres.size());
    for (const MeshInstance& inst : s.instances)
        box.extend(instance_bounds(inst, s.meshes[inst.mesh].bounds()));
    float size = length(box.diagonal());
    return std::isfinite(size) ? size : 0.0f;
}

AovPixel trace_aov_pixel(const Scene& scene, int x, int y, float size, bool count_bvh_nodes) {
    SamplingPlan plan = debug_plan(scene);
    Sampler sampler(plan.sampler, plan.spp, plan.seed);
    return trace_pixel(scene, plan, sampler, bvh_of(scene, count_bvh_nodes), x, y, size);
}

AovBuffer render_aovs(const Scene& scene, bool count_bvh_nodes, int threads) {
    const BvhAccel* bvh = bvh_of(scene, count_bvh_nodes);
    const SamplingPlan plan = debug_plan(scene);
    const float size = scene_size(scene);
    AovBuffer aovs;
    aovs.width = scene.camera.width();
    aovs.height = scene.camera.height();
    aovs.pixels.resize(size_t(aovs.width) * aovs.height);
    parallel_for(aovs.height, std::max(1, threads), [&](int y, int) {
        Sampler sampler(plan.sampler, plan.spp, plan.seed);
        for (int x = 0; x < aovs.width; ++x)
            aovs.at(x, y) = trace_pixel(scene, plan, sampler, bvh, x, y, size);
    });
    return aovs;
}

Film aov_values(const AovBuffer& aovs, AovKind kind) {
    Film image(aovs.width, aovs.height);
    for (int y = 0; y < aovs.height; ++y)
        for (int x = 0; x < aovs.width; ++x) image.at(x, y) = raw_value(aovs.at(x, y), kind);
    return image;
}

Film aov_preview(const AovBuffer& aovs, AovKind kind) {
    switch (kind) {
        case AovKind::Depth:
        case AovKind::Hits:
        case AovKind::RayDepth:
        case AovKind::BvhNodes:
            return heat_map(aovs, kind);
        default:
            break;
    }
    Film image(aovs.width, aovs.height);
    for (int y = 0; y < aovs.height; ++y)
        for (int x = 0; x < aovs.width; ++x) {
            const AovPixel& p = aovs.at(x, y);
            Color& c = image.at(x, y);
            if (!p.hit) continue;  // background: black
            switch (kind) {
                case AovKind::Normal: {
                    // The file's 8-bit values are 0.5 + 0.5 n itself (as normal maps store
                    // them), so undo the sRGB encoding write_image applies.
                    auto encode = [](float v) { return srgb_to_linear(0.5f + 0.5f * v); };
                    c = Color(encode(p.normal.x), encode(p.normal.y), encode(p.normal.z));
                    break;
                }
                case AovKind::Albedo: c = p.albedo; break;
                case AovKind::Object: c = id_color(p.object); break;
                case AovKind::Material: c = id_color(p.material); break;
                case AovKind::Acne:
                    c = p.acne ? Color(1, 0, 0) : Color(0.03f + 0.3f * luminance(p.albedo));
                    break;
                default: break;
            }
        }
    return image;
}

void write_image_with_aovs(const Film& beauty, const std::string& output, float exposure,
                           const AovBuffer& aovs, const std::vector<AovKind>& kinds) {
    ImageFormat format = image_format_for(output);
    if (format == ImageFormat::Exr) {
        // One file: the beauty image as the unnamed layer, each AOV as a layer of its name.
        const float scale = std::exp2(exposure);
        std::vector<ExrLayer> layers{{"", 3, {}}};
        layers[0].pixels.reserve(beauty.pixels().size() * 3);
        for (const Color& c : beauty.pixels())
            layers[0].pixels.insert(layers[0].pixels.end(), {c.r * scale, c.g * scale, c.b * scale});
        for (AovKind kind : kinds) layers.push_back(exr_layer(aovs, kind));
        write_exr(output, beauty.width(), beauty.height(), layers);
        return;
    }
    // Every image is made before the first is written: a failure leaves nothing half done.
    std::vector<Film> images;
    for (AovKind kind : kinds)
        images.push_back(format == ImageFormat::Pfm ? aov_values(aovs, kind)
                                                    : aov_preview(aovs, kind));
    std::vector<std::string> written;
    try {
        write_image(beauty, output, exposure);
        written.push_back(output);
        for (size_t i = 0; i < kinds.size(); ++i) {
            std::string path = aov_path(output, kinds[i]);
            write_image(images[i], path);
            written.push_back(path);
        }
    } catch (const Error&) {
        std::error_code ec;
        for (const std::string& path : written) std::filesystem::remove(path, ec);
        throw;
    }
}

}  // namespace lucent
