// SPDX-License-Identifier: MIT
// Checkpoints of a stopped render: the film's sums, every pixel's progress and the passes run,
// with the scene and options they belong to, so that `render --resume` ends with the image an
// uninterrupted render gives, bit for bit.
#pragma once

#include <cstdint>
#include <string>

#include "lucent/render/distribution.h"

namespace lucent {

/// What a checkpoint belongs to: a hash of the scene's bytes and the settings that shape the
/// image, spelled out so that a mismatch can be named.
struct CheckpointKey {
    uint64_t scene_hash = 0;
    std::string options;
};

/// The checkpoint of the render writing `output`: `output` + ".checkpoint".
std::string checkpoint_path(const std::string& output);

/// Writes the state atomically (a temporary file, then a rename), with a checksum of it all.
/// Throws Error if it cannot be written.
void write_checkpoint(const std::string& path, const RenderState& state, const CheckpointKey& key);

/// Reads a checkpoint written for `key` into a state of the given size. Throws Error naming the
/// file if it is missing, truncated or corrupt, or was made for another scene, other options or
/// another image size.
RenderState read_checkpoint(const std::string& path, const CheckpointKey& key, int width,
                            int height);

/// hash_bytes (XXH3) of a file's bytes, read in pieces (a scene may be a big part of the memory).
/// Throws Error naming the file if it cannot be read.
uint64_t hash_file(const std::string& path);

}  // namespace lucent
