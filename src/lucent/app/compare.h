// SPDX-License-Identifier: MIT
// `lucent compare`: error metrics between a test image and a reference, an error map, and the
// command that prints them, writes them as JSON and checks a threshold.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "lucent/render/film.h"

namespace lucent {

/// How a test image differs from a reference of the same size; all sums over pixels and the
/// three channels, in double precision, on linear values.
struct ImageDifference {
    int width = 0, height = 0;
    double rmse = 0;          ///< sqrt(mean of (a - b)^2).
    double relative_mse = 0;  ///< mean of (a - b)^2 / (b^2 + 0.01), b being the reference.
    double psnr = std::numeric_limits<double>::infinity();  ///< dB, peak 1: 20 log10(1 / rmse).
    double max_error = 0;          ///< largest per-pixel error: the max over channels of |a - b|.
    int max_x = 0, max_y = 0;      ///< first pixel, in reading order, with max_error.
    int64_t differing_pixels = 0;  ///< pixels with any channel not equal.
};

/// The metrics of `test` against `reference`. A channel that differs where either value is NaN
/// counts as an infinite error (NaN in both is equal). Throws Error if the sizes differ.
ImageDifference compare_images(const Film& test, const Film& reference);

/// Each pixel's largest channel error |a - b| as a grey image, of the same size.
Film error_map(const Film& test, const Film& reference);

/// The error map in false colour: turbo over [0, max_error], with a legend strip below it.
Film false_color_error_map(const Film& test, const Film& reference, double max_error);

/// The report `lucent compare` prints on stdout (one "label value" line per metric).
std::string format_difference(const ImageDifference& d, const std::string& test_path,
                              const std::string& reference_path);

struct CompareArgs {
    std::string test;       ///< Image A, the one being checked.
    std::string reference;  ///< Image B, the reference the relative MSE divides by.
    std::string output;     ///< Error image (.png/.ppm false colour, .pfm/.exr raw); optional.
    std::string json_path;  ///< Where to write the metrics as JSON; optional.
    std::optional<double> max_rmse;  ///< Fail (exit 1) when the RMSE is above this.
};

/// The figures of `d` as a JSON object (infinite or NaN values as null).
std::string difference_json(const ImageDifference& d, const CompareArgs& args, bool passed);

/// `lucent compare A B`: reads both images, prints the metrics, writes the optional error image
/// and JSON; returns 0, 1 for bad input or an exceeded --max-rmse, 2 for an unwritable output.
int run_compare(const CompareArgs& args);

}  // namespace lucent
