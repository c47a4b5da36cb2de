// SPDX-License-Identifier: Apache-2.0
// Another program run with an argument vector (posix_spawn, never a shell): text on its standard
// input, its standard output and error read back, a time limit, variables added to its
// environment. Graphviz, GNU parallel and Slurm's commands are run through it, so no command line
// is ever built from text a user gave.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace asmplan {

/// `name` searched on PATH (here, not by a shell); a name with a slash is taken as given when it
/// is an executable regular file.
std::optional<std::string> find_program(const std::string& name);

struct ProgramRun {
    std::vector<std::string> argv;                   ///< argv[0] is the program's path (find_program)
    std::string input;                               ///< written to its standard input, then closed
    double seconds = 60;                             ///< killed (SIGKILL) after this long
    std::map<std::string, std::string> environment;  ///< added to (or replacing in) ours
    std::string working_directory;                   ///< empty: ours
};

struct ProgramOutcome {
    int exit_code = -1;  ///< -1 when a signal ended it or it was killed
    std::string output, error;
    bool timed_out = false;
};

/// Throws IoError when the program cannot be started (naming it and why); a program that runs
/// and fails is an outcome, for the caller to word.
ProgramOutcome run_program(const ProgramRun& run);

}  // namespace asmplan
