// SPDX-License-Identifier: MIT
// The turbo ramp by its polynomial fit, and a tiny bitmap font for the legend's numbers.
#include "lucent/render/false_color.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace lucent {
namespace {

// 3 x 5 glyphs, one row per byte (bit 2 is the left column).
struct Glyph {
    char c;
    unsigned char rows[5];
};
constexpr Glyph kFont[] = {
    {'0', {7, 5, 5, 5, 7}}, {'1', {2, 6, 2, 2, 7}}, {'2', {7, 1, 7, 4, 7}},
    {'3', {7, 1, 7, 1, 7}}, {'4', {5, 5, 7, 1, 1}}, {'5', {7, 4, 7, 1, 7}},
    {'6', {7, 4, 7, 5, 7}}, {'7', {7, 1, 1, 1, 1}}, {'8', {7, 5, 7, 5, 7}},
    {'9', {7, 5, 7, 1, 7}}, {'.', {0, 0, 0, 0, 2}}, {'-', {0, 0, 7, 0, 0}},
    {'+', {0, 2, 7, 2, 0}}, {'e', {0, 7, 7, 4, 7}}, {'x', {0, 5, 2, 5, 0}},
    {'%', {5, 1, 2, 4, 5}}, {' ', {0, 0, 0, 0, 0}},
};

const Glyph* find_glyph(char c) {
    for (const Glyph& g : kFont)
        if (g.c == c) return &g;
    return nullptr;
}

// Linear RGB of an sRGB-encoded value, so that the ramp looks as designed once written.
float decode(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

// Short, readable numbers: 3 significant digits, exponent form outside [1e-3, 1e5).
void format_value(float v, char* out, size_t size) {
    float a = std::fabs(v);
    if (a != 0 && (a < 1e-3f || a >= 1e5f))
        std::snprintf(out, size, "%.2e", v);
    else
        std::snprintf(out, size, "%.4g", v);
}

}  // namespace

Color turbo(float t) {
    // Polynomial approximation of the turbo map (Mikhailov's published fit), in sRGB.
    t = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f);
    float t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
    float r = 0.13572138f + 4.61539260f * t - 42.66032258f * t2 + 132.13108234f * t3 -
              152.94239396f * t4 + 59.28637943f * t5;
    float g = 0.09140261f + 2.19418839f * t + 4.84296658f * t2 - 14.18503333f * t3 +
              4.27729857f * t4 + 2.82956604f * t5;
    float b = 0.10667330f + 12.64194608f * t - 60.58204836f * t2 + 110.36276771f * t3 -
              89.90310912f * t4 + 27.34824973f * t5;
    auto c = [](float v) { return decode(std::clamp(v, 0.0f, 1.0f)); };
    return Color(c(r), c(g), c(b));
}

int draw_text(Film& image, int x, int y, const char* text, const Color& color, int scale) {
    int cursor = x;
    for (const char* p = text; *p; ++p) {
        const Glyph* g = find_glyph(*p);
        if (g) {
            for (int row = 0; row < 5; ++row)
                for (int col = 0; col < 3; ++col) {
                    if (!((g->rows[row] >> (2 - col)) & 1)) continue;
                    for (int dy = 0; dy < scale; ++dy)
                        for (int dx = 0; dx < scale; ++dx) {
                            int px = cursor + col * scale + dx, py = y + row * scale + dy;
                            if (px >= 0 && py >= 0 && px < image.width() && py < image.height())
                                image.at(px, py) = color;
                        }
                }
        }
        cursor += 4 * scale;  // 3 columns and a gap
    }
    return cursor - x;
}

Film with_legend(const Film& image, float lo, float hi) {
    const int scale = image.width() >= 256 ? 2 : 1;
    const int bar = 8 * scale, text = 5 * scale, pad = 2 * scale;
    const int strip = pad + bar + pad + text + pad;
    Film out(image.width(), image.height() + strip);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) out.at(x, y) = image.at(x, y);
    const Color background(0.02f), ink(1);
    for (int y = image.height(); y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x) out.at(x, y) = background;
    int x0 = pad, x1 = std::max(x0 + 1, image.width() - pad);
    float span = float(std::max(1, x1 - x0 - 1));
    for (int y = image.height() + pad; y < image.height() + pad + bar; ++y)
        for (int x = x0; x < x1; ++x) out.at(x, y) = turbo(float(x - x0) / span);
    int ty = image.height() + pad + bar + pad;
    char label[32];
    format_value(lo, label, sizeof label);
    draw_text(out, x0, ty, label, ink, scale);
    format_value(hi, label, sizeof label);
    int width = int(std::strlen(label)) * 4 * scale - scale;
    draw_text(out, x1 - width, ty, label, ink, scale);
    format_value(0.5f * (lo + hi), label, sizeof label);
    width = int(std::strlen(label)) * 4 * scale - scale;
    if (x1 - x0 > 3 * width) draw_text(out, (x0 + x1 - width) / 2, ty, label, ink, scale);
    return out;
}

}  // namespace lucent
