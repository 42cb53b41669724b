// SPDX-License-Identifier: MIT
// OpenEXR images: several named layers of 32-bit float channels written atomically, and the
// RGB (or grey) image read back.
#pragma once

#include <string>
#include <vector>

#include "lucent/render/film.h"

namespace lucent {

/// One image plane of an EXR file. Channel names follow the OpenEXR layer convention that pbrt,
/// Blender, Nuke and oiiotool read: "layer.channel", with no prefix for the unnamed layer.
/// An RGB layer gives R, G, B ("" -> R, G, B; "normal" -> normal.R, normal.G, normal.B); a
/// one-channel layer gives Y, the standard name of a grey channel ("" -> Y; "depth" -> depth.Y).
struct ExrLayer {
    std::string name;           ///< Empty for the main image.
    int channels = 3;           ///< 1 (grey) or 3 (RGB).
    std::vector<float> pixels;  ///< width * height * channels, interleaved, row 0 at the top.
};

/// Writes one scanline EXR of 32-bit FLOAT channels with ZIP compression, first to a temporary
/// file beside path and then renamed over it. Throws Error naming the path on bad layers (wrong
/// channel count or pixel count, repeated names) or when the file cannot be written.
void write_exr(const std::string& path, int width, int height, const std::vector<ExrLayer>& layers);

/// Reads the main image of an EXR file as linear RGB: channels R, G, B, else Y as grey (any pixel
/// type; half is widened). Throws Error naming the path if the file is missing, is not a valid
/// EXR file, is truncated, or has neither R, G, B nor Y.
Film read_exr(const std::string& path);

}  // namespace lucent
