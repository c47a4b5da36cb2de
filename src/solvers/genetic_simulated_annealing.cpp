// SPDX-License-Identifier: Apache-2.0
// Genetic simulated annealing: a GA whose children are refined by annealing Markov chains of
// sub-sequence moves, under one cooling schedule for the whole population.
//
// Each generation: tournament selection, cut-and-crossfill with probability crossover_rate,
// swap mutation with probability mutation_rate, then for every child a Markov chain of
// `markov_length` sub-sequence moves (shift, reverse, or shift-and-reverse, Shan et al. 2006 section
// 3.2) accepted by the Metropolis rule at the current temperature; the child replaces its
// parent when accepted against it. After each generation T <- cooling * T until
// `cooling_steps` coolings, then the chains run greedily (T = 0).
//
// Reference: Shan et al. 2006 section 3 (procedure, generation mechanisms) and 4.5: population 24,
// crossover 0.5, mutation 0.1, T0 = 100, cooling 0.75, Markov chain length 40, 65 coolings,
// 500 generations (the second of its three schedules). `--preset paper`.
//
// Departures: the genome of Shan et al. 2006 also carries a tool and a direction per part (with their
// own mutation rates); asmplan decodes the best tool and direction for every order exactly
// (objective/metrics.hpp), so those genes are dropped — no choice they could make is better.
// In the defaults the population stays in the feasible space (crossover children are repaired;
// mutation moves a part to another feasible position, as in `ga`; the chains draw sub-sequence
// moves until one keeps the sequence feasible), and T0 follows the objective's scale (annealing::adaptive_temperature), as in
// `sa`. The paper
// favours mechanism 2 (reverse); moves are drawn shift 1/4, reverse 1/2, shift-and-reverse 1/4.
//
// Budget: population * (1 + markov_length) evaluations per generation.
#include "solvers/genetic_simulated_annealing.hpp"

#include "constraints/frontier.hpp"
#include "solvers/annealing_schedule.hpp"

namespace asmplan {

namespace {
namespace parameters {
const ParamSpec population{
    .name = "population", .default_value = 8, .min = 2, .max = 1e6, .integer = true, .meaning = "population size"};
const ParamSpec generations{
    .name = "generations", .default_value = 500, .min = 0, .max = 1e9, .integer = true, .meaning = "generations"};
const ParamSpec crossover_rate{
    .name = "crossover_rate", .default_value = 0.5, .min = 0, .max = 1, .meaning = "cut-and-crossfill probability"};
const ParamSpec mutation_rate{
    .name = "mutation_rate", .default_value = 0.1, .min = 0, .max = 1, .meaning = "swap probability per gene"};
const ParamSpec initial_temperature{
    .name = "initial_temperature", .default_value = 0, .min = 0, .max = 1e12, .meaning = "T0; 0: from the objective's scale"};
const ParamSpec cooling{
    .name = "cooling", .default_value = 0.75, .min = 0.01, .max = 0.9999, .meaning = "T <- cooling * T per generation"};
const ParamSpec markov_length{
    .name = "markov_length", .default_value = 5, .min = 0, .max = 1e9, .integer = true, .meaning = "annealing moves per child"};
const ParamSpec cooling_steps{.name = "cooling_steps",
                              .default_value = 65,
                              .min = 0,
                              .max = 1e9,
                              .integer = true,
                              .meaning = "coolings before the chains turn greedy"};
const ParamSpec& feasible_space = ops::feasible_space;
}  // namespace parameters
}  // namespace

namespace {

void subsequence_move(std::vector<int>& seq, Rng& rng) {
    const int n = static_cast<int>(seq.size());
    if (n < 2) return;
    std::uniform_int_distribution<int> pos(0, n - 1);
    int a = pos(rng), b = pos(rng);
    if (a > b) std::swap(a, b);
    const int kind = std::uniform_int_distribution<int>(0, 3)(rng);
    if (kind == 1 || kind == 2) {
        ops::reverse_subsequence(seq, a, b);
        if (kind == 2) return;
    }
    const int rest = n - (b - a + 1);
    const int to = std::uniform_int_distribution<int>(0, rest)(rng);
    if (kind == 3) ops::reverse_subsequence(seq, a, b);
    ops::shift_subsequence(seq, a, b, to);
}

// A sub-sequence move that keeps the sequence feasible: random moves are drawn until one is
// (a constraint check each); after 20 misses a single part moves instead.
void feasible_subsequence_move(const Problem& pb, std::vector<int>& seq, Rng& rng) {
    for (int attempt = 0; attempt < 20; ++attempt) {
        std::vector<int> trial = seq;
        subsequence_move(trial, rng);
        if (trial != seq && is_feasible(pb, trial)) {
            seq = std::move(trial);
            return;
        }
    }
    ops::random_feasible_move(pb, seq, rng);
}

}  // namespace

SolveResult GeneticSimulatedAnnealing::solve(const Problem& pb, const Objective& obj, const StopCondition& stop,
                                             const SolverSettings& settings, Observer* observer) const {
    Rng rng(settings.seed);
    RunTracker tracker(pb, obj, stop, observer, settings.best_count);
    const int size = std::max(2, settings.integer(parameters::population));
    const int generations = settings.integer(parameters::generations);
    const double pc = settings.value(parameters::crossover_rate), pm = settings.value(parameters::mutation_rate);
    const int chain = settings.integer(parameters::markov_length);
    const int coolings = settings.integer(parameters::cooling_steps);
    const double cooling = settings.value(parameters::cooling);
    const bool feasible_space = settings.flag(parameters::feasible_space);
    std::uniform_real_distribution<double> unit(0, 1);
    std::uniform_int_distribution<int> member(0, size - 1);

    std::vector<std::vector<int>> pop;
    std::vector<double> cost;
    ops::initial_population(pb, tracker, rng, size, feasible_space, pop, cost);
    double temperature = settings.value(parameters::initial_temperature);
    if (temperature <= 0 && !pop.empty())
        temperature = annealing::adaptive_temperature(pb, tracker, pop.front(), cost.front(), rng, 20);
    for (int g = 0; g < generations && static_cast<int>(pop.size()) == size && !tracker.should_stop(); ++g) {
        for (int k = 0; k < size && !tracker.should_stop(); ++k) {
            // Crossover and mutation build the chain's starting point from parent k and a mate.
            int mate = member(rng);
            const int rival = member(rng);
            if (cost[static_cast<std::size_t>(rival)] < cost[static_cast<std::size_t>(mate)]) mate = rival;
            std::vector<int> child = pop[static_cast<std::size_t>(k)];
            if (pb.n > 1 && unit(rng) < pc)
                child = ops::cut_crossfill(child, pop[static_cast<std::size_t>(mate)],
                                           std::uniform_int_distribution<int>(1, pb.n - 1)(rng));
            if (feasible_space) {
                ops::repair_precedence(pb, child);
                for (int gene = 0; gene < pb.n; ++gene)
                    if (unit(rng) < pm) ops::random_feasible_move(pb, child, rng);
            } else {
                ops::swap_mutation(child, pm, rng);
            }
            double child_cost = tracker.evaluate(child);
            // The annealing chain on the child.
            for (int m = 0; m < chain && !tracker.should_stop(); ++m) {
                std::vector<int> trial = child;
                if (feasible_space) feasible_subsequence_move(pb, trial, rng);
                else subsequence_move(trial, rng);
                const double c = tracker.evaluate(trial);
                if (annealing::accept(c - child_cost, temperature, rng)) {
                    child = std::move(trial);
                    child_cost = c;
                }
            }
            if (annealing::accept(child_cost - cost[static_cast<std::size_t>(k)], temperature, rng)) {
                pop[static_cast<std::size_t>(k)] = std::move(child);
                cost[static_cast<std::size_t>(k)] = child_cost;
            }
        }
        temperature = g + 1 < coolings ? temperature * cooling : 0.0;
        tracker.next_iteration();
    }
    tracker.set_final_population(cost);
    return tracker.finish();
}

SolverInfo genetic_simulated_annealing_info() {
    return {.id = "gsa",
            .name = "Genetic simulated annealing",
            .description = "GA whose children are refined by annealing chains of sub-sequence moves",
            .reference = "Shan et al. 2006 section 3",
            .traits = {.stochastic = true},
            .params = {parameters::population, parameters::generations, parameters::crossover_rate, parameters::mutation_rate,
                       parameters::initial_temperature, parameters::cooling, parameters::markov_length, parameters::cooling_steps,
                       parameters::feasible_space},
            .presets = {{.name = "paper",
                         .values = {{parameters::population.name, 24},
                                    {parameters::generations.name, 500},
                                    {parameters::crossover_rate.name, 0.5},
                                    {parameters::mutation_rate.name, 0.1},
                                    {parameters::initial_temperature.name, 100},
                                    {parameters::cooling.name, 0.75},
                                    {parameters::markov_length.name, 40},
                                    {parameters::cooling_steps.name, 65},
                                    {parameters::feasible_space.name, 0}},
                         .note = "Shan et al. 2006 4.5 schedule 2: population 24, pc 0.5, pm 0.1, T0 100, C 0.75, L 40, 65 "
                                 "coolings, 500 generations"}},
            .factory = [] { return std::make_unique<GeneticSimulatedAnnealing>(); }};
}

}  // namespace asmplan
