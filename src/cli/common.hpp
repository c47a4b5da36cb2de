// What the commands share: where a product comes from, loading and validating it, sequences
// from the command line, the pipeline after the sequence.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "constraints/problem.hpp"
#include "io/product_store.hpp"
#include "kbs/resource_selection.hpp"
#include "solvers/solver.hpp"
#include "model/product.hpp"
#include "model/resource.hpp"
#include "objective/metrics.hpp"
#include "robot/program_writer.hpp"
#include "taskplan/cycle_time.hpp"
#include "taskplan/motion.hpp"
#include "taskplan/task_plan.hpp"
#include "taskplan/workcell.hpp"

namespace asmplan::cli {

// Where a product comes from: a JSON file, or a database and a product name.
struct ProductSource {
    std::string path;
    std::string db;
    std::string name;
};

// A loaded product and its compiled problem; the problem points into the product.
struct Loaded {
    Product product;
    Problem problem;
};

// No plan can be made (exit code 1): e.g. a part that no resource fits.
struct NoPlan : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Everything after the sequence: task plan, motions, program files, cycle time.
struct Pipeline {
    TaskPlan tasks;
    MotionProgram motions;
    std::vector<ProgramFile> files;
    CycleTime cycle;
};

void add_product_options(CLI::App* cmd, ProductSource& source);

Product read_source(const ProductSource& source);

std::unique_ptr<Loaded> load(const ProductSource& source);

std::vector<int> parse_sequence(const std::string& text);

// "auto" is seeds/002's eq. 5 (`song`) for an enclosed-shell product and `lakshman` otherwise.
std::string objective_spec_for(const std::string& spec, const Problem& pb);

std::string join_ids(const std::vector<int>& seq);
std::string metrics_table(const Problem& pb, const Metrics& m);

ResourceCatalogue catalogue_for(const ProductSource& source, const std::string& catalogue);

// Runs the rules; returns the product with the selected tools, or throws NoPlan when a part has
// no resource and that is not allowed.
Product select_tools_for(const Product& product, const ResourceCatalogue& catalogue, const std::string& rules, double mu,
                         bool allow_unassigned, SelectionResult* out = nullptr);

// The workcell: --workcell FILE, else the database's layout for the product, else
// data/workcells/PRODUCT.json.
Workcell workcell_for(const Product& product, const std::string& path, const ProductSource& source = {});

std::vector<int> sequence_argument(const std::string& sequence, const std::string& plan_file);

std::string now_for_jobs();

Pipeline run_pipeline(const Problem& pb, const std::vector<int>& seq, const Workcell& cell, const std::string& dialect,
                      const std::string& date, const std::string& rules);

void write_files(const std::string& dir, const std::vector<ProgramFile>& files, std::ostream& out);

// The record `--save` stores for a solver result.
SavedPlan saved_plan(const ProductSource& source, const Problem& pb, const Objective& objective, const std::string& algo,
                     const SolveResult& r, nlohmann::json options);

}  // namespace asmplan::cli
