// SPDX-License-Identifier: MIT
// Dynamic scheduling of work items over std::thread workers.
#include "lucent/core/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace lucent {

int hardware_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

void parallel_for(int count, int threads, const std::function<void(int, int)>& body) {
    threads = std::max(1, std::min(threads, count));
    // An exception leaving a thread would end the program: each worker catches what its items
    // throw, and the caller gets that of the lowest item, after every thread has finished (all
    // items still run, on one thread too, so what happens does not depend on the threads).
    std::atomic<int> next{0};
    std::mutex failure_mutex;
    std::exception_ptr failure;
    int failed_item = count;
    auto worker = [&](int thread) {
        for (int item = next++; item < count; item = next++) {
            try {
                body(item, thread);
            } catch (...) {
                std::lock_guard<std::mutex> lock(failure_mutex);
                if (item < failed_item) {
                    failed_item = item;
                    failure = std::current_exception();
                }
            }
        }
    };
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
    worker(0);
    for (auto& th : pool) th.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace lucent
