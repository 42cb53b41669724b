// SPDX-License-Identifier: MIT
// View basis by Gram-Schmidt, the mapping from pixels to the view plane, and the thin lens.
#include "lucent/scene/camera.h"

#include <algorithm>
#include <cmath>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "lucent/core/sampling.h"

namespace lucent {

namespace {

// Image position (pixels, y down) to the view plane at distance 1 (x right, y up), whose half
// extents are half_w and half_h: generate_ray's mapping, which the sensor's response and the
// rows of centre rays repeat operation for operation.
inline float view_x(float x, int width, float half_w) {
    return (2.0f * x / width - 1.0f) * half_w;
}
inline float view_y(float y, int height, float half_h) {
    return (1.0f - 2.0f * y / height) * half_h;
}

}  // namespace

Camera::Camera(const Point3f& from, const Point3f& at, const Vector3f& up, float fov_degrees,
               float hither, int width, int height)
    : m_eye(from), m_hither(hither), m_width(width), m_height(height) {
    m_forward = normalize(at - from);
    m_right = normalize(cross(m_forward, up));
    m_up = cross(m_right, m_forward);
    float half = std::tan(radians(fov_degrees) * 0.5f);
    float shorter = static_cast<float>(std::min(width, height));
    m_half_w = half * width / shorter;
    m_half_h = half * height / shorter;
}

void Camera::set_lens(float aperture_radius, float focus_distance) {
    m_aperture = aperture_radius;
    m_focus = focus_distance;
}

void Camera::set_shutter(float open, float close) {
    m_shutter_open = open;
    m_shutter_close = close;
}

void Camera::set_photographic_exposure(float iso, float seconds, float f_number) {
    m_physical = true;
    m_ev100 = std::log2(f_number * f_number / seconds * 100 / iso);
    m_exposure_scale = 1 / (1.2f * std::exp2(m_ev100));
}

float Camera::half_fov() const {
    return std::atan(std::min(m_half_w, m_half_h));
}

float SensorResponse::at(float x, float y) const {
    if (!vignetting) return scale;
    float sx = view_x(x, width, half_w), sy = view_y(y, height, half_h);
    // cos of the angle off the axis is 1 / |(1, sx, sy)|.
    float inv = 1 / (1 + sx * sx + sy * sy);
    return scale * inv * inv;
}

void expose(const SensorResponse& response, Film& image) {
    if (response.is_identity()) return;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            image.at(x, y) = image.at(x, y) * response.at(x + 0.5f, y + 0.5f);
}

Film develop(const SampleFilm& sums, const SensorResponse& response) {
    Film image = sums.develop();
    expose(response, image);
    return image;
}

Ray Camera::generate_ray(float x, float y) const {
    float sx = view_x(x, m_width, m_half_w), sy = view_y(y, m_height, m_half_h);
    Vector3f d = m_forward + m_right * sx + m_up * sy;
    float len = length(d);
    // The hither plane is perpendicular to the view direction, so along d it lies at hither*len.
    return Ray{m_eye, d / len, m_hither * len, kInfinity, m_shutter_open};
}

bool Camera::generate_centre_rays(int x0, int y, int n, Ray* rays) const {
    if (has_lens() || has_shutter()) return false;
    n = std::clamp(n, 0, kCentreRays);
#if defined(__AVX512F__)
    static_assert(kCentreRays == 16, "one AVX-512 register of floats");
    // generate_ray's operations lane by lane, in its order (no fused multiply-adds: the build
    // has -ffp-contract=off, and these intrinsics round each step), so every bit is the same.
    auto splat = [](float v) { return _mm512_set1_ps(v); };
    const __m512 lanes = _mm512_setr_ps(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    // Pixel centres x0 + i + 0.5 are exact in float for any image Lucent makes. view_x, lane
    // by lane:
    const __m512 x = _mm512_add_ps(_mm512_add_ps(splat(float(x0)), lanes), splat(0.5f));
    const __m512 sx =
        _mm512_mul_ps(_mm512_sub_ps(_mm512_div_ps(_mm512_mul_ps(splat(2.0f), x),
                                                  splat(float(m_width))),
                                    splat(1.0f)),
                      splat(m_half_w));
    const float sy = view_y(y + 0.5f, m_height, m_half_h);
    auto axis = [&](float f, float r, float u) {
        return _mm512_add_ps(_mm512_add_ps(splat(f), _mm512_mul_ps(splat(r), sx)),
                             splat(u * sy));
    };
    const __m512 dx = axis(m_forward.x, m_right.x, m_up.x);
    const __m512 dy = axis(m_forward.y, m_right.y, m_up.y);
    const __m512 dz = axis(m_forward.z, m_right.z, m_up.z);
    // The zero-masked square root: GCC 12 warns that the unmasked one reads an uninitialised
    // register.
    const __m512 len = _mm512_maskz_sqrt_ps(0xffff, _mm512_add_ps(
        _mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)), _mm512_mul_ps(dz, dz)));
    const __m512 inv = _mm512_div_ps(splat(1.0f), len);
    alignas(64) float ux[16], uy[16], uz[16], t_min[16];
    _mm512_store_ps(ux, _mm512_mul_ps(dx, inv));
    _mm512_store_ps(uy, _mm512_mul_ps(dy, inv));
    _mm512_store_ps(uz, _mm512_mul_ps(dz, inv));
    _mm512_store_ps(t_min, _mm512_mul_ps(splat(m_hither), len));
    for (int i = 0; i < n; ++i)
        rays[i] = Ray{m_eye, Vector3f(ux[i], uy[i], uz[i]), t_min[i], kInfinity, m_shutter_open};
#else
    for (int i = 0; i < n; ++i) rays[i] = generate_ray(x0 + i + 0.5f, y + 0.5f);
#endif
    return true;
}

Ray Camera::generate_ray(Point2f film, Point2f lens, float u_time) const {
    Ray ray = generate_ray(film.x, film.y);
    if (m_aperture > 0) {
        // Every ray from the lens through the point the pinhole ray reaches on the plane of
        // focus meets there: that plane is sharp, others blur by the circle of confusion.
        float along = dot(ray.d, m_forward);  // cosine to the view axis
        Point3f focus = ray.o + ray.d * (m_focus / along);
        Point2f q = sample_uniform_disk_concentric(lens);
        Point3f o = m_eye + (m_right * q.x + m_up * q.y) * m_aperture;
        Vector3f d = normalize(focus - o);
        ray.o = o;
        ray.d = d;
        ray.t_min = m_hither / dot(d, m_forward);
    }
    if (has_shutter()) ray.time = m_shutter_open + (m_shutter_close - m_shutter_open) * u_time;
    return ray;
}

}  // namespace lucent
