// The command line as a library function, so tests run it in-process.
// Exit codes: 0 ok, 1 no feasible plan, 2 bad input or usage.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace asmplan {

inline constexpr int exit_ok = 0;
inline constexpr int exit_no_plan = 1;
inline constexpr int exit_bad_input = 2;

// `terminal`: stderr is a terminal, so progress may be drawn there.
int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, bool terminal = false);

}  // namespace asmplan
