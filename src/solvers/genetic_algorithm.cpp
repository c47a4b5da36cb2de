// SPDX-License-Identifier: Apache-2.0
// Genetic algorithm: tournament selection, cut-and-crossfill crossover, swap mutation, elitism.
//
// The GA of Lakshman and Yatindra 2017 (pyevolve GSimpleGA): a population of sequences evolves by generations;
// parents are chosen by tournaments of `tournament` random individuals, children are made by
// cut-and-crossfill with probability `crossover_rate` (copies otherwise) and mutated by swaps
// with per-gene probability `mutation_rate`; the `elitism` best of the old generation replace
// the worst children when they are better.
//
// Reference: Lakshman and Yatindra 2017, section "Genetic Algorithm" and Appendix [3]: population 60, 200
// generations (150 for the motor drive), crossover 0.9, swap mutation 0.02, tournament.
// `--preset paper` is exactly that on raw permutations, scored by the chosen objective.
//
// Departures in the defaults (feasible_space = 1): the initial population is random feasible
// sequences, every child of the crossover is repaired into the feasible space
// (ops::repair_precedence), and mutation moves a part to another feasible position
// (ops::random_feasible_move, with probability mutation_rate per gene) instead of swapping two
// parts that the repair would often swap back; so no evaluation is spent on sequences that
// cannot be built. The population is 16 with tournaments of 3: more generations for the same
// evaluations and more selection pressure. A GA configured as in the paper reaches the punching
// machine's optimum only in a minority of runs (docs/solvers.md).
//
// Budget: `population` evaluations per generation.
#include "solvers/genetic_algorithm.hpp"

#include <algorithm>
#include <numeric>

#include "solvers/operators.hpp"

namespace asmplan {

namespace {
namespace parameters {
const ParamSpec population{
    .name = "population", .default_value = 16, .min = 2, .max = 1e6, .integer = true, .meaning = "population size"};
const ParamSpec generations{
    .name = "generations", .default_value = 200, .min = 0, .max = 1e9, .integer = true, .meaning = "generations"};
const ParamSpec crossover_rate{
    .name = "crossover_rate", .default_value = 0.9, .min = 0, .max = 1, .meaning = "cut-and-crossfill probability"};
const ParamSpec mutation_rate{.name = "mutation_rate",
                              .default_value = 0.1,
                              .min = 0,
                              .max = 1,
                              .meaning = "per gene: a swap (paper) or a feasible insert move (default)"};
const ParamSpec tournament{
    .name = "tournament", .default_value = 3, .min = 1, .max = 1000, .integer = true, .meaning = "tournament size"};
const ParamSpec elitism{
    .name = "elitism", .default_value = 1, .min = 0, .max = 1000, .integer = true, .meaning = "best individuals kept"};
const ParamSpec& feasible_space = ops::feasible_space;
}  // namespace parameters
}  // namespace

SolveResult GeneticAlgorithm::solve(const Problem& pb, const Objective& obj, const StopCondition& stop,
                                    const SolverSettings& settings, Observer* observer) const {
    Rng rng(settings.seed);
    RunTracker tracker(pb, obj, stop, observer, settings.best_count);
    const int size = std::max(2, settings.integer(parameters::population));
    const int generations = settings.integer(parameters::generations);
    const double pc = settings.value(parameters::crossover_rate), pm = settings.value(parameters::mutation_rate);
    const int tournament = std::max(1, settings.integer(parameters::tournament));
    const int elitism = settings.integer(parameters::elitism);
    const bool feasible_space = settings.flag(parameters::feasible_space);
    std::uniform_real_distribution<double> unit(0, 1);
    std::uniform_int_distribution<int> member(0, size - 1);

    // Preamble: the initial population.
    std::vector<std::vector<int>> pop;
    std::vector<double> cost;
    ops::initial_population(pb, tracker, rng, size, feasible_space, pop, cost);
    auto select = [&]() -> const std::vector<int>& {
        int best = member(rng);
        for (int t = 1; t < tournament; ++t) {
            const int c = member(rng);
            if (cost[static_cast<std::size_t>(c)] < cost[static_cast<std::size_t>(best)]) best = c;
        }
        return pop[static_cast<std::size_t>(best)];
    };
    // Main loop: one generation per iteration.
    for (int g = 0; g < generations && static_cast<int>(pop.size()) == size && !tracker.should_stop(); ++g) {
        std::vector<std::vector<int>> next;
        std::vector<double> next_cost;
        while (static_cast<int>(next.size()) < size && !tracker.should_stop()) {
            const std::vector<int>& mom = select();
            const std::vector<int>& dad = select();
            std::vector<int> sister = mom, brother = dad;
            if (pb.n > 1 && unit(rng) < pc) {
                const int cut = std::uniform_int_distribution<int>(1, pb.n - 1)(rng);
                sister = ops::cut_crossfill(mom, dad, cut);
                brother = ops::cut_crossfill(dad, mom, cut);
            }
            for (auto* child : {&sister, &brother}) {
                if (static_cast<int>(next.size()) >= size || tracker.should_stop()) break;
                if (feasible_space) {
                    ops::repair_precedence(pb, *child);
                    for (int gene = 0; gene < pb.n; ++gene)
                        if (unit(rng) < pm) ops::random_feasible_move(pb, *child, rng);
                } else {
                    ops::swap_mutation(*child, pm, rng);
                }
                next_cost.push_back(tracker.evaluate(*child));
                next.push_back(std::move(*child));
            }
        }
        if (static_cast<int>(next.size()) < size) break;
        // Elitism: the best of the old generation replace the worst children if better.
        std::vector<int> old_order(static_cast<std::size_t>(size)), new_order(static_cast<std::size_t>(size));
        std::iota(old_order.begin(), old_order.end(), 0);
        std::iota(new_order.begin(), new_order.end(), 0);
        std::stable_sort(old_order.begin(), old_order.end(), [&](int a, int b) { return cost[static_cast<std::size_t>(a)] < cost[static_cast<std::size_t>(b)]; });
        std::stable_sort(new_order.begin(), new_order.end(), [&](int a, int b) { return next_cost[static_cast<std::size_t>(a)] > next_cost[static_cast<std::size_t>(b)]; });
        for (int e = 0; e < elitism && e < size; ++e) {
            const auto o = static_cast<std::size_t>(old_order[static_cast<std::size_t>(e)]);
            const auto w = static_cast<std::size_t>(new_order[static_cast<std::size_t>(e)]);
            if (cost[o] < next_cost[w]) {
                next[w] = pop[o];
                next_cost[w] = cost[o];
            }
        }
        pop = std::move(next);
        cost = std::move(next_cost);
        tracker.next_iteration();
    }
    tracker.set_final_population(cost);
    return tracker.finish();
}

SolverInfo genetic_algorithm_info() {
    return {.id = "ga",
            .name = "Genetic algorithm",
            .description = "tournament selection, cut-and-crossfill crossover, swap mutation, elitism",
            .reference = "Lakshman and Yatindra 2017 'Genetic Algorithm', Appendix [3] (pyevolve GSimpleGA)",
            .traits = {.stochastic = true},
            .params = {parameters::population, parameters::generations, parameters::crossover_rate, parameters::mutation_rate,
                       parameters::tournament, parameters::elitism, parameters::feasible_space},
            .presets = {{.name = "paper",
                         .values = {{parameters::population.name, 60},
                                    {parameters::generations.name, 200},
                                    {parameters::crossover_rate.name, 0.9},
                                    {parameters::mutation_rate.name, 0.02},
                                    {parameters::tournament.name, 2},
                                    {parameters::elitism.name, 1},
                                    {parameters::feasible_space.name, 0}},
                         .note = "Lakshman and Yatindra 2017: population 60, 200 generations, crossover 0.9, swap mutation 0.02, "
                                 "raw permutations"}},
            .factory = [] { return std::make_unique<GeneticAlgorithm>(); }};
}

}  // namespace asmplan
