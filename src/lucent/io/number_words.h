// SPDX-License-Identifier: MIT
// Numbers written as words in text formats (OBJ, PLY), read strictly: the whole word or nothing.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace lucent {

/// What reading a word as a number found.
enum class WordNumber { Ok, NotANumber, NotFinite };

/// Reads the whole word as a decimal float (a leading '+' allowed; underflow gives 0). NotFinite
/// for nan, inf and values beyond the largest float (or double when `as_double`).
WordNumber read_float_word(std::string_view word, double* value, bool as_double = false);

/// Reads the whole word as a decimal integer (a leading '+' allowed) that fits in 64 bits.
bool read_integer_word(std::string_view word, int64_t* value);

/// The word for a message: control bytes escaped, cut after 40 characters.
std::string shown_word(std::string_view word);

}  // namespace lucent
