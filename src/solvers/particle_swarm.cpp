// SPDX-License-Identifier: Apache-2.0
// Discrete particle swarm: positions are sequences, velocities are lists of swaps.
//
// For a particle at x with personal best p and swarm best g, the new velocity keeps each swap
// of the old one with probability w, then appends each swap of the swap sequence x -> p with
// probability c1 and of x -> g with probability c2 (a swap sequence a -> b is the list of
// transpositions that turns a into b, position by position); the position becomes x with the
// velocity applied, repaired into the feasible space.
//
//   x = 1 2 3 4, g = 3 1 2 4: swaps x -> g = (0,2) (1,2): 1 2 3 4 -> 3 2 1 4 -> 3 1 2 4
//
// Reference: Lakshman and Yatindra 2017 section "Particle swarm optimization", which writes the continuous
// update with omega = phi_p = phi_g = 1 on integer positions and then makes the positions
// distinct; the report states that it does not converge on the motor drive. `--preset paper`
// is that update (v <- round(v + r_p (p - x) + r_g (g - x)), x <- x + v, clamped, repeats
// repaired). The default is the swap-sequence form (Clerc 2004; Wang and Liu 2010, Mishra and Deb 2017
// ref. [8]) with repair, which converges: swaps towards the bests shrink as x approaches them.
//
// Budget: `particles` evaluations per iteration.
#include "solvers/particle_swarm.hpp"

#include <algorithm>
#include <cmath>

#include "solvers/operators.hpp"

namespace asmplan {

namespace {
namespace parameters {
const ParamSpec particles{
    .name = "particles", .default_value = 20, .min = 1, .max = 1e6, .integer = true, .meaning = "swarm size"};
const ParamSpec iterations{
    .name = "iterations", .default_value = 200, .min = 0, .max = 1e9, .integer = true, .meaning = "iterations"};
const ParamSpec w{.name = "w", .default_value = 0.5, .min = 0, .max = 1, .meaning = "probability of keeping each old swap"};
const ParamSpec c1{
    .name = "c1", .default_value = 0.5, .min = 0, .max = 1, .meaning = "probability of each swap towards the personal best"};
const ParamSpec c2{
    .name = "c2", .default_value = 0.5, .min = 0, .max = 1, .meaning = "probability of each swap towards the swarm best"};
const ParamSpec max_velocity{
    .name = "max_velocity", .default_value = 16, .min = 1, .max = 1e6, .integer = true, .meaning = "longest velocity (swaps)"};
const ParamSpec swap_velocity{.name = "swap_velocity",
                              .default_value = 1,
                              .min = 0,
                              .max = 1,
                              .integer = true,
                              .meaning = "1: swap sequences with repair; 0: the paper's integer update"};
}  // namespace parameters
}  // namespace

namespace {

using Swaps = std::vector<std::pair<int, int>>;

Swaps swaps_to(std::vector<int> x, const std::vector<int>& target) {
    Swaps swaps;
    std::vector<int> where(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) where[static_cast<std::size_t>(x[k])] = static_cast<int>(k);
    for (std::size_t k = 0; k < x.size(); ++k) {
        if (x[k] == target[k]) continue;
        const int j = where[static_cast<std::size_t>(target[k])];
        swaps.emplace_back(static_cast<int>(k), j);
        where[static_cast<std::size_t>(x[k])] = j;
        where[static_cast<std::size_t>(x[static_cast<std::size_t>(j)])] = static_cast<int>(k);
        std::swap(x[k], x[static_cast<std::size_t>(j)]);
    }
    return swaps;
}

}  // namespace

SolveResult ParticleSwarm::solve(const Problem& pb, const Objective& obj, const StopCondition& stop,
                                 const SolverSettings& settings, Observer* observer) const {
    Rng rng(settings.seed);
    RunTracker tracker(pb, obj, stop, observer, settings.best_count);
    const int size = std::max(1, settings.integer(parameters::particles));
    const int iterations = settings.integer(parameters::iterations);
    const double w = settings.value(parameters::w), c1 = settings.value(parameters::c1), c2 = settings.value(parameters::c2);
    const bool paper = !settings.flag(parameters::swap_velocity);
    const auto max_velocity = static_cast<std::size_t>(std::max(1, settings.integer(parameters::max_velocity)));
    std::uniform_real_distribution<double> unit(0, 1);

    std::vector<std::vector<int>> x, pbest;
    std::vector<double> cost, pbest_cost;
    std::vector<Swaps> v(static_cast<std::size_t>(size));
    std::vector<std::vector<double>> v_real(static_cast<std::size_t>(size), std::vector<double>(static_cast<std::size_t>(pb.n), 0.0));
    ops::initial_population(pb, tracker, rng, size, !paper, x, cost);
    pbest = x;
    pbest_cost = cost;
    auto gbest_index = [&] {
        return static_cast<std::size_t>(std::min_element(pbest_cost.begin(), pbest_cost.end()) - pbest_cost.begin());
    };
    for (int it = 0; it < iterations && static_cast<int>(x.size()) == size && !tracker.should_stop(); ++it) {
        for (std::size_t k = 0; k < x.size() && !tracker.should_stop(); ++k) {
            const std::vector<int> g = pbest[gbest_index()];
            if (paper) {
                const double rp = unit(rng), rg = unit(rng);
                for (std::size_t d = 0; d < x[k].size(); ++d) {
                    v_real[k][d] = std::round(v_real[k][d] + rp * (pbest[k][d] - x[k][d]) + rg * (g[d] - x[k][d]));
                    x[k][d] = std::clamp(static_cast<int>(x[k][d] + v_real[k][d]), 0, pb.n - 1);
                }
                ops::repair_permutation(x[k], pb.n);
            } else {
                Swaps next;
                for (const auto& s : v[k])
                    if (unit(rng) < w) next.push_back(s);
                for (const auto& s : swaps_to(x[k], pbest[k]))
                    if (unit(rng) < c1) next.push_back(s);
                for (const auto& s : swaps_to(x[k], g))
                    if (unit(rng) < c2) next.push_back(s);
                if (next.size() > max_velocity) next.resize(max_velocity);
                if (next.empty() && pb.n > 1) {
                    // A particle at both bests would stop; a random swap keeps it exploring.
                    std::uniform_int_distribution<int> pos(0, pb.n - 1);
                    next.emplace_back(pos(rng), pos(rng));
                }
                for (const auto& [a, b] : next) ops::swap_move(x[k], a, b);
                ops::repair_precedence(pb, x[k]);
                v[k] = std::move(next);
            }
            cost[k] = tracker.evaluate(x[k]);
            if (cost[k] < pbest_cost[k]) {
                pbest[k] = x[k];
                pbest_cost[k] = cost[k];
            }
        }
        tracker.next_iteration();
    }
    tracker.set_final_population(cost);
    return tracker.finish();
}

SolverInfo particle_swarm_info() {
    return {.id = "pso",
            .name = "Discrete particle swarm",
            .description = "swap-sequence velocities towards personal and swarm bests",
            .reference = "Lakshman and Yatindra 2017 'Particle swarm optimization' (made convergent)",
            .traits = {.stochastic = true},
            .params = {parameters::particles, parameters::iterations, parameters::w, parameters::c1, parameters::c2,
                       parameters::max_velocity, parameters::swap_velocity},
            .presets = {{.name = "paper",
                         .values = {{parameters::particles.name, 20},
                                    {parameters::iterations.name, 200},
                                    {parameters::w.name, 1},
                                    {parameters::c1.name, 1},
                                    {parameters::c2.name, 1},
                                    {parameters::max_velocity.name, 16},
                                    {parameters::swap_velocity.name, 0}},
                         .note = "Lakshman and Yatindra 2017: omega = phi_p = phi_g = 1 on integer positions, repeats repaired"}},
            .factory = [] { return std::make_unique<ParticleSwarm>(); }};
}

}  // namespace asmplan
