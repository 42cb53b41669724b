// SPDX-License-Identifier: MIT
// The program's JSON documents (render statistics, compare's figures, explain's ray tree, the
// viewer's status), made with nlohmann-json: its escaping and number printing, not ours.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace lucent {

/// Keys stay in the order they are set, so that a document reads as its writer laid it out.
using Json = nlohmann::ordered_json;

/// A float as the shortest decimal that reads back as that float (0.1f as 0.1, where the double
/// it converts to would print as 0.10000000149011612); null where it is not finite.
Json json_float(float v);

/// A duration or rate rounded to `decimals` places (6 for seconds: microseconds), so that a
/// report does not print the clock's noise; null where it is not finite.
Json json_rounded(double v, int decimals);

/// The document with two-space indents and a final newline. Bytes that are not UTF-8 (a file
/// name in another encoding) become U+FFFD instead of an exception.
std::string json_text(const Json& j);

/// The document on one line, with no newline: an event of a server-sent stream.
std::string json_line(const Json& j);

}  // namespace lucent
