// SPDX-License-Identifier: MIT
// Ctrl-C during a render: the first SIGINT or SIGTERM asks the render to stop at the end of its
// pass (to write what is done and a checkpoint); a second one ends the process at once.
#pragma once

namespace lucent {

/// Installs the handlers for its lifetime and restores the previous ones after.
class InterruptGuard {
public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

    /// True once a signal has arrived while the guard stood.
    bool requested() const;
    /// Whether the last guard saw a signal (still true after it is gone).
    static bool last_requested();
};

}  // namespace lucent
