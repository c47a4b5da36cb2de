// SPDX-License-Identifier: Apache-2.0
// The one interface every sequencing algorithm implements, and the value types around it.
//
// A solver object holds configuration only; every random engine is created inside solve()
// from the seed, so one object may solve from many threads and the same seed and options give
// the same result whatever the thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "constraints/problem.hpp"
#include "objective/metrics.hpp"
#include "objective/objective.hpp"
#include "util/count.hpp"

namespace asmplan {

enum class Status {
    Optimal,     // proven optimal (only an exact solver says this)
    Feasible,    // a feasible sequence, optimality not proven
    Timeout,     // stopped by its budget before it could finish; best found so far returned
    Infeasible,  // no feasible sequence found (or, for the exact solver, none exists)
    Stopped,     // the stop condition ended the run before it found any feasible sequence
};

std::string_view to_string(Status s);

/// When a run ends: limits a user sets (the command line binds its options to them), polled by
/// every solver against the run's own clock. Zero means "no limit".
class StopCondition {
public:
    std::uint64_t max_evaluations = 0;
    std::uint64_t max_iterations = 0;
    double max_seconds = 0;
    std::optional<double> target_cost;            ///< stop once the best cost is <= this
    const std::atomic<bool>* stop_now = nullptr;  ///< set from outside to stop promptly

    void start() { started_ = std::chrono::steady_clock::now(); }
    double elapsed() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    }
    /// Whether any limit is set; a run without one ends only when its algorithm does.
    bool limited() const { return max_seconds > 0 || max_evaluations > 0 || max_iterations > 0 || target_cost.has_value(); }
    bool reached(std::uint64_t evaluations, std::uint64_t iterations, double best_cost) const {
        return !reason(evaluations, iterations, best_cost).empty();
    }
    /// Which limit ended the run ("" while none has): the words a result's message uses.
    std::string_view reason(std::uint64_t evaluations, std::uint64_t iterations, double best_cost) const {
        if (stop_now && stop_now->load(std::memory_order_relaxed)) return "stop request";
        if (max_evaluations && evaluations >= max_evaluations) return "evaluation limit";
        if (max_iterations && iterations >= max_iterations) return "iteration limit";
        if (target_cost && best_cost <= *target_cost + 1e-12) return "target cost";
        if (time_is_up()) return "time limit";
        return "";
    }
    bool time_is_up() const { return max_seconds > 0 && elapsed() >= max_seconds; }
    /// How much of the budget is spent, in [0, 1]: the largest share of any limit set; -1 when
    /// no evaluation, iteration or time limit is set.
    double fraction_used(std::uint64_t evaluations, std::uint64_t iterations) const {
        double fraction = -1;
        if (max_evaluations)
            fraction = std::max(fraction, static_cast<double>(evaluations) / static_cast<double>(max_evaluations));
        if (max_iterations) fraction = std::max(fraction, static_cast<double>(iterations) / static_cast<double>(max_iterations));
        if (max_seconds > 0) fraction = std::max(fraction, elapsed() / max_seconds);
        return fraction < 0 ? -1 : std::min(1.0, fraction);
    }

private:
    std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

struct HistoryPoint {
    std::uint64_t evaluations = 0;
    std::uint64_t iteration = 0;
    double seconds = 0;
    double best_cost = 0;  ///< "smaller is better" cost of the best sequence so far
};

/// What an exact solver proves besides the best sequence.
struct ExactSummary {
    bool complete = false;  ///< the whole space was searched
    bool counted = true;    ///< feasible_sequences and optimal_sequences were counted
    Count feasible_sequences;
    Count optimal_sequences;
    std::vector<std::vector<int>> optimal_list;  ///< 0-based, up to the requested limit
    double optimal_weighted_cost = 0;            ///< the LinearWeights cost of the optimum
    double lower_bound = 0;                      ///< on the LinearWeights cost; = optimum if complete
    std::uint64_t states = 0;
};

/// One of the best sequences a run returns when asked for more than one (--best K), best first.
struct RankedSequence {
    std::vector<int> sequence;  ///< 0-based part indices
    Metrics metrics;            ///< without the steps
    double cost = 0;            ///< objective cost, smaller is better
    double value = 0;           ///< objective value in the objective's own sense
};

struct SolveResult {
    Status status = Status::Infeasible;
    std::vector<int> best;  ///< 0-based part indices
    Metrics metrics;
    double cost = 0;                   ///< objective cost, smaller is better
    double value = 0;                  ///< objective value in the objective's own sense
    double population_mean_value = 0;  ///< mean value of the solutions held at the end
    std::uint64_t evaluations = 0;
    std::uint64_t iterations = 0;
    std::uint64_t evaluations_to_best = 0;
    double seconds = 0;
    double seconds_to_best = 0;
    std::uint64_t seed = 0;
    std::vector<HistoryPoint> history;
    std::optional<ExactSummary> exact;
    std::string message;
    /// With best_count > 1: the best feasible sequences, best first, `best` the first of them.
    /// An exact solver gives the best distinct objective values with one sequence each, proven
    /// (ranking_proven) when it searched everything; a heuristic gives the best distinct
    /// sequences it evaluated, which may share a value. Empty with best_count 1.
    std::vector<RankedSequence> ranked;
    bool ranking_proven = false;
};

/// The most threads any request may ask for (a solver's, compare's, the geometry's).
inline constexpr int max_threads = 256;

/// What a user asks of a run: parameters as text, checked and resolved by the registry.
struct SolverOptions {
    std::uint64_t seed = 1;
    std::string preset;                         ///< "" = defaults, "paper" = the paper's configuration
    std::map<std::string, std::string> params;  ///< --param key=value, validated by the registry
    int max_solutions = 0;                      ///< exact: how many optimal sequences to list
    int best_count = 1;                         ///< how many best sequences to return (SolveResult::ranked)
    int threads = 1;  ///< threads a solver may use (SolverTraits::parallel); the result does not depend on it
};

/// Where a run stands, for a progress display; it never changes the run.
struct Progress {
    double fraction = -1;  ///< StopCondition::fraction_used; -1 when the budget is unknown
    std::uint64_t evaluations = 0;
    double seconds = 0;
    double best_cost = 0;
};

/// What a caller hears during a run: every improvement, and progress at least every 1% of the
/// budget (every 1024 iterations when no budget is set); the exact searches report each layer
/// or stop check, and 1 when they have searched everything. Called from the solving thread.
class Observer {
public:
    virtual ~Observer() = default;
    virtual void on_improvement(const HistoryPoint&) {}
    virtual void on_progress(const Progress&) {}
};

/// A parameter of a solver, declared beside the code that reads it.
struct ParamSpec {
    std::string name;
    double default_value = 0;
    double min = 0;
    double max = 0;
    bool integer = false;
    std::string meaning;
};

/// The same parameter with another default (a solver that reuses another's loop).
inline ParamSpec with_default(ParamSpec spec, double default_value) {
    spec.default_value = default_value;
    return spec;
}

using ParamValues = std::map<std::string, double>;

/// What a solver receives: every declared parameter present, in range, from the defaults, the
/// preset and the user's values (resolve_params in solvers/registry.hpp).
struct SolverSettings {
    std::uint64_t seed = 1;
    int max_solutions = 0;
    int best_count = 1;
    int threads = 1;  ///< at most this many threads; a solver's result does not depend on it
    ParamValues params;

    /// The resolved value of a declared parameter; std::logic_error names one the solver did not declare.
    double value(const ParamSpec& spec) const;
    int integer(const ParamSpec& spec) const { return static_cast<int>(value(spec)); }
    bool flag(const ParamSpec& spec) const { return value(spec) != 0; }
};

class Solver {
public:
    virtual ~Solver() = default;
    virtual SolveResult solve(const Problem& problem, const Objective& objective, const StopCondition& stop,
                              const SolverSettings& settings, Observer* observer) const = 0;
};

/// What a solver promises, shown to users and relied on by the automatic choices and tests.
struct SolverTraits {
    bool exact = false;              ///< searches the whole space when its budget allows
    bool proves_optimality = false;  ///< may return Status::Optimal
    bool stochastic = false;         ///< its result depends on the seed (it takes --seed)
    bool parallel = false;           ///< uses SolverSettings::threads
};

struct SolverPreset {
    std::string name;  ///< "paper"
    std::map<std::string, double> values;
    std::string note;  ///< where the values come from
};

/// One solver's row of the registry, defined in the solver's own file. Every solver handles the
/// interference constraints (feasibility is the problem's, not the solver's) and may solve
/// from many threads at once (configuration only in the object): tests/solvers/conformance_test.cpp.
struct SolverInfo {
    std::string id;
    std::string name;
    std::string description;
    std::string reference;
    SolverTraits traits;
    std::vector<ParamSpec> params{};
    std::vector<SolverPreset> presets{};  ///< none: the defaults are the only configuration
    std::function<std::unique_ptr<Solver>()> factory;
};

/// Fills metrics, cost and value of `result.best` and of every ranked sequence.
void finish_result(SolveResult& result, const Problem& problem, const Objective& objective);

/// The best distinct sequences a heuristic meets, at most `capacity` of them, by objective cost
/// (ties keep the one met first): what it returns as SolveResult::ranked.
class BestSequences {
public:
    explicit BestSequences(int capacity) : capacity_(static_cast<std::size_t>(std::max(0, capacity))) {}
    /// Offers a feasible sequence; cheap unless it is better than the worst kept.
    void offer(const std::vector<int>& sequence, double cost);
    /// The cost a sequence must beat to be kept; +infinity while fewer than the capacity are kept.
    double threshold() const;
    const std::vector<std::pair<double, std::vector<int>>>& kept() const { return kept_; }
    /// The kept sequences as a result's ranking (metrics and values filled by finish_result).
    std::vector<RankedSequence> ranking() const;

private:
    std::size_t capacity_;
    std::vector<std::pair<double, std::vector<int>>> kept_;  // sorted by cost, stable
};

}  // namespace asmplan
