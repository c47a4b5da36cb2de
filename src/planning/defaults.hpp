// SPDX-License-Identifier: Apache-2.0
// The defaults and automatic choices a user sees, each written once with the sentence that
// explains it. The command line's help, the Python module's docstrings and the server's lists
// print these describe_* texts; no face restates a rule (docs/design.md, "Planning").
#pragma once

#include <string>
#include <vector>

#include "constraints/problem.hpp"
#include "experiments/compare.hpp"
#include "objective/criteria.hpp"
#include "solvers/solver.hpp"

namespace asmplan {

// --- the algorithm ---------------------------------------------------------------------------

/// When the cell cannot carry out the best sequence and the request asked for one (no --best K),
/// `plan` ranks the `plan_candidates` best and plans the first the cell can carry out.
inline constexpr int plan_candidates = 10;

/// "auto" is the exact DP up to `auto_exact_parts` parts (it proves them in well under a second
/// and counts the optimal sequences), and the iterated local search beyond, for
/// `auto_heuristic_seconds` when the request sets no limit of its own.
inline constexpr int auto_exact_parts = 20;
inline constexpr double auto_heuristic_seconds = 10;
inline constexpr const char* auto_heuristic = "ils";

struct AlgorithmChoice {
    std::string algorithm;
    StopCondition stop;
    std::string note;  ///< what "auto" chose and why; empty for an explicit algorithm
};
AlgorithmChoice resolve_algorithm(const std::string& id, const Problem& problem, const StopCondition& stop);
std::string describe_auto_algorithm();

/// The Pareto front's "auto": the exact front up to `auto_exact_parts` parts when every criterion
/// is a sum of step terms, NSGA-II otherwise, for `auto_heuristic_seconds` unless a limit is set.
AlgorithmChoice resolve_pareto_algorithm(const std::string& id, const Problem& problem, const std::vector<Criterion>& criteria,
                                         const StopCondition& stop);
std::string describe_auto_pareto();
/// The time a Pareto comparison gives the exact front it measures the heuristics against.
inline constexpr double pareto_reference_seconds = 60;

/// The algorithms `compare` runs when the request names none: the three of Mishra and Deb 2017
/// Table 2 (cuckoo search, improved harmony search, the genetic algorithm).
inline const std::vector<std::string> compare_default_algorithms{"cs", "ihs", "ga"};
std::string describe_compare_algorithms();
/// A comparison's configuration before the request says anything: those algorithms, 30 runs.
inline CompareConfig default_compare_config() {
    CompareConfig config;
    config.algorithms = compare_default_algorithms;
    return config;
}

// --- the limits of a request -----------------------------------------------------------------

/// What a request's numbers may be; the planning layer checks every request against them, and
/// the command line's option checks use the same values, so every face refuses the same.
inline constexpr double max_time_limit_seconds = 1e9;
inline constexpr int max_runs = 1000000;
inline constexpr double max_mu = 1e6;

// --- the objective ---------------------------------------------------------------------------

/// "auto" is the TSPLIB path cost for a sequential ordering instance, `song` (Song et al. 2014
/// eq. 5) for an enclosed-shell product and `lakshman` (Lakshman and Yatindra 2017) otherwise.
std::string resolve_objective_spec(const std::string& spec, const Problem& problem);
std::string describe_auto_objective();

// --- tool selection --------------------------------------------------------------------------

/// The friction coefficient of the grip-force rule m g / (2 mu) (Lakshman and Yatindra 2017),
/// which the rules use when the request gives none.
double default_mu();
std::string describe_mu();

// --- the robot program -----------------------------------------------------------------------

/// The dialect when the request names none (robot/program_writer.hpp's program_dialect_for).
std::string describe_default_dialect();

// --- the server ------------------------------------------------------------------------------

/// The search time of a server job that asks for none, and the most one may ask for.
inline constexpr double serve_default_seconds = 2;
inline constexpr double serve_max_seconds = 60;
inline constexpr int serve_max_jobs = 2;
/// Finished jobs `serve` keeps for /api/jobs/ID (their results); older ones are forgotten.
inline constexpr int serve_finished_jobs_kept = 64;
std::string describe_serve_seconds(double max_seconds);

}  // namespace asmplan
