// SPDX-License-Identifier: MIT
#include "lucent/app/frames.h"

#include <charconv>

#include <fmt/format.h>

namespace lucent {

namespace {

bool whole(const std::string& s, size_t begin, size_t end, int* out) {
    if (begin == end) return false;
    auto r = std::from_chars(s.data() + begin, s.data() + end, *out);
    return r.ec == std::errc() && r.ptr == s.data() + end && *out >= 0;
}

// Where the file name starts: after the last '/'.
size_t name_start(const std::string& path) {
    size_t slash = path.rfind('/');
    return slash == std::string::npos ? 0 : slash + 1;
}

}  // namespace

bool parse_frames(const std::string& text, FrameRange* out) {
    size_t colon = text.find(':');
    FrameRange r;
    if (colon == std::string::npos) {
        if (!whole(text, 0, text.size(), &r.first)) return false;
        r.last = r.first;
    } else if (!whole(text, 0, colon, &r.first) || !whole(text, colon + 1, text.size(), &r.last)) {
        return false;
    }
    if (r.last < r.first) return false;
    *out = r;
    return true;
}

bool has_frame_pattern(const std::string& path) {
    return path.find('#', name_start(path)) != std::string::npos;
}

std::string frame_path(const std::string& pattern, int frame) {
    size_t end = pattern.rfind('#');
    if (end == std::string::npos || end < name_start(pattern)) return pattern;
    size_t begin = end;
    while (begin > 0 && pattern[begin - 1] == '#') --begin;
    int width = int(end - begin + 1);
    return pattern.substr(0, begin) + fmt::format("{:0{}}", frame, width) + pattern.substr(end + 1);
}

}  // namespace lucent
