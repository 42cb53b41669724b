// SPDX-License-Identifier: MIT
// Reader for Lucent's native YAML scene format (docs/scene-format.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lucent/scene/scene_desc.h"

namespace lucent {

/// Parses YAML scene text; warnings (unknown keys) are appended to *warnings if given. Keyed
/// values are evaluated at `frame`, by default the animation's first (docs/animation.md).
SceneDesc parse_yaml_scene(const std::string& text, const std::string& filename,
                           std::vector<std::string>* warnings = nullptr,
                           std::optional<double> frame = std::nullopt);

/// Reads and parses a YAML scene file.
SceneDesc read_yaml_scene(const std::string& path, std::vector<std::string>* warnings = nullptr,
                          std::optional<double> frame = std::nullopt);

}  // namespace lucent
