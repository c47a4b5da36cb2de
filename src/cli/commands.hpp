// The subcommands: their arguments and the functions that run them (one file per area).
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "cli/common.hpp"

namespace asmplan::cli {

struct SelectArgs {
    ProductSource source;
    std::string catalogue, rules, write;
    double mu = 0.3;
    bool write_db = false, allow_unassigned = false, json = false;
};

struct SolveArgs {
    ProductSource source;
    std::string algo = "exact", objective = "auto", preset;
    std::vector<std::string> params;
    std::uint64_t seed = 1;
    int threads = 1;
    int list = 0;
    double seconds = 0;
    std::uint64_t evaluations = 0, iterations = 0;
    bool json = false, history = false, save = false;
    bool select_tools = false, allow_unassigned = false;
    double mu = 0.3;
    std::string catalogue, rules;
};

struct CompareArgs {
    ProductSource source;
    std::string algos = "cs,ihs,ga", objective = "auto", preset, sweep;
    std::vector<std::string> params;
    int runs = 30, threads = 1;
    std::uint64_t seed = 1;
    double seconds = 0;
    std::uint64_t evaluations = 0;
    bool json = false, history = false;
};

struct DbArgs {
    std::string file, input, name, out;  // input: a JSON file to import
    bool replace = false, add_tools = false, json = false;
};

struct ProgramArgs {
    ProductSource source;
    std::string sequence, plan_file, workcell, dialect = "inform", out_dir, check, date, rules;
    bool json = false;
};

struct PlanArgs {
    ProductSource source;
    std::string algo = "exact", objective = "auto", workcell, dialect = "inform", out_dir, catalogue, date;
    std::uint64_t seed = 1;
    bool select_tools = false, allow_unassigned = false, json = false, save = false;
    double mu = 0.3;
};

struct ReportArgs {
    ProductSource source;
    std::string plan_file, compare_file, objective, workcell, out_file, format = "svg", kind = "precedence", layout = "auto";
};

int cmd_check(const ProductSource& source, bool as_json, std::ostream& out);
int cmd_eval(const ProductSource& path, const std::string& sequence_text, const std::vector<std::string>& objectives,
             bool as_json, std::ostream& out);
int cmd_report(const ReportArgs& a, std::ostream& out);
int cmd_graph(const ReportArgs& a, std::ostream& out);
int cmd_solve(const SolveArgs& a, std::ostream& out, std::ostream& err, bool show_progress);
int cmd_compare(const CompareArgs& a, std::ostream& out, std::ostream& err, bool show_progress);
int cmd_algorithms(bool as_json, std::ostream& out);
int cmd_objectives(bool as_json, std::ostream& out);
int cmd_select(const SelectArgs& a, std::ostream& out, std::ostream& err);
int cmd_db(const DbArgs& a, CLI::App* db, std::ostream& out);
int cmd_taskplan(const ProgramArgs& a, std::ostream& out);
int cmd_program(const ProgramArgs& a, std::ostream& out);
int cmd_plan(const PlanArgs& a, std::ostream& out);
// write: when not empty, the product is written there with the identified subassemblies and
// foundation in place of its own, so that planning uses them.
int cmd_subassemblies(const ProductSource& source, bool as_json, const std::string& write, std::ostream& out);
int cmd_relations(const ProductSource& source, bool built, bool as_json, std::ostream& out);

}  // namespace asmplan::cli
