// SPDX-License-Identifier: Apache-2.0
// Simulated annealing over sequences with swap moves.
//
// One current sequence; at each temperature a Markov chain of `markov_length` random moves,
// each accepted by the Metropolis rule exp(-delta/T); then T <- cooling * T, for
// `cooling_steps` temperatures.
//
// Reference: Shan et al. 2006 section 4.4: T0 = 1000, Markov chain length 500, 150 cooling steps,
// swap moves on permutations. The paper gives no cooling factor for its SA; the preset uses
// 0.85, the slowest of its GSA schedules (section 4.5). `--preset paper` is that configuration.
//
// Departures in the defaults: the walk stays in the feasible space (random insert move, then
// ops::repair_precedence), and T0 is set from the objective's own scale (an average uphill move
// accepted with probability 1/2; annealing::adaptive_temperature) because a fixed T0 = 1000
// accepts every move of objectives whose values differ by 0.0005 — the reason the paper's SA
// ended infeasible.
//
// Budget: markov_length evaluations per temperature.
#include "solvers/simulated_annealing.hpp"

#include "solvers/annealing_schedule.hpp"

namespace asmplan {

namespace {
namespace parameters {
const ParamSpec initial_temperature{
    .name = "initial_temperature", .default_value = 0, .min = 0, .max = 1e12, .meaning = "T0; 0: from the objective's scale"};
const ParamSpec cooling{
    .name = "cooling", .default_value = 0.9, .min = 0.01, .max = 0.9999, .meaning = "T <- cooling * T per step"};
const ParamSpec markov_length{
    .name = "markov_length", .default_value = 25, .min = 1, .max = 1e9, .integer = true, .meaning = "moves per temperature"};
const ParamSpec cooling_steps{
    .name = "cooling_steps", .default_value = 150, .min = 0, .max = 1e9, .integer = true, .meaning = "number of temperatures"};
const ParamSpec& feasible_space = ops::feasible_space;
}  // namespace parameters
}  // namespace

SolveResult SimulatedAnnealing::solve(const Problem& pb, const Objective& obj, const StopCondition& stop,
                                      const SolverSettings& settings, Observer* observer) const {
    Rng rng(settings.seed);
    RunTracker tracker(pb, obj, stop, observer, settings.best_count);
    const bool feasible_space = settings.flag(parameters::feasible_space);
    const int chain = settings.integer(parameters::markov_length);
    const int steps = settings.integer(parameters::cooling_steps);
    const double cooling = settings.value(parameters::cooling);
    std::vector<int> current = feasible_space ? ops::random_feasible(pb, rng) : ops::random_permutation(pb.n, rng);
    double cost = tracker.evaluate(current);
    double temperature = settings.value(parameters::initial_temperature);
    if (temperature <= 0) temperature = annealing::adaptive_temperature(pb, tracker, current, cost, rng, 20);
    std::uniform_int_distribution<int> position(0, std::max(0, pb.n - 1));
    for (int s = 0; s < steps && !tracker.should_stop(); ++s) {
        for (int k = 0; k < chain && !tracker.should_stop(); ++k) {
            std::vector<int> trial = current;
            if (feasible_space) {
                ops::random_feasible_move(pb, trial, rng);
            } else {
                ops::swap_move(trial, position(rng), position(rng));
            }
            const double c = tracker.evaluate(trial);
            if (annealing::accept(c - cost, temperature, rng)) {
                current = std::move(trial);
                cost = c;
            }
        }
        temperature *= cooling;
        tracker.next_iteration();
    }
    tracker.set_final_population({cost});
    return tracker.finish();
}

SolverInfo simulated_annealing_info() {
    return {
        .id = "sa",
        .name = "Simulated annealing",
        .description = "Metropolis acceptance of moves under geometric cooling",
        .reference = "Shan et al. 2006 section 4.4",
        .traits = {.stochastic = true},
        .params = {parameters::initial_temperature, parameters::cooling, parameters::markov_length, parameters::cooling_steps,
                   parameters::feasible_space},
        .presets =
            {{.name = "paper",
              .values = {{parameters::initial_temperature.name, 1000},
                         {parameters::cooling.name, 0.85},
                         {parameters::markov_length.name, 500},
                         {parameters::cooling_steps.name, 150},
                         {parameters::feasible_space.name, 0}},
              .note = "Shan et al. 2006: T0 1000, Markov chain 500, 150 coolings, swap moves; cooling 0.85 assumed (not given)"}},
        .factory = [] { return std::make_unique<SimulatedAnnealing>(); }};
}

}  // namespace asmplan
