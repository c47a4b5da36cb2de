// SPDX-License-Identifier: Apache-2.0
// Random search: independent random feasible sequences, the baseline every algorithm must beat.
//
// Each sample builds a sequence part by part, drawing uniformly among the parts that can be
// added next (so every sample is feasible). Not uniform over feasible sequences: orders with
// more choices early are drawn less often.
//
// Reference: the control of the comparisons; Murali et al. 2018 seeds its cuckoos from random search.
// Budget: one evaluation per sample.
#include "solvers/random_search.hpp"

#include "solvers/operators.hpp"

namespace asmplan {

namespace {
namespace parameters {
const ParamSpec samples{
    .name = "samples", .default_value = 10000, .min = 0, .max = 1e12, .integer = true, .meaning = "sequences drawn"};
}  // namespace parameters
}  // namespace

SolveResult RandomSearch::solve(const Problem& pb, const Objective& obj, const StopCondition& stop,
                                const SolverSettings& settings, Observer* observer) const {
    Rng rng(settings.seed);
    RunTracker tracker(pb, obj, stop, observer, settings.best_count);
    const auto samples = static_cast<std::uint64_t>(settings.value(parameters::samples));
    double sum = 0;
    for (std::uint64_t k = 0; k < samples && !tracker.should_stop(); ++k) {
        sum += tracker.evaluate(ops::random_feasible(pb, rng));
        tracker.next_iteration();
    }
    if (tracker.evaluations()) tracker.set_final_population({sum / static_cast<double>(tracker.evaluations())});
    return tracker.finish();
}

SolverInfo random_search_info() {
    return {.id = "random",
            .name = "Random search",
            .description = "independent random feasible sequences: the baseline",
            .reference = "the control of every comparison",
            .traits = {.stochastic = true},
            .params = {parameters::samples},
            .factory = [] { return std::make_unique<RandomSearch>(); }};
}

}  // namespace asmplan
