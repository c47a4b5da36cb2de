// SPDX-License-Identifier: Apache-2.0
// Ctrl-C during a search: the first press stops the search promptly (every solver polls the
// flag through StopCondition::stop_now), the command prints the best found so far and exits
// with 130, as a shell reports a program ended by SIGINT; a second press ends the program at
// once. Outside such a scope SIGINT keeps its usual meaning.
#pragma once

#include <atomic>
#include <csignal>

namespace asmplan::cli {

inline constexpr int exit_interrupted = 130;

class InterruptScope {
public:
    InterruptScope();
    ~InterruptScope();
    InterruptScope(const InterruptScope&) = delete;
    InterruptScope& operator=(const InterruptScope&) = delete;

    /// The flag a StopCondition polls.
    const std::atomic<bool>* flag() const;
    bool interrupted() const;

private:
    struct sigaction previous_ {};
};

}  // namespace asmplan::cli
