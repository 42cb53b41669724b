// SPDX-License-Identifier: MIT
// Daylight from Preetham, Shirley and Smits, "A Practical Analytic Model for Daylight"
// (SIGGRAPH 1999): the clear sky's radiance from the sun's position and the air's turbidity, and
// the sun seen through the same atmosphere.
#pragma once

#include "lucent/core/color.h"
#include "lucent/core/vector.h"
#include "lucent/render/film.h"

namespace lucent {

/// The sun's mean angular radius seen from the Earth, radians (0.2666 degrees).
inline constexpr float kSunAngularRadius = 0.0046531f;

class PreethamSky {
public:
    /// sun: unit direction towards the sun (+Y is up); turbidity T in [1.7, 10] (2 is very
    /// clear, 3 clear, 6 hazy: the paper's fits cover 2 to 6 best).
    PreethamSky(const Vector3f& sun, float turbidity);

    /// The paper's zenith luminance Y_z (its equation A.2 gives kcd/m^2), here in cd/m^2.
    float zenith_luminance() const { return m_zenith[0]; }
    /// The zenith's CIE xy chromaticity.
    float zenith_x() const { return m_zenith[1]; }
    float zenith_y() const { return m_zenith[2]; }
    /// The sky's radiance seen looking along the unit direction d, as linear sRGB (Rec. 709
    /// primaries, D65) whose luminance is in cd/m^2; black below the horizon and when the sun
    /// is down.
    Color radiance(const Vector3f& d) const;
    /// A latitude-longitude map of radiance(), laid out as scene/environment.h reads maps.
    Film bake(int width, int height) const;

    /// The sun's disk: its radiance through the atmosphere along the sun's air mass (Rayleigh
    /// and aerosol extinction at 680, 550 and 440 nm, the paper's appendix A.1), in the same units.
    Color sun_radiance() const;
    bool sun_up() const { return m_sun.y > 0; }
    const Vector3f& sun() const { return m_sun; }

private:
    // Perez et al.'s distribution F(theta, gamma) = (1 + A e^(B / cos theta))(1 + C e^(D gamma)
    // + E cos^2 gamma), one set of coefficients each for Y, x and y.
    float perez(int channel, float cos_theta, float gamma, float cos_gamma) const;

    Vector3f m_sun;
    float m_turbidity;
    float m_theta_sun;
    float m_coeffs[3][5];
    float m_zenith[3];       // Y (cd/m^2), x, y
    float m_perez_zenith[3];  // F(0, theta_sun) per channel
};

}  // namespace lucent
