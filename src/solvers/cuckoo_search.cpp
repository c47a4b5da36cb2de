// SPDX-License-Identifier: Apache-2.0
// Discrete cuckoo search: Levy-flight eggs, replacement of a random nest, abandonment of the
// worst nests and new eggs built by the least-precedences rule.
//
// Each iteration: an egg other than the best is modified by a Levy flight and repaired; it
// replaces a randomly chosen nest if better; then the fraction p_w of worst nests is thrown out
// and rebuilt: the next part is, with probability p, the one with the fewest precedences, else a
// random one. The best nest always survives.
//
// Reference: Mishra and Deb 2017 section 2.2 (Figure 2; "Proposed implementation of Levy flight";
// "Proposed strategy for new cuckoo egg generation"); after Yang and Deb 2010. Defaults of the
// paper: 10 nests, p_w = 0.1, p = 0.9; its best was found after 3,421 iterations.
// `--preset paper`: the Levy flight adds alpha * Levy to every element (the part number) of
// the egg, rounds, and repairs repeats (ops::repair_permutation, Figure 3 as its text
// describes it); new eggs use the rule on all parts not yet placed, so they may be infeasible.
//
// Departures in the defaults (feasible_space = 1, levy = moves): adding real steps to part
// numbers moves parts to the positions of other parts with similar numbers, which carries no
// meaning for a sequence; instead the Levy step sets how many random feasible insert moves the
// egg undergoes (1 + floor(alpha * |Levy|), at most n): mostly small changes, rarely large
// jumps, which is what a Levy flight is for. Eggs are repaired into the feasible space and the
// least-precedences rule draws among the parts that can be added next. The best nest is
// polished by an insertion descent every `polish_every` iterations (0: never).
//
// Budget: 1 + ceil(p_w * nests) evaluations per iteration, plus the descents.
#include "solvers/cuckoo_search.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "solvers/operators.hpp"

namespace asmplan {

namespace cuckoo_parameters {
const ParamSpec nests{
    .name = "nests", .default_value = 10, .min = 1, .max = 10000, .integer = true, .meaning = "number of nests"};
const ParamSpec iterations{.name = "iterations",
                           .default_value = 5000,
                           .min = 0,
                           .max = 1e9,
                           .integer = true,
                           .meaning = "iterations (one cuckoo each)"};
const ParamSpec p_w{
    .name = "p_w", .default_value = 0.1, .min = 0, .max = 1, .meaning = "fraction of worst nests abandoned per iteration"};
const ParamSpec p{
    .name = "p", .default_value = 0.9, .min = 0, .max = 1, .meaning = "probability of the least-precedences rule in new eggs"};
const ParamSpec alpha{.name = "alpha", .default_value = 1, .min = 0, .max = 1000, .meaning = "Levy step scale"};
const ParamSpec beta{.name = "beta", .default_value = 1.5, .min = 0.3, .max = 1.99, .meaning = "Levy exponent (Mantegna)"};
const ParamSpec levy{.name = "levy",
                     .default_value = 1,
                     .min = 0,
                     .max = 1,
                     .integer = true,
                     .meaning = "1: Levy-distributed number of feasible insert moves; 0: the paper's elementwise step"};
const ParamSpec polish_every{.name = "polish_every",
                             .default_value = 50,
                             .min = 0,
                             .max = 1e9,
                             .integer = true,
                             .meaning = "insertion descent on the best nest every k iterations (0: never)"};
}  // namespace cuckoo_parameters

namespace parameters = cuckoo_parameters;

double levy_step(double beta, Rng& rng) {
    const double sigma = std::pow(std::tgamma(1 + beta) * std::sin(std::numbers::pi * beta / 2) /
                                      (std::tgamma((1 + beta) / 2) * beta * std::pow(2.0, (beta - 1) / 2)),
                                  1 / beta);
    std::normal_distribution<double> normal(0, 1);
    const double u = normal(rng) * sigma;
    const double v = normal(rng);
    return u / std::pow(std::fabs(v), 1 / beta);
}

SolveResult cuckoo_search_from(const Problem& pb, const SolverSettings& settings, Rng& rng, RunTracker& tracker,
                               std::vector<std::vector<int>> nests, std::vector<double> costs) {
    const int size = static_cast<int>(nests.size());
    const int iterations = settings.integer(parameters::iterations);
    const double pw = settings.value(parameters::p_w), p = settings.value(parameters::p);
    const double alpha = settings.value(parameters::alpha), beta = settings.value(parameters::beta);
    const bool feasible_space = settings.flag(ops::feasible_space);
    const bool levy_moves = settings.flag(parameters::levy);
    const int polish_every = settings.integer(parameters::polish_every);
    const int abandon = size > 1 ? std::max(1, static_cast<int>(std::ceil(pw * size))) : 0;
    std::uniform_int_distribution<int> member(0, std::max(0, size - 1));
    auto best_index = [&] {
        return static_cast<int>(std::min_element(costs.begin(), costs.end()) - costs.begin());
    };
    for (int it = 0; it < iterations && size > 0 && !tracker.should_stop(); ++it) {
        // A cuckoo: a Levy flight from an egg other than the best.
        const int best = best_index();
        int i = member(rng);
        if (size > 1)
            while (i == best) i = member(rng);
        std::vector<int> egg = nests[static_cast<std::size_t>(i)];
        if (levy_moves) {
            const int moves = std::min(pb.n, 1 + static_cast<int>(std::floor(alpha * std::fabs(levy_step(beta, rng)))));
            for (int m = 0; m < moves; ++m) ops::random_feasible_move(pb, egg, rng);
        } else {
            for (int& v : egg) v = static_cast<int>(std::lround(v + alpha * levy_step(beta, rng)));
            for (int& v : egg) v = std::clamp(v, 0, pb.n - 1);
            ops::repair_permutation(egg, pb.n);
            if (feasible_space) ops::repair_precedence(pb, egg);
        }
        const double egg_cost = tracker.evaluate(egg);
        const int j = member(rng);
        if (egg_cost < costs[static_cast<std::size_t>(j)]) {
            nests[static_cast<std::size_t>(j)] = std::move(egg);
            costs[static_cast<std::size_t>(j)] = egg_cost;
        }
        // Abandon the worst nests and build new ones.
        std::vector<int> order(static_cast<std::size_t>(size));
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return costs[static_cast<std::size_t>(a)] > costs[static_cast<std::size_t>(b)]; });
        for (int k = 0; k < abandon && !tracker.should_stop(); ++k) {
            const auto w = static_cast<std::size_t>(order[static_cast<std::size_t>(k)]);
            if (static_cast<int>(w) == best_index()) continue;
            nests[w] = ops::least_precedences(pb, rng, p, feasible_space);
            costs[w] = tracker.evaluate(nests[w]);
        }
        if (polish_every > 0 && (it + 1) % polish_every == 0) {
            const auto b = static_cast<std::size_t>(best_index());
            costs[b] = ops::insertion_descent(pb, tracker, nests[b], costs[b], rng);
        }
        tracker.next_iteration();
    }
    tracker.set_final_population(costs);
    return tracker.finish();
}

SolveResult CuckooSearch::solve(const Problem& pb, const Objective& obj, const StopCondition& stop,
                                const SolverSettings& settings, Observer* observer) const {
    Rng rng(settings.seed);
    RunTracker tracker(pb, obj, stop, observer, settings.best_count);
    const bool feasible_space = settings.flag(ops::feasible_space);
    std::vector<std::vector<int>> nests;
    std::vector<double> costs;
    // Mishra and Deb 2017 starts from a random population, feasible or not.
    ops::initial_population(pb, tracker, rng, settings.integer(parameters::nests), feasible_space, nests, costs);
    return cuckoo_search_from(pb, settings, rng, tracker, std::move(nests), std::move(costs));
}

SolverInfo cuckoo_search_info() {
    using namespace cuckoo_parameters;
    return {
        .id = "cs",
        .name = "Discrete cuckoo search",
        .description = "Levy-flight eggs, abandonment of worst nests, least-precedences new eggs",
        .reference = "Mishra and Deb 2017 section 2.2",
        .traits = {.stochastic = true},
        .params = {nests, iterations, p_w, p, alpha, beta, levy, polish_every, ops::feasible_space},
        .presets = {{.name = "paper",
                     .values = {{nests.name, 10},
                                {iterations.name, 5000},
                                {p_w.name, 0.1},
                                {p.name, 0.9},
                                {alpha.name, 1},
                                {beta.name, 1.5},
                                {levy.name, 0},
                                {polish_every.name, 0},
                                {ops::feasible_space.name, 0}},
                     .note =
                         "Mishra and Deb 2017: 10 nests, p_w 0.1, p 0.9, elementwise Levy step with repair, raw permutations"}},
        .factory = [] { return std::make_unique<CuckooSearch>(); }};
}

}  // namespace asmplan
