// SPDX-License-Identifier: Apache-2.0
// The man page and the shell completions, written from the command-line definition itself
// (build_cli), so they list exactly the subcommands and options the program takes, and the
// values an option takes from the registries (planning/listings.hpp's option_choices).
#pragma once

#include <string>

namespace asmplan {

std::string man_page();         // cli_docs.cpp
std::string bash_completion();  // completion.cpp
std::string zsh_completion();   // completion.cpp
std::string fish_completion();  // completion.cpp

}  // namespace asmplan
