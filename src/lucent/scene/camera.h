// SPDX-License-Identifier: MIT
// The camera: eye rays through a view plane, from a pinhole or a thin lens, during a shutter.
#pragma once

#include "lucent/core/ray.h"
#include "lucent/render/film.h"

namespace lucent {

/// What a sensor does to radiance on the way to the image: the exposure scale and, with
/// vignetting, cos^4 of the angle off the axis for a view plane of half extents (half_w, half_h)
/// at distance 1. Apart from the camera, so that `lucent merge` can apply it from a part's header.
struct SensorResponse {
    float scale = 1;
    bool vignetting = false;
    float half_w = 1, half_h = 1;
    int width = 1, height = 1;

    bool is_identity() const { return scale == 1 && !vignetting; }
    /// The factor at image position (x, y), pixels.
    float at(float x, float y) const;
};

/// Applies the response to a developed image, pixel centre by pixel centre.
void expose(const SensorResponse& response, Film& image);

/// The image the sums develop into, as the sensor responds: what every output is made from.
Film develop(const SampleFilm& sums, const SensorResponse& response);

/// A pinhole or thin-lens camera. The field of view spans the image's shorter side (pbrt's
/// convention), so square images see the same angle both ways and pixels stay square for any
/// aspect ratio.
class Camera {
public:
    Camera() = default;
    /// from/at/up as in NFF's `v` block; up need not be perpendicular to at - from.
    Camera(const Point3f& from, const Point3f& at, const Vector3f& up, float fov_degrees,
           float hither, int width, int height);

    /// Makes it a thin lens of the given aperture radius, sharp at focus_distance along the
    /// view direction (world units); radius 0 is the pinhole.
    void set_lens(float aperture_radius, float focus_distance);
    /// Rays carry times uniformly in [open, close]; equal values freeze time.
    void set_shutter(float open, float close);
    /// Makes it a physical camera: the image is scaled by the saturation-based exposure
    /// 1 / (1.2 * 2^EV100) with EV100 = log2(N^2 / t * 100 / S) (ISO 12232; Lagarde and de
    /// Rousiers, "Moving Frostbite to PBR", 2014), so radiance in cd/m^2 comes out as a
    /// photograph's exposure: doubling t or S, or halving N^2, adds one stop.
    void set_photographic_exposure(float iso, float seconds, float f_number);
    /// Natural vignetting: the image darkens by cos^4 of the angle off the view axis.
    void set_vignetting(bool on) { m_vignetting = on; }

    /// The pinhole ray through image position (x, y) in pixels; (0, 0) is the top-left corner and
    /// (x + 0.5, y + 0.5) is the centre of pixel (x, y).
    Ray generate_ray(float x, float y) const;
    /// The ray through image position `film` (pixels) from the lens point chosen by `lens` and at
    /// the shutter time chosen by `u_time` (both uniform in [0, 1)).
    Ray generate_ray(Point2f film, Point2f lens, float u_time) const;
    /// The rays of generate_ray(film, lens, 0) through the centres of pixels x0 .. x0 + n - 1 of
    /// row y (n at most kCentreRays), bit for bit; false, with nothing written, where the camera
    /// has a lens or a shutter, whose rays need samples. Sixteen are made at once where the
    /// build has AVX-512: one ray at a time, the chain of two divisions, a square root and the
    /// normalising division was most of the time of an eye ray that misses the scene.
    bool generate_centre_rays(int x0, int y, int n, Ray* rays) const;
    static constexpr int kCentreRays = 16;

    int width() const { return m_width; }
    int height() const { return m_height; }
    const Point3f& eye() const { return m_eye; }
    /// The view basis: the viewing direction, the image's right and up directions (unit).
    const Vector3f& forward() const { return m_forward; }
    const Vector3f& right() const { return m_right; }
    const Vector3f& up() const { return m_up; }
    float aperture_radius() const { return m_aperture; }
    float focus_distance() const { return m_focus; }
    bool has_lens() const { return m_aperture > 0; }
    bool has_shutter() const { return m_shutter_close > m_shutter_open; }
    /// Width of one pixel on the view plane at distance 1 along the view direction.
    float pixel_size() const { return 2 * m_half_w / m_width; }
    /// Half the field of view across the shorter side, radians.
    float half_fov() const;
    bool is_physical() const { return m_physical; }
    float ev100() const { return m_ev100; }
    /// The factor radiance is scaled by on the way to the image (1 unless physical).
    float exposure_scale() const { return m_exposure_scale; }
    bool vignetting() const { return m_vignetting; }
    /// What the sensor makes of radiance at image position (x, y), pixels: the exposure scale,
    /// times cos^4 off the axis when vignetting.
    float response(float x, float y) const { return sensor().at(x, y); }
    SensorResponse sensor() const {
        return {m_exposure_scale, m_vignetting, m_half_w, m_half_h, m_width, m_height};
    }

private:
    Point3f m_eye;
    Vector3f m_forward, m_right, m_up;  ///< w, u, v of the view basis (u = w x up).
    float m_half_w = 1, m_half_h = 1;   ///< Half extent of the view plane at distance 1.
    float m_hither = 0;
    float m_aperture = 0, m_focus = 1;
    float m_shutter_open = 0, m_shutter_close = 0;
    int m_width = 1, m_height = 1;
    bool m_physical = false, m_vignetting = false;
    float m_ev100 = 0, m_exposure_scale = 1;
};


}  // namespace lucent
