// SPDX-License-Identifier: Apache-2.0
// NSGA-II for the Pareto front of products the exact front cannot handle (more than 64 parts,
// the cycle time among the criteria, a label budget run out).
//
// Reference: Deb et al. 2002 (K. Deb, A. Pratap, S. Agarwal, T. Meyarivan), "A fast and elitist multiobjective genetic
// algorithm: NSGA-II", IEEE Transactions on Evolutionary Computation 6(2): the fast
// non-dominated sort (section III-A), the crowding distance (III-B), the crowded-comparison
// binary tournament and the elitist (mu + lambda) replacement by fronts, the last front cut by
// crowding distance (III-C).
//
// Departures, for sequences: individuals are feasible sequences (random feasible constructions,
// then cut-and-crossfill crossover repaired into the feasible space and a random feasible move
// as the mutation, solvers/operators.hpp), as the single-objective solvers' feasible space; a
// copy of a sequence already in the merged population ranks behind every distinct one, so the
// population does not fill with clones of one point (a common guard for discrete problems); and
// every sequence evaluated is offered to an archive of the non-dominated points met, which is the
// front returned (the population's first front is a subset of it).
#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>

#include "solvers/operators.hpp"
#include "solvers/pareto.hpp"

namespace asmplan {

namespace {
namespace parameters {
const ParamSpec population{
    .name = "population", .default_value = 100, .min = 4, .max = 100000, .integer = true, .meaning = "population size N"};
const ParamSpec generations{.name = "generations",
                            .default_value = 200,
                            .min = 1,
                            .max = 1e9,
                            .integer = true,
                            .meaning = "generations when no time or evaluation limit is given"};
const ParamSpec crossover{.name = "crossover", .default_value = 0.9, .min = 0, .max = 1, .meaning = "crossover probability"};
const ParamSpec mutation{
    .name = "mutation", .default_value = 0.2, .min = 0, .max = 1, .meaning = "mutation probability per child"};
}  // namespace parameters

struct Individual {
    std::vector<int> sequence;
    std::vector<double> values;
    int rank = 0;
    double crowding = 0;
    bool duplicate = false;
};

// Deb et al. 2002 section III-A: the fronts of `pop`, each a list of indices; copies last.
std::vector<std::vector<std::size_t>> sort_into_fronts(std::vector<Individual>& pop) {
    std::vector<std::vector<std::size_t>> fronts;
    std::vector<std::size_t> distinct, copies;
    for (std::size_t i = 0; i < pop.size(); ++i) (pop[i].duplicate ? copies : distinct).push_back(i);
    std::vector<std::vector<std::size_t>> dominated(pop.size());
    std::vector<int> count(pop.size(), 0);
    std::vector<std::size_t> current;
    for (std::size_t a : distinct) {
        for (std::size_t b : distinct) {
            if (dominates(pop[a].values, pop[b].values)) dominated[a].push_back(b);
            else if (dominates(pop[b].values, pop[a].values)) ++count[a];
        }
        if (count[a] == 0) current.push_back(a);
    }
    int rank = 0;
    while (!current.empty()) {
        std::vector<std::size_t> next;
        for (std::size_t a : current) {
            pop[a].rank = rank;
            for (std::size_t b : dominated[a])
                if (--count[b] == 0) next.push_back(b);
        }
        std::sort(next.begin(), next.end());
        fronts.push_back(std::move(current));
        current = std::move(next);
        ++rank;
    }
    if (!copies.empty()) {
        for (std::size_t c : copies) pop[c].rank = rank;
        fronts.push_back(copies);
    }
    return fronts;
}

// Section III-B: each member's crowding distance within its front.
void assign_crowding(std::vector<Individual>& pop, const std::vector<std::size_t>& front) {
    for (std::size_t i : front) pop[i].crowding = 0;
    if (front.empty()) return;
    const std::size_t d = pop[front.front()].values.size();
    std::vector<std::size_t> order = front;
    for (std::size_t m = 0; m < d; ++m) {
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return pop[a].values[m] < pop[b].values[m]; });
        const double low = pop[order.front()].values[m], high = pop[order.back()].values[m];
        pop[order.front()].crowding = pop[order.back()].crowding = std::numeric_limits<double>::infinity();
        if (high <= low) continue;
        for (std::size_t k = 1; k + 1 < order.size(); ++k)
            pop[order[k]].crowding += (pop[order[k + 1]].values[m] - pop[order[k - 1]].values[m]) / (high - low);
    }
}

bool crowded_better(const Individual& a, const Individual& b) {
    return a.rank < b.rank || (a.rank == b.rank && a.crowding > b.crowding);
}

class Archive {
public:
    void offer(const std::vector<int>& sequence, const std::vector<double>& values) {
        for (const ParetoPoint& p : points_)
            if (p.values == values || dominates(p.values, values)) return;
        points_.erase(
            std::remove_if(points_.begin(), points_.end(), [&](const ParetoPoint& p) { return dominates(values, p.values); }),
            points_.end());
        points_.push_back(ParetoPoint{values, sequence});
    }
    std::vector<ParetoPoint> front() const { return non_dominated(points_); }

private:
    std::vector<ParetoPoint> points_;
};

ParetoResult nsga2(const Problem& pb, const StopCondition& stop, const ParetoSettings& settings) {
    const auto size = static_cast<std::size_t>(settings.params.at(parameters::population.name));
    const auto generations = static_cast<std::uint64_t>(settings.params.at(parameters::generations.name));
    const double crossover_rate = settings.params.at(parameters::crossover.name);
    const double mutation_rate = settings.params.at(parameters::mutation.name);
    const bool budget_given = stop.max_seconds > 0 || stop.max_evaluations > 0 || stop.max_iterations > 0;
    Rng rng(settings.seed);
    std::uniform_real_distribution<double> unit(0, 1);
    Archive archive;
    ParetoResult result;
    result.seed = settings.seed;
    std::uint64_t generation = 0;
    auto should_stop = [&] {
        if (stop.reached(result.work, generation, std::numeric_limits<double>::infinity())) return true;
        return !budget_given && generation >= generations;
    };
    auto evaluated = [&](std::vector<int> sequence) {
        Individual ind;
        ind.values = settings.evaluate(sequence);
        ind.sequence = std::move(sequence);
        ++result.work;
        archive.offer(ind.sequence, ind.values);
        return ind;
    };
    std::vector<Individual> population;
    while (population.size() < size && !(population.size() >= 2 && should_stop()))
        population.push_back(evaluated(ops::random_feasible(pb, rng)));
    auto mark_copies = [](std::vector<Individual>& pop) {
        std::set<std::vector<int>> seen;
        for (Individual& ind : pop) ind.duplicate = !seen.insert(ind.sequence).second;
    };
    mark_copies(population);
    for (const auto& front : sort_into_fronts(population)) assign_crowding(population, front);
    std::uniform_int_distribution<std::size_t> pick(0, population.size() - 1);
    auto tournament = [&]() -> const Individual& {
        const Individual& a = population[pick(rng)];
        const Individual& b = population[pick(rng)];
        return crowded_better(b, a) ? b : a;
    };
    while (!should_stop()) {
        std::vector<Individual> merged = population;
        std::uniform_int_distribution<int> cut(1, std::max(1, pb.n - 1));
        for (std::size_t k = 0; k < size && !should_stop(); ++k) {
            const Individual& mom = tournament();
            const Individual& dad = tournament();
            std::vector<int> child = mom.sequence;
            if (unit(rng) < crossover_rate) {
                child = ops::cut_crossfill(mom.sequence, dad.sequence, cut(rng));
                ops::repair_precedence(pb, child);
            }
            if (unit(rng) < mutation_rate) ops::random_feasible_move(pb, child, rng);
            merged.push_back(evaluated(std::move(child)));
        }
        mark_copies(merged);
        const auto fronts = sort_into_fronts(merged);
        std::vector<Individual> next;
        for (const auto& front : fronts) {
            assign_crowding(merged, front);
            if (next.size() + front.size() <= size) {
                for (std::size_t i : front) next.push_back(merged[i]);
                continue;
            }
            std::vector<std::size_t> last = front;
            std::stable_sort(last.begin(), last.end(),
                             [&](std::size_t a, std::size_t b) { return merged[a].crowding > merged[b].crowding; });
            for (std::size_t i = 0; next.size() < size; ++i) next.push_back(merged[last[i]]);
            break;
        }
        population = std::move(next);
        ++generation;
    }
    result.front = archive.front();
    result.message = fmt::format("{} generations of {}", generation, size);
    result.seconds = stop.elapsed();
    return result;
}

}  // namespace

ParetoAlgorithmInfo nsga2_info() {
    return {.id = "nsga2",
            .name = "NSGA-II",
            .reference = "Deb et al. 2002 (NSGA-II), on feasible sequences",
            .exact = false,
            .params = {parameters::population, parameters::generations, parameters::crossover, parameters::mutation},
            .run = nsga2};
}

}  // namespace asmplan
