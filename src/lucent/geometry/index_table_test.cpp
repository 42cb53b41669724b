// SPDX-License-Identifier: MIT
// The welding table finds every earlier equal vertex and only those, through collisions and
// growth.
#include "lucent/geometry/index_table.h"

#include <gtest/gtest.h>

#include <vector>

namespace lucent {
namespace {

TEST(IndexTable, FindsEqualValuesThroughCollisionsAndGrowth) {
    std::vector<int> values;
    IndexTable table;
    // A poor hash (eight buckets' worth) makes long probe runs; 1000 values force many grows.
    auto hash_of = [&](uint32_t i) { return uint64_t(values[i] % 8); };
    auto same = [&](uint32_t i, uint32_t j) { return values[i] == values[j]; };
    std::vector<uint32_t> first_index(500, 0xFFFFFFFFu);
    for (int round = 0; round < 2; ++round)
        for (int v = 0; v < 500; ++v) {
            auto candidate = static_cast<uint32_t>(values.size());
            values.push_back(v);
            uint32_t found = table.find_or_insert(candidate, hash_of, same);
            if (round == 0) {
                EXPECT_EQ(found, candidate);
                first_index[v] = found;
            } else {
                EXPECT_EQ(found, first_index[v]) << v;
            }
        }
    EXPECT_EQ(table.size(), 500u);
}

TEST(IndexTable, FloatBitsTellZeroFromMinusZero) {
    const float a[3] = {0.0f, 1.0f, 2.0f}, b[3] = {-0.0f, 1.0f, 2.0f}, c[3] = {0.0f, 1.0f, 2.0f};
    EXPECT_NE(hash_float_bits(a, 3), hash_float_bits(b, 3));
    EXPECT_EQ(hash_float_bits(a, 3), hash_float_bits(c, 3));
    EXPECT_NE(hash_float_bits(a, 3), hash_float_bits(a, 2));
}

}  // namespace
}  // namespace lucent
