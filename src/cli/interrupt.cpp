// SPDX-License-Identifier: Apache-2.0
#include "cli/interrupt.hpp"

namespace asmplan::cli {

namespace {

// Lock-free, so the handler may set it (static_assert below).
std::atomic<bool> interrupt_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void request_stop(int) {
    interrupt_requested.store(true);
    // The next Ctrl-C is the default one: it ends the program.
    struct sigaction fallback {};
    fallback.sa_handler = SIG_DFL;
    sigemptyset(&fallback.sa_mask);
    ::sigaction(SIGINT, &fallback, nullptr);
}

}  // namespace

InterruptScope::InterruptScope() {
    interrupt_requested.store(false);
    struct sigaction action {};
    action.sa_handler = request_stop;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, &previous_);
}

InterruptScope::~InterruptScope() { ::sigaction(SIGINT, &previous_, nullptr); }

const std::atomic<bool>* InterruptScope::flag() const { return &interrupt_requested; }

bool InterruptScope::interrupted() const { return interrupt_requested.load(); }

}  // namespace asmplan::cli
