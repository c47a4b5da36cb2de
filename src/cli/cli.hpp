// SPDX-License-Identifier: Apache-2.0
// The command line as a library function, so tests run it in-process.
// Exit codes: 0 ok, 1 no feasible plan, 2 bad input or usage.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace asmplan {

inline constexpr int exit_ok = 0;
inline constexpr int exit_no_plan = 1;
inline constexpr int exit_bad_input = 2;

// `terminal`: stderr is a terminal, so progress may be drawn there.
int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, bool terminal = false);

// "asmplan VERSION" and where the rules and data are found.
std::string version_text();

namespace cli {
class CommandTable;
struct Context;
}  // namespace cli

// The whole command-line definition, for run_cli and for the man page and completion writers.
void build_cli(CLI::App& app, cli::CommandTable& table, cli::Context& context);

}  // namespace asmplan
