// SPDX-License-Identifier: Apache-2.0
// Experiments in the form of the papers' tables: independent runs of several algorithms on the
// same product and objective (Mishra and Deb 2017 Table 2), and parameter sweeps (Mishra and Deb 2017 Table 1).
//
// Runs are independent and seeded seed_r = base_seed + r, so a run's result does not depend on
// which thread ran it or how many threads there were.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/significance.hpp"
#include "solvers/registry.hpp"

namespace asmplan {

struct CompareConfig {
    std::vector<std::string> algorithms;
    int runs = 30;
    std::uint64_t base_seed = 1;
    int threads = 1;
    StopCondition stop;  // per run
    std::string preset;  // applied to every algorithm that has it
    // "key=value" applies to every algorithm with that parameter; "algo.key=value" to one.
    std::vector<std::string> params;
    double exact_seconds = 10;  // budget of the exact solver that supplies the optimum
};

struct RunRecord {
    std::string algorithm;
    int run = 0;
    std::uint64_t seed = 0;
    SolveResult result;
    bool reached_optimum = false;
};

struct AlgorithmSummary {
    std::string algorithm;
    double best_value = 0;           // best over runs, in the objective's own sense
    double mean_average_value = 0;   // mean over runs of the final population's mean value
    double mean_best_value = 0;      // mean over runs of each run's best
    int runs_optimal = 0;
    double success_percent = 0;
    double mean_evaluations_to_best = 0;
    double mean_seconds_to_best = 0;
    double median_seconds_to_optimum = -1;  // over the runs that reached it; -1 when none did
    double evaluations_per_second = 0;
    int runs_feasible = 0;
};

struct CompareReport {
    std::string product;
    Objective objective;
    std::optional<double> optimum_value;  // proven by the exact solver
    std::string optimum_source;           // "exact" or "best found (not proven)"
    double reference_value = 0;           // the optimum, or the best found over all runs
    std::vector<AlgorithmSummary> summaries;
    std::vector<PairwiseTest> significance;  // every pair of algorithms, in their order
    std::vector<RunRecord> runs;
};

// Progress: called from worker threads with (runs done, runs total, best cost so far).
using CompareProgress = std::function<void(int, int, double)>;

CompareReport run_comparison(const Problem& pb, const Objective& objective, const CompareConfig& config,
                             const CompareProgress& progress = {});

std::string format_comparison(const CompareReport& report);
nlohmann::json comparison_to_json(const Problem& pb, const CompareReport& report, bool with_history);

// The pieces a comparison is made of, for a campaign (experiments/campaign.hpp) that runs them
// apart and builds the same report from their results.
/// The options one algorithm runs with: the shared preset (if it has one) and the parameters
/// meant for it; a bad value is a RequestError.
SolverOptions compare_options(const SolverInfo& info, const CompareConfig& config);
/// A RequestError for an unprefixed parameter that none of the algorithms has.
void check_compare_params(const CompareConfig& config);
/// The exact solver's run that supplies the optimum, and the optimum it proves (if it does).
SolveResult reference_run(const Problem& pb, const Objective& objective, double seconds);
std::optional<double> proven_optimum(const SolveResult& reference);
/// The report of runs already made: summaries per algorithm (in the order given) against the
/// optimum, or the best found when there is none, and the pairwise tests.
CompareReport assemble_comparison(const std::string& product, const Objective& objective, std::optional<double> optimum,
                                  std::vector<RunRecord> runs, const std::vector<std::string>& algorithms);
/// One run as the "runs" of the comparison JSON list it; and that JSON from a report and its runs.
nlohmann::json run_record_to_json(const Problem& pb, const Objective& objective, const RunRecord& record, bool with_history);
nlohmann::json comparison_to_json(const CompareReport& report, const nlohmann::json& runs);

// Mishra and Deb 2017 Table 1: for each value of one parameter, `runs` runs of each algorithm.
struct SweepRow {
    std::string algorithm;
    std::string value;
    AlgorithmSummary summary;
};
std::vector<SweepRow> run_sweep(const Problem& pb, const Objective& objective, const CompareConfig& config,
                                const std::string& sweep, const CompareProgress& progress = {});
std::string format_sweep(const std::string& sweep, const Objective& objective, const std::vector<SweepRow>& rows);
nlohmann::json sweep_to_json(const std::string& sweep, const std::vector<SweepRow>& rows);

}  // namespace asmplan
