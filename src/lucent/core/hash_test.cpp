// SPDX-License-Identifier: MIT
// hash_bytes is XXH3 (the reference's published value), and StreamHash agrees with it however
// the bytes are cut.
#include "lucent/core/hash.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

namespace lucent {
namespace {

TEST(Hash, IsXxh3) {
    // XXH3_64bits of no bytes, seed 0, as xxHash's documentation and test suite give it.
    EXPECT_EQ(hash_bytes(nullptr, 0), 0x2D06800538D394C2ull);
    StreamHash empty;
    EXPECT_EQ(empty.value(), 0x2D06800538D394C2ull);
}

TEST(Hash, PiecesGiveTheHashOfTheWhole) {
    std::string bytes;
    for (int i = 0; i < 100000; ++i) bytes.push_back(static_cast<char>((i * 131) % 251));
    const uint64_t whole = hash_bytes(bytes.data(), bytes.size());
    for (size_t piece : {size_t(1), size_t(7), size_t(64), size_t(1000), size_t(65536)}) {
        StreamHash h;
        for (size_t at = 0; at < bytes.size(); at += piece)
            h.add(bytes.data() + at, std::min(piece, bytes.size() - at));
        EXPECT_EQ(h.value(), whole) << "pieces of " << piece;
    }
    // Lengths on both sides of XXH3's internal cut-offs (16, 128, 240 bytes) all differ.
    std::set<uint64_t> seen;
    for (size_t n : {0, 1, 15, 16, 17, 128, 129, 240, 241, 1024})
        EXPECT_TRUE(seen.insert(hash_bytes(bytes.data(), n)).second) << n << " bytes";
}

}  // namespace
}  // namespace lucent
