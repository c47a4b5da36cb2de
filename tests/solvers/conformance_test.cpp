// SPDX-License-Identifier: Apache-2.0
// Every solver of the registry: solves, solves again, stops when told, is deterministic per
// seed whatever the thread count, returns only feasible sequences, and keeps an honest history.
#include <algorithm>
#include <gtest/gtest.h>

#include <thread>

#include "constraints/frontier.hpp"
#include "io/product_json.hpp"
#include "util/errors.hpp"
#include "solvers/registry.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

class Conformance : public ::testing::TestWithParam<std::string> {};

struct Loaded {
    Product product;
    Problem pb;
    explicit Loaded(const std::string& name) : product(read_product_file(testing::product_path(name))) {
        pb = compile_problem(product);
    }
};

StopCondition budget(std::uint64_t evaluations) {
    StopCondition s;
    s.max_evaluations = evaluations;
    return s;
}

TEST_P(Conformance, ReturnsFeasibleSequencesOnThePapersProducts) {
    for (const std::string name : {"motor_drive", "punching_machine"}) {
        const Loaded l(name);
        const Objective o = make_objective("lakshman", l.pb);
        for (std::uint64_t seed = 1; seed <= 5; ++seed) {
            SolverOptions opt;
            opt.seed = seed;
            const SolveResult r = run_solver(GetParam(), l.pb, o, budget(2000), opt);
            ASSERT_EQ(r.best.size(), static_cast<std::size_t>(l.pb.n)) << name;
            EXPECT_TRUE(r.metrics.feasible) << name << " seed " << seed;
            EXPECT_TRUE(is_feasible(l.pb, r.best));
            EXPECT_NE(r.status, Status::Infeasible);
        }
    }
}

TEST_P(Conformance, SameSeedSameResultAloneOrInConcurrentThreads) {
    const Loaded l("punching_machine");
    const Objective o = make_objective("mishra-deb", l.pb);
    SolverOptions options;
    options.seed = 42;
    const SolveResult a = run_solver(GetParam(), l.pb, o, budget(3000), options);
    // Two solves of the same problem at once: no shared state between runs.
    SolveResult b, c;
    std::thread first([&] { b = run_solver(GetParam(), l.pb, o, budget(3000), options); });
    std::thread second([&] { c = run_solver(GetParam(), l.pb, o, budget(3000), options); });
    first.join();
    second.join();
    for (const SolveResult* r : {&b, &c}) {
        EXPECT_EQ(a.best, r->best);
        EXPECT_EQ(a.evaluations, r->evaluations);
        EXPECT_EQ(a.value, r->value);
    }
}

// Progress goes through the observer: shares of the budget in [0, 1] that never go back, and
// near the end when the run spent its whole budget.
TEST_P(Conformance, ReportsProgressThroughTheObserver) {
    struct Recorder final : Observer {
        std::vector<double> fractions;
        void on_progress(const Progress& p) override { fractions.push_back(p.fraction); }
    } recorder;
    const Loaded l("punching_machine");
    const SolveResult r =
        run_solver(GetParam(), l.pb, make_objective("lakshman", l.pb), budget(3000), SolverOptions{}, &recorder);
    ASSERT_FALSE(recorder.fractions.empty()) << "no progress reported";
    double last = 0;
    for (double f : recorder.fractions) {
        if (f < 0) continue;  // no budget the search can measure itself against
        EXPECT_LE(f, 1.0);
        EXPECT_GE(f, last) << "progress went back";
        last = f;
    }
    if (r.evaluations >= 3000 || r.status == Status::Optimal)
        EXPECT_GE(last, 0.9) << "the run ended, the progress did not say so";
}

// The traits are what the solver does: only a solver that proves optimality says Optimal, and
// then its optimum is the exact DP's; an exact one reports what it proved; one that is not
// stochastic gives the same answer whatever the seed.
TEST_P(Conformance, TraitsAreWhatTheSolverDoes) {
    const Loaded l("motor_drive");
    const Objective o = make_objective("lakshman", l.pb);
    const SolverTraits traits = find_solver(GetParam()).traits;
    SolverOptions one, other;
    one.seed = 1;
    other.seed = 977;
    const SolveResult a = run_solver(GetParam(), l.pb, o, budget(3000), one);
    const SolveResult b = run_solver(GetParam(), l.pb, o, budget(3000), other);
    if (a.status == Status::Optimal || b.status == Status::Optimal) EXPECT_TRUE(traits.proves_optimality);
    if (traits.proves_optimality) {
        EXPECT_EQ(a.status, Status::Optimal) << "twelve parts are proven at once";
        EXPECT_DOUBLE_EQ(a.cost, run_solver("exact", l.pb, o, StopCondition{}, SolverOptions{}).cost);
    }
    if (traits.exact) EXPECT_TRUE(a.exact.has_value());
    if (!traits.stochastic) {
        EXPECT_EQ(a.best, b.best);
        EXPECT_EQ(a.evaluations, b.evaluations);
    }
}

TEST_P(Conformance, StopNowGivesAPromptValidAnswer) {
    const Loaded l("punching_machine");
    const Objective o = make_objective("lakshman", l.pb);
    std::atomic<bool> stop_now{true};
    StopCondition stop;
    stop.stop_now = &stop_now;
    const SolveResult r = run_solver(GetParam(), l.pb, o, stop, SolverOptions{});
    EXPECT_LE(r.evaluations, 64u) << "a solver told to stop kept evaluating";
    if (!r.best.empty()) {
        EXPECT_EQ(r.best.size(), static_cast<std::size_t>(l.pb.n));
    }
}

TEST_P(Conformance, HistoryIsMonotoneAndEndsAtTheBest) {
    if (find_solver(GetParam()).traits.exact) GTEST_SKIP() << "an exact solver has no convergence history";
    const Loaded l("fourteen_component");
    const Objective o = make_objective("mishra-deb", l.pb);
    SolverOptions opt;
    opt.seed = 3;
    const SolveResult r = run_solver(GetParam(), l.pb, o, budget(5000), opt);
    ASSERT_FALSE(r.history.empty());
    for (std::size_t k = 1; k < r.history.size(); ++k) {
        EXPECT_LT(r.history[k].best_cost, r.history[k - 1].best_cost);
        EXPECT_GE(r.history[k].evaluations, r.history[k - 1].evaluations);
    }
    EXPECT_DOUBLE_EQ(r.history.back().best_cost, r.cost);
    EXPECT_EQ(r.history.back().evaluations, r.evaluations_to_best);
    EXPECT_LE(r.evaluations, 5000u);
}

TEST_P(Conformance, RespectsTheEvaluationBudget) {
    if (find_solver(GetParam()).traits.exact) GTEST_SKIP() << "an exact solver is bounded by time and memory";
    const Loaded l("motor_drive");
    const SolveResult r = run_solver(GetParam(), l.pb, make_objective("lakshman", l.pb), budget(123), SolverOptions{});
    EXPECT_LE(r.evaluations, 123u);
}

std::vector<std::string> all_ids() {
    std::vector<std::string> ids;
    for (const auto& info : solver_registry()) ids.push_back(info.id);
    return ids;
}

INSTANTIATE_TEST_SUITE_P(Registry, Conformance, ::testing::ValuesIn(all_ids()),
                         [](const auto& info) {
                             // Test names allow letters, digits and '_' only ("aco-shell" -> "aco_shell").
                             std::string name = info.param;
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

TEST(Registry, UnknownIdsAndParametersAreErrorsNamingTheValidOnes) {
    try {
        find_solver("nope");
        FAIL();
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("ga, sa, gsa, cs, ics, aco, aco-shell, pso, ihs, random"), std::string::npos) << e.what();
    }
    SolverOptions o;
    o.params["population"] = "1";
    try {
        resolve_params(find_solver("ga"), o);
        FAIL();
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("`ga.population` must lie in [2, 1000000]; got 1"), std::string::npos) << e.what();
    }
    o.params = {{"colour", "red"}};
    EXPECT_THROW(resolve_params(find_solver("sa"), o), std::exception);
    o.params.clear();
    o.preset = "nosuch";
    EXPECT_THROW(resolve_params(find_solver("sa"), o), std::exception);
}

TEST(Registry, EveryStochasticAlgorithmHasAPaperPreset) {
    for (const auto& info : solver_registry()) {
        // The baseline, the local search and branch and bound come from none of the five papers.
        if (!info.traits.stochastic || info.id == "random" || info.id == "ils" || info.id == "bnb") continue;
        bool found = false;
        for (const auto& p : info.presets) found = found || p.name == "paper";
        EXPECT_TRUE(found) << info.id;
        SolverOptions o;
        o.preset = "paper";
        EXPECT_NO_THROW(resolve_params(info, o)) << info.id;
    }
}

}  // namespace
}  // namespace asmplan

namespace asmplan {
namespace {

// Presets pass the checks of --param: every bundled one, and a broken one is refused by name.
TEST(Registry, PresetsAreValidatedLikeParameters) {
    for (const SolverInfo& info : solver_registry()) EXPECT_NO_THROW(validate_presets(info)) << info.id;
    SolverInfo broken = find_solver("ga");
    broken.presets = {{"wide", {{"population", 1}}, "below the minimum"}};
    try {
        validate_presets(broken);
        ADD_FAILURE() << "a preset below a parameter's range was accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("`ga.population` must lie in [2, 1000000]"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("preset 'wide'"), std::string::npos) << e.what();
    }
    broken.presets = {{"typo", {{"populaton", 10}}, ""}};
    EXPECT_THROW(validate_presets(broken), UsageError);
    SolverOptions nan;
    nan.params["crossover_rate"] = "nan";
    EXPECT_THROW(resolve_params(find_solver("ga"), nan), UsageError);
}

}  // namespace
}  // namespace asmplan
