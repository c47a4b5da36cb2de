// SPDX-License-Identifier: Apache-2.0
// The command line built once without running anything, for what is written from its
// definition: the man page and the shell completions (cli_docs.cpp, completion.cpp).
#pragma once

#include <CLI/CLI.hpp>

#include <sstream>

#include "cli/cli.hpp"
#include "cli/common.hpp"

namespace asmplan::cli {

struct Definition {
    std::ostringstream out, err;
    CommandTable table;
    Context context{out, err};
    CLI::App app{"asmplan: robotic assembly planning — tools, sequences, robot programs"};
    Definition() { build_cli(app, table, context); }
};

// Every subcommand, nested ones included, in the order of `asmplan --help`.
inline std::vector<const CLI::App*> subcommands_of(const CLI::App& app) {
    return app.get_subcommands([](const CLI::App*) { return true; });
}

// The value type CLI11 shows ("INT:INT in [0 - 65535]") as a man page or completion shows it:
// the type alone ("INT"); the range goes to the description.
inline std::string plain_type_name(const CLI::Option* option, std::string* range = nullptr) {
    std::string type = option->get_type_name();
    const std::size_t colon = type.find(':');
    const std::size_t bracket = type.find(" in [");
    if (range && bracket != std::string::npos) {
        std::string limits = type.substr(bracket + 5);
        if (!limits.empty() && limits.back() == ']') limits.pop_back();
        const std::size_t dash = limits.find(" - ");
        *range = dash == std::string::npos ? limits : limits.substr(0, dash) + " to " + limits.substr(dash + 3);
    }
    if (colon != std::string::npos) type = type.substr(0, colon);
    else if (bracket != std::string::npos) type = type.substr(0, bracket);
    return type.empty() ? "VALUE" : type;
}

}  // namespace asmplan::cli
