// SPDX-License-Identifier: MIT
// OpenEXR images: several named layers of 32-bit float channels written atomically, and the
// RGB (or grey) image read back.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "lucent/core/zeroed_allocator.h"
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

/// A UINT channel's values: zero from the kernel until written (the 16 channels of a farm's
/// part are 64 bytes a pixel), and when read back, so that a damaged file that claims a large
/// image costs only what is decoded of it.
using ExrUints = std::vector<uint32_t, ZeroedAllocator<uint32_t>>;

/// A channel of 32-bit unsigned integers (EXR's UINT): data that must come back bit for bit.
struct ExrUintChannel {
    std::string name;
    ExrUints values;  ///< width * height, row 0 at the top.
};

/// Writes one scanline EXR of 32-bit FLOAT channels with ZIP compression, first to a temporary
/// file beside path and then renamed over it; `uints` and the string `attributes` go into the
/// same file. Throws Error naming the path on bad layers (wrong channel count or pixel count,
/// repeated names) or when the file cannot be written.
void write_exr(const std::string& path, int width, int height, const std::vector<ExrLayer>& layers,
               const std::vector<ExrUintChannel>& uints = {},
               const std::map<std::string, std::string>& attributes = {});

/// An EXR's string attributes and the UINT channels asked for.
struct ExrData {
    int width = 0, height = 0;
    std::map<std::string, std::string> attributes;
    std::map<std::string, ExrUints> uints;
};

/// Reads the string attributes and the named UINT channels; throws Error naming the path if the
/// file is missing, not a valid EXR, truncated, or lacks one of the channels.
ExrData read_exr_data(const std::string& path, const std::vector<std::string>& uint_channels);

/// Reads the main image of an EXR file as linear RGB: channels R, G, B, else Y as grey (any pixel
/// type; half is widened). Throws Error naming the path if the file is missing, is not a valid
/// EXR file, is truncated, or has neither R, G, B nor Y.
Film read_exr(const std::string& path);

}  // namespace lucent
