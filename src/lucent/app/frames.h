// SPDX-License-Identifier: MIT
// Frames of an animation on the command line: `--frames A:B` and the `####` in an output's name
// that each frame's number replaces, as Blender and most render managers write it.
#pragma once

#include <string>

namespace lucent {

struct FrameRange {
    int first = 1, last = 1;
    int count() const { return last - first + 1; }
};

/// Reads "A:B" or "A" (whole numbers, 0 <= A <= B); false if the text is not one.
bool parse_frames(const std::string& text, FrameRange* out);

/// Whether the file name (not its folders) has a run of '#'.
bool has_frame_pattern(const std::string& path);

/// The path with the file name's last run of '#' replaced by the frame's number, zero-padded to
/// the run's length (out.####.png, frame 7: out.0007.png); a path without one is returned as is.
std::string frame_path(const std::string& pattern, int frame);

}  // namespace lucent
