// SPDX-License-Identifier: MIT
// lucent-sampling-bench: the time per sample of a scene under each sampler, and the share of it
// spent drawing the sampler's numbers (replayed alone, the same count in the same order).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "lucent/app/commands.h"
#include "lucent/app/json.h"
#include "lucent/core/error.h"
#include "lucent/io/file_io.h"
#include "lucent/render/distribution.h"
#include "lucent/scene/build_scene.h"
#include "bench_timing.h"

namespace {

using namespace lucent;
using bench::Clock;
using bench::median;
using bench::seconds;

// Draws `dimensions` numbers per sample for every sample of the image, as the render did on
// average, and returns a checksum so that the loop is not optimised away.
float replay(const SamplingPlan& plan, int width, int height, uint64_t samples,
             uint64_t dimensions) {
    Sampler sampler(plan.sampler, plan.spp, plan.seed);
    uint64_t per_pixel = samples / (uint64_t(width) * height);
    int pairs = static_cast<int>(std::lround(double(dimensions) / double(samples) / 2));
    float sum = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (uint64_t i = 0; i < per_pixel; ++i) {
                sampler.start_pixel_sample(x, y, static_cast<int>(i));
                Point2f p = sampler.get_pixel_2d();
                sum += p.x + p.y;
                for (int k = 1; k < pairs; ++k) {
                    Point2f q = sampler.get_2d();
                    sum += q.x + q.y;
                }
            }
    return sum;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"lucent-sampling-bench: time per sample and the sampler's share of it"};
    std::string scene_path, json_path, integrator;
    int spp = 16, runs = 5, width = 0;
    float light_radius = 0;
    app.add_option("scene", scene_path, "Scene (.nff, .yaml)")->required();
    app.add_option("--spp", spp, "Samples per pixel")->check(CLI::Range(1, 1 << 16));
    app.add_option("--light-radius", light_radius, "Turn point lights into spheres of this radius");
    app.add_option("--width", width, "Image width (keeps the aspect ratio)")->check(CLI::Range(8, 8192));
    app.add_option("--runs", runs, "Runs per figure; the median is reported")->check(CLI::Range(1, 100));
    app.add_option("--json", json_path, "Write the figures as JSON");
    app.add_option("--integrator", integrator,
                   "Estimator (whitted, path; default: the scene's). The path tracer skips the "
                   "dimensions a vertex does not use, which the replay counts as drawn: its "
                   "sampler share is an upper bound");
    CLI11_PARSE(app, argc, argv);

    SceneDesc desc;
    try {
        std::vector<std::string> warnings;
        desc = load_scene(scene_path, &warnings);
    } catch (const Error& e) {
        std::fprintf(stderr, "%s: error: %s\n", e.loc().to_string().c_str(), e.message().c_str());
        return 1;
    }
    if (width > 0) apply_resolution(desc.camera, width, std::nullopt);
    desc.settings.spp = spp;
    if (light_radius > 0) desc.settings.light_radius = light_radius;
    if (!integrator.empty()) desc.settings.integrator = integrator;
    int w = desc.camera.width, h = desc.camera.height;
    std::printf("lucent-sampling-bench %s: %dx%d, %d spp, light radius %g, %s, 1 thread, median "
                "of %d runs\n",
                scene_path.c_str(), w, h, spp, light_radius,
                desc.settings.integrator.empty() ? "whitted" : desc.settings.integrator.c_str(),
                runs);
    std::printf("%-12s %10s %12s %12s %10s %8s %12s %9s\n", "sampler", "render_s", "ns/sample",
                "s/spp", "Mrays/s", "dims", "sampler_s", "sampler%");
    Json json = {{"scene", scene_path}, {"width", w}, {"height", h}, {"spp", spp},
                 {"light_radius", json_float(light_radius)}, {"samplers", Json::object()}};
    const char* kinds[] = {"sobol", "stratified", "independent"};
    for (const char* kind : kinds) {
        desc.settings.sampler = kind;
        std::unique_ptr<Scene> scene;
        try {
            scene = build_scene(desc);
        } catch (const Error& e) {
            std::fprintf(stderr, "%s: error: %s\n", e.loc().to_string().c_str(), e.message().c_str());
            return 1;
        }
        SamplingPlan plan;
        try {
            plan = make_sampling_plan(scene->settings);
        } catch (const std::invalid_argument& e) {
            std::fprintf(stderr, "lucent-sampling-bench: error: %s\n", e.what());
            return 2;
        }
        std::vector<double> render_t, replay_t;
        RayStats rays;
        float checksum = 0;
        for (int r = 0; r < runs; ++r) {
            // Alternate the render and the replay so that both see the same machine state.
            Film film(w, h);
            RenderOptions options;
            options.threads = 1;
            rays = RayStats();
            auto t0 = Clock::now();
            film = DistributionIntegrator().render_image(*scene, options, &rays);
            render_t.push_back(seconds(t0));
            t0 = Clock::now();
            checksum += replay(plan, w, h, rays.camera, rays.sample_dimensions);
            replay_t.push_back(seconds(t0));
        }
        double rs = median(render_t), ss = median(replay_t);
        double ns_per_sample = rs / double(rays.camera) * 1e9;
        double mrays = rays.total() / rs * 1e-6;
        std::printf("%-12s %10.3f %12.1f %12.4f %10.2f %8.2f %12.4f %8.1f%%\n", kind, rs,
                    ns_per_sample, rs / spp, mrays,
                    double(rays.sample_dimensions) / double(rays.camera), ss, 100 * ss / rs);
        json["samplers"][kind] = {
            {"render_s", json_rounded(rs, 6)},
            {"ns_per_sample", json_rounded(ns_per_sample, 2)},
            {"s_per_spp", json_rounded(rs / spp, 6)},
            {"mrays_per_s", json_rounded(mrays, 4)},
            {"dimensions_per_sample",
             json_rounded(double(rays.sample_dimensions) / double(rays.camera), 2)},
            {"sampler_s", json_rounded(ss, 6)},
            {"sampler_share", json_rounded(ss / rs, 5)}};
        if (checksum == -1) std::printf(" ");  // keeps the replay's result alive
    }
    if (!json_path.empty()) write_file_atomically(json_path, json_text(json));
    return 0;
}
