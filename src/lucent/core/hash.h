// SPDX-License-Identifier: MIT
// 64-bit hashes of bytes (xxHash's XXH3): images, scene files, checkpoints' checksums.
#pragma once

#include <cstddef>
#include <cstdint>

namespace lucent {

/// XXH3 of size bytes: the same value on every machine and instruction set.
uint64_t hash_bytes(const void* data, size_t size);

/// XXH3 of bytes given in pieces: equal to hash_bytes of the pieces joined.
class StreamHash {
public:
    StreamHash();
    StreamHash(const StreamHash&) = delete;
    StreamHash& operator=(const StreamHash&) = delete;

    void add(const void* data, size_t size);
    uint64_t value() const;

private:
    alignas(64) unsigned char m_state[640];  // XXH3_state_t, opaque here
};

}  // namespace lucent
