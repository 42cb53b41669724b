// SPDX-License-Identifier: MIT
// Sizes as --max-memory takes them, and the check against the limit.
#include "lucent/core/memory_budget.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace lucent {
namespace {

TEST(MemoryBudget, ParsesSizesInPowersOf1024) {
    EXPECT_EQ(parse_byte_size("100000"), 100000u);
    EXPECT_EQ(parse_byte_size("512M"), 512ull << 20);
    EXPECT_EQ(parse_byte_size("4G"), 4ull << 30);
    EXPECT_EQ(parse_byte_size("4gb"), 4ull << 30);
    EXPECT_EQ(parse_byte_size("1.5GiB"), 3ull << 29);
    EXPECT_EQ(parse_byte_size("2T"), 2ull << 40);
    for (const char* bad : {"", "M", "4X", "-1G", "0", "nanG", "1e30T", "4 G"})
        EXPECT_THROW(parse_byte_size(bad), std::invalid_argument) << bad;
}

TEST(MemoryBudget, FormatsSizesForPeople) {
    EXPECT_EQ(format_bytes(512), "512 bytes");
    EXPECT_EQ(format_bytes(3ull << 29), "1.5 GiB");
    EXPECT_EQ(format_bytes(223ull << 30), "223 GiB");
}

TEST(MemoryBudget, AnEstimateAboveTheLimitIsAnErrorNamingBoth) {
    set_memory_limit(8ull << 30);
    EXPECT_NO_THROW(check_memory(SourceLoc{"s.yaml", 3, 0}, "the film", 8ull << 30));
    try {
        check_memory(SourceLoc{"s.yaml", 3, 0}, "the film of 4x4 pixels", 9ull << 30);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.loc().line, 3);
        EXPECT_EQ(e.message(), "the film of 4x4 pixels needs 9.0 GiB, more than --max-memory 8.0 GiB");
    }
}

TEST(MemoryBudget, TheDefaultLimitIsTheMemoryAvailable) {
    set_memory_limit(0);
    EXPECT_GT(available_memory(), 0u);  // Linux: /proc/meminfo has MemAvailable
    try {
        check_memory(SourceLoc{"s.yaml", 0, 0}, "the BVH", uint64_t(1) << 62);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.message().rfind("the BVH needs 4.0 EiB, more than the ", 0), 0u) << e.message();
        EXPECT_NE(e.message().find(" of memory available (see --max-memory)"), std::string::npos)
            << e.message();
    }
}

}  // namespace
}  // namespace lucent
