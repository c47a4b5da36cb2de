// SPDX-License-Identifier: Apache-2.0
// Work that may fault, run away or exhaust memory, done in a child process (fork, no exec, no
// shell) so that the caller never continues in a state such a fault left: the child sends its
// answer back through a pipe and ends with _exit; a child that dies, or outlives its time, is a
// failure the caller reports, never a crash of the caller. Used by the STEP reader, where a
// corrupt file can make OpenCASCADE dereference a null handle.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

namespace asmplan {

struct ChildLimits {
    double seconds = 600;
    // The child's address space (RLIMIT_AS), the caller's mappings included. Not applied in a
    // build with AddressSanitizer or ThreadSanitizer, whose shadow memory is terabytes of it.
    std::uint64_t memory_bytes = std::uint64_t{4} << 30;
    // Looked at every 50 ms while the child runs: once true, the child is killed and the call
    // throws IoError saying it was interrupted (Python's Ctrl-C, which reaches only the caller
    // when the signal is sent to it alone).
    const std::atomic<bool>* stop = nullptr;
};

struct ChildOutcome {
    bool answered = false;
    std::string answer;   ///< what `work` returned, when answered
    std::string failure;  ///< otherwise: "was ended by SIGSEGV (a fault)", "ran past its 10 s" ...
};

/// Runs `work` in a child process within `limits`. An InputError it throws is thrown again here
/// with its class (ParseError, ValidationError, IoError, UsageError) and message; any other
/// exception, a signal, a non-zero exit or the time limit is a failure in the outcome. A
/// SIGINT or SIGTERM that ends the child (Ctrl-C reaches the whole process group) is an IoError
/// naming `what` (the file being read) saying it was interrupted. Throws IoError when no child
/// can be started.
ChildOutcome run_in_child(const std::function<std::string()>& work, const ChildLimits& limits, const std::string& what);

/// Whether run_in_child can hold the child's memory to its limit in this build.
bool child_memory_limit_applies();

}  // namespace asmplan
