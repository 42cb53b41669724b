// SPDX-License-Identifier: MIT
// The subcommands of the `lucent` program, apart from argument parsing.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lucent/app/tonemap.h"
#include "lucent/io/nff_reader.h"
#include "lucent/scene/build_scene.h"
#include "lucent/scene/scene_desc.h"

namespace lucent {

/// Exit statuses: 1 for bad input (scene, mesh, texture), 2 for bad usage or unwritable output.
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitUsage = 2;
/// A render stopped by SIGINT or SIGTERM (128 + SIGINT, as shells report it).
inline constexpr int kExitInterrupted = 130;

struct RenderArgs {
    std::string scene;
    std::string output;
    std::optional<int> width, height, max_depth;
    int threads = 0;  ///< 0: all hardware threads.
    std::string stats_path;
    std::string accel = "bvh";  ///< bvh, bvh-sah, bvh-spatial, embree or linear (brute force).
    std::string nff_colors = "srgb";  ///< --nff-colors: srgb or linear.
    ToneMapArgs tone;  ///< --tonemap, --exposure and the operators' parameters.
    bool quiet = false;
    // Sampling; unset options keep the scene's own `render:` settings.
    std::optional<int> spp, seed, max_spp;
    std::optional<std::string> sampler, filter;
    std::optional<float> filter_radius, adaptive, light_radius, clamp;
    std::optional<std::string> integrator;
    std::optional<std::string> polygon_test;  ///< --polygon-test: crossings or angle_sum.
    std::optional<int> photons;                      ///< --photons (SPPM).
    std::optional<float> sppm_radius, sppm_alpha;    ///< --sppm-radius, --sppm-alpha.
    std::vector<std::string> aov;  ///< Debug images to write beside the output (render/aov.h).
    bool resume = false;                ///< --resume: continue from OUTPUT.checkpoint.
    std::string part;                   ///< --part K/N: render the K-th of N pieces (farm/parts.h).
    std::string split = "tiles";        ///< --split tiles|samples: how parts divide the render.
    std::optional<double> time_limit;   ///< --time-limit: seconds of rendering, then stop.
    std::string frames;                 ///< --frames A:B: these frames of an animation.
    std::optional<int> frame;           ///< The frame being rendered (run_render sets it).
};

/// Reads a scene by its extension (.nff, .yaml, .yml), or makes one around a bare mesh file
/// (camera framing its bounds, two lights, a neutral material); throws Error on bad input. An
/// animated scene is read at `frame` (by default its first).
SceneDesc load_scene(const std::string& path, std::vector<std::string>* warnings,
                     NffColors nff_colors = NffColors::Srgb,
                     std::optional<int> frame = std::nullopt);

/// How much of the limiting image side a bare mesh's quick look fills.
inline constexpr float kQuickLookFill = 0.85f;

/// Places camera (its fov, resolution and up already set) looking along -view at the points so
/// that their silhouette is centred and fills `fill` of the image along its limiting side, as a
/// viewer's "frame all" does.
void frame_all(const std::vector<Point3f>& points, const Vector3f& view, CameraDesc& camera,
               float fill);

/// Applies --width/--height: one alone keeps the aspect ratio; the field of view is kept.
void apply_resolution(CameraDesc& camera, std::optional<int> width, std::optional<int> height);

/// The scene `render` would draw for these arguments: read (load_scene), with the command line's
/// resolution, depth, sampling and tone options applied; throws Error on bad input.
SceneDesc load_scene_as_rendered(const RenderArgs& args, std::vector<std::string>* warnings);

/// The part of load_scene_as_rendered after reading: applies the arguments' resolution, depth,
/// sampling and tone options to a scene however it was read (a file, a Python dict).
void apply_render_args(const RenderArgs& args, SceneDesc& desc, std::vector<std::string>* warnings);

/// The accelerator named on the command line (bvh, embree, linear).
AccelKind accel_kind(const std::string& name);

/// Applies the sampling options given on the command line over the scene's settings.
void apply_sampling_args(const RenderArgs& args, RenderSettings& settings);

/// The message for a bad SPPM flag (--photons, --sppm-radius, --sppm-alpha); empty if none.
std::string check_sppm_args(const RenderArgs& args);

/// `lucent info`: prints what the scene holds and its warnings; returns the exit status.
int run_info(const std::string& path);

/// Renders and writes the image, or each frame's image of an animation (--frames, or the
/// scene's `animation:` range); returns the process exit status and prints errors to stderr.
int run_render(const RenderArgs& args);

}  // namespace lucent
