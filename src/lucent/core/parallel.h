// SPDX-License-Identifier: MIT
// A minimal parallel-for over a range of work items, handed out dynamically to worker threads.
#pragma once

#include <functional>

namespace lucent {

/// Number of hardware threads (at least 1).
int hardware_threads();

/// Calls body(item, thread_index) for every item in [0, count) on `threads` threads; items are
/// taken one at a time from a shared counter, so uneven work balances itself. If items throw,
/// every item still runs, and the exception of the lowest one that threw is rethrown here.
void parallel_for(int count, int threads, const std::function<void(int item, int thread)>& body);

}  // namespace lucent
