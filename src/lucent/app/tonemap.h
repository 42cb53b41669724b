// SPDX-License-Identifier: MIT
// Tone reproduction on the command line: the options shared by `render` and `tonemap`, and
// `lucent tonemap`, which develops a linear EXR or PFM again without tracing it.
#pragma once

#include <optional>
#include <string>

#include "lucent/io/image_io.h"
#include "lucent/render/film.h"
#include "lucent/scene/scene_desc.h"

namespace lucent {

/// The tone options as given on the command line; unset ones keep the scene's `tonemap:` keys.
struct ToneMapArgs {
    std::optional<std::string> op;  ///< --tonemap
    std::optional<float> exposure, key, white, display_max, phi, epsilon;
    bool auto_exposure = false;
    ImageEncoding encoding;  ///< --jpeg-quality and --bit-depth
};

/// Applies the options given on the command line over `settings`; --exposure turns off a
/// scene's auto exposure and --auto-exposure replaces its exposure.
void apply_tonemap_args(const ToneMapArgs& args, ToneMapSettings& settings);

/// True for the formats that are developed for display (PNG, JPEG, PPM); EXR and PFM stay
/// linear.
bool is_display_path(const std::string& path);

/// Writes `film` to `path`: display formats developed by the settings' operator, linear formats
/// scaled by 2^exposure only (never auto exposure) as `render` always did. Throws Error.
void write_developed_image(const Film& film, const std::string& path,
                           const ToneMapSettings& settings, const ImageEncoding& encoding = {});

struct TonemapCommandArgs {
    std::string input;  ///< A linear image: .exr or .pfm.
    std::string
        output;  ///< .png, .ppm (sRGB) or .exr, .pfm (the operator's display-linear values).
    ToneMapArgs tone;
};

/// `lucent tonemap IN -o OUT`: reads the linear image, develops it and writes it atomically;
/// returns 0, 1 for a missing or unreadable input, 2 for bad usage or an unwritable output.
int run_tonemap(const TonemapCommandArgs& args);

}  // namespace lucent
