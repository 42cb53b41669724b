// SPDX-License-Identifier: MIT
// The `lucent` command line: parses arguments with CLI11 and runs a subcommand.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "lucent/app/commands.h"

int main(int argc, char** argv) {
    using namespace lucent;
    CLI::App app{"Lucent: a recursive (Whitted) ray tracer for NFF and YAML scenes"};
    app.set_version_flag("--version", std::string("lucent ") + LUCENT_VERSION);
    app.require_subcommand(1);

    RenderArgs args;
    CLI::App* render = app.add_subcommand("render", "Render a scene to an image");
    render->add_option("scene", args.scene,
                       "Scene (.nff, .yaml, .yml) or mesh (.obj, .ply, .stl, .gltf, .glb)")
        ->required();
    render->add_option("-o,--output", args.output, "Output image (.png, .pfm, .ppm)")->required();
    render->add_option("--width", args.width, "Image width in pixels (keeps the field of view)")
        ->check(CLI::Range(1, 65536));
    render->add_option("--height", args.height, "Image height in pixels (keeps the field of view)")
        ->check(CLI::Range(1, 65536));
    render->add_option("--threads", args.threads, "Worker threads (default: all cores)")
        ->check(CLI::Range(1, 1024));
    render->add_option("--max-depth", args.max_depth,
                       "Longest ray path, counting the eye ray (default: 8; NFF: 5)")
        ->check(CLI::Range(1, 1000));
    render->add_option("--exposure", args.exposure, "Scale the image by 2^EXPOSURE before writing");
    render->add_option("--stats", args.stats_path, "Write timings and ray counts as JSON");
    render->add_option("--accel", args.accel,
                       "Ray intersection: bvh (Lucent's, default), embree (Intel Embree 3, the "
                       "reference) or linear (test every shape)")
        ->check(CLI::IsMember({"bvh", "embree", "linear"}));
    render->add_option("--spp", args.spp, "Samples per pixel (default: the scene's, else 1)")
        ->check(CLI::Range(1, 1 << 20));
    render->add_option("--sampler", args.sampler,
                       "Sample pattern: sobol (Owen-scrambled, default), stratified or independent")
        ->check(CLI::IsMember({"independent", "stratified", "sobol"}));
    render->add_option("--seed", args.seed, "Seed of every random number (default: 0)")
        ->check(CLI::Range(0, 1 << 30));
    render->add_option("--filter", args.filter,
                       "Pixel filter: box (default), tent, gaussian or mitchell")
        ->check(CLI::IsMember({"box", "tent", "gaussian", "mitchell"}));
    render->add_option("--filter-radius", args.filter_radius,
                       "Filter radius in pixels (default: box 0.5, tent 1, gaussian 1.5, "
                       "mitchell 2)")
        ->check(CLI::Range(0.01f, 16.0f));
    render->add_option("--adaptive", args.adaptive,
                       "Refine pixels whose samples disagree: more batches of --spp samples "
                       "while the relative standard error exceeds this")
        ->check(CLI::Range(0.0f, 100.0f));
    render->add_option("--max-spp", args.max_spp,
                       "Most samples an adaptively refined pixel takes (default: 16 x spp)")
        ->check(CLI::Range(1, 1 << 20));
    render->add_option("--light-radius", args.light_radius,
                       "Turn point lights into spheres of this radius, for soft shadows")
        ->check(CLI::Range(0.0f, 1e30f));
    render->add_flag("-q,--quiet", args.quiet, "No progress bar, summary or warnings");

    std::string info_scene;
    CLI::App* info = app.add_subcommand("info", "Print what a scene holds, without rendering");
    info->add_option("scene", info_scene, "Scene or mesh file")->required();

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "lucent: error: %s\nRun 'lucent --help' for usage.\n", e.what());
        return kExitUsage;
    }
    try {
        if (render->parsed()) return run_render(args);
        if (info->parsed()) return run_info(info_scene);
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "lucent: error: out of memory\n");
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lucent: error: %s\n", e.what());
        return kExitBadInput;
    }
    return kExitUsage;
}
