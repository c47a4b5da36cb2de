// SPDX-License-Identifier: Apache-2.0
// The command line: global options, the subcommands each area registers (cli/common.hpp), and
// the one place that turns an error into its message and exit code.
#include "cli/cli.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <string_view>

#include "cli/common.hpp"
#include "planning/cad_import.hpp"
#include "util/file.hpp"
#include "util/version.hpp"
#include "util/json_fields.hpp"
#include "util/errors.hpp"
#include "util/data_paths.hpp"
#include "util/terminal_text.hpp"
#include "util/suggest.hpp"

namespace asmplan {

using namespace cli;

std::string version_text() {
    // The optional components this build has (cmake -DASMPLAN_WITH_CAD, -DASMPLAN_WITH_SERVER).
    std::string components = "core, rules, robot";
    if (cad_import_available()) components += ", cad";
    if (server_built()) components += ", server";
    return fmt::format("asmplan {}\ncomponents: {}\nrules: {}\ndata: {}\n", asmplan_version(), components, default_rules_dir(),
                       default_data_dir());
}

void build_cli(CLI::App& app, CommandTable& table, Context& context) {
    app.name("asmplan");
    app.require_subcommand(1);
    // Global options (--quiet) may stand after the subcommand too.
    app.fallthrough();
    app.footer("Exit codes: 0 ok, 1 no feasible plan, 2 bad input or usage.\n"
               "Papers are cited as 'Author Year'; `asmplan algorithms` and docs/references.md list them in full.");
    app.add_flag("--quiet,-q", context.quiet, "no progress output");
    app.set_version_flag("--version", [] { return version_text(); },
                         "print the version and where the rules and data are found, and exit");
    add_check_command(app, table, context);
    add_eval_command(app, table, context);
    add_solve_command(app, table, context);
    add_compare_command(app, table, context);
    add_campaign_command(app, table, context);
    add_select_tools_command(app, table, context);
    add_taskplan_command(app, table, context);
    add_program_command(app, table, context);
    add_plan_command(app, table, context);
    add_report_command(app, table, context);
    add_graph_command(app, table, context);
    add_generate_command(app, table, context);
    add_import_cad_command(app, table, context);
    add_subassemblies_command(app, table, context);
    add_relations_command(app, table, context);
    add_db_command(app, table, context);
    add_algorithms_command(app, table, context);
    add_objectives_command(app, table, context);
    add_serve_command(app, table, context);
}

namespace {

// For each "--word" the parsed subcommand does not know: the nearest option it does.
std::string misspelt_options(const CLI::App& app, const std::vector<std::string>& args) {
    const CLI::App* command = &app;
    while (!command->get_subcommands().empty()) command = command->get_subcommands().back();
    std::vector<std::string> known;
    for (const CLI::App* level = command; level; level = level->get_parent())
        for (const CLI::Option* option : level->get_options())
            for (const std::string& name : option->get_lnames()) known.push_back("--" + name);
    std::string out;
    for (const std::string& arg : args) {
        if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) continue;
        const std::string word = arg.substr(0, arg.find('='));
        if (std::find(known.begin(), known.end(), word) != known.end()) continue;
        if (const auto name = nearest_name(word, known)) out += fmt::format("; '{}': did you mean '{}'?", word, *name);
    }
    return out;
}

// Whether the command that runs was given --json.
bool json_requested(const CLI::App& app) {
    const CLI::App* command = &app;
    while (!command->get_subcommands().empty()) command = command->get_subcommands().back();
    const CLI::Option* option = command->get_option_no_throw("--json");
    return option && option->count() > 0;
}

// "asmplan" and the arguments, each one that a POSIX shell would split or expand in single
// quotes.
std::string quoted_command_line(const std::vector<std::string>& args) {
    std::string out = "asmplan";
    for (const std::string& a : args) {
        const bool plain = !a.empty() && std::all_of(a.begin(), a.end(), [](unsigned char c) {
            return std::isalnum(c) != 0 || std::string_view("_./=:,@%+-").find(static_cast<char>(c)) != std::string_view::npos;
        });
        if (plain) {
            out += " " + a;
            continue;
        }
        out += " '";
        for (char c : a) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
        out += "'";
    }
    return out;
}

}  // namespace

int run_cli(const std::vector<std::string>& args, std::ostream& raw_out, std::ostream& raw_err, bool terminal) {
    // Names and messages come from input files: what reaches a terminal shows their control
    // characters instead of obeying them (util/terminal_text.hpp); the progress bar's carriage
    // returns pass on stderr.
    ControlEscapingStream out(raw_out, false);
    ControlEscapingStream err(raw_err, true);
    CLI::App app{"asmplan: robotic assembly planning — tools, sequences, robot programs"};
    CommandTable table;
    Context context{out, err, terminal};
    context.command_line = quoted_command_line(args);
    build_cli(app, table, context);

    const std::vector<std::string> given = database_option_as_file(args);
    std::vector<std::string> reversed(given.rbegin(), given.rend());
    try {
        app.parse(reversed);
    } catch (const CLI::CallForHelp&) {
        out << app.help();
        return exit_ok;
    } catch (const CLI::CallForVersion& e) {
        out << e.what();
        return exit_ok;
    } catch (const CLI::CallForAllHelp&) {
        out << app.help("", CLI::AppFormatMode::All);
        return exit_ok;
    } catch (const CLI::ParseError& e) {
        std::string message = e.what();
        // A first word that is no subcommand: say so rather than "arguments were not expected".
        if (app.get_subcommands().empty() && !args.empty() && !args.front().empty() && args.front()[0] != '-') {
            std::vector<std::string> names;
            for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
            message = fmt::format("unknown subcommand '{}'{}", args.front(), did_you_mean(args.front(), names));
        } else {
            message += misspelt_options(app, args);
        }
        err << "asmplan: " << message << "\n";
        if (!app.get_subcommands().empty()) err << "Run 'asmplan " << app.get_subcommands().front()->get_name() << " --help' for usage.\n";
        else err << "Run 'asmplan --help' for usage.\n";
        return exit_bad_input;
    }
    const auto* action = table.parsed(app);
    if (!action) {
        err << "asmplan: a subcommand is required\nRun 'asmplan --help' for usage.\n";
        return exit_bad_input;
    }
    // Every file this command reads is recorded, so no output of it can replace an input.
    InputScope inputs;
    // Under --json an error is a JSON object on stdout too, so a script reads every outcome
    // the same way; the message stays on stderr for the person watching.
    const bool json = json_requested(app);
    const auto fail = [&](int code, const char* kind, std::string message) {
        if (!message.empty() && message.back() == '\n') message.pop_back();
        err << "asmplan: " << message << "\n";
        if (json) out << nlohmann::json{{"error", {{"exit_code", code}, {"kind", kind}, {"message", message}}}}.dump(2) << "\n";
        return code;
    };
    try {
        return (*action)();
    } catch (const RequestError& e) {
        return fail(exit_bad_input, "usage", e.message().render(option_spelling));
    } catch (const UsageError& e) {
        return fail(exit_bad_input, "usage", e.what());
    } catch (const ParseError& e) {
        return fail(exit_bad_input, "parse", e.what());
    } catch (const ValidationError& e) {
        return fail(exit_bad_input, "validation", e.what());
    } catch (const IoError& e) {
        return fail(exit_bad_input, "io", e.what());
    } catch (const InputError& e) {
        return fail(exit_bad_input, "input", e.what());
    } catch (const NoPlan& e) {
        return fail(exit_no_plan, "no_plan", e.message.empty() ? e.what() : e.message.render(option_spelling));
    } catch (const nlohmann::json::exception& e) {
        // A reader that let a wrong JSON type through: still bad input, never a crash.
        return fail(exit_bad_input, "input", "invalid data: " + excerpt(std::string(e.what()), 300));
    } catch (const std::bad_alloc&) {
        return fail(exit_bad_input, "input", "out of memory: the input is too large for this machine");
    }
}

}  // namespace asmplan
