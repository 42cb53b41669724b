// SPDX-License-Identifier: MIT
// Async-signal-safe: the handler only counts, and calls _exit on the second signal.
#include "lucent/app/interrupt.h"

#include <unistd.h>

#include <csignal>

namespace lucent {
namespace {

volatile std::sig_atomic_t g_signals = 0;
struct sigaction g_old_int, g_old_term;

extern "C" void on_signal(int) {
    if (g_signals >= 1) {
        // The second signal: the user means it. Outputs are renamed into place whole, so the
        // files already written stay intact; a temporary file may be left beside them.
        static const char message[] = "\nlucent: stopped at once\n";
        ssize_t ignored = ::write(STDERR_FILENO, message, sizeof message - 1);
        (void)ignored;
        ::_exit(130);
    }
    g_signals = 1;
    static const char message[] =
        "\nlucent: stopping at the end of this pass (Ctrl-C again to stop at once)\n";
    ssize_t ignored = ::write(STDERR_FILENO, message, sizeof message - 1);
    (void)ignored;
}

}  // namespace

InterruptGuard::InterruptGuard() {
    g_signals = 0;
    struct sigaction action = {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &g_old_int);
    sigaction(SIGTERM, &action, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
    sigaction(SIGINT, &g_old_int, nullptr);
    sigaction(SIGTERM, &g_old_term, nullptr);
}

bool InterruptGuard::requested() const { return g_signals != 0; }

bool InterruptGuard::last_requested() { return g_signals != 0; }

}  // namespace lucent
