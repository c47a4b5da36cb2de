// SPDX-License-Identifier: Apache-2.0
// The man page and the bash completion, written from the command-line definition itself
// (build_cli), so they list exactly the subcommands and options the program takes.
#pragma once

#include <string>

namespace asmplan {

std::string man_page();
std::string bash_completion();

}  // namespace asmplan
