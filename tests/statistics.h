// SPDX-License-Identifier: MIT
// Statistics for tests of Monte Carlo code: the tail of the chi-square distribution and
// Pearson's goodness-of-fit test.
#pragma once

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace lucent::testing {

/// The regularised upper incomplete gamma function Q(a, x) (Numerical Recipes: the series below
/// a + 1, Lentz's continued fraction above).
inline double gamma_q(double a, double x) {
    if (x <= 0) return 1;
    double log_prefix = -x + a * std::log(x) - std::lgamma(a);
    if (x < a + 1) {
        double term = 1 / a, sum = term;
        for (int n = 1; n < 10000; ++n) {
            term *= x / (a + n);
            sum += term;
            if (std::fabs(term) < std::fabs(sum) * 1e-15) break;
        }
        return std::max(0.0, 1 - sum * std::exp(log_prefix));
    }
    const double tiny = 1e-300;
    double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
    for (int i = 1; i < 10000; ++i) {
        double an = -i * (i - a);
        b += 2;
        d = an * d + b;
        if (std::fabs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::fabs(c) < tiny) c = tiny;
        d = 1 / d;
        double delta = d * c;
        h *= delta;
        if (std::fabs(delta - 1) < 1e-15) break;
    }
    return std::exp(log_prefix) * h;
}

/// p-value of Pearson's chi-square statistic. Cells expecting fewer than 5 samples are pooled
/// (smallest first, as Nori's chi2test does); a sample in a cell of zero probability fails outright.
inline double chi_square_p_value(const std::vector<double>& observed,
                          const std::vector<double>& expected) {
    std::vector<size_t> order(expected.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return expected[a] < expected[b]; });
    double chi2 = 0, pooled_observed = 0, pooled_expected = 0;
    int cells = 0;
    for (size_t i : order) {
        if (expected[i] <= 0) {
            if (observed[i] > 0) return 0.0;
            continue;
        }
        if (expected[i] < 5 || pooled_expected > 0) {
            pooled_observed += observed[i];
            pooled_expected += expected[i];
            if (pooled_expected >= 5) {
                double diff = pooled_observed - pooled_expected;
                chi2 += diff * diff / pooled_expected;
                ++cells;
                pooled_observed = pooled_expected = 0;
            }
            continue;
        }
        double diff = observed[i] - expected[i];
        chi2 += diff * diff / expected[i];
        ++cells;
    }
    if (pooled_expected > 0) {
        double diff = pooled_observed - pooled_expected;
        chi2 += diff * diff / pooled_expected;
        ++cells;
    }
    if (cells < 2) return 1.0;
    return gamma_q(0.5 * (cells - 1), 0.5 * chi2);
}

}  // namespace lucent::testing
