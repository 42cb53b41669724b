// SPDX-License-Identifier: MIT
// Renders for the interactive front ends (the Python module, `lucent serve`): a scene built from
// a description that was read once, with the command line's options, and rendered pass by pass.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lucent/app/commands.h"
#include "lucent/render/distribution.h"
#include "lucent/scene/scene.h"

namespace lucent {

/// A scene ready to render, with what building it said.
struct BuiltScene {
    std::unique_ptr<Scene> scene;
    ToneMapSettings tone;               ///< The scene's `tonemap:` with the arguments applied.
    std::vector<std::string> warnings;  ///< The reader's and the builder's, in that order.
};

/// What `render` would draw for `args` from an already read description (a file, a Python
/// dict): apply_render_args, the film memory check, build_scene. Throws Error.
BuiltScene build_as_rendered(SceneDesc desc, const RenderArgs& args);

/// Passes a complete render of the scene takes (an adaptive render may finish sooner).
int render_pass_count(const Scene& scene);

/// Renders `state` pass by pass on `threads` threads. `between_passes` is called before every
/// pass and once at the end with the state so far; it ends the render by returning true.
/// Returns true when the render is complete.
bool render_progressively(const Scene& scene, RenderState& state, int threads,
                          const std::function<bool(const RenderState&)>& between_passes);

/// The image as `lucent render -o X.pfm` writes it: the developed sums (with the camera's
/// sensor response) times 2^exposure, channel by channel in float, row 0 at the top.
Film linear_image(const Scene& scene, const RenderState& state, float exposure);

}  // namespace lucent
