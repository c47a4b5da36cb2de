// SPDX-License-Identifier: Apache-2.0
// Iterated local search in the feasible space.
//
// A greedy randomised construction (the objective's step weights), then rounds of: local
// search to a local optimum, a perturbation of `perturbation` random feasible moves, acceptance
// of the new local optimum, until `iterations` rounds in a row bring no better sequence (or a
// limit stops it).
//
// Two neighbourhoods:
// - Under travel alone with precedence alone (the SOP), the SOP-3-exchange of
//   solvers/sop_exchange.hpp: two adjacent segments of any length swapped, and where the costs
//   are close to symmetric (`turn_asymmetry`) one of them turned around or one segment turned
//   around in place; priced in O(1), rescanned only around each change. The walk accepts a
//   local optimum within `acceptance` of its best and goes back to its best after `restart`
//   rounds without a better one; after
//   `fresh_start` rounds without one it starts again from a random feasible order, since one
//   walk settles in its basin within seconds on prob.100 (docs/sop.md). The run keeps the best
//   of its walks.
// - Otherwise, segments of 1 to `max_segment` consecutive parts moved forward or backward to any
//   position where precedence and interference still hold; a new local optimum is accepted when
//   it is no worse than the current one (else the walk goes on from the best).
//
// Reference: the SOP local search of Gambardella and Dorigo 2000 (HAS-SOP, INFORMS Journal on
// Computing 12(3)) and the iterated local search scheme of Lourenco et al. 2003
// (Handbook of Metaheuristics). Departures: HAS-SOP restarts its local search from ant
// solutions; here the restarts are kicks. The legality test of a segment move is incremental
// (ops::block_move_targets), the way their labelling makes SOP-3-exchange feasibility O(1) per
// move: moving segment S forward past part b is legal as long as no part of S must precede b and
// no part of S collides with b along every direction it had left; backward past a as long as a
// precedes no part of S and a still has a free direction with S placed before it. The scan in
// one direction stops at the first part that blocks it. When travel alone orders the objective,
// a move is first priced by the change of its three arcs in O(1) and only an improving one is
// evaluated; each pricing counts as an evaluation. Under every other objective each candidate
// is a full evaluation (O(n)). The record-to-record acceptance, the restarts to the best and
// the fresh walks are ours, chosen on prob.100 (docs/sop.md).
//
// Budget: evaluations as counted by the run tracker; `iterations` rounds without a better
// sequence at most.
#include "solvers/iterated_local_search.hpp"

#include <algorithm>

#include "solvers/operators.hpp"
#include "solvers/sop_exchange.hpp"

namespace asmplan {

namespace {
namespace parameters {
const ParamSpec iterations{
    .name = "iterations",
    .default_value = 1000000,
    .min = 0,
    .max = 1e9,
    .integer = true,
    .meaning = "rounds without a better sequence before it stops (a time or evaluation limit usually ends it first)"};
const ParamSpec perturbation{.name = "perturbation",
                             .default_value = 2,
                             .min = 1,
                             .max = 1000,
                             .integer = true,
                             .meaning = "random feasible segment moves per kick"};
const ParamSpec max_segment{.name = "max_segment",
                            .default_value = 8,
                            .min = 1,
                            .max = 64,
                            .integer = true,
                            .meaning = "longest segment moved by the descent"};
const ParamSpec exchange_segment{.name = "exchange_segment",
                                 .default_value = 100,
                                 .min = 1,
                                 .max = 1e6,
                                 .integer = true,
                                 .meaning = "travel alone: longest segment of an SOP-3-exchange"};
const ParamSpec turn_asymmetry{.name = "turn_asymmetry",
                               .default_value = 0.25,
                               .min = -1,
                               .max = 1,
                               .meaning =
                                   "travel alone: exchanges and 2-opt moves may turn a segment around when the costs' asymmetry "
                                   "is at most this (-1: never, 1: always)"};
const ParamSpec kick_exchanges{.name = "kick_exchanges",
                               .default_value = 1,
                               .min = 1,
                               .max = 1000,
                               .integer = true,
                               .meaning = "travel alone: random segment exchanges per kick"};
const ParamSpec rescan{.name = "rescan",
                       .default_value = 10,
                       .min = 0,
                       .max = 1e6,
                       .integer = true,
                       .meaning = "travel alone: positions before a change scanned again"};
const ParamSpec acceptance{.name = "acceptance",
                           .default_value = 0.04,
                           .min = 0,
                           .max = 1,
                           .meaning = "travel alone: a new local optimum within this share above the walk's best is accepted"};
const ParamSpec restart{
    .name = "restart",
    .default_value = 5000,
    .min = 0,
    .max = 1e9,
    .integer = true,
    .meaning = "travel alone: rounds without a better sequence before the walk goes back to its best (0: never)"};
const ParamSpec big_kick{.name = "big_kick",
                         .default_value = 0.2,
                         .min = 0,
                         .max = 1,
                         .meaning = "travel alone: share of kick moves of up to n/8 parts (the others move 1-2)"};
const ParamSpec fresh_start{.name = "fresh_start",
                            .default_value = 100000,
                            .min = 0,
                            .max = 1e9,
                            .integer = true,
                            .meaning =
                                "travel alone: rounds without a better sequence in a walk before a new walk starts from a random "
                                "feasible order (0: never)"};
const ParamSpec greediness{.name = "greediness",
                           .default_value = 0.9,
                           .min = 0,
                           .max = 1,
                           .meaning = "share of greedy steps in the starting construction"};
}  // namespace parameters
}  // namespace

namespace {

// Travel alone decides the objective's order: a move's effect is then the change of at most
// three arcs, computed in O(1) instead of evaluating the sequence.
bool travel_only(const Problem& pb, const LinearWeights& w) {
    return pb.has_transition && w.transition > 0 && w.direction == 0 && w.tool == 0 && w.operation == 0 &&
           w.stability == 0 && w.separation == 0 && w.base_first == 0;
}

// The change of travel when seq[i..j] moves to position `to` of the sequence without it
// (ops::shift_subsequence).
double travel_delta(const Problem& pb, const std::vector<int>& seq, int i, int j, int to) {
    const int n = static_cast<int>(seq.size());
    const int len = j - i + 1;
    auto arc = [&](int a, int b) {
        return a < 0 || b < 0 ? 0.0 : pb.transition[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)];
    };
    auto at = [&](int k) { return k >= 0 && k < n ? seq[static_cast<std::size_t>(k)] : -1; };
    // The sequence without the segment, by index.
    auto rest = [&](int k) { return k < 0 || k >= n - len ? -1 : k < i ? at(k) : at(k + len); };
    const int before = at(i - 1), after = at(j + 1), first = at(i), last = at(j);
    const int p = rest(to - 1), q = rest(to);
    double delta = -arc(before, first) - arc(last, after);
    if (before >= 0 && after >= 0) delta += arc(before, after);
    if (p >= 0 && q >= 0) delta -= arc(p, q);
    delta += arc(p, first) + arc(last, q);
    return delta;
}

// One pass of first-improvement descent; returns whether it improved.
bool improve(const Problem& pb, RunTracker& tracker, std::vector<int>& seq, double& cost, int max_segment, Rng& rng,
             bool by_travel) {
    const int n = pb.n;
    std::vector<int> starts = ops::identity(n);
    std::shuffle(starts.begin(), starts.end(), rng);
    std::vector<std::uint8_t> free = ops::step_free_directions(pb, seq);
    std::vector<int> targets;
    bool better = false;
    for (int i : starts) {
        for (int len = 1; len <= max_segment && i + len <= n; ++len) {
            if (tracker.should_stop()) return better;
            ops::block_move_targets(pb, seq, free, i, i + len - 1, targets);
            bool moved_here = false;
            for (int to : targets) {
                if (tracker.should_stop()) return better;
                if (by_travel) {
                    tracker.count_evaluations(1);
                    if (travel_delta(pb, seq, i, i + len - 1, to) >= -1e-9) continue;
                }
                std::vector<int> candidate = seq;
                ops::shift_subsequence(candidate, i, i + len - 1, to);
                const double c = tracker.evaluate(candidate);
                if (c < cost - 1e-12 * (1 + std::abs(cost))) {
                    seq = std::move(candidate);
                    cost = c;
                    moved_here = true;
                    break;
                }
            }
            if (moved_here) {
                better = true;
                free = ops::step_free_directions(pb, seq);
                break;  // the segment at i is another one now
            }
        }
    }
    return better;
}

// A kick: a random segment of 1 to n/8 parts moved to a random position where the sequence
// stays feasible (the segment exchange of a double bridge, kept inside the precedence); a single
// part when no longer segment can move.
void segment_kick(const Problem& pb, std::vector<int>& seq, Rng& rng) {
    const int n = static_cast<int>(seq.size());
    const std::vector<std::uint8_t> free = ops::step_free_directions(pb, seq);
    std::vector<int> targets;
    const int longest = std::max(1, n / 8);
    for (int attempt = 0; attempt < 20; ++attempt) {
        const int len = std::uniform_int_distribution<int>(1, longest)(rng);
        const int i = std::uniform_int_distribution<int>(0, n - len)(rng);
        ops::block_move_targets(pb, seq, free, i, i + len - 1, targets);
        if (targets.empty()) continue;
        const int to = targets[std::uniform_int_distribution<std::size_t>(0, targets.size() - 1)(rng)];
        ops::shift_subsequence(seq, i, i + len - 1, to);
        return;
    }
    ops::random_feasible_move(pb, seq, rng);
}

// The SOP case: travel alone orders the objective and precedence alone decides feasibility. The
// descent is the SOP-3-exchange (solvers/sop_exchange.hpp), which after a kick rescans only
// around it; a kick is `kick_exchanges` random legal exchanges of segments of 1-2 parts, a share
// `big_kick` of them of up to n/8 parts. A new local optimum is accepted when it is no worse than
// the current one or within `acceptance` of the best (a record-to-record walk, which crosses the
// plateaus of random cost matrices), and after `restart` rounds without a better sequence the
// walk goes back to the best.
void travel_search(const Problem& pb, RunTracker& tracker, const SolverSettings& settings, Rng& rng, std::vector<int> current) {
    const bool turns = TravelExchange::asymmetry(pb) <= settings.value(parameters::turn_asymmetry);
    TravelExchange exchange(pb, settings.integer(parameters::exchange_segment), settings.integer(parameters::rescan), turns);
    const int rounds = settings.integer(parameters::iterations);
    const int kicks = settings.integer(parameters::kick_exchanges);
    const int restart = settings.integer(parameters::restart);
    const double acceptance = settings.value(parameters::acceptance);
    const double big_kick = settings.value(parameters::big_kick);
    const int fresh_start = settings.integer(parameters::fresh_start);
    const int big = std::max(2, pb.n / 8);
    double cost = exchange.descend(current, tracker, rng, true);
    std::vector<int> best = current;
    double best_cost = cost;
    tracker.evaluate(best);
    // The walk's own best, which its acceptance and its restarts refer to; `best` is the run's.
    std::vector<int> walk_best = current;
    double walk_best_cost = cost;
    std::uniform_real_distribution<double> unit(0, 1);
    for (int stale = 0, since_best = 0, since_walk_best = 0; stale < rounds && !tracker.should_stop();
         ++stale, ++since_best, ++since_walk_best) {
        std::vector<int> trial = current;
        for (int k = 0; k < kicks; ++k) exchange.random_exchange(trial, unit(rng) < big_kick ? big : 2, rng);
        const double trial_cost = exchange.descend(trial, tracker, rng, false);
        const double slack = 1e-9 * (1 + std::abs(walk_best_cost));
        if (trial_cost <= cost + slack || trial_cost < walk_best_cost + acceptance * std::abs(walk_best_cost)) {
            current = std::move(trial);
            cost = trial_cost;
        }
        if (cost < walk_best_cost - slack) {
            walk_best = current;
            walk_best_cost = cost;
            since_best = since_walk_best = 0;
        }
        if (walk_best_cost < best_cost - slack) {
            best = walk_best;
            best_cost = walk_best_cost;
            tracker.evaluate(best);
            stale = 0;
        }
        if (fresh_start > 0 && since_walk_best >= fresh_start) {
            // The walk has settled in one basin: a new one from a random feasible order.
            current = ops::random_feasible(pb, rng);
            cost = exchange.descend(current, tracker, rng, true);
            walk_best = current;
            walk_best_cost = cost;
            since_best = since_walk_best = 0;
        } else if (restart > 0 && since_best >= restart) {
            current = walk_best;
            cost = walk_best_cost;
            since_best = 0;
        }
        tracker.next_iteration();
    }
    tracker.set_final_population({tracker.evaluate(best)});
}

}  // namespace

bool IteratedLocalSearch::uses_exchange(const Problem& pb, const LinearWeights& w) {
    return travel_only(pb, w) && TravelExchange::applies(pb);
}

SolveResult IteratedLocalSearch::solve(const Problem& pb, const Objective& obj, const StopCondition& stop,
                                       const SolverSettings& settings, Observer* observer) const {
    Rng rng(settings.seed);
    RunTracker tracker(pb, obj, stop, observer, settings.best_count);
    const int rounds = settings.integer(parameters::iterations);
    const int kicks = settings.integer(parameters::perturbation);
    const int max_segment = std::max(1, settings.integer(parameters::max_segment));
    const double greediness = settings.value(parameters::greediness);
    std::vector<int> current = ops::greedy_feasible(pb, obj.weights, rng, greediness);
    Metrics start = tracker.evaluate_metrics(current);
    if (!start.feasible) {
        // A construction that ran into a dead end under interference: start from a feasible one.
        current = ops::random_feasible(pb, rng);
        start = tracker.evaluate_metrics(current);
    }
    const bool by_travel = travel_only(pb, obj.weights);
    if (uses_exchange(pb, obj.weights) && start.feasible) {
        travel_search(pb, tracker, settings, rng, std::move(current));
        return tracker.finish();
    }
    double cost = obj.cost(start);
    while (!tracker.should_stop() && improve(pb, tracker, current, cost, max_segment, rng, by_travel)) {
    }
    std::vector<int> best = current;
    double best_cost = cost;
    for (int stale = 0; stale < rounds && !tracker.should_stop(); ++stale) {
        std::vector<int> trial = best_cost < cost ? best : current;
        for (int k = 0; k < kicks; ++k) segment_kick(pb, trial, rng);
        double trial_cost = tracker.evaluate(trial);
        while (!tracker.should_stop() && improve(pb, tracker, trial, trial_cost, max_segment, rng, by_travel)) {
        }
        if (trial_cost <= cost + 1e-12 * (1 + std::abs(cost))) {
            current = std::move(trial);
            cost = trial_cost;
        }
        if (cost < best_cost) {
            best = current;
            best_cost = cost;
            stale = 0;
        }
        tracker.next_iteration();
    }
    tracker.set_final_population({cost});
    return tracker.finish();
}

SolverSettings without_round_limit(std::uint64_t seed) {
    SolverSettings settings;
    settings.seed = seed;
    for (const ParamSpec& spec : iterated_local_search_info().params) settings.params[spec.name] = spec.default_value;
    settings.params[parameters::iterations.name] = parameters::iterations.max;
    return settings;
}

SolverInfo iterated_local_search_info() {
    return {.id = "ils",
            .name = "Iterated local search",
            .description =
                "precedence-preserving segment moves (Or-opt; SOP-3-exchange under travel alone) to a local optimum, random "
                "feasible kicks",
            .reference = "Gambardella and Dorigo 2000 (HAS-SOP local search); Lourenco et al. 2003 (iterated local search)",
            .traits = {.stochastic = true},
            .params = {parameters::iterations, parameters::perturbation, parameters::max_segment, parameters::exchange_segment,
                       parameters::turn_asymmetry, parameters::kick_exchanges, parameters::rescan, parameters::acceptance,
                       parameters::restart, parameters::big_kick, parameters::fresh_start, parameters::greediness},
            .factory = [] { return std::make_unique<IteratedLocalSearch>(); }};
}

}  // namespace asmplan
