// SPDX-License-Identifier: Apache-2.0
#include "report/graphviz.hpp"

#include <fmt/format.h>

#include "util/errors.hpp"
#include "util/program.hpp"

namespace asmplan {

std::optional<std::string> find_graphviz() { return find_program("dot"); }

std::string dot_quoted(const std::string& text) {
    std::string out;
    for (unsigned char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
        } else if (c < 0x20 || c == 0x7f) {
            out += ' ';
        } else {
            out += static_cast<char>(c);
        }
    }
    return out;
}

std::string run_graphviz(const std::string& dot, double seconds) {
    const auto program = find_graphviz();
    if (!program) throw IoError("graphviz `dot` is not installed (Debian package graphviz)");
    ProgramRun run;
    run.argv = {*program, "-Tsvg"};
    run.input = dot;
    run.seconds = seconds;
    const ProgramOutcome outcome = run_program(run);
    if (outcome.timed_out) throw IoError(fmt::format("graphviz `dot` took longer than {} s", seconds));
    if (outcome.exit_code != 0) throw IoError("graphviz `dot` failed on the generated graph");
    return outcome.output;
}

}  // namespace asmplan
