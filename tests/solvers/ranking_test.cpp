// SPDX-License-Identifier: Apache-2.0
// The K best sequences (--best K) against a brute force: every feasible sequence of a bundled
// product enumerated, its cost taken from the evaluator, the distinct costs sorted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "io/product_json.hpp"
#include "solvers/registry.hpp"
#include "util/errors.hpp"
#include "../support/feasible_sequences.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

bool same(double a, double b) { return std::fabs(a - b) <= 1e-9 * (1 + std::fabs(a) + std::fabs(b)); }

// The distinct objective costs of every feasible sequence, least first (at most `keep`), each
// complete sequence priced by evaluate().
std::vector<double> brute_force_costs(const Problem& pb, const Objective& objective, std::size_t keep) {
    std::set<double> costs;
    testing::for_each_feasible_sequence(pb, [&](const std::vector<int>& sequence) {
        const Metrics m = evaluate(pb, sequence);
        EXPECT_TRUE(m.feasible);
        costs.insert(objective.cost(m));
        if (costs.size() > keep) costs.erase(std::prev(costs.end()));
    });
    std::vector<double> distinct;
    for (double c : costs)
        if (distinct.empty() || !same(distinct.back(), c)) distinct.push_back(c);
    return distinct;
}

SolveResult ranked(const std::string& algorithm, const Problem& pb, const Objective& objective, int best) {
    SolverOptions options;
    options.best_count = best;
    return run_solver(algorithm, pb, objective, StopCondition{}, options);
}

// The bundled products whose feasible sequences can be enumerated (the rocker arm has 3.1e12).
const char* const enumerable[] = {"wall_rack", "motor_drive", "fourteen_component", "punching_machine", "eccentric_milling"};

TEST(Ranking, ExactSolversGiveTheBruteForcesBestValues) {
    for (const char* name : enumerable) {
        const Product product = read_product_file(testing::product_path(name));
        const Problem pb = compile_problem(product);
        // The product's own objective, and one with more distinct values (stability and
        // operation types besides the changes).
        for (const std::string spec :
             {std::string("lakshman"), std::string("weighted:direction=1,tool=2,operation=1,stability=0.25")}) {
            const Objective objective = make_objective(spec, pb);
            const std::vector<double> expected = brute_force_costs(pb, objective, 10);
            ASSERT_FALSE(expected.empty()) << name;
            for (const std::string algorithm : {"exact", "bnb"})
                for (int k = 1; k <= 10; ++k) {
                    const SolveResult r = ranked(algorithm, pb, objective, k);
                    SCOPED_TRACE(std::string(name) + " " + spec + " " + algorithm + " K=" + std::to_string(k));
                    ASSERT_EQ(r.status, Status::Optimal);
                    if (k == 1) {
                        EXPECT_TRUE(r.ranked.empty());
                        EXPECT_TRUE(same(r.cost, expected.front()));
                        continue;
                    }
                    EXPECT_TRUE(r.ranking_proven);
                    ASSERT_EQ(r.ranked.size(), std::min<std::size_t>(static_cast<std::size_t>(k), expected.size()));
                    EXPECT_EQ(r.ranked.front().sequence, r.best);
                    for (std::size_t i = 0; i < r.ranked.size(); ++i) {
                        // The cost is recomputed from the sequence by finish_result: the traced
                        // sequence really has the value.
                        const Metrics m = evaluate(pb, r.ranked[i].sequence);
                        EXPECT_TRUE(m.feasible) << "rank " << i + 1;
                        EXPECT_TRUE(same(objective.cost(m), expected[i]))
                            << "rank " << i + 1 << ": " << objective.cost(m) << " vs " << expected[i];
                    }
                }
        }
    }
}

TEST(Ranking, TheDynamicProgrammeAndTheBranchAndBoundAgreeBeyondABruteForce) {
    // The rocker arm's 3.1e12 feasible sequences are beyond enumeration: two exact methods that
    // share no code but the step cost rank them.
    const Problem pb = compile_problem(read_product_file(testing::product_path("rocker_arm")));
    const Objective objective = make_objective("song", pb);
    const SolveResult dp = ranked("exact", pb, objective, 10);
    const SolveResult bnb = ranked("bnb", pb, objective, 10);
    ASSERT_TRUE(dp.ranking_proven);
    ASSERT_TRUE(bnb.ranking_proven);
    ASSERT_EQ(dp.ranked.size(), 10u);
    ASSERT_EQ(bnb.ranked.size(), 10u);
    for (std::size_t i = 0; i < 10; ++i) {
        EXPECT_TRUE(same(dp.ranked[i].cost, bnb.ranked[i].cost)) << "rank " << i + 1;
        EXPECT_TRUE(evaluate(pb, dp.ranked[i].sequence).feasible);
        EXPECT_TRUE(evaluate(pb, bnb.ranked[i].sequence).feasible);
        if (i > 0) EXPECT_LT(dp.ranked[i - 1].cost, dp.ranked[i].cost);
    }
}

TEST(Ranking, FewerValuesThanAskedAreAllGiven) {
    // Far fewer distinct values than 50 (the brute force says how many): each is given once.
    const Problem pb = compile_problem(read_product_file(testing::product_path("wall_rack")));
    const Objective objective = make_objective("lakshman", pb);
    const std::vector<double> expected = brute_force_costs(pb, objective, 100);
    const SolveResult r = ranked("exact", pb, objective, 50);
    EXPECT_EQ(r.ranked.size(), expected.size());
}

TEST(Ranking, HeuristicsGiveDistinctFeasibleSequencesBestFirst) {
    const Problem pb = compile_problem(read_product_file(testing::product_path("punching_machine")));
    const Objective objective = make_objective("weighted:direction=1,tool=2,operation=1,stability=0.25", pb);
    for (const std::string algorithm : {"ga", "ils", "cs", "aco"}) {
        SolverOptions options;
        options.best_count = 8;
        options.seed = 5;
        StopCondition stop;
        stop.max_evaluations = 3000;
        const SolveResult r = run_solver(algorithm, pb, objective, stop, options);
        SCOPED_TRACE(algorithm);
        ASSERT_EQ(r.ranked.size(), 8u);
        EXPECT_FALSE(r.ranking_proven);
        EXPECT_EQ(r.ranked.front().sequence, r.best);
        std::set<std::vector<int>> seen;
        for (std::size_t i = 0; i < r.ranked.size(); ++i) {
            EXPECT_TRUE(evaluate(pb, r.ranked[i].sequence).feasible);
            EXPECT_TRUE(seen.insert(r.ranked[i].sequence).second) << "rank " << i + 1 << " repeats a sequence";
            if (i > 0) EXPECT_LE(r.ranked[i - 1].cost, r.ranked[i].cost);
        }
        // The same seed gives the same ranking.
        const SolveResult again = run_solver(algorithm, pb, objective, stop, options);
        ASSERT_EQ(again.ranked.size(), r.ranked.size());
        for (std::size_t i = 0; i < r.ranked.size(); ++i) EXPECT_EQ(again.ranked[i].sequence, r.ranked[i].sequence);
    }
}

TEST(Ranking, BestCountOutsideItsRangeIsRefused) {
    const Problem pb = compile_problem(read_product_file(testing::product_path("motor_drive")));
    const Objective objective = make_objective("lakshman", pb);
    EXPECT_THROW(ranked("exact", pb, objective, 0), UsageError);
    EXPECT_THROW(ranked("ga", pb, objective, max_best_count + 1), UsageError);
}

}  // namespace
}  // namespace asmplan
