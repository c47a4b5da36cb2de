// SPDX-License-Identifier: Apache-2.0
// `asmplan serve`: the planner in a browser, for products in a database (docs/serve.md).
//
// One page (data/web/serve.html) picks a product, an algorithm and an objective and runs the
// solve as a job with a live progress bar; each finished job is saved as a plan in the
// database, its report is shown, and saved plans are compared side by side. /api/check and
// /api/plan give what `check --json` and `plan --json` give (planning/planner.hpp's to_json). The JSON API the
// page uses is the server's whole surface; every request is validated and a bad one gets a
// 4xx status with {"error": message}. It listens on 127.0.0.1 unless told otherwise, and stops
// cleanly on SIGINT or SIGTERM: running jobs are stopped, their threads joined.
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include "planning/defaults.hpp"

namespace asmplan {

struct ServeOptions {
    std::string db;                 // the product database
    std::string host = "127.0.0.1";
    int port = 8080;                // 0: any free port (the one chosen is printed)
    double max_seconds = serve_max_seconds;  // the longest solve a request may ask for
    int max_jobs = serve_max_jobs;           // solves and plans running at once; more get 503
    // The access token every request must carry (server/request_guards.hpp): read from this
    // file when given; made up and printed when the host is not a loopback address.
    std::string token_file;
};

// Serves until SIGINT or SIGTERM. Prints "serving http://HOST:PORT/" on `out` once listening,
// and on `err` one line per request (address, request line, status, size) and a warning when
// the address is not a loopback one. Returns 0 after a clean stop; throws InputError when the
// database cannot be opened or the address not bound.
int serve(const ServeOptions& options, std::ostream& out, std::ostream& err);

// Whether an address reaches this machine only: 127.0.0.0/8, ::1, localhost.
bool loopback_host(const std::string& host);

}  // namespace asmplan
