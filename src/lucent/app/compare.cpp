// SPDX-License-Identifier: MIT
// Image comparison: metrics in double precision, the false-colour error map, the report and JSON.
#include "lucent/app/compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "lucent/app/commands.h"
#include "lucent/app/json.h"
#include "lucent/core/error.h"
#include "lucent/io/file_io.h"
#include "lucent/io/image_io.h"
#include "lucent/render/false_color.h"

namespace lucent {
namespace {

constexpr double kInfiniteError = std::numeric_limits<double>::infinity();

// |a - b| in double (a float difference of two large values could overflow); infinite when the
// values differ and one of them is NaN, zero when both are NaN.
double channel_error(float a, float b) {
    bool a_nan = std::isnan(a), b_nan = std::isnan(b);
    if (a_nan || b_nan) return a_nan && b_nan ? 0 : kInfiniteError;
    if (a == b) return 0;  // also equal infinities, whose difference would be NaN
    return std::fabs(double(a) - double(b));
}

double pixel_error(const Color& a, const Color& b) {
    return std::max({channel_error(a.r, b.r), channel_error(a.g, b.g), channel_error(a.b, b.b)});
}

void check_same_size(const Film& test, const Film& reference) {
    if (test.width() != reference.width() || test.height() != reference.height())
        throw Error(fmt::format("images differ in size: {} x {} and {} x {}", test.width(),
                                test.height(), reference.width(), reference.height()));
}

// Refuses an output path that names one of the inputs: a typo must not destroy a reference.
void check_not_an_input(const std::string& output, const CompareArgs& args) {
    if (output.empty()) return;
    std::error_code out_ec;
    const std::filesystem::path out = std::filesystem::weakly_canonical(output, out_ec);
    for (const std::string& input : {args.test, args.reference}) {
        std::error_code in_ec;
        const std::filesystem::path in = std::filesystem::weakly_canonical(input, in_ec);
        if (!out_ec && !in_ec && out == in)
            throw Error(SourceLoc{output, 0, 0}, "would overwrite the input image " + input);
    }
}

}  // namespace

ImageDifference compare_images(const Film& test, const Film& reference) {
    check_same_size(test, reference);
    ImageDifference d;
    d.width = test.width();
    d.height = test.height();
    double squared = 0, relative = 0;
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) {
            const Color& a = test.at(x, y);
            const Color& b = reference.at(x, y);
            const float as[3] = {a.r, a.g, a.b}, bs[3] = {b.r, b.g, b.b};
            double largest = 0;
            for (int c = 0; c < 3; ++c) {
                double e = channel_error(as[c], bs[c]);
                if (e == 0) continue;
                double e2 = e * e;
                squared += e2;
                relative += std::isfinite(e) ? e2 / (double(bs[c]) * bs[c] + 0.01) : kInfiniteError;
                largest = std::max(largest, e);
            }
            if (largest == 0) continue;
            ++d.differing_pixels;
            if (largest > d.max_error) {
                d.max_error = largest;
                d.max_x = x;
                d.max_y = y;
            }
        }
    const double values = 3.0 * d.width * d.height;
    if (values > 0) {
        d.rmse = std::sqrt(squared / values);
        d.relative_mse = relative / values;
    }
    d.psnr = d.rmse == 0 ? kInfiniteError : 20 * std::log10(1 / d.rmse);
    return d;
}

Film error_map(const Film& test, const Film& reference) {
    check_same_size(test, reference);
    Film map(test.width(), test.height());
    for (int y = 0; y < map.height(); ++y)
        for (int x = 0; x < map.width(); ++x)
            map.at(x, y) =
                Color(static_cast<float>(pixel_error(test.at(x, y), reference.at(x, y))));
    return map;
}

Film false_color_error_map(const Film& test, const Film& reference, double max_error) {
    Film map = error_map(test, reference);
    for (int y = 0; y < map.height(); ++y)
        for (int x = 0; x < map.width(); ++x) {
            float e = map.at(x, y).r;
            map.at(x, y) = turbo(max_error > 0 ? static_cast<float>(e / max_error) : 0.0f);
        }
    return with_legend(map, 0.0f, static_cast<float>(max_error));
}

std::string format_difference(const ImageDifference& d, const std::string& test_path,
                              const std::string& reference_path) {
    const int64_t pixels = int64_t(d.width) * d.height;
    std::string out;
    out += fmt::format("test         {}\n", test_path);
    out += fmt::format("reference    {}\n", reference_path);
    out += fmt::format("size         {} x {}\n", d.width, d.height);
    out += fmt::format("rmse         {:.6g}\n", d.rmse);
    out += fmt::format("relative mse {:.6g}\n", d.relative_mse);
    out += fmt::format("psnr         {:.2f} dB\n", d.psnr);
    out += fmt::format("max error    {:.6g} at ({}, {})\n", d.max_error, d.max_x, d.max_y);
    out += fmt::format("differing    {} of {} pixels\n", d.differing_pixels, pixels);
    return out;
}

std::string difference_json(const ImageDifference& d, const CompareArgs& args, bool passed) {
    // Doubles print as their shortest decimal; one that is not finite (an infinite PSNR of equal
    // images) prints as null.
    Json j;
    j["test"] = args.test;
    j["reference"] = args.reference;
    j["width"] = d.width;
    j["height"] = d.height;
    j["rmse"] = d.rmse;
    j["relative_mse"] = d.relative_mse;
    j["psnr_db"] = d.psnr;
    j["max_error"] = d.max_error;
    j["max_error_x"] = d.max_x;
    j["max_error_y"] = d.max_y;
    j["differing_pixels"] = d.differing_pixels;
    j["pixels"] = int64_t(d.width) * d.height;
    j["max_rmse"] = args.max_rmse ? Json(*args.max_rmse) : Json(nullptr);
    j["passed"] = passed;
    return json_text(j);
}

int run_compare(const CompareArgs& args) {
    // Outputs first, as for `render`: a usage problem is reported before any image is read.
    try {
        if (!args.output.empty()) check_writable(args.output);
        if (!args.json_path.empty()) check_output_path(args.json_path);
        check_not_an_input(args.output, args);
        check_not_an_input(args.json_path, args);
    } catch (const Error& e) {
        std::fprintf(stderr, "lucent: error: %s\n", e.what());
        return kExitUsage;
    }
    ImageDifference d;
    Film test(0, 0), reference(0, 0);
    try {
        test = read_image(args.test);
        reference = read_image(args.reference);
        if (test.width() != reference.width() || test.height() != reference.height())
            throw Error(
                SourceLoc{args.test, 0, 0},
                fmt::format("image is {} x {} pixels but the reference {} is {} x {}", test.width(),
                            test.height(), args.reference, reference.width(), reference.height()));
        d = compare_images(test, reference);
    } catch (const Error& e) {
        std::fprintf(stderr, "%s: error: %s\n", e.loc().to_string().c_str(), e.message().c_str());
        return kExitBadInput;
    }
    // NaN (from infinite errors) fails the threshold too.
    const bool passed = !args.max_rmse || d.rmse <= *args.max_rmse;
    try {
        if (!args.output.empty()) {
            ImageFormat format = image_format_for(args.output);
            bool raw = format == ImageFormat::Pfm || format == ImageFormat::Exr;
            write_image(raw ? error_map(test, reference)
                            : false_color_error_map(test, reference, d.max_error),
                        args.output);
        }
        if (!args.json_path.empty())
            write_file_atomically(args.json_path, difference_json(d, args, passed));
    } catch (const Error& e) {
        std::fprintf(stderr, "lucent: error: %s\n", e.what());
        return kExitUsage;
    }
    std::string report = format_difference(d, args.test, args.reference);
    if (args.max_rmse)
        report +=
            fmt::format("max rmse     {:.6g} {}\n", *args.max_rmse, passed ? "passed" : "exceeded");
    std::fputs(report.c_str(), stdout);
    if (!passed) {
        std::fprintf(stderr, "lucent: compare: rmse %.6g exceeds --max-rmse %.6g\n", d.rmse,
                     *args.max_rmse);
        return kExitBadInput;
    }
    return 0;
}

}  // namespace lucent
