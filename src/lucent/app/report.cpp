// SPDX-License-Identifier: MIT
// Formatting of the end-of-render summary.
#include "lucent/app/report.h"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "lucent/render/distribution.h"
#include "lucent/scene/build_scene.h"
#include "lucent/scene/scene.h"

namespace lucent {
namespace {

std::string quoted(const std::string& s) {
    bool plain = !s.empty() && s.find_first_of(" \t'\"\\$`!*?&;|<>()") == std::string::npos;
    if (plain) return s;
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string count(uint64_t n) {
    if (n >= 1'000'000) return fmt::format("{:.2f}M", n * 1e-6);
    if (n >= 10'000) return fmt::format("{:.1f}k", n * 1e-3);
    return std::to_string(n);
}

std::string point(const Point3f& p) { return fmt::format("({:.3g}, {:.3g}, {:.3g})", p.x, p.y, p.z); }

// The shape around the eye: rays from it in 32 directions spread over the sphere (a golden
// spiral, which keeps clear of a box's edges and corners) all leave through the inside (the
// back) of one and the same shape. Empty if there is none.
std::string enclosing_shape(const Scene& scene, const Point3f& eye) {
    constexpr int kDirections = 32;
    std::string name;
    for (int i = 0; i < kDirections; ++i) {
        float z = 1 - (2 * i + 1) / float(kDirections);
        float r = std::sqrt(std::max(0.0f, 1 - z * z)), phi = 2.39996323f * float(i);
        Ray ray{eye, normalize(Vector3f(r * std::cos(phi), r * std::sin(phi), z))};
        SurfaceHit hit;
        if (!scene.intersect(ray, &hit) || dot(hit.ng, ray.d) <= 0) return "";
        int shape = scene.shape_of(hit);
        if (shape < 0 || shape >= int(scene.shape_info.size())) return "";
        std::string this_one = scene.shape_name(shape);
        if (!name.empty() && this_one != name) return "";
        name = this_one;
    }
    return name;
}

}  // namespace

std::string why_dark(const Scene& scene, const RayStats& rays) {
    std::vector<std::string> why;
    const Camera& camera = scene.camera;
    const Point3f eye = camera.eye();
    if (rays.camera > 0 && rays.camera_hits == 0) {
        Bounds3f b = shape_set_bounds(scene.shapes);
        std::string line = fmt::format("no camera ray hit anything (0 of {}): the image is the "
                                       "background",
                                       rays.camera);
        bool bounded = !b.empty() && scene.shapes.planes.empty();
        bool behind = bounded;
        for (int c = 0; c < 8 && behind; ++c) {
            Point3f corner((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y,
                           (c & 4) ? b.max.z : b.min.z);
            behind = dot(corner - eye, camera.forward()) <= 0;
        }
        if (behind)
            line += fmt::format("; everything is behind the camera: the shapes lie within {} to "
                                "{}, behind the eye at {}, which looks along {}; point `at` to "
                                "{}, their centre",
                                point(b.min), point(b.max), point(eye),
                                point(Point3f(0, 0, 0) + camera.forward()), point(b.center()));
        else if (bounded)
            line += fmt::format("; the shapes, within {} to {}, are outside the field of view; "
                                "point `at` to {}, their centre, or widen `fov`",
                                point(b.min), point(b.max), point(b.center()));
        else if (scene.shapes.size() == 0)
            line += "; the scene has no shapes";
        why.push_back(line);
    }
    // Whitted's recursion lights by the lights alone; the path tracer by the background too.
    bool path = scene.settings.integrator == "path";
    if (scene.lights.empty() && (!path || scene.environment.is_black()))
        why.push_back(std::string("the scene has no lights") +
                      (path ? " and a black background" : "") +
                      ": surfaces show only their ambient term; add a light (`lights:` in YAML, "
                      "`l` in NFF)");
    if (rays.shadow > 0 && rays.shadow_blocked == rays.shadow)
        why.push_back(fmt::format("every shadow ray was blocked ({} of {}): no lit point sees a "
                                  "light, so surfaces show only their ambient term",
                                  rays.shadow_blocked, rays.shadow));
    if (!why.empty() || rays.camera_hits == rays.camera) {
        std::string around = scene.shapes.size() > 0 ? enclosing_shape(scene, eye) : "";
        if (!around.empty())
            why.push_back(fmt::format("the camera at {} is inside {}: every ray from the eye "
                                      "meets its inside; move `from` out of it (or make its "
                                      "normals face inward)",
                                      point(eye), around));
    }
    std::string out;
    for (const std::string& line : why) out += "  why      " + line + "\n";
    return out;
}

uint64_t peak_memory_bytes() {
    struct rusage usage {};
    if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
    return uint64_t(usage.ru_maxrss) * 1024;  // Linux reports kilobytes
}

std::string explain_command(const RenderArgs& a, int x, int y) {
    std::string cmd = fmt::format("lucent explain {} --pixel {} {}", quoted(a.scene), x, y);
    if (a.width) cmd += fmt::format(" --width {}", *a.width);
    if (a.height) cmd += fmt::format(" --height {}", *a.height);
    if (a.max_depth) cmd += fmt::format(" --max-depth {}", *a.max_depth);
    if (a.spp) cmd += fmt::format(" --spp {}", *a.spp);
    if (a.sampler) cmd += " --sampler " + *a.sampler;
    if (a.seed) cmd += fmt::format(" --seed {}", *a.seed);
    if (a.filter) cmd += " --filter " + *a.filter;
    if (a.filter_radius) cmd += fmt::format(" --filter-radius {}", *a.filter_radius);
    if (a.adaptive) cmd += fmt::format(" --adaptive {}", *a.adaptive);
    if (a.max_spp) cmd += fmt::format(" --max-spp {}", *a.max_spp);
    if (a.light_radius) cmd += fmt::format(" --light-radius {}", *a.light_radius);
    if (a.integrator) cmd += " --integrator " + *a.integrator;
    if (a.clamp) cmd += fmt::format(" --clamp {}", *a.clamp);
    if (a.polygon_test) cmd += " --polygon-test " + *a.polygon_test;
    if (a.accel != "bvh") cmd += " --accel " + a.accel;
    return cmd;
}

std::string render_report(const RenderArgs& args, const Scene& scene, const RenderTimes& t,
                          const RayStats& rays, int threads, uint64_t image_hash) {
    const RenderSettings& s = scene.settings;
    std::string out = fmt::format(
        "lucent: {} -> {} ({} x {}, {}, {} spp, {} sampler, {} filter, {} threads)\n", args.scene,
        args.output, scene.camera.width(), scene.camera.height(),
        s.integrator.empty() ? "whitted" : s.integrator, s.spp, s.sampler, s.filter, threads);
    out += fmt::format("  time     load {:.3f} s, build {:.3f} s, render {:.3f} s, write {:.3f} s: "
                       "{:.3f} s\n",
                       t.load, t.build, t.render, t.write, t.wall);
    out += fmt::format(
        "  rays     {} at {:.2f} Mrays/s: camera {} (hits {}), shadow {} (blocked {}), reflected "
        "{}, refracted {}\n",
        count(rays.total()), t.render > 0 ? rays.total() / t.render * 1e-6 : 0.0,
        count(rays.camera), count(rays.camera_hits), count(rays.shadow),
        count(rays.shadow_blocked), count(rays.reflected), count(rays.refracted));
    if (rays.photons > 0)
        out += fmt::format("  photons  {} from the lights, along {} rays\n", count(rays.photons),
                           count(rays.photon_rays));
    uint64_t paths = 0;
    for (uint64_t n : rays.path_length) paths += n;
    if (paths > 0) {
        // Paths by their number of segments: how deep the light bounced, and what roulette cut.
        std::string line =
            fmt::format("  paths    {}, ended by roulette {:.1f}%; by segments:", count(paths),
                        100.0 * rays.roulette_ends / paths);
        for (int i = 1; i < kPathLengthBins; ++i)
            if (rays.path_length[i] > 0)
                line += fmt::format(" {}{} {:.1f}%", i, i == kPathLengthBins - 1 ? "+" : "",
                                    100.0 * rays.path_length[i] / paths);
        out += line + "\n";
    }
    out += fmt::format("  memory   peak {:.1f} MiB\n", peak_memory_bytes() / (1024.0 * 1024.0));
    out += fmt::format("  image    hash {:016x}\n", image_hash);
    out += why_dark(scene, rays);
    static const char* const kNames[] = {"NaN", "infinite", "negative"};
    uint64_t problems = rays.problems[0] + rays.problems[1] + rays.problems[2];
    if (problems == 0) {
        out += "  samples  all finite and non-negative\n";
        return out;
    }
    std::string line = "  samples ";
    int first = -1;
    for (int i = 0; i < 3; ++i) {
        line += fmt::format(" {} {}", rays.problems[i], kNames[i]);
        if (rays.problems[i] > 0) {
            uint64_t key = rays.first_problem_pixel[i];
            line += fmt::format(" (first at pixel ({}, {}))", uint32_t(key), uint32_t(key >> 32));
            if (first < 0) first = i;
        }
        line += i < 2 ? "," : "";
    }
    out += line + "; NaN and infinite samples were dropped\n";
    uint64_t key = rays.first_problem_pixel[first];
    out += "  explain  " + explain_command(args, int(uint32_t(key)), int(uint32_t(key >> 32))) +
           "\n";
    return out;
}

}  // namespace lucent
