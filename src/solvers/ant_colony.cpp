// SPDX-License-Identifier: Apache-2.0
// Ant colony over assembly operations (part, direction), after Wang et al. 2005.
//
// An operation (DO) is a part with one of its directions; the pheromone tau lives on pairs of
// consecutive operations (a 6n x 6n matrix plus a start row). An ant builds a sequence by
// choosing, among the operations feasible now, operation j after i with probability
// tau(i,j) * eta(i,j)^beta / sum, eta = eta_same when the direction does not change and
// eta_changed when it does (1 and 0.2). Every move applies the local update
// tau <- (1 - rho) tau + rho tau0; after each iteration all edges evaporate by gamma and the
// iteration-best ants deposit Q / (R + 1), R their reorientations.
//
// Reference: Lakshman and Yatindra 2017 section "Ant colony optimization" (Wang et al. 2005, steps 1-18, eq. 2-7).
// The paper works by disassembly from the interference matrices and outputs the reversed
// disassembly sequence. Constructing forward over the same feasibility (a part can join the
// assembled set along d when nothing there blocks it, or when its predecessors are placed)
// gives the same sequences in assembly order; asmplan builds forward, so one colony serves
// interference-based and precedence-based products. Disassembly never gets stuck where a
// feasible sequence exists (removal is monotone, docs/feasibility.md), so an ant building forward
// only takes an operation whose part leaves a completion (CompletionGuard): the same space of
// sequences as the paper's ants, with no dead end (before, an ant at a dead end took one fixed
// fallback sequence and deposited nothing). On products beyond ops::exact_guard_parts the guard
// costs too much per step, and ants walk unguarded as before.
//
// Departures in the defaults (tools = 1): eta also counts tool changes (eta_changed per kind of
// change) and R counts direction plus tool changes, so the ants see the whole objective of
// Lakshman and Yatindra 2017 rather than reorientations alone; `--preset paper` uses directions only. The number
// of ants is a parameter (the paper uses the number of initial feasible operations). Ants are
// ranked by the chosen objective; the directions they chose are then re-decoded optimally.
//
// Budget: `ants` evaluations per iteration.
#include "solvers/ant_colony.hpp"

#include <cmath>
#include <optional>
#include <unordered_map>

#include "constraints/disassembly.hpp"
#include "constraints/frontier.hpp"
#include "solvers/operators.hpp"

namespace asmplan {

namespace {
namespace parameters {
const ParamSpec ants{.name = "ants", .default_value = 10, .min = 1, .max = 1e6, .integer = true, .meaning = "ants per iteration"};
const ParamSpec iterations{
    .name = "iterations", .default_value = 200, .min = 0, .max = 1e9, .integer = true, .meaning = "iterations"};
const ParamSpec beta{.name = "beta", .default_value = 2, .min = 0, .max = 100, .meaning = "weight of the heuristic information"};
const ParamSpec rho{.name = "rho", .default_value = 0.1, .min = 0, .max = 1, .meaning = "local evaporation"};
const ParamSpec gamma{.name = "gamma", .default_value = 0.1, .min = 0, .max = 1, .meaning = "global decay"};
const ParamSpec q{.name = "q", .default_value = 1, .min = 0, .max = 1e9, .meaning = "deposit Q / (R + 1)"};
const ParamSpec tau0{.name = "tau0", .default_value = 1, .min = 1e-9, .max = 1e9, .meaning = "initial pheromone"};
const ParamSpec eta_same{
    .name = "eta_same", .default_value = 1, .min = 1e-9, .max = 1e9, .meaning = "eta when the direction is kept"};
const ParamSpec eta_changed{
    .name = "eta_changed", .default_value = 0.2, .min = 1e-9, .max = 1e9, .meaning = "eta when it changes"};
const ParamSpec tools{.name = "tools",
                      .default_value = 1,
                      .min = 0,
                      .max = 1,
                      .integer = true,
                      .meaning = "1: eta and R also count tool changes; 0: directions only (the paper)"};
}  // namespace parameters
}  // namespace

namespace {

// The pheromone of every pair of consecutive operations. A dense table of (6n + 1) x 6n entries
// takes 1.1 GB at 2,000 parts, and evaporating it every iteration touches all of it. Above
// `dense_limit` entries the table keeps only the edges the ants have touched; all the others
// still share one value, and evaporation multiplies one scale factor instead of every entry.
class Pheromone {
public:
    static constexpr std::size_t dense_limit = std::size_t{1} << 25;  // 256 MB of doubles

    Pheromone(std::size_t rows, std::size_t columns, double tau0) : columns_(columns), untouched_(tau0) {
        if (rows * columns <= dense_limit) dense_.assign(rows * columns, tau0);
    }
    double get(int from, int to) const {
        if (!dense_.empty()) return dense_[key(from, to)];
        const auto it = sparse_.find(key(from, to));
        return (it == sparse_.end() ? untouched_ : it->second) * scale_;
    }
    void set(int from, int to, double value) {
        if (!dense_.empty()) dense_[key(from, to)] = value;
        else sparse_[key(from, to)] = value / scale_;
    }
    void evaporate(double factor) {
        if (!dense_.empty()) {
            for (double& t : dense_) t *= factor;
            return;
        }
        scale_ *= factor;
        if (scale_ > 1e-100) return;
        for (auto& entry : sparse_) entry.second *= scale_;
        untouched_ *= scale_;
        scale_ = 1;
    }

private:
    std::size_t key(int from, int to) const {
        return static_cast<std::size_t>(from) * columns_ + static_cast<std::size_t>(to);
    }
    std::size_t columns_;
    std::vector<double> dense_;
    std::unordered_map<std::size_t, double> sparse_;
    double untouched_;
    double scale_ = 1;
};

}  // namespace

SolveResult AntColony::solve(const Problem& pb, const Objective& obj, const StopCondition& stop, const SolverSettings& settings,
                             Observer* observer) const {
    Rng rng(settings.seed);
    RunTracker tracker(pb, obj, stop, observer, settings.best_count);
    const int ants = std::max(1, settings.integer(parameters::ants));
    const int iterations = settings.integer(parameters::iterations);
    const double beta = settings.value(parameters::beta), rho = settings.value(parameters::rho),
                 gamma = settings.value(parameters::gamma);
    const double q = settings.value(parameters::q), tau0 = settings.value(parameters::tau0);
    const double eta_same = settings.value(parameters::eta_same), eta_changed = settings.value(parameters::eta_changed);
    const bool with_tools = settings.flag(parameters::tools);
    const int nodes = pb.n * direction_count;
    const int start = nodes;  // the virtual start node
    Pheromone tau(static_cast<std::size_t>(nodes) + 1, static_cast<std::size_t>(nodes), tau0);
    // eta^beta for the four values eta takes.
    const double eta_ratio = eta_changed / eta_same;
    const double weight_same = std::pow(eta_same, beta), weight_changed = std::pow(eta_changed, beta);
    const double weight_same_tool = std::pow(eta_same * eta_ratio, beta);
    const double weight_changed_tool = std::pow(eta_changed * eta_ratio, beta);
    std::uniform_real_distribution<double> unit(0, 1);

    struct Ant {
        std::vector<int> sequence;
        std::vector<int> path;  // operation nodes
        double cost = 0;
        int changes = 0;
    };
    std::vector<double> last_costs;
    std::optional<std::vector<int>> fallback;  // a feasible sequence for ants at a dead end
    std::uint64_t ants_run = 0, dead_ends = 0;
    for (int it = 0; it < iterations && !tracker.should_stop(); ++it) {
        std::vector<Ant> colony;
        for (int a = 0; a < ants && !tracker.should_stop(); ++a) {
            ++ants_run;
            Ant ant;
            // Guarded on products of up to ops::exact_guard_parts parts (its rule).
            {
                const bool exact = pb.n <= ops::exact_guard_parts;
                Frontier frontier(pb);
                CompletionGuard guard(pb, exact);
                int node = start;
                int dir = -1;
                std::uint64_t tool_run = 0;
                std::vector<std::pair<int, double>> options_list;
                while (static_cast<int>(ant.sequence.size()) < pb.n) {
                    options_list.clear();
                    double total = 0;
                    frontier.ready().for_each([&](int p) {
                        const std::uint8_t dirs = frontier.free_directions(p);
                        const bool tool_change =
                            with_tools && tool_run && !(tool_run & pb.tool_mask[static_cast<std::size_t>(p)]);
                        for (int d = 0; d < direction_count; ++d) {
                            if (!(dirs >> d & 1u)) continue;
                            const bool same = dir < 0 || d == dir;
                            const double eta_weight = tool_change ? (same ? weight_same_tool : weight_changed_tool)
                                                                  : (same ? weight_same : weight_changed);
                            const int to = p * direction_count + d;
                            const double w = tau.get(node, to) * eta_weight;
                            options_list.emplace_back(to, w);
                            total += w;
                        }
                    });
                    // Roulette wheel over the operations whose part leaves a completion: a part the
                    // guard refuses is taken out with all its directions and the wheel turns again,
                    // which is the same draw as over the allowed operations alone.
                    int chosen = -1;
                    while (!options_list.empty()) {
                        double r = unit(rng) * total;
                        chosen = options_list.back().first;
                        for (const auto& [to, w] : options_list) {
                            r -= w;
                            if (r <= 0) {
                                chosen = to;
                                break;
                            }
                        }
                        const int part = chosen / direction_count;
                        if (guard.allows(part)) break;
                        std::erase_if(options_list, [&](const std::pair<int, double>& o) { return o.first / direction_count == part; });
                        total = 0;
                        for (const auto& o : options_list) total += o.second;
                        chosen = -1;
                    }
                    if (chosen < 0) break;  // an infeasible product
                    tau.set(node, chosen, (1 - rho) * tau.get(node, chosen) + rho * tau0);
                    const int p = chosen / direction_count;
                    const int d = chosen % direction_count;
                    if (dir >= 0 && d != dir) ++ant.changes;
                    dir = d;
                    const std::uint64_t tools = pb.tool_mask[static_cast<std::size_t>(p)];
                    if (tool_run && !(tool_run & tools)) {
                        if (with_tools) ++ant.changes;
                        tool_run = tools;
                    } else {
                        tool_run = tool_run ? (tool_run & tools) : tools;
                    }
                    ant.sequence.push_back(p);
                    ant.path.push_back(chosen);
                    frontier.add(p);
                    guard.add(p);
                    node = chosen;
                }
            }
            if (static_cast<int>(ant.sequence.size()) < pb.n) {
                // Only unguarded (a large product) or on an infeasible one: the ant takes the
                // fallback, and its broken path deposits no pheromone.
                if (!fallback) fallback = ops::random_feasible(pb, rng);
                ant.sequence = *fallback;
                ++dead_ends;
                ant.path.clear();
            }
            ant.cost = tracker.evaluate(ant.sequence);
            colony.push_back(std::move(ant));
        }
        if (colony.empty()) break;
        // Global update: evaporation everywhere, deposits by the iteration-best ants.
        double best = colony.front().cost;
        for (const Ant& ant : colony) best = std::min(best, ant.cost);
        tau.evaporate(1 - gamma);
        for (const Ant& ant : colony) {
            if (ant.cost > best + 1e-12 * (1 + std::fabs(best))) continue;
            int from = start;
            for (int to : ant.path) {
                tau.set(from, to, tau.get(from, to) + q / (ant.changes + 1));
                from = to;
            }
        }
        last_costs.clear();
        for (const Ant& ant : colony) last_costs.push_back(ant.cost);
        tracker.next_iteration();
    }
    tracker.set_final_population(last_costs);
    SolveResult result = tracker.finish();
    if (dead_ends) result.message = ops::ants_at_dead_ends(dead_ends, ants_run);
    return result;
}

SolverInfo ant_colony_info() {
    return {
        .id = "aco",
        .name = "Ant colony (Wang et al. 2005)",
        .description = "ants over (part, direction) operations; eta 1 / 0.2; local and global updates",
        .reference = "Lakshman and Yatindra 2017 'Ant colony optimization' after Wang, Liu, Zhong 2005",
        .traits = {.stochastic = true},
        .params = {parameters::ants, parameters::iterations, parameters::beta, parameters::rho, parameters::gamma, parameters::q,
                   parameters::tau0, parameters::eta_same, parameters::eta_changed, parameters::tools},
        .presets =
            {{.name = "paper",
              .values = {{parameters::ants.name, 10},
                         {parameters::iterations.name, 200},
                         {parameters::beta.name, 2},
                         {parameters::rho.name, 0.1},
                         {parameters::gamma.name, 0.1},
                         {parameters::q.name, 1},
                         {parameters::tau0.name, 1},
                         {parameters::eta_same.name, 1},
                         {parameters::eta_changed.name, 0.2},
                         {parameters::tools.name, 0}},
              .note = "Wang et al. 2005 via Lakshman and Yatindra 2017: eta 1 / 0.2 on direction changes, R = reorientations"}},
        .factory = [] { return std::make_unique<AntColony>(); }};
}

}  // namespace asmplan
