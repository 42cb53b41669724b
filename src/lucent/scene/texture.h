// SPDX-License-Identifier: MIT
// Textures (images, checkers, Perlin noise) evaluated at surface points, and uv maps for shapes.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "lucent/core/color.h"
#include "lucent/core/vector.h"

namespace lucent {

/// What an image texture does outside [0, 1): tile, hold the edge texel, or tile reflected.
enum class WrapMode { Repeat, Clamp, Mirror };

/// The wrap mode's lower-case name ("repeat", "clamp", "mirror").
const char* to_string(WrapMode mode);

/// A decoded image in linear RGB, row 0 at the top, stored row by row.
struct Image {
    int width = 0, height = 0;
    std::vector<Color> pixels;
    std::vector<float> alpha;  ///< One per pixel when the file has an alpha channel, else empty.

    /// The texel in column x, row y; both must lie inside the image.
    const Color& at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
};

/// Reads a Radiance .hdr file (kept linear) or an 8-bit PNG, JPEG, BMP, TGA... (decoded from
/// sRGB, unless `linear`: data such as normal maps is code / 255); grey becomes RGB and alpha,
/// always linear, goes to Image::alpha. Throws Error naming path if the file is missing, empty,
/// corrupt or has no pixels.
Image load_image(const std::string& path, bool linear = false);

/// load_image for an encoded file already in memory (a glTF's embedded PNG or JPEG); `name`
/// appears in errors.
Image decode_image(const unsigned char* data, size_t size, const std::string& name,
                   bool linear = false);

/// Where a texture is evaluated: the hit point, its shading normal and surface coordinates.
struct TexCoord {
    Point3f p;
    Normal3f n;
    float u = 0, v = 0;
};

/// A bilinearly filtered image at (u * scale_u, v * scale_v), v = 0 at the image's bottom row.
struct ImageTexture {
    std::shared_ptr<const Image> image;
    WrapMode wrap = WrapMode::Repeat;
    float scale_u = 1, scale_v = 1;
    Color tint{1, 1, 1};  ///< Multiplies every texel.
    /// 0, 1 or 2: every channel takes that one of the image (glTF packs roughness in green and
    /// metallic in blue of one image); -1: RGB as it is.
    int channel = -1;
};

// material.h still defines an older lucent::CheckerTexture; the inline namespace gives this one
// different linker symbols so that the two definitions do not break the one-definition rule
// (vector<CheckerTexture>, constructors) while both exist.
inline namespace v2 {

/// Cells of `size` alternating between even and odd: a solid 3D checker, or a 2D one in (u, v).
struct CheckerTexture {
    Color even{1, 1, 1}, odd{0, 0, 0};
    float size = 1;  ///< Cell edge in world units (solid) or uv units (2D).
    /// 3D cells sampled half a cell beneath the surface, so planes on cell edges never flicker.
    bool solid = true;
};

}  // namespace v2

/// Fractal sum of Perlin noise at p * scale, mapped to [0, 1] to blend from a to b.
struct NoiseTexture {
    Color a{0, 0, 0}, b{1, 1, 1};
    float scale = 1;  ///< Lattice cells per world unit of the first octave.
    int octaves = 4;  ///< Each octave doubles the frequency and halves the amplitude (1 to 16).
};

/// Any texture; stored by value in the scene's texture list.
using Texture = std::variant<ImageTexture, CheckerTexture, NoiseTexture>;

/// The texture's linear RGB value at tc.
Color evaluate(const Texture& texture, const TexCoord& tc);

/// The mean of the texture's RGB channels at tc, for scalar parameters such as roughness.
float evaluate_scalar(const Texture& texture, const TexCoord& tc);

/// How much of the surface is there at tc, for alpha cut-outs: an image's alpha channel times
/// the tint's mean, or the grey (evaluate_scalar) of images without one and other textures.
float evaluate_coverage(const Texture& texture, const TexCoord& tc);

/// Ken Perlin's improved noise (2002): smooth, deterministic, zero at integer points, in about
/// [-1, 1], with period 256 along each axis.
float perlin_noise(float x, float y, float z);

/// Latitude-longitude coordinates of p on a sphere: u = 0.5 + atan2(dz, dx) / 2pi in [0, 1),
/// v = 0.5 + asin(dy) / pi, so v = 1 at the top (+y), with d the unit direction from center to p.
void sphere_uv(const Point3f& center, const Point3f& p, float* u, float* v);

/// Coordinates of p, in world units, along the two tangents that coordinate_system() gives for n
/// (a right-handed frame with n, so images are not mirrored when seen from the front).
void plane_uv(const Normal3f& n, const Point3f& p, float* u, float* v);

}  // namespace lucent
