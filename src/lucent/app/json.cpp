// SPDX-License-Identifier: MIT
#include "lucent/app/json.h"

#include <charconv>
#include <cmath>

namespace lucent {

Json json_float(float v) {
    if (!std::isfinite(v)) return nullptr;
    // The float's shortest decimal, read back as the double nearest it, prints as that decimal.
    char text[32];
    auto end = std::to_chars(text, text + sizeof text, v).ptr;
    double d = 0;
    std::from_chars(text, end, d);
    return d;
}

Json json_rounded(double v, int decimals) {
    if (!std::isfinite(v)) return nullptr;
    const double scale = std::pow(10.0, decimals);
    return std::round(v * scale) / scale;
}

std::string json_text(const Json& j) {
    return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string json_line(const Json& j) {
    return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace lucent
