// SPDX-License-Identifier: MIT
// `lucent explain`: the ray tree of one pixel, as text, JSON or an SVG side view.
#pragma once

#include <string>

#include "lucent/app/commands.h"

namespace lucent {

struct Scene;
struct RayNode;

struct ExplainArgs {
    RenderArgs render;  ///< The scene and every option that changes the image, as for render.
    int x = 0, y = 0;   ///< The pixel.
    int sample = 0;     ///< Which of the pixel's samples to show the tree of.
    bool json = false;  ///< JSON instead of text on stdout.
    std::string svg;    ///< Also draw the tree into this SVG file.
};

/// The tree as indented text, for people.
std::string ray_tree_text(const Scene& scene, const std::vector<RayNode>& nodes);
/// The tree as JSON: one object per ray, children nested.
std::string ray_tree_json(const Scene& scene, const std::vector<RayNode>& nodes);
/// The tree drawn over the scene seen from the side (the plane of the eye ray and the camera's
/// up direction), as an SVG document.
std::string ray_tree_svg(const Scene& scene, const std::vector<RayNode>& nodes);

/// Runs `lucent explain`; returns the exit status.
int run_explain(const ExplainArgs& args);

}  // namespace lucent
