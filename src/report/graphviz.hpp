// SPDX-License-Identifier: Apache-2.0
// Graphviz, run as a program with an argument vector (posix_spawn, no shell), the DOT text on
// its standard input and the SVG read from its standard output: no temporary file, no command
// line built from text.
#pragma once

#include <optional>
#include <string>

namespace asmplan {

// The `dot` program on PATH, if any (searched here, not by a shell).
std::optional<std::string> find_graphviz();

// Throws IoError when `dot` is missing, fails or takes longer than `seconds`.
std::string run_graphviz(const std::string& dot, double seconds = 60);

// A string as the inside of a DOT quoted string: quotes and backslashes escaped, line breaks and
// other control characters replaced, so a part name cannot end the string or add attributes.
std::string dot_quoted(const std::string& text);

}  // namespace asmplan
