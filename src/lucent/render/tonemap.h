// SPDX-License-Identifier: MIT
// Tone reproduction: pure functions that develop a film of scene-linear RGB into display-linear
// RGB (clamp, Reinhard 2002 global and local, Ward 1994, ACES filmic, Khronos PBR Neutral).
#pragma once

#include <string>
#include <vector>

#include "lucent/render/film.h"
#include "lucent/scene/scene_desc.h"

namespace lucent {

/// The tone operators, in the order of docs/photography.md.
enum class ToneOperator { Clamp, Reinhard, ReinhardLocal, Ward, Aces, KhronosNeutral };

/// Every operator's name, in enum order: "clamp", "reinhard", "reinhard-local", "ward", "aces",
/// "khronos-neutral".
inline constexpr const char* kToneOperatorNames[] = {"clamp", "reinhard", "reinhard-local",
                                                     "ward",  "aces",     "khronos-neutral"};

/// The operator called `name`; false if there is none.
bool parse_tone_operator(const std::string& name, ToneOperator* op);

/// Every name, as "clamp, reinhard, ...", for error messages.
std::string tone_operator_names();

/// Reinhard's log-average luminance exp(mean(log(1e-6 + Lw))) over the finite pixels, with
/// negative luminance counted as 0; 0 for an image without a finite pixel.
double log_average_luminance(const Film& film);

/// The exposure (stops) that scales the log-average luminance to `key`: log2(key / Lw_bar).
float auto_exposure(const Film& film, float key);

/// Number of centre-surround scales of Reinhard's local operator: s = 1.6^k, k = 0 to 7 pixels.
inline constexpr int kReinhardLocalScales = 8;

/// The scaled luminance `l` (width * height values) blurred by Reinhard's profile
/// exp(-(x^2 + y^2) / w^2), w = profile_width = alpha s pixels: a separable, normalised kernel of
/// radius ceil(3 w) (at least 1), with the edge pixels repeated outside the image.
std::vector<double> reinhard_blur(const std::vector<double>& l, int width, int height,
                                  double profile_width);

/// Ward's contrast-based scale factor m for world adaptation luminance `adaptation` and a display
/// of maximum luminance `display_max` (cd/m^2): display value (0 to 1) = m * world luminance.
double ward_scale_factor(double adaptation, double display_max);

/// Narkowicz's 2015 fit of the ACES filmic curve, x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14),
/// of one channel, clamped to [0, 1].
float aces_filmic(float x);

/// Khronos PBR Neutral of one colour (non-negative linear Rec. 709 in, [0, 1] out).
Color khronos_neutral(const Color& c);

/// The film scaled by 2^exposure (or the automatic exposure) and developed by the operator into
/// display-linear RGB, not yet sRGB-encoded: clamp, aces and khronos-neutral give [0, 1];
/// reinhard, reinhard-local and ward keep colours over 1 (the encoder clips them). Throws Error
/// naming an unknown operator.
Film tone_map(const Film& film, const ToneMapSettings& settings);

}  // namespace lucent
