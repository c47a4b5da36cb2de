// SPDX-License-Identifier: Apache-2.0
// What the commands share: the command table, the option groups several subcommands declare,
// sequences from the command line, and the text tables of the results.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli.hpp"
#include "util/file.hpp"
#include "planning/database.hpp"
#include "planning/planner.hpp"
#include "planning/sources.hpp"

namespace asmplan::cli {

// The streams and global options every command sees.
struct Context {
    std::ostream& out;
    std::ostream& err;
    bool terminal = false;
    bool quiet = false;
    std::string command_line = {};  // as a shell would take it back, for the files that say what wrote them
    bool show_progress() const { return terminal && !quiet; }
};

// Each subcommand's action, run by run_cli inside its one catch.
class CommandTable {
public:
    void add(const CLI::App* command, std::function<int()> action) { actions_[command] = std::move(action); }
    // The action of the deepest parsed subcommand, or nullptr.
    const std::function<int()>* parsed(const CLI::App& app) const;

private:
    std::map<const CLI::App*, std::function<int()>> actions_;
};

// How the command line spells a field of a request (util/errors.hpp's FieldMessage): its
// option, "--time-limit" for time_limit.
std::string option_spelling(const std::string& field);

// The shared option groups.
void add_product_options(CLI::App* cmd, ProductSource& source);

struct ToolArgs {
    bool select = false;
    std::string catalogue;
    ToolSelectionRequest request;
};
// --select-tools, --catalogue, [--rules], --allow-unassigned, --mu (solve and plan).
void add_tool_options(CLI::App* cmd, ToolArgs& tools, bool with_rules);

struct SequenceArgs {
    std::string sequence, plan_file;
};
// --sequence, --plan (taskplan, program).
void add_sequence_options(CLI::App* cmd, SequenceArgs& sequence);

struct OutputArgs {
    std::string workcell, dialect, out_dir, date;
    bool check_collisions = false;
    std::uint64_t motion_seed = default_motion_seed;
};
// --workcell, --dialect, --out, --date (program, plan).
void add_output_options(CLI::App* cmd, OutputArgs& output, const std::string& out_help);

// Option checks: a seed or a count fits in 64 unsigned bits (no sign, no wrap); seconds and
// positive numbers are finite (no NaN, no infinity) and bounded.
const CLI::Validator& seed_validator();
const CLI::Validator& count_validator();
const CLI::Validator& seconds_validator();
const CLI::Validator& positive_validator();

// A product read, compiled and shown to have a feasible sequence (else NoFeasibleSequence).
CheckedProduct load(const ProductSource& source, std::shared_ptr<const CadAssembly>* geometry = nullptr);

std::vector<int> parse_sequence(const std::string& text);
// --sequence or the "sequence" of a --plan JSON file (part ids, 1-based).
std::vector<int> sequence_argument(const SequenceArgs& args);

std::string join_ids(const std::vector<int>& seq);
std::string metrics_table(const Problem& pb, const Metrics& m);
// The ranked sequences of a result (--best K), with what the ranking proves.
std::string ranking_table(const SolveResult& r);

// Writes the files (and `extra`) into `dir` as one set, says so on `out`, and returns the paths.
std::vector<std::string> write_files(const std::string& dir, const std::vector<ProgramFile>& files, std::ostream& out,
                 const std::vector<NamedText>& extra = {});

// --out FILE of a command whose result is JSON: the result written atomically ("wrote FILE"
// on `out` unless stdout carries the JSON itself).
void write_json_output(const std::string& path, const nlohmann::json& result, bool json_on_stdout, std::ostream& out);
// The record `--save` stores for a solver result.

// The subcommands, each registered by the file of its area, in the order of `asmplan --help`.
void add_check_command(CLI::App& app, CommandTable& table, Context& context);        // product_commands.cpp
void add_eval_command(CLI::App& app, CommandTable& table, Context& context);         // product_commands.cpp
void add_solve_command(CLI::App& app, CommandTable& table, Context& context);        // solve_commands.cpp
void add_compare_command(CLI::App& app, CommandTable& table, Context& context);      // solve_commands.cpp
void add_campaign_command(CLI::App& app, CommandTable& table, Context& context);     // campaign_commands.cpp
void add_select_tools_command(CLI::App& app, CommandTable& table, Context& context); // db_commands.cpp
void add_taskplan_command(CLI::App& app, CommandTable& table, Context& context);     // robot_commands.cpp
void add_program_command(CLI::App& app, CommandTable& table, Context& context);      // robot_commands.cpp
void add_plan_command(CLI::App& app, CommandTable& table, Context& context);         // robot_commands.cpp
void add_report_command(CLI::App& app, CommandTable& table, Context& context);       // product_commands.cpp
void add_graph_command(CLI::App& app, CommandTable& table, Context& context);        // product_commands.cpp
void add_generate_command(CLI::App& app, CommandTable& table, Context& context);     // product_commands.cpp
void add_import_cad_command(CLI::App& app, CommandTable& table, Context& context);   // cad_commands.cpp
void add_subassemblies_command(CLI::App& app, CommandTable& table, Context& context);  // shell_commands.cpp
void add_relations_command(CLI::App& app, CommandTable& table, Context& context);    // shell_commands.cpp
void add_db_command(CLI::App& app, CommandTable& table, Context& context);           // db_commands.cpp
// `db SUB --db FILE ...` rewritten as `db SUB FILE ...` (db_commands.cpp).
std::vector<std::string> database_option_as_file(std::vector<std::string> args);
void add_algorithms_command(CLI::App& app, CommandTable& table, Context& context);   // solve_commands.cpp
void add_objectives_command(CLI::App& app, CommandTable& table, Context& context);   // solve_commands.cpp
void add_serve_command(CLI::App& app, CommandTable& table, Context& context);        // serve_commands.cpp
// Whether this build has the HTTP server (serve_commands.cpp, or serve_unavailable.cpp when
// cmake -DASMPLAN_WITH_SERVER=OFF).
bool server_built();

}  // namespace asmplan::cli
