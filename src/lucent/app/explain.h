// SPDX-License-Identifier: MIT
// `lucent explain`: the ray tree of one pixel, as text, JSON or an SVG side view.
#pragma once

#include <string>

#include "lucent/app/commands.h"
#include "lucent/app/json.h"
#include "lucent/render/ray_tree.h"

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

/// One pixel sample's ray tree and the values that check it, as `lucent explain` prints them.
struct PixelExplanation {
    std::vector<RayNode> nodes;
    Point2f film;  ///< Where the sample crosses the image, in pixels.
    Color sample;  ///< The sample's radiance.
    Color pixel;   ///< The rendered pixel (every sample within the filter's reach).
    std::string how;  ///< The sampling, in words.
};

/// Traces sample `sample` of pixel (x, y) and records its tree; throws std::invalid_argument
/// for a pixel outside the image or a sample the pixel does not take.
PixelExplanation explain_pixel(const Scene& scene, int x, int y, int sample);

/// The document `lucent explain --json` prints (also served by `lucent serve`, parsed by the
/// Python module), as JSON and as its text.
Json explanation_document(const Scene& scene, const std::string& scene_name, int x, int y,
                          int sample, const PixelExplanation& e);
std::string explanation_json(const Scene& scene, const std::string& scene_name, int x, int y,
                             int sample, const PixelExplanation& e);

/// Runs `lucent explain`; returns the exit status.
int run_explain(const ExplainArgs& args);

}  // namespace lucent
