// SPDX-License-Identifier: MIT
// `lucent render`: load, build, render, write, report.
#include "lucent/app/commands.h"
#include "lucent/app/interrupt.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include <fmt/format.h>

#include "lucent/app/frames.h"
#include "lucent/app/json.h"
#include "lucent/app/report.h"
#include "lucent/core/error.h"
#include "lucent/core/memory_budget.h"
#include "lucent/core/parallel.h"
#include "lucent/farm/mpi.h"
#include "lucent/farm/parts.h"
#include "lucent/accel/bvh_accel.h"
#include "lucent/io/file_io.h"
#include "lucent/io/image_io.h"
#include "lucent/io/mesh_reader.h"
#include "lucent/io/nff_reader.h"
#include "lucent/io/yaml_reader.h"
#include "lucent/render/aov.h"
#include "lucent/render/distribution.h"
#include "lucent/render/film.h"
#include "lucent/render/sppm.h"
#include "lucent/render/checkpoint.h"
#include "lucent/render/tonemap.h"
#include "lucent/scene/build_scene.h"

namespace lucent {
namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}


struct Timings {
    double wall = 0, load = 0, render = 0;
};

std::string stats_json(const RenderArgs& args, const Scene& scene, const Timings& t,
                       const RayStats& rays, int threads, uint64_t hash) {
    uint64_t paths = 0;
    for (uint64_t n : rays.path_length) paths += n;
    Json j;
    j["scene"] = args.scene;
    j["output"] = args.output;
    j["wall_s"] = json_rounded(t.wall, 6);
    j["load_s"] = json_rounded(t.load, 6);
    j["render_s"] = json_rounded(t.render, 6);
    j["width"] = scene.camera.width();
    j["height"] = scene.camera.height();
    j["primitives"] = scene.shapes.size();
    j["lights"] = scene.lights.size();
    j["threads"] = threads;
    j["max_depth"] = scene.settings.max_depth;
    j["spp"] = scene.settings.spp;
    j["sampler"] = scene.settings.sampler;
    j["filter"] = scene.settings.filter;
    j["seed"] = scene.settings.seed;
    j["integrator"] = scene.settings.integrator.empty() ? "whitted" : scene.settings.integrator;
    j["paths"] = paths;
    j["roulette_ends"] = rays.roulette_ends;
    j["photons"] = rays.photons;
    j["image_hash"] = fmt::format("{:016x}", hash);
    j["rays"] = {{"camera", rays.camera},
                 {"camera_hits", rays.camera_hits},
                 {"shadow", rays.shadow},
                 {"shadow_blocked", rays.shadow_blocked},
                 {"reflected", rays.reflected},
                 {"refracted", rays.refracted},
                 {"total", rays.total()}};
    j["nan_samples"] = rays.problems[0];
    j["infinite_samples"] = rays.problems[1];
    j["negative_samples"] = rays.problems[2];
    j["peak_memory_bytes"] = peak_memory_bytes();
    j["mrays_per_s"] = json_rounded(t.render > 0 ? rays.total() / t.render * 1e-6 : 0.0, 4);
    return json_text(j);
}

}  // namespace

void frame_all(const std::vector<Point3f>& points, const Vector3f& view, CameraDesc& camera,
               float fill) {
    Bounds3f b;
    for (const Point3f& p : points) b.extend(p);
    Point3f c = b.center();
    float r = std::max(0.5f * length(b.diagonal()), 1e-6f);
    // The view basis and the tangents of the half fields of view (fov is across the shorter side).
    Vector3f w = normalize(view), right = normalize(cross(camera.up, w)), up = cross(w, right);
    float aspect = float(camera.width) / float(camera.height);
    float tan_short = std::tan(radians(camera.fov) / 2);
    float tan_x = aspect >= 1 ? tan_short * aspect : tan_short;
    float tan_y = aspect >= 1 ? tan_short : tan_short / aspect;
    // The bounding sphere's distance first: everything is in front and within the view. Then the
    // silhouette, which a mesh's vertices bound exactly, is centred and scaled to `fill` of the
    // limiting image side; perspective makes it a fixed point, reached in a few steps.
    float dist = r / std::sin(std::atan(std::min(tan_x, tan_y))) * 1.05f;
    float shift_x = 0, shift_y = 0;
    // The silhouette's extent, over blocks of points on all cores: minima and maxima are exact,
    // so the frame is the same for any thread count.
    constexpr size_t kBlock = size_t(1) << 16;
    const int blocks = int((points.size() + kBlock - 1) / kBlock);
    struct Extent {
        float lo_x = 1e30f, hi_x = -1e30f, lo_y = 1e30f, hi_y = -1e30f;
    };
    std::vector<Extent> extents(static_cast<size_t>(blocks));
    for (int step = 0; step < 12 && !points.empty(); ++step) {
        Point3f eye = c + w * dist + right * shift_x + up * shift_y;
        parallel_for(blocks, hardware_threads(), [&](int b, int) {
            Extent e;
            const size_t end = std::min(points.size(), size_t(b + 1) * kBlock);
            for (size_t i = size_t(b) * kBlock; i < end; ++i) {
                Vector3f q = points[i] - eye;
                float depth = std::max(-dot(q, w), 1e-6f * r);
                float sx = dot(q, right) / (depth * tan_x), sy = dot(q, up) / (depth * tan_y);
                e.lo_x = std::min(e.lo_x, sx), e.hi_x = std::max(e.hi_x, sx);
                e.lo_y = std::min(e.lo_y, sy), e.hi_y = std::max(e.hi_y, sy);
            }
            extents[size_t(b)] = e;
        });
        float lo_x = 1e30f, hi_x = -1e30f, lo_y = 1e30f, hi_y = -1e30f;
        for (const Extent& e : extents) {
            lo_x = std::min(lo_x, e.lo_x), hi_x = std::max(hi_x, e.hi_x);
            lo_y = std::min(lo_y, e.lo_y), hi_y = std::max(hi_y, e.hi_y);
        }
        float extent = std::max(hi_x - lo_x, hi_y - lo_y) / 2;  // of the image's [-1, 1]
        shift_x += 0.5f * (lo_x + hi_x) * tan_x * dist;
        shift_y += 0.5f * (lo_y + hi_y) * tan_y * dist;
        // Never closer than just outside the bounding sphere, so no vertex falls behind.
        dist = std::max(dist * extent / fill, 1.01f * r);
    }
    camera.from = c + w * dist + right * shift_x + up * shift_y;
    camera.at = camera.from - w * dist;
}

SceneDesc quick_look_scene(const std::string& path, std::vector<std::string>* warnings) {
    // Frame the mesh from the front, a little right and above, as a viewer's "frame all" does.
    auto loaded_mesh = std::make_shared<TriangleMesh>(read_any_mesh(path, warnings));
    const TriangleMesh& loaded = *loaded_mesh;
    Bounds3f b = loaded.bounds();
    Point3f c = b.center();
    float r = std::max(0.5f * length(b.diagonal()), 1e-6f);
    SceneDesc d;
    d.source = path;
    d.camera.fov = 40;
    d.camera.width = 800;
    d.camera.height = 600;
    Vector3f view = normalize(Vector3f(0.4f, 0.35f, 1.0f));
    d.camera.up = Vector3f(0, 1, 0);
    frame_all(loaded.positions, view, d.camera, kQuickLookFill);
    d.camera.hither = 0;
    d.camera.loc = SourceLoc{path, 0, 0};
    d.background = Color(0.18f, 0.2f, 0.24f);
    LightDesc key, fill;
    key.position = c + Vector3f(-0.6f, 1.0f, 0.8f) * (4 * r);
    key.color = Color(0.85f);
    fill.position = c + Vector3f(1.0f, 0.3f, 0.6f) * (4 * r);
    fill.color = Color(0.3f);
    d.lights = {key, fill};
    MaterialDesc neutral;
    neutral.name = "neutral";
    neutral.loc = SourceLoc{path, 0, 0};
    neutral.color = Color(0.75f);
    neutral.ambient = 0.15f;
    neutral.diffuse = 0.85f;
    neutral.specular = Color(0.15f);
    neutral.shininess = 40;
    if (loaded.file_materials.empty()) d.materials.push_back(neutral);
    ShapeDesc mesh;
    mesh.kind = ShapeDesc::Kind::Mesh;
    mesh.file = path;
    mesh.preloaded = loaded_mesh;  // read once: build_scene takes it
    // The file's own materials if it has them (OBJ's MTL), else the neutral grey.
    mesh.material = loaded.file_materials.empty() ? "neutral" : "";
    mesh.loc = SourceLoc{path, 0, 0};
    d.shapes.push_back(mesh);
    return d;
}

// What load_scene reads, for the messages about what it cannot.
static const char* const kReadableFormats =
    "Lucent reads scenes (.nff, .yaml, .yml; docs/scene-format.md) and meshes, which it frames "
    "in a quick look (.obj, .ply, .stl, .gltf, .glb)";

SceneDesc load_scene(const std::string& path, std::vector<std::string>* warnings,
                     NffColors nff_colors, std::optional<int> frame) {
    std::string ext = lower_extension(path);
    std::error_code ec;
    if (!fs::exists(path, ec)) throw Error(SourceLoc{path, 0, 0}, "no such file");
    if (fs::is_directory(path, ec)) {
        // Name the scenes it holds, so that the next command is a copy away.
        std::vector<std::string> found;
        for (const auto& entry : fs::directory_iterator(path, ec)) {
            std::string e = lower_extension(entry.path().string());
            if (e == ".nff" || e == ".yaml" || e == ".yml" || is_any_mesh_file(entry.path().string()))
                found.push_back(entry.path().filename().string());
        }
        std::sort(found.begin(), found.end());
        std::string list;
        for (size_t i = 0; i < found.size() && i < 8; ++i) list += (i ? ", " : "") + found[i];
        if (found.size() > 8) list += fmt::format(" and {} more", found.size() - 8);
        throw Error(SourceLoc{path, 0, 0},
                    std::string("is a folder, not a scene: ") + kReadableFormats +
                        (found.empty() ? "; it holds none of them" : "; it holds " + list));
    }
    if (ext == ".nff") return read_nff(path, nff_colors);
    if (ext == ".yaml" || ext == ".yml")
        return read_yaml_scene(path, warnings,
                               frame ? std::optional<double>(*frame) : std::nullopt);
    if (is_any_mesh_file(path)) return quick_look_scene(path, warnings);
    throw Error(SourceLoc{path, 0, 0}, "unknown scene format '" + ext + "': " + kReadableFormats);
}

int run_info(const std::string& path) {
    std::vector<std::string> warnings;
    std::unique_ptr<Scene> scene;
    SceneDesc desc;
    try {
        desc = load_scene(path, &warnings);
        scene = build_scene(desc, AccelKind::Linear);
    } catch (const Error& e) {
        std::fprintf(stderr, "%s: error: %s\n", e.loc().to_string().c_str(), e.message().c_str());
        return kExitBadInput;
    }
    const ShapeSet& s = scene->shapes;
    Bounds3f bounds = shape_set_bounds(s);
    size_t moving_instances = std::count_if(s.instances.begin(), s.instances.end(),
                                            [](const MeshInstance& i) { return i.moving; });
    // Materials nothing refers to are worth a warning: usually a misspelt name.
    std::vector<int> uses(desc.materials.size(), 0);
    std::unordered_map<std::string, size_t> by_name;
    for (size_t m = 0; m < desc.materials.size(); ++m) by_name.emplace(desc.materials[m].name, m);
    for (const ShapeDesc& d : desc.shapes)
        if (auto it = by_name.find(d.material); it != by_name.end()) ++uses[it->second];
    for (const PolygonListDesc::Entry& e : desc.polygons.entries) ++uses[e.material];
    for (size_t m = 0; m < desc.materials.size(); ++m)
        if (uses[m] == 0)
            warnings.push_back(desc.materials[m].loc.to_string() + ": warning: material '" +
                               desc.materials[m].name + "' is not used");
    const CameraDesc& c = desc.camera;
    std::printf("scene      %s\n", path.c_str());
    std::printf("camera     from (%g, %g, %g) at (%g, %g, %g) up (%g, %g, %g), fov %g, %d x %d\n",
                c.from.x, c.from.y, c.from.z, c.at.x, c.at.y, c.at.z, c.up.x, c.up.y, c.up.z, c.fov,
                c.width, c.height);
    std::printf("shapes     %zu spheres, %zu planes, %zu polygons, %zu cones, %zu disks, %zu triangles\n",
                s.spheres.size(), s.planes.size(), s.polygons.size(), s.cones.size(), s.disks.size(),
                s.triangle_count());
    if (!s.moving_spheres.empty() || moving_instances > 0)
        std::printf("motion     %zu moving spheres, %zu moving mesh placements\n",
                    s.moving_spheres.size(), moving_instances);
    std::printf("meshes     %zu (placed %zu times)\n", s.meshes.size(), s.instances.size());
    if (desc.animation.present)
        std::printf("animation  frames %d to %d, %d keyed (camera keys, transform_keys), %s; "
                    "shown at frame %g\n",
                    desc.animation.first, desc.animation.last, desc.animation.tracks,
                    desc.animation.interpolation == Interpolation::Smooth ? "smooth" : "linear",
                    desc.animation.frame);
    size_t area = std::count_if(scene->lights.begin(), scene->lights.end(),
                                [](const Light& l) { return is_area_light(l); });
    std::printf("lights     %zu (%zu with area: soft shadows)\n", scene->lights.size(), area);
    std::printf("materials  %zu\n", desc.materials.size());
    std::printf("textures   %zu\n", desc.textures.size());
    if (!bounds.empty())
        std::printf("bounds     (%g, %g, %g) to (%g, %g, %g)\n", bounds.min.x, bounds.min.y,
                    bounds.min.z, bounds.max.x, bounds.max.y, bounds.max.z);
    if (desc.settings.integrator == "sppm") {
        try {
            SppmPlan p = make_sppm_plan(*scene);
            std::printf("render     photon mapping (sppm), %d iterations of %d photons, radius %g, "
                        "alpha %g, at most %d segments\n",
                        p.iterations, p.photons, p.radius, p.alpha, desc.settings.max_depth);
        } catch (const std::invalid_argument& e) {
            std::printf("render     photon mapping (sppm): %s\n", e.what());
        }
    } else if (desc.settings.integrator == "path")
        std::printf("render     path tracing, at most %d segments, roulette from segment %d%s\n",
                    desc.settings.max_depth, desc.settings.rr_depth,
                    desc.settings.clamp > 0 ? fmt::format(", clamp {}", desc.settings.clamp).c_str()
                                            : "");
    else
        std::printf("render     max depth %d, min weight %g%s\n", desc.settings.max_depth,
                    desc.settings.min_weight, desc.settings.spd_rules ? ", SPD rules" : "");
    const RenderSettings& rs = desc.settings;
    std::printf("sampling   %d spp, %s sampler, seed %u, %s filter", rs.spp, rs.sampler.c_str(),
                rs.seed, rs.filter.c_str());
    if (rs.filter_radius > 0) std::printf(" radius %g", rs.filter_radius);
    if (rs.adaptive_threshold > 0)
        std::printf(", adaptive %g up to %d spp", rs.adaptive_threshold,
                    rs.max_spp > 0 ? rs.max_spp : 16 * rs.spp);
    if (rs.light_radius > 0) std::printf(", light radius %g", rs.light_radius);
    std::printf("\n");
    const Camera& cam = scene->camera;
    if (cam.has_lens() || c.shutter_close > c.shutter_open)
        std::printf("lens       aperture %g, focus distance %g, shutter [%g, %g]\n",
                    cam.aperture_radius(), cam.focus_distance(), c.shutter_open, c.shutter_close);
    if (cam.is_physical())
        std::printf("exposure   ISO %g, %g s at f/%g: EV100 %.2f (radiance scaled by %.4g)%s\n",
                    c.iso, c.exposure_time > 0 ? c.exposure_time
                           : c.shutter_close > c.shutter_open ? c.shutter_close - c.shutter_open
                                                              : 1.0f / 125,
                    c.f_number, cam.ev100(), cam.exposure_scale(),
                    cam.vignetting() ? ", cos^4 vignetting" : "");
    else if (cam.vignetting())
        std::printf("exposure   cos^4 vignetting\n");
    const EnvironmentDesc& env = desc.environment;
    if (env.kind == EnvironmentDesc::Kind::Map)
        std::printf("environment %s, %d x %d, rotated %g degrees, intensity %g\n", env.file.c_str(),
                    scene->environment.width(), scene->environment.height(), env.rotation,
                    env.intensity);
    else if (env.kind == EnvironmentDesc::Kind::Sky)
        std::printf("environment Preetham sky, turbidity %g, sun %.1f degrees up%s, intensity %g\n",
                    env.turbidity, std::asin(std::clamp(env.sun.y, -1.0f, 1.0f)) * 180 / kPi,
                    env.sun_disk && env.sun.y > 0 ? " (a distant disk light)" : "", env.intensity);
    else if (!desc.background.is_black())
        std::printf("environment constant (%g, %g, %g)\n", desc.background.r, desc.background.g,
                    desc.background.b);
    const ToneMapSettings& tm = desc.tonemap;
    std::printf("tonemap    %s%s\n", tm.op.c_str(),
                tm.auto_exposure ? ", auto exposure"
                : tm.exposure != 0 ? fmt::format(", exposure {:+g} stops", tm.exposure).c_str()
                                   : "");
    for (const std::string& w : warnings) std::printf("%s\n", w.c_str());
    for (const std::string& w : scene->warnings) std::printf("%s\n", w.c_str());
    return 0;
}

void apply_resolution(CameraDesc& camera, std::optional<int> width, std::optional<int> height) {
    if (width && height) {
        camera.width = *width;
        camera.height = *height;
    } else if (width) {
        camera.height = std::max(1, static_cast<int>(std::lround(double(*width) * camera.height / camera.width)));
        camera.width = *width;
    } else if (height) {
        camera.width = std::max(1, static_cast<int>(std::lround(double(*height) * camera.width / camera.height)));
        camera.height = *height;
    }
}

AccelKind accel_kind(const std::string& name) {
    if (name == "embree") return AccelKind::Embree;
    if (name == "linear") return AccelKind::Linear;
    if (name == "bvh-sah") return AccelKind::BvhObjectSplits;
    if (name == "bvh-spatial") return AccelKind::BvhSpatialSplits;
    return AccelKind::Bvh;
}

SceneDesc load_scene_as_rendered(const RenderArgs& args, std::vector<std::string>* warnings) {
    SceneDesc desc = load_scene(args.scene, warnings,
                                args.nff_colors == "linear" ? NffColors::Linear : NffColors::Srgb,
                                args.frame);
    apply_render_args(args, desc, warnings);
    return desc;
}

void apply_render_args(const RenderArgs& args, SceneDesc& desc, std::vector<std::string>* warnings) {
    apply_resolution(desc.camera, args.width, args.height);
    // 2^28 pixels (16384 x 16384) take 3 GiB of floats; beyond that, refuse rather than die.
    if (int64_t(desc.camera.width) * desc.camera.height > (int64_t(1) << 28))
        throw Error(desc.camera.loc, fmt::format("image of {} x {} pixels is too large "
                                                 "(at most 2^28 pixels)",
                                                 desc.camera.width, desc.camera.height));
    if (args.max_depth) desc.settings.max_depth = *args.max_depth;
    apply_sampling_args(args, desc.settings);
    apply_tonemap_args(args.tone, desc.tonemap);
    if (desc.settings.integrator == "path" && desc.ambient_set && warnings)
        warnings->push_back(desc.ambient_loc.to_string() +
                            ": warning: 'ambient' is ignored by the path tracer, which computes "
                            "the light that bounces between surfaces");
}

void apply_sampling_args(const RenderArgs& args, RenderSettings& settings) {
    if (args.spp) settings.spp = *args.spp;
    if (args.sampler) settings.sampler = *args.sampler;
    if (args.seed) settings.seed = static_cast<uint32_t>(*args.seed);
    if (args.filter) settings.filter = *args.filter;
    if (args.filter_radius) settings.filter_radius = *args.filter_radius;
    if (args.adaptive) settings.adaptive_threshold = *args.adaptive;
    if (args.max_spp) settings.max_spp = *args.max_spp;
    if (args.light_radius) settings.light_radius = *args.light_radius;
    if (args.integrator) settings.integrator = *args.integrator;
    if (args.clamp) settings.clamp = *args.clamp;
    if (args.polygon_test) settings.polygon_test = *args.polygon_test;
    if (args.photons) settings.photons = *args.photons;
    if (args.sppm_radius) settings.sppm_radius = *args.sppm_radius;
    if (args.sppm_alpha) settings.sppm_alpha = *args.sppm_alpha;
}

std::string check_sppm_args(const RenderArgs& args) {
    if (args.photons && *args.photons < 1)
        return fmt::format("--photons must be a positive count, got {}", *args.photons);
    if (args.sppm_radius && !(*args.sppm_radius > 0 && std::isfinite(*args.sppm_radius)))
        return fmt::format("--sppm-radius must be a positive length, got {}", *args.sppm_radius);
    if (args.sppm_alpha && !(*args.sppm_alpha > 0 && *args.sppm_alpha < 1))
        return fmt::format("--sppm-alpha must be in (0, 1), got {}", *args.sppm_alpha);
    return "";
}

namespace {

// Every setting that shapes the image but the sample count and the thread count (which does
// not): what the parts of one render share.
std::string image_options(const RenderArgs& args, const Scene& scene) {
    const RenderSettings& r = scene.settings;
    return fmt::format(
        "{}x{}, {} sampler, seed {}, {} filter radius {}, adaptive {} up to {}, "
        "light radius {}, integrator {}, clamp {}, max depth {}, min weight {}, roulette from {}, "
        "strategy {}, accel {}, NFF colours {}, polygon test {}",
        scene.camera.width(), scene.camera.height(), r.sampler, r.seed, r.filter, r.filter_radius,
        r.adaptive_threshold, r.max_spp, r.light_radius,
        r.integrator.empty() ? "whitted" : r.integrator, r.clamp, r.max_depth, r.min_weight,
        r.rr_depth, int(r.path_sampling), args.accel, args.nff_colors, r.polygon_test) +
           (args.frame ? fmt::format(", frame {}", *args.frame) : std::string());
}

// What a checkpoint must match: the scene file's bytes, the options, the spp and the part.
CheckpointKey checkpoint_key(const RenderArgs& args, const Scene& scene) {
    CheckpointKey key;
    key.scene_hash = hash_file(args.scene);
    key.options = fmt::format("{}, spp {}, part {} by {}", image_options(args, scene),
                              scene.settings.spp, args.part.empty() ? "1/1" : args.part,
                              args.split);
    return key;
}

}  // namespace

// One image: a still, or one frame of an animation.
static int render_one(const RenderArgs& args_in) {
    auto t_start = std::chrono::steady_clock::now();
    // Under mpirun every rank loads the scene; only rank 0 speaks and writes.
    const bool mpi = launched_by_mpirun();
    RenderArgs quiet_worker = args_in;
    if (mpi && mpirun_rank() != 0) quiet_worker.quiet = true;
    const RenderArgs& args = quiet_worker;
    if (mpi && (args.resume || args.time_limit || !args.part.empty())) {
        std::fprintf(stderr, "lucent: error: under mpirun, --resume, --time-limit and --part do "
                             "not apply: the ranks render the whole image together\n");
        return kExitUsage;
    }
    // Usage problems first, before any time is spent.
    try {
        check_writable(args.output);
        if (!args.stats_path.empty()) check_output_path(args.stats_path);
    } catch (const Error& e) {
        std::fprintf(stderr, "lucent: error: %s\n", e.what());
        return kExitUsage;
    }
    if (std::string bad = check_sppm_args(args); !bad.empty()) {
        std::fprintf(stderr, "lucent: error: %s\n", bad.c_str());
        return kExitBadInput;
    }
    // Debug images (render/aov.h); bvh_nodes counts Lucent's own BVH, which the others lack.
    std::vector<AovKind> aov_kinds;
    try {
        aov_kinds = parse_aov_list(args.aov);
        bool nodes = std::count(aov_kinds.begin(), aov_kinds.end(), AovKind::BvhNodes) > 0;
        if (nodes && args.accel.rfind("bvh", 0) != 0)
            throw std::invalid_argument("--aov bvh_nodes counts the nodes of Lucent's BVH: it "
                                        "needs --accel bvh, not --accel " + args.accel);
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "lucent: error: %s\n", e.what());
        return kExitUsage;
    }

    std::unique_ptr<Scene> scene;
    ToneMapSettings tone;
    double build_seconds = 0;
    try {
        std::vector<std::string> warnings;
        SceneDesc desc = load_scene_as_rendered(args, &warnings);
        check_memory(desc.camera.loc,
                     fmt::format("the film of {}x{} pixels", desc.camera.width,
                                 desc.camera.height),
                     film_bytes(desc.camera.width, desc.camera.height));
        tone = desc.tonemap;
        if (args.tone.op && !is_display_path(args.output))
            warnings.push_back("lucent: warning: --tonemap develops .png, .jpg and .ppm images "
                               "only; " + args.output + " stays scene-linear (see 'lucent tonemap')");
        ImageFormat format = image_format_for(args.output);
        if (args.tone.encoding.bit_depth != 8 && format != ImageFormat::Png &&
            format != ImageFormat::Ppm)
            warnings.push_back(fmt::format("lucent: warning: --bit-depth {} applies to .png and "
                                           ".ppm images; {} is written as its format is",
                                           args.tone.encoding.bit_depth, args.output));
        if (!args.quiet)
            for (const std::string& w : warnings) std::fprintf(stderr, "%s\n", w.c_str());
        auto t_build = std::chrono::steady_clock::now();
        scene = build_scene(std::move(desc), accel_kind(args.accel));
        build_seconds = seconds_since(t_build);
        if (!args.quiet)
            for (const std::string& w : scene->warnings) std::fprintf(stderr, "%s\n", w.c_str());
    } catch (const Error& e) {
        std::fprintf(stderr, "%s: error: %s\n", e.loc().to_string().c_str(), e.message().c_str());
        return kExitBadInput;
    }
    const bool sppm = scene->settings.integrator == "sppm";
    if (sppm) {
        if (mpi || args.resume || args.time_limit || !args.part.empty()) {
            std::fprintf(stderr, "lucent: error: --integrator sppm renders in one piece: its "
                                 "pixels' radii are not sums that parts, checkpoints or MPI "
                                 "ranks can merge\n");
            return kExitUsage;
        }
        try {
            make_sppm_plan(*scene);
        } catch (const std::invalid_argument& e) {
            std::fprintf(stderr, "%s: error: %s\n", args.scene.c_str(), e.what());
            return kExitBadInput;
        }
    }
    Timings t;
    t.load = seconds_since(t_start);

    RenderOptions options;
    options.threads = args.threads > 0 ? args.threads : hardware_threads();
    options.progress = !args.quiet && ::isatty(STDERR_FILENO);
    const int width = scene->camera.width(), height = scene->camera.height();
    const std::string checkpoint = checkpoint_path(args.output);
    const CheckpointKey key = checkpoint_key(args, *scene);
    PartSpec part;
    if (!args.part.empty()) {
        // CLI11 has checked the form; what depends on the scene is checked here.
        parse_part(args.part, &part);
        part.split = args.split == "samples" ? PartSpec::Split::Samples : PartSpec::Split::Tiles;
        if (image_format_for(args.output) != ImageFormat::Exr) {
            std::fprintf(stderr, "lucent: error: a part is written as EXR, with its sums as exact "
                                 "integers: give -o NAME.exr, not %s\n", args.output.c_str());
            return kExitUsage;
        }
        if (part.split == PartSpec::Split::Samples && part.count > scene->settings.spp) {
            std::fprintf(stderr, "lucent: error: --split samples into %d parts needs at least %d "
                                 "samples a pixel, not %d\n", part.count, part.count,
                         scene->settings.spp);
            return kExitUsage;
        }
        if (part.split == PartSpec::Split::Samples && scene->settings.adaptive_threshold > 0) {
            std::fprintf(stderr, "lucent: error: --split samples cannot split an adaptive render: "
                                 "a pixel's later samples depend on its earlier ones (split by "
                                 "tiles)\n");
            return kExitUsage;
        }
    }
    RenderState state = args.part.empty() ? RenderState(width, height)
                                          : part_state(part, width, height, scene->settings.spp);
    if (args.resume) {
        try {
            state = read_checkpoint(checkpoint, key, width, height);
        } catch (const Error& e) {
            std::fprintf(stderr, "%s: error: %s\n", e.loc().to_string().c_str(), e.message().c_str());
            return kExitBadInput;
        }
    }
    const int passes_before = state.passes;
    RayStats rays;
    auto t_render = std::chrono::steady_clock::now();
    bool complete = false, sppm_stopped = false;
    std::optional<Film> direct;  // the image of a render that finished its pixels at once
    std::string rank_lines;
    if (mpi) {
        options.progress = false;
        MpiRender run;
        try {
            run = render_with_mpi(*scene, state, options, &rays);
        } catch (const Error& e) {
            std::fprintf(stderr, "lucent: error: %s\n", e.what());
            return kExitUsage;
        }
        if (!run.root) return 0;  // a worker: rank 0 writes the image
        complete = true;
        rank_lines = mpi_report(run);
    } else {
        // Ctrl-C or SIGTERM stops at the end of the pass; a second one ends at once (every
        // output is written atomically, so no file is left half-written).
        InterruptGuard interrupts;
        options.stop = [&] {
            if (interrupts.requested()) return true;
            return args.time_limit && state.passes > passes_before &&
                   seconds_since(t_render) >= *args.time_limit;
        };
        if (sppm) {
            // Stopped between iterations, the image is that of the iterations done; there is
            // no checkpoint to resume from.
            int done = SppmIntegrator().render_iterations(*scene, state.film, options, &rays);
            complete = true;
            sppm_stopped = done < scene->settings.spp;
            if (sppm_stopped)
                std::fprintf(stderr, "lucent: interrupted after %d of %d sppm iterations: %s "
                                     "holds their image\n",
                             done, scene->settings.spp, args.output.c_str());
        } else if (args.part.empty() && !args.resume &&
                   DistributionIntegrator::finishes_pixels_at_once(*scene) && !options.stop()) {
            // One pass finishes every pixel: straight to the image, without the sums that
            // only a checkpoint would need (and one pass never stops to write one).
            direct = DistributionIntegrator().render_finished_pixels(*scene, options, &rays);
            complete = true;
        } else {
            complete = DistributionIntegrator().render_passes(*scene, state, options, &rays);
        }
    }
    const bool interrupted = (!complete || sppm_stopped) && InterruptGuard::last_requested();
    Film film = direct ? std::move(*direct) : develop(state.film, scene->camera.sensor());
    if (direct) expose(scene->camera.sensor(), film);
    t.render = seconds_since(t_render);
    // The debug pass, after the beauty render (which it leaves alone) and before any writing.
    AovBuffer aovs;
    if (!aov_kinds.empty())
        aovs = render_aovs(*scene,
                           std::count(aov_kinds.begin(), aov_kinds.end(), AovKind::BvhNodes) > 0,
                           options.threads);

    auto t_write = std::chrono::steady_clock::now();
    try {
        if (!args.part.empty()) {
            // A part is its sums; an unfinished one is only its checkpoint, so that a merge
            // can never take it for done.
            if (complete) {
                PartHeader h;
                h.part = part;
                h.scene = args.scene;
                h.scene_hash = hash_file(args.scene);
                h.options = image_options(args, *scene);
                h.spp = scene->settings.spp;
                h.sampler = scene->settings.sampler;
                if (part.split == PartSpec::Split::Samples)
                    part_samples(part, h.spp, &h.sample_begin, &h.sample_end);
                else
                    h.sample_end = h.spp;
                h.sensor = scene->camera.sensor();
                h.tone = tone;
                write_part(args.output, state.film, h);
            }
        } else if (aov_kinds.empty())
            write_developed_image(film, args.output, tone, args.tone.encoding);
        else if (is_display_path(args.output))
            write_image_with_aovs(tone_map(film, tone), args.output, 0, aovs, aov_kinds);
        else
            write_image_with_aovs(film, args.output, tone.exposure, aovs, aov_kinds);
        if (complete) {
            std::error_code ec;
            std::filesystem::remove(checkpoint, ec);  // a resumed render needs it no more
        } else {
            write_checkpoint(checkpoint, state, key);
        }
        t.wall = seconds_since(t_start);
        if (!args.stats_path.empty())
            write_file_atomically(args.stats_path,
                                  stats_json(args, *scene, t, rays, options.threads, film.hash()));
    } catch (const Error& e) {
        std::fprintf(stderr, "lucent: error: %s\n", e.what());
        return kExitUsage;
    }
    if (!complete) {
        const SamplingPlan plan = make_sampling_plan(scene->settings);
        uint64_t all = uint64_t(plan.spp) * uint64_t(width) * uint64_t(height);
        std::fprintf(stderr,
                     "lucent: %s after %d passes, %.1f%% of the samples: %s holds the image so "
                     "far; %s resumes it (the same command with --resume)\n",
                     interrupted ? "interrupted" : "time limit reached", state.passes,
                     100.0 * double(state.samples()) / double(std::max<uint64_t>(1, all)),
                     args.output.c_str(), checkpoint.c_str());
    }
    if (!args.quiet) {
        RenderTimes times;
        times.build = build_seconds;
        times.load = t.load - build_seconds;
        times.render = t.render;
        times.write = seconds_since(t_write);
        times.wall = seconds_since(t_start);
        std::fputs(render_report(args, *scene, times, rays, options.threads, film.hash()).c_str(),
                   stderr);
        std::fputs(rank_lines.c_str(), stderr);
    }
    return interrupted ? kExitInterrupted : 0;
}

int run_render(const RenderArgs& args_in) {
    RenderArgs args = args_in;
    if (launched_by_mpirun() && mpirun_rank() != 0) args.quiet = true;  // rank 0 speaks
    // The frames: --frames, else an animated YAML scene's own range, else a still. Reading the
    // YAML here is cheap (meshes load later); a scene that fails to read is reported by
    // render_one.
    FrameRange range;
    bool animated = !args.frames.empty();
    if (animated && !parse_frames(args.frames, &range)) {
        std::fprintf(stderr, "lucent: error: --frames expects A:B or A, got %s\n",
                     args.frames.c_str());
        return kExitUsage;
    }
    std::string ext = lower_extension(args.scene);
    int tracks = 0;  // keyed things in the scene; -1: unreadable
    if (ext == ".yaml" || ext == ".yml") {
        tracks = -1;
        try {
            AnimationDesc a = read_yaml_scene(args.scene).animation;
            tracks = a.tracks;
            if (!animated && a.present) {
                range = FrameRange{a.first, a.last};
                animated = true;
            }
        } catch (const Error&) {
        }
    }
    if (!animated) return render_one(args);
    for (const std::string* path : {&args.output, &args.stats_path}) {
        if (range.count() > 1 && !path->empty() && !has_frame_pattern(*path)) {
            std::fprintf(stderr, "lucent: error: %d frames (%d to %d) need a run of '#' in %s, "
                                 "where each frame's number goes (for example frame.####.png)\n",
                         range.count(), range.first, range.last, path->c_str());
            return kExitUsage;
        }
    }
    if (!args.frames.empty() && tracks == 0 && !args.quiet)
        std::fprintf(stderr, "lucent: warning: nothing in %s is keyed (no camera keys or "
                             "transform_keys of a YAML scene): every frame is the same image\n",
                     args.scene.c_str());
    auto t0 = std::chrono::steady_clock::now();
    int rendered = 0;
    for (int f = range.first; f <= range.last; ++f) {
        RenderArgs a = args;
        a.frame = f;
        a.output = frame_path(args.output, f);
        a.stats_path = frame_path(args.stats_path, f);
        const std::string checkpoint = checkpoint_path(a.output);
        std::error_code ec;
        if (args.resume) {
            // A job run again goes on where it stopped: finished frames stay, a checkpoint
            // resumes, the rest start.
            a.resume = fs::exists(checkpoint, ec);
            if (!a.resume && fs::exists(a.output, ec)) {
                if (!args.quiet)
                    std::fprintf(stderr, "lucent: frame %d: %s is there, skipped\n", f,
                                 a.output.c_str());
                continue;
            }
        }
        if (args.time_limit) {
            a.time_limit = *args.time_limit - seconds_since(t0);
            if (*a.time_limit <= 0) {
                std::fprintf(stderr, "lucent: time limit reached before frame %d; the same "
                                     "command with --resume renders the rest\n", f);
                return 0;
            }
        }
        if (!args.quiet)
            std::fprintf(stderr, "lucent: frame %d (%d to %d) -> %s\n", f, range.first,
                         range.last, a.output.c_str());
        int rc = render_one(a);
        if (rc != 0) return rc;
        // A frame cut short by the time limit leaves its checkpoint: stop there.
        if (args.time_limit && fs::exists(checkpoint, ec)) return 0;
        ++rendered;
    }
    if (!args.quiet)
        std::fprintf(stderr, "lucent: %d frames rendered in %.2f s\n", rendered,
                     seconds_since(t0));
    return 0;
}

}  // namespace lucent
