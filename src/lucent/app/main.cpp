// SPDX-License-Identifier: MIT
// The `lucent` command line: parses arguments with CLI11 and runs a subcommand.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "lucent/app/commands.h"
#include "lucent/app/frames.h"
#include "lucent/farm/parts.h"
#include "lucent/app/compare.h"
#include "lucent/app/explain.h"
#include "lucent/app/serve/serve.h"
#include "lucent/app/tonemap.h"
#include "lucent/core/memory_budget.h"
#include "lucent/render/aov.h"
#include "lucent/render/tonemap.h"

namespace {

// The options that change the image, shared by `render` and `explain` (so that an explained
// pixel can be the rendered one).
void add_image_options(CLI::App* cmd, lucent::RenderArgs& args) {
    using namespace lucent;
    cmd->add_option("--width", args.width, "Image width in pixels (keeps the field of view)")
        ->check(CLI::Range(1, 65536));
    cmd->add_option("--height", args.height, "Image height in pixels (keeps the field of view)")
        ->check(CLI::Range(1, 65536));
    cmd->add_option("--max-depth", args.max_depth,
                    "Longest ray path, counting the eye ray (default: 8; NFF: 5)")
        ->check(CLI::Range(1, 1000));
    cmd->add_option("--accel", args.accel,
                    "Ray intersection: bvh (Lucent's, default: spatial splits for meshes whose "
                    "largest triangles cross many small ones), bvh-sah (object splits only), "
                    "bvh-spatial (spatial splits for every mesh), embree (Intel Embree 3, the "
                    "reference) or linear (test every shape)")
        ->check(CLI::IsMember({"bvh", "bvh-sah", "bvh-spatial", "embree", "linear"}));
    cmd->add_option("--spp", args.spp, "Samples per pixel (default: the scene's, else 1)")
        ->check(CLI::Range(1, 1 << 20));
    cmd->add_option("--sampler", args.sampler,
                    "Sample pattern: sobol (Owen-scrambled, default), stratified or independent")
        ->check(CLI::IsMember({"independent", "stratified", "sobol"}));
    cmd->add_option("--seed", args.seed, "Seed of every random number (default: 0)")
        ->check(CLI::Range(0, 1 << 30));
    cmd->add_option("--filter", args.filter,
                    "Pixel filter: box (default), tent, gaussian or mitchell")
        ->check(CLI::IsMember({"box", "tent", "gaussian", "mitchell"}));
    cmd->add_option("--filter-radius", args.filter_radius,
                    "Filter radius in pixels (default: box 0.5, tent 1, gaussian 1.5, "
                    "mitchell 2)")
        ->check(CLI::Range(0.01f, 16.0f));
    cmd->add_option("--adaptive", args.adaptive,
                    "Refine pixels whose samples disagree: more batches of --spp samples "
                    "while the relative standard error exceeds this")
        ->check(CLI::Range(0.0f, 100.0f));
    cmd->add_option("--max-spp", args.max_spp,
                    "Most samples an adaptively refined pixel takes (default: 16 x spp)")
        ->check(CLI::Range(1, 1 << 20));
    cmd->add_option("--integrator", args.integrator,
                    "How each sample is estimated: whitted (Whitted's recursion, default), "
                    "path (path tracing: global illumination) or sppm (progressive photon "
                    "mapping: caustics; --spp iterations)")
        ->check(CLI::IsMember({"whitted", "path", "sppm"}));
    cmd->add_option("--photons", args.photons,
                    "SPPM: photons per iteration (default: one per pixel)");
    cmd->add_option("--sppm-radius", args.sppm_radius,
                    "SPPM: the initial gathering radius (default: from the scene's size)");
    cmd->add_option("--sppm-alpha", args.sppm_alpha,
                    "SPPM: the share of new photons each iteration keeps, in (0, 1) (default 2/3)");
    cmd->add_option("--clamp", args.clamp,
                    "Path tracing: clamp each sample's largest channel to this (default: none; "
                    "biased, trades fireflies for energy)")
        ->check(CLI::Range(0.0f, 1e30f));
    cmd->add_option("--nff-colors", args.nff_colors,
                    "How NFF colours are read: srgb (display values, decoded; default) or "
                    "linear (taken as radiance, as Lucent read them before)")
        ->check(CLI::IsMember({"srgb", "linear"}));
    cmd->add_option("--polygon-test", args.polygon_test,
                    "Inside test of polygons: crossings (even-odd, default) or angle_sum (the "
                    "lecture's sum of angles to the vertices; slower, docs/tutorial.md)")
        ->check(CLI::IsMember({"crossings", "angle_sum"}));
    cmd->add_option("--light-radius", args.light_radius,
                    "Turn point lights into spheres of this radius, for soft shadows")
        ->check(CLI::Range(0.0f, 1e30f));
}

// The tone reproduction options, shared by `render` and `tonemap` (docs/photography.md).
void add_tone_options(CLI::App* cmd, lucent::ToneMapArgs& args) {
    using namespace lucent;
    std::vector<std::string> names(std::begin(kToneOperatorNames), std::end(kToneOperatorNames));
    cmd->add_option("--tonemap", args.op,
                    "Tone operator for .png, .jpg and .ppm: clamp (default), reinhard, "
                    "reinhard-local, "
                    "ward, aces or khronos-neutral")
        ->check(CLI::IsMember(names));
    CLI::Option* exposure = cmd->add_option(
        "--exposure", args.exposure, "Scale the image by 2^EXPOSURE before the tone operator");
    cmd->add_flag("--auto-exposure", args.auto_exposure,
                  "Choose the exposure that maps the log-average luminance to the key")
        ->excludes(exposure);
    cmd->add_option("--jpeg-quality", args.encoding.jpeg_quality,
                    "Quality of a .jpg output, 1 to 100 (default 90)")
        ->check(CLI::Range(1, 100));
    cmd->add_option("--bit-depth", args.encoding.bit_depth,
                    "Bits per channel of a .png or .ppm output: 8 (default) or 16")
        ->check(CLI::IsMember({8, 16}));
    cmd->add_option("--key", args.key,
                    "Reinhard: the key a that the log-average luminance maps to (default 0.18)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--white", args.white,
                    "Reinhard: the smallest scaled luminance shown as white (default: the largest)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--display-max", args.display_max,
                    "Ward: the display's maximum luminance in cd/m^2 (default 100)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--phi", args.phi,
                    "Reinhard's local operator: the sharpening parameter phi (default 8)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--epsilon", args.epsilon,
                    "Reinhard's local operator: the scale-selection threshold (default 0.05)")
        ->check(CLI::PositiveNumber);
}

// --max-memory, for the commands that allocate a scene: sizes such as 512M or 4G.
void add_memory_option(CLI::App* cmd, std::string& max_memory) {
    cmd->add_option("--max-memory", max_memory,
                    "Refuse scenes whose film, meshes or BVH would take more than this (512M, "
                    "4G; default: the memory available, MemAvailable)")
        ->check([](const std::string& text) {
            try {
                lucent::parse_byte_size(text);
            } catch (const std::invalid_argument& e) {
                return std::string(e.what());
            }
            return std::string();
        });
}

}  // namespace

int main(int argc, char** argv) {
    using namespace lucent;
    CLI::App app{"Lucent: a recursive (Whitted) and distribution ray tracer for NFF and YAML scenes"};
#if !defined(LUCENT_GIT_COMMIT)
#define LUCENT_GIT_COMMIT "unknown"
#endif
#if defined(LUCENT_WITH_MPI)
    app.set_version_flag("--version", std::string("lucent ") + LUCENT_VERSION +
                                          " (commit " LUCENT_GIT_COMMIT ", with MPI)");
#else
    app.set_version_flag("--version", std::string("lucent ") + LUCENT_VERSION +
                                          " (commit " LUCENT_GIT_COMMIT ", without MPI)");
#endif
    app.require_subcommand(1);

    RenderArgs args;
    CLI::App* render = app.add_subcommand("render", "Render a scene to an image");
    render->add_option("scene", args.scene,
                       "Scene (.nff, .yaml, .yml) or mesh (.obj, .ply, .stl, .gltf, .glb)")
        ->required();
    render->add_option("-o,--output", args.output, "Output image (.png, .jpg, .ppm; .pfm, .exr scene-linear)")
        ->required();
    add_image_options(render, args);
    render->add_option("--threads", args.threads, "Worker threads (default: all cores)")
        ->check(CLI::Range(1, 1024));
    add_tone_options(render, args.tone);
    render->add_option("--stats", args.stats_path, "Write timings and ray counts as JSON");
    std::vector<std::string> aov_names;
    for (AovKind kind : kAllAovKinds) aov_names.push_back(aov_name(kind));
    render->add_option("--aov", args.aov,
                       "Also write a debug image beside the output (OUT.NAME.EXT), from one "
                       "sample through each pixel centre; repeat or list with commas: depth, "
                       "normal, albedo, object, material, hits, ray_depth, bvh_nodes, acne")
        ->delimiter(',')
        ->check(CLI::IsMember(aov_names));
    render->add_option("--part", args.part,
                       "Render the K-th of N pieces, K/N, as an EXR of exact sums for "
                       "'lucent merge' (docs/farm.md)")
        ->check([](const std::string& text) {
            lucent::PartSpec spec;
            return lucent::parse_part(text, &spec) ? std::string()
                                                   : "expected K/N with 1 <= K <= N, got " + text;
        });
    render->add_option("--split", args.split,
                       "How --part divides the render: tiles (default) or samples (a range of "
                       "every pixel's samples)")
        ->check(CLI::IsMember({"tiles", "samples"}));
    render->add_flag("--resume", args.resume,
                     "Continue the render that OUT.checkpoint holds (written when a render is "
                     "interrupted or reaches --time-limit); the image is the uninterrupted one");
    render->add_option("--time-limit", args.time_limit,
                       "Stop after this many seconds of rendering, at the end of a pass, and "
                       "write the image so far and a checkpoint")
        ->check(CLI::PositiveNumber);
    render->add_option("--frames", args.frames,
                       "Render frames A to B (A:B, or one frame A) of an animated scene, each to "
                       "OUT with its '####' replaced by the frame's number (docs/animation.md)")
        ->check([](const std::string& text) {
            lucent::FrameRange r;
            return lucent::parse_frames(text, &r)
                       ? std::string()
                       : "expected A:B or A, whole numbers with A <= B, got " + text;
        });
    render->add_flag("-q,--quiet", args.quiet, "No progress bar, summary or warnings");
    std::string max_memory;
    add_memory_option(render, max_memory);

    std::string info_scene;
    CLI::App* info = app.add_subcommand("info", "Print what a scene holds, without rendering");
    info->add_option("scene", info_scene, "Scene or mesh file")->required();
    add_memory_option(info, max_memory);

    ExplainArgs explain_args;
    CLI::App* explain = app.add_subcommand(
        "explain", "Print the ray tree of one pixel: every ray, hit, shadow ray and term");
    explain->add_option("scene", explain_args.render.scene, "Scene or mesh file")->required();
    std::vector<int> pixel;
    explain->add_option("--pixel", pixel, "The pixel X Y (0 0 is the top-left)")
        ->expected(2)
        ->required();
    explain->add_option("--sample", explain_args.sample,
                        "Which of the pixel's samples to show (default 0)")
        ->check(CLI::NonNegativeNumber);
    explain->add_flag("--json", explain_args.json, "Print the tree as JSON");
    explain->add_option("--svg", explain_args.svg, "Draw the tree over a side view, to this file");
    add_image_options(explain, explain_args.render);

    CompareArgs compare_args;
    CLI::App* compare =
        app.add_subcommand("compare", "Measure how image A differs from reference image B");
    compare->add_option("A", compare_args.test, "Image to check (.png, .ppm, .pfm, .exr)")
        ->required();
    compare->add_option("B", compare_args.reference, "Reference image, of the same size")
        ->required();
    compare->add_option("-o,--output", compare_args.output,
                        "Error image: .png/.ppm in false colour (turbo over [0, max error]) with a "
                        "legend, .pfm/.exr the raw largest channel error per pixel");
    compare->add_option("--max-rmse", compare_args.max_rmse,
                        "Exit with status 1 when the RMSE exceeds this")
        ->check(CLI::NonNegativeNumber);
    compare->add_option("--json", compare_args.json_path, "Write the figures as JSON");
    compare->footer(
        "PNG and PPM are decoded from sRGB to linear; PFM and EXR are linear. Metrics over all\n"
        "pixels and channels: RMSE; relative MSE = mean of (a - b)^2 / (b^2 + 0.01), B being the\n"
        "reference; PSNR = 20 log10(1 / RMSE) dB (peak 1, inf when identical); the largest\n"
        "per-pixel error max(|a - b|) over channels and its pixel; pixels that differ at all.\n"
        "Exit status: 0; 1 for an unreadable image, different sizes or RMSE above --max-rmse;\n"
        "2 for bad usage or an output that cannot be written.");

    TonemapCommandArgs tonemap_args;
    CLI::App* tonemap = app.add_subcommand(
        "tonemap", "Develop a linear image (.exr, .pfm) again, without rendering it again");
    tonemap->add_option("input", tonemap_args.input, "Linear image (.exr, .pfm)")->required();
    tonemap->add_option("-o,--output", tonemap_args.output,
                        "Output image: .png/.jpg/.ppm in sRGB, .exr/.pfm the operator's "
                        "display-linear values")
        ->required();
    add_tone_options(tonemap, tonemap_args.tone);

    MergeArgs merge_args;
    CLI::App* merge = app.add_subcommand(
        "merge", "Merge the parts of a render (--part K/N) into its image, bit for bit");
    merge->add_option("parts", merge_args.parts, "Part files (.exr) written by render --part")
        ->required();
    merge->add_option("-o,--output", merge_args.output, "Output image")->required();
    merge->add_flag("--preview", merge_args.preview,
                    "Merge the parts there are, even if some are missing (a preview)");
    merge->add_flag("-q,--quiet", merge_args.quiet, "No summary");
    add_tone_options(merge, merge_args.tone);

    ServeArgs serve_args;
    CLI::App* serve = app.add_subcommand(
        "serve", "Show the render refining in a browser; click a pixel for its ray tree");
    serve->add_option("scene", serve_args.render.scene, "Scene or mesh file")->required();
    serve->add_option("--port", serve_args.port, "TCP port (default 8080; 0: any free one)")
        ->check(CLI::Range(0, 65535));
    serve->add_option("--host", serve_args.host,
                      "Address to listen on (default 127.0.0.1: this machine only)");
    serve->add_option("--threads", serve_args.render.threads, "Worker threads (default: all cores)")
        ->check(CLI::Range(1, 1024));
    add_image_options(serve, serve_args.render);
    add_tone_options(serve, serve_args.render.tone);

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
    if (!max_memory.empty()) set_memory_limit(parse_byte_size(max_memory));
    try {
        if (render->parsed()) return run_render(args);
        if (info->parsed()) return run_info(info_scene);
        if (merge->parsed()) return run_merge(merge_args);
        if (explain->parsed()) {
            explain_args.x = pixel[0];
            explain_args.y = pixel[1];
            return run_explain(explain_args);
        }
        if (compare->parsed()) return run_compare(compare_args);
        if (serve->parsed()) return run_serve_module(serve_args);
        if (tonemap->parsed()) return run_tonemap(tonemap_args);
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "lucent: error: out of memory\n");
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lucent: error: %s\n", e.what());
        return kExitBadInput;
    }
    return kExitUsage;
}
