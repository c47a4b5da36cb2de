// SPDX-License-Identifier: Apache-2.0
// Improved harmony search: opposition-based initial memory, memory consideration with pitch
// adjustment, replacement of the worst harmony, and a local search.
//
// The harmony memory holds `hms` sequences. A new harmony takes, position by position, the
// value of a random memory member with probability hmcr (then, with probability par, the
// neighbouring value: v +- 1) or a random value; repeats are repaired. It replaces the worst
// member when better. The initial memory is the best hms of hms random harmonies and their
// opposites (value v -> n-1-v, opposition-based learning). Every `local_search_every`
// iterations the best harmony is improved by an insertion descent.
//
// Reference: Li, Qin, Zeng, Gao, Su 2016 (Mishra and Deb 2017 ref. [12]) as summarised in Mishra and Deb 2017
// section 1 and Lakshman and Yatindra 2017's literature review: OBL initial memory and a local search strategy.
// Their parameter values are not in the papers; the preset uses common harmony-search values
// (hms 10, hmcr 0.9, par 0.3) and Mishra and Deb 2017's 5,000 iterations (its IHS best came at 4,754).
//
// Departures in the defaults (feasible_space = 1): harmonies and opposites are repaired into the
// feasible space.
//
// Budget: one evaluation per iteration, plus the descents.
#include "solvers/harmony_search.hpp"

#include <algorithm>

#include "solvers/operators.hpp"

namespace asmplan {

namespace {
namespace parameters {
const ParamSpec hms{.name = "hms", .default_value = 10, .min = 1, .max = 1e6, .integer = true, .meaning = "harmony memory size"};
const ParamSpec iterations{
    .name = "iterations", .default_value = 5000, .min = 0, .max = 1e9, .integer = true, .meaning = "improvisations"};
const ParamSpec hmcr{.name = "hmcr", .default_value = 0.9, .min = 0, .max = 1, .meaning = "memory consideration rate"};
const ParamSpec par{.name = "par", .default_value = 0.3, .min = 0, .max = 1, .meaning = "pitch adjustment rate"};
const ParamSpec opposition{
    .name = "opposition", .default_value = 1, .min = 0, .max = 1, .integer = true, .meaning = "opposition-based initial memory"};
const ParamSpec local_search_every{.name = "local_search_every",
                                   .default_value = 50,
                                   .min = 0,
                                   .max = 1e9,
                                   .integer = true,
                                   .meaning = "insertion descent on the best harmony every k iterations (0: never)"};
const ParamSpec& feasible_space = ops::feasible_space;
}  // namespace parameters
}  // namespace

SolveResult HarmonySearch::solve(const Problem& pb, const Objective& obj, const StopCondition& stop,
                                 const SolverSettings& settings, Observer* observer) const {
    Rng rng(settings.seed);
    RunTracker tracker(pb, obj, stop, observer, settings.best_count);
    const int hms = std::max(1, settings.integer(parameters::hms));
    const int iterations = settings.integer(parameters::iterations);
    const double hmcr = settings.value(parameters::hmcr), par = settings.value(parameters::par);
    const bool feasible_space = settings.flag(parameters::feasible_space);
    const bool opposition = settings.flag(parameters::opposition);
    const int ls_every = settings.integer(parameters::local_search_every);
    std::uniform_real_distribution<double> unit(0, 1);
    std::uniform_int_distribution<int> value(0, std::max(0, pb.n - 1));
    std::uniform_int_distribution<int> member(0, hms - 1);

    // Preamble: the opposition-based initial memory.
    std::vector<std::pair<double, std::vector<int>>> candidates;
    for (int k = 0; k < hms && !tracker.should_stop(); ++k) {
        std::vector<int> h = feasible_space ? ops::random_feasible(pb, rng) : ops::random_permutation(pb.n, rng);
        if (opposition) {
            std::vector<int> opposite = h;
            for (int& v : opposite) v = pb.n - 1 - v;
            if (feasible_space) ops::repair_precedence(pb, opposite);
            candidates.emplace_back(tracker.evaluate(opposite), std::move(opposite));
        }
        candidates.emplace_back(tracker.evaluate(h), std::move(h));
    }
    std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    if (static_cast<int>(candidates.size()) > hms) candidates.resize(static_cast<std::size_t>(hms));
    std::vector<std::vector<int>> memory;
    std::vector<double> cost;
    for (auto& [c, h] : candidates) {
        memory.push_back(std::move(h));
        cost.push_back(c);
    }
    for (int it = 0; it < iterations && static_cast<int>(memory.size()) == hms && !tracker.should_stop(); ++it) {
        // Improvisation.
        std::vector<int> h(static_cast<std::size_t>(pb.n));
        for (int k = 0; k < pb.n; ++k) {
            int v;
            if (unit(rng) < hmcr) {
                v = memory[static_cast<std::size_t>(member(rng))][static_cast<std::size_t>(k)];
                if (unit(rng) < par) v = std::clamp(v + (unit(rng) < 0.5 ? -1 : 1), 0, pb.n - 1);
            } else {
                v = value(rng);
            }
            h[static_cast<std::size_t>(k)] = v;
        }
        ops::repair_permutation(h, pb.n);
        if (feasible_space) ops::repair_precedence(pb, h);
        const double c = tracker.evaluate(h);
        const auto worst = static_cast<std::size_t>(std::max_element(cost.begin(), cost.end()) - cost.begin());
        if (c < cost[worst]) {
            memory[worst] = std::move(h);
            cost[worst] = c;
        }
        if (ls_every > 0 && (it + 1) % ls_every == 0) {
            const auto best = static_cast<std::size_t>(std::min_element(cost.begin(), cost.end()) - cost.begin());
            cost[best] = ops::insertion_descent(pb, tracker, memory[best], cost[best], rng);
        }
        tracker.next_iteration();
    }
    tracker.set_final_population(cost);
    return tracker.finish();
}

SolverInfo harmony_search_info() {
    return {
        .id = "ihs",
        .name = "Improved harmony search",
        .description = "opposition-based initial memory, pitch adjustment, local search",
        .reference = "Li et al. 2016 (Mishra and Deb 2017 ref. [12], its comparator)",
        .traits = {.stochastic = true},
        .params = {parameters::hms, parameters::iterations, parameters::hmcr, parameters::par, parameters::opposition,
                   parameters::local_search_every, parameters::feasible_space},
        .presets = {{.name = "paper",
                     .values = {{parameters::hms.name, 10},
                                {parameters::iterations.name, 5000},
                                {parameters::hmcr.name, 0.9},
                                {parameters::par.name, 0.3},
                                {parameters::opposition.name, 1},
                                {parameters::local_search_every.name, 50},
                                {parameters::feasible_space.name, 0}},
                     .note =
                         "features named in Mishra and Deb 2017 (OBL memory, local search); common HS values; raw permutations"}},
        .factory = [] { return std::make_unique<HarmonySearch>(); }};
}

}  // namespace asmplan
