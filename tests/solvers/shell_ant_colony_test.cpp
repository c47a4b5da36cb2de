// SPDX-License-Identifier: Apache-2.0
// aco-shell (Song et al. 2014 section 4) on the rocker arm: at least as good as the exact optimum's
// value is impossible to beat, so "at least as good" means reaching it, on every seed.
#include "solvers/shell_ant_colony.hpp"

#include <gtest/gtest.h>

#include "io/product_json.hpp"
#include "objective/objective.hpp"
#include "solvers/registry.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

TEST(ShellAntColony, ReachesTheExactOptimumOnTheRockerArmOnThirtySeeds) {
    const Product product = read_product_file(testing::product_path("rocker_arm"));
    const Problem pb = compile_problem(product);
    const Objective song = make_objective("song", pb);
    const SolveResult best = run_solver("exact", pb, song, StopCondition{}, SolverOptions{});
    ASSERT_EQ(best.status, Status::Optimal);
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
        SolverOptions options;
        options.seed = seed;
        const SolveResult r = run_solver("aco-shell", pb, song, StopCondition{}, options);
        ASSERT_TRUE(r.metrics.feasible) << "seed " << seed;
        EXPECT_LE(r.value, best.value + 1e-9) << "seed " << seed;
        EXPECT_LE(r.evaluations, 1000u);  // 10 ants x 100 iterations
    }
}

TEST(ShellAntColony, ThePaperPresetAndTheSameSeedGiveTheSameSequence) {
    const Product product = read_product_file(testing::product_path("rocker_arm"));
    const Problem pb = compile_problem(product);
    const Objective song = make_objective("song", pb);
    SolverOptions options;
    options.seed = 7;
    options.preset = "paper";
    const SolveResult a = run_solver("aco-shell", pb, song, StopCondition{}, options);
    const SolveResult b = run_solver("aco-shell", pb, song, StopCondition{}, options);
    EXPECT_EQ(a.best, b.best);
    EXPECT_EQ(a.evaluations, b.evaluations);
    EXPECT_EQ(a.iterations, 100u);
}

TEST(ShellAntColony, TheLookAheadKeepsAntsOutOfDeadEnds) {
    // With d (mu > 0) an ant never places a part that leaves another with both sides closed,
    // so no ant meets a dead end; without it (mu = 0) some do, and take a feasible sequence
    // instead, which the result's message counts.
    const Product product = read_product_file(testing::product_path("rocker_arm"));
    const Problem pb = compile_problem(product);
    const Objective song = make_objective("song", pb);
    auto infeasible_ants = [&](const std::string& mu) {
        int bad = 0;
        for (std::uint64_t seed = 1; seed <= 5; ++seed) {
            SolverOptions options;
            options.seed = seed;
            options.params = {{"mu", mu}, {"iterations", "5"}};
            const SolveResult r = run_solver("aco-shell", pb, song, StopCondition{}, options);
            EXPECT_TRUE(r.metrics.feasible);
            bad += r.message.find("met a dead end") != std::string::npos ? 1 : 0;
        }
        return bad;
    };
    EXPECT_EQ(infeasible_ants("1"), 0);
    EXPECT_GT(infeasible_ants("0"), 0);
}

}  // namespace
}  // namespace asmplan
