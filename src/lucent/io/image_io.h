// SPDX-License-Identifier: MIT
// Writing images (PNG, PFM, PPM, EXR, by extension) atomically, and reading them back.
#pragma once

#include <string>
#include <vector>

#include "lucent/render/film.h"

namespace lucent {

enum class ImageFormat { Png, Pfm, Ppm, Exr, Jpeg };

/// JPEG quality (1-100) when none is asked for.
inline constexpr int kDefaultJpegQuality = 90;

/// How display images are encoded.
struct ImageEncoding {
    int jpeg_quality = kDefaultJpegQuality;  ///< .jpg: 1 to 100.
    int bit_depth = 8;                       ///< .png and .ppm: 8 or 16 bits per channel.
};

/// The format named by the path's extension (case-insensitive); throws Error if unknown.
ImageFormat image_format_for(const std::string& path);

/// sRGB transfer curve (IEC 61966-2-1) of a linear value clamped to [0, 1].
float linear_to_srgb(float v);
float srgb_to_linear(float v);

/// Writes film * 2^exposure to path: PNG and PPM as 8- or 16-bit sRGB, JPEG as 8-bit sRGB, PFM
/// and EXR (one RGB layer of 32-bit floats, io/exr_io.h) as linear floats. Each says its colour
/// space where the format has a place for it: PNG's sRGB chunk (with gAMA and cHRM for older
/// readers), EXR's chromaticities (Rec. 709 primaries, D65). The data goes to a temporary file
/// in the same folder that is then renamed, so a reader never sees a half-written image.
/// Throws Error on failure (and leaves nothing behind).
void write_image(const Film& film, const std::string& path, float exposure = 0,
                 const ImageEncoding& encoding = {});

/// The bytes write_image writes for a PNG, JPEG, PPM or PFM, in memory (for `lucent serve`);
/// throws Error for EXR.
std::vector<unsigned char> encode_image(const Film& film, ImageFormat format, float exposure = 0,
                                        const ImageEncoding& encoding = {});

/// Checks that an image could be written at path (the folder exists and is writable) before a
/// long render; throws Error if not.
void check_writable(const std::string& path);

/// Reads a PNG or PPM (decoded from sRGB to linear), PFM or EXR (R, G, B or Y) into linear floats.
Film read_image(const std::string& path);

}  // namespace lucent
