// SPDX-License-Identifier: MIT
// Light from infinitely far away in every direction: the background's constant colour, or a
// latitude-longitude HDR map (an image, or a sky baked into one) sampled by importance.
#pragma once

#include <vector>

#include "lucent/core/color.h"
#include "lucent/core/piecewise.h"
#include "lucent/core/vector.h"
#include "lucent/render/film.h"

namespace lucent {

/// The map coordinates (u, v) in [0, 1)^2 of a unit direction: v = theta / pi from straight up
/// (+Y, the map's top row) to straight down; u = 1/2 at -Z (the map's centre column), growing
/// towards +X (so a camera looking along -Z sees the map's middle, the right way round).
Point2f latlong_coordinates(const Vector3f& d);
/// The unit direction of map coordinates (u, v); the inverse of latlong_coordinates.
Vector3f latlong_direction(Point2f uv);

class Environment {
public:
    /// Black: no light from outside the scene.
    Environment() = default;
    /// The same radiance from every direction (the background).
    explicit Environment(const Color& constant) : m_constant(constant) {}
    /// A latitude-longitude map (rows of equal angle, as latlong_coordinates lays them out),
    /// turned by rotation_degrees about +Y (right-handed: 90 brings the map's centre from -Z to
    /// -X) and scaled by intensity.
    Environment(const Film& map, float rotation_degrees, float intensity);

    bool has_map() const { return m_width > 0; }
    bool is_black() const;
    /// The radiance arriving from direction d (unit, pointing away from the scene), bilinearly
    /// filtered between texels.
    Color radiance(const Vector3f& d) const;
    /// A direction towards the environment chosen in proportion to the map's luminance (with
    /// the sin theta of its rows), its radiance and solid-angle density; uniform over the sphere
    /// for a constant. False if the density is 0.
    bool sample(Point2f u, Vector3f* wi, Color* L, float* pdf) const;
    /// The solid-angle density with which sample() picks the unit direction wi.
    float pdf(const Vector3f& wi) const;
    /// The integral of the radiance's luminance over the sphere of directions.
    float luminance_integral() const;
    int width() const { return m_width; }
    int height() const { return m_height; }

private:
    Vector3f to_map(const Vector3f& d) const;
    Vector3f from_map(const Vector3f& d) const;
    Color texel(int x, int y) const { return m_texels[size_t(y) * m_width + x]; }

    Color m_constant;
    std::vector<Color> m_texels;  // scaled by the intensity
    int m_width = 0, m_height = 0;
    float m_cos = 1, m_sin = 0;  // the rotation about +Y
    Distribution2D m_distribution;
};

}  // namespace lucent
