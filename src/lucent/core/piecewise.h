// SPDX-License-Identifier: MIT
// Piecewise-constant distributions in 1D and 2D, sampled by inverting their CDFs (pbrt's
// PiecewiseConstant1D/2D): the inversion keeps a sampler's stratification, which an alias table
// would scramble, so an environment map sampled through it stays as well spread as the samples.
#pragma once

#include <vector>

#include "lucent/core/vector.h"

namespace lucent {

/// A density on [0, 1) proportional to the step function f (n equal bins, f >= 0). A function
/// that is zero everywhere is taken as uniform.
class Distribution1D {
public:
    Distribution1D() = default;
    Distribution1D(const float* f, int n);

    /// The point for u in [0, 1), its density and its bin.
    float sample(float u, float* pdf, int* bin) const;
    /// The density at x in [0, 1).
    float pdf(float x) const;
    /// The mean of f over [0, 1) (0 if it was zero everywhere).
    float integral() const { return m_integral; }
    int size() const { return int(m_func.size()); }

private:
    std::vector<float> m_func, m_cdf;  // cdf has size() + 1 entries, from 0 to 1
    float m_integral = 0;
};

/// A density on [0, 1)^2 proportional to f (nu columns by nv rows, row-major): a marginal over
/// the rows, then the row's conditional over its columns.
class Distribution2D {
public:
    Distribution2D() = default;
    Distribution2D(const float* f, int nu, int nv);

    /// The point (u across columns, v across rows) for the random numbers, and its density.
    Point2f sample(Point2f u, float* pdf) const;
    float pdf(Point2f p) const;
    /// The mean of f over the unit square.
    float integral() const { return m_marginal.integral(); }
    bool empty() const { return m_rows.empty(); }

private:
    std::vector<Distribution1D> m_rows;
    Distribution1D m_marginal;
};

}  // namespace lucent
