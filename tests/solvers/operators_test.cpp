// SPDX-License-Identifier: Apache-2.0
// The shared operators on their worked examples (operators.hpp) and their invariants.
#include "constraints/frontier.hpp"
#include "solvers/operators.hpp"
#include "solvers/cuckoo_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "io/product_json.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

std::vector<int> ids(std::vector<int> one_based) {
    for (int& v : one_based) --v;
    return one_based;
}

TEST(Operators, WorkedExamples) {
    std::vector<int> s = ids({1, 2, 3, 4, 5});
    ops::swap_move(s, 1, 3);
    EXPECT_EQ(s, ids({1, 4, 3, 2, 5}));
    s = ids({1, 2, 3, 4, 5});
    ops::insert_move(s, 1, 3);
    EXPECT_EQ(s, ids({1, 3, 4, 2, 5}));
    s = ids({1, 2, 3, 4, 5, 6, 7, 8, 9});
    ops::shift_subsequence(s, 3, 6, 1);
    EXPECT_EQ(s, ids({1, 4, 5, 6, 7, 2, 3, 8, 9}));
    s = ids({1, 2, 3, 4, 5, 6, 7, 8, 9});
    ops::reverse_subsequence(s, 3, 6);
    EXPECT_EQ(s, ids({1, 2, 3, 7, 6, 5, 4, 8, 9}));
    EXPECT_EQ(ops::cut_crossfill(ids({1, 2, 3, 4, 5}), ids({5, 4, 3, 2, 1}), 2), ids({1, 2, 5, 4, 3}));
    std::vector<int> r{3, 1, 3, 0, 1};
    ops::repair_permutation(r, 5);
    EXPECT_EQ(r, (std::vector<int>{3, 1, 2, 0, 4}));
}

TEST(Operators, RepairPrecedenceIsAStableTopologicalOrder) {
    Product p;
    for (int i = 1; i <= 4; ++i) {
        Part part;
        part.id = i;
        p.parts.push_back(part);
    }
    p.precedence.assign(4, std::vector<int>(4, 0));
    p.precedence[1][3] = 1;  // 4 before 2
    p.stability = p.precedence;
    const Problem pb = compile_problem(p);
    std::vector<int> s = ids({2, 4, 1, 3});
    ops::repair_precedence(pb, s);
    EXPECT_EQ(s, ids({4, 2, 1, 3}));
}

TEST(Operators, ConstructionsAndMovesStayFeasible) {
    const Product product = read_product_file(testing::product_path("punching_machine"));
    const Problem pb = compile_problem(product);
    const Objective o = make_objective("lakshman", pb);
    Rng rng(5);
    for (int k = 0; k < 200; ++k) {
        std::vector<int> s = ops::random_feasible(pb, rng);
        EXPECT_TRUE(is_feasible(pb, s));
        EXPECT_TRUE(is_feasible(pb, ops::greedy_feasible(pb, o.weights, rng, 0.8)));
        EXPECT_TRUE(is_feasible(pb, ops::least_precedences(pb, rng, 0.9, true)));
        const std::vector<int> before = s;
        ops::random_feasible_move(pb, s, rng);
        EXPECT_TRUE(is_feasible(pb, s));
        EXPECT_NE(s, before);
        std::vector<int> perm = ops::random_permutation(pb.n, rng);
        ops::repair_precedence(pb, perm);
        EXPECT_TRUE(is_feasible(pb, perm));
    }
}

TEST(Operators, LeastPrecedencesRuleWithPOneFollowsPredecessorCounts) {
    const Product product = read_product_file(testing::product_path("motor_drive"));
    const Problem pb = compile_problem(product);
    Rng rng(1);
    const std::vector<int> s = ops::least_precedences(pb, rng, 1.0, false);
    // Non-decreasing number of predecessors (Mishra and Deb 2017: "the component having least number of
    // precedences is selected").
    for (std::size_t k = 1; k < s.size(); ++k)
        EXPECT_LE(pb.predecessors[static_cast<std::size_t>(s[k - 1])].count(),
                  pb.predecessors[static_cast<std::size_t>(s[k])].count());
}

TEST(Operators, DescentEscapesTheIhsLocalOptimumOfSeeds000) {
    const Product product = read_product_file(testing::product_path("fourteen_component"));
    const Problem pb = compile_problem(product);
    const Objective o = make_objective("mishra-deb", pb);
    StopCondition stop;
    RunTracker tracker(pb, o, stop, nullptr);
    Rng rng(1);
    std::vector<int> s = ids({1, 4, 2, 3, 5, 6, 11, 12, 13, 14, 7, 8, 9, 10});
    const double start = tracker.evaluate(s);
    const double end = ops::insertion_descent(pb, tracker, s, start, rng);
    EXPECT_LT(end, start);
    EXPECT_NEAR(-end, 1.526923, 1e-6);  // FF of the optimum (exact solver, and the paper's CS result)
}

TEST(Operators, LevyStepsAreHeavyTailed) {
    Rng rng(9);
    int large = 0;
    for (int k = 0; k < 10000; ++k) large += std::abs(levy_step(1.5, rng)) > 5;
    EXPECT_GT(large, 50);
    EXPECT_LT(large, 2000);
}

}  // namespace
}  // namespace asmplan
