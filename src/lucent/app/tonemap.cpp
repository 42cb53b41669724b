// SPDX-License-Identifier: MIT
// `lucent tonemap` and the write path that develops display images through a tone operator.
#include "lucent/app/tonemap.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "lucent/app/commands.h"
#include "lucent/core/error.h"
#include "lucent/io/image_io.h"
#include "lucent/render/tonemap.h"

namespace lucent {

void apply_tonemap_args(const ToneMapArgs& args, ToneMapSettings& settings) {
    if (args.op) settings.op = *args.op;
    if (args.exposure) {
        settings.exposure = *args.exposure;
        settings.auto_exposure = false;
    }
    if (args.auto_exposure) {
        settings.auto_exposure = true;
        settings.exposure = 0;
    }
    if (args.key) settings.key = *args.key;
    if (args.white) settings.white = *args.white;
    if (args.display_max) settings.display_max = *args.display_max;
    if (args.phi) settings.phi = *args.phi;
    if (args.epsilon) settings.epsilon = *args.epsilon;
}

bool is_display_path(const std::string& path) {
    ImageFormat format = image_format_for(path);
    return format == ImageFormat::Png || format == ImageFormat::Ppm || format == ImageFormat::Jpeg;
}

void write_developed_image(const Film& film, const std::string& path,
                           const ToneMapSettings& settings, const ImageEncoding& encoding) {
    if (is_display_path(path)) {
        // Clamping is what the display encoders do to every value, so the clamp operator needs
        // no developed copy of the image: the encoder scales by the exposure as tone_map does.
        ToneOperator op;
        if (parse_tone_operator(settings.op, &op) && op == ToneOperator::Clamp) {
            const float exposure =
                settings.auto_exposure ? auto_exposure(film, settings.key) : settings.exposure;
            write_image(film, path, exposure, encoding);
        } else {
            write_image(tone_map(film, settings), path, 0, encoding);
        }
    } else
        write_image(film, path, settings.exposure);
}

int run_tonemap(const TonemapCommandArgs& args) {
    ToneMapSettings settings;
    apply_tonemap_args(args.tone, settings);
    // Usage problems first: nothing is read when the output could not be written.
    try {
        ImageFormat in_format = image_format_for(args.input);
        if (in_format != ImageFormat::Exr && in_format != ImageFormat::Pfm)
            throw Error(SourceLoc{args.input, 0, 0},
                        "tonemap develops linear images: give an .exr or .pfm file");
        check_writable(args.output);
        std::error_code in_ec, out_ec;
        auto in = std::filesystem::weakly_canonical(args.input, in_ec);
        auto out = std::filesystem::weakly_canonical(args.output, out_ec);
        if (!in_ec && !out_ec && in == out)
            throw Error(SourceLoc{args.output, 0, 0}, "would overwrite the input image");
    } catch (const Error& e) {
        std::fprintf(stderr, "lucent: error: %s\n", e.what());
        return kExitUsage;
    }
    Film film(0, 0);
    try {
        film = read_image(args.input);
    } catch (const Error& e) {
        std::fprintf(stderr, "%s: error: %s\n", e.loc().to_string().c_str(), e.message().c_str());
        return kExitBadInput;
    }
    try {
        // Every output format gets the developed values: .exr and .pfm before the sRGB curve.
        write_image(tone_map(film, settings), args.output, 0, args.tone.encoding);
    } catch (const Error& e) {
        std::fprintf(stderr, "lucent: error: %s\n", e.what());
        return kExitUsage;
    }
    return 0;
}

}  // namespace lucent
