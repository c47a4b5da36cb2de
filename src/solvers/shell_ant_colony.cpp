// SPDX-License-Identifier: Apache-2.0
// The relation-matrix ant colony of Song et al. 2014 section 4 (Song, Song, Cheng 2014).
//
// An ant starts from the foundation and keeps a tabu list of the parts it has placed. Among the
// parts it may place now (allow_k: precedence met and a side of the shell open by equation 2,
// constraints/shell.hpp) it picks part j after part i with probability (equation 3)
//   P_ij = tau_ij^alpha rc_ij^beta d_ij^mu / sum over allow_k of the same,
// where rc_ij is the relation guidance factor of equation 4, read from (l_ij, n_ij) of the
// assembly relation matrix, and d_ij = 1 when every part still to be placed can still go in
// after j (has an open side against the assembly with j), 0 otherwise. Each step applies the
// local update tau_ij <- (1 - xi) tau_ij + xi tau0; after each iteration the global update
// tau_ij <- (1 - rho) tau_ij + rho q / S_best runs along the best-so-far sequence, with S the
// evaluation of equation 5, S = w1 D + w2 G + 1 (D redirections, G subassembly separations).
//
// The paper cites its ref. [15] for the two update rules without printing them; these are the
// rules of the ant colony system (Dorigo and Gambardella 1997) that reference follows. Its
// parameters are in Figure 6, which the text does not contain: only 10 ants and 100
// iterations are known (the `paper` preset); alpha, beta, mu, rho, xi and tau0 are asmplan's.
// Departures: the paper treats subassembly membership as a "priority condition" without saying
// how; by default a part that would leave the last part's subassembly unfinished has its weight
// multiplied by separation_factor (0.2), which `--preset paper` sets to 1 (equation 3 alone).
// ACS's exploitation rule (q0) is available and off by default. When every allowed part has probability 0 (rc = 0 or d = 0 throughout), the ant
// chooses by pheromone alone among the allowed parts with d = 1, or all allowed parts if none,
// instead of stopping; an ant at a dead end (no allowed part) takes a feasible sequence found
// once per run (ops::random_feasible, which ends in the feasibility search's witness). Ants are ranked by the objective chosen on the command line (the
// `song` preset is equation 5); the pheromone deposit always uses equation 5 with this
// solver's w1 and w2. On a product without a shell model rc is 1 everywhere.
//
// Budget: `ants` evaluations per iteration.
#include "solvers/shell_ant_colony.hpp"

#include <cmath>
#include <optional>

#include "constraints/frontier.hpp"
#include "solvers/operators.hpp"
#include "solvers/run_tracker.hpp"

namespace asmplan {

namespace {
namespace parameters {
const ParamSpec ants{.name = "ants", .default_value = 10, .min = 1, .max = 1e6, .integer = true, .meaning = "ants per iteration"};
const ParamSpec iterations{
    .name = "iterations", .default_value = 100, .min = 0, .max = 1e9, .integer = true, .meaning = "iterations"};
const ParamSpec alpha{.name = "alpha", .default_value = 1, .min = 0, .max = 100, .meaning = "weight of the pheromone tau"};
const ParamSpec beta{
    .name = "beta", .default_value = 2, .min = 0, .max = 100, .meaning = "weight of the relation guidance factor rc (eq. 4)"};
const ParamSpec mu{.name = "mu",
                   .default_value = 1,
                   .min = 0,
                   .max = 100,
                   .meaning = "weight of the assembly guidance factor d (0: ignore the look-ahead)"};
const ParamSpec rho{
    .name = "rho", .default_value = 0.1, .min = 0, .max = 1, .meaning = "global update rate along the best sequence"};
const ParamSpec xi{.name = "xi", .default_value = 0.1, .min = 0, .max = 1, .meaning = "local update rate towards tau0"};
const ParamSpec tau0{.name = "tau0", .default_value = 0.01, .min = 1e-9, .max = 1e9, .meaning = "initial pheromone"};
const ParamSpec q{.name = "q", .default_value = 1, .min = 0, .max = 1e9, .meaning = "deposit q / S of the global update"};
const ParamSpec q0{.name = "q0",
                   .default_value = 0,
                   .min = 0,
                   .max = 1,
                   .meaning = "ACS exploitation: probability of taking the best-weighted part (0: eq. 3 alone)"};
const ParamSpec separation_factor{
    .name = "separation_factor",
    .default_value = 0.2,
    .min = 0,
    .max = 1,
    .meaning = "weight factor of a part that leaves the last part's subassembly unfinished (1: eq. 3 alone)"};
const ParamSpec w1{
    .name = "w1", .default_value = 1, .min = 0, .max = 1e9, .meaning = "weight of redirections D in the deposit's S (eq. 5)"};
const ParamSpec w2{
    .name = "w2", .default_value = 1, .min = 0, .max = 1e9, .meaning = "weight of separations G in the deposit's S (eq. 5)"};
}  // namespace parameters
}  // namespace

double relation_guidance(int l, int n) {
    if (l == 2) return n >= 0 ? 1.0 : 0.8;
    if (l == 1) return n >= 0 ? 0.8 : 0.0;
    if (l == -2) return n == 0 ? 0.6 : n > 0 ? 0.4 : 0.2;
    if (l == -1) return n < 0 ? 0.4 : 0.0;
    return 0.0;
}

SolveResult ShellAntColony::solve(const Problem& pb, const Objective& obj, const StopCondition& stop,
                                  const SolverSettings& settings, Observer* observer) const {
    Rng rng(settings.seed);
    RunTracker tracker(pb, obj, stop, observer, settings.best_count);
    const int ants = std::max(1, settings.integer(parameters::ants));
    const int iterations = settings.integer(parameters::iterations);
    const double alpha = settings.value(parameters::alpha), beta = settings.value(parameters::beta),
                 mu = settings.value(parameters::mu);
    const double rho = settings.value(parameters::rho), xi = settings.value(parameters::xi),
                 tau0 = settings.value(parameters::tau0);
    const double w1 = settings.value(parameters::w1), w2 = settings.value(parameters::w2), q = settings.value(parameters::q),
                 q0 = settings.value(parameters::q0);
    const double separation_factor = pb.subassembly_mask.empty() ? 1.0 : settings.value(parameters::separation_factor);
    const int n = pb.n;
    const auto un = static_cast<std::size_t>(n);
    const int start = n;  // the row of the virtual start node
    std::vector<double> tau((un + 1) * un, tau0);
    auto edge = [&](int from, int to) -> double& { return tau[static_cast<std::size_t>(from) * un + static_cast<std::size_t>(to)]; };
    // rc^beta for every pair, once.
    std::vector<double> guidance((un + 1) * un, 1.0);
    if (!pb.relation.empty())
        for (std::size_t i = 0; i < un; ++i)
            for (std::size_t j = 0; j < un; ++j)
                guidance[i * un + j] = std::pow(relation_guidance(pb.relation[i][j].l, pb.relation[i][j].n), beta);
    std::uniform_real_distribution<double> unit(0, 1);

    std::vector<int> best_path;
    double best_s = 0;
    std::vector<double> last_costs;
    struct Choice {
        int part;
        double weight;
        bool lookahead;
    };
    std::vector<Choice> allowed;
    std::optional<std::vector<int>> fallback;
    std::uint64_t ants_run = 0, dead_ends = 0;
    // The first ant always runs: on a product of thousands of parts the set-up above can take
    // a short time limit, and a run should still end with a sequence of its own.
    for (int it = 0; it < iterations && (it == 0 || !tracker.should_stop()); ++it) {
        last_costs.clear();
        for (int a = 0; a < ants && ((it == 0 && a == 0) || !tracker.should_stop()); ++a) {
            std::vector<int> sequence;
            ++ants_run;
            Frontier frontier(pb);
            const PartSet& assembled = frontier.assembled();
            int node = start;
            while (static_cast<int>(sequence.size()) < n) {
                allowed.clear();
                double total = 0;
                for (int j = 0; j < n; ++j) {
                    if (!frontier.insertion_directions(j)) continue;
                    const bool d = frontier.leaves_all_free(j);
                    double w = std::pow(edge(node, j), alpha) * (node == start ? 1.0 : guidance[static_cast<std::size_t>(node) * un + static_cast<std::size_t>(j)]);
                    if (!d && mu > 0) w = 0;
                    if (node != start && pb.separation(node, j, assembled)) w *= separation_factor;
                    allowed.push_back({j, w, d});
                    total += w;
                }
                if (allowed.empty()) break;
                if (total <= 0) {
                    bool any_lookahead = false;
                    for (const Choice& c : allowed) any_lookahead = any_lookahead || c.lookahead;
                    for (Choice& c : allowed) {
                        c.weight = (c.lookahead || !any_lookahead) ? std::pow(edge(node, c.part), alpha) : 0.0;
                        total += c.weight;
                    }
                }
                int chosen = allowed.back().part;
                if (q0 > 0 && unit(rng) < q0) {
                    // ACS exploitation: the best-weighted part (the first of equal ones).
                    double top = -1;
                    for (const Choice& c : allowed)
                        if (c.weight > top) {
                            top = c.weight;
                            chosen = c.part;
                        }
                } else {
                    double r = unit(rng) * total;
                    for (const Choice& c : allowed) {
                        r -= c.weight;
                        if (r <= 0 && c.weight > 0) {
                            chosen = c.part;
                            break;
                        }
                    }
                }
                edge(node, chosen) = (1 - xi) * edge(node, chosen) + xi * tau0;
                sequence.push_back(chosen);
                frontier.add(chosen);
                node = chosen;
            }
            if (static_cast<int>(sequence.size()) < n) {
                // A dead end: the ant takes a feasible sequence instead (found once per run),
                // as the ant colony of Wang et al. 2005 does here, so the colony never ends
                // infeasible when a feasible sequence exists.
                if (!fallback) fallback = ops::random_feasible(pb, rng);
                sequence = *fallback;
                ++dead_ends;
            }
            const Metrics m = tracker.evaluate_metrics(sequence);
            last_costs.push_back(obj.cost(m));
            if (m.feasible) {
                const double s = w1 * m.direction_changes + w2 * m.separations + 1;
                if (best_path.empty() || s < best_s) {
                    best_s = s;
                    best_path = sequence;
                }
            }
        }
        if (!best_path.empty()) {
            int from = start;
            for (int to : best_path) {
                edge(from, to) = (1 - rho) * edge(from, to) + rho * q / best_s;
                from = to;
            }
        }
        tracker.next_iteration();
    }
    tracker.set_final_population(last_costs);
    SolveResult result = tracker.finish();
    if (dead_ends) result.message = ops::ants_at_dead_ends(dead_ends, ants_run);
    return result;
}

SolverInfo shell_ant_colony_info() {
    return {
        .id = "aco-shell",
        .name = "Relation-matrix ant colony (enclosed shell)",
        .description =
            "eq. 3 transition with the relation guidance rc (eq. 4) and look-ahead d; ACS updates; S = w1 D + w2 G + 1",
        .reference = "Song et al. 2014 section 4",
        .traits = {.stochastic = true},
        .params = {parameters::ants, parameters::iterations, parameters::alpha, parameters::beta, parameters::mu, parameters::rho,
                   parameters::xi, parameters::tau0, parameters::q, parameters::q0, parameters::separation_factor, parameters::w1,
                   parameters::w2},
        .presets =
            {{.name = "paper",
              .values = {{parameters::ants.name, 10},
                         {parameters::iterations.name, 100},
                         {parameters::q0.name, 0},
                         {parameters::separation_factor.name, 1}},
              .note =
                  "Song et al. 2014 section 5: 10 ants, 100 iterations; its other parameters (Figure 6) are not in the text"}},
        .factory = [] { return std::make_unique<ShellAntColony>(); }};
}

}  // namespace asmplan
