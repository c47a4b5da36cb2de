// SPDX-License-Identifier: Apache-2.0
// serve in a build without the HTTP server (cmake -DASMPLAN_WITH_SERVER=OFF): the command is
// there, says why it cannot run, and exits 2.
#include "cli/common.hpp"

#include "util/errors.hpp"

namespace asmplan::cli {

bool server_built() { return false; }

void add_serve_command(CLI::App& app, CommandTable& table, Context&) {
    auto* cmd = app.add_subcommand("serve", "Plan in a web browser (not in this build: cmake -DASMPLAN_WITH_SERVER=OFF)");
    cmd->allow_extras();
    table.add(cmd, []() -> int {
        throw UsageError(
            "this asmplan was built without the HTTP server (cmake -DASMPLAN_WITH_SERVER=OFF); build it with "
            "cpp-httplib (libcpp-httplib-dev) to plan in a browser");
    });
}

}  // namespace asmplan::cli
