// SPDX-License-Identifier: Apache-2.0
// Products whose feasible space is one sequence: a hidden random order pi, and part pi_k,
// moved along any direction, collides with every part placed after it in pi. Any other order
// strands a part behind one that blocks it. A constructive algorithm that meets such a dead end
// must still return the one feasible sequence.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "constraints/feasibility.hpp"
#include "constraints/problem.hpp"
#include "solvers/registry.hpp"
#include "../support/random_product.hpp"

namespace asmplan {
namespace {

Product one_way_product(int n, std::uint64_t seed, std::vector<int>& order) {
    std::mt19937_64 rng(seed);
    order.resize(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) order[static_cast<std::size_t>(k)] = k;
    std::shuffle(order.begin(), order.end(), rng);
    Product p;
    p.name = "one_way";
    p.source = "generated";
    p.precedence.assign(static_cast<std::size_t>(n), std::vector<int>(static_cast<std::size_t>(n), 0));
    p.stability = p.precedence;
    IntMatrix blocked = p.precedence;
    for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b) blocked[static_cast<std::size_t>(order[static_cast<std::size_t>(a)])][static_cast<std::size_t>(order[static_cast<std::size_t>(b)])] = 1;
    for (Direction d : all_directions) p.interference[d] = blocked;
    for (int i = 0; i < n; ++i) {
        Part part;
        part.id = i + 1;
        part.name = "p" + std::to_string(i + 1);
        p.parts.push_back(part);
    }
    return p;
}

TEST(NarrowSpace, EveryHeuristicReturnsTheOneFeasibleSequenceOfTenParts) {
    std::vector<int> order;
    const Problem pb = compile_problem(one_way_product(10, 4, order));
    const FeasibilityReport check = find_feasible_sequence(pb);
    ASSERT_TRUE(check.witness.has_value());
    ASSERT_EQ(*check.witness, order);
    for (const auto& info : solver_registry()) {
        if (info.id == "aco-shell") continue;
        for (std::uint64_t seed = 1; seed <= (info.id == "aco" ? 20u : 3u); ++seed) {
            SolverOptions o;
            o.seed = seed;
            StopCondition stop;
            stop.max_evaluations = 3000;
            const SolveResult r = run_solver(info.id, pb, make_objective("lakshman", pb), stop, o);
            EXPECT_EQ(r.best, order) << info.id << " seed " << seed;
            EXPECT_TRUE(r.metrics.feasible) << info.id << " seed " << seed;
        }
    }
}

TEST(NarrowSpace, LargerOnesAreFoundByEveryAlgorithmAndProvenByTheExactOnes) {
    // The sanitizer run takes the smaller product alone (tests/support/random_product.hpp).
    const std::vector<int> sizes = testing::sanitizer_subset() ? std::vector<int>{25} : std::vector<int>{25, 40};
    for (int n : sizes) {
        std::vector<int> order;
        const Problem pb = compile_problem(one_way_product(n, 9, order));
        const FeasibilityReport check = find_feasible_sequence(pb);
        ASSERT_TRUE(check.witness.has_value()) << n << ": " << check.reason;
        EXPECT_EQ(*check.witness, order) << n;
        for (const auto& info : solver_registry()) {
            SolverOptions o;
            o.seed = 2;
            StopCondition stop;
            stop.max_evaluations = 2000;
            const SolveResult r = run_solver(info.id, pb, make_objective("lakshman", pb), stop, o);
            EXPECT_EQ(r.best, order) << info.id << " n " << n;
            // The exact solvers prove it: the dead ends are never kept.
            if (info.traits.exact) EXPECT_EQ(r.status, Status::Optimal) << info.id << " n " << n;
        }
    }
}

TEST(NarrowSpace, GeneratedProductsWithFewCompletableSetsMeetNoDeadEnd) {
    // Dense interference with one hidden feasible order kept: a few hundred DP states out of
    // 2^24 sets (bench/narrow_space.py measures how often each algorithm reaches the optimum).
    for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(testing::random_cases(6)); ++seed) {
        testing::RandomProductOptions options;
        options.parts = 24;
        options.tools = 4;
        options.interference = true;
        options.interference_density = 0.3;
        options.keep_feasible = true;
        const Problem pb = compile_problem(testing::random_product(seed, options));
        const Objective objective = make_objective("lakshman", pb);
        const SolveResult exact = run_solver("exact", pb, objective, StopCondition{}, SolverOptions{});
        ASSERT_EQ(exact.status, Status::Optimal) << seed;
        for (const std::string algorithm : {"aco", "pso"})
            for (std::uint64_t run = 1; run <= 3; ++run) {
                SolverOptions o;
                o.seed = run;
                StopCondition stop;
                stop.max_evaluations = 2000;
                const SolveResult r = run_solver(algorithm, pb, objective, stop, o);
                SCOPED_TRACE(algorithm + " product " + std::to_string(seed) + " run " + std::to_string(run));
                EXPECT_TRUE(r.metrics.feasible);
                // Every ant and particle was built in the completable space: none took a fallback.
                EXPECT_EQ(r.message.find("dead end"), std::string::npos) << r.message;
                EXPECT_GE(r.cost, exact.cost - 1e-12);
            }
    }
}

}  // namespace
}  // namespace asmplan
