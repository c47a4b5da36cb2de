// SPDX-License-Identifier: Apache-2.0
// serve: the planner in a browser (server/server.hpp, docs/serve.md).
#include "cli/common.hpp"

#include <memory>

#include "util/errors.hpp"
#include "server/server.hpp"

namespace asmplan::cli {

bool server_built() { return true; }

void add_serve_command(CLI::App& app, CommandTable& table, Context& context) {
    auto a = std::make_shared<ServeOptions>();
    auto* cmd = app.add_subcommand("serve", "Plan in a web browser: pick a product of a database, run a solve, compare saved plans");
    cmd->add_option("--db", a->db, "the product database (`asmplan db init`, `db import`)")->required();
    cmd->add_option("--host", a->host, "address to listen on; anything but 127.0.0.1 or ::1 opens the planner to the network")
        ->capture_default_str();
    cmd->add_option("--port", a->port, "TCP port; 0 picks a free one (printed)")->capture_default_str()->check(CLI::Range(0, 65535));
    cmd->add_option("--max-seconds", a->max_seconds, "the longest solve a request may ask for")
        ->capture_default_str()
        ->check(CLI::Range(0.01, 3600.0));
    cmd->add_option("--max-jobs", a->max_jobs, "solves running at once; a further request gets 503")
        ->capture_default_str()
        ->check(CLI::Range(1, 64));
    cmd->add_option("--token-file", a->token_file,
                    "a file whose first line is the access token every request must carry; without it, a host that is not "
                    "loopback gets a random token, printed at the start");
    cmd->footer("Stops on Ctrl-C (SIGINT) or SIGTERM.\nExample: asmplan serve --db build/asmplan.db --port 8080, then open http://127.0.0.1:8080/");
    table.add(cmd, [a, &context] { return serve(*a, context.out, context.err); });
}

}  // namespace asmplan::cli
