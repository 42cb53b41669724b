// SPDX-License-Identifier: MIT
// Statistics for tests of Monte Carlo code: the tail of the chi-square distribution.
#pragma once

#include <algorithm>
#include <cmath>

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

}  // namespace lucent::testing
