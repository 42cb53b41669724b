// SPDX-License-Identifier: MIT
// Reader for Eric Haines' Neutral File Format (NFF), as written by the SPD generators.
#pragma once

#include <string>

#include "lucent/scene/scene_desc.h"

namespace lucent {

/// How NFF's colours are read. SPD's files hold display values of their era: its published
/// pictures show `b 0.078 0.361 0.753` as the pixel (20, 92, 192). Decoding them from sRGB
/// (the default) makes a flat colour come out as the file wrote it; Linear takes them as
/// radiance, as Lucent did before (and POV-Ray with assumed_gamma 1 does).
enum class NffColors { Srgb, Linear };

/// Parses NFF text; `filename` is used in error locations. Throws Error on malformed input.
SceneDesc parse_nff(const std::string& text, const std::string& filename,
                    NffColors colors = NffColors::Srgb);

/// Reads and parses an NFF file.
SceneDesc read_nff(const std::string& path, NffColors colors = NffColors::Srgb);

}  // namespace lucent
