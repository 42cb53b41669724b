// SPDX-License-Identifier: MIT
// Strict number words through std::from_chars, which neither skips spaces nor stops early.
#include "lucent/io/number_words.h"

#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace lucent {
namespace {

constexpr size_t kShownLength = 40;

std::string_view without_plus(std::string_view word) {
    if (!word.empty() && word[0] == '+') word.remove_prefix(1);
    return word;
}

}  // namespace

WordNumber read_float_word(std::string_view word, double* value, bool as_double) {
    std::string_view digits = without_plus(word);
    double v = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (digits.empty() || end != digits.data() + digits.size() ||
        (ec != std::errc() && ec != std::errc::result_out_of_range))
        return WordNumber::NotANumber;
    if (ec == std::errc::result_out_of_range) {
        // from_chars leaves the value alone; strtod tells overflow (HUGE_VAL) from underflow.
        std::string copy(digits);
        v = std::strtod(copy.c_str(), nullptr);
    }
    if (!std::isfinite(v) || (!as_double && std::fabs(v) > FLT_MAX)) return WordNumber::NotFinite;
    *value = v;
    return WordNumber::Ok;
}

bool read_integer_word(std::string_view word, int64_t* value) {
    std::string_view digits = without_plus(word);
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), *value);
    return !digits.empty() && ec == std::errc() && end == digits.data() + digits.size();
}

std::string shown_word(std::string_view word) {
    std::string out;
    for (char c : word.substr(0, kShownLength)) {
        auto u = static_cast<unsigned char>(c);
        out += (u >= 32 && u < 127) ? std::string(1, c) : fmt::format("\\x{:02x}", u);
    }
    return word.size() > kShownLength ? out + "..." : out;
}

}  // namespace lucent
