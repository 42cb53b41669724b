// SPDX-License-Identifier: MIT
// The account a render gives of itself on stderr: where the time went, the rays, the memory,
// the image's hash and the samples that could not be right, with the command that explains one.
#pragma once

#include <cstdint>
#include <string>

#include "lucent/app/commands.h"
#include "lucent/render/integrator.h"

namespace lucent {

struct Scene;

/// Seconds spent in each phase of a render.
struct RenderTimes {
    double load = 0, build = 0, render = 0, write = 0, wall = 0;
};

/// The process's peak resident memory in bytes (0 if the system does not say).
uint64_t peak_memory_bytes();

/// A `lucent explain` command line that reproduces pixel (x, y) of the render `args` describes:
/// the scene and every option that changes the image.
std::string explain_command(const RenderArgs& args, int x, int y);

/// Why an image is black or flat, when it can be told from the render's counts and the scene:
/// no camera ray hit anything (everything behind the camera, or outside the view), every shadow
/// ray was blocked, there are no lights, the camera is inside a shape. Lines of the report
/// ("  why      ..."); empty when none of these holds.
std::string why_dark(const Scene& scene, const RayStats& rays);

/// The summary printed at the end of a render (a few lines, each starting with two spaces after
/// the first).
std::string render_report(const RenderArgs& args, const Scene& scene, const RenderTimes& times,
                          const RayStats& rays, int threads, uint64_t image_hash);

}  // namespace lucent
