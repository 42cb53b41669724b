// SPDX-License-Identifier: MIT
// False colour for debug images and error maps: a perceptual colour ramp and a legend strip
// with the values at its ends, drawn under the image.
#pragma once

#include "lucent/core/color.h"
#include "lucent/render/film.h"

namespace lucent {

/// The "turbo" ramp (Mikhailov, Google 2019) at t in [0, 1] (clamped): dark blue through green
/// and yellow to dark red, in linear RGB ready for an sRGB file.
Color turbo(float t);

/// A copy of `image` with a legend strip added below it: the ramp from `lo` (left) to `hi`
/// (right) with both values, and the middle one, printed under it in a small bitmap font.
Film with_legend(const Film& image, float lo, float hi);

/// Draws `text` (digits, '.', '-', '+', 'e', 'x', '%', ' ') with its top-left corner at (x, y)
/// in a 3 x 5 font scaled by `scale`; returns the width drawn, in pixels.
int draw_text(Film& image, int x, int y, const char* text, const Color& color, int scale = 2);

}  // namespace lucent
