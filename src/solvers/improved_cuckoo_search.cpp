// SPDX-License-Identifier: Apache-2.0
// Improved cuckoo search: the cuckoo search of Mishra and Deb 2017 started from random-search local
// optima instead of random nests.
//
// Each initial nest is the best of `random_samples` random feasible sequences, then improved
// by an insertion descent to a local optimum; the cuckoo loop (cuckoo_search_from) follows.
//
// Reference: Murali et al. 2018 section 2 and Figure 1 ("by using random search algorithm a local
// optimal solution is assigned as the input"). The paper does not say how its random search
// reaches a local optimum; the descent over insert moves is asmplan's reading of it. The paper
// runs 300 iterations; `--preset paper` keeps its iteration count with the Mishra and Deb 2017 cuckoo
// settings.
//
// Budget: nests * (random_samples + a descent) evaluations up front, then as `cs`.
#include "solvers/improved_cuckoo_search.hpp"

#include "solvers/cuckoo_search.hpp"
#include "solvers/operators.hpp"

namespace asmplan {

namespace {
const ParamSpec random_samples{.name = "random_samples",
                               .default_value = 20,
                               .min = 1,
                               .max = 1e6,
                               .integer = true,
                               .meaning = "random feasible sequences per nest before its descent"};
// Murali et al. 2018 runs 300 iterations.
const double paper_iterations = 300;
}  // namespace

SolveResult ImprovedCuckooSearch::solve(const Problem& pb, const Objective& obj, const StopCondition& stop,
                                        const SolverSettings& settings, Observer* observer) const {
    Rng rng(settings.seed);
    RunTracker tracker(pb, obj, stop, observer, settings.best_count);
    std::vector<std::vector<int>> nests;
    std::vector<double> costs;
    for (int k = 0; k < settings.integer(cuckoo_parameters::nests) && !tracker.should_stop(); ++k) {
        std::vector<int> best;
        double best_cost = 0;
        for (int s = 0; s < std::max(1, settings.integer(random_samples)) && !tracker.should_stop(); ++s) {
            std::vector<int> seq = ops::random_feasible(pb, rng);
            const double c = tracker.evaluate(seq);
            if (best.empty() || c < best_cost) {
                best = std::move(seq);
                best_cost = c;
            }
        }
        if (best.empty()) break;
        best_cost = ops::insertion_descent(pb, tracker, best, best_cost, rng);
        nests.push_back(std::move(best));
        costs.push_back(best_cost);
    }
    return cuckoo_search_from(pb, settings, rng, tracker, std::move(nests), std::move(costs));
}

SolverInfo improved_cuckoo_search_info() {
    using namespace cuckoo_parameters;
    SolverInfo cuckoo = cuckoo_search_info();
    SolverPreset paper = cuckoo.presets.at(0);
    paper.values[iterations.name] = paper_iterations;
    paper.values[random_samples.name] = random_samples.default_value;
    paper.values[ops::feasible_space.name] = 1;  // the random search of Murali et al. 2018 yields feasible sequences
    paper.note = "Murali et al. 2018: 300 iterations; cuckoo settings of Mishra and Deb 2017";
    return {.id = "ics",
            .name = "Improved cuckoo search",
            .description = "cuckoo search started from random-search local optima",
            .reference = "Murali et al. 2018 section 2",
            .traits = {.stochastic = true},
            .params = {nests, random_samples, with_default(iterations, paper_iterations), p_w, p, alpha, beta, levy, polish_every,
                       ops::feasible_space},
            .presets = {paper},
            .factory = [] { return std::make_unique<ImprovedCuckooSearch>(); }};
}

}  // namespace asmplan
