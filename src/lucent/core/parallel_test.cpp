// SPDX-License-Identifier: MIT
// parallel_for: every item runs once on any number of threads, and an item's exception reaches
// the caller (the lowest item's, whatever the threads' timing) instead of ending the program.
#include "lucent/core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

namespace lucent {
namespace {

TEST(ParallelFor, RunsEveryItemOnceOnAnyNumberOfThreads) {
    for (int threads : {1, 2, 3, 8}) {
        std::vector<std::atomic<int>> runs(1000);
        parallel_for(1000, threads, [&](int item, int thread) {
            EXPECT_GE(thread, 0);
            EXPECT_LT(thread, threads);
            ++runs[item];
        });
        for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
    }
}

TEST(ParallelFor, RethrowsTheLowestThrowingItemsExceptionAfterRunningEveryItem) {
    for (int threads : {1, 2, 4}) {
        std::atomic<int> ran{0};
        try {
            parallel_for(200, threads, [&](int item, int) {
                ++ran;
                if (item % 50 == 37) throw std::runtime_error("item " + std::to_string(item));
            });
            ADD_FAILURE() << "no exception with " << threads << " threads";
        } catch (const std::runtime_error& e) {
            EXPECT_STREQ(e.what(), "item 37");
        }
        EXPECT_EQ(ran.load(), 200);
    }
}

TEST(ParallelFor, NoItemsRunNothing) {
    bool ran = false;
    parallel_for(0, 4, [&](int, int) { ran = true; });
    EXPECT_FALSE(ran);
}

}  // namespace
}  // namespace lucent
