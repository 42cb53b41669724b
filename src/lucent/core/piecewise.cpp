// SPDX-License-Identifier: MIT
// CDF inversion of step functions, in 1D and as marginal and conditionals in 2D.
#include "lucent/core/piecewise.h"

#include <algorithm>
#include <cmath>

namespace lucent {

namespace {
constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;
}

Distribution1D::Distribution1D(const float* f, int n) : m_func(f, f + n), m_cdf(size_t(n) + 1) {
    // Sums in double: a 512-bin row of very different values must still end exactly at 1.
    double sum = 0;
    std::vector<double> cdf(size_t(n) + 1, 0.0);
    for (int i = 0; i < n; ++i) {
        sum += std::max(0.0f, m_func[i]);
        cdf[i + 1] = sum;
    }
    m_integral = float(sum / n);
    for (int i = 0; i <= n; ++i)
        m_cdf[i] = sum > 0 ? float(cdf[i] / sum) : float(i) / float(n);
    if (!(sum > 0)) std::fill(m_func.begin(), m_func.end(), 1.0f);
    for (float& v : m_func) v = std::max(0.0f, v);
    m_cdf[n] = 1;
}

float Distribution1D::sample(float u, float* pdf, int* bin) const {
    const int n = size();
    // The bin with cdf[i] <= u < cdf[i + 1]: never one of zero width.
    int i = int(std::upper_bound(m_cdf.begin(), m_cdf.end(), u) - m_cdf.begin()) - 1;
    i = std::clamp(i, 0, n - 1);
    float width = m_cdf[i + 1] - m_cdf[i];
    float du = width > 0 ? (u - m_cdf[i]) / width : 0.5f;
    if (pdf) *pdf = width * float(n);
    if (bin) *bin = i;
    return std::min((float(i) + std::clamp(du, 0.0f, 1.0f)) / float(n), kOneMinusEpsilon);
}

float Distribution1D::pdf(float x) const {
    const int n = size();
    int i = std::clamp(int(x * float(n)), 0, n - 1);
    return (m_cdf[i + 1] - m_cdf[i]) * float(n);
}

Distribution2D::Distribution2D(const float* f, int nu, int nv) {
    m_rows.reserve(nv);
    std::vector<float> row_means(nv);
    for (int v = 0; v < nv; ++v) {
        m_rows.emplace_back(f + size_t(v) * nu, nu);
        row_means[v] = m_rows.back().integral();
    }
    m_marginal = Distribution1D(row_means.data(), nv);
}

Point2f Distribution2D::sample(Point2f u, float* pdf) const {
    float pdf_v = 0, pdf_u = 0;
    int row = 0;
    float v = m_marginal.sample(u.y, &pdf_v, &row);
    float x = m_rows[row].sample(u.x, &pdf_u, nullptr);
    if (pdf) *pdf = pdf_u * pdf_v;
    return {x, v};
}

float Distribution2D::pdf(Point2f p) const {
    int row = std::clamp(int(p.y * float(m_rows.size())), 0, int(m_rows.size()) - 1);
    return m_marginal.pdf(p.y) * m_rows[row].pdf(p.x);
}

}  // namespace lucent
