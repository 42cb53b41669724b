// SPDX-License-Identifier: MIT
// The tone operators: image statistics in double precision, then one pass over the pixels.
#include "lucent/render/tonemap.h"

#include <algorithm>
#include <cmath>

#include "lucent/core/error.h"

namespace lucent {
namespace {

// Reinhard's delta: keeps log() finite on black pixels.
constexpr double kLogDelta = 1e-6;

double luminance_d(const Color& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

// Colour times scale, with NaN and negative values made black as the 8-bit encoder would.
float clamp_unit(float v) { return v > 0 ? std::min(v, 1.0f) : 0.0f; }

Film scaled(const Film& film, float scale) {
    Film out(film.width(), film.height());
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) out.at(x, y) = film.at(x, y) * scale;
    return out;
}

// Reinhard et al. 2002, equations 1 to 4: L = a / Lw_bar * Lw, Ld = L (1 + L / Lwhite^2) / (1 + L),
// and each colour scaled by Ld / Lw so that hue and saturation stay.
Film reinhard(const Film& film, float key, float white) {
    const double log_average = log_average_luminance(film);
    const double to_key = log_average > 0 ? key / log_average : 0;
    double l_white = white;
    if (!(white > 0)) {
        l_white = 0;
        for (const Color& c : film.pixels()) {
            double l = to_key * luminance_d(c);
            if (std::isfinite(l)) l_white = std::max(l_white, l);
        }
    }
    const double inv_white2 = l_white > 0 ? 1 / (l_white * l_white) : 0;
    Film out(film.width(), film.height());
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
            const Color& c = film.at(x, y);
            double lw = luminance_d(c);
            if (!(lw > 0) || !std::isfinite(lw)) continue;  // black, and NaN made black
            double l = to_key * lw;
            double ld = l * (1 + l * inv_white2) / (1 + l);
            double s = ld / lw;
            out.at(x, y) = Color(float(c.r * s), float(c.g * s), float(c.b * s));
        }
    return out;
}

// Reinhard et al. 2002, section 3 ("dodging and burning"), equations 5 to 9: per pixel, the
// largest centre-surround scale s_m whose normalised difference |V| stays below epsilon, then
// Ld = L / (1 + V1(s_m)), each colour scaled by Ld / Lw.
Film reinhard_local(const Film& film, float key, float phi, float epsilon) {
    const int w = film.width(), h = film.height();
    const size_t n = size_t(w) * h;
    const double log_average = log_average_luminance(film);
    const double to_key = log_average > 0 ? key / log_average : 0;
    std::vector<double> l(n);
    for (size_t i = 0; i < n; ++i) {
        double lw = luminance_d(film.pixels()[i]);
        l[i] = std::isfinite(lw) && lw > 0 ? to_key * lw : 0;
    }
    const double alpha1 = 1 / (2 * std::sqrt(2.0)), ratio = 1.6;  // alpha2 = 1.6 alpha1
    const double sharpening = std::exp2(double(phi)) * key;
    // The surround V2 of scale s is the centre V1 of scale 1.6 s: one blur per scale, plus one.
    std::vector<double> center = reinhard_blur(l, w, h, alpha1);
    std::vector<double> chosen = center;
    std::vector<char> done(n, 0);
    double s = 1;
    for (int k = 0; k < kReinhardLocalScales; ++k, s *= ratio) {
        std::vector<double> surround = reinhard_blur(l, w, h, alpha1 * s * ratio);
        for (size_t i = 0; i < n; ++i) {
            if (done[i]) continue;
            double v = (center[i] - surround[i]) / (sharpening / (s * s) + center[i]);
            if (std::fabs(v) < epsilon)
                chosen[i] = center[i];
            else
                done[i] = 1;
        }
        center = std::move(surround);
    }
    Film out(w, h);
    for (size_t i = 0; i < n; ++i) {
        const Color& c = film.pixels()[i];
        double lw = luminance_d(c);
        if (!(l[i] > 0)) continue;  // black, and NaN made black
        double scale = l[i] / (1 + chosen[i]) / lw;
        out.at(int(i % w), int(i / w)) =
            Color(float(c.r * scale), float(c.g * scale), float(c.b * scale));
    }
    return out;
}

}  // namespace

std::vector<double> reinhard_blur(const std::vector<double>& l, int width, int height,
                                  double profile_width) {
    const int radius = std::max(1, int(std::ceil(3 * profile_width)));  // exp(-9) beyond
    std::vector<double> kernel(2 * radius + 1);
    double sum = 0;
    for (int i = -radius; i <= radius; ++i)
        sum += kernel[i + radius] = std::exp(-double(i * i) / (profile_width * profile_width));
    for (double& k : kernel) k /= sum;
    std::vector<double> rows(l.size()), out(l.size());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double v = 0;
            for (int i = -radius; i <= radius; ++i)
                v += kernel[i + radius] * l[size_t(y) * width + std::clamp(x + i, 0, width - 1)];
            rows[size_t(y) * width + x] = v;
        }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double v = 0;
            for (int i = -radius; i <= radius; ++i)
                v +=
                    kernel[i + radius] * rows[size_t(std::clamp(y + i, 0, height - 1)) * width + x];
            out[size_t(y) * width + x] = v;
        }
    return out;
}

bool parse_tone_operator(const std::string& name, ToneOperator* op) {
    for (size_t i = 0; i < std::size(kToneOperatorNames); ++i)
        if (name == kToneOperatorNames[i]) {
            *op = static_cast<ToneOperator>(i);
            return true;
        }
    return false;
}

std::string tone_operator_names() {
    std::string out;
    for (const char* name : kToneOperatorNames)
        out += (out.empty() ? "" : ", ") + std::string(name);
    return out;
}

double log_average_luminance(const Film& film) {
    double sum = 0;
    size_t count = 0;
    for (const Color& c : film.pixels()) {
        double l = luminance_d(c);
        if (!std::isfinite(l)) continue;
        sum += std::log(kLogDelta + std::max(l, 0.0));
        ++count;
    }
    return count > 0 ? std::exp(sum / double(count)) : 0;
}

float auto_exposure(const Film& film, float key) {
    double log_average = log_average_luminance(film);
    return log_average > 0 ? float(std::log2(key / log_average)) : 0.0f;
}

double ward_scale_factor(double adaptation, double display_max) {
    double ratio = (1.219 + std::pow(display_max / 2, 0.4)) / (1.219 + std::pow(adaptation, 0.4));
    return std::pow(ratio, 2.5) / display_max;
}

float aces_filmic(float x) {
    if (!(x > 0)) return 0;  // also NaN
    return clamp_unit(x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f));
}

Color khronos_neutral(const Color& in) {
    const float start_compression = 0.8f - 0.04f;
    const float desaturation = 0.15f;
    auto non_negative = [](float v) { return v > 0 ? v : 0.0f; };  // NaN too
    Color c(non_negative(in.r), non_negative(in.g), non_negative(in.b));
    float x = std::min({c.r, c.g, c.b});
    float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
    c = c + Color(-offset);
    float peak = std::max({c.r, c.g, c.b});
    if (peak < start_compression) return c;
    const float d = 1 - start_compression;
    float new_peak = 1 - d * d / (peak + d - start_compression);
    c = c * (new_peak / peak);
    // The 2024 revision of the reference desaturates towards grey at new_peak, not white.
    float g = 1 - 1 / (desaturation * (peak - new_peak) + 1);
    return c * (1 - g) + Color(new_peak) * g;
}

Film tone_map(const Film& film, const ToneMapSettings& settings) {
    ToneOperator op;
    if (!parse_tone_operator(settings.op, &op))
        throw Error("unknown tone operator '" + settings.op + "' (known: " + tone_operator_names() +
                    ")");
    const float exposure =
        settings.auto_exposure ? auto_exposure(film, settings.key) : settings.exposure;
    // The same float product as write_image's, so that clamp keeps today's bytes.
    Film out = scaled(film, std::exp2(exposure));
    switch (op) {
        case ToneOperator::Clamp:
            for (int y = 0; y < out.height(); ++y)
                for (int x = 0; x < out.width(); ++x) {
                    Color& c = out.at(x, y);
                    c = Color(clamp_unit(c.r), clamp_unit(c.g), clamp_unit(c.b));
                }
            break;
        case ToneOperator::Reinhard:
            out = reinhard(out, settings.key, settings.white);
            break;
        case ToneOperator::ReinhardLocal:
            out = reinhard_local(out, settings.key, settings.phi, settings.epsilon);
            break;
        case ToneOperator::Ward: {
            // Scene values are read as cd/m^2: --exposure calibrates them.
            float m = float(ward_scale_factor(log_average_luminance(out), settings.display_max));
            for (int y = 0; y < out.height(); ++y)
                for (int x = 0; x < out.width(); ++x) out.at(x, y) = out.at(x, y) * m;
            break;
        }
        case ToneOperator::Aces:
            for (int y = 0; y < out.height(); ++y)
                for (int x = 0; x < out.width(); ++x) {
                    Color& c = out.at(x, y);
                    c = Color(aces_filmic(c.r), aces_filmic(c.g), aces_filmic(c.b));
                }
            break;
        case ToneOperator::KhronosNeutral:
            for (int y = 0; y < out.height(); ++y)
                for (int x = 0; x < out.width(); ++x) out.at(x, y) = khronos_neutral(out.at(x, y));
            break;
    }
    return out;
}

}  // namespace lucent
