// SPDX-License-Identifier: Apache-2.0
// Exact solver for larger products: depth-first branch and bound over feasible prefixes.
//
// A node is a feasible prefix; its children append one part that can go in now. The search
// keeps the best complete sequence (the incumbent, first from a short run of `ils`) and cuts a
// node whose cost so far plus a lower bound on what is left cannot beat it. The bound is the sum
// of one admissible bound per objective term (solvers/completion_bound.hpp).
//
// The search itself, its bounds, dominance, dead ends, threads and the K best:
// solvers/branch_and_bound_search.hpp.
//
// Time: with a time limit the search stops at 1 - `polish` of it; unproven then, ils spends the
// rest looking for a better sequence (the bound stays the search's).
#include "solvers/branch_and_bound.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "constraints/feasibility.hpp"
#include "constraints/frontier.hpp"
#include "objective/step_cost.hpp"
#include "solvers/branch_and_bound_search.hpp"
#include "solvers/iterated_local_search.hpp"
#include "solvers/operators.hpp"
#include "solvers/registry.hpp"

namespace asmplan {

namespace {
namespace parameters {
const ParamSpec max_memory_mb{.name = "max_memory_mb",
                              .default_value = 2048,
                              .min = 1,
                              .max = 1e6,
                              .meaning = "memory budget of the dominance memo, in MB"};
const ParamSpec warm_start{.name = "warm_start",
                           .default_value = 0.05,
                           .min = 0,
                           .max = 0.9,
                           .meaning =
                               "share of the time limit given to ils for the first incumbent (0: no ils, the "
                               "search finds its own)"};
const ParamSpec polish{.name = "polish",
                       .default_value = 0.2,
                       .min = 0,
                       .max = 0.9,
                       .meaning = "share of the time limit left to ils when the search cannot prove the optimum"};
const ParamSpec max_nodes{.name = "max_nodes",
                          .default_value = 0,
                          .min = 0,
                          .max = 1e15,
                          .integer = true,
                          .meaning = "nodes searched at most (0: no limit)"};
}  // namespace parameters
}  // namespace

namespace {

using prefix_search::first_optimal;
using prefix_search::infinity;
using prefix_search::run_search;
using prefix_search::SearchOutcome;
using prefix_search::Shared;

double weighted_cost(const Problem& pb, const LinearWeights& w, const std::vector<int>& sequence) {
    PrefixStateOf<PartSet> state{pb.empty_set(), RunState{}};
    double total = 0;
    for (int p : sequence) {
        auto next = append(pb, w, state, p);
        if (!next) return infinity;
        total += next->second.cost;
        state = std::move(next->first);
    }
    return total;
}

}  // namespace

SolveResult BranchAndBound::solve(const Problem& pb, const Objective& objective, const StopCondition& stop,
                                  const SolverSettings& settings, Observer* observer) const {
    const double memory_mb = settings.value(parameters::max_memory_mb);
    const double warm_start_share = settings.value(parameters::warm_start);
    const double polish_share = settings.value(parameters::polish);
    SolveResult result;
    result.seed = settings.seed;
    const LinearWeights& w = objective.weights;
    // With a time limit the search keeps the last `polish` share of it: when it cannot prove the
    // optimum in time, ils spends that share looking for a better sequence than the incumbent.
    StopCondition search_stop = stop;
    if (stop.max_seconds > 0) search_stop.max_seconds = stop.max_seconds * (1 - polish_share);
    // The K best are searched by one worker: its dominance keeps K costs per state.
    const int threads = settings.best_count > 1 ? 1 : std::max(1, settings.threads);
    Shared search(pb, w, search_stop, memory_mb * 1024 * 1024, settings.best_count, threads > 1);
    // ils with its registered defaults; its own round budget would end it before the time does.
    SolverSettings ils_settings = without_round_limit(settings.seed);
    ils_settings.best_count = settings.best_count;
    // The sequences of a local search's run: its best, and with K best values those it ranked.
    const auto offer_all = [&](const SolveResult& run) {
        if (!run.best.empty() && is_feasible(pb, run.best)) {
            const double c = weighted_cost(pb, w, run.best);
            if (std::isfinite(c)) search.offer(run.best, c, false);
        }
        for (const RankedSequence& r : run.ranked)
            if (const double c = weighted_cost(pb, w, r.sequence); std::isfinite(c)) search.offer(r.sequence, c, false);
    };
    if (settings.value(parameters::max_nodes) > 0)
        search.max_nodes = static_cast<std::uint64_t>(settings.value(parameters::max_nodes));
    // The first incumbent: a short iterated local search (none with a share of 0).
    if (warm_start_share > 0) {
        StopCondition warm;
        warm.stop_now = stop.stop_now;
        // Enough for ils to reach a good local optimum on a few hundred parts, and no more than
        // a share of the time limit. Its SOP-3-exchange counts every priced move, which costs
        // far less than evaluating a sequence, so it gets ten times the budget.
        const std::uint64_t per_square = IteratedLocalSearch::uses_exchange(pb, w) ? 200 : 20;
        warm.max_evaluations = per_square * static_cast<std::uint64_t>(pb.n) * static_cast<std::uint64_t>(pb.n) + 1000;
        if (stop.max_seconds > 0) warm.max_seconds = std::max(0.01, warm_start_share * stop.max_seconds);
        warm.start();
        const SolveResult start = IteratedLocalSearch{}.solve(pb, objective, warm, ils_settings, nullptr);
        offer_all(start);
        result.evaluations += start.evaluations;
    }
    const SearchOutcome outcome = run_search(search, threads, observer);
    const bool complete = outcome.complete;
    if (observer)
        observer->on_progress(
            Progress{complete ? 1.0 : stop.fraction_used(0, 0), result.evaluations, stop.elapsed(), search.upper()});
    ExactSummary summary;
    summary.complete = complete;
    summary.counted = false;
    summary.states = outcome.nodes;
    result.iterations = outcome.nodes;
    if (!search.incumbent().empty()) result.best = search.incumbent();
    if (complete && threads > 1 && search.improved_by_search()) result.best = first_optimal(search, memory_mb * 1024 * 1024);
    if (complete) {
        if (result.best.empty()) {
            result.status = Status::Infeasible;
            result.message = find_feasible_sequence(pb).reason;
            summary.lower_bound = infinity;
        } else {
            result.status = Status::Optimal;
            summary.optimal_weighted_cost = search.upper();
            summary.lower_bound = search.upper();
            summary.optimal_list.push_back(result.best);
            if (settings.max_solutions <= 0) summary.optimal_list.clear();
        }
    } else {
        summary.lower_bound = std::max(std::min(outcome.open_bound, search.upper()), search.bound.assignment_bound());
        if (stop.max_seconds > 0 && polish_share > 0 && search.stop_reason() == "time limit") {
            const SolveResult polished = IteratedLocalSearch{}.solve(pb, objective, stop, ils_settings, nullptr);
            result.evaluations += polished.evaluations;
            offer_all(polished);
            if (!search.incumbent().empty()) result.best = search.incumbent();
        }
        const double upper = search.upper();
        if (result.best.empty()) {
            const auto& witness = find_witness(pb);
            if (witness) result.best = *witness;
        }
        result.status = result.best.empty() ? Status::Stopped : Status::Timeout;
        const double gap = std::isfinite(upper) && std::fabs(upper) > 1e-12
                               ? (upper - summary.lower_bound) / std::fabs(upper)
                               : infinity;
        result.message = fmt::format(
            "stopped by the {} after {} nodes ({:.0f} MB of memo); best weighted cost {:.6g}, "
            "lower bound {:.6g}, gap {:.2f}%",
            search.stop_reason(), outcome.nodes, search.memo_bytes() / 1048576.0, upper, summary.lower_bound, 100 * gap);
    }
    if (settings.best_count > 1) {
        for (const auto& [cost, sequence] : search.ranked()) result.ranked.push_back(RankedSequence{sequence, {}, cost, 0});
        // The first value is the best; its sequence is the one returned as the best.
        if (!result.ranked.empty() && !result.best.empty()) result.ranked.front().sequence = result.best;
        result.ranking_proven = complete;
    }
    if (observer && !result.best.empty()) {
        HistoryPoint point;
        point.evaluations = result.evaluations;
        point.seconds = stop.elapsed();
        point.best_cost = search.upper();
        observer->on_improvement(point);
    }
    result.exact = std::move(summary);
    result.seconds = stop.elapsed();
    finish_result(result, pb, objective);
    return result;
}

SolverInfo branch_and_bound_info() {
    return {.id = "bnb",
            .name = "Branch and bound",
            .description =
                "depth-first branch and bound: admissible bounds for every objective term, dominance between prefixes with the "
                "same set and state, dead ends pruned; proves the optimum or reports a bound and the gap",
            .reference = "Gonggiatgul et al. 2023 (branch and bound for the sequential ordering problem)",
            // Its incumbent comes from a seeded local search: which optimum it returns, and what
            // it returns when stopped, follow the seed.
            .traits = {.exact = true, .proves_optimality = true, .stochastic = true, .parallel = true},
            .params = {parameters::max_memory_mb, parameters::warm_start, parameters::polish, parameters::max_nodes},
            .factory = [] { return std::make_unique<BranchAndBound>(); }};
}

}  // namespace asmplan
