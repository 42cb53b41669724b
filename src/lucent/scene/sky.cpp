// SPDX-License-Identifier: MIT
// Preetham et al. 1999, appendix A: Perez's sky distribution with turbidity-linear coefficients,
// normalised by the analytic zenith luminance and chromaticity; xyY to linear sRGB.
#include "lucent/scene/sky.h"

#include <algorithm>
#include <cmath>

#include "lucent/core/math.h"
#include "lucent/scene/environment.h"

namespace lucent {

namespace {

// The CIE XYZ of (x, y, Y) in linear sRGB (IEC 61966-2-1's matrix).
Color xyY_to_rgb(float x, float y, float Y) {
    if (!(y > 0) || !(Y > 0)) return Color(0);
    float X = x / y * Y, Z = (1 - x - y) / y * Y;
    Color c(3.2406f * X - 1.5372f * Y - 0.4986f * Z, -0.9689f * X + 1.8758f * Y + 0.0415f * Z,
            0.0557f * X - 0.2040f * Y + 1.0570f * Z);
    return Color(std::max(0.0f, c.r), std::max(0.0f, c.g), std::max(0.0f, c.b));
}

// The luminous solar constant: 133.8 klx outside the atmosphere (Darula, Kittler and Gueymard,
// "Reference luminous solar constant and solar luminance for illuminance calculations", 2005),
// spread over the sun's solid angle.
float extraterrestrial_sun_luminance() {
    float solid_angle = 2 * kPi * (1 - std::cos(kSunAngularRadius));
    return 133.8e3f / solid_angle;
}

}  // namespace

PreethamSky::PreethamSky(const Vector3f& sun, float turbidity)
    : m_sun(normalize(sun)), m_turbidity(turbidity) {
    const float T = turbidity;
    m_theta_sun = std::acos(std::clamp(m_sun.y, -1.0f, 1.0f));
    // Appendix A.2: the Perez coefficients for luminance Y and chromaticities x, y.
    const float c[3][5] = {
        {0.1787f * T - 1.4630f, -0.3554f * T + 0.4275f, -0.0227f * T + 5.3251f,
         0.1206f * T - 2.5771f, -0.0670f * T + 0.3703f},
        {-0.0193f * T - 0.2592f, -0.0665f * T + 0.0008f, -0.0004f * T + 0.2125f,
         -0.0641f * T - 0.8989f, -0.0033f * T + 0.0452f},
        {-0.0167f * T - 0.2608f, -0.0950f * T + 0.0092f, -0.0079f * T + 0.2102f,
         -0.0441f * T - 1.6537f, -0.0109f * T + 0.0529f}};
    std::copy(&c[0][0], &c[0][0] + 15, &m_coeffs[0][0]);
    // The zenith: Y_z in kcd/m^2, x_z and y_z as cubics in theta_sun with quadratics in T.
    const float ts = std::min(m_theta_sun, kPi / 2);
    float chi = (4.0f / 9.0f - T / 120.0f) * (kPi - 2 * ts);
    m_zenith[0] = 1000 * ((4.0453f * T - 4.9710f) * std::tan(chi) - 0.2155f * T + 2.4192f);
    const float t3[4] = {ts * ts * ts, ts * ts, ts, 1};
    const float tt[3] = {T * T, T, 1};
    const float mx[3][4] = {{0.00166f, -0.00375f, 0.00209f, 0},
                            {-0.02903f, 0.06377f, -0.03202f, 0.00394f},
                            {0.11693f, -0.21196f, 0.06052f, 0.25886f}};
    const float my[3][4] = {{0.00275f, -0.00610f, 0.00317f, 0},
                            {-0.04214f, 0.08970f, -0.04153f, 0.00516f},
                            {0.15346f, -0.26756f, 0.06670f, 0.26688f}};
    m_zenith[1] = m_zenith[2] = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) {
            m_zenith[1] += tt[i] * mx[i][j] * t3[j];
            m_zenith[2] += tt[i] * my[i][j] * t3[j];
        }
    for (int k = 0; k < 3; ++k)
        m_perez_zenith[k] = perez(k, 1.0f, ts, std::cos(ts));
}

float PreethamSky::perez(int channel, float cos_theta, float gamma, float cos_gamma) const {
    const float* p = m_coeffs[channel];
    return (1 + p[0] * std::exp(p[1] / cos_theta)) *
           (1 + p[2] * std::exp(p[3] * gamma) + p[4] * cos_gamma * cos_gamma);
}

Color PreethamSky::radiance(const Vector3f& d) const {
    if (!sun_up() || d.y <= 0) return Color(0);
    // Directions grazing the horizon take its value just above: 1 / cos theta grows without
    // bound there, and A < 0 makes the Perez factor tend to 1.
    float cos_theta = std::max(d.y, 1e-3f);
    float cos_gamma = std::clamp(dot(d, m_sun), -1.0f, 1.0f);
    float gamma = std::acos(cos_gamma);
    float value[3];
    for (int k = 0; k < 3; ++k)
        value[k] = m_zenith[k] * perez(k, cos_theta, gamma, cos_gamma) / m_perez_zenith[k];
    return xyY_to_rgb(value[1], value[2], value[0]);
}

Film PreethamSky::bake(int width, int height) const {
    Film map(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            map.at(x, y) = radiance(latlong_direction(Point2f((x + 0.5f) / width,
                                                              (y + 0.5f) / height)));
    return map;
}

Color PreethamSky::sun_radiance() const {
    if (!sun_up()) return Color(0);
    // Kasten's relative optical air mass.
    float theta_deg = m_theta_sun * 180 / kPi;
    float m = 1 / (std::cos(m_theta_sun) + 0.15f * std::pow(93.885f - theta_deg, -1.253f));
    // Rayleigh scattering (0.008735 lambda^-4.08, lambda in micrometres) and aerosols
    // (Angstrom's beta lambda^-alpha with beta = 0.04608 T - 0.04586, alpha = 1.3).
    float beta = 0.04608f * m_turbidity - 0.04586f;
    auto transmittance = [&](float lambda) {
        float rayleigh = 0.008735f * std::pow(lambda, -4.08f);
        float aerosol = beta * std::pow(lambda, -1.3f);
        return std::exp(-(rayleigh + aerosol) * m);
    };
    Color t(transmittance(0.680f), transmittance(0.550f), transmittance(0.440f));
    // Outside the atmosphere the sun is taken as white: the atmosphere gives it its colour.
    return t * extraterrestrial_sun_luminance();
}

}  // namespace lucent
