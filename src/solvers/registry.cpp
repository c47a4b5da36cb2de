#include "solvers/registry.hpp"

#include <fmt/format.h>

#include <cmath>

#include "util/errors.hpp"
#include "solvers/ant_colony.hpp"
#include "solvers/branch_and_bound.hpp"
#include "solvers/cuckoo_search.hpp"
#include "solvers/exact.hpp"
#include "solvers/genetic_algorithm.hpp"
#include "solvers/genetic_simulated_annealing.hpp"
#include "solvers/harmony_search.hpp"
#include "solvers/improved_cuckoo_search.hpp"
#include "solvers/particle_swarm.hpp"
#include "solvers/iterated_local_search.hpp"
#include "solvers/random_search.hpp"
#include "solvers/shell_ant_colony.hpp"
#include "solvers/simulated_annealing.hpp"

namespace asmplan {

const std::vector<SolverInfo>& solver_registry() {
    const SolverTraits stochastic{false, false, true, true, true};
    const ParamSpec feasible_space{"feasible_space", 1, 0, 1, true,
                                   "1: construct and repair into the feasible space; 0: raw permutations as in the paper"};
    const std::vector<ParamSpec> cuckoo_params{
        {"nests", 10, 1, 10000, true, "number of nests"},
        {"iterations", 5000, 0, 1e9, true, "iterations (one cuckoo each)"},
        {"p_w", 0.1, 0, 1, false, "fraction of worst nests abandoned per iteration"},
        {"p", 0.9, 0, 1, false, "probability of the least-precedences rule in new eggs"},
        {"alpha", 1, 0, 1000, false, "Levy step scale"},
        {"beta", 1.5, 0.3, 1.99, false, "Levy exponent (Mantegna)"},
        {"levy", 1, 0, 1, true, "1: Levy-distributed number of feasible insert moves; 0: the paper's elementwise step"},
        {"polish_every", 50, 0, 1e9, true, "insertion descent on the best nest every k iterations (0: never)"},
        feasible_space};
    const std::map<std::string, double> cuckoo_paper{{"nests", 10}, {"iterations", 5000}, {"p_w", 0.1}, {"p", 0.9},
                                                     {"alpha", 1}, {"beta", 1.5}, {"levy", 0}, {"polish_every", 0},
                                                     {"feasible_space", 0}};
    std::vector<ParamSpec> ics_params = cuckoo_params;
    ics_params.insert(ics_params.begin() + 1, ParamSpec{"random_samples", 20, 1, 1e6, true,
                                                        "random feasible sequences per nest before its descent"});
    ics_params[2].default_value = 300;  // iterations, as in Murali et al. 2018
    std::map<std::string, double> ics_paper = cuckoo_paper;
    ics_paper["iterations"] = 300;
    ics_paper["random_samples"] = 20;
    ics_paper["feasible_space"] = 1;  // the random search of Murali et al. 2018 yields feasible sequences

    static const std::vector<SolverInfo> table{
        {"exact", "Exact dynamic programme",
         "DP over feasible partial sequences: proven optimum, number of optimal and feasible sequences",
         "beyond the papers (replaces the brute force of Lakshman and Yatindra 2017 Appendix [2])",
         {true, true, false, true, true},
         {{"max_memory_mb", 2048, 1, 1e6, false, "memory budget of the DP layers, in MB"},
          {"max_states", 1e10, 1, 1e10, true, "states kept at most (a budget that does not depend on the machine)"}},
         {},
         [] { return std::make_unique<ExactSolver>(); }},
        {"bnb", "Branch and bound",
         "depth-first branch and bound: admissible bounds for every objective term, dominance between prefixes with the same "
         "set and state, dead ends pruned; proves the optimum or reports a bound and the gap",
         "Gonggiatgul et al. 2023 (branch and bound for the sequential ordering problem)",
         {true, true, false, true, true},
         {{"max_memory_mb", 2048, 1, 1e6, false, "memory budget of the dominance memo, in MB"},
          {"warm_start", 0.05, 0, 0.9, false, "share of the time limit given to ils for the first incumbent"},
          {"polish", 0.2, 0, 0.9, false, "share of the time limit left to ils when the search cannot prove the optimum"},
          {"max_nodes", 0, 0, 1e15, true, "nodes searched at most (0: no limit)"}},
         {},
         [] { return std::make_unique<BranchAndBound>(); }},
        {"ga", "Genetic algorithm", "tournament selection, cut-and-crossfill crossover, swap mutation, elitism",
         "Lakshman and Yatindra 2017 'Genetic Algorithm', Appendix [3] (pyevolve GSimpleGA)", stochastic,
         {{"population", 16, 2, 1e6, true, "population size"},
          {"generations", 200, 0, 1e9, true, "generations"},
          {"crossover_rate", 0.9, 0, 1, false, "cut-and-crossfill probability"},
          {"mutation_rate", 0.1, 0, 1, false, "per gene: a swap (paper) or a feasible insert move (default)"},
          {"tournament", 3, 1, 1000, true, "tournament size"},
          {"elitism", 1, 0, 1000, true, "best individuals kept"},
          feasible_space},
         {{"paper", {{"population", 60}, {"generations", 200}, {"crossover_rate", 0.9}, {"mutation_rate", 0.02},
                     {"tournament", 2}, {"elitism", 1}, {"feasible_space", 0}},
           "Lakshman and Yatindra 2017: population 60, 200 generations, crossover 0.9, swap mutation 0.02, raw permutations"}},
         [] { return std::make_unique<GeneticAlgorithm>(); }},
        {"sa", "Simulated annealing", "Metropolis acceptance of moves under geometric cooling",
         "Shan et al. 2006 section 4.4", stochastic,
         {{"initial_temperature", 0, 0, 1e12, false, "T0; 0: from the objective's scale"},
          {"cooling", 0.9, 0.01, 0.9999, false, "T <- cooling * T per step"},
          {"markov_length", 25, 1, 1e9, true, "moves per temperature"},
          {"cooling_steps", 150, 0, 1e9, true, "number of temperatures"},
          feasible_space},
         {{"paper", {{"initial_temperature", 1000}, {"cooling", 0.85}, {"markov_length", 500}, {"cooling_steps", 150},
                     {"feasible_space", 0}},
           "Shan et al. 2006: T0 1000, Markov chain 500, 150 coolings, swap moves; cooling 0.85 assumed (not given)"}},
         [] { return std::make_unique<SimulatedAnnealing>(); }},
        {"gsa", "Genetic simulated annealing", "GA whose children are refined by annealing chains of sub-sequence moves",
         "Shan et al. 2006 section 3", stochastic,
         {{"population", 8, 2, 1e6, true, "population size"},
          {"generations", 500, 0, 1e9, true, "generations"},
          {"crossover_rate", 0.5, 0, 1, false, "cut-and-crossfill probability"},
          {"mutation_rate", 0.1, 0, 1, false, "swap probability per gene"},
          {"initial_temperature", 0, 0, 1e12, false, "T0; 0: from the objective's scale"},
          {"cooling", 0.75, 0.01, 0.9999, false, "T <- cooling * T per generation"},
          {"markov_length", 5, 0, 1e9, true, "annealing moves per child"},
          {"cooling_steps", 65, 0, 1e9, true, "coolings before the chains turn greedy"},
          feasible_space},
         {{"paper", {{"population", 24}, {"generations", 500}, {"crossover_rate", 0.5}, {"mutation_rate", 0.1},
                     {"initial_temperature", 100}, {"cooling", 0.75}, {"markov_length", 40}, {"cooling_steps", 65},
                     {"feasible_space", 0}},
           "Shan et al. 2006 4.5 schedule 2: population 24, pc 0.5, pm 0.1, T0 100, C 0.75, L 40, 65 coolings, 500 generations"}},
         [] { return std::make_unique<GeneticSimulatedAnnealing>(); }},
        {"cs", "Discrete cuckoo search", "Levy-flight eggs, abandonment of worst nests, least-precedences new eggs",
         "Mishra and Deb 2017 section 2.2", stochastic, cuckoo_params,
         {{"paper", cuckoo_paper, "Mishra and Deb 2017: 10 nests, p_w 0.1, p 0.9, elementwise Levy step with repair, raw permutations"}},
         [] { return std::make_unique<CuckooSearch>(); }},
        {"ics", "Improved cuckoo search", "cuckoo search started from random-search local optima", "Murali et al. 2018 section 2",
         stochastic, ics_params,
         {{"paper", ics_paper, "Murali et al. 2018: 300 iterations; cuckoo settings of Mishra and Deb 2017"}},
         [] { return std::make_unique<ImprovedCuckooSearch>(); }},
        {"aco", "Ant colony (Wang et al. 2005)", "ants over (part, direction) operations; eta 1 / 0.2; local and global updates",
         "Lakshman and Yatindra 2017 'Ant colony optimization' after Wang, Liu, Zhong 2005", stochastic,
         {{"ants", 10, 1, 1e6, true, "ants per iteration"},
          {"iterations", 200, 0, 1e9, true, "iterations"},
          {"beta", 2, 0, 100, false, "weight of the heuristic information"},
          {"rho", 0.1, 0, 1, false, "local evaporation"},
          {"gamma", 0.1, 0, 1, false, "global decay"},
          {"q", 1, 0, 1e9, false, "deposit Q / (R + 1)"},
          {"tau0", 1, 1e-9, 1e9, false, "initial pheromone"},
          {"eta_same", 1, 1e-9, 1e9, false, "eta when the direction is kept"},
          {"eta_changed", 0.2, 1e-9, 1e9, false, "eta when it changes"},
          {"tools", 1, 0, 1, true, "1: eta and R also count tool changes; 0: directions only (the paper)"}},
         {{"paper", {{"ants", 10}, {"iterations", 200}, {"beta", 2}, {"rho", 0.1}, {"gamma", 0.1}, {"q", 1}, {"tau0", 1},
                     {"eta_same", 1}, {"eta_changed", 0.2}, {"tools", 0}},
           "Wang et al. 2005 via Lakshman and Yatindra 2017: eta 1 / 0.2 on direction changes, R = reorientations"}},
         [] { return std::make_unique<AntColony>(); }},
        {"aco-shell", "Relation-matrix ant colony (enclosed shell)",
         "eq. 3 transition with the relation guidance rc (eq. 4) and look-ahead d; ACS updates; S = w1 D + w2 G + 1",
         "Song et al. 2014 section 4", stochastic,
         {{"ants", 10, 1, 1e6, true, "ants per iteration"},
          {"iterations", 100, 0, 1e9, true, "iterations"},
          {"alpha", 1, 0, 100, false, "weight of the pheromone tau"},
          {"beta", 2, 0, 100, false, "weight of the relation guidance factor rc (eq. 4)"},
          {"mu", 1, 0, 100, false, "weight of the assembly guidance factor d (0: ignore the look-ahead)"},
          {"rho", 0.1, 0, 1, false, "global update rate along the best sequence"},
          {"xi", 0.1, 0, 1, false, "local update rate towards tau0"},
          {"tau0", 0.01, 1e-9, 1e9, false, "initial pheromone"},
          {"q", 1, 0, 1e9, false, "deposit q / S of the global update"},
          {"q0", 0, 0, 1, false, "ACS exploitation: probability of taking the best-weighted part (0: eq. 3 alone)"},
          {"separation_factor", 0.2, 0, 1, false,
           "weight factor of a part that leaves the last part's subassembly unfinished (1: eq. 3 alone)"},
          {"w1", 1, 0, 1e9, false, "weight of redirections D in the deposit's S (eq. 5)"},
          {"w2", 1, 0, 1e9, false, "weight of separations G in the deposit's S (eq. 5)"}},
         {{"paper", {{"ants", 10}, {"iterations", 100}, {"q0", 0}, {"separation_factor", 1}},
           "Song et al. 2014 section 5: 10 ants, 100 iterations; its other parameters (Figure 6) are not in the text"}},
         [] { return std::make_unique<ShellAntColony>(); }},
        {"pso", "Discrete particle swarm", "swap-sequence velocities towards personal and swarm bests",
         "Lakshman and Yatindra 2017 'Particle swarm optimization' (made convergent)", stochastic,
         {{"particles", 20, 1, 1e6, true, "swarm size"},
          {"iterations", 200, 0, 1e9, true, "iterations"},
          {"w", 0.5, 0, 1, false, "probability of keeping each old swap"},
          {"c1", 0.5, 0, 1, false, "probability of each swap towards the personal best"},
          {"c2", 0.5, 0, 1, false, "probability of each swap towards the swarm best"},
          {"max_velocity", 16, 1, 1e6, true, "longest velocity (swaps)"},
          {"swap_velocity", 1, 0, 1, true, "1: swap sequences with repair; 0: the paper's integer update"}},
         {{"paper", {{"particles", 20}, {"iterations", 200}, {"w", 1}, {"c1", 1}, {"c2", 1}, {"max_velocity", 16},
                     {"swap_velocity", 0}},
           "Lakshman and Yatindra 2017: omega = phi_p = phi_g = 1 on integer positions, repeats repaired"}},
         [] { return std::make_unique<ParticleSwarm>(); }},
        {"ihs", "Improved harmony search", "opposition-based initial memory, pitch adjustment, local search",
         "Li et al. 2016 (Mishra and Deb 2017 ref. [12], its comparator)", stochastic,
         {{"hms", 10, 1, 1e6, true, "harmony memory size"},
          {"iterations", 5000, 0, 1e9, true, "improvisations"},
          {"hmcr", 0.9, 0, 1, false, "memory consideration rate"},
          {"par", 0.3, 0, 1, false, "pitch adjustment rate"},
          {"opposition", 1, 0, 1, true, "opposition-based initial memory"},
          {"local_search_every", 50, 0, 1e9, true, "insertion descent on the best harmony every k iterations (0: never)"},
          feasible_space},
         {{"paper", {{"hms", 10}, {"iterations", 5000}, {"hmcr", 0.9}, {"par", 0.3}, {"opposition", 1},
                     {"local_search_every", 50}, {"feasible_space", 0}},
           "features named in Mishra and Deb 2017 (OBL memory, local search); common HS values; raw permutations"}},
         [] { return std::make_unique<HarmonySearch>(); }},
        {"random", "Random search", "independent random feasible sequences: the baseline", "the control of every comparison",
         stochastic,
         {{"samples", 10000, 0, 1e12, true, "sequences drawn"}},
         {},
         [] { return std::make_unique<RandomSearch>(); }},
        {"ils", "Iterated local search",
         "precedence-preserving segment moves (Or-opt; SOP-3-exchange under travel alone) to a local optimum, random feasible kicks",
         "Gambardella and Dorigo 2000 (HAS-SOP local search); Lourenco et al. 2003 (iterated local search)", stochastic,
         {{"iterations", 1000000, 0, 1e9, true, "rounds without a better sequence before it stops (a time or evaluation limit usually ends it first)"},
          {"perturbation", 2, 1, 1000, true, "random feasible segment moves per kick"},
          {"max_segment", 8, 1, 64, true, "longest segment moved by the descent"},
          {"exchange_segment", 100, 1, 1e6, true, "travel alone: longest segment of an SOP-3-exchange"},
          {"turn_asymmetry", 0.25, -1, 1, false, "travel alone: exchanges and 2-opt moves may turn a segment around when the costs' asymmetry is at most this (-1: never, 1: always)"},
          {"kick_exchanges", 1, 1, 1000, true, "travel alone: random segment exchanges per kick"},
          {"rescan", 10, 0, 1e6, true, "travel alone: positions before a change scanned again"},
          {"acceptance", 0.04, 0, 1, false, "travel alone: a new local optimum within this share above the walk's best is accepted"},
          {"restart", 5000, 0, 1e9, true, "travel alone: rounds without a better sequence before the walk goes back to its best (0: never)"},
          {"big_kick", 0.2, 0, 1, false, "travel alone: share of kick moves of up to n/8 parts (the others move 1-2)"},
          {"fresh_start", 100000, 0, 1e9, true, "travel alone: rounds without a better sequence in a walk before a new walk starts from a random feasible order (0: never)"},
          {"greediness", 0.9, 0, 1, false, "share of greedy steps in the starting construction"}},
         {},
         [] { return std::make_unique<IteratedLocalSearch>(); }},
    };
    return table;
}

const SolverInfo& find_solver(const std::string& id) {
    for (const auto& info : solver_registry())
        if (info.id == id) return info;
    std::string ids;
    for (const auto& info : solver_registry()) ids += (ids.empty() ? "" : ", ") + info.id;
    throw UsageError(fmt::format("unknown algorithm '{}' (algorithms: {})", id, ids));
}

namespace {

const ParamSpec* find_param(const SolverInfo& info, const std::string& key) {
    for (const auto& p : info.params)
        if (p.name == key) return &p;
    return nullptr;
}

std::string param_names(const SolverInfo& info) {
    std::string names;
    for (const auto& p : info.params) names += (names.empty() ? "" : ", ") + p.name;
    return names.empty() ? "none" : names;
}

// The one check of a parameter value, for a preset's values as for --param.
void check_param(const SolverInfo& info, const ParamSpec& spec, double v, const std::string& text) {
    if (!std::isfinite(v)) throw UsageError(fmt::format("`{}.{}` must be a finite number; got {}", info.id, spec.name, text));
    if (spec.integer && std::floor(v) != v)
        throw UsageError(fmt::format("`{}.{}` must be an integer; got {}", info.id, spec.name, text));
    if (!(v >= spec.min && v <= spec.max))
        throw UsageError(fmt::format("`{}.{}` must lie in [{}, {}]; got {}", info.id, spec.name, spec.min, spec.max, text));
}

}  // namespace

void validate_presets(const SolverInfo& info) {
    for (const auto& preset : info.presets)
        for (const auto& [key, v] : preset.values) {
            const ParamSpec* spec = find_param(info, key);
            if (!spec)
                throw UsageError(fmt::format("algorithm '{}', preset '{}': no parameter '{}' (parameters: {})", info.id,
                                             preset.name, key, param_names(info)));
            check_param(info, *spec, v, fmt::format("{} (preset '{}')", v, preset.name));
        }
}

ParamValues resolve_params(const SolverInfo& info, const SolverOptions& options) {
    ParamValues values;
    for (const auto& p : info.params) values[p.name] = p.default_value;
    if (!options.preset.empty()) {
        const SolverPreset* preset = nullptr;
        for (const auto& p : info.presets)
            if (p.name == options.preset) preset = &p;
        if (!preset) {
            std::string names;
            for (const auto& p : info.presets) names += (names.empty() ? "" : ", ") + p.name;
            throw UsageError(fmt::format("algorithm '{}' has no preset '{}' (presets: {})", info.id, options.preset,
                                         names.empty() ? "none" : names));
        }
        validate_presets(info);
        for (const auto& [k, v] : preset->values) values[k] = v;
    }
    for (const auto& [key, text] : options.params) {
        const ParamSpec* spec = find_param(info, key);
        if (!spec)
            throw UsageError(fmt::format("algorithm '{}' has no parameter '{}' (parameters: {})", info.id, key, param_names(info)));
        double v = 0;
        try {
            std::size_t used = 0;
            v = std::stod(text, &used);
            if (used != text.size()) throw std::invalid_argument(text);
        } catch (const std::exception&) {
            throw UsageError(fmt::format("`{}.{}` must be a number; got '{}'", info.id, key, text));
        }
        check_param(info, *spec, v, text);
        values[key] = v;
    }
    return values;
}

SolveResult run_solver(const std::string& id, const Problem& problem, const Objective& objective, StopCondition stop,
                       const SolverOptions& options, Observer* observer) {
    const SolverInfo& info = find_solver(id);
    SolverSettings settings;
    settings.seed = options.seed;
    settings.max_solutions = options.max_solutions;
    settings.params = resolve_params(info, options);
    stop.start();
    const auto solver = info.factory();
    SolveResult result = solver->solve(problem, objective, stop, settings, observer);
    result.seed = options.seed;
    return result;
}

}  // namespace asmplan
